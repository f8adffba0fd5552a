base: base.yaml
seed: 1
vary:
  - key: controller.q_thetaa
    values: [1, 2]
