#include "src/app/usage_errors.h"

#include <regex>
#include <vector>

#include "cartpole/core/name_lists.h"

namespace cartpole {
namespace {

// The subcommand the command line reached ("cartpole campaign merge"), and its path.
const CLI::App* deepest_subcommand(const CLI::App& app, std::string& path) {
  const CLI::App* current = &app;
  path = "cartpole";
  for (;;) {
    const std::vector<CLI::App*> parsed = current->get_subcommands();
    if (parsed.empty()) return current;
    current = parsed.back();
    path += " " + current->get_name();
  }
}

const CLI::Option* find_option(const CLI::App* app, const std::string& name) {
  for (; app != nullptr; app = app->get_parent()) {
    if (const CLI::Option* option = app->get_option_no_throw(name)) return option;
  }
  return nullptr;
}

std::string kind_in_words(const CLI::Option* option) {
  const std::string type = option == nullptr ? "" : option->get_type_name();
  if (type == "INT") return "a whole number";
  if (type == "UINT") return "a whole number, 0 or more";
  if (type == "FLOAT") return "a number";
  return "a value";
}

std::vector<std::string> option_names(const CLI::App* app) {
  std::vector<std::string> names;
  for (const CLI::Option* option : app->get_options()) {
    for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
  }
  return names;
}

std::string help_hint(const std::string& path) { return " (" + path + " --help)"; }

}  // namespace

Error usage_error(const CLI::App& app, const CLI::ParseError& error) {
  // CLI11 reports in its own words: this is the one place they are read, to say them in ours.
  std::string path;
  const CLI::App* where = deepest_subcommand(app, path);
  const std::string kind = error.get_name();
  const std::string text = error.what();
  const auto at = [](const std::string& option) { return SourceLocation{"", 0, 0, option, ""}; };
  std::smatch m;
  if (kind == "ConversionError") {
    static const std::regex could_not_convert(R"(Could not convert: (\S+) = ([\s\S]*))");
    if (std::regex_match(text, m, could_not_convert)) {
      const CLI::Option* option = find_option(where, m[1].str());
      if (option != nullptr && option->get_items_expected_max() == 0) {
        return Error(at(m[1].str()), "expected no value (it is a flag), got '" + m[2].str() + "'");
      }
      return Error(at(m[1].str()), "expected " + kind_in_words(option) + ", got '" + m[2].str() + "'");
    }
    static const std::regex flag_value(R"((\S+): (too many inputs for a flag|Should be true/false or a number))");
    if (std::regex_match(text, m, flag_value)) return Error(at(m[1].str()), "expected no value (it is a flag), got one");
  }
  if (kind == "RequiredError") {
    if (text == "A subcommand is required") {
      std::vector<std::string> names;
      for (const CLI::App* sub : where->get_subcommands([](const CLI::App*) { return true; })) {
        names.push_back(sub->get_name());
      }
      return Error("expected a command, got none; the commands are " + join(names) + help_hint(path));
    }
    static const std::regex is_required(R"((.+) is required)");
    if (std::regex_match(text, m, is_required)) return Error(at(m[1].str()), "required, not given" + help_hint(path));
  }
  // Not by kind: CLI11 names an ExtrasError after the subcommand that raised it.
  {
    // CLI11 lists the extra arguments last first: the last word is the first one given.
    static const std::regex extras(R"(The following arguments? (?:was|were) not expected: (?:[\s\S]* )?(\S+))");
    if (std::regex_match(text, m, extras)) {
      std::string word = m[1].str();
      if (word.rfind("--", 0) == 0) {
        const std::string name = word.substr(0, word.find('='));
        return Error(at(name), "not an option of '" + path + "'", did_you_mean_hint(name, option_names(where)),
                     help_hint(path));
      }
      if (word.size() > 1 && word[0] == '-') return Error(at(word), "not an option of '" + path + "'" + help_hint(path));
      return Error("'" + word + "': an extra argument, which '" + path + "' does not take" + help_hint(path));
    }
  }
  if (kind == "ArgumentMismatch") {
    static const std::regex missing(R"((\S+): \d+ required \S+ missing)");
    if (std::regex_match(text, m, missing)) return Error(at(m[1].str()), "expected a value, got none");
  }
  // ValidationError: "<option>: " and the validator's own "expected ..., got '...'".
  static const std::regex validation(R"((--?[^\s:=]+): ([\s\S]+))");
  if (kind == "ValidationError" && std::regex_match(text, m, validation)) return Error(at(m[1].str()), m[2].str());
  return Error(text);
}

std::string usage_error_message(const CLI::App& app, const CLI::ParseError& error) {
  return usage_error(app, error).what();
}

}  // namespace cartpole
