# A window edge between two physics steps would silently move to the next step.
model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller: {type: pd}
disturbances:
  - {kind: pole_torque, torque: 0.1, windows: [[0.02, 0.0305]]}
