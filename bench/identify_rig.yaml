# The acceptance rig of `cartpole identify` (bench/identify_bench.cc, issue 21): 20 s at 1 kHz of
# the Table 1 cart-pole with model_overrides the identifier is not told (it gets
# models/cartpole.urdf), balanced by LQR with a PRBS force superimposed by the bench (the LQR
# alone would leave the rig nearly still after 2 s), with encoder quantization, noise, a 2 ms
# sensor delay and Coulomb friction on both joints.
# The truth: cart mass 0.7 kg, pole COM 0.45 m, pole inertia about its COM 0.012 kg m^2 (pole
# mass 0.2 kg, the URDF's), cart damping 0.4 N s/m and Coulomb friction 0.1 N, pole damping
# 0.003 N m s/rad and Coulomb friction 0.0005 N m; delay 2 steps.
name: identify_rig
description: identification acceptance rig, LQR + PRBS excitation, 20 s
model: ../models/cartpole.urdf
plant: {engine: bullet, integrator: rk4, dt: 0.001}
gravity: 9.8
initial_state: {x: 0.0, x_dot: 0.0, theta: 0.05, theta_dot: 0.0}
duration: 20.0
seed: 1
model_overrides:
  links:
    cart: {mass: 0.7}
    pole:
      com: [0, 0, 0.45]
      inertia: {ixx: 0.012, iyy: 0.012}
  joints:
    cart_slide: {damping: 0.4, friction: 0.1}
    pole_hinge: {damping: 0.003, friction: 0.0005}
controller:
  type: lqr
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
