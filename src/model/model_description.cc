#include "cartpole/model/model_description.h"

#include <cmath>
#include <limits>

namespace cartpole {

const char* to_string(JointType type) {
  switch (type) {
    case JointType::fixed: return "fixed";
    case JointType::prismatic: return "prismatic";
    case JointType::revolute: return "revolute";
    case JointType::continuous: return "continuous";
  }
  return "?";
}

double ModelDescription::track_lower() const {
  const std::optional<JointLimits>& limits = cart_joint_description().limits;
  return limits && std::abs(limits->lower) < kUnboundedJointLimit ? limits->lower
                                                                  : -std::numeric_limits<double>::infinity();
}

double ModelDescription::track_upper() const {
  const std::optional<JointLimits>& limits = cart_joint_description().limits;
  return limits && std::abs(limits->upper) < kUnboundedJointLimit ? limits->upper
                                                                  : std::numeric_limits<double>::infinity();
}

int ModelDescription::find_link(const std::string& link_name) const {
  for (size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link_name) return static_cast<int>(i);
  }
  return -1;
}

int ModelDescription::body_of_link(int link) const {
  for (;;) {
    if (link == cart_link || link == pole_link || link == base_link) return link;
    int parent = -1;
    for (const Joint& joint : joints) {
      if (joint.child == link) parent = joint.parent;
    }
    if (parent < 0) return base_link;
    link = parent;
  }
}

}  // namespace cartpole
