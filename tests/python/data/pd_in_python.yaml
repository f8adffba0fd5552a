# pd_noisy.yaml with its PD written in Python (pd_in_python.py beside this file), for the
# `cartpole` command's embedded interpreter (controller type python).
name: pd_noisy
description: PD through noisy, delayed sensors and a saturating motor, for the Python module's tests
model: ../../../models/cartpole.urdf
plant: {engine: bullet, integrator: rk4, dt: 0.001}
initial_state: {x: 0.0, x_dot: 0.0, theta: 0.1, theta_dot: 0.0}
duration: 1.0
seed: 3
controller:
  type: python
  rate_hz: 500
  module: pd_in_python
  class: PdInPython
  kp_theta: 40.0
  kd_theta: 4.0
  kp_x: 1
  kd_x: 2
sensors:
  theta: {noise_std: 0.001, delay: 0.002}
  x: {noise_std: 0.0005}
actuator: {force_limit: 8.0}
disturbances:
  - kind: paper_phi
    label: phi
    phi: 2.0
    windows: [[0.3, 0.5]]
