"""cartpole.run() and cartpole.RunResult (python/src/run_binding.cc, tape_arrays.cc)."""

import json
import subprocess

import numpy as np
import pytest

import cartpole


def test_a_run_of_the_scenarios_own_controller(pd_scenario_path):
    result = cartpole.run(cartpole.compile(pd_scenario_path))
    assert result.status == "completed" and result.message == ""
    assert result.t_end == 1.0
    assert result.metrics["status"] == "completed"
    assert result.metrics["metrics"]["theta_peak_abs"] > 0.0
    assert result.run_dir is None
    assert result.controller_type == "pd"


def test_the_tape_is_numpy_views_of_the_tape_without_a_copy(pd_scenario_path):
    result = cartpole.run(cartpole.compile(pd_scenario_path))
    tape = result.tape
    assert len(tape["t"]) == 1001 and tape["t"][-1] == 1.0
    for name in ("x", "x_dot", "theta", "theta_dot", "sensed_theta", "force_applied", "dist_phi", "ctrl_force"):
        assert tape[name].dtype == np.float64 and tape[name].shape == (1001,)
    assert tape["actuator_limiting"].dtype == np.uint8 and tape["cart_stuck"].dtype == np.bool_
    # Strided views into the rows of structs (JointState: four doubles), not copies.
    assert tape["theta"].strides == (32,)
    assert not tape["theta"].flags.owndata and not tape["theta"].flags.writeable
    with pytest.raises(ValueError):
        tape["theta"][0] = 1.0
    # Two columns of one struct share its memory: the same buffer, one double apart.
    assert tape["x_dot"].__array_interface__["data"][0] - tape["x"].__array_interface__["data"][0] == 8
    assert np.all(np.abs(tape["force_applied"]) <= 8.0)


def test_the_tape_outlives_the_result(pd_scenario_path):
    theta = cartpole.run(cartpole.compile(pd_scenario_path)).tape["theta"]
    assert theta[0] == 0.1 and np.isfinite(theta).all()


def test_out_writes_the_run_directory_that_the_command_reads(pd_scenario_path, cartpole_exe, tmp_path):
    out = tmp_path / "run"
    result = cartpole.run(cartpole.compile(pd_scenario_path), out=str(out))
    assert result.run_dir == str(out)
    for name in ("telemetry.csv", "metrics.json", "run.json", "scenario.yaml"):
        assert (out / name).is_file()
    assert json.loads((out / "metrics.json").read_text())["status"] == "completed"
    # The same bytes as `cartpole run` writes for the scenario.
    cli = tmp_path / "cli"
    subprocess.run([cartpole_exe, "run", pd_scenario_path, "--out", str(cli), "--quiet"], check=True)
    assert (out / "telemetry.csv").read_bytes() == (cli / "telemetry.csv").read_bytes()
    # `cartpole report` reads it.
    report = subprocess.run([cartpole_exe, "report", str(out)], capture_output=True, text=True)
    assert report.returncode == 0, report.stderr
    assert (out / "report.html").is_file()


def test_out_over_a_campaign_directory_is_refused(pd_scenario_path, tmp_path):
    (tmp_path / "campaign.sqlite").write_bytes(b"")
    with pytest.raises(cartpole.Error, match="holds a cartpole campaign"):
        cartpole.run(cartpole.compile(pd_scenario_path), out=str(tmp_path))


def test_a_video_needs_out(pd_scenario_path):
    with pytest.raises(cartpole.Error, match=r"run\(video=True\): a video needs out="):
        cartpole.run(cartpole.compile(pd_scenario_path), video=True)


def test_a_streamed_run_writes_every_row_and_says_its_tape_is_the_last_chunk(pd_scenario_path, tmp_path):
    scenario = cartpole.compile(pd_scenario_path, overrides={"outputs.streaming": "always", "duration": 70.0})
    result = cartpole.run(scenario, out=str(tmp_path / "streamed"))
    assert result.streamed
    rows = (tmp_path / "streamed" / "telemetry.csv").read_text().count("\n") - 1
    assert rows == 70001 and len(result.tape["t"]) < rows
    assert result.metrics["t_end"] == 70.0
    with pytest.raises(cartpole.Error, match=r"run\(video=True\): the run streams its tape"):
        cartpole.run(scenario, out=str(tmp_path / "video"), video=True)
    assert not cartpole.run(cartpole.compile(pd_scenario_path)).streamed
