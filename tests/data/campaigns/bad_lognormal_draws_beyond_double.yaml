base: short_lqr_scenario.yaml
seed: 1
vary:
  - key: model_overrides.links.pole.mass
    lognormal: {mu: 700, sigma: 2}
samples: 4
