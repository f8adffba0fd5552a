# A pulse width that is not a whole number of physics steps.
model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller: {type: pd}
disturbances:
  - {kind: pole_torque, torque: 0.1, pulse_train: {start: 0.01, period: 0.02, width: 0.0015}}
