model: ../../../models/cartpole.urdf
plant: {dt: 1e-8}
duration: 20
seed: 1
controller: {type: pd, rate_hz: 1e8}
