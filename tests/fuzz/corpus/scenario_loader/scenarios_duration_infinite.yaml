model: ../../../models/cartpole.urdf
duration: .inf
seed: 1
controller: {type: pd}
