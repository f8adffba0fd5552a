// The plant interface: the true rigid-body system. Inputs arrive on separate channels each physics
// step (MuJoCo's ctrl / qfrc_applied / xfrc_applied split): the actuation (cart force) and the
// external disturbances (forces at points, link torques, a pole joint torque), never mixed.
// A plant's outputs go to sensors, telemetry and rendering, never directly to a controller.
#pragma once

#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "cartpole/core/signals.h"
#include "cartpole/plant/joint_dynamics.h"

namespace cartpole {

enum class Frame { world, link };

// A force applied at a point of a link. Point and force each in world or link frame.
struct PointForce {
  int link = -1;  // index into ModelDescription::links
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // N
  Frame force_frame = Frame::world;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // m
  Frame point_frame = Frame::link;
};

// A pure torque on a link.
struct LinkTorque {
  int link = -1;
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // N·m
  Frame frame = Frame::world;
};

// Everything applied to the plant during one physics step (held constant over the step).
struct PlantInput {
  double cart_force = 0.0;         // N, actuation: generalized force on the cart joint (+ along +x)
  double pole_joint_torque = 0.0;  // N·m, generalized force on the pole joint (disturbance)
  std::vector<PointForce> point_forces;  // disturbances
  std::vector<LinkTorque> link_torques;  // disturbances
};

class Plant {
 public:
  virtual ~Plant() = default;

  virtual std::string name() const = 0;
  virtual double dt() const = 0;  // s, the fixed physics step
  virtual double time() const = 0;

  virtual void set_state(const JointState& state) = 0;  // also resets time to 0
  virtual JointState state() const = 0;
  // Advances by dt() with the input held constant over the step.
  virtual void step(const PlantInput& input) = 0;

  // Generalized accelerations (x_ddot, theta_ddot) at a state under an input, without stepping:
  // the rigid body alone (no joint damping or friction, no limits).
  virtual Eigen::Vector2d accelerations(const JointState& state, const PlantInput& input) = 0;
  // The joints' damping and friction forces and stuck flags at the current state (all zero for a
  // model without <dynamics>). Inputs, not these, are what PlantInput carries.
  virtual JointDynamicsForces joint_dynamics_forces() const = 0;
  // Joint-space mass matrix at a state, coordinates (x, theta).
  virtual Eigen::Matrix2d mass_matrix(const JointState& state) = 0;
  // Pose of a link in the world frame at the current state.
  virtual Eigen::Isometry3d link_pose(int link) const = 0;
  // Kinetic plus potential energy at the current state (potential zero at x = 0, theta = 0), J.
  // Joint damping and friction dissipate it.
  virtual double total_energy() const = 0;
  // The largest joint speed the engine represents (m/s, rad/s): an engine that clamps velocities
  // (Bullet) returns its clamp, and a state at it is no longer physics. Infinity: no clamp.
  virtual double velocity_limit() const { return std::numeric_limits<double>::infinity(); }
};

}  // namespace cartpole
