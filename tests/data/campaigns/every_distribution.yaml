# One axis of each built-in distribution (3 draws): their draws are pinned by
# tests/campaign/distribution_registry_test.cc, so that a change to how a distribution draws shows.
name: every_distribution
description: campaign tests (tests/campaign/)
base: short_lqr_scenario.yaml
seed: 5
vary:
  - key: initial_state.theta
    uniform: {low: -0.1, high: 0.2}
  - key: sensors.theta.noise_std
    lognormal: {mu: -8.0, sigma: 0.5}
  - key: initial_state.x
    normal: {mean: 0.05, std: 0.02}
  - key: model_overrides.links.pole.mass
    choice: [0.1, 0.15, 0.2]
samples: 3
pass:
  status: [completed]
