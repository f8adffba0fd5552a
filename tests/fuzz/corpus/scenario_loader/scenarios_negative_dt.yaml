model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
plant: {dt: -0.001}
controller: {type: pd}
