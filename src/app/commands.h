// Every `cartpole` subcommand, registered on one CLI::App: main() parses with it, and the
// command-line catalogue test (tests/app/bad_command_lines_test.cc) walks its options.
#pragma once

#include <CLI/CLI.hpp>

namespace cartpole {

void add_all_commands(CLI::App& app);

}  // namespace cartpole
