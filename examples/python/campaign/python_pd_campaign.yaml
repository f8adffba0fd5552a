# The campaign example: the Python PD of python_pd.yaml over 8 draws of the initial angle and the
# derivative gain (examples/python/python_pd_campaign.py runs it with two workers).
name: python_pd_campaign
description: the Python PD of python_pd.yaml over initial angles and derivative gains
base: python_pd.yaml
seed: 11
vary:
  - key: initial_state.theta
    uniform: {low: -0.15, high: 0.15}
  - key: controller.kd_theta
    uniform: {low: 3.0, high: 6.0}
samples: 8
pass:
  status: completed
