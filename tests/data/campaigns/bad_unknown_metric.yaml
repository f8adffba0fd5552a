base: short_lqr_scenario.yaml
seed: 1
pass:
  metrics:
    theta_peak: {max: 0.3}
