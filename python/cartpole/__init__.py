"""cartpole from Python: the same engine, sensors, controllers, metrics and run directories as the
`cartpole` command (docs/python.md).

    import cartpole
    scenario = cartpole.compile("scenarios/paper_case2.yaml", overrides={"duration": 2.0})
    result = cartpole.run(scenario, controller=MyController(), out="runs/mine")
    result.status, result.metrics["metrics"]["theta_rms"], result.tape["theta"]

Five ways in: compile/run (whole runs), a Python controller object (reset/update/channels),
Simulation (step-wise, with exact snapshots), cartpole.gym.CartPoleEnv (Gymnasium's Env API),
and `controller: {type: python, ...}` in a scenario file for the `cartpole` command.
"""

from ._cartpole import Error, RunResult, Scenario, Sensed, Simulation, SimulationSnapshot, compile, run

__all__ = ["Error", "RunResult", "Scenario", "Sensed", "Simulation", "SimulationSnapshot", "compile", "run"]

from . import _cartpole  # noqa: E402

if _cartpole.has_rendering:  # built with render/: MP4s of CartPoleEnv.render()'s frames
    from ._cartpole import VideoWriter  # noqa: E402,F401

    __all__.append("VideoWriter")

from . import campaign, gym, spaces  # noqa: E402,F401  (after the extension: they use it)
