# The lab preset for the paper's controller on a real rig: the Table 1 cart-pole on 2 m of track
# (|x| <= 1 m), encoders with quantization and noise, 2 ms measurement delay, finite-difference
# velocities, a saturating and rate-limited motor, Coulomb friction and viscous damping on both
# joints, and a 1 rad/s^2 pole disturbance. The controller is PCT-RBFN with the real-rig options of
# docs/controller-extensions.md: the outer loop (without it the cart reaches the end stop at 6.9 s:
# lab_track_paper.yaml) and the robust eta_hat law (dead zone at 3x the 99th percentile of |sigma3|
# from noise here, 0.099 rad/s; leakage; projection).
# Pass: completed (never at an end stop), |x| < 1 m, settling_time <= 1 s in the 0.1 rad band.
name: lab_track
description: PCT-RBFN with outer loop and robust adaptation on a 1 m track with encoders, noise, 2 ms delay, friction and force limits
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
  type: pct_rbfn
  rate_hz: 1000
  outer_loop: true
  eta_dead_zone: 0.3    # rad/s
  eta_leakage: 0.5      # 1/s
  eta_max: 10.0         # rad/s^2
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
