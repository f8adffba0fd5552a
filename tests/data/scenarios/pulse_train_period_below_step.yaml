model: ../../../models/cartpole.urdf
duration: 1.0
seed: 1
controller: {type: pd}
disturbances:
  - {kind: pole_torque, torque: 0.1, pulse_train: {period: 1e-12, width: 1e-13}}
