#include "src/app/argument_checks.h"

#include <algorithm>
#include <filesystem>

#include "cartpole/core/error.h"

namespace cartpole {

CLI::Validator non_empty_path() {
  return CLI::Validator(
      [](const std::string& value) {
        return value.empty() ? std::string("expected a path, got an empty one") : std::string();
      },
      "PATH");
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
