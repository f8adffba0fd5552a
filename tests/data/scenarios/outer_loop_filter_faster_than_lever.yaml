# L * outer_kv = 0.667 * 0.3 = 0.2 s > the filter time constant 0.1 s: the outer loop is unstable.
model: ../../../models/cartpole.urdf
duration: 0.1
seed: 1
controller:
  type: pct_rbfn
  outer_loop: true
  outer_kv: 0.3
  outer_filter_time_constant: 0.1
