# |theta| peaks are never negative: no run meets max -0.1.
base: short_lqr_scenario.yaml
seed: 1
pass:
  metrics:
    theta_peak_abs: {max: -0.1}
