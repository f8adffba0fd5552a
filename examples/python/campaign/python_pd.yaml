# The campaign example's scenario: the Table 1 cart-pole on the Bullet plant, balanced by the
# Python PD of balancing_pd.py (beside this file), through slightly noisy sensors and a 10 N motor.
name: python_pd
description: a PD written in Python balancing the Bullet cart-pole, for examples/python/python_pd_campaign.py
model: ../../../models/cartpole.urdf
plant: {engine: bullet, integrator: rk4, dt: 0.001}
initial_state: {x: 0.0, x_dot: 0.0, theta: 0.1, theta_dot: 0.0}
duration: 2.0
seed: 7
controller:
  type: python
  rate_hz: 500
  module: balancing_pd
  class: BalancingPd
  kp_theta: 40.0
  kd_theta: 4.0
  kp_x: 1.0
  kd_x: 2.0
sensors:
  theta: {noise_std: 0.001}
actuator: {force_limit: 10.0}
