base: short_lqr_scenario.yaml
seed: 1
sampels: 10
