// Signal types shared by the plant side and the controller side. This header is the only part of
// the simulator that the controllers library may include (see controllers/CMakeLists.txt).
// Units: SI and radians. theta is the pole angle from upright, positive when the pole leans toward
// +x; x is the cart position along +x; force is along +x.
#pragma once

namespace cartpole {

// The state of the two joints: cart position/velocity and pole angle/angular velocity.
struct JointState {
  double x = 0.0;          // m
  double x_dot = 0.0;      // m/s
  double theta = 0.0;      // rad
  double theta_dot = 0.0;  // rad/s
};

// What the sensors report at time t. A controller sees this and nothing else.
struct SensedState {
  double t = 0.0;          // s, simulation time of the sample
  double x = 0.0;          // m
  double x_dot = 0.0;      // m/s
  double theta = 0.0;      // rad
  double theta_dot = 0.0;  // rad/s
};

}  // namespace cartpole
