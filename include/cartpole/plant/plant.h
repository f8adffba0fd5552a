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

// The plant's state between two steps (part of a RunState). `coordinates` are the engine's own
// (for Bullet its raw joint positions and velocities, whose conversion to θ does not round-trip bit
// for bit), so restore() reproduces the engine exactly; `state` is the same state as JointState.
struct PlantSnapshot {
  std::string engine;               // Plant::name() of the plant it was taken from
  JointState state;                 // x, ẋ, θ, θ̇
  std::vector<double> coordinates;  // engine coordinates, in the engine's order
  double time = 0.0;                // s, the plant's own clock
  JointDynamicsForces joint_forces;  // as last computed (the tape records them every step)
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

  // Snapshots (RunState): everything the next steps depend on; restore() of it on a plant of the
  // same engine, model and settings makes every later step bit-identical. An engine that cannot
  // keeps the defaults: can_snapshot() false, the other two throw cartpole::Error saying so.
  // restore() throws cartpole::Error for a snapshot of another engine or of the wrong size.
  virtual bool can_snapshot() const { return false; }
  virtual PlantSnapshot snapshot() const;
  virtual void restore(const PlantSnapshot& snapshot);
};

// For restore(): throws cartpole::Error unless the snapshot is of `engine` with `coordinates` values.
void check_snapshot_engine(const PlantSnapshot& snapshot, const std::string& engine, size_t coordinates);

}  // namespace cartpole
