base: base.yaml
seed: 1
sampels: 10
