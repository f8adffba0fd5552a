model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller:
  type: pct_rbfn
  robust_term: sign
  epsilon: 0.1
