# Where does each controller stop balancing as the cart's Coulomb friction grows? On the 1 m track
# with ideal sensors (track_case2), with and without the 1 rad/s^2 disturbance, three controllers:
# the paper's PCT-RBFN (no real-rig option: nothing regulates the cart, so phi pushes it into the
# end stop), PCT-RBFN with the outer loop, and the LQR baseline of track_case2_lqr.yaml. (The
# friction_compensation option needs an estimate of the friction, which a grid over the friction
# cannot pair with it; docs/controller-extensions.md has its measured effect.)
name: track_friction
description: paper PCT-RBFN, PCT-RBFN with outer loop, and LQR over cart Coulomb friction, with and without phi
base: ../scenarios/track_case2.yaml
seed: 47
vary:
  - key: controller
    values:
      - {type: pct_rbfn, rate_hz: 1000}
      - {type: pct_rbfn, rate_hz: 1000, outer_loop: true}
      - {type: lqr, rate_hz: 1000, design: continuous, q_x: 100, q_x_dot: 10, q_theta: 100, q_theta_dot: 1, r: 0.1}
  - key: disturbances[0].phi
    values: [0.0, 1.0]                                   # rad/s^2
  - key: model_overrides.joints.cart_slide.friction
    values: [0, 0.5, 1, 2, 4, 8, 16, 32, 64]             # N (Coulomb); the cart + pole weigh 6.9 N
pass:
  status: completed
  metrics:
    cart_x_max_abs: {max: 0.99}      # m
    settling_time: {max: 1.0}        # s, 0.1 rad band
