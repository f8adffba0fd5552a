# A window between two physics steps (dt = 1 ms): no step starts inside it, so it would never act.
model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller: {type: pd}
disturbances:
  - {kind: pole_torque, torque: 0.1, windows: [[0.0105, 0.0108]]}
