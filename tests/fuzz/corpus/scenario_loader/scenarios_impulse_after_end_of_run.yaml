model: ../../../models/cartpole.urdf
duration: 1.0
seed: 1
controller: {type: pd}
disturbances:
  - {kind: impulse, link: pole, point: [0, 0, 0.5], impulse: [0.1, 0, 0], time: 1.0}
