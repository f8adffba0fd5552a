#include "cartpole/io/json_file.h"

#include <fstream>
#include <sstream>

#include "cartpole/core/error.h"
#include "cartpole/core/input_file.h"

namespace cartpole {

nlohmann::ordered_json read_json_file(const std::string& path, const std::string& what) {
  const std::string text = read_input_file(path, what);
  try {
    return nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::ordered_json::parse_error& e) {
    throw Error(path + ": not valid JSON: " + e.what());
  } catch (const nlohmann::ordered_json::out_of_range& e) {
    // Valid JSON, but a number beyond a double's range (e.g. 1e400): nlohmann reports it apart.
    throw Error(path + ": a number does not fit a double (|x| < 1.8e308): " + e.what());
  }
}

}  // namespace cartpole
