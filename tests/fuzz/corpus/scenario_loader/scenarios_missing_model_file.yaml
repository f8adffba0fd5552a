model: ../../../models/no_such_model.urdf
duration: 0.1
seed: 1
controller: {type: pd}
