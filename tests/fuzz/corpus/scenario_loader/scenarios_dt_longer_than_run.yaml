model: ../../../models/cartpole.urdf
plant: {dt: 0.5}
duration: 0.1
seed: 1
controller: {type: pd, rate_hz: 2}
