# LQR from theta0 = 0.05 rad on a model given with --set model=<urdf>; the nominal the controller
# designs on comes from that model (no parameters copied by hand). tests/run/model_collection_test.
name: collected_model_lqr
description: LQR balance from 0.05 rad on a collected URDF, nominal from the model
model: ../../../models/cartpole.urdf
plant: {engine: bullet, integrator: rk4, dt: 0.001}
initial_state: {x: 0.0, x_dot: 0.0, theta: 0.05, theta_dot: 0.0}
duration: 10.0
seed: 1
controller:
  type: lqr
  rate_hz: 1000
