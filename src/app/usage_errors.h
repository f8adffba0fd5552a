// Usage errors (what CLI11 throws for a command line it cannot parse) in the tool's own words, so
// that they read like every other error: "--workers: expected a whole number, got 'many'",
// "--fast: not an option of 'cartpole run' (did you mean ...?)", "--out: required, not given".
// main() prints it (src/app/error_output.h) and exits 1. The option is the error's key.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "cartpole/core/error.h"

namespace cartpole {

// `app` is the root command, parsed (or half-parsed) when `error` was thrown: the subcommand the
// error belongs to is the deepest one the command line named.
Error usage_error(const CLI::App& app, const CLI::ParseError& error);
// Its text: usage_error(app, error).what().
std::string usage_error_message(const CLI::App& app, const CLI::ParseError& error);

}  // namespace cartpole
