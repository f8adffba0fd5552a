model: ../../../models/cartpole.urdf
duration: 1
seed: 1
controller: {type: pd}
disturbances:
  - {kind: force_at_point, link: rail, force: [1, 0, 0], windows: [[0.1, 0.2]]}
