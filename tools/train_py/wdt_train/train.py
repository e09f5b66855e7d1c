"""`python -m wdt_train train`: PPO over the curriculum (see README.md and curriculum.py).

Per task: a VecEnv of N envs on that task alone (seed derived from --seed and the task's
position), PPO iterations of --rollout decisions per env until the task is solved (> 6 of the last
10 finished episodes succeeded, in completion order, env index breaking ties) or
--max-episodes-per-task episodes have finished. The network and optimiser carry over from task
to task. After every task: a checkpoint (<out>.ckpt.pt, for --resume), the .wdtm export, a row of
<out>.tasks.csv. Every update: a row of <out>.updates.csv.

Reproducibility: torch.manual_seed(seed); every task draws actions and minibatch orders from a
torch.Generator seeded by (seed, task position) and its env seed likewise, so a run resumed at a
task boundary continues exactly as an uninterrupted one (on the same device and thread count).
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
from wdt_train.policy import GruActorCritic, export_policy, heading_of_bin, obs_to_torch
from wdt_train.ppo import Actor, PpoConfig, Rollout, ppo_update
from wdt_train.rewards import POLICIES, RewardWeights, compose, load_weights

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


def train(cfg: TrainConfig, resume: bool = False, log=None) -> dict:
    """Runs the curriculum; returns a summary dict (also written to <out>.json)."""
    if cfg.policy not in POLICIES:
        raise ValueError(f"--policy {cfg.policy!r}: expected one of {POLICIES}")
    torch.set_num_threads(max(1, cfg.torch_threads))
    torch.manual_seed(cfg.seed)
    device = _device(cfg.device)
    ppo_cfg = PpoConfig(**cfg.ppo)
    if cfg.weights and (Path(cfg.weights).exists() or cfg.policy != "nprl"):
        weights = load_weights(cfg.weights)
    else:
        weights = RewardWeights()  # NPRL uses only the base terms (documented defaults)
    tasks = parse_tasks(cfg.tasks, Path(cfg.maps_dir))
    p = paths_for(cfg.out)
    log = log or stderr_log

    net = GruActorCritic(mlp=cfg.mlp, hidden=cfg.hidden, activation=cfg.activation).to(device)
    opt = torch.optim.Adam(net.parameters(), lr=ppo_cfg.lr, eps=1e-5)
    start_pos, counters = 0, {"episodes": 0, "decisions": 0, "updates": 0, "seconds": 0.0}
    if resume:
        if not p["ckpt"].exists():
            raise FileNotFoundError(f"{p['ckpt']}: no checkpoint to resume from")
        ck = torch.load(p["ckpt"], map_location=device, weights_only=False)
        old = ck["config"]
        for k in ("policy", "tasks", "seed", "envs", "hidden", "mlp", "horizon", "max_episodes_per_task"):
            if old.get(k) != asdict(cfg).get(k):
                raise ValueError(f"{p['ckpt']}: config.{k}: checkpoint has {old.get(k)!r}, run asks {asdict(cfg).get(k)!r}")
        net.load_state_dict(ck["net"])
        opt.load_state_dict(ck["opt"])
        start_pos, counters = ck["next_task"], ck["counters"]
        log(f"resuming {p['ckpt']} at task {start_pos + 1}/{len(tasks)}")
    task_log = _Csv(p["tasks"], TASK_FIELDS, append=resume)
    upd_log = _Csv(p["updates"], UPDATE_FIELDS, append=resume)
    meta_cfg = {**asdict(cfg), "reward_weights": weights.to_json()}
    t_run = time.perf_counter()
    seconds_before = counters["seconds"]
    tasks_this_run = 0
    episodes_at_start = counters["episodes"]

    try:
        for pos in range(start_pos, len(tasks)):
            task = tasks[pos]
            t0 = time.perf_counter()
            env = envs_mod.TaskEnv([task], cfg.envs, seed=derive_seed(cfg.seed, pos, task.name, "env"),
                                   threads=cfg.threads, field_cache=cfg.field_cache,
                                   config=envs_mod.sim_config(cfg.horizon))
            gen = torch.Generator().manual_seed(derive_seed(cfg.seed, pos, task.name, "torch"))
            actor = Actor(net, cfg.envs, device)
            window = SuccessWindow(cfg.success_window, cfg.success_need)
            ep = succ = dec = prim = upd = 0
            stop = False
            obs = env.obs()
            last_print = time.perf_counter()
            while not stop:
                def on_episode(success: bool) -> bool:
                    nonlocal ep, succ
                    ep += 1
                    succ += int(success)
                    window.add(success)
                    return window.solved or ep >= cfg.max_episodes_per_task

                ro, obs, d, pr, stop = collect_rollout(env, actor, obs, gen, ppo_cfg.rollout, cfg, weights, device,
                                                       on_episode)
                dec += d
                prim += pr
                last_v = actor.value(obs_to_torch(obs, device))
                stats = ppo_update(net, opt, ro, last_v, ppo_cfg, gen, device)
                upd += 1
                counters["updates"] += 1
                now = time.perf_counter()
                upd_log.row({"update": counters["updates"], "task": task.name, "task_episodes": ep,
                             "total_episodes": counters["episodes"] + ep, "decisions": counters["decisions"] + dec,
                             "mean_reward": float(ro.rewards[: ro.t].mean()), **stats, "last10_rate": window.rate,
                             "seconds": seconds_before + now - t_run})
                if cfg.max_updates_total and counters["updates"] >= cfg.max_updates_total:
                    stop = True
                if now - last_print >= cfg.progress_every_s:
                    last_print = now
                    _progress(log, pos, len(tasks), task, ep, window, counters, ep, now - t_run, tasks_this_run,
                              start_pos, now - t0, episodes_at_start=episodes_at_start)
            secs = time.perf_counter() - t0
            counters["episodes"] += ep
            counters["decisions"] += dec
            counters["seconds"] = seconds_before + time.perf_counter() - t_run
            tasks_this_run += 1
            task_log.row({"task_pos": pos + 1, "task": task.name, "map": task.map_name, "target": task.target_id,
                          "category": env.category(0), "episodes": ep, "successes": succ, "solved": int(window.solved),
                          "decisions": dec, "primitives": prim, "updates": upd, "seconds": secs,
                          "total_episodes": counters["episodes"], "last10_rate": window.rate})
            _progress(log, pos, len(tasks), task, ep, window, counters, 0, time.perf_counter() - t_run,
                      tasks_this_run, start_pos, secs, end=True,
                      episodes_at_start=episodes_at_start)
            torch.save({"net": net.state_dict(), "opt": opt.state_dict(), "next_task": pos + 1,
                        "counters": counters, "config": asdict(cfg)}, p["ckpt"])
            export_policy(net, p["model"], cfg.policy, meta_cfg,
                          extra={"tasks_done": pos + 1, "tasks_total": len(tasks), "episodes": counters["episodes"]})
            net.to(device)
            if cfg.max_updates_total and counters["updates"] >= cfg.max_updates_total:
                break
            if cfg.stop_after_tasks and tasks_this_run >= cfg.stop_after_tasks:
                break
    finally:
        task_log.close()
        upd_log.close()
    summary = {"config": meta_cfg, "counters": counters, "tasks": len(tasks), "model": str(p["model"])}
    p["config"].write_text(json.dumps(summary, indent=2) + "\n")
    return summary


def collect_rollout(env, actor: Actor, obs, gen: torch.Generator, steps: int, cfg: TrainConfig,
                    weights: RewardWeights, device: torch.device, on_episode):
    """Up to `steps` decisions of every env of `env` with the actor's policy (the seam the Ray
    trainer's rollout workers share, wdt_train/ray_train.py). on_episode(success) is called for
    every finished episode in (step, env index) order; True ends the rollout after that episode's
    step. Returns (rollout, observations after it, decisions, primitives, stopped)."""
    ro = Rollout(steps, env.num_envs, cfg.hidden)
    ro.h0 = actor.h.detach().cpu().numpy().copy()
    dec = prim = 0
    stop = False
    for _ in range(steps):
        a, lp, v = actor.act(obs_to_torch(obs, device), gen)
        start = actor.start.copy()
        ing, done, success = env.step(heading_of_bin(a))
        r = compose(ing, cfg.policy, weights)
        ro.add(obs, start, a, lp, v, r, done)
        actor.episode_done(done)
        dec += env.num_envs
        prim += int(ing[:, ING["primitives"]].sum())
        for i in np.flatnonzero(done):
            if on_episode(bool(success[i])):
                stop = True
                break
        obs = env.obs()
        if stop:
            break
    return ro, obs, dec, prim, stop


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
    obs = env.obs()
    while n < episodes:
        a, _, _ = actor.act(obs_to_torch(obs, device), gen, greedy=greedy)
        ing, done, success = env.step(heading_of_bin(a))
        steps += ing[:, ING["primitives"]]
        actor.episode_done(done)
        for i in np.flatnonzero(done):
            if n < episodes:
                n += 1
                succ += int(success[i])
                prims.append(steps[i])
            steps[i] = 0
        obs = env.obs()
    return {"episodes": n, "success_rate": succ / n, "mean_primitives": float(np.mean(prims))}


def _progress(log, pos, n_tasks, task: TaskRef, ep, window, counters, ep_running, elapsed, tasks_run, start_pos,
              task_secs, end=False, episodes_at_start=0):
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
        f"episodes {total_ep} | {rate:.1f} ep/s | elapsed {_fmt_time(elapsed)} ETA {_fmt_time(eta)}")


def stderr_log(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)
