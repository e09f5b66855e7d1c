"""`python -m wdt_train.headings`: which heading bins a learned policy picks, and what the decision
step does with a heading that follows the AoA (docs/results.md, "It zig-zags").

    python -m wdt_train.headings policy MODEL.ckpt.pt --tasks P1,P2,...   # greedy bins against the AoA
    python -m wdt_train.headings follow-aoa --tasks Q2,S1 --detour-ratio 2 # heading = AoA every decision

`policy` runs the model greedily (the benchmark's argmax) from each task's start for up to
`--decisions` decisions, one seeded episode per task (seed `--seed`, the benchmark's world seed),
and counts the relative heading (deg) of every chosen bin, over all decisions and over those whose
strongest path arrived within 7.5 deg (half a bin) of straight ahead. A policy that follows the AoA
picks 0 there.

`follow-aoa` sends the AoA of path 1 the robot sees as the heading of every decision (the ideal
LOS follower) and prints per decision the primitives it took, the geodesic progress (m) and whether
the decision step reported the heading blocked (`SimConfig.subgoal_detour_ratio` as given).
"""
from __future__ import annotations

import argparse
import collections
import math
from pathlib import Path

import numpy as np

STRAIGHT_DEG = 7.5


def _env(ref, cache: str, horizon: int, detour_ratio: float | None = None, localize: bool = True):
    from wdt_train import envs

    cfg = envs.sim_config(horizon)
    if detour_ratio is not None:
        cfg.subgoal_detour_ratio = float(detour_ratio)
    cfg.localize = bool(localize)
    return envs.TaskEnv([ref], 1, seed=0, field_cache=cache, config=cfg)


def policy_headings(net, refs, cache: str, decisions: int = 60, seed: int = 0, horizon: int = 1000,
                    detour_ratio: float | None = None, localize: bool = True):
    """Greedy decisions of `net` from each task's start: (all headings, headings where |AoA| < 7.5
    deg), in whole degrees, as Counters."""
    import torch
    import wdt

    from wdt_train import contract
    from wdt_train.policy import heading_of_bin, obs_to_torch
    from wdt_train.ppo import Actor

    every, straight = collections.Counter(), collections.Counter()
    for ref in refs:
        env = _env(ref, cache, horizon, detour_ratio, localize)
        env.reset_env(0, 0, wdt.world_seed(ref.map_name, ref.target_id, seed))
        actor = Actor(net, 1, torch.device("cpu"))
        obs = env.obs(net.groups)
        for _ in range(decisions):
            with torch.no_grad():
                a, _, _ = actor.act(obs_to_torch(obs, None, net.groups), None, greedy=True)
            deg = round(math.degrees(float(heading_of_bin(a)[0])))
            every[deg] += 1
            if contract.field(obs, "valid")[0, 0] > 0 and abs(math.degrees(contract.field(obs, "aoa")[0, 0])) < STRAIGHT_DEG:
                straight[deg] += 1
            _, done, _ = env.step(heading_of_bin(a))
            if done[0]:
                break
            obs = env.obs(net.groups)
    return every, straight


def follow_aoa(ref, cache: str, decisions: int = 5, detour_ratio: float | None = None, seed: int = 0,
               horizon: int = 1000, localize: bool = True) -> list[tuple[int, float, bool]]:
    """(primitives, geodesic progress m, blocked) of each decision whose heading is the AoA of path 1
    (straight on where no path is detected)."""
    import wdt

    from wdt_train import contract

    env = _env(ref, cache, horizon, detour_ratio, localize)
    env.reset_env(0, 0, wdt.world_seed(ref.map_name, ref.target_id, seed))
    out = []
    for _ in range(decisions):
        obs = env.obs()
        aoa = float(contract.field(obs, "aoa")[0, 0]) if contract.field(obs, "valid")[0, 0] > 0 else 0.0
        ing, done, _ = env.step(np.array([aoa], np.float32))
        out.append((int(ing[0, wdt.ING["primitives"]]), float(ing[0, wdt.ING["dist_geodesic"]]),
                    bool(ing[0, wdt.ING["blocked"]])))
        if done[0]:
            break
    return out


def _fmt(c: collections.Counter, top: int = 8) -> str:
    n = sum(c.values())
    return ", ".join(f"{h:+d} deg {k} ({k / n:.0%})" for h, k in c.most_common(top)) if n else "-"


def main(argv: list[str] | None = None) -> int:
    from wdt_train.curriculum import parse_tasks

    ap = argparse.ArgumentParser(prog="python -m wdt_train.headings", description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("policy", help="greedy heading bins of a model against the AoA")
    p.add_argument("model", help="a checkpoint (.ckpt.pt) or .wdtm of the trainer")
    p.add_argument("--decisions", type=int, default=60)
    f = sub.add_parser("follow-aoa", help="the decision step with heading = AoA of path 1")
    f.add_argument("--decisions", type=int, default=5)
    for q in (p, f):
        q.add_argument("--detour-ratio", type=float, default=None,
                       help="SimConfig.subgoal_detour_ratio (default: the simulator's)")
        q.add_argument("--tasks", required=True, help="task spec, e.g. P1,P2,Q1 or P..U (every target)")
        q.add_argument("--maps-dir", default="maps")
        q.add_argument("--field-cache", default=".cache/wdt/fields")
        q.add_argument("--seed", type=int, default=0, help="evaluation seed (the benchmark's world seed)")
        q.add_argument("--dead-reckoning", action="store_true",
                       help="pose estimate from odometry alone (SimConfig.localize off)")
    a = ap.parse_args(argv)
    refs = parse_tasks(a.tasks, Path(a.maps_dir))
    if a.cmd == "policy":
        from wdt_train.interpret import load_policy

        net, _ = load_policy(a.model)
        every, straight = policy_headings(net, refs, a.field_cache, a.decisions, a.seed, detour_ratio=a.detour_ratio,
                                        localize=not a.dead_reckoning)
        print(f"{len(refs)} tasks, {sum(every.values())} decisions")
        print("chosen headings:", _fmt(every))
        print(f"where |AoA| < {STRAIGHT_DEG} deg ({sum(straight.values())}):", _fmt(straight))
        return 0
    for ref in refs:
        rows = follow_aoa(ref, a.field_cache, a.decisions, a.detour_ratio, a.seed, localize=not a.dead_reckoning)
        steps = " ".join(f"{k}{'B' if b else ''}:{d:+.2f}" for k, d, b in rows)
        print(f"{ref.map_name}:{ref.target_id}  primitives {sum(r[0] for r in rows):3d}  progress "
              f"{sum(r[1] for r in rows):+.2f} m  blocked {sum(r[2] for r in rows)}  [{steps}]")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
