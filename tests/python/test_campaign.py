"""cartpole.campaign (python/cartpole/campaign.py, python/src/campaign_binding.cc)."""

import pathlib

import numpy as np
import pytest

import cartpole

CAMPAIGN = str(pathlib.Path(__file__).resolve().parent / "data" / "python_pd_campaign.yaml")


def test_a_campaign_of_a_python_controller_on_two_threads_equals_one(tmp_path):
    one = cartpole.campaign.run(CAMPAIGN, tmp_path / "one", workers=1)
    two = cartpole.campaign.run(CAMPAIGN, tmp_path / "two", workers=2)
    assert len(one) == 6 and one.name == "python_pd_campaign"
    assert set(one.runs) == set(two.runs)
    for name, column in one.runs.items():
        if name == "wall_time_s":
            continue
        if column.dtype == np.float64:
            assert np.array_equal(column, two.runs[name], equal_nan=True), name  # nan: no value (never settled)
        else:
            assert np.array_equal(column, two.runs[name]), name
    assert one.runs["metric.theta_rms"].dtype == np.float64
    assert np.all(one.runs["vary.controller.kd_theta"] >= 3.0) and np.all(one.runs["vary.controller.kd_theta"] <= 5.0)
    assert list(one.runs["status"]) == ["completed"] * 6 and one.runs["passed"].all()
    assert one.summary["base"]["pass_rate"] == 1.0 and one.summary["runs_finished"] == 6
    assert (tmp_path / "one" / "summary.json").is_file()


def test_a_rerun_resumes_and_show_gives_a_runs_scenario(tmp_path):
    first = cartpole.campaign.run(CAMPAIGN, tmp_path / "c", workers=2)
    again = cartpole.campaign.run(CAMPAIGN, tmp_path / "c", workers=2)
    assert np.array_equal(first.runs["metric.theta_rms"], again.runs["metric.theta_rms"])
    shown = again.show(2)
    assert shown.startswith("# Run 2 of campaign 'python_pd_campaign'")
    assert "class: PdInPython" in shown
    assert f"kd_theta: {first.runs['vary.controller.kd_theta'][2]!r}" in shown


def test_load_refuses_what_is_not_a_campaign(tmp_path):
    with pytest.raises(cartpole.Error, match="no campaign database"):
        cartpole.campaign.load(tmp_path)
    (tmp_path / "campaign.sqlite").write_bytes(b"not a database")
    with pytest.raises(cartpole.Error):
        cartpole.campaign.load(tmp_path)
    with pytest.raises(ValueError, match="workers must be a positive number"):
        cartpole.campaign.run(CAMPAIGN, tmp_path / "x", workers=-1)


def test_process_workers_give_the_rows_of_one_thread(tmp_path, cartpole_exe):
    threads = cartpole.campaign.run(CAMPAIGN, tmp_path / "thread", workers=1, isolation="thread")
    processes = cartpole.campaign.run(CAMPAIGN, tmp_path / "process", workers=2, isolation="process",
                                      executable=cartpole_exe)
    assert (threads.isolation, processes.isolation) == ("thread", "process")
    assert set(threads.runs) == set(processes.runs)
    for name, column in threads.runs.items():
        if name == "wall_time_s":
            continue
        other = processes.runs[name]
        if column.dtype == np.float64:
            assert column.tobytes() == other.tobytes(), name  # bit for bit, nan included
        else:
            assert np.array_equal(column, other), name
    # The default: processes for a Python controller once an executable is known, else threads.
    assert cartpole.campaign.run(CAMPAIGN, tmp_path / "default", executable=cartpole_exe).isolation == "process"


def test_isolation_refusals(tmp_path, monkeypatch):
    monkeypatch.delenv("CARTPOLE_EXECUTABLE", raising=False)
    with pytest.raises(cartpole.Error, match=r"isolation='process'\): process workers are `cartpole` executables, "
                                             "and none is known: pass executable="):
        cartpole.campaign.run(CAMPAIGN, tmp_path / "p", isolation="process")
    with pytest.raises(ValueError, match="isolation must be 'thread', 'process' or None, got 'fork'"):
        cartpole.campaign.run(CAMPAIGN, tmp_path / "f", isolation="fork")
    assert not (tmp_path / "p" / "campaign.sqlite").exists() and not (tmp_path / "f").exists()
    assert cartpole.campaign.run(CAMPAIGN, tmp_path / "t", workers=1).isolation == "thread"  # no executable known
