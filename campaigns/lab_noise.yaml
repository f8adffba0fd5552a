# Monte Carlo on the lab scenario: 500 random draws of the sensor noise, the measurement delay,
# the joint friction of the rig and the initial angle. How often does PCT-RBFN still balance, and
# which draws are the worst?
name: lab_noise
description: PCT-RBFN on the lab scenario, 500 draws of sensor noise, delay, joint friction and initial angle
base: ../scenarios/lab.yaml
seed: 500
vary:
  - key: sensors.theta.noise_std
    lognormal: {mu: -8.5, sigma: 0.5}       # rad; median 2.0e-4 (the lab value)
  - key: sensors.x.noise_std
    lognormal: {mu: -8.5, sigma: 0.5}       # m
  - key: sensors.theta.delay
    choice: [0.0, 0.001, 0.002, 0.003, 0.004, 0.005]   # s, whole physics steps (plant.dt = 1 ms)
  - key: sensors.x.delay
    choice: [0.0, 0.001, 0.002, 0.003, 0.004, 0.005]   # s
  - key: model_overrides.joints.cart_slide.friction
    uniform: {low: 0.0, high: 0.5}          # N, Coulomb
  - key: model_overrides.joints.pole_hinge.damping
    uniform: {low: 0.0, high: 0.002}        # N*m*s/rad
  - key: initial_state.theta
    uniform: {low: -0.2, high: 0.2}         # rad
samples: 500
pass:
  status: completed
  metrics:
    theta_peak_abs: {max: 0.3}              # rad
    settling_time: {max: 3.0}               # s
