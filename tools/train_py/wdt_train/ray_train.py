"""`python -m wdt_train train --ray ADDRESS --workers W`: PPO with rollout workers as Ray actors.

Each worker is a Ray actor that owns a C++ VecEnv of --envs envs on the current task, a copy of
the policy and its own action generator; the learner (this process) broadcasts the weights
(one object in Ray's store per update), gathers the W rollouts, runs the PPO update on all of
them (W x envs envs) and repeats, over the same curriculum as the local trainer (train.py).

Seeding: worker 0's env and action generator are seeded exactly as the local trainer's, and its
generator's state travels with its rollout to the learner (which draws the minibatch orders from
it, as the local trainer draws both from one generator) and back with the weights. So W = 1 on
Ray repeats the local run number for number. Worker k > 0 gets derive_seed(..., k) seeds.

Episodes of several workers are counted in (step, worker, env) order. A task ends when its
window is solved or its episode cap reached in that order; a worker whose own episodes already
end the task stops its rollout there, and the others' rollouts are cut to the shortest (the cut
steps are bootstrapped with their stored values).
"""
from __future__ import annotations

import time
from dataclasses import asdict
from pathlib import Path

import numpy as np
import torch

from wdt_train import envs as envs_mod
from wdt_train.curriculum import SuccessWindow, parse_tasks
from wdt_train.policy import GruActorCritic, export_policy, obs_to_torch, policy_groups
from wdt_train.ray_eval import connect
from wdt_train.ppo import Actor, PpoConfig, Rollout, make_optimizer, ppo_update
from wdt_train.rewards import POLICIES, RewardWeights, load_weights
from wdt_train.train import (TASK_FIELDS, UPDATE_FIELDS, StageCounts, TrainConfig, _Csv, collect_rollout, derive_seed,
                             paths_for, stderr_log)


def _weights_for(cfg: TrainConfig) -> RewardWeights:
    if cfg.weights and (Path(cfg.weights).exists() or cfg.policy != "nprl"):
        return load_weights(cfg.weights)
    return RewardWeights()


def worker_seeds(cfg: TrainConfig, pos: int, task_name: str, k: int) -> tuple[int, int]:
    """(env seed, action-generator seed) of worker k on task position pos; worker 0's are the
    local trainer's."""
    extra = () if k == 0 else (k,)
    return (derive_seed(cfg.seed, pos, task_name, "env", *extra), derive_seed(cfg.seed, pos, task_name, "torch", *extra))


class RolloutWorker:
    """A rollout worker (a Ray actor in train_ray; a plain object works the same locally)."""

    def __init__(self, cfg: TrainConfig, k: int):
        torch.set_num_threads(max(1, cfg.torch_threads))
        self.cfg, self.k = cfg, k
        self.device = torch.device("cpu")
        self.weights = _weights_for(cfg)
        self.net = GruActorCritic(mlp=cfg.mlp, hidden=cfg.hidden, activation=cfg.activation,
                                  groups=policy_groups(cfg.use_map, cfg.bearings), map_features=cfg.map_features)
        self.env = self.actor = self.gen = self.obs = None

    def start_task(self, task, pos: int) -> str:
        """A fresh VecEnv, hidden state and generator for the task at curriculum position pos;
        returns the task's category."""
        cfg = self.cfg
        env_seed, torch_seed = worker_seeds(cfg, pos, task.name, self.k)
        self.env = envs_mod.TaskEnv([task], cfg.envs, seed=env_seed, threads=cfg.threads, field_cache=cfg.field_cache,
                                    config=envs_mod.sim_config(cfg.horizon))
        self.gen = torch.Generator().manual_seed(torch_seed)
        self.actor = Actor(self.net, cfg.envs, self.device)
        self.obs = self.env.obs(self.net.groups)
        return self.env.category(0)

    def rollout(self, state_dict, window_last: list[bool], episodes: int, gen_state=None):
        """One rollout with the broadcast weights, the task's window as the learner has it, and (for
        worker 0) the generator state the learner handed back."""
        cfg = self.cfg
        ppo_cfg = PpoConfig(**cfg.ppo)
        self.net.load_state_dict(state_dict)
        if gen_state is not None:
            self.gen.set_state(gen_state)
        window = SuccessWindow(cfg.success_window, cfg.success_need)
        for s in window_last:
            window.add(s)
        successes: list[bool] = []

        def on_episode(success: bool) -> bool:
            successes.append(success)
            window.add(success)
            return window.solved or episodes + len(successes) >= cfg.max_episodes_per_task

        counts = StageCounts()
        ro, self.obs, _ = collect_rollout(self.env, self.actor, self.obs, self.net, cfg, ppo_cfg, self.weights, self.gen,
                                          self.device, counts, on_episode)
        dec, prim = counts.decisions, counts.primitives
        last_v = self.actor.value(obs_to_torch(self.obs, self.device, self.net.groups))
        ends = [(t, int(i)) for t in range(ro.t) for i in np.flatnonzero(ro.dones[t])][: len(successes)]
        return {"ro": ro, "last_v": last_v, "ends": ends, "successes": successes, "decisions": dec,
                "primitives": prim, "gen_state": self.gen.get_state() if self.k == 0 else None}


def merge_rollouts(parts: list[dict], T: int, hidden: int, groups=None) -> tuple[Rollout, np.ndarray]:
    """The workers' rollouts cut to T steps, side by side along the env axis, and the bootstrap
    values after step T (a cut rollout bootstraps from its stored value at T)."""
    n = [p["ro"].N for p in parts]
    ro = Rollout(T, sum(n), hidden, groups=groups)
    ro.t = T
    cols = np.cumsum([0] + n)
    last = []
    for k, p in enumerate(parts):
        src: Rollout = p["ro"]
        a, b = cols[k], cols[k + 1]
        for g in ro.obs:
            ro.obs[g][:, a:b] = src.obs[g][:T]
        for name in ("actions", "logp", "values", "rewards", "dones", "starts"):
            getattr(ro, name)[:, a:b] = getattr(src, name)[:T]
        ro.h0[a:b] = src.h0
        last.append(src.values[T] if src.t > T else p["last_v"])
    return ro, np.concatenate(last)


def train_ray(cfg: TrainConfig, address: str, workers: int, log=None) -> dict:
    """The curriculum of train.train with W Ray rollout workers (no --resume); writes the same
    <out>.wdtm, .ckpt.pt, .tasks.csv and .updates.csv."""
    import ray

    if cfg.policy not in POLICIES:
        raise ValueError(f"--policy {cfg.policy!r}: expected one of {POLICIES}")
    if workers < 1:
        raise ValueError(f"--workers {workers}: must be at least 1")
    if cfg.regime != "curriculum":
        raise ValueError(f"--regime {cfg.regime}: --ray runs the curriculum regime only")
    log = log or stderr_log
    torch.set_num_threads(max(1, cfg.torch_threads))
    torch.manual_seed(cfg.seed)
    device = torch.device("cpu")
    ppo_cfg = PpoConfig(**cfg.ppo)
    weights = _weights_for(cfg)
    tasks = parse_tasks(cfg.tasks, Path(cfg.maps_dir))
    p = paths_for(cfg.out)
    net = GruActorCritic(mlp=cfg.mlp, hidden=cfg.hidden, activation=cfg.activation,
                         groups=policy_groups(cfg.use_map, cfg.bearings), map_features=cfg.map_features).to(device)
    opt = make_optimizer(net, ppo_cfg)
    counters = {"episodes": 0, "decisions": 0, "updates": 0, "seconds": 0.0}
    meta_cfg = {**asdict(cfg), "reward_weights": weights.to_json(), "ray_workers": workers}

    connect(address)
    remote = ray.remote(num_cpus=1)(RolloutWorker)
    pool = [remote.remote(cfg, k) for k in range(workers)]
    task_log = _Csv(p["tasks"], TASK_FIELDS, append=False)
    upd_log = _Csv(p["updates"], UPDATE_FIELDS, append=False)
    t_run = time.perf_counter()
    try:
        for pos, task in enumerate(tasks):
            t0 = time.perf_counter()
            category = ray.get([w.start_task.remote(task, pos) for w in pool])[0]
            gen = torch.Generator()
            gen_state = torch.Generator().manual_seed(worker_seeds(cfg, pos, task.name, 0)[1]).get_state()
            window = SuccessWindow(cfg.success_window, cfg.success_need)
            ep = succ = dec = prim = upd = 0
            stop = False
            while not stop:
                sd = ray.put({k: v.detach().cpu() for k, v in net.state_dict().items()})
                parts = ray.get([w.rollout.remote(sd, list(window.last), ep, gen_state if k == 0 else None)
                                 for k, w in enumerate(pool)])
                T = min(part["ro"].t for part in parts)
                # Episodes in (step, worker, env) order, up to the end of the task.
                events = sorted((t, k, i, s) for k, part in enumerate(parts)
                                for (t, i), s in zip(part["ends"], part["successes"]) if t < T)
                for t, _, _, s in events:
                    ep += 1
                    succ += int(s)
                    window.add(s)
                    if window.solved or ep >= cfg.max_episodes_per_task:
                        stop = True
                        T = t + 1
                        break
                dec += sum(part["decisions"] for part in parts)
                prim += sum(part["primitives"] for part in parts)
                ro, last_v = merge_rollouts(parts, T, cfg.hidden, net.groups)
                gen.set_state(parts[0]["gen_state"])
                stats = ppo_update(net, opt, ro, last_v, ppo_cfg, gen, device)
                gen_state = gen.get_state()
                upd += 1
                counters["updates"] += 1
                upd_log.row({"update": counters["updates"], "task": task.name, "task_episodes": ep,
                             "total_episodes": counters["episodes"] + ep, "decisions": counters["decisions"] + dec,
                             "mean_reward": float(ro.rewards[: ro.t].mean()), **stats, "last10_rate": window.rate,
                             "seconds": time.perf_counter() - t_run})
                if cfg.max_updates_total and counters["updates"] >= cfg.max_updates_total:
                    stop = True
            secs = time.perf_counter() - t0
            counters["episodes"] += ep
            counters["decisions"] += dec
            counters["seconds"] = time.perf_counter() - t_run
            task_log.row({"task_pos": pos + 1, "task": task.name, "map": task.map_name, "target": task.target_id,
                          "category": category, "episodes": ep, "successes": succ, "solved": int(window.solved),
                          "decisions": dec, "primitives": prim, "updates": upd, "seconds": secs,
                          "total_episodes": counters["episodes"], "last10_rate": window.rate})
            log(f"[ray x{workers}] task {pos + 1}/{len(tasks)} {task.name}: {ep} episodes, {upd} updates, "
                f"{dec / max(secs, 1e-9):.0f} decisions/s")
            torch.save({"net": net.state_dict(), "opt": opt.state_dict(), "next_task": pos + 1,
                        "counters": counters, "config": asdict(cfg)}, p["ckpt"])
            export_policy(net, p["model"], cfg.policy, meta_cfg,
                          extra={"tasks_done": pos + 1, "tasks_total": len(tasks), "episodes": counters["episodes"]})
            if cfg.max_updates_total and counters["updates"] >= cfg.max_updates_total:
                break
    finally:
        task_log.close()
        upd_log.close()
        for w in pool:
            ray.kill(w)
    return {"config": meta_cfg, "counters": counters, "tasks": len(tasks), "model": str(p["model"])}
