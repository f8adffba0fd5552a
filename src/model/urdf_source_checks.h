// Checks made on the URDF's text, before urdfdom reads it: urdfdom either accepts these defects
// silently (mass="abc" or "nan" becomes 0, a floating joint loads) or refuses them without a line
// number. Each failure throws cartpole::Error "file:line: link|joint 'name': expected, found".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "src/model/urdf_source_map.h"

namespace cartpole {

// Parses whitespace-separated finite numbers; nullopt unless the text holds exactly `count` of
// them ("nan", "inf", "1.5x" and "" are refused).
std::optional<std::vector<double>> parse_finite_numbers(const std::string& text, size_t count);

// Throws on the first defect found: missing or duplicate names, non-numeric or non-finite numbers
// in the attributes the model uses, unsupported or unknown joint types, joints naming links that
// do not exist, prismatic/revolute joints without <limit lower upper>.
void check_urdf_source(const UrdfSourceMap& source);

}  // namespace cartpole
