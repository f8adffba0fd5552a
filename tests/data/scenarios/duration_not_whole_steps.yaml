model: ../../../models/cartpole.urdf
duration: 0.0105
seed: 1
controller: {type: pd}
