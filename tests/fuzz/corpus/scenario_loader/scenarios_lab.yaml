# PCT-RBFN on a realistic bench: noisy, quantized, delayed sensors and a saturating, rate-limited
# motor, with the paper's disturbance. Velocities are not measured: they are finite differences of
# the encoders, low-pass filtered, as on most lab cart-poles. Note: measurement noise makes the
# eta_hat law (d eta_hat/dt = r3 |sigma3|) integrate |noise|, so eta_hat keeps growing (about 4.4
# at 20 s here against 2.6 with ideal sensors): more noise, or a 2 ms loop, and it degrades.
name: lab
description: PCT-RBFN with encoder quantization, noise, 2 ms delay, finite-difference velocities and force saturation
model: ../models/cartpole.urdf
plant: {engine: bullet, integrator: rk4, dt: 0.001}
gravity: 9.8
initial_state: {x: 0.0, x_dot: 0.0, theta: 0.1, theta_dot: 0.0}
duration: 20.0
seed: 7
controller:
  type: pct_rbfn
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
    delay: 0.002
  x_dot:
    source: finite_difference
    filter_time_constant: 0.01
actuator:
  force_limit: 30.0      # N
  rate_limit: 2000.0     # N/s
disturbances:
  - kind: paper_phi
    label: phi
    phi: 5.0             # rad/s^2
    windows: [[5.0, 10.0]]
