# The Python tests' scenario: PD on the Bullet plant, 1 s, a 500 Hz loop (two physics steps per
# update), noisy and delayed sensors (so a seed matters), a saturating motor and a disturbance.
name: pd_noisy
description: PD through noisy, delayed sensors and a saturating motor, for the Python module's tests
model: ../../../models/cartpole.urdf
plant: {engine: bullet, integrator: rk4, dt: 0.001}
initial_state: {x: 0.0, x_dot: 0.0, theta: 0.1, theta_dot: 0.0}
duration: 1.0
seed: 3
controller: {type: pd, rate_hz: 500, kp_theta: 40.0, kd_theta: 4.0, kp_x: 1.0, kd_x: 2.0}
sensors:
  theta: {noise_std: 0.001, delay: 0.002}
  x: {noise_std: 0.0005}
actuator: {force_limit: 8.0}
disturbances:
  - kind: paper_phi
    label: phi
    phi: 2.0
    windows: [[0.3, 0.5]]
