#include "src/app/argument_checks.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <optional>

#include "cartpole/core/name_lists.h"
#include "cartpole/core/error.h"
#include "src/core/shell_words.h"

namespace cartpole {

CLI::Validator non_empty_path() {
  return CLI::Validator(
      [](const std::string& value) {
        return value.empty() ? std::string("expected a path, got an empty one") : std::string();
      },
      "PATH");
}

CLI::Validator one_line_path() {
  return CLI::Validator(
      [](const std::string& value) {
        const std::string problem = control_character_problem(value);
        return problem.empty() ? std::string()
                               : "expected a path on one line, without control characters; it " + problem;
      },
      "");
}

namespace {

std::optional<long long> whole_number(const std::string& text) {
  long long value = 0;
  const char* end = text.data() + text.size();
  const auto [at, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || at != end || text.empty()) return std::nullopt;
  return value;
}

CLI::Validator whole_number_check(long long low, std::optional<long long> high) {
  const std::string range = high ? "from " + std::to_string(low) + " to " + std::to_string(*high)
                                 : std::to_string(low) + " or more";
  return CLI::Validator(
      [low, high, range](const std::string& text) {
        const std::optional<long long> value = whole_number(text);
        if (value && *value >= low && (!high || *value <= *high)) return std::string();
        return "expected a whole number " + range + ", got '" + text + "'";
      },
      high ? std::to_string(low) + "-" + std::to_string(*high) : ">=" + std::to_string(low));
}

}  // namespace

CLI::Validator whole_number_in(long long low, long long high) { return whole_number_check(low, high); }

CLI::Validator whole_number_at_least(long long low) { return whole_number_check(low, std::nullopt); }

CLI::Validator one_of(const std::vector<std::string>& names) {
  return CLI::Validator(
      [names](const std::string& text) {
        if (std::find(names.begin(), names.end(), text) != names.end()) return std::string();
        return "expected one of " + join(names) + ", got '" + text + "'" + did_you_mean(text, names);
      },
      join(names, "|"));
}

void require_given_with(const CLI::Option* option, const CLI::Option* needed, const std::string& why) {
  if (option->count() > 0 && needed->count() == 0) {
    throw Error(option->get_name() + ": only with " + needed->get_name() + " (" + why + ")");
  }
}

void require_not_given_with(const CLI::Option* option, const CLI::Option* other, const std::string& why) {
  if (option->count() > 0 && other->count() > 0) {
    throw Error(option->get_name() + ": not with " + other->get_name() + " (" + why + ")");
  }
}

void require_directories(const std::string& option, const std::vector<std::string>& paths) {
  for (const std::string& path : paths) {
    if (!std::filesystem::is_directory(path)) {
      throw Error(option + " " + path + ": " +
                  (std::filesystem::exists(path) ? "not a directory" : "no such directory"));
    }
  }
}

void require_not_a_run_file(const std::string& option, const std::string& path, const std::string& run_directory) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path target = fs::weakly_canonical(fs::absolute(path, error), error);
  const fs::path run = fs::weakly_canonical(fs::absolute(run_directory, error), error);
  if (error) return;  // the file system's own error comes when writing, with the path
  for (const char* file : {"telemetry.csv", "metrics.json", "run.json", "scenario.yaml", "golden_check.json", "model"}) {
    const fs::path own = run / file;
    const auto [end, unused] = std::mismatch(own.begin(), own.end(), target.begin(), target.end());
    if (end == own.end()) {
      throw Error(option + " " + path + ": that is the run directory's own " + file +
                  (std::string(file) == "model" ? "/ (the copy of the model the run used)" : "") +
                  ": write the output elsewhere");
    }
  }
}

void require_parent_directory(const std::string& option, const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent)) {
    throw Error(option + " " + path + ": no directory '" + parent.string() + "' to write it in");
  }
}

}  // namespace cartpole
