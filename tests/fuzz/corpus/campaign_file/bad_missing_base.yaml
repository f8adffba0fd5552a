base: no_such_scenario.yaml
seed: 1
