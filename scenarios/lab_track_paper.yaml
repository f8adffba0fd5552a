# lab_track.yaml with the paper's controller as printed-and-corrected (no outer loop, the paper's
# eta_hat law): it balances the pole, but nothing regulates the cart, which drifts into the end stop
# (status track_limit). Shipped to show that failure honestly, with a golden.
name: lab_track_paper
description: the paper's PCT-RBFN (no real-rig option) on a 1 m track with encoders, noise, 2 ms delay, friction and force limits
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
  type: pct_rbfn        # the paper's law as corrected (docs/controller.md), no real-rig option
  rate_hz: 1000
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
