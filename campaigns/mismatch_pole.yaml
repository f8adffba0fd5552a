# The paper's controller against a pole that is not the one in the drawing: PCT-RBFN on paper case 2
# over an 11 x 11 grid of pole mass (x0.5 ... x2 of Table 1's 0.2 kg) and pole COM distance
# (x0.5 ... x2 of 0.5 m), compared with LQR on the same grid. The inertia about the COM follows
# neither axis (it stays the drawing's): only the mass and the lever change.
name: mismatch_pole
description: PCT-RBFN (paper case 2) vs LQR over pole mass x0.5-x2 and pole COM distance x0.5-x2
base: ../scenarios/paper_case2.yaml
seed: 2024
vary:
  - key: model_overrides.links.pole.mass
    logspace: {start: 0.1, stop: 0.4, count: 11}      # kg
  - key: model_overrides.links.pole.com
    values: [[0, 0, 0.25], [0, 0, 0.2872], [0, 0, 0.3299], [0, 0, 0.3789], [0, 0, 0.4353], [0, 0, 0.5],
             [0, 0, 0.5743], [0, 0, 0.6598], [0, 0, 0.7579], [0, 0, 0.8706], [0, 0, 1.0]]   # m, x0.5 ... x2 log-spaced
pass:
  status: completed
  metrics:
    theta_peak_abs: {max: 0.3}     # rad
compare:
  controller: {type: lqr, rate_hz: 1000}
