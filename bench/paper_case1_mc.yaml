# Monte Carlo of paper case 1 for bench/campaign_bench.cc: 1,000 draws of the initial angle and of
# the angle and position sensor noise, on the Bullet plant (RK4, 1 ms, 20 s per run).
name: paper_case1_mc
description: PCT-RBFN on paper case 1, 1000 draws of initial angle and sensor noise (Bullet RK4)
base: ../scenarios/paper_case1.yaml
seed: 1001
vary:
  - key: initial_state.theta
    uniform: {low: -0.25, high: 0.25}       # rad
  - key: sensors.theta.noise_std
    lognormal: {mu: -8.5, sigma: 0.5}       # rad; median 2.0e-4
  - key: sensors.x.noise_std
    lognormal: {mu: -8.5, sigma: 0.5}       # m
samples: 1000
pass:
  status: completed
  metrics:
    theta_peak_abs: {max: 0.3}              # rad
    settling_time: {max: 3.0}               # s
