# Paper Section 4, case 1 (nominal): Table 1 plant, gains (30), 20 s, the canonical defaults of
# docs/controller.md, on the Bullet plant (RK4 at 1 ms: see README for why).
name: paper_case1
description: PCT-RBFN balancing the Table 1 cart-pole from theta0 = 0.2 rad, no disturbance
model: ../models/cartpole.urdf
plant:
  engine: bullet
  integrator: rk4
  dt: 0.001            # s
gravity: 9.8           # m/s^2
initial_state: {x: 0.0, x_dot: 0.0, theta: 0.2, theta_dot: 0.0}
duration: 20.0         # s
seed: 1
controller:
  type: pct_rbfn
  rate_hz: 1000        # zero-order hold between updates
  r1: 10
  r2: 5
  r3: 4
  k1: 12
  k2: 9
  k3: 6
  robust_term: tanh
  epsilon: 0.05
  ghat_min: 1.0
