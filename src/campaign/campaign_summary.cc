#include "src/campaign/campaign_summary.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <type_traits>

#include "cartpole/core/error.h"
#include "src/io/atomic_file.h"
#include "src/io/run_report.h"
#include "src/campaign/search_summary.h"

namespace cartpole {
namespace {

constexpr double kZ95 = 1.959963984540054;  // two-sided 95 % standard normal quantile
constexpr size_t kWorstRuns = 5;

struct Bound {
  std::string metric;
  std::optional<double> min, max;
};

// A number the campaign table holds as text: a damaged database is an Error naming the key
// (found by tests/fuzz/campaign_database_fuzz: std::stoll's exception escaped).
template <typename Number>
Number meta_number(const CampaignDatabase& db, const std::string& key, const std::string& text) {
  try {
    size_t used = 0;
    const Number value = std::is_integral_v<Number> ? static_cast<Number>(std::stoll(text, &used)) : static_cast<Number>(std::stod(text, &used));
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  throw Error(db.path() + ": campaign table, " + key + ": expected a number, got '" + text.substr(0, 40) +
              "' (a damaged campaign database?)");
}

std::vector<Bound> bounds_of(const CampaignDatabase& db) {
  std::vector<Bound> bounds;
  for (const std::string& line : db.meta_lines("pass_bounds")) {
    // "metric<TAB>min<TAB>max", either bound empty.
    const size_t t1 = line.find('\t');
    const size_t t2 = t1 == std::string::npos ? std::string::npos : line.find('\t', t1 + 1);
    if (t2 == std::string::npos) {
      throw Error(db.path() + ": campaign table, pass_bounds: expected metric, min and max separated by tabs, got '" +
                  line.substr(0, 40) + "' (a damaged campaign database?)");
    }
    Bound b;
    b.metric = line.substr(0, t1);
    const std::string lo = line.substr(t1 + 1, t2 - t1 - 1), hi = line.substr(t2 + 1);
    if (!lo.empty()) b.min = meta_number<double>(db, "pass_bounds", lo);
    if (!hi.empty()) b.max = meta_number<double>(db, "pass_bounds", hi);
    bounds.push_back(b);
  }
  return bounds;
}

std::optional<double> metric_of(const RunRecord& r, const std::string& name) {
  for (const auto& [n, v] : r.metrics) {
    if (n == name) return v;
  }
  return std::nullopt;
}

nlohmann::ordered_json values_json(const RunRecord& r) {
  nlohmann::ordered_json values = nlohmann::ordered_json::object();
  for (const auto& [key, value] : r.values) values[key] = value;
  return values;
}

nlohmann::ordered_json run_json(const RunRecord& r, std::optional<double> value) {
  nlohmann::ordered_json j = {{"run", r.index}, {"status", r.status}};
  if (value) j["value"] = *value;
  j["values"] = values_json(r);
  j["reproduce"] = "cartpole campaign show DIR --run " + std::to_string(r.index) +
                   (r.configuration == "compare" ? " --compare" : "") + " > run.yaml && cartpole run run.yaml --out RUN_DIR";
  return j;
}

nlohmann::ordered_json configuration_summary(const std::vector<const RunRecord*>& runs, const std::vector<Bound>& bounds,
                                             const std::vector<std::string>& metric_names) {
  long long passed = 0;
  std::map<std::string, long long> statuses;
  for (const RunRecord* r : runs) {
    passed += r->passed ? 1 : 0;
    ++statuses[r->status];
  }
  const auto n = static_cast<long long>(runs.size());
  const WilsonInterval ci = wilson_interval(passed, n);
  nlohmann::ordered_json j = {{"runs", n},
                              {"passed", passed},
                              {"pass_rate", n > 0 ? static_cast<double>(passed) / static_cast<double>(n) : 0.0},
                              {"pass_rate_95_wilson", {ci.low, ci.high}},
                              {"statuses", statuses}};
  nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
  for (const std::string& name : metric_names) {
    std::vector<double> values;
    for (const RunRecord* r : runs) {
      if (const std::optional<double> v = metric_of(*r, name)) values.push_back(*v);
    }
    std::sort(values.begin(), values.end());
    nlohmann::ordered_json m = {{"count", values.size()}};
    if (!values.empty()) {
      double sum = 0.0;
      for (const double v : values) sum += v;
      m["mean"] = sum / static_cast<double>(values.size());
      for (const auto& [label, q] : std::vector<std::pair<const char*, double>>{
               {"min", 0.0}, {"p05", 0.05}, {"p25", 0.25}, {"median", 0.5}, {"p75", 0.75}, {"p95", 0.95}, {"max", 1.0}}) {
        m[label] = quantile(values, q);
      }
    }
    metrics[name] = m;
  }
  j["metrics"] = metrics;
  // Worst runs: for each bound, the runs farthest on the failing side (a missing value is worst);
  // for the status criterion, the runs that did not end as required, in index order.
  nlohmann::ordered_json worst = nlohmann::ordered_json::object();
  for (const Bound& b : bounds) {
    std::vector<const RunRecord*> ordered(runs.begin(), runs.end());
    auto badness = [&](const RunRecord* r) {
      const std::optional<double> v = metric_of(*r, b.metric);
      if (!v) return HUGE_VAL;
      return b.max ? *v - *b.max : *b.min - *v;
    };
    std::stable_sort(ordered.begin(), ordered.end(),
                     [&](const RunRecord* x, const RunRecord* y) { return badness(x) > badness(y); });
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (size_t i = 0; i < std::min(kWorstRuns, ordered.size()); ++i) {
      list.push_back(run_json(*ordered[i], metric_of(*ordered[i], b.metric)));
    }
    worst[b.metric] = list;
  }
  nlohmann::ordered_json failed_status = nlohmann::ordered_json::array();
  for (const RunRecord* r : runs) {
    if (!r->passed && failed_status.size() < kWorstRuns) failed_status.push_back(run_json(*r, std::nullopt));
  }
  worst["failed"] = failed_status;
  j["worst"] = worst;
  return j;
}

}  // namespace

WilsonInterval wilson_interval(long long passed, long long runs) {
  if (runs <= 0) return {};
  const double n = static_cast<double>(runs), p = static_cast<double>(passed) / n, z2 = kZ95 * kZ95;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = kZ95 * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) throw Error("quantile of no values");
  const double h = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

nlohmann::ordered_json campaign_summary(const CampaignDatabase& database) {
  const std::vector<RunRecord> records = database.records();
  const std::vector<Bound> bounds = bounds_of(database);
  const std::vector<std::string> metric_names = database.meta_lines("metrics");
  std::vector<const RunRecord*> base, compare;
  for (const RunRecord& r : records) (r.configuration == "compare" ? compare : base).push_back(&r);
  nlohmann::ordered_json j = {{"campaign", database.meta("name")},
                              {"description", database.meta("description")},
                              {"file", database.meta("file")},
                              {"digest", database.meta("digest")},
                              {"runs_planned", meta_number<long long>(database, "runs", database.meta("runs"))},
                              {"runs_finished", base.size()},
                              {"pass_statuses", database.meta_lines("pass_statuses")}};
  nlohmann::ordered_json criteria = nlohmann::ordered_json::array();
  for (const Bound& b : bounds) {
    nlohmann::ordered_json c = {{"metric", b.metric}};
    if (b.min) c["min"] = *b.min;
    if (b.max) c["max"] = *b.max;
    criteria.push_back(c);
  }
  j["pass_metrics"] = criteria;
  j["base"] = configuration_summary(base, bounds, metric_names);
  if (database.campaign().search_axis() != nullptr) j["search"] = search_summary(database);
  if (database.meta("compare") == "1") {
    j["compare"] = configuration_summary(compare, bounds, metric_names);
    // Paired: the same run index (same draws) under both configurations.
    std::map<long long, const RunRecord*> by_index;
    for (const RunRecord* r : compare) by_index[r->index] = r;
    long long both = 0, only_base = 0, only_compare = 0, neither = 0, pairs = 0;
    std::map<std::string, std::vector<double>> differences;
    for (const RunRecord* a : base) {
      const auto found = by_index.find(a->index);
      if (found == by_index.end()) continue;
      const RunRecord* b = found->second;
      ++pairs;
      if (a->passed && b->passed) ++both;
      else if (a->passed) ++only_base;
      else if (b->passed) ++only_compare;
      else ++neither;
      for (const std::string& name : metric_names) {
        const std::optional<double> va = metric_of(*a, name), vb = metric_of(*b, name);
        if (va && vb) differences[name].push_back(*vb - *va);
      }
    }
    nlohmann::ordered_json paired = {{"pairs", pairs},
                                     {"both_pass", both},
                                     {"only_base_passes", only_base},
                                     {"only_compare_passes", only_compare},
                                     {"neither_passes", neither}};
    nlohmann::ordered_json diffs = nlohmann::ordered_json::object();
    for (const std::string& name : metric_names) {
      std::vector<double>& d = differences[name];
      std::sort(d.begin(), d.end());
      nlohmann::ordered_json m = {{"count", d.size()}};
      if (!d.empty()) {
        double sum = 0.0;
        for (const double v : d) sum += v;
        m["mean"] = sum / static_cast<double>(d.size());
        m["median"] = quantile(d, 0.5);
        m["p05"] = quantile(d, 0.05);
        m["p95"] = quantile(d, 0.95);
      }
      diffs[name] = m;
    }
    paired["metric_differences_compare_minus_base"] = diffs;
    j["paired"] = paired;
  }
  return j;
}

void write_campaign_summary(const CampaignDatabase& database, const std::string& directory) {
  write_file_atomically((std::filesystem::path(directory) / "summary.json").string(),
                        json_text(campaign_summary(database)));
}

}  // namespace cartpole
