# The search-axis tests (tests/campaign/search_*_test.cc): the lower boundary of the force gain of
# LQR on the paper's model, for two initial angles (the tests add --set plant.engine=analytic and a
# short duration).
name: search_gain_lqr
base: ../../../scenarios/lqr_balance.yaml
seed: 1
vary:
  - key: initial_state.theta
    values: [0.05, 0.1]
  - key: actuator.gain
    search: {lower: 0, upper: 1, tolerance: 0.01}
