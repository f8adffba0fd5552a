# Fully resolved scenario of this run (every default written out).
# Re-run it exactly with: cartpole run scenario.yaml
name: lqr_balance
description: LQR full-state feedback, Table 1 plant, theta0 = 0.2 rad, 10 s
model: model/cartpole.urdf
package_paths:
  []
cart_joint: ""
pole_joint: ""
plant:
  engine: bullet
  dt: 0.001
  integrator: rk4
gravity: 9.8
initial_state:
  x: 0
  x_dot: 0
  theta: 0.2
  theta_dot: 0
duration: 0.01
seed: 1
controller:
  type: lqr
  rate_hz: 1000
  nominal:
    source: model
    cart_mass: 0.5
    pole_mass: 0.2
    pole_com_distance: 0.5
    pole_inertia_com: 0.016666666666666666
    gravity: 9.8
  design: continuous
  q_x: 10
  q_x_dot: 1
  q_theta: 100
  q_theta_dot: 1
  r: 1
sensors:
  x:
    noise_std: 0
    bias: 0
    resolution: 0
    delay: 0
    rate_hz: 0
  x_dot:
    noise_std: 0
    bias: 0
    resolution: 0
    delay: 0
    rate_hz: 0
    source: measured
    filter_time_constant: 0
  theta:
    noise_std: 0
    bias: 0
    resolution: 0
    delay: 0
    rate_hz: 0
  theta_dot:
    noise_std: 0
    bias: 0
    resolution: 0
    delay: 0
    rate_hz: 0
    source: measured
    filter_time_constant: 0
actuator:
  force_limit: 1e+06
  rate_limit: .inf
disturbances:
  []
termination:
  fall_angle: 1.5
  track_margin: 0.005
metrics:
  settling_band: 0.01
outputs:
  telemetry_decimation: 1
  streaming: auto
  video:
    enabled: false
    format: mp4
    fps: 30
    width: 640
    height: 480
    camera: follow
    fov_deg: 45
    distance: 3
    crf: 23
    preset: veryfast
