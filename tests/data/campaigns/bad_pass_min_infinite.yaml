base: short_lqr_scenario.yaml
seed: 1
pass:
  metrics:
    cart_x_final: {min: .inf}
