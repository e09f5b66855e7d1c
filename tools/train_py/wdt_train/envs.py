"""The trainer's view of the C++ vector environment (wdt._native, src/python/sim.cpp): tasks
built from map files and their traced (cached) wireless fields, observations copied out as the
policy's groups, decision steps by relative heading. Everything physical lives in C++; this file
only wires it up."""
from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Sequence

import numpy as np

from wdt_train.contract import OBS_GROUPS
from wdt_train.curriculum import TaskRef


def native():
    """The native module, or ImportError with the way to get it."""
    try:
        from wdt import _native
    except ImportError as exc:  # pragma: no cover - depends on the build
        raise ImportError(
            f"wdt._native is not importable ({exc}): build the target wdt_python and put "
            "build/<preset>/python on PYTHONPATH") from exc
    return _native


@lru_cache(maxsize=None)
def _map_targets(map_file: str) -> tuple:
    """(id, x, y, category) of every target, in file order, as the C++ map reader parses them."""
    return tuple(native().load_map_spec(map_file)["targets"])


def read_target_ids(map_file: Path) -> list[int]:
    """Target ids of a map file in file order."""
    return [int(t[0]) for t in _map_targets(str(map_file))]


def read_target_categories(map_file: Path) -> dict[int, str]:
    """Target id -> category name as the map file states it ("los", "nlos1", "nlos2",
    "candidate")."""
    return {int(t[0]): str(t[3]) for t in _map_targets(str(map_file))}


@lru_cache(maxsize=None)
def load_plan(map_file: str):
    """A floor plan, loaded once per process (immutable, shared by every env of it)."""
    return native().load_floor_plan(map_file)


@lru_cache(maxsize=None)
def load_field(map_file: str, target_id: int, field_cache: str):
    """The wireless field of a map's target Tx, from the on-disk cache or traced into it."""
    n = native()
    plan = load_plan(map_file)
    return n.load_or_trace_field(plan, target_index(plan, target_id), field_cache)


def target_index(plan, target_id: int) -> int:
    """0-based index of a target id in the plan (plan.targets: (id, x, y, category) tuples)."""
    ids = [int(t[0]) for t in plan.targets]
    if target_id not in ids:
        raise ValueError(f"{plan.file}: targets: no target with id {target_id}")
    return ids.index(target_id)


def sim_config(horizon: int = 0):
    """The simulator's default SimConfig, with another horizon (primitives) when > 0."""
    cfg = native().SimConfig()
    if horizon > 0:
        cfg.horizon = int(horizon)
    return cfg


def make_task(ref: TaskRef, field_cache: str, snr_ascent_blur_m: float = 0.0):
    """The native Task of a reference. snr_ascent_blur_m > 0: the field's SNR ascent nu_t (the
    reward's C_SNR target) is recomputed at that blur (WirelessField.with_blurred_ascent)."""
    n = native()
    plan = load_plan(str(ref.map_file))
    field = load_field(str(ref.map_file), ref.target_id, field_cache)
    if snr_ascent_blur_m:
        field = field.with_blurred_ascent(float(snr_ascent_blur_m))
    return n.Task(plan, field, target_index(plan, ref.target_id))


class TaskEnv:
    """N envs over the given tasks (episodes draw their task as VecEnv does). obs() returns copies
    of the observation groups; step(headings) runs one decision step and returns copies of
    (reward ingredients [N, len(wdt.ING)], done [N] bool, success of the finished episode [N] bool)."""

    def __init__(self, tasks: Sequence[TaskRef], num_envs: int, seed: int, threads: int = 1,
                 field_cache: str = "build/field_cache", config=None, random_starts: float = 0.0,
                 snr_ascent_blur_m: float = 0.0):
        n = native()
        self.refs = list(tasks)
        self.num_envs = int(num_envs)
        Path(field_cache).mkdir(parents=True, exist_ok=True)
        cfg = config if config is not None else n.SimConfig()
        self.env = n.VecEnv([make_task(r, field_cache, snr_ascent_blur_m) for r in self.refs], self.num_envs, cfg,
                            int(seed) & 0xFFFFFFFFFFFFFFFF, int(threads))
        if random_starts:  # (a bad value is the native check's error)
            # Every episode after the constructor's first ones: restart them so that they draw too.
            self.env.set_random_starts(float(random_starts))
            self.env.reset()
        self._cats = [read_target_categories(r.map_file).get(r.target_id, "candidate") for r in self.refs]

    def category(self, k: int) -> str:
        """Category name of task k as its map file states it."""
        return self._cats[k]

    def obs(self, groups=None) -> dict[str, np.ndarray]:
        """Copies of the observation groups (default every group of wdt.OBS_GROUPS; a policy
        passes its own), [N, size] each (local_map flat, [N, 2 * 32 * 32])."""
        return {g: np.array(self.env.observation(g), np.float32, copy=True).reshape(self.num_envs, n)
                for g, n in OBS_GROUPS.items() if groups is None or g in groups}

    def reset_env(self, i: int, task: int, episode_seed: int) -> None:
        """Restarts env i on task k with this episode seed (e.g. wdt.world_seed: wdt_bench's episode)."""
        self.env.reset_env(int(i), int(task), int(episode_seed) & 0xFFFFFFFFFFFFFFFF)

    def true_pose(self, i: int):
        """(x, y, phi) of env i, world frame (privileged: for evaluation and tests only)."""
        return self.env.true_pose(int(i))

    def step(self, headings: np.ndarray):
        e = self.env
        e.step_heading(np.ascontiguousarray(headings, np.float32))
        return (np.array(e.reward, np.float32, copy=True),
                np.array(e.done, bool, copy=True),
                np.array(e.episode_success, bool, copy=True))

    def step_primitive(self, actions: np.ndarray):
        """One primitive action per env (0 F, 1 L, 2 R); returns copies of (reward ingredients, done)."""
        e = self.env
        e.step(np.ascontiguousarray(actions, np.int32))
        return np.array(e.reward, np.float32, copy=True), np.array(e.done, bool, copy=True)
