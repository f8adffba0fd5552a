# A terminal escape in the name would reach every message and printed command.
name: "sweep \e[2J"
base: short_lqr_scenario.yaml
seed: 1
