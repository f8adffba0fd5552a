"""An LQR designed in Python (scipy's solve_continuous_are) on the nominal the built-in LQR uses,
checked against the built-in controller's gains, then run as a Python controller.

    python3 examples/python/lqr_with_scipy.py [SCENARIO]

SCENARIO (default: scenarios/lqr_balance.yaml of the repository, or the installed one) must name
controller type lqr with design: continuous. Prints both gain vectors, their largest relative
difference (at most 1e-9, else exit 1) and how the Python LQR's run ended.
"""

import os
import sys

import numpy as np
from scipy.linalg import solve_continuous_are

import cartpole

STATE = ("x", "x_dot", "theta", "theta_dot")


def linearized_upright(nominal):
    """A, B of the cart-pole about upright (include/cartpole/controllers/baselines/cart_pole_linear_model.h):
    [M+m, m l; m l, I + m l^2] [x_ddot; theta_ddot] = [F; m g l theta]."""
    M, m = nominal["cart_mass"], nominal["pole_mass"]
    l, inertia, g = nominal["pole_com_distance"], nominal["pole_inertia_com"], nominal["gravity"]
    mass = np.array([[M + m, m * l], [m * l, inertia + m * l * l]])
    stiffness = np.linalg.solve(mass, [0.0, m * g * l])  # accelerations per rad of theta
    push = np.linalg.solve(mass, [1.0, 0.0])              # accelerations per N of F
    A = np.array([[0, 1, 0, 0], [0, 0, stiffness[0], 0], [0, 0, 0, 1], [0, 0, stiffness[1], 0]], dtype=float)
    B = np.array([[0.0], [push[0]], [0.0], [push[1]]])
    return A, B


def scipy_gains(controller):
    A, B = linearized_upright(controller["nominal"])
    Q = np.diag([float(controller["q_" + name]) for name in STATE])
    R = np.array([[float(controller["r"])]])
    P = solve_continuous_are(A, B, Q, R)
    return (np.linalg.solve(R, B.T @ P))[0]


def built_in_gains(scenario):
    """K from the built-in LQR's telemetry: its channel force_<state> is -K_i * sensed_i."""
    tape = cartpole.run(scenario).tape
    row = next(k for k in range(len(tape["t"])) if all(tape["sensed_" + name][k] != 0.0 for name in STATE))
    return np.array([-tape["ctrl_force_" + name][row] / tape["sensed_" + name][row] for name in STATE])


class PythonLqr:
    """F = -K s on the sensed state."""

    def __init__(self, gains):
        self.gains = [float(k) for k in gains]

    def reset(self):
        pass

    def update(self, sensed):
        s = (sensed.x, sensed.x_dot, sensed.theta, sensed.theta_dot)
        return -sum(k * v for k, v in zip(self.gains, s))


def default_scenario():
    here = os.path.dirname(os.path.abspath(__file__))
    for candidate in (os.path.join(here, "..", "..", "scenarios", "lqr_balance.yaml"),
                      "/usr/local/share/cartpole/scenarios/lqr_balance.yaml"):
        if os.path.isfile(candidate):
            return candidate
    sys.exit("lqr_with_scipy.py: name a scenario file (scenarios/lqr_balance.yaml was not found)")


def main():
    scenario = cartpole.compile(sys.argv[1] if len(sys.argv) > 1 else default_scenario(), overrides={"duration": 2.0})
    controller = scenario.controller
    if controller["type"] != "lqr" or controller.get("design") != "continuous":
        sys.exit(f"lqr_with_scipy.py: {scenario.file}: controller must be type lqr, design continuous")
    ours, theirs = scipy_gains(controller), built_in_gains(scenario)
    difference = float(np.max(np.abs(ours - theirs) / np.abs(theirs)))
    print("scipy    K =", " ".join(f"{k:.12g}" for k in ours))
    print("built-in K =", " ".join(f"{k:.12g}" for k in theirs))
    print(f"largest relative difference {difference:.3g}")
    result = cartpole.run(scenario, controller=PythonLqr(ours))
    print(f"Python LQR: {result.status} at t = {result.t_end} s, theta_peak_abs "
          f"{result.metrics['metrics']['theta_peak_abs']:.4g} rad")
    return 0 if difference <= 1e-9 and result.status == "completed" else 1


if __name__ == "__main__":
    sys.exit(main())
