# lab_track.yaml with the LQR baseline (cart position in its state) in place of PCT-RBFN.
name: lab_track_lqr
description: LQR on a 1 m track with encoders, noise, 2 ms delay, friction and force limits
model: ../models/cartpole_track_1m.urdf
plant: {engine: bullet, integrator: rk4, dt: 0.001}
gravity: 9.8
initial_state: {x: 0.0, x_dot: 0.0, theta: 0.15, theta_dot: 0.0}
duration: 20.0
seed: 7
metrics:
  settling_band: 0.1    # rad
model_overrides:
  joints:
    cart_slide: {friction: 0.2, damping: 0.5}         # N (Coulomb), N*s/m
    pole_hinge: {friction: 0.0005, damping: 0.0005}   # N*m, N*m*s/rad
controller:
  type: lqr             # the baseline: full-state feedback with x, the weights of track_case2_lqr.yaml
  rate_hz: 1000
  design: continuous
  q_x: 100
  q_x_dot: 10
  q_theta: 100
  q_theta_dot: 1
  r: 0.1
sensors:
  theta:
    counts_per_revolution: 8192   # 7.67e-4 rad per count
    noise_std: 0.0002             # rad
    delay: 0.002                  # s
  theta_dot:
    source: finite_difference
    filter_time_constant: 0.01    # s
  x:
    resolution: 0.0001            # m per count
    noise_std: 0.0002             # m
    delay: 0.002                  # s
  x_dot:
    source: finite_difference
    filter_time_constant: 0.01    # s
actuator:
  force_limit: 30.0      # N
  rate_limit: 2000.0     # N/s
disturbances:
  - kind: paper_phi
    label: phi
    phi: 1.0             # rad/s^2
    windows: [[5.0, 10.0]]
