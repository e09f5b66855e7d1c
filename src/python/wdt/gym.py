"""Gymnasium environments over the C++ simulator.

``WdtVectorEnv`` is a ``gymnasium.vector.VectorEnv`` over ``wdt.VecEnv``: its observations are
dicts of numpy *views* over the C++ buffers (no copies; they change in place on the next
``step``/``reset``, copy what you keep). The C++ side resets a finished env inside the same step
(gymnasium's ``AutoresetMode.SAME_STEP``): where ``terminated | truncated`` is set, the observation
row is already the next episode's first, and ``info["final_obs"]`` holds the finished episode's
last one (the vector groups; not the map).

``WdtNavEnv`` is one robot on one task, registered as ``wdt/Nav-v0``::

    env = gymnasium.make("wdt/Nav-v0", map="P", target=7)

Spaces, groups and reward columns all come from the C++ contract (``wdt.OBS_GROUPS``,
``wdt.OBS_LAYOUT``, ``wdt.ING``). The reward is ``reward_fn(ingredients)``, ingredients being the
step's reward-ingredient rows ``[N, len(wdt.ING)]`` (also in ``info["ingredients"]``); the default
is the geodesic progress (m closer to the target along the floor) plus 1 on success, so that
the trainer's own rewards (NPRL, PIRL) can be composed from the same columns.
"""
from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any, Callable

import gymnasium
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv

from wdt import _native

__all__ = ["ACTION_MODES", "WdtNavEnv", "WdtVectorEnv", "default_reward", "observation_space", "action_space"]

#: "primitive": Discrete(3) (0 F, 1 L, 2 R); "heading": Box [-pi, pi] (rad, relative to the
#: estimated heading, a decision step); "bins": Discrete(heading_bins), bin k -> wdt.heading_of_bin.
ACTION_MODES = ("primitive", "heading", "bins")

RewardFn = Callable[[np.ndarray], np.ndarray]


def default_reward(ingredients: np.ndarray) -> np.ndarray:
    """Geodesic progress (m) + 1 on success, per row of [N, K] ingredients."""
    ing = _native.ING
    return (ingredients[:, ing["dist_geodesic"]] + ingredients[:, ing["success"]]).astype(np.float32)


def _group_box(group: str, size: int) -> spaces.Box:
    """Bounds per field of the contract: wrapped angles in [-pi, pi], the mask and the map 0/1, the
    last action -1..2, the rest open (SNR in dB, positions in m, the last heading as commanded)."""
    low = np.full(size, -np.inf, np.float32)
    high = np.full(size, np.inf, np.float32)
    for name, (g, sl) in _native.OBS_LAYOUT.items():
        if g != group:
            continue
        if name in ("aoa", "aod", "phi"):
            low[sl], high[sl] = -np.float32(math.pi), np.float32(math.pi)
        elif name in ("valid", "occupied", "free"):
            low[sl], high[sl] = 0.0, 1.0
        elif name == "last_action":
            low[sl], high[sl] = float(_native.NO_ACTION), 2.0
    return spaces.Box(low, high, (size,), np.float32)


def observation_space(map_size: int = 0) -> spaces.Dict:
    """One robot's observation: every group of wdt.OBS_GROUPS as [size], plus "map" [2, M, M]
    (channel 0 obstacle probability, channel 1 explored) when mapping is on (map_size > 0)."""
    d = {g: _group_box(g, n) for g, n in _native.OBS_GROUPS.items()}
    if map_size > 0:
        d["map"] = spaces.Box(0.0, 1.0, (2, map_size, map_size), np.float32)
    return spaces.Dict(d)


def action_space(mode: str, heading_bins: int = 24) -> spaces.Space:
    if mode == "primitive":
        return spaces.Discrete(3)
    if mode == "heading":
        return spaces.Box(-math.pi, math.pi, (1,), np.float32)
    if mode == "bins":
        return spaces.Discrete(int(heading_bins))
    raise ValueError(f"action {mode!r}: expected one of {', '.join(ACTION_MODES)}")


def _step(env, mode: str, heading_bins: int, actions: np.ndarray) -> None:
    """Sends a batch of actions of the given mode to a wdt.VecEnv."""
    n = env.num_envs
    if mode == "primitive":
        env.step(np.asarray(actions, np.int32).reshape(n))
    elif mode == "heading":
        env.step_heading(np.asarray(actions, np.float32).reshape(n))
    else:
        env.step_heading(_native.heading_of_bin(np.asarray(actions, np.int64).reshape(n), heading_bins))


def _info(env, ingredients: np.ndarray) -> dict[str, Any]:
    return {
        "ingredients": ingredients,
        "episode_steps": env.episode_steps,
        "episode_success": env.episode_success.astype(bool),
        "task_index": env.task_index,
    }


class WdtVectorEnv(VectorEnv):
    """N simulated robots over a list of ``wdt.Task`` (each episode draws its task as
    ``wdt.VecEnv`` does). ``reset(seed=s)`` restarts every env with C++ seed s; ``reset()`` draws
    a new one from ``np_random``."""

    metadata = {"autoreset_mode": AutoresetMode.SAME_STEP}

    def __init__(self, tasks, num_envs: int, config=None, seed: int = 0, threads: int = 1,
                 action: str = "primitive", heading_bins: int = 24, reward_fn: RewardFn | None = None):
        self.config = config if config is not None else _native.SimConfig()
        self.action_mode = action
        self.heading_bins = int(heading_bins)
        self.reward_fn = reward_fn or default_reward
        self.env = _native.VecEnv(list(tasks), int(num_envs), self.config, int(seed), int(threads))
        self.num_envs = int(num_envs)
        self.single_observation_space = observation_space(self.env.map_size)
        self.single_action_space = action_space(action, self.heading_bins)
        self.observation_space = gymnasium.vector.utils.batch_space(self.single_observation_space, self.num_envs)
        self.action_space = gymnasium.vector.utils.batch_space(self.single_action_space, self.num_envs)
        n = self.num_envs
        # Views, made once: [N, size] over the C++ rows (reshape of a view is a view).
        self._obs = {g: self.env.observation(g).reshape(n, size) for g, size in _native.OBS_GROUPS.items()}
        self._final = {g: self.env.final_observation(g).reshape(n, size) for g, size in _native.OBS_GROUPS.items()}
        if self.env.map_size > 0:
            self._obs["map"] = self.env.map

    def reset(self, *, seed: int | list[int] | None = None, options: dict | None = None):
        if isinstance(seed, (list, tuple)):
            raise ValueError("WdtVectorEnv.reset: one seed for all envs (the C++ side derives one per env)")
        if seed is not None:
            self._np_random, self._np_random_seed = gymnasium.utils.seeding.np_random(seed)
            self.env.reset(int(seed))
        else:
            self.env.reset(int(self.np_random.integers(0, 2**63)))
        return self._obs, {}

    def step(self, actions):
        _step(self.env, self.action_mode, self.heading_bins, actions)
        ing = self.env.reward
        done = self.env.done.astype(bool)
        truncated = self.env.truncated.astype(bool)
        info = _info(self.env, ing)
        if done.any():
            info["final_obs"] = {g: np.where(done[:, None], v, np.nan).astype(np.float32) for g, v in self._final.items()}
            info["_final_obs"] = done
        return self._obs, self.reward_fn(ing), done & ~truncated, truncated, info


def _map_file(map_name: str | os.PathLike, maps_dir: str | os.PathLike | None) -> Path:
    p = Path(map_name)
    if p.suffix == ".yaml":
        return p
    base = Path(maps_dir if maps_dir is not None else os.environ.get("WDT_MAPS_DIR", "maps"))
    f = base / f"{map_name}.yaml"
    if not f.is_file():
        raise FileNotFoundError(f"{f}: map file not found (map {str(map_name)!r}; set maps_dir or WDT_MAPS_DIR)")
    return f


class WdtNavEnv(gymnasium.Env):
    """One robot navigating to one target of one map (``wdt/Nav-v0``).

    map: a map name in maps_dir ("A".."U") or a .yaml path; target: the target id in the map
    file; field_cache: where traced wireless fields are kept (traced on first use with rays /
    max_depth); config: a wdt.SimConfig (horizon and noise); action: one of ACTION_MODES."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(self, map: str = "P", target: int = 1, maps_dir: str | None = None,
                 field_cache: str = ".cache/wdt/fields", config=None, action: str = "primitive",
                 heading_bins: int = 24, reward_fn: RewardFn | None = None, rays: int | None = None,
                 max_depth: int | None = None, threads: int = 1, render_mode: str | None = None):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode {render_mode!r}: expected None or 'rgb_array'")
        self.render_mode = render_mode
        file = _map_file(map, maps_dir)
        plan = _native.load_floor_plan(str(file))
        ids = [int(t[0]) for t in plan.targets]
        if int(target) not in ids:
            raise ValueError(f"{file}: targets: no target with id {target} (ids {ids})")
        index = ids.index(int(target))
        trace = {k: v for k, v in (("rays", rays), ("max_depth", max_depth)) if v is not None}
        Path(field_cache).mkdir(parents=True, exist_ok=True)
        field = _native.load_or_trace_field(plan, index, field_cache, threads=int(threads), **trace)
        self.plan, self.target_index = plan, index
        self.category = str(plan.targets[index][3])
        self._vec = WdtVectorEnv([_native.Task(plan, field, index)], 1, config, 0, threads, action,
                                 heading_bins, reward_fn)
        self.observation_space = self._vec.single_observation_space
        self.action_space = self._vec.single_action_space

    def _copy_obs(self, obs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        return {k: np.array(v[0], np.float32, copy=True) for k, v in obs.items()}

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        # The C++ episode seed comes from this env's np_random: same seed, same episode.
        obs, _ = self._vec.reset(seed=int(self.np_random.integers(0, 2**63)))
        return self._copy_obs(obs), {"category": self.category}

    def step(self, action):
        obs, reward, terminated, truncated, info = self._vec.step(np.asarray([action]))
        done = bool(terminated[0] or truncated[0])
        # The C++ side has already started the next episode: report the finished one's last view.
        out = {k: np.array(v[0], np.float32, copy=True) for k, v in info["final_obs"].items()} if done \
            else self._copy_obs({k: v for k, v in obs.items() if k != "map"})
        if "map" in obs:
            out["map"] = np.array(obs["map"][0], np.float32, copy=True)
        step_info = {"ingredients": np.array(info["ingredients"][0], np.float32, copy=True),
                     "category": self.category}
        if done:
            step_info["episode_steps"] = int(info["episode_steps"][0])
            step_info["episode_success"] = bool(info["episode_success"][0])
        return out, float(reward[0]), bool(terminated[0]), bool(truncated[0]), step_info

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        rgb, _ = self._vec.env.camera(0)
        return rgb


def register() -> None:
    """Registers ``wdt/Nav-v0`` (idempotent; ``import wdt`` does it when gymnasium is installed)."""
    if "wdt/Nav-v0" not in gymnasium.registry:
        gymnasium.register(id="wdt/Nav-v0", entry_point="wdt.gym:WdtNavEnv")


register()
