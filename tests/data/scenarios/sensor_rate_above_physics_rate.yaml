model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller: {type: pd}
sensors: {x: {rate_hz: 5000}}
