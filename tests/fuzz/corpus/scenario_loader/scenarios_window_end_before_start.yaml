model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller: {type: pd}
disturbances:
  - {kind: pole_torque, torque: 0.1, windows: [[2.0, 1.0]]}
