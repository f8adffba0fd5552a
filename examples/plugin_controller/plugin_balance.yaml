# The example C plugin (linear_feedback_plugin.c) balancing the Bullet plant from theta0 = 0.1 rad.
# Build the plugin first (see CMakeLists.txt beside this file); `library` is relative to this file.
# Gains: closed-loop poles of the linearized Table 1 cart-pole at -2, -2.5, -3, -3.5 rad/s.
name: plugin_balance
description: linear state feedback from a C plugin, Table 1 plant, theta0 = 0.1 rad, 10 s
model: ../../models/cartpole.urdf
plant: {engine: bullet, integrator: rk4, dt: 0.001}
gravity: 9.8
initial_state: {x: 0.0, x_dot: 0.0, theta: 0.1, theta_dot: 0.0}
duration: 10.0
seed: 1
controller:
  type: plugin
  rate_hz: 1000
  library: build/liblinear_feedback_plugin.so
  k_x: 1.964
  k_x_dot: 2.984
  k_theta: 24.58
  k_theta_dot: 6.023
