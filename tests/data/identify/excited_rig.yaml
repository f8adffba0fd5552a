# A simulated rig for the held-out check of `cartpole identify` (tests/identify/identify_acceptance_test.cc,
# docs/identification.md "Worked example"): the experiment `cartpole identify --design --model
# models/cartpole.urdf --duration 5` wrote, run on the rig of simulated_rig.yaml, whose truth the
# identifier is not told: cart mass 0.7 kg, pole COM 0.45 m, pole inertia about its COM 0.012 kg m^2,
# cart damping 0.4 N s/m and Coulomb friction 0.1 N, pole damping 0.003 N m s/rad; encoder
# quantization, noise and a 2 ms sensor delay (2 steps). The design's own lines follow.
# Amplitude 5.32 N (chosen): the linearized closed loop gives 0.0150134607 rad of |theta| per N; this scenario run on Bullet with the model as given reaches max |theta| 0.0798508677 rad < the bound 0.1 rad.
# LQR gain K on (x, x_dot, theta, theta_dot): F = -K s + e(t), K = [-31.6227766, -29.1675835, -123.189597, -30.8171029]
# An identification experiment (cartpole identify --design, docs/identification.md): LQR on the
# model's nominal balances the pole from rest while controller type lqr_excited adds a known
# excitation to the commanded force, which telemetry.csv records as force_command.
# chirp: e(t) = A sin(2 pi (f0 t + (f1 - f0) t^2 / (2 T))), f0 0.2 Hz to f1 5 Hz over T = the duration.
# Run it: cartpole run THIS_FILE --out RUN; then: cartpole identify --model URDF --log RUN --out FIT.
# On hardware: the same law and excitation, logging t, the commanded force, x and theta (CSV).
name: excited_rig
description: LQR plus a chirp excitation of 5.32 N for system identification
model: "../../../models/cartpole.urdf"
plant: {engine: bullet, integrator: rk4, dt: 0.001}
gravity: 9.8
initial_state: {x: 0.0, x_dot: 0.0, theta: 0.0, theta_dot: 0.0}
duration: 5
seed: 1
controller:
  type: lqr_excited
  rate_hz: 1000
  design: continuous
  q_x: 100
  q_x_dot: 10
  q_theta: 100
  q_theta_dot: 1
  r: 0.1
  excitation: chirp
  excitation_amplitude: 5.32
  chirp_start_hz: 0.2
  chirp_end_hz: 5
  chirp_sweep_time: 5
model_overrides:
  links:
    cart: {mass: 0.7}
    pole:
      com: [0, 0, 0.45]
      inertia: {ixx: 0.012, iyy: 0.012}
  joints:
    cart_slide: {damping: 0.4, friction: 0.1}
    pole_hinge: {damping: 0.003}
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
