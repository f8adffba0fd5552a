model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller: {type: pd
plant: [1, 2
