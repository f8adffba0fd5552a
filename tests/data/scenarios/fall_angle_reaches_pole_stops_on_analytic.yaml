# The pole can swing to its joint's stops (+-1.5 rad) before the run ends as fell, and the
# closed-form plant does not model the stops.
model: ../../../models/cartpole_variant.urdf
plant: {engine: analytic}
termination: {fall_angle: 2.0}
duration: 0.1
seed: 1
controller: {type: pd}
