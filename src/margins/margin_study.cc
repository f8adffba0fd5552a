#include "src/margins/margin_study.h"
#include "src/core/parallel_indices.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "cartpole/core/name_lists.h"
#include "cartpole/core/error.h"
#include "src/core/interrupted.h"
#include "src/core/number_format.h"

namespace cartpole {
namespace {

constexpr double kNonlinearTheta = 0.25;  // rad: sin θ / θ = 0.9896, a 1 % departure from the linear model

std::string percent(double fraction) { return format_audit_number(100.0 * fraction) + " %"; }

std::string directory_name(const std::string& margin) {
  std::string name = margin;
  for (char& c : name) {
    if (c == ':') c = '_';
  }
  return name;
}

std::optional<double> predicted_value(const MarginKnob& knob, const PredictedMargins& p, const MarginRuns& runs,
                                      double lower, double upper, std::string& note) {
  if (!knob.linear_prediction) {
    note = "the linear analysis says nothing about it (stability does not depend on it)";
    return std::nullopt;
  }
  if (p.unavailable) {
    note = "no prediction: " + *p.unavailable;
    return std::nullopt;
  }
  if (knob.name == "delay") {
    note = "frequency sweep: lag to -1 at the gain crossover / its frequency";
    if (!p.margins.delay_margin) note = "no gain crossover: no delay margin";
    return p.margins.delay_margin;
  }
  if (knob.name == "gain_down") {
    note = "real-axis crossing of L below gain 1";
    return p.margins.gain_down;
  }
  if (knob.name == "gain_up") {
    note = "real-axis crossing of L above gain 1";
    if (!p.margins.gain_up) note = "no upper gain margin below 1e9";
    return p.margins.gain_up;
  }
  note = "bisection on the linear loop's stability with the changed model";
  const std::optional<double> boundary = linear_stability_boundary(runs, knob, lower, upper);
  if (!boundary) note = "the linear loop is stable (or unstable) over the whole bracket";
  return boundary;
}

// What the boundary runs show of the assumptions the linear analysis makes (docs/margins.md).
std::vector<std::string> violations_of(const MarginRow& row, const Scenario& scenario) {
  std::vector<std::string> out;
  const RunFacts* pass = row.facts_of(row.search.pass_value);
  const RunFacts* fail = row.facts_of(row.search.fail_value);
  if (pass == nullptr || fail == nullptr) return out;
  const std::string at_pass = " in the passing boundary run (" + format_double(row.search.pass_value) + ")";
  if (pass->limiting_fraction > 0.0) {
    out.push_back("saturation: the actuator limited the force in " + percent(pass->limiting_fraction) +
                  " of the steps" + at_pass + ", |F| up to " + format_audit_number(pass->max_abs_force) + " N");
  }
  if (pass->friction_fraction > 0.0 || fail->friction_fraction > 0.0) {
    out.push_back("friction: Coulomb friction acted in " +
                  percent(std::max(pass->friction_fraction, fail->friction_fraction)) + " of the steps of a boundary run");
  }
  const double control_rate = 1.0 / (scenario.dt * scenario.control_steps);
  if (fail->oscillation_hz > control_rate / 10.0) {
    out.push_back("sampling: the failing boundary run oscillates at " + format_audit_number(fail->oscillation_hz) +
                  " Hz, within a decade of the " + format_audit_number(control_rate) + " Hz control rate");
  }
  if (pass->max_abs_theta > kNonlinearTheta) {
    out.push_back("nonlinearity: |theta| reached " + format_audit_number(pass->max_abs_theta) + " rad" + at_pass +
                  " (sin theta / theta " + format_audit_number(std::sin(pass->max_abs_theta) / pass->max_abs_theta) + ")");
  }
  if (out.empty()) {
    out.push_back("none of saturation, friction, sampling or nonlinearity shows in the boundary runs: the pass "
                  "criterion over a finite run (a slowly growing or slowly decaying oscillation near the boundary)");
  }
  return out;
}

}  // namespace

const RunFacts* MarginRow::facts_of(double value) const {
  for (size_t i = 0; i < search.probes.size() && i < runs.size(); ++i) {
    if (search.probes[i].value == value) return &runs[i];
  }
  return nullptr;
}

std::optional<double> phase_margin_from_measured_delay(const MarginStudy& study) {
  const PredictedMargins& p = study.predicted;
  if (p.unavailable || !p.margins.delay_crossover) return std::nullopt;
  for (const MarginRow& row : study.rows) {
    if (row.knob.name == "delay" && row.search.outcome == BoundaryOutcome::found) {
      return *p.margins.delay_crossover * row.search.boundary() * 180.0 / 3.14159265358979323846;
    }
  }
  return std::nullopt;
}

std::optional<double> linear_stability_boundary(const MarginRuns& runs, const MarginKnob& knob, double lower,
                                                double upper) {
  BoundarySearchSettings s;
  s.lower = lower;
  s.upper = upper;
  s.tolerance = 1e-5 * (upper - lower);
  s.prescan_points = 9;
  const BoundaryResult r = search_boundary(s, [&](const std::vector<double>& values) {
    std::vector<ProbeOutcome> out;
    for (const double v : values) {
      const PredictedMargins p = predict_margins(runs.load(knob.overrides(v)));
      out.push_back({!p.unavailable.has_value(), p.unavailable.value_or("stable"), -1});
    }
    return out;
  });
  if (r.outcome != BoundaryOutcome::found) return std::nullopt;
  return r.boundary();
}

MarginStudy run_margin_study(const MarginRuns& runs, const MarginStudySettings& settings) {
  const Scenario scenario = runs.load();
  MarginStudy study;
  study.scenario_file = runs.scenario_file();
  study.scenario_name = scenario.name;
  study.criterion = runs.criterion();
  study.tolerance_fraction = settings.tolerance;
  study.workers = settings.workers;
  study.predicted = predict_margins(scenario);
  const std::vector<MarginKnob> knobs = standard_margins(scenario, &study.predicted);
  const std::vector<std::string> names = margin_names(knobs);
  auto check_name = [&](const std::string& name, const std::string& option) {
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw Error(option + ": '" + name + "' is not a margin of " + runs.scenario_file() + did_you_mean(name, names) +
                  "; its margins are " + join(names));
    }
  };
  for (const std::string& name : settings.only) check_name(name, "--only");
  for (const auto& [name, bracket] : settings.brackets) {
    check_name(name, "--bracket");
    if (!(bracket.first < bracket.second)) {
      throw Error("--bracket " + name + ": expected LOWER < UPPER, got " + format_double(bracket.first) + " and " +
                  format_double(bracket.second));
    }
  }
  for (const MarginKnob& knob : knobs) {
    if (!settings.only.empty() && std::find(settings.only.begin(), settings.only.end(), knob.name) == settings.only.end()) {
      continue;
    }
    MarginRow row;
    row.knob = knob;
    row.lower = knob.lower;
    row.upper = knob.upper;
    if (const auto it = settings.brackets.find(knob.name); it != settings.brackets.end()) {
      row.lower = it->second.first;
      row.upper = it->second.second;
    }
    row.tolerance = std::max(settings.tolerance * (row.upper - row.lower), knob.quantum);
    study.rows.push_back(row);
  }
  // The searches on up to `workers` threads, each with its share of the workers for its rounds.
  const int searches = static_cast<int>(study.rows.size());
  const int per_search = std::max(1, settings.workers / std::max(1, searches));
  for_each_index_in_parallel(study.rows.size(), settings.workers, [&](size_t i) {
    MarginRow& row = study.rows[i];
    try {
      BoundarySearchSettings s;
      s.lower = row.lower;
      s.upper = row.upper;
      s.tolerance = row.tolerance;
      s.quantum = row.knob.quantum;
      s.prescan_points = settings.prescan_points;
      s.parallel = per_search;
      row.search = search_boundary(s, [&](const std::vector<double>& values) {
        std::vector<std::vector<std::string>> batch;
        for (const double v : values) batch.push_back(row.knob.overrides(v));
        const std::vector<RunFacts> facts = runs.run_all(batch, per_search);
        std::vector<ProbeOutcome> out;
        for (const RunFacts& f : facts) {
          out.push_back({f.passed, f.result, static_cast<long long>(row.runs.size())});
          row.runs.push_back(f);
        }
        return out;
      });
      row.predicted = predicted_value(row.knob, study.predicted, runs, row.lower, row.upper, row.predicted_note);
      if (row.search.outcome == BoundaryOutcome::found) {
        const std::string base = (std::filesystem::path(settings.out) / "runs" / directory_name(row.knob.name)).string();
        row.pass_command = runs.reproduce_command(row.knob.overrides(row.search.pass_value), base + "_pass");
        row.fail_command = runs.reproduce_command(row.knob.overrides(row.search.fail_value), base + "_fail");
        if (row.predicted) {
          row.agrees = std::abs(row.search.boundary() - *row.predicted) <= row.tolerance;
          if (!*row.agrees) row.violations = violations_of(row, scenario);
        }
      }
    } catch (const Interrupted&) {
      throw;
    } catch (const Error& e) {
      // Say which search it was (a run's scenario error names the --set line itself).
      throw Error("margin '" + row.knob.name + "': " + e.what());
    }
  });
  study.runs = runs.runs_done();
  return study;
}

}  // namespace cartpole
