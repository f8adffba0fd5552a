# The example's own disturbance: `pivot_torque` is not a cartpole kind; examples/custom_disturbance
# registers it before compiling this file. LQR balances the Table 1 plant on Bullet while a 0.5 N·m
# torque on the pole joint acts from 2 s to 4 s. The model path is relative to this file; the
# example's --model option names another (an installed <prefix>/share/cartpole/models/cartpole.urdf).
name: pivot_torque_push
description: LQR on the Table 1 plant, a 0.5 N*m pivot torque from 2 s to 4 s, 8 s
model: ../../models/cartpole.urdf
plant: {engine: bullet, integrator: rk4, dt: 0.001}
initial_state: {x: 0.0, x_dot: 0.0, theta: 0.0, theta_dot: 0.0}
duration: 8.0
seed: 1
controller: {type: lqr, rate_hz: 1000}
disturbances:
  - kind: pivot_torque
    label: push
    torque: 0.5
    windows: [[2.0, 4.0]]
