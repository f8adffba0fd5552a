"""cartpole.gym.VectorEnv: n environments of one scenario stepped inside C++ by one call
(docs/python.md, "Vector environment"), with Gymnasium's vector API.

    envs = cartpole.gym.VectorEnv("scenarios/paper_case2.yaml", 64)
    obs, infos = envs.reset(seed=1)                  # obs: (64, 4); environment i seeded 1 + i
    obs, rewards, terminated, truncated, infos = envs.step(np.zeros(64))

- Environment i is exactly a CartPoleEnv of the scenario reset with seed s + i (reset(seed=s)), or
  with scenario.seed + i for the first reset() without a seed; later episodes draw their seeds from
  environment i's own generator, as CartPoleEnv.reset() does. reset(seed=[s0, s1, ...]) names each.
- Actions: shape (n,) or (n, 1), the cart force in N, clipped to the actuator's force limit.
- Autoreset: next-step (Gymnasium 1.x's default, metadata["autoreset_mode"]): the step that ends
  an episode returns its last observation with terminated or truncated; the next step() ignores
  that environment's action and resets it, returning the new episode's first observation, reward
  0.0 and terminated = truncated = False.
- Rewards: +1.0 per step taken (CartPoleEnv's default) and 0.0 on the reset step;
  reward=callable(observations, forces, terminated, infos) -> (n,) replaces the first.
- infos: Gymnasium's vector form, each key an array of n values with a boolean mask "_<key>"
  (all True: every environment reports every key): time, status (str), force_requested,
  force_clipped, force_applied, true_state (n, 4: x, x_dot, theta, theta_dot).
- The n environments step in one C++ loop without the GIL, one after the other (no threads).
"""

import numpy as np

from . import _cartpole
from .spaces import make_box

try:  # pragma: no cover - depends on the machine
    import gymnasium.vector as _gymnasium_vector

    _VectorEnvBase = _gymnasium_vector.VectorEnv
    _NEXT_STEP = getattr(getattr(_gymnasium_vector, "AutoresetMode", None), "NEXT_STEP", "NextStep")
except ImportError:
    _VectorEnvBase = object
    _NEXT_STEP = "NextStep"

_STATUS_NAMES = np.array(_cartpole.vector_status_names, dtype=object)
_TERMINAL_CODES = np.array([name in ("fell", "track_limit", "diverged") for name in _cartpole.vector_status_names])
_COMPLETED_CODE = _cartpole.vector_status_names.index("completed")
_INFO_KEYS = ("time", "status", "force_requested", "force_clipped", "force_applied", "true_state")


class VectorEnv(_VectorEnvBase):
    """VectorEnv(scenario, n, reward=None): n environments of a scenario (a cartpole.Scenario or a
    scenario file's path) stepped by one call into C++, with Gymnasium's vector API and next-step
    autoreset (the module docstring says the rules)."""

    metadata = {"autoreset_mode": _NEXT_STEP, "render_modes": []}

    def __init__(self, scenario, n, reward=None):
        if isinstance(scenario, str):
            scenario = _cartpole.compile(scenario)
        if not isinstance(scenario, _cartpole.Scenario):
            raise TypeError(f"VectorEnv: scenario must be a cartpole.Scenario or a path, got {type(scenario).__name__}")
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
            raise ValueError(f"VectorEnv: n must be a whole number of environments >= 1, got {n!r}")
        if reward is not None and not callable(reward):
            raise TypeError("VectorEnv: reward must be callable(observations, forces, terminated, infos) -> (n,) array")
        self.scenario = scenario
        self.num_envs = int(n)
        self.render_mode = None
        self.metadata = dict(self.metadata, render_fps=scenario.control_rate_hz)
        self.reward_function = reward
        self._force_limit = float(scenario.force_limit)
        self.single_action_space = make_box(-self._force_limit, self._force_limit, (1,), np.float64)
        self.single_observation_space = make_box(-np.inf, np.inf, (4,), np.float64)
        self.action_space = make_box(-self._force_limit, self._force_limit, (self.num_envs, 1), np.float64)
        self.observation_space = make_box(-np.inf, np.inf, (self.num_envs, 4), np.float64)
        self._vector = None
        self._generators = None
        self._np_random = np.random.default_rng(scenario.seed)
        self._autoreset = np.zeros(self.num_envs, dtype=bool)
        self._no_seeds = np.zeros(self.num_envs, dtype=np.uint64)
        self.closed = False

    @property
    def np_random(self):
        """The vector's numpy Generator (seeded by reset(seed=...))."""
        return self._np_random

    @property
    def unwrapped(self):
        return self

    def reset(self, *, seed=None, options=None):
        """Starts an episode in every environment: returns (observations (n, 4), infos)."""
        if options:
            raise ValueError(f"VectorEnv.reset: no options are supported, got {sorted(options)}; the scenario "
                             "(cartpole.compile overrides) sets the initial state")
        if self.closed:
            raise RuntimeError("VectorEnv.reset: the environment was closed")
        if seed is None and self._vector is not None:
            seeds = [int(g.integers(0, 2**63 - 1)) for g in self._generators]
        else:
            seeds = self._seeds_of(self.scenario.seed if seed is None else seed)
            self._generators = [np.random.default_rng(s) for s in seeds]
            self._np_random = np.random.default_rng(seeds[0])
        if self._vector is None:
            self._vector = _cartpole.VectorSimulation(self.scenario, self.num_envs)
        arrays = self._vector.reset(seeds)
        self._autoreset[:] = False
        return arrays[0], self._infos(arrays)

    def step(self, actions):
        """One control period in every environment (an ended one is reset instead): returns
        (observations (n, 4), rewards, terminated, truncated, infos)."""
        if self._vector is None:
            raise RuntimeError("VectorEnv.step: call reset() first")
        forces = np.asarray(actions, dtype=np.float64)
        if forces.shape not in ((self.num_envs,), (self.num_envs, 1)):
            raise ValueError(f"VectorEnv.step: the actions are the cart forces, shape ({self.num_envs},) or "
                             f"({self.num_envs}, 1), got shape {np.shape(actions)}")
        forces = forces.reshape(self.num_envs)
        resetting = self._autoreset
        if resetting.any():
            seeds = self._no_seeds.copy()
            for i in np.flatnonzero(resetting):
                seeds[i] = self._generators[i].integers(0, 2**63 - 1)
        else:
            seeds = self._no_seeds
        arrays = self._vector.step(forces, resetting, seeds, self._force_limit)
        observations, status = arrays[0], arrays[6]
        terminated = _TERMINAL_CODES[status]
        truncated = status == _COMPLETED_CODE
        infos = self._infos(arrays)
        if self.reward_function is None:
            rewards = np.ones(self.num_envs)
        else:
            rewards = np.asarray(self.reward_function(observations, arrays[4], terminated, infos), dtype=np.float64)
            if rewards.shape != (self.num_envs,):
                raise ValueError(f"VectorEnv: the reward function must return shape ({self.num_envs},), "
                                 f"got {rewards.shape}")
            rewards = rewards.copy()
        rewards[resetting] = 0.0
        self._autoreset = terminated | truncated
        return observations, rewards, terminated, truncated, infos

    def close(self, **kwargs):
        """Releases the environments."""
        self._vector = None
        self.closed = True

    def _seeds_of(self, seed):
        if isinstance(seed, (list, tuple, np.ndarray)):
            if len(seed) != self.num_envs:
                raise ValueError(f"VectorEnv.reset: expected one seed per environment ({self.num_envs}), "
                                 f"got {len(seed)}")
            seeds = [int(s) for s in seed]
        else:
            seeds = [int(seed) + i for i in range(self.num_envs)]
        if any(s < 0 or s >= 2**64 for s in seeds):
            raise ValueError(f"VectorEnv.reset: seeds must be from 0 to 2**64 - 1, got {seed!r}")
        return seeds

    def _infos(self, arrays):
        _, true_state, time, requested, force, applied, status = arrays
        infos = {
            "time": time,
            "status": _STATUS_NAMES[status],
            "force_requested": requested,
            "force_clipped": force != requested,
            "force_applied": applied,
            "true_state": true_state,
        }
        mask = np.ones(self.num_envs, dtype=bool)
        for key in _INFO_KEYS:
            infos["_" + key] = mask
        return infos
