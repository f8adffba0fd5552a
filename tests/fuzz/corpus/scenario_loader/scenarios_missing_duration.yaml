model: ../../../models/cartpole.urdf
seed: 1
controller: {type: pd}
