model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller: {type: pd}
disturbances:
  - {kind: cart_force, label: "push, big", force: 1, always: true}
