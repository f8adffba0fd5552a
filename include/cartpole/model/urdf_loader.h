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
// cart or a link welded to it, and any links welded (fixed joints) to the cart or pole, massless
// or not: their mass joins that body. Joint origins and inertial origins may carry offsets and
// rotations (the inertia is rotated into the link frame); axes are normalized; zero inertia (a
// point mass, a sliding-only cart) is accepted; <dynamics damping friction> are the joint's
// viscous damping and Coulomb friction. Refused: extra moving joints, a cart or pole body with no
// <inertial> anywhere, negative masses, inertias that are not positive semi-definite or break the
// triangle inequality, zero axes, negative damping or friction, and whatever derive_cart_pole()
// finds unphysical (no upright, a pole the cart cannot move, a singular mass matrix).
ModelDescription load_model(const std::string& urdf_path, const ModelLoadOptions& options = {});

}  // namespace cartpole
