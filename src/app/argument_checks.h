// Checks of command-line arguments that name files and directories, made before any work starts
// so that a typo costs nothing: "--package-path no/such/dir: not a directory".
#pragma once

#include <string>
#include <vector>

namespace cartpole {

// Each path must be an existing directory; throws cartpole::Error naming the option.
void require_directories(const std::string& option, const std::vector<std::string>& paths);

// The directory `path` would be written in must exist (the tool creates run directories, not
// the places other outputs are asked to go).
void require_parent_directory(const std::string& option, const std::string& path);

}  // namespace cartpole
