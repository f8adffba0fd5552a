// A golden file: the expected outcome of one scenario run, each metric with an explicit tolerance
// and the reason for it. Format (JSON):
//   {"scenario": "paper_case1_analytic",          // must equal run.json's "scenario"
//    "status": "completed",                       // must equal metrics.json's "status"
//    "source": "free text: where the expected values come from",
//    "metrics": {
//      "theta_rms": {"expected": 0.01293, "rel_tol": 0.03, "why": "controller.md table, ±3 %"},
//      "windows[0].theta_peak_abs": {"expected": 0.0086, "abs_tol": 4e-4, "why": "..."},
//      "controller.eta_hat": {"expected": 2.58, "rel_tol": 0.05, "why": "..."},
//      "settling_time": {"expected": null, "why": "never settles"}}}
// A metric key is a path into metrics.json: looked up in its "metrics" object first, then in the
// whole document (so "t_end" and "controller.eta_hat" work). `expected` is a number, or null for a
// metric that must be null. A numeric entry needs abs_tol and/or rel_tol (>= 0); when both are
// given the looser bound applies: |actual - expected| <= max(abs_tol, rel_tol * |expected|).
// Every entry needs a non-empty "why". "reference": true marks an expected value that comes from
// outside the program (controller.md's table, theta0, a physical law) rather than a recording:
// regenerating the golden keeps it.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace cartpole {

struct GoldenMetric {
  std::string key;                  // path into metrics.json, e.g. "windows[0].theta_peak_abs"
  std::optional<double> expected;   // nullopt: the metric must be null
  std::optional<double> abs_tol;
  std::optional<double> rel_tol;
  std::string why;
  bool reference = false;  // not a recording: an update keeps `expected`

  // The allowed |actual - expected| (0 for a null expectation).
  double allowed_deviation() const;
  // "±3 %", "±0.0004", "±max(0.0004, 3 %)", "null".
  std::string tolerance_text() const;
};

struct Golden {
  std::string file;
  std::string scenario;
  std::string status;
  std::string source;
  std::vector<GoldenMetric> metrics;  // in file order
  nlohmann::ordered_json document;    // as read, so an update can keep every other field
};

// Reads and validates a golden file. Throws cartpole::Error naming the file and the key, what was
// expected and what was found.
Golden load_golden(const std::string& path);

// Parses a golden from JSON text; `file` names it in messages.
Golden parse_golden(const std::string& text, const std::string& file);

}  // namespace cartpole
