// Checks of command-line arguments that name files and directories, made before any work starts
// so that a typo costs nothing: "--package-path no/such/dir: not a directory".
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace cartpole {

// For options naming a file or directory: an empty value ("--check ''") is an error, never
// "not given" (which would skip what the option asks for without a word).
CLI::Validator non_empty_path();

// Each path must be an existing directory; throws cartpole::Error naming the option.
void require_directories(const std::string& option, const std::vector<std::string>& paths);

// An output must not replace a file the run directory is made of (telemetry.csv, metrics.json,
// run.json, scenario.yaml, golden_check.json, anything under model/): "--video RUN/metrics.json".
void require_not_a_run_file(const std::string& option, const std::string& path, const std::string& run_directory);

// The directory `path` would be written in must exist (the tool creates run directories, not
// the places other outputs are asked to go).
void require_parent_directory(const std::string& option, const std::string& path);

}  // namespace cartpole
