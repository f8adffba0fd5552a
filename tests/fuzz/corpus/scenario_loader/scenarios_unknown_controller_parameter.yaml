model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller: {type: pct_rbfn, k4: 3}
