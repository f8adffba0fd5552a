base: base.yaml
seed: 1
pass:
  metrics:
    theta_peak: {max: 0.3}
