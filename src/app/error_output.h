// How the tool prints an error on stderr: `--error-format text` (the default) "error: <what()>",
// or `--error-format json` one JSON object per line for editors and CI tools:
//   {"severity":"error","message":<what()>,"file":..,"line":..,"column":..,"key":..,"hint":..}
// with the fields the error does not know left out (docs/errors.md).
#pragma once

#include <CLI/CLI.hpp>
#include <ostream>
#include <string>

#include "cartpole/core/error.h"

namespace cartpole {

enum class ErrorFormat { text, json };

// Registers the global --error-format option on the root command (every subcommand accepts it:
// they fall through to the root for options they do not have). Call before adding subcommands.
void add_error_format_option(CLI::App& app);

// The format the command line asks for, read before parsing so that the parser's own errors (a
// bad option) come in it too; text unless "--error-format json" or "--error-format=json" is given.
ErrorFormat error_format_in(int argc, const char* const* argv);

// One line of JSON, without the newline.
std::string error_json(const Error& error);

// Prints `error` in `format`, with a newline.
void print_error(std::ostream& out, ErrorFormat format, const Error& error);

}  // namespace cartpole
