"""Controllers written in Python (python/src/python_controller.cc)."""

import pathlib
import sys

import numpy as np
import pytest

import cartpole

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent / "data"))
import pd_in_python  # noqa: E402


def test_a_python_pd_gives_the_built_in_pds_tape_bit_for_bit(pd_scenario_path):
    scenario = cartpole.compile(pd_scenario_path)
    built_in = cartpole.run(scenario).tape
    python = cartpole.run(scenario, controller=pd_in_python.PdInPython()).tape
    assert sorted(built_in) == sorted(python)
    for name in built_in:
        assert np.array_equal(built_in[name], python[name]), name


def test_a_python_controller_run_is_deterministic(pd_scenario_path, tmp_path):
    scenario = cartpole.compile(pd_scenario_path)
    for name in ("a", "b"):
        cartpole.run(scenario, controller=pd_in_python.PdInPython(), out=str(tmp_path / name))
    assert (tmp_path / "a" / "telemetry.csv").read_bytes() == (tmp_path / "b" / "telemetry.csv").read_bytes()
    # scenario.yaml says whose controller ran.
    assert "type: python" in (tmp_path / "a" / "scenario.yaml").read_text()


def test_an_exception_ends_the_run_as_error_with_name_time_and_traceback(pd_scenario_path):
    result = cartpole.run(cartpole.compile(pd_scenario_path), controller=pd_in_python.RaisesAtSecondUpdate())
    assert result.status == "error"
    assert result.t_end == 0.002  # the second update, at the 500 Hz loop
    assert result.message.startswith("python controller 'RaisesAtSecondUpdate' at t = 0.002 s: update() raised an exception:\n")
    assert "Traceback (most recent call last):" in result.message
    assert "pd_in_python.py" in result.message and "ZeroDivisionError: float division by zero" in result.message
    assert result.metrics["status"] == "error"


def test_an_exception_in_reset_ends_the_run_at_its_first_update(pd_scenario_path):
    class FailsReset:
        def reset(self):
            raise RuntimeError("no gains")

        def update(self, sensed):
            return 0.0

    result = cartpole.run(cartpole.compile(pd_scenario_path), controller=FailsReset())
    assert result.status == "error" and result.t_end == 0.0
    assert "python controller 'FailsReset' at t = 0 s: reset() raised an exception:" in result.message
    assert "RuntimeError: no gains" in result.message


def test_a_non_finite_force_is_the_same_fault_as_a_built_in_controllers(pd_scenario_path):
    result = cartpole.run(cartpole.compile(pd_scenario_path), controller=pd_in_python.ReturnsNan())
    assert result.status == "diverged"
    assert result.message == "python controller 'ReturnsNan' at t = 0.012 s: update() returned a non-finite force F = nan N"


def test_a_force_that_is_not_a_number_is_an_error(pd_scenario_path):
    result = cartpole.run(cartpole.compile(pd_scenario_path), controller=pd_in_python.ReturnsText())
    assert result.status == "error"
    assert result.message == ("python controller 'ReturnsText' at t = 0 s: update() returned str 'push', "
                              "expected a number (the cart force in N)")


def test_numpy_scalars_and_ints_are_forces(pd_scenario_path):
    class NumpyForce:
        def reset(self):
            pass

        def update(self, sensed):
            return np.float64(2.0) if sensed.t < 0.5 else 1

    assert cartpole.run(cartpole.compile(pd_scenario_path), controller=NumpyForce()).status != "error"


def test_a_missing_method_is_refused_before_the_run(pd_scenario_path):
    with pytest.raises(cartpole.Error) as refused:
        cartpole.run(cartpole.compile(pd_scenario_path), controller=pd_in_python.NoUpdate())
    assert str(refused.value) == ("run(controller=...): python controller 'NoUpdate' has no method update(); a Python "
                                  "controller needs reset() and update(sensed) -> force, and may have channels()")


def test_channel_names_are_checked(pd_scenario_path):
    with pytest.raises(cartpole.Error, match="channels\\(\\) names a channel 'Force'; channel names must be snake_case"):
        cartpole.run(cartpole.compile(pd_scenario_path), controller=pd_in_python.BadChannelName())
    result = cartpole.run(cartpole.compile(pd_scenario_path), controller=pd_in_python.ChangesChannels())
    assert result.status == "error" and "it named 5 channels before the run, and must return the same" in result.message


def test_sensed_is_read_only_and_has_only_the_sensed_signals(pd_scenario_path):
    seen = []

    class Recorder:
        def reset(self):
            pass

        def update(self, sensed):
            seen.append(sensed)
            return 0.0

    cartpole.run(cartpole.compile(pd_scenario_path, overrides={"duration": 0.01}), controller=Recorder())
    first = seen[0]
    assert first.t == 0.0 and seen[1].t == 0.002
    assert abs(first.theta - 0.1) < 0.01  # noisy (noise_std 0.001 rad)
    assert not hasattr(first, "true_state") and not hasattr(first, "force")
    with pytest.raises(AttributeError):
        first.theta = 0.0


def test_ctrl_c_in_a_python_controller_stops_the_run_with_keyboard_interrupt(pd_scenario_path):
    import os
    import signal

    class PressesCtrlC(pd_in_python.PdInPython):
        def update(self, sensed):
            if sensed.t == 0.01:
                os.kill(os.getpid(), signal.SIGINT)
            return super().update(sensed)

    with pytest.raises(KeyboardInterrupt):
        cartpole.run(cartpole.compile(pd_scenario_path), controller=PressesCtrlC())


def test_a_scenario_naming_a_python_class_compiles_and_runs_from_python(pd_scenario_path):
    named = cartpole.compile(str(pathlib.Path(pd_scenario_path).with_name("pd_in_python.yaml")))
    assert named.controller_type == "python"
    assert "class: PdInPython" in named.resolved_yaml
    python = cartpole.run(named)
    built_in = cartpole.run(cartpole.compile(pd_scenario_path))
    assert python.controller_type == "python"
    for name in built_in.tape:
        assert np.array_equal(built_in.tape[name], python.tape[name]), name
