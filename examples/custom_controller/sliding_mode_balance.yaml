# The example's own controller: `sliding_mode` is not a cartpole type; examples/custom_controller
# registers it before loading this file. Balances the Table 1 plant on Bullet from theta0 = 0.2 rad.
# The model path is relative to this file (the repository's models/); the example's --model
# option names another, e.g. an installed <prefix>/share/cartpole/models/cartpole.urdf.
name: sliding_mode_balance
description: sliding-mode balancing (example controller), Table 1 plant, theta0 = 0.2 rad, 15 s
model: ../../models/cartpole.urdf
plant: {engine: bullet, integrator: rk4, dt: 0.001}
gravity: 9.8
initial_state: {x: 0.0, x_dot: 0.0, theta: 0.2, theta_dot: 0.0}
duration: 15.0
seed: 1
controller:
  type: sliding_mode
  rate_hz: 1000
  lambda: 5
  reaching_gain: 10
  switching_gain: 3
  boundary_layer: 0.1
  k_x: 1.5
  k_x_dot: 4.0
