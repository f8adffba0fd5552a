"""A PD controller written in Python, run as a campaign with two workers.

    python3 examples/python/python_pd_campaign.py [OUT]

Runs examples/python/campaign/python_pd_campaign.yaml (8 draws of the initial angle and the
derivative gain of the Python PD in campaign/balancing_pd.py) with cartpole.campaign.run(...,
workers=2) into OUT (default out/python_pd_campaign; `cartpole campaign report OUT` reads it) and
prints the pass rate and each run's draws and theta_rms. A Python controller holds the GIL, so its
workers are separate processes of the cartpole executable (`--isolation process`): name it with
the environment variable CARTPOLE_EXECUTABLE (or campaign.run(..., executable=)); without one the
module runs thread workers, which take turns on the GIL. The rows are the same either way.
"""

import os
import sys

import cartpole

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join("out", "python_pd_campaign")
    result = cartpole.campaign.run(os.path.join(HERE, "campaign", "python_pd_campaign.yaml"), out, workers=2)
    runs = result.runs
    print(f"{result.name}: {len(result)} runs on {result.isolation} workers, pass rate "
          f"{result.summary['base']['pass_rate']:.2f}")
    for i in range(len(result)):
        print(f"  run {int(runs['run_index'][i])}: theta0 {runs['vary.initial_state.theta'][i]:+.4f} rad, kd_theta "
              f"{runs['vary.controller.kd_theta'][i]:.3f}: {runs['status'][i]}, theta_rms "
              f"{runs['metric.theta_rms'][i]:.4g} rad")
    return 0 if result.summary["base"]["pass_rate"] == 1.0 else 3


if __name__ == "__main__":
    sys.exit(main())
