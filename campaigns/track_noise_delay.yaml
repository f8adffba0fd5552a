# Does the robust eta_hat law survive noise and delay where the paper's does not? lab_track
# (PCT-RBFN, outer loop, dead zone + leakage + projection of eta_hat) over the angle encoder's
# noise and its delay, compared with the same controller with the paper's eta_hat law (dead zone,
# leakage and projection off). Both keep the outer loop: without it the cart leaves the track at
# any noise level (lab_track_paper.yaml), which would say nothing about the eta_hat law.
name: track_noise_delay
description: robust vs paper eta_hat law (both with outer loop) on lab_track over angle noise x angle delay
base: ../scenarios/lab_track.yaml
seed: 31
vary:
  - key: sensors.theta.noise_std
    logspace: {start: 0.0001, stop: 0.004, count: 8}   # rad
  - key: sensors.theta.delay
    values: [0.0, 0.002, 0.005, 0.01, 0.015, 0.02]     # s
pass:
  status: completed
  metrics:
    cart_x_max_abs: {max: 0.99}      # m
    settling_time: {max: 1.0}        # s, 0.1 rad band
compare:
  controller.eta_dead_zone: 0
  controller.eta_leakage: 0
  controller.eta_max: inf
