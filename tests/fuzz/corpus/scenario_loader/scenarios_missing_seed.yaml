model: ../../../models/cartpole.urdf
duration: 0.1
controller: {type: pd}
