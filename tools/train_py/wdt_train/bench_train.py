"""Training throughput, end to end: decisions per second of the trainer's own loop (env + policy +
PPO update: train.collect_rollout and train.apply_update) against the simulator alone stepping the
same envs with random headings, measured in the same run (the ratio is the figure: 1.0 would mean
Python and PyTorch cost nothing next to the simulator).

    PYTHONPATH=build/<preset>/python:tools/train_py python -m wdt_train.bench_train \\
        [--tasks A1,C3,I5] [--envs 16] [--seconds 20] [--no-map] [--mapping-off]

Prints one line per case with the shares of the loop's wall time (simulator step, acting, update,
the rest) and the ratio; a third case runs the loop with --overlap-update (the update on a
background thread during the next rollout); --json FILE writes the figures too.
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path

import numpy as np
import torch

from wdt_train import envs as envs_mod
from wdt_train.curriculum import SuccessWindow, parse_tasks
from wdt_train.policy import HEADING_BINS, GruActorCritic, heading_of_bin, policy_groups
from wdt_train.ppo import Actor, PpoConfig, make_optimizer
from wdt_train.rewards import load_weights
from wdt_train.train import StageCounts, TrainConfig, apply_update, collect_rollout
from wdt_train.update_runner import UpdateRunner


class _SimOnly:
    """VecEnv.step_heading alone (random bins, observations not even read)."""

    def __init__(self, env, n: int, seed: int):
        rng = np.random.default_rng(seed)
        self.env, self.n = env, n
        self.headings = heading_of_bin(rng.integers(0, HEADING_BINS, (256, n)), HEADING_BINS)
        self.k, self.decisions, self.seconds = 0, 0, 0.0

    def run(self, seconds: float) -> None:
        t0 = time.perf_counter()
        while time.perf_counter() - t0 < seconds:
            self.env.step(self.headings[self.k % 256])
            self.k += 1
            self.decisions += self.n
        self.seconds += time.perf_counter() - t0

    def close(self) -> None:
        pass


class _Timed:
    """A proxy that adds the wall time of the named methods of `obj` to seconds[key]."""

    def __init__(self, obj, seconds: dict, **methods: str):
        self._obj, self._seconds, self._methods = obj, seconds, methods

    def __getattr__(self, name):
        attr = getattr(self._obj, name)
        key = self._methods.get(name)
        if key is None:
            return attr

        def timed(*args, **kwargs):
            t = time.perf_counter()
            try:
                return attr(*args, **kwargs)
            finally:
                self._seconds[key] += time.perf_counter() - t
        return timed


class _TrainingLoop:
    """The trainer's loop (collect_rollout + apply_update) on its own network, optimiser and
    envs, run in slices; decisions, seconds and the seconds of its phases add up over the slices:
    the simulator's step, acting (policy inference and sampling), the update (in line: all of it;
    with cfg.overlap_update: the wait for the background update) and the rest (rewards, copies).
    A slice ends after the update of its last rollout (drained), so no work leaks into another."""

    def __init__(self, env, cfg: TrainConfig):
        torch.manual_seed(cfg.seed)
        self.net = GruActorCritic(groups=policy_groups(cfg.use_map))
        self.cfg, self.ppo_cfg = cfg, PpoConfig(**cfg.ppo)
        self.weights = load_weights(cfg.weights)
        self.gen = torch.Generator().manual_seed(cfg.seed)
        upd_gen = torch.Generator().manual_seed(cfg.seed + 1) if cfg.overlap_update else self.gen
        self.device = torch.device("cpu")
        self.phases = {"simulator": 0.0, "acting": 0.0, "update": 0.0}
        self.runner = UpdateRunner(self.net, make_optimizer(self.net, self.ppo_cfg), self.ppo_cfg, upd_gen,
                                   self.device, background=cfg.overlap_update)
        self.actor = _Timed(Actor(self.runner.acting_net, cfg.envs, self.device), self.phases, act="acting")
        self.env = _Timed(env, self.phases, step="simulator")
        self.window, self.counts = SuccessWindow(), StageCounts()
        self.obs = env.obs(self.net.groups)
        self.seconds = 0.0

    @property
    def decisions(self) -> int:
        return self.counts.decisions

    def run(self, seconds: float) -> None:
        t0 = time.perf_counter()
        while time.perf_counter() - t0 < seconds:
            ro, self.obs, _ = collect_rollout(self.env, self.actor, self.obs, self.net, self.cfg,
                                              self.ppo_cfg, self.weights, self.gen, self.device, self.counts,
                                              lambda s: self.window.add(s) or False)
            tu = time.perf_counter()
            apply_update(self.runner, ro, self.actor, self.obs, self.device)
            self.phases["update"] += time.perf_counter() - tu
        tu = time.perf_counter()
        self.runner.drain()
        self.phases["update"] += time.perf_counter() - tu
        self.seconds += time.perf_counter() - t0

    def shares(self) -> dict:
        out = {f"{k}_share": v / self.seconds for k, v in self.phases.items()}
        out["other_share"] = 1.0 - sum(out.values())
        return out

    def close(self) -> None:
        self.runner.close()


def _shares(extra: dict) -> str:
    return ", ".join(f"{k[:-6]} {100 * v:.0f}%" for k, v in extra.items() if k.endswith("_share"))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tasks", default="A1,C3,I5", help="tasks the envs draw from (default A1,C3,I5)")
    ap.add_argument("--maps-dir", default="maps")
    ap.add_argument("--field-cache", default=".cache/wdt/fields")
    ap.add_argument("--weights", default="models/reward_weights.json")
    ap.add_argument("--envs", type=int, default=16)
    ap.add_argument("--threads", type=int, default=1, help="VecEnv threads")
    ap.add_argument("--torch-threads", type=int, default=1)
    ap.add_argument("--seconds", type=float, default=20.0, help="measuring time per case (default 20)")
    ap.add_argument("--slices", type=int, default=5,
                    help="the cases take turns in this many slices of --seconds / SLICES each (default 5)")
    ap.add_argument("--no-map", action="store_true", help="the policy without the local_map CNN")
    ap.add_argument("--mapping-off", action="store_true", help="simulator without mapping (the pre-map twin)")
    ap.add_argument("--no-overlap-case", action="store_true",
                    help="skip the third case (the loop with --overlap-update)")
    ap.add_argument("--json", default=None, help="also write the figures here")
    a = ap.parse_args(argv)
    for name, value, low in (("--seconds", a.seconds, 1e-3), ("--slices", a.slices, 1), ("--envs", a.envs, 1),
                             ("--threads", a.threads, 1), ("--torch-threads", a.torch_threads, 1)):
        if not value >= low:
            print(f"bench_train: error: {name} {value}: must be at least {low:g}", file=sys.stderr)
            return 2
    torch.set_num_threads(a.torch_threads)
    tasks = parse_tasks(a.tasks, Path(a.maps_dir))
    sim = envs_mod.sim_config()
    sim.mapping = not a.mapping_off
    cfg = TrainConfig(policy="pirl", envs=a.envs, threads=a.threads, torch_threads=a.torch_threads,
                      weights=a.weights, use_map=not a.no_map)

    def fresh_env():
        return envs_mod.TaskEnv(tasks, a.envs, seed=1, threads=a.threads, field_cache=a.field_cache,
                                config=sim)

    # The cases take turns in short slices, so that a change of the machine's load during the run
    # (it is shared) falls on every case alike and the ratios stay comparable.
    cases = {"sim": _SimOnly(fresh_env(), a.envs, 1), "loop": _TrainingLoop(fresh_env(), cfg)}
    if not a.no_overlap_case:
        cases["overlap"] = _TrainingLoop(fresh_env(), dataclasses.replace(cfg, overlap_update=True))
    try:
        for _ in range(a.slices):
            for case in cases.values():
                case.run(a.seconds / a.slices)
    finally:
        for case in cases.values():
            case.close()
    rate = {k: c.decisions / c.seconds for k, c in cases.items()}
    sim_rate, train_rate, extra = rate["sim"], rate["loop"], cases["loop"].shares()
    out = {"tasks": a.tasks, "envs": a.envs, "env_threads": a.threads, "torch_threads": a.torch_threads,
           "mapping": not a.mapping_off, "policy_map": not a.no_map, "seconds_per_case": a.seconds,
           "slices": a.slices, "simulator_decisions_per_s": sim_rate, "training_decisions_per_s": train_rate,
           "ratio_training_to_simulator": train_rate / sim_rate, **extra}
    print(f"simulator alone (step_heading, random bins):  {sim_rate:9.0f} decisions/s")
    print(f"training loop (env + policy + PPO update):    {train_rate:9.0f} decisions/s "
          f"(ratio {train_rate / sim_rate:.2f}; {_shares(extra)})")
    if "overlap" in cases:
        ov_rate, ov_extra = rate["overlap"], cases["overlap"].shares()
        out.update({"overlap_training_decisions_per_s": ov_rate,
                    "overlap_ratio_training_to_simulator": ov_rate / sim_rate,
                    **{f"overlap_{k}": v for k, v in ov_extra.items()}})
        print(f"training loop, --overlap-update:              {ov_rate:9.0f} decisions/s "
              f"(ratio {ov_rate / sim_rate:.2f}; {_shares(ov_extra)}; update = the wait for it)")
    print(f"ratio training / simulator: {train_rate / sim_rate:.2f}")
    if a.json:
        tmp = Path(f"{a.json}.tmp")
        tmp.write_text(json.dumps(out, indent=2) + "\n")
        tmp.replace(a.json)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
