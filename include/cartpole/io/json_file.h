// Reading a JSON document from a file, with the errors every reader of run directories and
// goldens gives: the path, and what was expected there.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace cartpole {

// Throws cartpole::Error "<path>: cannot open (expected <what>)" or "<path>: not valid JSON: ...".
nlohmann::ordered_json read_json_file(const std::string& path, const std::string& what = "a JSON file");

}  // namespace cartpole
