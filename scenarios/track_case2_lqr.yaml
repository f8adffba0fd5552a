# The LQR baseline of track_case2.yaml: the same rig, start and disturbance, full-state feedback with
# the cart position in its state (a continuous-time design on the model's linearization).
name: track_case2_lqr
description: LQR (x in its state), Table 1 plant on a +-1 m track, theta0 = 0.2 rad, phi on 2.5-7.5 s and 12.5-17.5 s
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
  type: lqr
  rate_hz: 1000
  design: continuous
  q_x: 100             # weights chosen for the track: the cart is kept within ~0.3 m under phi = 1
  q_x_dot: 10
  q_theta: 100
  q_theta_dot: 1
  r: 0.1
disturbances:
  - kind: paper_phi
    label: phi
    phi: 1.0           # rad/s^2
    windows: [[2.5, 7.5], [12.5, 17.5]]
