# A Python controller (pd_in_python.yaml's) under a campaign: 6 draws of the initial angle and the
# derivative gain, run by the `cartpole` command's embedded interpreter.
name: python_pd_campaign
description: the Python PD of pd_in_python.yaml over initial angles and derivative gains
base: pd_in_python.yaml
seed: 20
vary:
  - key: initial_state.theta
    uniform: {low: -0.1, high: 0.1}
  - key: controller.kd_theta
    uniform: {low: 3.0, high: 5.0}
samples: 6
pass:
  status: completed
