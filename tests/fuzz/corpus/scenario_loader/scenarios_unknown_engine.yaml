model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
plant: {engine: bulet}
controller: {type: pd}
