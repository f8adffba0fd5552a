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

// Text that reaches a generated script or a printed command line (campaign paths): one line,
// "expected a path on one line, without control characters; it holds a newline at byte 4 (...)".
CLI::Validator one_line_path();

// Whole numbers in words, checked on the text before CLI11 converts it, so that "many", "0" and
// "1e9" all get "expected a whole number from 1 to 4096, got '0'" (CLI11's own CLI::Range prints
// "Value 0 not in range ...", and CLI::NonNegativeNumber a 309-digit bound).
CLI::Validator whole_number_in(long long low, long long high);
CLI::Validator whole_number_at_least(long long low);

// One of `names`: "expected one of none, failures, all, got 'some'", with a did-you-mean.
CLI::Validator one_of(const std::vector<std::string>& names);

// An option that only means something with another one: given without it, "--array: only with
// --slurm (...why)". Checked in the subcommand's callback, where both are known.
void require_given_with(const CLI::Option* option, const CLI::Option* needed, const std::string& why);
// And one that contradicts another: "--shard: not with --slurm (...why)".
void require_not_given_with(const CLI::Option* option, const CLI::Option* other, const std::string& why);

// Each path must be an existing directory; throws cartpole::Error naming the option.
void require_directories(const std::string& option, const std::vector<std::string>& paths);

// An output must not replace a file the run directory is made of (telemetry.csv, metrics.json,
// run.json, scenario.yaml, golden_check.json, anything under model/): "--video RUN/metrics.json".
void require_not_a_run_file(const std::string& option, const std::string& path, const std::string& run_directory);

// The directory `path` would be written in must exist (the tool creates run directories, not
// the places other outputs are asked to go).
void require_parent_directory(const std::string& option, const std::string& path);

}  // namespace cartpole
