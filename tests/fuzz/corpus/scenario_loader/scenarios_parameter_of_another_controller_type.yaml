model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller:
  type: lqr
  r1: 10
