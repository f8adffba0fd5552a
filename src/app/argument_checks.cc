#include "src/app/argument_checks.h"

#include <filesystem>

#include "cartpole/core/error.h"

namespace cartpole {

void require_directories(const std::string& option, const std::vector<std::string>& paths) {
  for (const std::string& path : paths) {
    if (!std::filesystem::is_directory(path)) {
      throw Error(option + " " + path + ": " +
                  (std::filesystem::exists(path) ? "not a directory" : "no such directory"));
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
