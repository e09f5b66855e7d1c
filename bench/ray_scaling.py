#!/usr/bin/env python
"""Ray scaling on this machine: evaluation (wdt_bench shards as Ray tasks) and training (rollout
workers as Ray actors) with 1 and 2 workers on a local 2-node cluster (1 CPU each), against a
baseline measured in the same run (one wdt_bench process on 1 thread; the local trainer).
Prints episodes/s, decisions/s, the ratios and the data each step moves.

    PYTHONPATH=build/release/python:tools/train_py python bench/ray_scaling.py [--maps gen:2] [--seeds 4]
"""
from __future__ import annotations

import argparse
import csv
import pickle
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bench", default=str(ROOT / "build/release/bench/wdt_bench"))
    ap.add_argument("--maps", default="gen:2", help="wdt_bench --maps of the evaluation")
    ap.add_argument("--seeds", default="4")
    ap.add_argument("--methods", default="oracle,wan,vslam,pirl")
    ap.add_argument("--cache-dir", default=str(ROOT / ".cache/wdt"))
    ap.add_argument("--task", default="A1", help="training task")
    ap.add_argument("--updates", type=int, default=6, help="PPO updates per training measurement")
    ap.add_argument("--envs", type=int, default=16, help="envs per rollout worker")
    a = ap.parse_args()

    import torch

    from wdt_train.ray_eval import evaluate_ray
    from wdt_train.ray_local import local_cluster
    from wdt_train.ray_train import RolloutWorker, train_ray
    from wdt_train.curriculum import parse_tasks
    from wdt_train.train import TrainConfig, paths_for, train

    args = ["--maps", a.maps, "--seeds", a.seeds, "--methods", a.methods, "--maps-dir", str(ROOT / "maps"),
            "--models-dir", str(ROOT / "models"), "--cache-dir", a.cache_dir, "--threads", "1", "--no-lcm",
            "--quiet", "--no-pictures"]
    tmp = Path(tempfile.mkdtemp(prefix="wdt_ray_scaling"))
    # Warm-up: floors, fields and fewest actions in the cache, so every measurement below runs episodes.
    subprocess.run([a.bench, *args, "--out", str(tmp / "warm")], check=True, capture_output=True)
    episodes = len((tmp / "warm" / "episodes.csv").read_text().splitlines()) - 1
    def base_eval() -> float:
        t0 = time.perf_counter()
        subprocess.run([a.bench, *args, "--out", str(tmp / "base")], check=True, capture_output=True)
        return episodes / (time.perf_counter() - t0)

    shard_bytes = 0
    for k in (1, 2):
        subprocess.run([a.bench, *args, "--shard", f"{k}/2", "--out", str(tmp / f"part{k}")], check=True,
                       capture_output=True)
        shard_bytes += (tmp / f"part{k}" / "records.wdts").stat().st_size

    def cfg(name: str, **kw) -> TrainConfig:
        return TrainConfig(policy="pirl", out=str(tmp / name / "p.wdtm"), tasks=a.task, maps_dir=str(ROOT / "maps"),
                           weights=str(ROOT / "models/reward_weights.json"), envs=a.envs, seed=1, horizon=0,
                           max_episodes_per_task=100000, max_updates_total=a.updates,
                           field_cache=str(Path(a.cache_dir) / "fields"), progress_every_s=1e9, **kw)

    def decisions_per_s(c: TrainConfig) -> float:
        rows = list(csv.DictReader(open(paths_for(c.out)["updates"])))
        # From the end of update 1 (environment start-up and the first weights behind) to the last.
        return (int(rows[-1]["decisions"]) - int(rows[0]["decisions"])) / (
            float(rows[-1]["seconds"]) - float(rows[0]["seconds"]))

    def base_train(name: str) -> float:
        c = cfg(name)
        train(c, log=lambda m: None)
        return decisions_per_s(c)

    # What one update moves: the weights (learner -> each worker) and one rollout (worker -> learner).
    w = RolloutWorker(cfg("sizes"), 0)
    w.start_task(parse_tasks(a.task, ROOT / "maps")[0], 0)
    sd = {k: v.detach().cpu() for k, v in w.net.state_dict().items()}
    part = w.rollout(sd, [], 0, None)
    weights_bytes, rollout_bytes = len(pickle.dumps(sd)), len(pickle.dumps(part))

    # The box is shared: every Ray measurement sits between two baseline measurements, and its
    # ratio is against their mean.
    rows = []
    with local_cluster(nodes=2, cpus_per_node=1, object_store_bytes=100 * 1000 * 1000) as address:
        for n in (1, 2):
            before = base_eval()
            t0 = time.perf_counter()
            evaluate_ray(address, n, args, str(tmp / f"ray{n}"), bench=a.bench, log=lambda m: None)
            rate = episodes / (time.perf_counter() - t0)
            rows.append(("evaluate", n, rate, (before + base_eval()) / 2, "episodes/s"))
        for n in (1, 2):
            before = base_train(f"local{n}a")
            c = cfg(f"train{n}")
            train_ray(c, address, n, log=lambda m: None)
            rows.append(("train", n, decisions_per_s(c), (before + base_train(f"local{n}b")) / 2, "decisions/s"))
    print(f"evaluation: wdt_bench {' '.join(args)}  ({episodes} episodes)")
    print(f"training: task {a.task}, {a.envs} envs per worker, {a.updates} PPO updates")
    print(f"{'job':<9} {'workers':>7} {'rate':>10} {'baseline':>10} {'ratio':>6}")
    for job, n, rate, base, unit in rows:
        print(f"{job:<9} {n:>7} {rate:>10.1f} {base:>10.1f} {rate / base:>6.2f}  {unit}")
    print(f"data: records {shard_bytes / episodes / 1024:.1f} kB per episode (shard -> driver); "
          f"weights {weights_bytes / 1024:.1f} kB per update (learner -> each worker); "
          f"rollout {rollout_bytes / 1024:.1f} kB per update per worker ({a.envs} envs x "
          f"{part['ro'].t} decisions; worker -> learner)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
