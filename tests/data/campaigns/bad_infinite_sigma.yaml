base: short_lqr_scenario.yaml
seed: 1
vary:
  - key: model_overrides.links.pole.mass
    lognormal: {mu: -1.6, sigma: .inf}
samples: 4
