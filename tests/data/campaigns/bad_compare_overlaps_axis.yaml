# compare replaces the whole controller, so the q_theta the compare rows record never ran.
base: short_lqr_scenario.yaml
seed: 1
vary:
  - key: controller.q_theta
    values: [50, 100]
compare:
  controller: {type: pd, rate_hz: 500}
