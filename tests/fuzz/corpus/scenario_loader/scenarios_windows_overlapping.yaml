# Two windows that overlap: one window written twice.
model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller: {type: pd}
disturbances:
  - {kind: pole_torque, torque: 0.1, windows: [[0.01, 0.03], [0.02, 0.04]]}
