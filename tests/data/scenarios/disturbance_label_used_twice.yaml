model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller: {type: pd}
disturbances:
  - {kind: cart_force, label: push, force: 1, always: true}
  - {kind: pole_torque, label: push, torque: 0.1, always: true}
