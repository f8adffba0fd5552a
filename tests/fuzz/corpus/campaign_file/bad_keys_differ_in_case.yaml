base: short_lqr_scenario.yaml
seed: 1
vary:
  - key: model_overrides.links.pole.mass
    values: [0.1, 0.2]
  - key: model_overrides.links.Pole.mass
    values: [0.3]
