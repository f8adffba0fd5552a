# Each loads alone, but every compare run is a PD controller given an LQR weight.
base: short_lqr_scenario.yaml
seed: 1
vary:
  - key: controller.q_theta
    values: [50, 100]
compare:
  controller.type: pd
