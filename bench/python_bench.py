"""The Python module's speed (issue 20), as ratios measured in this one process, each printed as
"target <what>: <value> (target ...): met / NOT met" (scripts/bench_report.sh collects those lines).

    PYTHONPATH=build/ci/python /usr/bin/python3 bench/python_bench.py [--quick]

(a) a Python controller's overhead per control update: the same PD law as the built-in PD, the
    same run of paper case 2, CPU time of cartpole.run with each, difference / updates;
(b) paper case 2 (20 s, Bullet RK4) with a trivial Python controller: real-time factor;
(c) CartPoleEnv.step steps/s against a pure-Python Gymnasium-kind cart-pole step (below), on the
    closed-form engine and on Bullet RK4;
(d) VectorEnv(n=64) steps/s against one CartPoleEnv stepped from Python, same engine.
Times are CPU times (time.process_time): the machine may be shared. Policies are constant zero
force, episodes reset when they end (autoreset in VectorEnv), as in stepping benchmarks.
"""

import math
import os
import sys
import time

import numpy as np

import cartpole
import cartpole.gym

TOP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
QUICK = "--quick" in sys.argv
SECONDS = 0.3 if QUICK else 1.0  # CPU time per stepping measurement


def scenario_path(name):
    return os.path.join(TOP, "scenarios", name + ".yaml")


class GymnasiumKindCartPole:
    """Gymnasium's classic CartPoleEnv.step in plain Python: its equations (Florian 2007), Euler at
    tau = 0.02 s, its termination rule and its float32 observation array."""

    def __init__(self):
        self.gravity, self.masscart, self.masspole, self.length = 9.8, 1.0, 0.1, 0.5
        self.total_mass = self.masspole + self.masscart
        self.polemass_length = self.masspole * self.length
        self.force_mag, self.tau = 10.0, 0.02
        self.theta_threshold_radians, self.x_threshold = 12 * 2 * math.pi / 360, 2.4
        self.state = None

    def reset(self):
        self.state = (0.0, 0.0, 0.05, 0.0)
        return np.array(self.state, dtype=np.float32), {}

    def step(self, action):
        x, x_dot, theta, theta_dot = self.state
        force = float(action[0]) * self.force_mag
        costheta, sintheta = math.cos(theta), math.sin(theta)
        temp = (force + self.polemass_length * theta_dot**2 * sintheta) / self.total_mass
        thetaacc = (self.gravity * sintheta - costheta * temp) / (
            self.length * (4.0 / 3.0 - self.masspole * costheta**2 / self.total_mass))
        xacc = temp - self.polemass_length * thetaacc * costheta / self.total_mass
        x, x_dot = x + self.tau * x_dot, x_dot + self.tau * xacc
        theta, theta_dot = theta + self.tau * theta_dot, theta_dot + self.tau * thetaacc
        self.state = (x, x_dot, theta, theta_dot)
        terminated = bool(x < -self.x_threshold or x > self.x_threshold or
                          theta < -self.theta_threshold_radians or theta > self.theta_threshold_radians)
        return np.array(self.state, dtype=np.float32), 1.0, terminated, False, {}


def steps_per_second(env, action):
    """env.step(action) steps per CPU second, resetting when an episode ends."""
    env.reset()
    steps, begin = 0, time.process_time()
    while True:
        for _ in range(500):
            _, _, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                env.reset()
        steps += 500
        elapsed = time.process_time() - begin
        if elapsed >= SECONDS:
            return steps / elapsed


def vector_steps_per_second(envs, actions):
    """Environment steps (n per call) per CPU second."""
    envs.reset(seed=1)
    calls, begin = 0, time.process_time()
    while True:
        for _ in range(20):
            envs.step(actions)
        calls += 20
        elapsed = time.process_time() - begin
        if elapsed >= SECONDS:
            return calls * envs.num_envs / elapsed


class PythonPd:
    """The built-in PD's law (controllers/baselines/pd_controller.cc) and nothing else."""

    def __init__(self, kp_theta, kd_theta, kp_x, kd_x):
        self.kp_theta, self.kd_theta, self.kp_x, self.kd_x = kp_theta, kd_theta, kp_x, kd_x

    def reset(self):
        pass

    def update(self, sensed):
        return (self.kp_theta * sensed.theta + self.kd_theta * sensed.theta_dot + self.kp_x * sensed.x +
                self.kd_x * sensed.x_dot)


def cpu_seconds_of_run(scenario, controller=None, repeats=3):
    best, result = math.inf, None
    for _ in range(repeats):
        begin = time.process_time()
        result = cartpole.run(scenario, controller=controller)
        best = min(best, time.process_time() - begin)
    return best, result


def report(what, value, unit, target_text, met):
    print(f"target {what}: {value:.{3 if value < 10 else 1}f}{unit} ({target_text}): {'met' if met else 'NOT met'}")


def main():
    print(f"python_bench: python {sys.version.split()[0]}, numpy {np.__version__}, CPU time "
          f"({'quick' if QUICK else 'full'}); load average {' '.join(open('/proc/loadavg').read().split()[:3])} "
          f"on {os.cpu_count()} cores (a shared machine: the ratios are what counts)")

    # (a) and (b): paper case 2 with the PD law, built in and in Python.
    gains = {"kp_theta": 40.0, "kd_theta": 4.0, "kp_x": 1.0, "kd_x": 2.0}
    duration = 5.0 if QUICK else 20.0
    pd_case2 = cartpole.compile(scenario_path("paper_case2"), overrides={
        "duration": duration, "controller": dict(type="pd", rate_hz=1000, **gains)})
    builtin_seconds, builtin = cpu_seconds_of_run(pd_case2)
    python_seconds, in_python = cpu_seconds_of_run(pd_case2, PythonPd(**gains))
    updates = round(min(builtin.t_end, in_python.t_end) * pd_case2.control_rate_hz)
    same = builtin.status == in_python.status and np.array_equal(builtin.tape["force_command"],
                                                                 in_python.tape["force_command"])
    overhead_us = (python_seconds - builtin_seconds) / updates * 1e6
    print(f"python_bench: paper case 2 with PD ({builtin.status}, {updates} updates): built in {builtin_seconds:.3f} s, "
          f"in Python {python_seconds:.3f} s CPU; the same forces: {same}")
    report("Python controller overhead per control update (Python PD - built-in PD, paper case 2)", overhead_us,
           " us", "target <= 1.5 us", overhead_us <= 1.5 and same)
    trivial_case2 = cartpole.compile(scenario_path("paper_case2"), overrides={"duration": duration})
    trivial_seconds, trivial = cpu_seconds_of_run(trivial_case2, PythonPd(**gains), repeats=1)
    rtf = trivial.t_end / trivial_seconds
    report(f"paper case 2 ({trivial.t_end:g} s, {trivial_case2.engine}) with a trivial Python controller (PD), "
           f"real-time factor ({trivial.status})", rtf, "x", "target >= 50x", rtf >= 50.0)

    # (c): one environment step from Python.
    zero = np.zeros(1)
    python_rate = steps_per_second(GymnasiumKindCartPole(), zero)
    print(f"python_bench: pure-Python Gymnasium-kind cart-pole step: {python_rate:.0f} steps/s")
    single = {}
    for name, bound, text in (("paper_case2_analytic", 1.0, ">= 1x (at least as fast)"),
                              ("paper_case2", 1.0 / 3.0, ">= 0.33x (within 3x)")):
        env = cartpole.gym.CartPoleEnv(scenario_path(name))
        single[name] = steps_per_second(env, zero)
        ratio = single[name] / python_rate
        report(f"CartPoleEnv.step on {name} ({env.scenario.engine}) / pure-Python Gymnasium-kind step "
               f"({single[name]:.0f} / {python_rate:.0f} steps/s)", ratio, "x", text, ratio >= bound)

    # (d): 64 environments in one call against one stepped from Python.
    for name in ("paper_case2_analytic", "paper_case2"):
        envs = cartpole.gym.VectorEnv(scenario_path(name), 64)
        rate = vector_steps_per_second(envs, np.zeros(64))
        ratio = rate / single[name]
        report(f"VectorEnv(n=64) on {name} / one CartPoleEnv from Python ({rate:.0f} / {single[name]:.0f} steps/s)",
               ratio, "x", "target >= 5x", ratio >= 5.0)
    return 0


if __name__ == "__main__":
    sys.exit(main())
