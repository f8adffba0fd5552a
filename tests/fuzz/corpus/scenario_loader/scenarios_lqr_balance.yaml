# Baseline: LQR (continuous-time design on the linearized Table 1 model) balancing the Bullet
# plant from theta0 = 0.2 rad. Unlike PCT-RBFN it also regulates the cart back to x = 0.
name: lqr_balance
description: LQR full-state feedback, Table 1 plant, theta0 = 0.2 rad, 10 s
model: ../models/cartpole.urdf
plant: {engine: bullet, integrator: rk4, dt: 0.001}
gravity: 9.8
initial_state: {x: 0.0, x_dot: 0.0, theta: 0.2, theta_dot: 0.0}
duration: 10.0
seed: 1
controller:
  type: lqr
  rate_hz: 1000
  design: continuous
  q_x: 10
  q_x_dot: 1
  q_theta: 100
  q_theta_dot: 1
  r: 1
