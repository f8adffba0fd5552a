// The cart-pole reduced to the world-frame quantities its equations of motion need, and the
// model's own forward kinematics (link poses from the joint state). Both plants and the renderer
// use these; nothing here depends on a physics engine.
//
// World frame W = the base link's frame. The cart translates along the unit direction e_W; the
// pole rotates about the unit axis a_W through its pivot. x is the cart joint coordinate (zero at
// the URDF's reference configuration); theta is the pole angle from upright (the model's
// PoleAngleConvention), and a_W is signed so that +theta leans the pole toward +e_W.
#pragma once

#include <Eigen/Geometry>

#include "cartpole/core/signals.h"
#include "cartpole/model/model_description.h"

namespace cartpole {

struct CartPoleGeometry {
  double cart_mass = 0.0;                                  // M, kg
  double pole_mass = 0.0;                                  // m, kg
  Eigen::Vector3d e_W = Eigen::Vector3d::UnitX();          // cart direction (unit)
  Eigen::Vector3d a_W = Eigen::Vector3d::UnitY();          // pole axis (unit)
  Eigen::Vector3d p_W_pivot0 = Eigen::Vector3d::Zero();    // pivot at x = 0, m
  Eigen::Matrix3d R_W_cart = Eigen::Matrix3d::Identity();  // cart frame orientation (constant)
  Eigen::Vector3d p_W_cart0 = Eigen::Vector3d::Zero();     // cart frame origin at x = 0, m
  Eigen::Matrix3d R_W_pole0 = Eigen::Matrix3d::Identity(); // pole frame orientation at theta = 0 (upright)
  Eigen::Vector3d p_P_com = Eigen::Vector3d::Zero();       // pole COM in the pole frame, m
  Eigen::Matrix3d I_P_com = Eigen::Matrix3d::Zero();       // pole inertia about its COM, pole axes

  // Pole COM relative to the pivot, in world, at theta.
  Eigen::Vector3d r_W_com(double theta) const;
  // Pole inertia about the axis a_W through the pole COM (constant), kg·m².
  double pole_inertia_about_axis_at_com() const;
  // Distance from the pole COM to the pole axis (constant), m.
  double com_distance_from_axis() const;

  // Forward kinematics: link frames in world for a joint state.
  Eigen::Isometry3d X_W_cart(double x) const;
  Eigen::Isometry3d X_W_pole(double x, double theta) const;

  // The cart-pole of the paper's Table 1 (M = 0.5 kg, m = 0.2 kg, uniform rod of length 1 m,
  // cart along +x, pole about +y, pivot at the world origin). For controller tests that need a
  // closed-form plant without a URDF; the URDF models/cartpole.urdf describes the same plant.
  static CartPoleGeometry paper_table1();
};

// Reduces a validated model description to its cart-pole geometry.
CartPoleGeometry geometry_from_model(const ModelDescription& model);

// Pose of any link of the model at a joint state (theta from upright): base-chain links are fixed,
// the cart and pole (and the links welded to them) move. Used by the renderer and the plants.
Eigen::Isometry3d link_pose_in_world(const ModelDescription& model, int link, const JointState& q);
// The same at the joints' own coordinates (the URDF's q, as an engine stores them).
Eigen::Isometry3d link_pose_at_joint_positions(const ModelDescription& model, int link,
                                               double cart_position, double pole_joint_angle);

}  // namespace cartpole
