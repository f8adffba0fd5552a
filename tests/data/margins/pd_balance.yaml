# PD on theta and x (a linear state-feedback law) on the closed-form Table 1 plant, from a small
# angle: the margins tests' second linear controller (tests/margins/).
name: pd_balance
description: PD full-state feedback, Table 1 plant, theta0 = 0.02 rad, 3 s
model: ../../../models/cartpole.urdf
plant: {engine: analytic, integrator: rk4, dt: 0.001}
gravity: 9.8
initial_state: {x: 0.0, x_dot: 0.0, theta: 0.02, theta_dot: 0.0}
duration: 3.0
seed: 1
controller:
  type: pd
  rate_hz: 500
  kp_theta: 40
  kd_theta: 4
  kp_x: 1
  kd_x: 2
