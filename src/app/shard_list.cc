#include "src/app/shard_list.h"

#include "cartpole/core/error.h"
#include "src/core/input_file.h"
#include "src/core/shell_words.h"

namespace cartpole {

std::vector<std::string> read_shard_list(const std::string& file) {
  const std::string text = read_input_file(file, "shard list");
  std::vector<std::string> directories;
  size_t start = 0;
  for (int line = 1; start < text.size(); ++line) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string path = text.substr(start, end - start);
    start = end + 1;
    if (path.empty()) continue;
    if (const std::string problem = control_character_problem(path); !problem.empty()) {
      throw Error(file + ":" + std::to_string(line) + ": expected a shard directory on one line; the line " + problem);
    }
    directories.push_back(path);
  }
  if (directories.empty()) throw Error(file + ": --shard-list: expected shard directories, one a line, got none");
  return directories;
}

}  // namespace cartpole
