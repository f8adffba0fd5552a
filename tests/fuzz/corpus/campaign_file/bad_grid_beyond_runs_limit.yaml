# 10^6 x 10^6 grid points: refused at the second axis, before its million values are made.
base: short_lqr_scenario.yaml
seed: 1
vary:
  - key: initial_state.theta
    linspace: {start: 0.0, stop: 0.2, count: 1000000}
  - key: initial_state.x
    linspace: {start: 0.0, stop: 0.1, count: 1000000}
  - key: initial_state.phi
    linspace: {start: 0.0, stop: 0.1, count: 1000000}
