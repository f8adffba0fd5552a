#include "src/app/override_files.h"

#include <yaml-cpp/yaml.h>

#include "cartpole/core/error.h"
#include "src/config/yaml_reader.h"

namespace cartpole {
namespace {

// The last key of a path "a.b[2].c": "c" ("" when it ends in an index).
std::string last_key(const std::string& path) {
  const size_t dot = path.find_last_of(".]");
  const std::string last = dot == std::string::npos ? path : path.substr(dot + 1);
  return last.find('[') == std::string::npos ? last : "";
}

}  // namespace

std::vector<std::string> expand_override_files(const std::vector<std::string>& assignments) {
  std::vector<std::string> expanded;
  for (const std::string& assignment : assignments) {
    const size_t eq = assignment.find('=');
    if (eq == std::string::npos || eq + 1 >= assignment.size() || assignment[eq + 1] != '@') {
      expanded.push_back(assignment);
      continue;
    }
    const std::string key = assignment.substr(0, eq), path = assignment.substr(eq + 2);
    const std::string where = "--set " + assignment;
    if (path.empty()) throw Error(where + ": expected a file name after '@'");
    YAML::Node document;
    try {
      // The scenario's own checks: a regular file of at most 64 MiB, UTF-8, one document, no
      // duplicate keys, a mapping at the top.
      document = load_yaml_mapping_file(path, "--set value");
    } catch (const Error& e) {
      throw Error(where + ": " + e.what());
    }
    const std::string name = last_key(key);
    YAML::Node value = document;
    if (document.size() == 1 && !name.empty() && document[name].IsDefined()) value = document[name];
    // On one line, in flow style: the value goes back on a command line (run.json, reproduce
    // commands, Slurm scripts) as the plain key=value the library applies.
    YAML::Emitter out;
    out.SetMapFormat(YAML::Flow);
    out.SetSeqFormat(YAML::Flow);
    out << value;
    expanded.push_back(key + "=" + out.c_str());
  }
  return expanded;
}

}  // namespace cartpole
