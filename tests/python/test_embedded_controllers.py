"""Controller type python in scenario files, run by the `cartpole` command's embedded interpreter
(python/src/embedded_interpreter.cc, python_controller_type.cc). These run the command only, never
import the extension, so the asan preset runs them on the instrumented command."""

import json
import pathlib
import subprocess


DATA = pathlib.Path(__file__).resolve().parent / "data"
SCENARIO = str(DATA / "pd_in_python.yaml")


def cartpole(exe, *args):
    return subprocess.run([exe, *args], capture_output=True, text=True)


def test_a_python_pd_from_a_scenario_file_gives_the_built_in_pds_telemetry(cartpole_exe, tmp_path):
    python = cartpole(cartpole_exe, "run", SCENARIO, "--out", str(tmp_path / "python"), "--quiet")
    assert python.returncode == 0, python.stderr
    built_in = cartpole(cartpole_exe, "run", str(DATA / "pd_noisy.yaml"), "--out", str(tmp_path / "pd"), "--quiet")
    assert built_in.returncode == 0, built_in.stderr
    telemetry = (tmp_path / "python" / "telemetry.csv").read_bytes()
    assert telemetry == (tmp_path / "pd" / "telemetry.csv").read_bytes()
    # Deterministic: the same bytes again.
    again = cartpole(cartpole_exe, "run", SCENARIO, "--out", str(tmp_path / "again"), "--quiet")
    assert again.returncode == 0 and (tmp_path / "again" / "telemetry.csv").read_bytes() == telemetry
    resolved = (tmp_path / "python" / "scenario.yaml").read_text()
    assert "type: python" in resolved and "module: pd_in_python" in resolved and "class: PdInPython" in resolved


def refusal(exe, *overrides):
    args = ["run", SCENARIO, "--out", "/nonexistent/never_written", "--quiet"]
    for item in overrides:
        args += ["--set", item]
    result = cartpole(exe, *args)
    assert result.returncode == 1, result.stderr
    assert result.stderr.startswith("error: "), result.stderr
    return result.stderr


def copy_of_the_scenario(tmp_path, name, old, new):
    scenario = tmp_path / name
    text = (DATA / "pd_in_python.yaml").read_text().replace("../../../models", str(DATA.parents[2] / "models"))
    assert old in text
    scenario.write_text(text.replace(old, new))
    return scenario


def test_a_module_that_is_not_there(cartpole_exe, tmp_path):
    scenario = copy_of_the_scenario(tmp_path, "no_such_module.yaml", "module: pd_in_python", "module: no_such_module")
    result = cartpole(cartpole_exe, "run", str(scenario), "--out", str(tmp_path / "out"))
    assert result.returncode == 1
    assert result.stderr == (f"error: {scenario}:13: controller.module: no Python module 'no_such_module' in {tmp_path} "
                             "(the scenario file's directory) or on sys.path (No module named 'no_such_module')\n")
    assert not (tmp_path / "out").exists()
    # Given with --set, the message names the override.
    message = refusal(cartpole_exe, "controller.module=no_such_module")
    assert f"pd_in_python.yaml: --set controller.module: no Python module 'no_such_module' in {DATA}" in message


def test_a_class_that_is_not_there(cartpole_exe):
    message = refusal(cartpole_exe, "controller.class=PdInPyton")
    assert message == (f"error: {SCENARIO}: --set controller.class: module 'pd_in_python' ({DATA / 'pd_in_python.py'}) "
                       "has no class 'PdInPyton'\n")


def test_a_class_without_update(cartpole_exe):
    message = refusal(cartpole_exe, "controller.class=NoUpdate")
    assert message == (f"error: {SCENARIO}: --set controller.class: python controller 'NoUpdate' has no method update(); "
                       "a Python controller needs reset() and update(sensed) -> force, and may have channels()\n")


def test_a_constructor_that_refuses_its_arguments(cartpole_exe):
    message = refusal(cartpole_exe, "controller.gain=3")
    assert f"error: {SCENARIO}:14: controller.class: PdInPython(" in message
    assert "TypeError" in message and "gain" in message


def test_missing_module_and_class_keys(cartpole_exe, tmp_path):
    scenario = copy_of_the_scenario(tmp_path, "no_module.yaml", "  module: pd_in_python\n", "")
    result = cartpole(cartpole_exe, "run", str(scenario), "--out", str(tmp_path / "out"))
    assert result.returncode == 1
    assert result.stderr == (f"error: {scenario}: controller.module: missing; controller type 'python' needs the "
                             "Python module that defines the controller class\n")


def test_an_exception_during_the_run_ends_it_as_error(cartpole_exe, tmp_path):
    out = tmp_path / "raises"
    result = cartpole(cartpole_exe, "run", SCENARIO, "--out", str(out), "--quiet",
                      "--set", "controller.class=RaisesAtSecondUpdate")
    assert result.returncode == 3
    assert "error at t = 0.002 s: python controller 'RaisesAtSecondUpdate' at t = 0.002 s: update() raised" in result.stderr
    assert "ZeroDivisionError: float division by zero" in result.stderr
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["status"] == "error" and "Traceback (most recent call last):" in metrics["message"]


def test_a_campaign_of_a_python_controller_on_three_threads_equals_one(cartpole_exe, tmp_path):
    import sqlite3

    def runs(workers):
        out = tmp_path / f"workers_{workers}"
        result = cartpole(cartpole_exe, "campaign", str(DATA / "python_pd_campaign.yaml"), "--out", str(out),
                          "--workers", str(workers), "--quiet", "--no-report")
        assert result.returncode == 0, result.stderr
        with sqlite3.connect(out / "campaign.sqlite") as db:
            columns = [row[1] for row in db.execute("pragma table_info(runs)")]
            rows = db.execute("select * from runs order by run_index").fetchall()
        # Everything but the wall time, which is the machine's.
        return [tuple(v for c, v in zip(columns, row) if c != "wall_time_s") for row in rows]

    one = runs(1)
    assert len(one) == 6 and all("completed" in row for row in one)
    assert runs(3) == one


def campaign_rows(directory):
    import sqlite3
    with sqlite3.connect(f"file:{directory / 'campaign.sqlite'}?mode=ro", uri=True) as db:
        names = [row[1] for row in db.execute("PRAGMA table_info(runs)") if row[1] != "wall_time_s"]
        quoted = ", ".join('"' + name + '"' for name in names)
        return names, db.execute(f"SELECT {quoted} FROM runs ORDER BY run_index, configuration").fetchall()


def test_a_python_controller_campaign_on_process_workers_equals_one_thread(cartpole_exe, tmp_path):
    campaign = str(DATA / "python_pd_campaign.yaml")
    processes = cartpole(cartpole_exe, "campaign", campaign, "--out", str(tmp_path / "p"), "--workers", "2", "--no-report")
    assert processes.returncode == 0, processes.stderr
    assert "(shard 1/1, process workers)" in processes.stdout  # the default for a python controller
    thread = cartpole(cartpole_exe, "campaign", campaign, "--out", str(tmp_path / "t"), "--workers", "1",
                      "--isolation", "thread", "--no-report")
    assert thread.returncode == 0, thread.stderr
    assert "(shard 1/1, thread workers)" in thread.stdout
    names, rows = campaign_rows(tmp_path / "p")
    assert len(rows) == 6 and any(name.startswith("metric.") for name in names)
    assert (names, rows) == campaign_rows(tmp_path / "t")  # REALs as stored: bit for bit
