model: ../../../models/cartpole.urdf
plant: {dt: 1.0e-10}
duration: 1.0e-8
seed: 1
controller: {type: pd, rate_hz: 1.0e10}
