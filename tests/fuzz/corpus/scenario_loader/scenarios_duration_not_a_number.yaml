model: ../../../models/cartpole.urdf
duration: abc
seed: 1
controller: {type: pd}
