// --set editing: one "dotted.key[2].path=value" assignment applied to a parsed YAML tree. The
// scenario reader applies the command line's overrides with it, and a campaign its runs' overrides.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace cartpole {

// Applies `assignment` to `root` (the value parsed as YAML, or taken as a string when it is not
// YAML); returns the normalized key path ("controller.k[2]"). A missing mapping on the path is
// created, a missing list entry is not. Throws cartpole::Error "<file>: --set <assignment>: ..."
// for a malformed path, an empty value or a path through a value.
std::string apply_override(YAML::Node root, const std::string& file, const std::string& assignment);

}  // namespace cartpole
