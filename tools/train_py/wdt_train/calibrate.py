"""`python -m wdt_train calibrate`: the repeatable procedure that sets the PIRL lambdas.

For every training task (default A..O, all targets), N envs take --decisions decision steps each
with headings drawn uniformly from the 24 bins (the untrained policy's behaviour, seeded). All
reward-ingredient rows are pooled and rewards.calibrate_lambdas sets each lambda so that the
physics term's mean |per-step value| equals that of the distance cost w_dist * d_geo: the terms
then claim about equal shares of (2), as section IV g) asks. The weights and the statistics that
produced them go to models/reward_weights.json, which `train` reads.
"""
from __future__ import annotations

import json
import time
from dataclasses import asdict
from pathlib import Path

import numpy as np

from wdt_train import envs as envs_mod
from wdt_train.curriculum import parse_tasks
from wdt_train.policy import HEADING_BINS, heading_of_bin
from wdt_train.rewards import RewardWeights, calibrate_lambdas
from wdt_train.train import derive_seed, stderr_log


def collect_random_rows(tasks, envs: int, decisions: int, seed: int, threads: int, field_cache: str,
                        log=stderr_log) -> np.ndarray:
    """Ingredient rows [tasks * envs * decisions, 11] of heading-uniform rollouts."""
    rows = []
    t0 = time.perf_counter()
    for k, task in enumerate(tasks):
        env = envs_mod.TaskEnv([task], envs, seed=derive_seed(seed, k, task.name, "calibrate"), threads=threads,
                               field_cache=field_cache)
        rng = np.random.default_rng(derive_seed(seed, k, task.name, "headings"))
        for _ in range(decisions):
            ing, _, _ = env.step(heading_of_bin(rng.integers(0, HEADING_BINS, envs)))
            rows.append(ing)
        if (k + 1) % 10 == 0 or k + 1 == len(tasks):
            log(f"calibrate: {k + 1}/{len(tasks)} tasks, {time.perf_counter() - t0:.1f}s")
    return np.concatenate(rows, axis=0)


def run(tasks_spec: str, maps_dir: str, out: str, envs: int, decisions: int, seed: int, threads: int,
        field_cache: str, log=stderr_log) -> RewardWeights:
    tasks = parse_tasks(tasks_spec, Path(maps_dir))
    rows = collect_random_rows(tasks, envs, decisions, seed, threads, field_cache, log)
    w = calibrate_lambdas(rows, RewardWeights())
    w.calibration.update({"procedure": "heading-uniform rollouts, mean |term| matched to the distance cost",
                          "tasks": tasks_spec, "num_tasks": len(tasks), "envs": envs,
                          "decisions_per_env": decisions, "seed": seed})
    w.source = "python -m wdt_train calibrate"
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(f"{out}.tmp")
    tmp.write_text(json.dumps(asdict(w), indent=2) + "\n")
    tmp.replace(out)
    log(f"calibrate: lambda_LS {w.lambda_ls:.4g}, lambda_AoA {w.lambda_aoa:.4g}, lambda_SNR {w.lambda_snr:.4g}, "
        f"lambda_D2 {w.lambda_d2:.4g} -> {out}")
    return w
