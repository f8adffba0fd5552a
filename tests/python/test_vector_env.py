"""cartpole.gym.VectorEnv (python/cartpole/vector_env.py, python/src/vector_simulation.cc)."""

import numpy as np
import pytest

import cartpole
import cartpole.gym


@pytest.fixture
def short_scenario(pd_scenario_path):
    # 10 steps per episode at 500 Hz: truncation and autoreset within a few steps.
    return cartpole.compile(pd_scenario_path, overrides={"duration": 0.02})


def test_shapes_dtypes_spaces_and_infos(pd_scenario_path):
    envs = cartpole.gym.VectorEnv(pd_scenario_path, 3)
    assert envs.num_envs == 3 and str(getattr(envs.metadata["autoreset_mode"], "value", envs.metadata["autoreset_mode"])) == "NextStep"
    assert envs.single_observation_space.shape == (4,) and envs.single_action_space.shape == (1,)
    assert envs.observation_space.shape == (3, 4) and envs.action_space.shape == (3, 1)
    assert envs.action_space.low[0, 0] == -8.0 and envs.single_action_space.high[0] == 8.0
    obs, infos = envs.reset(seed=5)
    assert obs.shape == (3, 4) and obs.dtype == np.float64 and envs.observation_space.contains(obs)
    assert np.array_equal(infos["time"], np.zeros(3)) and list(infos["status"]) == ["running"] * 3
    obs, rewards, terminated, truncated, infos = envs.step(envs.action_space.sample())
    assert obs.shape == (3, 4) and obs.dtype == np.float64
    assert rewards.shape == (3,) and rewards.dtype == np.float64 and np.array_equal(rewards, np.ones(3))
    assert terminated.shape == truncated.shape == (3,) and terminated.dtype == truncated.dtype == np.bool_
    for key in ("time", "status", "force_requested", "force_clipped", "force_applied", "true_state"):
        assert infos[key].shape[0] == 3 and infos["_" + key].dtype == np.bool_ and infos["_" + key].all()
    assert infos["true_state"].shape == (3, 4) and np.allclose(infos["time"], 0.002)


def test_actions_of_shape_n_or_n_by_1_and_clipping(pd_scenario_path):
    a, b = cartpole.gym.VectorEnv(pd_scenario_path, 2), cartpole.gym.VectorEnv(pd_scenario_path, 2)
    a.reset(seed=1)
    b.reset(seed=1)
    first = a.step(np.array([20.0, -1.0]))
    second = b.step(np.array([[20.0], [-1.0]]))
    assert np.array_equal(first[0], second[0])
    infos = first[4]
    assert list(infos["force_clipped"]) == [True, False] and list(infos["force_requested"]) == [20.0, -1.0]
    assert infos["force_applied"][0] == 8.0


def test_bad_input_is_refused(pd_scenario_path):
    envs = cartpole.gym.VectorEnv(pd_scenario_path, 2)
    with pytest.raises(RuntimeError, match="call reset"):
        envs.step(np.zeros(2))
    envs.reset(seed=1)
    with pytest.raises(ValueError, match=r"shape \(2,\) or \(2, 1\), got shape \(3,\)"):
        envs.step(np.zeros(3))
    with pytest.raises(cartpole.Error, match="environment 1: the force must be finite, got nan N"):
        envs.step(np.array([0.0, np.nan]))
    with pytest.raises(ValueError, match=r"expected one seed per environment \(2\), got 3"):
        envs.reset(seed=[1, 2, 3])
    with pytest.raises(ValueError, match="n must be a whole number of environments >= 1, got 0"):
        cartpole.gym.VectorEnv(pd_scenario_path, 0)
    with pytest.raises(ValueError, match="no options are supported"):
        envs.reset(options={"x": 1})


def test_next_step_autoreset(short_scenario):
    envs = cartpole.gym.VectorEnv(short_scenario, 2)
    first_obs, _ = envs.reset(seed=4)
    for k in range(10):
        obs, rewards, terminated, truncated, infos = envs.step(np.zeros(2))
    # The 10th step ends the episodes (the scenario's duration): truncated, its last observation.
    assert list(truncated) == [True, True] and not terminated.any() and np.allclose(infos["time"], 0.02)
    assert list(infos["status"]) == ["completed", "completed"] and np.array_equal(rewards, np.ones(2))
    # The next step resets instead (its action ignored): the new episode's first row, reward 0.
    obs, rewards, terminated, truncated, infos = envs.step(np.array([5.0, -5.0]))
    assert np.array_equal(rewards, np.zeros(2)) and not terminated.any() and not truncated.any()
    assert np.array_equal(infos["time"], np.zeros(2)) and list(infos["status"]) == ["running"] * 2
    assert np.array_equal(infos["force_applied"], np.zeros(2))
    # Its seed is drawn from each environment's generator: another episode's noise than the first.
    assert not np.array_equal(obs, first_obs)
    obs, rewards, *_ = envs.step(np.zeros(2))
    assert np.array_equal(rewards, np.ones(2))


def test_equals_n_independent_cartpole_envs(short_scenario):
    n, seed = 3, 11
    envs = cartpole.gym.VectorEnv(short_scenario, n)
    singles = [cartpole.gym.CartPoleEnv(short_scenario) for _ in range(n)]
    obs, _ = envs.reset(seed=seed)
    expected = np.array([env.reset(seed=seed + i)[0] for i, env in enumerate(singles)])
    assert np.array_equal(obs, expected)
    ended = [False] * n
    actions = np.random.default_rng(0)
    for _ in range(25):  # two autoresets per environment
        forces = actions.uniform(-10.0, 10.0, size=n)
        obs, rewards, terminated, truncated, _ = envs.step(forces)
        for i, env in enumerate(singles):
            if ended[i]:
                row, reward, term, trunc = env.reset()[0], 0.0, False, False
            else:
                row, reward, term, trunc, _ = env.step(np.array([forces[i]]))
            ended[i] = term or trunc
            assert np.array_equal(obs[i], row) and rewards[i] == reward
            assert terminated[i] == term and truncated[i] == trunc


def test_seeding_is_deterministic(pd_scenario_path):
    def rollout(envs, seed):
        rows = [envs.reset(seed=seed)[0]]
        for k in range(20):
            rows.append(envs.step(np.full(4, np.sin(0.3 * k)))[0])
        return np.array(rows)

    a, b = cartpole.gym.VectorEnv(pd_scenario_path, 4), cartpole.gym.VectorEnv(pd_scenario_path, 4)
    first = rollout(a, 2)
    assert np.array_equal(first, rollout(b, 2)) and np.array_equal(first, rollout(a, 2))
    assert not np.array_equal(first, rollout(a, 3))
    # Environment i has seed s + i: the same as naming the seeds one by one.
    listed = cartpole.gym.VectorEnv(pd_scenario_path, 4)
    assert np.array_equal(listed.reset(seed=[2, 3, 4, 5])[0], first[0])
    # The environments differ from one another (each its own noise).
    assert not np.array_equal(first[:, 0], first[:, 1])


def test_a_reward_function_replaces_the_default(pd_scenario_path):
    envs = cartpole.gym.VectorEnv(pd_scenario_path, 2, reward=lambda obs, forces, terminated, infos: -obs[:, 2] ** 2)
    envs.reset(seed=1)
    obs, rewards, *_ = envs.step(np.zeros(2))
    assert np.array_equal(rewards, -obs[:, 2] ** 2)
    bad = cartpole.gym.VectorEnv(pd_scenario_path, 2, reward=lambda *args: 1.0)
    bad.reset(seed=1)
    with pytest.raises(ValueError, match=r"must return shape \(2,\), got \(\)"):
        bad.step(np.zeros(2))
