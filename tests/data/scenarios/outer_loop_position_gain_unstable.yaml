# L = J_pivot/(m l) = 0.667 m on Table 1: L * outer_kx = 1.33 >= 1.
model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller:
  type: pct_rbfn
  outer_loop: true
  outer_kx: 2.0
