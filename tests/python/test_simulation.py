"""cartpole.Simulation: a scenario stepped from Python (python/src/stepwise_simulation.cc)."""

import numpy as np
import pytest

import cartpole


def pd_force(sensed):
    # The scenario's PD gains, term by term in the built-in PD's order.
    terms = (40.0 * sensed.theta, 4.0 * sensed.theta_dot, 1.0 * sensed.x, 2.0 * sensed.x_dot)
    return terms[0] + terms[1] + terms[2] + terms[3]


def test_stepping_with_the_pd_law_is_the_built_in_pd_run_bit_for_bit(pd_scenario_path):
    scenario = cartpole.compile(pd_scenario_path)
    tape = cartpole.run(scenario).tape
    sim = cartpole.Simulation(scenario)
    assert sim.time == 0.0 and sim.status == "running"
    steps = 0
    while sim.status == "running":
        row = int(round(sim.time / 0.001))
        assert sim.sensed.theta == tape["sensed_theta"][row]
        assert sim.true_state["theta"] == tape["theta"][row] and sim.true_state["x_dot"] == tape["x_dot"][row]
        sim.step(pd_force(sim.sensed))
        steps += 1
    assert sim.status == "completed" and sim.time == 1.0 and steps == 500
    assert sim.true_state["theta"] == tape["theta"][-1]


def test_snapshot_and_restore_are_exact(pd_scenario_path):
    sim = cartpole.Simulation(cartpole.compile(pd_scenario_path))
    for _ in range(100):
        sim.step(pd_force(sim.sensed))
    saved = sim.snapshot()
    assert saved.time == pytest.approx(0.2) and saved.status == "running"

    def trajectory():
        rows = []
        for _ in range(150):  # through the disturbance window and the noise
            sim.step(pd_force(sim.sensed) + 0.5)
            rows.append((sim.time, sim.sensed.theta, sim.sensed.x, sim.true_state["theta"], sim.applied_force))
        return rows

    first = trajectory()
    sim.restore(saved)
    assert sim.time == saved.time
    assert trajectory() == first


def test_a_seed_changes_the_noise_and_the_same_seed_repeats_it(pd_scenario_path):
    scenario = cartpole.compile(pd_scenario_path)

    def sensed_thetas(sim):
        out = []
        for _ in range(20):
            sim.step(0.0)
            out.append(sim.sensed.theta)
        return out

    a = cartpole.Simulation(scenario, seed=11)
    b = cartpole.Simulation(scenario, seed=11)
    c = cartpole.Simulation(scenario, seed=12)
    run_a = sensed_thetas(a)
    assert run_a == sensed_thetas(b) and run_a != sensed_thetas(c)
    a.reset()
    assert a.time == 0.0 and sensed_thetas(a) == run_a
    a.reset(seed=12)
    assert a.seed == 12 and sensed_thetas(a) == sensed_thetas(cartpole.Simulation(scenario, seed=12))


def test_the_actuator_limits_the_force(pd_scenario_path):
    sim = cartpole.Simulation(cartpole.compile(pd_scenario_path))
    sim.step(100.0)
    assert sim.applied_force == 8.0
    assert np.array_equal(sim.observation, [sim.sensed.x, sim.sensed.x_dot, sim.sensed.theta, sim.sensed.theta_dot])


def test_a_fall_ends_the_run_and_further_steps_are_refused(pd_scenario_path):
    sim = cartpole.Simulation(cartpole.compile(pd_scenario_path, overrides={"termination.fall_angle": 0.3}))
    while sim.status == "running":
        sim.step(-8.0)
    assert sim.status == "fell" and abs(sim.true_state["theta"]) > 0.3
    with pytest.raises(cartpole.Error, match=r"step\(\): the run ended \(fell at t = .* s: \|theta\| exceeded the fall angle\); call reset\(\)"):
        sim.step(0.0)
    sim.reset()
    assert sim.status == "running" and sim.time == 0.0


def test_a_non_finite_force_is_refused(pd_scenario_path):
    sim = cartpole.Simulation(cartpole.compile(pd_scenario_path))
    with pytest.raises(cartpole.Error, match=r"step\(force\): the force must be finite, got nan N"):
        sim.step(float("nan"))


def test_a_snapshot_of_another_scenario_is_refused(pd_scenario_path):
    one = cartpole.Simulation(cartpole.compile(pd_scenario_path))
    other = cartpole.Simulation(cartpole.compile(pd_scenario_path))
    with pytest.raises(cartpole.Error, match="snapshot is of a simulation of another scenario"):
        other.restore(one.snapshot())
