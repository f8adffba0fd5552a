#include "src/io/json_file.h"

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cartpole/core/error.h"
#include "src/core/input_file.h"

namespace cartpole {

nlohmann::ordered_json parse_json_text(const std::string& text, const std::string& path) {
  using Json = nlohmann::ordered_json;
  using Event = Json::parse_event_t;
  // The keys seen in each open object, innermost last: a key given twice would silently keep the
  // second value (nlohmann's choice), so it is an error naming the key's path.
  struct OpenObject {
    std::string path;
    std::set<std::string> keys;
    std::string last_key;
  };
  std::vector<OpenObject> objects;
  const Json::parser_callback_t check = [&path, &objects](int depth, Event event, Json& parsed) {
    if (depth > kMaxJsonDepth && (event == Event::object_start || event == Event::array_start)) {
      throw Error(path + ": nested more than " + std::to_string(kMaxJsonDepth) + " levels deep (the JSON of a run or a golden nests a few)");
    }
    if (event == Event::object_start) {
      std::string inner = objects.empty() ? "" : objects.back().path;
      if (!objects.empty()) inner += (inner.empty() ? "" : ".") + objects.back().last_key;
      objects.push_back({inner, {}, {}});
    } else if (event == Event::object_end && !objects.empty()) {
      objects.pop_back();
    } else if (event == Event::key && !objects.empty() && parsed.is_string()) {
      OpenObject& object = objects.back();
      const std::string key = parsed.get<std::string>();
      if (!object.keys.insert(key).second) {
        throw Error(path + ": key '" + (object.path.empty() ? "" : object.path + ".") + key +
                    "' appears twice in its object (the second value would silently replace the first)");
      }
      object.last_key = key;
    }
    return true;
  };
  try {
    return Json::parse(text, check);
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
