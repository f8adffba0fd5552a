# The start is already past the fall angle: the run would end 'fell' at t = 0.
model: ../../../models/cartpole.urdf
initial_state: {theta: 2.0}
duration: 0.1
seed: 1
controller: {type: pd}
