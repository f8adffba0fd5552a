"""examples/python/: each example runs and does what its docstring says."""

import os
import pathlib
import subprocess
import sys

import pytest

import cartpole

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


@pytest.mark.skipif(not cartpole._cartpole.has_rendering, reason="cartpole built without render/")
def test_random_policy_video(tmp_path):
    outputs = []
    for name in ("a.mp4", "b.mp4"):
        result = subprocess.run([sys.executable, str(ROOT / "examples" / "python" / "random_policy_video.py"),
                                 str(ROOT / "scenarios" / "paper_case2.yaml"), str(tmp_path / name), "3"],
                                capture_output=True, text=True)
        assert result.returncode == 0, result.stderr
        outputs.append(result.stdout.replace(name, "OUT"))
        video = (tmp_path / name).read_bytes()
        assert video[4:8] == b"ftyp" and len(video) > 1000  # an MP4 of real frames
    assert outputs[0].startswith("paper_case2: 25 frames (1 s at 25 fps) of a random policy (seed 3), ")
    assert outputs[0] == outputs[1]  # seeded: the same episodes
    assert not list(tmp_path.glob("*.tmp*"))


def test_python_pd_campaign_with_two_process_workers(tmp_path, cartpole_exe):
    out = tmp_path / "campaign"
    result = subprocess.run([sys.executable, str(ROOT / "examples" / "python" / "python_pd_campaign.py"), str(out)],
                            capture_output=True, text=True, env={**os.environ, "CARTPOLE_EXECUTABLE": str(cartpole_exe)})
    assert result.returncode == 0, result.stdout + result.stderr
    lines = result.stdout.splitlines()
    assert lines[0] == "python_pd_campaign: 8 runs on process workers, pass rate 1.00"
    assert len(lines) == 9 and all(": completed, theta_rms " in line for line in lines[1:])
    assert (out / "campaign.sqlite").is_file()
    again = cartpole.campaign.load(out)
    assert len(again) == 8
