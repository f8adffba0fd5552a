# The cart starts beyond the end of its 1 m track: the run would end 'track_limit' at t = 0.
model: ../../../models/cartpole_track_1m.urdf
initial_state: {x: 1.5}
duration: 0.1
seed: 1
controller: {type: pd}
