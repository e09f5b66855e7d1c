"""A tiny seeded episode through the `wdt` module; prints one JSON line with what it produced.

    python tiny_episode.py ROOM_YAML [EXPECT_PREFIX]

Traces the test room's field for target 1, steps two noisy robots through 30 fixed actions and
prints their true and estimated poses, wireless observations and reward ingredients (repr of
float32/float64, so two builds compare bit for bit). With EXPECT_PREFIX, fails unless `wdt` was
imported from below that folder (the installed package, not a build tree on the path).
"""
import json
import math
import sys

import numpy as np

import wdt

room = sys.argv[1]
if len(sys.argv) > 2 and not wdt.__file__.startswith(sys.argv[2]):
    sys.exit(f"tiny_episode.py: wdt imported from {wdt.__file__}, expected below {sys.argv[2]}")

plan = wdt.load_floor_plan(room)
field = wdt.load_or_trace_field(plan, 0, rays=20000, max_depth=2, threads=1)
env = wdt.VecEnv([wdt.Task(plan, field, 0)], 2, wdt.SimConfig(), seed=11, threads=1)
start = [env.true_pose(i) for i in range(2)]
rewards = np.zeros_like(env.reward, dtype=np.float64)
for t in range(30):
    env.step(np.array([t % 3 == 2, (t // 4) % 3], dtype=np.int32))  # mostly forward, some turns
    rewards += env.reward
poses = [env.true_pose(i) for i in range(2)]
moved = [math.dist(a[:2], b[:2]) for a, b in zip(start, poses)]
if not all(m > 0.1 for m in moved) or not np.all(np.isfinite(env.wireless)):
    sys.exit(f"tiny_episode.py: the robots did not move ({moved}) or the observation is not finite")
print(json.dumps({
    "true": [list(map(repr, p)) for p in poses],
    "estimated": [list(map(repr, env.estimated_pose(i))) for i in range(2)],
    "wireless": [repr(float(x)) for x in env.wireless.ravel()],
    "reward_sums": [repr(float(x)) for x in rewards.ravel()],
    "episode_steps": env.episode_steps.tolist(),
}))
