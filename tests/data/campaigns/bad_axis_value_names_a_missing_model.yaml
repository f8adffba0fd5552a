# The first model loads; the second, which half the runs would read, does not exist.
base: short_lqr_scenario.yaml
seed: 1
vary:
  - key: model
    values: [../../../models/cartpole.urdf, no_such_model.urdf]
