model: ../../../models/cartpole.urdf
duration: 1.0
seed: 1
controller: {type: pd}
disturbances:
  - {kind: pole_torque, torque: 0.1, pulse_train: {period: 0.1, width: 0.01, count: 4294967297}}
