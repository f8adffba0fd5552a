#include "src/margins/boundary_search.h"

#include <algorithm>
#include <cmath>

#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "src/core/pass_fail_scan.h"

namespace cartpole {
namespace {

std::string scan_text(const std::vector<Probe>& probes) {
  std::string text;
  for (const Probe& p : probes) {
    if (!text.empty()) text += "; ";
    text += format_double(p.value) + ": " + (p.outcome.passed ? "pass" : "fail") + " (" + p.outcome.result + ")";
  }
  return text;
}

double snapped(double value, double quantum) {
  return quantum > 0.0 ? std::round(value / quantum) * quantum : value;
}

}  // namespace

std::string to_string(BoundaryOutcome outcome) {
  switch (outcome) {
    case BoundaryOutcome::found: return "found";
    case BoundaryOutcome::both_pass: return "both ends pass";
    case BoundaryOutcome::both_fail: return "both ends fail";
    default: return "not monotone";
  }
}

BoundaryResult search_boundary(const BoundarySearchSettings& s, const ProbeBatch& evaluate) {
  if (!(std::isfinite(s.lower) && std::isfinite(s.upper) && s.lower < s.upper)) {
    throw Error("boundary search: expected a bracket lower < upper of finite numbers, got " + format_double(s.lower) +
                " .. " + format_double(s.upper));
  }
  if (!(s.tolerance > 0.0) || !std::isfinite(s.tolerance)) {
    throw Error("boundary search: expected a tolerance > 0, got " + format_double(s.tolerance));
  }
  if (s.prescan_points < 2 || s.parallel < 1 || !(s.quantum >= 0.0)) {
    throw Error("boundary search: expected >= 2 pre-scan points, >= 1 value per round and a quantum >= 0");
  }
  BoundaryResult result;
  auto probe = [&](std::vector<double> values) {
    const std::vector<ProbeOutcome> outcomes = evaluate(values);
    if (outcomes.size() != values.size()) throw Error("boundary search: the evaluator returned the wrong count");
    std::vector<Probe> probes;
    for (size_t i = 0; i < values.size(); ++i) probes.push_back({values[i], outcomes[i]});
    result.probes.insert(result.probes.end(), probes.begin(), probes.end());
    return probes;
  };

  // The pre-scan, ends included (a snapped value never leaves the bracket: the ends are its own).
  std::vector<double> scan_values;
  for (int i = 0; i < s.prescan_points; ++i) {
    const double v = i == 0 ? s.lower
                     : i + 1 == s.prescan_points
                         ? s.upper
                         : snapped(s.lower + (s.upper - s.lower) * i / (s.prescan_points - 1), s.quantum);
    if (scan_values.empty() || v > scan_values.back()) scan_values.push_back(v);
  }
  const std::vector<Probe> scan = probe(scan_values);
  std::vector<bool> passed;
  for (const Probe& p : scan) passed.push_back(p.outcome.passed);
  const ScanClassification classified = classify_scan(passed);
  const bool low = scan.front().outcome.passed;
  if (classified.verdict == ScanVerdict::both_pass || classified.verdict == ScanVerdict::both_fail) {
    result.outcome = low ? BoundaryOutcome::both_pass : BoundaryOutcome::both_fail;
    result.message = std::string(low ? "both ends pass" : "both ends fail") + " (" + format_double(s.lower) + ": " +
                     scan.front().outcome.result + "; " + format_double(s.upper) + ": " + scan.back().outcome.result +
                     "): the bracket does not bracket a boundary";
    return result;
  }
  if (classified.verdict == ScanVerdict::not_monotone) {
    result.outcome = BoundaryOutcome::not_monotone;
    result.message = "not monotone: pass and fail alternate along the pre-scan (" + scan_text(scan) + ")";
    return result;
  }
  const size_t at = classified.change_at;
  result.low_passes = low;
  Probe a = scan[at], b = scan[at + 1];  // a.value < b.value, outcomes differ
  while (b.value - a.value > s.tolerance) {
    std::vector<double> inside;
    for (int i = 1; i <= s.parallel; ++i) {
      const double v = snapped(a.value + (b.value - a.value) * i / (s.parallel + 1), s.quantum);
      if (v > a.value && v < b.value && (inside.empty() || v > inside.back())) inside.push_back(v);
    }
    if (inside.empty()) break;  // a quantum apart: nothing left between them
    std::vector<Probe> round = probe(inside);
    round.insert(round.begin(), a);
    round.push_back(b);
    size_t round_changes = 0, round_at = 0;
    for (size_t i = 0; i + 1 < round.size(); ++i) {
      if (round[i].outcome.passed != round[i + 1].outcome.passed) {
        ++round_changes;
        round_at = i;
      }
    }
    if (round_changes != 1) {
      result.outcome = BoundaryOutcome::not_monotone;
      result.message = "not monotone: pass and fail alternate inside the bracket (" + scan_text(round) + ")";
      return result;
    }
    a = round[round_at];
    b = round[round_at + 1];
  }
  result.pass_value = a.outcome.passed ? a.value : b.value;
  result.fail_value = a.outcome.passed ? b.value : a.value;
  return result;
}

}  // namespace cartpole
