# A campaign drawing from `triangular`, a distribution only tests/campaign/distribution_registry_test.cc
# registers: that a new distribution needs nothing of the campaign code besides its registration.
name: test_distribution
description: campaign tests (tests/campaign/)
base: short_lqr_scenario.yaml
seed: 3
vary:
  - key: initial_state.theta
    values: [0.1, 0.2]
  - key: sensors.theta.noise_std
    triangular: {low: 0.0, mode: 2.0e-4, high: 1.0e-3}
samples: 2000
