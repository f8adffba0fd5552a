model: ../../../models/cartpole.urdf
duration: 1e9
seed: 1
controller: {type: pd}
