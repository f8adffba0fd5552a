base: short_lqr_scenario.yaml
seed: 1
# an alias inside the node it names
vary: &v [{key: initial_state.theta, values: *v}]
