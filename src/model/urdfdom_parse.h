// urdfdom's parser with its console_bridge messages captured instead of printed on stderr, so the
// loader can put them into its error message.
#pragma once

#include <memory>
#include <string>
#include <urdf_model/model.h>
#include <vector>

namespace cartpole {

struct UrdfdomParse {
  std::shared_ptr<urdf::ModelInterface> model;  // nullptr when urdfdom refused the file
  std::vector<std::string> errors;      // console_bridge messages at error level
  std::vector<std::string> warnings;    // ... at warning level

  // urdfdom can log an error and still return a model (e.g. mass="abc" read as 0): both count.
  bool ok() const { return model != nullptr && errors.empty(); }
};

UrdfdomParse parse_with_urdfdom(const std::string& xml_text);

}  // namespace cartpole
