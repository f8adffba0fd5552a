# The pole joint of the variant model is revolute with limits of +-1.5 rad; the start is beyond.
model: ../../../models/cartpole_variant.urdf
initial_state: {theta: 1.6}
termination: {fall_angle: 3.0}
duration: 0.1
seed: 1
controller: {type: pd}
