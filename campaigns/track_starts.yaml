# Does the cart stay on 1 m of track from other starts and against other disturbances, not only the
# shipped ones? track_case2 (PCT-RBFN with the outer loop) over the initial angle, the initial cart
# position and phi, compared with the LQR baseline of track_case2_lqr.yaml on the same grid.
# phi up to 1.5 rad/s^2: the static lean against it is 0.080 rad, so with the transient on top the
# 0.1 rad band is near its physical limit there (docs/controller-extensions.md).
name: track_starts
description: PCT-RBFN with outer loop vs LQR on the 1 m track over theta0, x0 and phi
base: ../scenarios/track_case2.yaml
seed: 12
vary:
  - key: disturbances[0].phi
    values: [0.0, 0.5, 1.0, 1.25, 1.5]         # rad/s^2
  - key: initial_state.x
    linspace: {start: -0.4, stop: 0.4, count: 5}   # m
  - key: initial_state.theta
    linspace: {start: -0.3, stop: 0.3, count: 7}   # rad
pass:
  status: completed                  # track_limit: the cart reached an end stop
  metrics:
    cart_x_max_abs: {max: 0.99}      # m
    settling_time: {max: 1.0}        # s, in the scenario's 0.1 rad band: |theta| < 0.1 after 1 s
compare:
  controller: {type: lqr, rate_hz: 1000, design: continuous, q_x: 100, q_x_dot: 10, q_theta: 100, q_theta_dot: 1, r: 0.1}
