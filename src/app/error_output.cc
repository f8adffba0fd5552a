#include "src/app/error_output.h"

#include <nlohmann/json.hpp>
#include <string_view>

#include "src/app/argument_checks.h"

namespace cartpole {

void add_error_format_option(CLI::App& app) {
  // Parsed again here only to be checked and listed in --help; main() reads it before parsing.
  static std::string format = "text";
  app.add_option("--error-format", format, "how errors are printed on stderr: text (default) or json, one object a line")
      ->check(one_of({"text", "json"}))
      ->type_name("text|json");
  // Subcommands created after this inherit it: an option they lack is looked up on the root.
  app.fallthrough();
}

ErrorFormat error_format_in(int argc, const char* const* argv) {
  ErrorFormat format = ErrorFormat::text;
  for (int i = 1; i < argc; ++i) {
    const std::string_view word = argv[i];
    if (word == "--") break;  // what follows is not options
    if (word == "--error-format" && i + 1 < argc) {
      format = std::string_view(argv[i + 1]) == "json" ? ErrorFormat::json : ErrorFormat::text;
      ++i;
    } else if (word.rfind("--error-format=", 0) == 0) {
      format = word.substr(word.find('=') + 1) == "json" ? ErrorFormat::json : ErrorFormat::text;
    }
  }
  return format;
}

std::string error_json(const Error& error) {
  nlohmann::ordered_json out;
  out["severity"] = "error";
  out["message"] = error.what();
  if (const auto& at = error.location()) {
    if (!at->file.empty()) out["file"] = at->file;
    if (at->line > 0) out["line"] = at->line;
    if (at->line > 0 && at->column > 0) out["column"] = at->column;
    if (!at->key.empty()) out["key"] = at->key;
  }
  if (!error.hint().empty()) out["hint"] = error.hint();
  // Paths may be any bytes on Linux: those that are not UTF-8 become U+FFFD, not an exception.
  return out.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

void print_error(std::ostream& out, ErrorFormat format, const Error& error) {
  if (format == ErrorFormat::json) {
    out << error_json(error) << "\n";
  } else {
    out << "error: " << error.what() << "\n";
  }
}

}  // namespace cartpole
