// Compares a run's metrics.json (and run.json's scenario name) with a golden file. Every failure
// is a row with a reason: a metric outside its tolerance, a missing or non-numeric metric, a
// status or scenario mismatch. Nothing missing is ever counted as a pass.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "src/check/golden.h"

namespace cartpole {

struct CheckRow {
  std::string name;      // metric key, or "status" / "scenario"
  std::string actual;    // as text ("missing" when absent)
  std::string expected;  // as text
  std::string tolerance; // e.g. "±3 %"; "exact" for status and scenario
  std::optional<double> deviation;  // |actual - expected| / allowed, for numeric rows
  bool pass = false;
  std::string message;   // why it failed (empty on a pass)
};

struct CheckReport {
  std::string golden_file;
  std::string run_directory;
  std::vector<CheckRow> rows;
  int failures() const;
  bool passed() const { return failures() == 0; }
};

// The value at `key` in a metrics.json document ("theta_rms", "windows[0].theta_peak_abs",
// "controller.eta_hat", "t_end"): looked up under "metrics" first, then from the top. nullptr if
// absent. Throws cartpole::Error on a malformed key (e.g. "windows[x]").
const nlohmann::ordered_json* find_metric(const nlohmann::ordered_json& metrics_document, const std::string& key);

// `scenario_name` is run.json's "scenario" (nullopt when the run has no run.json).
CheckReport check_against_golden(const Golden& golden, const nlohmann::ordered_json& metrics_document,
                                 const std::optional<std::string>& scenario_name);

// Reads RUN_DIR/metrics.json and RUN_DIR/run.json and checks them. Throws cartpole::Error naming
// the file when metrics.json is unreadable or not JSON.
CheckReport check_run_directory(const Golden& golden, const std::string& run_directory);

// RUN_DIR/metrics.json, read and checked for the shape every run writes (an object, a known
// status, a number or null per metric); throws cartpole::Error naming the file and the field.
// A damaged metrics.json is bad input (exit 1), never a failed check.
nlohmann::ordered_json read_run_metrics(const std::string& run_directory);

// The table: metric, actual, expected, tolerance, PASS/FAIL, and the reason of each failure,
// followed by a one-line verdict.
std::string format_check_table(const CheckReport& report);

// run.json's "scenario" in RUN_DIR, or nullopt when the run has no run.json.
std::optional<std::string> run_scenario_name(const std::string& run_directory);

}  // namespace cartpole
