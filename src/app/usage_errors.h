// Usage errors (what CLI11 throws for a command line it cannot parse) in the tool's own words, so
// that they read like every other error: "--workers: expected a whole number, got 'many'",
// "--fast: not an option of 'cartpole run' (did you mean ...?)", "--out: required, not given".
// main() prints "error: " and this text, and exits 1.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace cartpole {

// `app` is the root command, parsed (or half-parsed) when `error` was thrown: the subcommand the
// error belongs to is the deepest one the command line named.
std::string usage_error_message(const CLI::App& app, const CLI::ParseError& error);

}  // namespace cartpole
