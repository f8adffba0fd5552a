model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller: {type: pd}
disturbances:
  - {kind: force_at_point, link: polee, point: [0, 0, 1], force: [1, 0, 0], always: true}
