# The base scenario of the campaign tests: LQR on Table 1 for 1 s, with sensor noise so the run's
# seed matters.
name: short_lqr
model: ../../../models/cartpole.urdf
plant: {engine: analytic, dt: 0.001}
initial_state: {theta: 0.1}
duration: 1.0
seed: 1
controller: {type: lqr, rate_hz: 500}
sensors:
  theta: {noise_std: 1.0e-4}
