model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller: {type: pd}
sensors: {theta: {noise_std: 1.0e308}}
