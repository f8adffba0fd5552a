"""A PD controller written in Python, validated against the Bullet plant of a shipped scenario.

    python3 examples/python/balance_with_python_pd.py [SCENARIO] [OUT]

Runs SCENARIO (default: the installed or the repository's scenarios/paper_case2.yaml, shortened to
5 s) with the controller below, writes the run directory OUT (default out/python_pd), which
`cartpole report OUT` and `cartpole plot OUT` read, and prints the status and two metrics.
"""

import os
import sys

import cartpole


class BalancingPd:
    """F = kp*theta + kd*theta_dot + kx*x + kv*x_dot, with each term as a telemetry channel."""

    def __init__(self, kp=40.0, kd=4.0, kx=1.0, kv=2.0):
        self.gains = (kp, kd, kx, kv)
        self.terms = {"theta_term": 0.0, "theta_dot_term": 0.0, "x_term": 0.0, "x_dot_term": 0.0}

    def reset(self):
        self.terms = dict.fromkeys(self.terms, 0.0)

    def update(self, sensed):
        kp, kd, kx, kv = self.gains
        self.terms = {"theta_term": kp * sensed.theta, "theta_dot_term": kd * sensed.theta_dot,
                      "x_term": kx * sensed.x, "x_dot_term": kv * sensed.x_dot}
        return sum(self.terms.values())

    def channels(self):
        return self.terms


def default_scenario():
    here = os.path.dirname(os.path.abspath(__file__))
    for candidate in (os.path.join(here, "..", "..", "scenarios", "paper_case2.yaml"),
                      "/usr/local/share/cartpole/scenarios/paper_case2.yaml"):
        if os.path.isfile(candidate):
            return candidate
    sys.exit("balance_with_python_pd.py: name a scenario file (scenarios/paper_case2.yaml was not found)")


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else default_scenario()
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join("out", "python_pd")
    scenario = cartpole.compile(path, overrides={"duration": 5.0})
    result = cartpole.run(scenario, controller=BalancingPd(), out=out)
    metrics = result.metrics["metrics"]
    print(f"{scenario.name}: {result.status} at t = {result.t_end} s; theta_rms {metrics['theta_rms']:.4g} rad, "
          f"force_max_abs {metrics['force_max_abs']:.4g} N; {len(result.tape['t'])} rows in {result.run_dir}")
    return 0 if result.status == "completed" else 3


if __name__ == "__main__":
    sys.exit(main())
