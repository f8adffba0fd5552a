base: short_lqr_scenario.yaml
seed: 1
vary:
  - key: controller.q_thetaa
    values: [1, 2]
