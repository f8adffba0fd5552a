"""An environment loop with a random (seeded) policy, written as a video.

    python3 examples/python/random_policy_video.py [SCENARIO] [OUT.mp4] [SEED]

Steps cartpole.gym.CartPoleEnv(SCENARIO, render_mode="rgb_array") (default: the repository's or
the installed scenarios/paper_case2.yaml, at 320 x 240, its motor limited to 10 N) for 1 s of
simulated time with forces drawn uniformly from the action space (seeded by SEED, default 1),
resetting when an episode ends, and
writes every frame of a 25 fps grid with cartpole.VideoWriter (the encoder of cartpole's own
videos) to OUT.mp4 (default out/random_policy.mp4). Prints the frames, episodes and file.
Needs a cartpole built with render/ (cartpole._cartpole.has_rendering).
"""

import os
import sys

import cartpole
import cartpole.gym

SECONDS, FPS = 1.0, 25.0


def default_scenario():
    here = os.path.dirname(os.path.abspath(__file__))
    for candidate in (os.path.join(here, "..", "..", "scenarios", "paper_case2.yaml"),
                      "/usr/local/share/cartpole/scenarios/paper_case2.yaml"):
        if os.path.isfile(candidate):
            return candidate
    sys.exit("random_policy_video.py: name a scenario file (scenarios/paper_case2.yaml was not found)")


def main():
    if not cartpole._cartpole.has_rendering:
        sys.exit("random_policy_video.py: this cartpole was built without render/ (no frames to write)")
    path = sys.argv[1] if len(sys.argv) > 1 else default_scenario()
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join("out", "random_policy.mp4")
    seed = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    scenario = cartpole.compile(path, overrides={"outputs.video.width": 320, "outputs.video.height": 240,
                                                 "actuator.force_limit": 10.0})
    env = cartpole.gym.CartPoleEnv(scenario, render_mode="rgb_array")
    env.action_space.seed(seed)
    steps_per_frame = max(1, round(scenario.control_rate_hz / FPS))  # one frame per 1/FPS s
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    env.reset(seed=seed)
    episodes = 1
    with cartpole.VideoWriter(out, 320, 240, scenario.control_rate_hz / steps_per_frame) as video:
        for step in range(round(SECONDS * scenario.control_rate_hz)):
            if step % steps_per_frame == 0:
                video.write(env.render())
            _, _, terminated, truncated, _ = env.step(env.action_space.sample())
            if terminated or truncated:
                env.reset()
                episodes += 1
    env.close()
    print(f"{scenario.name}: {video.frames} frames ({SECONDS:g} s at {scenario.control_rate_hz / steps_per_frame:g} fps) "
          f"of a random policy (seed {seed}), {episodes} episode(s), written to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
