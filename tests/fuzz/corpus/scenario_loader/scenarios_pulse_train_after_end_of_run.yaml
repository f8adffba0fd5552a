model: ../../../models/cartpole.urdf
duration: 1.0
seed: 1
controller: {type: pd}
disturbances:
  - {kind: pole_torque, torque: 0.1, pulse_train: {start: 5, period: 1, width: 0.1}}
