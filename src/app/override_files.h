// `--set key=@FILE`: a value too large for the command line, read from a YAML file, e.g.
// `cartpole run s.yaml --set model_overrides=@identified.yaml`. Expanded here, where the command
// line is read, into the plain `key=<the value as YAML text>` the library applies: so a run's
// scenario.yaml, a campaign's identity and a reproduce command hold the value itself, never a
// path whose file could change afterwards.
#pragma once

#include <string>
#include <vector>

namespace cartpole {

// Each assignment whose value starts with '@' gets the YAML of that file in its place. The file is
// a mapping; its value is that of the file's one top-level key when that key is the assignment's
// last key (identified.yaml's `model_overrides:`; `disturbances: [...]` for a list), else the
// whole mapping. Other assignments are returned unchanged. Throws cartpole::Error
// "--set <assignment>: <file>[:<line>]: ..." for a file that cannot be read, is not YAML, or is
// not a mapping.
std::vector<std::string> expand_override_files(const std::vector<std::string>& assignments);

}  // namespace cartpole
