// How the model's cart and pole become the two links of a Featherstone multibody (Bullet's
// btMultiBody conventions), in Eigen types only, so the mapping is testable without the engine.
//
// Bullet places each link frame at the link's centre of mass with principal axes (it stores a
// diagonal inertia). A URDF link frame is neither, and its inertia may be rotated or non-diagonal,
// so each moving link L gets a body frame B: origin at the COM, axes the eigenvectors of the
// inertia (Eigen::SelfAdjointEigenSolver). The fixed base is Bullet's base, its frame = world W.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "cartpole/model/model_description.h"

namespace cartpole {


struct FeatherstoneLink {
  double mass = 0.0;                                         // kg
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();  // kg·m², inertia about the COM in B
  Eigen::Isometry3d X_LB = Eigen::Isometry3d::Identity();    // body frame B in the URDF link frame L
  // Rotates parent-body-frame coordinates into this body frame, at joint coordinate 0.
  Eigen::Quaterniond rot_parent_to_this = Eigen::Quaterniond::Identity();
  Eigen::Vector3d joint_axis_B = Eigen::Vector3d::UnitX();   // unit, in this body frame
  Eigen::Vector3d parent_com_to_pivot = Eigen::Vector3d::Zero();  // m, in the parent body frame
  Eigen::Vector3d pivot_to_com_B = Eigen::Vector3d::Zero();       // m, in this body frame
};

struct JointRange {
  double lower = 0.0;  // m or rad, joint coordinate
  double upper = 0.0;
};

struct FeatherstoneLayout {
  FeatherstoneLink cart;  // multibody link 0, prismatic joint, parent = the fixed base
  FeatherstoneLink pole;  // multibody link 1, revolute joint, parent = the cart
  std::optional<JointRange> track_limits;  // cart joint, present when the rail is finite
  std::optional<JointRange> pole_limits;   // pole joint, present for a limited revolute joint
};

// Body frame of a link's inertial: origin at the COM, right-handed principal axes.
// Returns X_LB and the principal moments.
struct PrincipalFrame {
  Eigen::Isometry3d X_LB = Eigen::Isometry3d::Identity();
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();
};
PrincipalFrame principal_frame(const Inertial& inertial);

// Throws cartpole::Error (naming the file, link or joint, what was expected and what was found)
// when the model is not a cart-pole the multibody can represent.
FeatherstoneLayout featherstone_layout(const ModelDescription& model);

}  // namespace cartpole
