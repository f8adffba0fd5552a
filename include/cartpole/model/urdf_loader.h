// Loads a cart-pole URDF into a validated ModelDescription. urdfdom parses; a tinyxml2 pre-scan
// (urdf_source_map.h) supplies line numbers and the raw text urdfdom drops; this loader checks
// everything the plants rely on and refuses the rest with a cartpole::Error of the form
// "models/x.urdf:23: joint 'hinge': axis must be non-zero (got 0 0 0)".
#pragma once

#include <string>

#include "cartpole/model/model_description.h"

namespace cartpole {

struct ModelLoadOptions {
  std::string cart_joint_name;  // the prismatic cart joint; empty = find it by structure
  std::string pole_joint_name;  // the revolute/continuous pole joint; empty = find it by structure
};

// Supported: a fixed base (the root link, massless or not, plus links fixed to it), one prismatic
// cart joint whose parent is in the base, one revolute/continuous pole joint whose parent is the
// cart. Joint origins and inertial origins may carry offsets and rotations (the inertia is
// rotated into the link frame); axes are normalized. Refused: anything else (extra moving joints,
// links fixed to the cart or pole, moving links without <inertial>, non-positive masses, inertias
// that are not positive definite or break the triangle inequality, zero axes, joint damping or
// friction, which the plants do not model).
ModelDescription load_model(const std::string& urdf_path, const ModelLoadOptions& options = {});

}  // namespace cartpole
