// Reading a JSON document from a file, with the errors every reader of run directories and
// goldens gives: the path, and what was expected there.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace cartpole {

// Every document this tool reads nests a few levels; deeper ones are refused before the parser
// (and every later walk of the tree) recurses deep enough to run out of stack.
inline constexpr int kMaxJsonDepth = 64;

// Parses `text` read from `path`. Throws cartpole::Error "<path>: not valid JSON: ...", "<path>:
// nested more than 64 levels deep" or "<path>: a number does not fit a double".
nlohmann::ordered_json parse_json_text(const std::string& text, const std::string& path);

// Throws cartpole::Error "<path>: cannot open <what>: ..." (core/input_file.h) or as
// parse_json_text does.
nlohmann::ordered_json read_json_file(const std::string& path, const std::string& what = "a JSON file");

}  // namespace cartpole
