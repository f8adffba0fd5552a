#include "cartpole/io/json_file.h"

#include <fstream>
#include <sstream>

#include "cartpole/core/error.h"
#include "cartpole/core/input_file.h"

namespace cartpole {

nlohmann::ordered_json parse_json_text(const std::string& text, const std::string& path) {
  using Json = nlohmann::ordered_json;
  const Json::parser_callback_t limit_depth = [&path](int depth, Json::parse_event_t event, Json&) {
    if (depth > kMaxJsonDepth && (event == Json::parse_event_t::object_start || event == Json::parse_event_t::array_start)) {
      throw Error(path + ": nested more than " + std::to_string(kMaxJsonDepth) + " levels deep (the JSON of a run or a golden nests a few)");
    }
    return true;
  };
  try {
    return Json::parse(text, limit_depth);
  } catch (const nlohmann::ordered_json::parse_error& e) {
    throw Error(path + ": not valid JSON: " + e.what());
  } catch (const nlohmann::ordered_json::out_of_range& e) {
    // Valid JSON, but a number beyond a double's range (e.g. 1e400): nlohmann reports it apart.
    throw Error(path + ": a number does not fit a double (|x| < 1.8e308): " + e.what());
  }
}

nlohmann::ordered_json read_json_file(const std::string& path, const std::string& what) {
  return parse_json_text(read_input_file(path, what), path);
}

}  // namespace cartpole
