# A 3 x 2 grid with 4 random draws per point (24 runs per configuration) and a paired LQR variant.
name: grid_and_draws
description: campaign tests (tests/campaign/)
base: short_lqr_scenario.yaml
seed: 11
vary:
  - key: model_overrides.links.pole.mass
    linspace: {start: 0.1, stop: 0.3, count: 3}
  - key: initial_state.theta
    values: [0.1, 0.6]
  - key: sensors.theta.noise_std
    uniform: {low: 0.0, high: 1.0e-3}
  - key: initial_state.x
    choice: [-0.1, 0.0, 0.1]
samples: 4
pass:
  status: [completed]
  metrics:
    theta_peak_abs: {max: 0.5}
compare:
  controller: {type: pd, rate_hz: 500}
