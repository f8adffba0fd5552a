model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
duration: 20
controller: {type: pd}
