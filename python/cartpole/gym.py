"""A Gymnasium-style environment on cartpole's engine (docs/python.md, "Environment").

    env = cartpole.gym.CartPoleEnv("scenarios/paper_case2.yaml")
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(np.array([2.0]))

It follows Gymnasium's documented Env API (reset/step/close, observation_space, action_space,
metadata, np_random) and subclasses gymnasium.Env when gymnasium is importable; it does not need it.
cartpole.gym.VectorEnv (vector_env.py) steps n of them inside C++ per call.

- One step is one control period of the scenario (controller.rate_hz); the scenario's own
  controller is not used.
- Action: the cart force in N, shape (1,), float64, clipped to the actuator's force limit (the
  action space's bounds; infinite without a limit); info["force_clipped"] says when it was.
  The actuator's rate limit still applies after that (info["force_applied"]).
- Observation: the sensed signals [x, x_dot, theta, theta_dot] (noise, delay, quantization as
  the scenario's sensors say), float64, never the true state (info["true_state"] has it).
- terminated: the pole fell (|theta| > termination.fall_angle), the cart reached its track's end,
  or the state diverged. truncated: the scenario's duration was reached.
- Reward: by default +1.0 for every step taken, the termination step included (Gymnasium's
  CartPole rule); reward=callable(observation, force, terminated, info) -> float replaces it.
- render_mode="rgb_array": render() returns the current state as an H x W x 3 uint8 RGB array
  drawn by the videos' OSMesa renderer at the scenario's outputs.video settings (width, height,
  camera); metadata["render_fps"] is the control rate (one frame per step).
- Seeding: reset(seed=s) seeds the sensors' noise with s (and np_random), so two resets with the
  same seed give identical episodes; reset() without a seed uses the scenario's seed the first
  time and a seed drawn from np_random after that (each episode's own noise).
"""

import math

import numpy as np

from . import _cartpole
from .spaces import make_box
from .vector_env import VectorEnv  # noqa: F401  (cartpole.gym.VectorEnv: n environments per call)

try:  # pragma: no cover - depends on the machine
    import gymnasium as _gymnasium

    _EnvBase = _gymnasium.Env
except ImportError:
    _EnvBase = object

_TERMINAL = ("fell", "track_limit", "diverged")


class CartPoleEnv(_EnvBase):
    """CartPoleEnv(scenario, render_mode=None, reward=None): a scenario (a cartpole.Scenario or a
    scenario file's path) as a Gymnasium-style environment. render_mode: None or "rgb_array"
    (when this cartpole was built with render/: cartpole._cartpole.has_rendering)."""

    metadata = {"render_modes": ["rgb_array"] if _cartpole.has_rendering else []}

    def __init__(self, scenario, render_mode=None, reward=None):
        if isinstance(scenario, str):
            scenario = _cartpole.compile(scenario)
        if not isinstance(scenario, _cartpole.Scenario):
            raise TypeError(f"CartPoleEnv: scenario must be a cartpole.Scenario or a path, got {type(scenario).__name__}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"CartPoleEnv: render_mode {render_mode!r} is not available; the render modes are "
                             f"{self.metadata['render_modes']} (None: no rendering)")
        if reward is not None and not callable(reward):
            raise TypeError("CartPoleEnv: reward must be callable(observation, force, terminated, info) -> float")
        self.scenario = scenario
        self.render_mode = render_mode
        self.metadata = dict(self.metadata, render_fps=scenario.control_rate_hz)
        self._renderer = _cartpole.FrameRenderer(scenario) if render_mode == "rgb_array" else None
        # None: the default, +1.0 per step (without a call per step).
        self.reward_function = reward
        limit = scenario.force_limit
        self._force_limit = float(limit)
        self.action_space = make_box(-limit, limit, (1,), np.float64)
        self.observation_space = make_box(-np.inf, np.inf, (4,), np.float64)
        self._np_random = np.random.default_rng(scenario.seed)
        self._simulation = None
        self._episode_ended = True

    @property
    def np_random(self):
        """The environment's numpy Generator (seeded by reset(seed=...))."""
        return self._np_random

    @property
    def unwrapped(self):
        return self

    def reset(self, *, seed=None, options=None):
        """Starts an episode: returns (observation, info)."""
        if options:
            raise ValueError(f"CartPoleEnv.reset: no options are supported, got {sorted(options)}; the scenario "
                             "(cartpole.compile overrides) sets the initial state")
        if seed is not None:
            self._np_random = np.random.default_rng(seed)
            sensor_seed = int(seed)
        elif self._simulation is None:
            sensor_seed = self.scenario.seed
        else:
            sensor_seed = int(self._np_random.integers(0, 2**63 - 1))
        if self._simulation is None:
            self._simulation = _cartpole.Simulation(self.scenario, seed=sensor_seed)
        else:
            self._simulation.reset(seed=sensor_seed)
        self._episode_ended = False
        return self._simulation.observation, self._simulation._env_info(0.0, 0.0)

    def step(self, action):
        """One control period with the cart force `action` [N]: returns
        (observation, reward, terminated, truncated, info)."""
        if self._simulation is None or self._episode_ended:
            raise RuntimeError("CartPoleEnv.step: call reset() first" if self._simulation is None else
                               "CartPoleEnv.step: the episode ended (terminated or truncated); call reset()")
        # The common case, a float64 array of shape (1,), without numpy's per-call overhead.
        if type(action) is np.ndarray and action.shape == (1,):
            requested = float(action[0])
        else:
            requested = np.asarray(action, dtype=np.float64).reshape(-1)
            if requested.shape != (1,):
                raise ValueError(f"CartPoleEnv.step: the action is the cart force, shape (1,), got shape {np.shape(action)}")
            requested = float(requested[0])
        if not math.isfinite(requested):
            raise ValueError(f"CartPoleEnv.step: the force must be finite, got {requested}")
        observation, status, info, force = self._simulation._env_step(requested, self._force_limit)
        terminated = status in _TERMINAL
        truncated = status == "completed"
        self._episode_ended = terminated or truncated
        reward = 1.0 if self.reward_function is None else float(self.reward_function(observation, force, terminated, info))
        return observation, reward, terminated, truncated, info

    def render(self):
        """With render_mode "rgb_array": the current state as an H x W x 3 uint8 array; else None."""
        if self._renderer is None:
            return None
        if self._simulation is None:
            raise RuntimeError("CartPoleEnv.render: call reset() first")
        return self._renderer.render(self._simulation)

    def close(self):
        """Releases the simulation and the renderer."""
        self._simulation = None
        self._renderer = None
        self._episode_ended = True
