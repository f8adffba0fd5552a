base: short_lqr_scenario.yaml
seed: 1
pass:
  metrics:
    theta_rms: {min: 0.2, max: 0.1}
