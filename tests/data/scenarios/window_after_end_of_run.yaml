model: ../../../models/cartpole.urdf
duration: 1.0
seed: 1
controller: {type: pd}
disturbances:
  - {kind: pole_torque, torque: 0.1, windows: [[0.2, 0.4], [2.0, 3.0]]}
