# Paper case 2 on a bench-top rig: the Table 1 cart-pole on 2 m of track (|x| <= 1 m), the paper's
# gains, and the outer loop that keeps the cart on the track (docs/controller-extensions.md).
# phi is 1 rad/s^2, not case 2's 10: holding 10 rad/s^2 with the cart at rest needs a lean of
# asin(0.534) = 0.56 rad, and holding the pole upright needs 6.7 m/s^2 of cart acceleration (80 m in
# a 5 s window), so no controller meets |theta| < 0.1 rad on 1 m of track against it. At 1 rad/s^2
# the static lean is 0.053 rad; the limit of the rig for |theta| < 0.1 is 1.87 rad/s^2 (lean 0.1 rad).
# Pass: completed (never at an end stop), |x| < 1 m, settling_time <= 1 s in the 0.1 rad band.
name: track_case2
description: PCT-RBFN with cart regulation, Table 1 plant on a +-1 m track, theta0 = 0.2 rad, phi on 2.5-7.5 s and 12.5-17.5 s
model: ../models/cartpole_track_1m.urdf
plant:
  engine: bullet
  integrator: rk4
  dt: 0.001            # s
gravity: 9.8           # m/s^2
initial_state: {x: 0.0, x_dot: 0.0, theta: 0.2, theta_dot: 0.0}
duration: 20.0         # s
seed: 1
metrics:
  settling_band: 0.1   # rad: settling_time <= 1 s means |theta| < 0.1 rad after the first second
controller:
  type: pct_rbfn
  rate_hz: 1000
  r1: 10
  r2: 5
  r3: 4
  k1: 12
  k2: 9
  k3: 6
  robust_term: tanh
  epsilon: 0.05
  ghat_min: 1.0
  outer_loop: true
disturbances:
  - kind: paper_phi
    label: phi
    phi: 1.0           # rad/s^2
    windows: [[2.5, 7.5], [12.5, 17.5]]
