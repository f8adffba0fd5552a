base: base.yaml
seed: 1
pass:
  status: [complete]
