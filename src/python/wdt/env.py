"""Gymnasium-style wrapper over ``wdt.VecEnv`` (numpy only, no gymnasium dependency).

Observations are dicts of numpy *views* over the C++ environment's buffers: they change in place on
the next ``step``/``reset`` (copy what you keep). Rewards are not composed here: ``step`` returns
the per-step reward ingredients ``[N, K]`` (columns ``wdt.REWARD_COLUMNS``) so that the trainer
composes NPRL / PIRL / ablations itself. Auto-reset happens inside ``step`` (same step): where
``terminated | truncated`` is set, the observation row is already the next episode's first.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from wdt._native import REWARD_COLUMNS, SimConfig, VecEnv, WIRELESS_FEATURES

__all__ = ["Box", "Discrete", "WdtVecEnv", "REWARD_COLUMNS", "reward_column"]


@dataclass(frozen=True)
class Box:
    """A box of shape ``shape`` (per env) with bounds ``low``/``high`` and a dtype."""

    low: float
    high: float
    shape: tuple
    dtype: type = np.float32

    def contains(self, x) -> bool:
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def sample(self, rng: np.random.Generator):
        lo = self.low if math.isfinite(self.low) else -1.0
        hi = self.high if math.isfinite(self.high) else 1.0
        return rng.uniform(lo, hi, self.shape).astype(self.dtype)


@dataclass(frozen=True)
class Discrete:
    """Integers ``0 .. n-1``."""

    n: int
    dtype: type = np.int32

    def contains(self, x) -> bool:
        return 0 <= int(x) < self.n

    def sample(self, rng: np.random.Generator):
        return self.dtype(rng.integers(self.n))


def reward_column(name: str) -> int:
    """Index of a reward-ingredient column by name (raises ValueError for an unknown one)."""
    return list(REWARD_COLUMNS).index(name)


class WdtVecEnv:
    """N simulated robots. ``decision=False``: actions are int32 [N] (0 F, 1 L, 2 R);
    ``decision=True``: float32 [N] headings (rad) relative to each robot's estimated heading."""

    def __init__(self, tasks, num_envs: int, config: SimConfig | None = None, seed: int = 0,
                 threads: int = 1, decision: bool = False):
        self.config = config if config is not None else SimConfig()
        self.decision = decision
        self.env = VecEnv(list(tasks), num_envs, self.config, seed, threads)
        self.num_envs = num_envs
        spaces = {
            "wireless": Box(-np.inf, np.inf, (WIRELESS_FEATURES,)),
            "mask": Box(0.0, 1.0, (5,)),
            "total_snr": Box(-np.inf, np.inf, ()),
            "pose": Box(-np.inf, np.inf, (3,)),
            "prev": Box(-np.inf, np.inf, (2,)),
        }
        if self.config.mapping:
            m = self.env.map_size
            spaces["map"] = Box(0.0, 1.0, (2, m, m))
        self.observation_space = spaces
        self.action_space = Box(-math.pi, math.pi, ()) if decision else Discrete(3)
        self._obs = {k: getattr(self.env, k) for k in spaces}  # views, made once

    def reset(self, seed: int | None = None):
        """Restarts every env (episode counters to 0). ``seed`` is fixed at construction; passing
        another one is an error rather than silently ignored."""
        if seed is not None:
            raise ValueError("WdtVecEnv: the seed is fixed at construction; build a new env")
        self.env.reset()
        return self._obs, {}

    def step(self, actions):
        """Returns (obs, reward_ingredients [N, K], terminated [N] bool, truncated [N] bool, info)."""
        if self.decision:
            self.env.step_heading(np.asarray(actions, dtype=np.float32))
        else:
            self.env.step(np.asarray(actions, dtype=np.int32))
        done = self.env.done.astype(bool)
        truncated = self.env.truncated.astype(bool)
        info = {
            "episode_steps": self.env.episode_steps,
            "episode_success": self.env.episode_success,
            "task_index": self.env.task_index,
        }
        return self._obs, self.env.reward, done & ~truncated, truncated, info
