# A newline in the name would end a comment line of the generated batch scripts.
name: "sweep\ntouch /tmp/pwned"
base: short_lqr_scenario.yaml
seed: 1
