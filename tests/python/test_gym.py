"""cartpole.gym.CartPoleEnv and cartpole.spaces.Box (python/cartpole/gym.py, spaces.py)."""

import numpy as np
import pytest

import cartpole
import cartpole.gym
import cartpole.spaces


@pytest.fixture
def env(pd_scenario_path):
    return cartpole.gym.CartPoleEnv(cartpole.compile(pd_scenario_path))


def test_spaces_shapes_dtypes_and_bounds(env):
    assert env.action_space.shape == (1,) and env.action_space.dtype == np.float64
    assert env.action_space.low[0] == -8.0 and env.action_space.high[0] == 8.0
    assert env.observation_space.shape == (4,) and env.observation_space.dtype == np.float64
    obs, info = env.reset(seed=5)
    assert obs.shape == (4,) and obs.dtype == np.float64 and env.observation_space.contains(obs)
    assert info["time"] == 0.0 and info["status"] == "running"
    assert env.action_space.contains(env.action_space.sample())


def test_the_observation_is_the_sensed_state_not_the_true_one(env):
    obs, info = env.reset(seed=5)
    obs, *_ , info = env.step(np.array([0.0]))
    assert obs[2] != info["true_state"]["theta"]  # noisy sensors
    assert abs(obs[2] - info["true_state"]["theta"]) < 0.01


def test_reset_with_a_seed_twice_gives_identical_episodes(env):
    def episode(seed):
        obs, _ = env.reset(seed=seed)
        rows = [obs]
        for k in range(50):
            obs, reward, terminated, truncated, _ = env.step(np.array([np.sin(0.1 * k)]))
            rows.append(obs)
        return np.array(rows)

    first = episode(3)
    assert np.array_equal(first, episode(3))
    assert not np.array_equal(first, episode(4))
    # Without a seed, each episode draws its own noise.
    env.reset(seed=3)
    a = episode(None)
    assert not np.array_equal(a, episode(None))


def test_truncated_at_the_scenarios_duration(pd_scenario_path):
    env = cartpole.gym.CartPoleEnv(cartpole.compile(pd_scenario_path, overrides={"duration": 0.02}))
    obs, _ = env.reset(seed=1)
    outcomes = []
    terminated = truncated = False
    while not (terminated or truncated):
        obs, reward, terminated, truncated, info = env.step(np.array([40.0 * obs[2] + 4.0 * obs[3]]))
        outcomes.append((reward, terminated, truncated))
    assert len(outcomes) == 10 and outcomes[-1] == (1.0, False, True) and info["time"] == 0.02
    with pytest.raises(RuntimeError, match="the episode ended"):
        env.step(np.array([0.0]))


def test_terminated_on_a_fall_with_the_clip_reported(pd_scenario_path):
    env = cartpole.gym.CartPoleEnv(cartpole.compile(pd_scenario_path, overrides={"termination.fall_angle": 0.2}))
    env.reset(seed=1)
    terminated = truncated = False
    steps = 0
    while not (terminated or truncated):
        obs, reward, terminated, truncated, info = env.step(np.array([-50.0]))
        steps += 1
    assert terminated and not truncated and info["status"] == "fell"
    assert info["force_requested"] == -50.0 and info["force_clipped"] and info["force_applied"] == -8.0
    assert steps < 500


def test_a_reward_function_replaces_the_default(pd_scenario_path):
    env = cartpole.gym.CartPoleEnv(cartpole.compile(pd_scenario_path),
                                   reward=lambda obs, force, terminated, info: -obs[2] ** 2 - 0.001 * force ** 2)
    obs, _ = env.reset(seed=1)
    obs2, reward, *_ = env.step(np.array([1.0]))
    assert reward == pytest.approx(-obs2[2] ** 2 - 0.001)


def test_bad_actions_and_options_are_refused(env):
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(np.array([0.0]))
    env.reset(seed=1)
    with pytest.raises(ValueError, match=r"shape \(1,\), got shape \(2,\)"):
        env.step(np.array([0.0, 1.0]))
    with pytest.raises(ValueError, match="the force must be finite"):
        env.step(np.array([np.nan]))
    with pytest.raises(ValueError, match="no options are supported"):
        env.reset(options={"initial_state": 0.1})
    with pytest.raises(ValueError, match=r"render_mode 'human' is not available; the render modes are \['rgb_array'\]"):
        cartpole.gym.CartPoleEnv(env.scenario, render_mode="human")


def test_rgb_array_frames(pd_scenario_path):
    env = cartpole.gym.CartPoleEnv(cartpole.compile(pd_scenario_path, overrides={"outputs.video.width": 160,
                                                                                 "outputs.video.height": 120}),
                                   render_mode="rgb_array")
    assert env.metadata["render_fps"] == 500.0
    env.reset(seed=1)
    first = env.render()
    assert first.shape == (120, 160, 3) and first.dtype == np.uint8
    for _ in range(100):
        env.step(np.array([8.0]))
    second = env.render()
    assert second.shape == first.shape and not np.array_equal(first, second)  # the cart moved
    # The background colour at the top left corner.
    assert np.all(np.abs(first[0, 0].astype(int) - np.array([0.83, 0.89, 0.95]) * 255) <= 2)
    assert cartpole.gym.CartPoleEnv(env.scenario).render() is None
    env.close()


def test_the_stand_in_box(monkeypatch):
    box = cartpole.spaces.Box(low=-1.0, high=np.array([1.0, np.inf]), dtype=np.float64, seed=2)
    assert box.shape == (2,) and box.dtype == np.float64
    samples = np.array([box.sample() for _ in range(200)])
    assert np.all(samples[:, 0] >= -1.0) and np.all(samples[:, 0] <= 1.0) and np.all(samples[:, 1] >= -1.0)
    assert box.contains(np.array([0.0, 5.0])) and not box.contains(np.array([2.0, 0.0]))
    assert not box.contains(np.array([0.0])) and not box.contains("text")
    box.seed(7)
    first = box.sample()
    box.seed(7)
    assert np.array_equal(first, box.sample())
    with pytest.raises(ValueError, match="low must not exceed high"):
        cartpole.spaces.Box(1.0, 0.0, shape=(1,))


@pytest.mark.skipif(not cartpole._cartpole.has_rendering, reason="cartpole built without render/")
def test_video_writer_of_rendered_frames(pd_scenario_path, tmp_path):
    env = cartpole.gym.CartPoleEnv(cartpole.compile(pd_scenario_path, overrides={"outputs.video.width": 160,
                                                                                 "outputs.video.height": 120}),
                                   render_mode="rgb_array")
    env.reset(seed=1)
    with cartpole.VideoWriter(str(tmp_path / "v.mp4"), 160, 120, 25.0) as video:
        for _ in range(3):
            video.write(env.render())
            env.step(np.array([8.0]))
        with pytest.raises(ValueError, match=r"expected a frame of shape \(120, 160, 3\), uint8"):
            video.write(np.zeros((120, 161, 3), dtype=np.uint8))
    assert video.frames == 3 and (tmp_path / "v.mp4").read_bytes()[4:8] == b"ftyp"
    # A block that raises publishes nothing.
    with pytest.raises(RuntimeError):
        with cartpole.VideoWriter(str(tmp_path / "w.mp4"), 160, 120, 25.0) as video:
            video.write(env.render())
            raise RuntimeError("stop")
    del video
    assert not (tmp_path / "w.mp4").exists()
    with pytest.raises(cartpole.Error, match="no/such/dir"):
        cartpole.VideoWriter(str(tmp_path / "no" / "such" / "dir" / "v.mp4"), 160, 120, 25.0)
