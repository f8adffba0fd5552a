model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller: {type: pd}
sensors: {theta: {counts_per_revolution: 100000000000}}
