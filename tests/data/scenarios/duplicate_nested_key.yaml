model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller:
  type: pd
  rate_hz: 1000
  rate_hz: 500
