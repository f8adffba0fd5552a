model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller: {type: pd}
# an alias inside the node it names: nested without end
initial_state: &s {theta: 0.1, x: *s}
