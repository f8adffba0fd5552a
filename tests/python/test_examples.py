"""examples/python/: each example runs and does what its docstring says."""

import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_balance_with_python_pd(tmp_path, cartpole_exe):
    out = tmp_path / "python_pd"
    result = subprocess.run([sys.executable, str(ROOT / "examples" / "python" / "balance_with_python_pd.py"),
                             str(ROOT / "scenarios" / "paper_case2.yaml"), str(out)], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("paper_case2: completed at t = 5.0 s; theta_rms ")
    assert "5001 rows in " in result.stdout
    header = (out / "telemetry.csv").read_text().splitlines()[0]
    assert header.endswith("ctrl_theta_term,ctrl_theta_dot_term,ctrl_x_term,ctrl_x_dot_term")
    plot = subprocess.run([cartpole_exe, "plot", str(out)], capture_output=True, text=True)
    assert plot.returncode == 0, plot.stderr


def test_lqr_with_scipy_matches_the_built_in_gains():
    result = subprocess.run([sys.executable, str(ROOT / "examples" / "python" / "lqr_with_scipy.py"),
                             str(ROOT / "scenarios" / "lqr_balance.yaml")], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
    difference = float(result.stdout.split("largest relative difference ")[1].split()[0])
    assert difference <= 1e-9
    assert "Python LQR: completed at t = 2.0 s" in result.stdout
