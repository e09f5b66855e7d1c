"""`python -m wdt_train train`: PPO over the C++ simulator (see README.md and curriculum.py).

The run is a list of *stages*, each on a fresh VecEnv of N envs (seed derived from --seed and the
stage's position); the network and optimiser carry over from stage to stage. Two regimes:

- `curriculum` (the paper's, section V; Fig. 4): one stage per task A1, A2, ..., O10 in order,
  PPO iterations of --rollout decisions per env until the task is solved (> 6 of the last 10
  finished episodes succeeded, in completion order, env index breaking ties) or
  --max-episodes-per-task episodes have finished.
- `multitask` (the shipped models; a documented deviation): every stage draws its episodes across
  all tasks of --tasks (VecEnv picks a task per episode, seeded) and runs --stage-updates PPO
  updates; --updates in all.

After every stage: a checkpoint (<out>.ckpt.pt, for --resume), the .wdtm export, a row of
<out>.tasks.csv. Every update: a row of <out>.updates.csv. --max-minutes ends the run (resumable)
after the update that crosses the wall-time cap; the unfinished stage is not checkpointed.

The loop is two functions: collect_rollout (one chunk of decisions from the envs, the actor's
hidden state carried) and apply_update (the PPO update of it, through update_runner.UpdateRunner:
in line, or with --overlap-update on a background thread while the next chunk is collected, one
update of policy lag; off by default).

Reproducibility: torch.manual_seed(seed); every stage draws actions and minibatch orders from a
torch.Generator seeded by (seed, stage position) and its env seed likewise, so a run resumed at a
stage boundary continues exactly as an uninterrupted one (on the same device and thread count).
With --overlap-update the update draws its minibatch orders from a generator of its own (seeded
likewise), so the run is as reproducible as without.
"""
from __future__ import annotations

import csv
import hashlib
import json
import math
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch

from wdt_train import envs as envs_mod
from wdt_train.contract import ING
from wdt_train.curriculum import SuccessWindow, TaskRef, parse_tasks
from wdt_train.policy import GruActorCritic, export_policy, heading_of_bin, obs_to_torch, policy_groups
from wdt_train.ppo import DISCOUNTS, Actor, PpoConfig, Rollout, make_optimizer
from wdt_train.rewards import DISTANCES, POLICIES, RewardWeights, compose, load_weights
from wdt_train.update_runner import UpdateRunner

TASK_FIELDS = ["task_pos", "task", "map", "target", "category", "episodes", "successes", "solved", "decisions",
               "primitives", "updates", "seconds", "total_episodes", "last10_rate"]
UPDATE_FIELDS = ["update", "task", "task_episodes", "total_episodes", "decisions", "mean_reward", "policy_loss",
                 "value_loss", "entropy", "approx_kl", "clip_frac", "last10_rate", "seconds"]


def derive_seed(*parts: Any) -> int:
    """A 63-bit seed from any parts (stable across runs and platforms)."""
    h = hashlib.sha256("/".join(str(p) for p in parts).encode()).digest()
    return int.from_bytes(h[:8], "little") & 0x7FFFFFFFFFFFFFFF


@dataclass
class TrainConfig:
    policy: str = "pirl"
    out: str = "models/pirl.wdtm"
    tasks: str = "A..O"
    maps_dir: str = "maps"
    weights: str | None = "models/reward_weights.json"
    envs: int = 16
    threads: int = 1              # env threads (VecEnv pool)
    torch_threads: int = 1        # torch intra-op threads; 1 measured ~30x faster than 2 on the shared 2-core box
    seed: int = 1
    max_episodes_per_task: int = 1000
    success_window: int = 10
    success_need: int = 6
    mlp: list = field(default_factory=lambda: [64])
    hidden: int = 64
    activation: str = "tanh"
    device: str = "auto"
    field_cache: str = "build/field_cache"
    ppo: dict = field(default_factory=lambda: PpoConfig().to_json())
    max_updates_total: int = 0    # 0 = unlimited (a safety cap for tests)
    horizon: int = 0              # primitives per episode; 0 = the simulator's default (1000)
    stop_after_tasks: int = 0     # end the run (resumable) after this many tasks of this run; 0 = all
    progress_every_s: float = 5.0
    use_map: bool = True          # the local_map group through the CNN (False: the pre-map contract)
    regime: str = "curriculum"    # curriculum | multitask
    updates: int = 600            # multitask: PPO updates in all
    stage_updates: int = 25       # multitask: updates per stage (checkpoint / resume granularity)
    max_minutes: float = 0.0      # wall-time cap of this run (0 = none); the run stays resumable
    overlap_update: bool = False  # PPO update on a background thread during the next rollout (1 update of lag)
    map_features: int = 0         # > 0: the map CNN's 256 features projected to this many (Linear + activation)
    bearings: bool = False        # the bearings group: (cos, sin) of every angle beside the angles
    random_starts: float = 0.0    # > 0: episodes start at free cells >= this geodesic distance (m) from the
                                  # target, random turn-step heading (VecEnv.set_random_starts); 0: the map's start
    distance_cost: str = "geodesic"  # the distance cost's metric: geodesic | euclid (rewards.DISTANCES)
    snr_ascent_blur_m: float = 0.0  # > 0: C_SNR's target nu_t is the SNR gradient blurred at this scale (m)
                                    # (WirelessField.with_blurred_ascent); 0: the field's 8-neighbour ascent

REGIMES = ("curriculum", "multitask")


@dataclass
class Stage:
    """One VecEnv's worth of training: its tasks, and when it ends (a curriculum task: solved or
    max_episodes; a multitask stage: after `updates` updates)."""

    name: str
    tasks: list
    max_episodes: int = 0         # 0 = no episode cap
    updates: int = 0              # 0 = no update cap
    solve: bool = True            # the success window ends the stage


def make_stages(cfg: "TrainConfig", tasks: list) -> list[Stage]:
    if cfg.regime == "curriculum":
        return [Stage(t.name, [t], max_episodes=cfg.max_episodes_per_task) for t in tasks]
    n = max(1, math.ceil(cfg.updates / max(1, cfg.stage_updates)))
    return [Stage(f"mix{k + 1}", list(tasks), updates=min(cfg.stage_updates, cfg.updates - k * cfg.stage_updates),
                  solve=False) for k in range(n)]


def _device(name: str) -> torch.device:
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    return torch.device(name)


class _Csv:
    def __init__(self, path: Path, fields: list[str], append: bool):
        path.parent.mkdir(parents=True, exist_ok=True)
        fresh = not append or not path.exists()
        self.f = open(path, "w" if fresh else "a", newline="")
        self.w = csv.DictWriter(self.f, fieldnames=fields)
        if fresh:
            self.w.writeheader()

    def row(self, d: dict) -> None:
        self.w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in d.items()})
        self.f.flush()

    def close(self) -> None:
        self.f.close()


def paths_for(out: str | Path) -> dict[str, Path]:
    out = Path(out)
    stem = out.with_suffix("")
    return {"model": out, "ckpt": Path(f"{stem}.ckpt.pt"), "tasks": Path(f"{stem}.tasks.csv"),
            "updates": Path(f"{stem}.updates.csv"), "config": Path(f"{stem}.json")}


def _fmt_time(s: float) -> str:
    if not math.isfinite(s):
        return "?"
    s = int(s)
    return f"{s // 3600}:{s % 3600 // 60:02d}:{s % 60:02d}"


@dataclass
class StageCounts:
    """What one stage has done so far."""

    episodes: int = 0
    successes: int = 0
    decisions: int = 0
    primitives: int = 0
    updates: int = 0


def collect_rollout(env, actor: Actor, obs: dict, net: GruActorCritic, cfg: TrainConfig, ppo_cfg: PpoConfig,
                    weights: RewardWeights, gen: torch.Generator, device, counts: StageCounts, on_episode):
    """One chunk of up to ppo_cfg.rollout decisions per env. on_episode(success) is called for every
    finished episode and returns True to end the stage (the chunk then ends after that step).
    Returns (rollout, next observations, stop)."""
    ro = Rollout(ppo_cfg.rollout, cfg.envs, net.hidden_size, groups=net.groups)
    ro.h0 = actor.h.detach().cpu().numpy().copy()
    stop = False
    for _ in range(ppo_cfg.rollout):
        a, lp, v = actor.act(obs_to_torch(obs, device, net.groups), gen)
        start = actor.start.copy()
        ing, done, success = env.step(heading_of_bin(a))
        r = compose(ing, cfg.policy, weights, cfg.distance_cost)
        ro.add(obs, start, a, lp, v, r, done, primitives=ing[:, ING["primitives"]])
        actor.episode_done(done)
        counts.decisions += cfg.envs
        counts.primitives += int(ing[:, ING["primitives"]].sum())
        for i in np.flatnonzero(done):
            counts.episodes += 1
            counts.successes += int(success[i])
            if on_episode(bool(success[i])):
                stop = True
                break
        obs = env.obs(net.groups)
        if stop:
            break
    return ro, obs, stop


def apply_update(runner: UpdateRunner, ro: Rollout, actor: Actor, obs: dict, device, info=None) -> list:
    """Starts the PPO update of the chunk, bootstrapped from V of the observations after it (under
    the acting network, the one that collected the chunk). Returns the updates that finished, as
    (stats, rollout, info) (UpdateRunner.update)."""
    last_v = actor.value(obs_to_torch(obs, device, actor.net.groups))
    return runner.update(ro, last_v, info)


def train(cfg: TrainConfig, resume: bool = False, log=None) -> dict:
    """Runs the stages of the regime; returns a summary dict (also written to <out>.json)."""
    if cfg.policy not in POLICIES:
        raise ValueError(f"--policy {cfg.policy!r}: expected one of {POLICIES}")
    if cfg.regime not in REGIMES:
        raise ValueError(f"--regime {cfg.regime!r}: expected one of {REGIMES}")
    if cfg.distance_cost not in DISTANCES:
        raise ValueError(f"--distance-cost {cfg.distance_cost!r}: expected one of {DISTANCES}")
    torch.set_num_threads(max(1, cfg.torch_threads))
    torch.manual_seed(cfg.seed)
    device = _device(cfg.device)
    ppo_cfg = PpoConfig(**cfg.ppo)
    if ppo_cfg.discount not in DISCOUNTS:
        raise ValueError(f"--discount: {ppo_cfg.discount!r}: expected one of {', '.join(DISCOUNTS)}")
    if cfg.weights and (Path(cfg.weights).exists() or cfg.policy != "nprl"):
        weights = load_weights(cfg.weights)
    else:
        weights = RewardWeights()  # NPRL uses only the base terms (documented defaults)
    tasks = parse_tasks(cfg.tasks, Path(cfg.maps_dir))
    stages = make_stages(cfg, tasks)
    p = paths_for(cfg.out)
    log = log or stderr_log

    net = GruActorCritic(mlp=cfg.mlp, hidden=cfg.hidden, activation=cfg.activation,
                         groups=policy_groups(cfg.use_map, cfg.bearings), map_features=cfg.map_features).to(device)
    opt = make_optimizer(net, ppo_cfg)
    start_pos, counters = 0, {"episodes": 0, "decisions": 0, "updates": 0, "seconds": 0.0}
    if resume:
        if not p["ckpt"].exists():
            raise FileNotFoundError(f"{p['ckpt']}: no checkpoint to resume from")
        ck = torch.load(p["ckpt"], map_location=device, weights_only=False)
        old = ck["config"]
        for k in ("policy", "tasks", "seed", "envs", "hidden", "mlp", "horizon", "max_episodes_per_task", "use_map",
                  "regime", "updates", "stage_updates", "random_starts", "map_features", "bearings",
                  "snr_ascent_blur_m", "distance_cost"):
            if old.get(k, TrainConfig.__dataclass_fields__[k].default) != asdict(cfg).get(k):
                raise ValueError(f"{p['ckpt']}: config.{k}: checkpoint has {old.get(k)!r}, run asks {asdict(cfg).get(k)!r}")
        net.load_state_dict(ck["net"])
        opt.load_state_dict(ck["opt"])
        start_pos, counters = ck["next_task"], ck["counters"]
        log(f"resuming {p['ckpt']} at stage {start_pos + 1}/{len(stages)}")
    task_log = _Csv(p["tasks"], TASK_FIELDS, append=resume)
    upd_log = _Csv(p["updates"], UPDATE_FIELDS, append=resume)
    meta_cfg = {**asdict(cfg), "reward_weights": weights.to_json()}
    t_run = time.perf_counter()
    seconds_before = counters["seconds"]
    tasks_this_run = 0
    episodes_at_start = counters["episodes"]
    capped = False

    try:
        for pos in range(start_pos, len(stages)):
            stage = stages[pos]
            t0 = time.perf_counter()
            env = envs_mod.TaskEnv(stage.tasks, cfg.envs, seed=derive_seed(cfg.seed, pos, stage.name, "env"),
                                   threads=cfg.threads, field_cache=cfg.field_cache,
                                   config=envs_mod.sim_config(cfg.horizon), random_starts=cfg.random_starts,
                                   snr_ascent_blur_m=cfg.snr_ascent_blur_m)
            gen = torch.Generator().manual_seed(derive_seed(cfg.seed, pos, stage.name, "torch"))
            # In line the update shares the acting generator (the draws of the published runs);
            # in the background it must not: the two threads would interleave their draws.
            upd_gen = torch.Generator().manual_seed(derive_seed(cfg.seed, pos, stage.name, "update")) \
                if cfg.overlap_update else gen
            runner = UpdateRunner(net, opt, ppo_cfg, upd_gen, device, background=cfg.overlap_update)
            actor = Actor(runner.acting_net, cfg.envs, device)
            window = SuccessWindow(cfg.success_window, cfg.success_need)
            c = StageCounts()

            def on_episode(success: bool) -> bool:
                window.add(success)
                return (stage.solve and window.solved) or (stage.max_episodes and c.episodes >= stage.max_episodes)

            stop = False
            obs = env.obs(net.groups)
            last_print = time.perf_counter()
            try:
                while not stop:
                    ro, obs, stop = collect_rollout(env, actor, obs, net, cfg, ppo_cfg, weights, gen, device, c,
                                                    on_episode)
                    c.updates += 1
                    counters["updates"] += 1
                    row = {"update": counters["updates"], "task": stage.name, "task_episodes": c.episodes,
                           "total_episodes": counters["episodes"] + c.episodes,
                           "decisions": counters["decisions"] + c.decisions}
                    finished = apply_update(runner, ro, actor, obs, device, row)
                    if stage.updates and c.updates >= stage.updates:
                        stop = True
                    if cfg.max_updates_total and counters["updates"] >= cfg.max_updates_total:
                        stop = True
                    capped = bool(cfg.max_minutes and time.perf_counter() - t_run >= 60.0 * cfg.max_minutes
                                  and not stop)
                    if stop or capped:
                        finished += runner.drain()
                    now = time.perf_counter()
                    for stats, done_ro, done_row in finished:
                        upd_log.row({**done_row, "mean_reward": float(done_ro.rewards[: done_ro.t].mean()), **stats,
                                     "last10_rate": window.rate, "seconds": seconds_before + now - t_run})
                    if capped:
                        break
                    if now - last_print >= cfg.progress_every_s:
                        last_print = now
                        _progress(log, pos, len(stages), stage, c.episodes, window, counters, c.episodes,
                                  now - t_run, tasks_this_run, start_pos, now - t0,
                                  episodes_at_start=episodes_at_start, decisions=counters["decisions"] + c.decisions)
            finally:
                runner.close()
            if capped:
                log(f"wall-time cap of {cfg.max_minutes:g} min reached in stage {pos + 1}/{len(stages)} "
                    f"{stage.name} (not checkpointed; --resume continues from stage {pos + 1})")
                break
            secs = time.perf_counter() - t0
            counters["episodes"] += c.episodes
            counters["decisions"] += c.decisions
            counters["seconds"] = seconds_before + time.perf_counter() - t_run
            tasks_this_run += 1
            one = stage.tasks[0] if len(stage.tasks) == 1 else None
            task_log.row({"task_pos": pos + 1, "task": stage.name, "map": one.map_name if one else "mix",
                          "target": one.target_id if one else 0, "category": env.category(0) if one else "mix",
                          "episodes": c.episodes, "successes": c.successes, "solved": int(window.solved),
                          "decisions": c.decisions, "primitives": c.primitives, "updates": c.updates, "seconds": secs,
                          "total_episodes": counters["episodes"], "last10_rate": window.rate})
            _progress(log, pos, len(stages), stage, c.episodes, window, counters, 0, time.perf_counter() - t_run,
                      tasks_this_run, start_pos, secs, end=True, episodes_at_start=episodes_at_start,
                      decisions=counters["decisions"])
            torch.save({"net": net.state_dict(), "opt": opt.state_dict(), "next_task": pos + 1,
                        "counters": counters, "config": asdict(cfg)}, p["ckpt"])
            export_policy(net, p["model"], cfg.policy, meta_cfg,
                          extra={"tasks_done": pos + 1, "tasks_total": len(stages), "episodes": counters["episodes"],
                                 "decisions": counters["decisions"], "train_seconds": counters["seconds"]})
            net.to(device)
            if cfg.max_updates_total and counters["updates"] >= cfg.max_updates_total:
                break
            if cfg.stop_after_tasks and tasks_this_run >= cfg.stop_after_tasks:
                break
    finally:
        task_log.close()
        upd_log.close()
    summary = {"config": meta_cfg, "counters": counters, "tasks": len(stages), "model": str(p["model"]),
               "wall_time_capped": capped}
    p["config"].write_text(json.dumps(summary, indent=2) + "\n")
    return summary


@torch.no_grad()
def evaluate(net: GruActorCritic, task: TaskRef, episodes: int, seed: int, envs: int = 16, greedy: bool = False,
             horizon: int = 0, field_cache: str = "build/field_cache", threads: int = 1) -> dict:
    """Success rate and mean primitives of the first `episodes` finished episodes of a policy on
    one task (sampled headings unless greedy; seeded)."""
    device = next(net.parameters()).device
    env = envs_mod.TaskEnv([task], envs, seed=derive_seed(seed, task.name, "eval"), threads=threads,
                           field_cache=field_cache, config=envs_mod.sim_config(horizon))
    gen = torch.Generator().manual_seed(derive_seed(seed, task.name, "eval-torch"))
    actor = Actor(net, envs, device)
    succ, prims, n = 0, [], 0
    steps = np.zeros(envs)
    obs = env.obs(net.groups)
    while n < episodes:
        a, _, _ = actor.act(obs_to_torch(obs, device, net.groups), gen, greedy=greedy)
        ing, done, success = env.step(heading_of_bin(a))
        steps += ing[:, ING["primitives"]]
        actor.episode_done(done)
        for i in np.flatnonzero(done):
            if n < episodes:
                n += 1
                succ += int(success[i])
                prims.append(steps[i])
            steps[i] = 0
        obs = env.obs(net.groups)
    return {"episodes": n, "success_rate": succ / n, "mean_primitives": float(np.mean(prims))}


def _progress(log, pos, n_tasks, task, ep, window, counters, ep_running, elapsed, tasks_run, start_pos,
              task_secs, end=False, episodes_at_start=0, decisions=0):
    """One progress line: the task, its episodes and window, tasks done, episodes, rate, ETA
    (elapsed per task of this run times the tasks left)."""
    total_ep = counters["episodes"] + ep_running
    rate = (total_ep - episodes_at_start) / max(elapsed, 1e-9)
    done_tasks = pos + (1 if end else 0)
    run_tasks = done_tasks - start_pos
    eta = elapsed / run_tasks * (n_tasks - done_tasks) if run_tasks > 0 else float("nan")
    tag = "done" if end else "run "
    log(f"[{tag} task {pos + 1}/{n_tasks} {task.name}] episodes {ep} (last10 {window.rate:.1f}, "
        f"{'solved' if window.solved else 'open'}) {task_secs:.1f}s | tasks done {done_tasks}/{n_tasks} | "
        f"episodes {total_ep} | {rate:.1f} ep/s | decisions {decisions} | elapsed {_fmt_time(elapsed)} ETA {_fmt_time(eta)}")


def stderr_log(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)
