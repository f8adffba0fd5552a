"""Type stubs of cartpole.gym.VectorEnv (python/cartpole/vector_env.py)."""

from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from ._cartpole import Scenario

Observations = npt.NDArray[np.float64]  # (n, 4): x, x_dot, theta, theta_dot as sensed
VectorReward = Callable[[Observations, npt.NDArray[np.float64], npt.NDArray[np.bool_], Dict[str, Any]], npt.ArrayLike]

class VectorEnv:
    """n environments of one scenario stepped inside C++ per call; next-step autoreset."""
    metadata: Dict[str, Any]
    num_envs: int
    scenario: Scenario
    render_mode: None
    closed: bool
    single_observation_space: Any
    single_action_space: Any
    observation_space: Any
    action_space: Any
    reward_function: Optional[VectorReward]
    def __init__(self, scenario: Union[Scenario, str], n: int, reward: Optional[VectorReward] = None) -> None: ...
    @property
    def np_random(self) -> np.random.Generator: ...
    @property
    def unwrapped(self) -> "VectorEnv": ...
    def reset(self, *, seed: Optional[Union[int, Sequence[int]]] = None,
              options: Optional[Dict[str, Any]] = None) -> Tuple[Observations, Dict[str, Any]]: ...
    def step(self, actions: npt.ArrayLike) -> Tuple[Observations, npt.NDArray[np.float64], npt.NDArray[np.bool_],
                                                    npt.NDArray[np.bool_], Dict[str, Any]]: ...
    def close(self, **kwargs: Any) -> None: ...
