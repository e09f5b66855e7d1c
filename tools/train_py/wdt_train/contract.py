"""The contract between the C++ simulator and the trainer, read from its one definition
(include/wdt/sim/observation.hpp) through the bindings: observation groups and their fields, the
reward-ingredient columns and the decision-heading mapping. Nothing here restates an offset:
every index the trainer uses comes from these names."""
from __future__ import annotations

import numpy as np

try:
    from wdt import _native
except ImportError as exc:  # pragma: no cover - depends on the build
    raise ImportError(
        f"wdt._native is not importable ({exc}): build the target wdt_python and put "
        "build/<preset>/python on PYTHONPATH") from exc

#: Observation groups in the policy's input order: name -> features per env.
OBS_GROUPS: dict[str, int] = dict(_native.OBS_GROUPS)
#: Shape of each group's features: (n,) for a vector, (C, H, W) for a map (local_map).
OBS_SHAPES: dict[str, tuple[int, ...]] = {g: tuple(s) for g, s in dict(_native.OBS_SHAPES).items()}
#: The map group (the robot's own map, egocentric; include/wdt/sim/local_map.hpp).
LOCAL_MAP = "local_map"
#: Groups every learned policy reads (the rest, local_map, is optional: pre-map models lack it).
REQUIRED_GROUPS: tuple[str, ...] = tuple(OBS_GROUPS)[: int(_native.REQUIRED_OBS_GROUPS)]
#: Named fields: name -> (group, slice into the group's features).
OBS_LAYOUT: dict[str, tuple[str, slice]] = dict(_native.OBS_LAYOUT)
#: Reward-ingredient columns: name -> column of the [N, K] array.
ING: dict[str, int] = dict(_native.ING)
REWARD_COLUMNS: tuple[str, ...] = tuple(_native.REWARD_COLUMNS)
#: prev's last-action value before the episode's first action.
NO_ACTION: int = int(_native.NO_ACTION)


def field(obs, name: str):
    """The features of field `name` in a dict of groups (numpy arrays or tensors, [..., size])."""
    group, sl = OBS_LAYOUT[name]
    return obs[group][..., sl]


def with_bearings(obs: dict) -> dict:
    """`obs` with its bearings group recomputed from the angles of the other groups, as the C++
    write_observation does (for observations made up in Python, e.g. the probes of interpret.py;
    torch tensors keep their gradient through it). Numpy arrays or torch tensors, [..., size]."""
    w = obs["wireless"]
    if hasattr(w, "new_zeros"):
        import torch as xp
        cat = xp.cat
    else:
        xp, cat = np, np.concatenate
    v = field(obs, "valid") > 0
    valid = v.to(w.dtype) if hasattr(v, "to") else v.astype(w.dtype)  # keep the features' float type
    aoa, aod, phi, last = (field(obs, n) for n in ("aoa", "aod", "phi", "last_heading"))
    parts = {"aoa_cos": xp.cos(aoa) * valid, "aoa_sin": xp.sin(aoa) * valid, "aod_cos": xp.cos(aod) * valid,
             "aod_sin": xp.sin(aod) * valid, "phi_unit": cat([xp.cos(phi), xp.sin(phi)], -1),
             "last_heading_unit": cat([xp.cos(last), xp.sin(last)], -1)}
    out = cat([parts[n] for n in sorted(parts, key=lambda n: OBS_LAYOUT[n][1].start)], -1)
    assert out.shape[-1] == OBS_GROUPS["bearings"]
    return {**obs, "bearings": out}


def group_indices(group: str) -> dict[str, slice]:
    """The fields of one group: name -> slice."""
    return {n: sl for n, (g, sl) in OBS_LAYOUT.items() if g == group}


def heading_of_bin(k, bins: int) -> np.ndarray:
    """Relative heading (rad, float32, in (-pi, pi]) of decision bin k of `bins`: the C++
    mapping the learned navigator uses (heading_of_bin in observation.hpp)."""
    return _native.heading_of_bin(np.asarray(k, dtype=np.int64), int(bins))
