// `cartpole check RUN_DIR --golden FILE [--junit FILE] [--update]`: compares a saved run's
// metrics.json with a golden file and prints the table (metric, actual, expected, tolerance,
// PASS/FAIL). Exit 0 when every check passes, 2 when any fails, 1 on bad input (a malformed
// golden or a missing run). --update rewrites the golden's expected values from the run instead,
// keeping tolerances and their "why", and prints old -> new per metric.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace cartpole {

// The exit code of a failed golden check (distinct from 1, bad input, and 3, a run ended early).
constexpr int kCheckFailedExitCode = 2;

void add_check_command(CLI::App& app);

// Checks RUN_DIR against the golden, prints the table to stdout and, when `junit_path` is not
// empty, writes JUnit XML there. Returns true when every check passed. Throws cartpole::Error on a
// malformed golden or an unreadable run.
bool check_run_against_golden(const std::string& run_directory, const std::string& golden_path,
                              const std::string& junit_path);

// Rewrites the golden from RUN_DIR and prints the diff.
void update_golden_from_run(const std::string& run_directory, const std::string& golden_path);

}  // namespace cartpole
