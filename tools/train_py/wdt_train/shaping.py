"""`python -m wdt_train.shaping`: how far the directions PIRL's shaping rewards agree with the
shortest path, per true link state (docs/results.md, "The paper's claims, tested").

    python -m wdt_train.shaping --tasks A..O              # the training tasks
    python -m wdt_train.shaping --tasks P..U --smooth-m 1,2

At every traced floor cell (every `--stride`-th row and column) at least `--min-distance` m from
the target along the floor, the reference is the direction of steepest descent of the reward's
geodesic distance (the 8-neighbour with the largest drop per metre): the way the shortest path
leaves the cell, which the distance cost of NPRL and PIRL rewards. Against it, the cosine of the
angle to:
- `aoa`: the strongest path's AoA (C_AoA's target, active outside 2+-NLOS);
- `snr_ascent`: the field's SNR ascent nu_t (C_SNR's target, active in 2+-NLOS), the 8-neighbour
  with the largest rise of total SNR (docs/physics.md "The wireless field");
- `snr_ascent_S m` (with `--smooth-m S`): the central-difference gradient of the total SNR after a
  Gaussian blur of standard deviation S m over the non-outage cells, a coarser finite difference;
- `straight_line`: the straight line to the target (a Euclidean distance cost's direction).

A direction that follows the shortest path has mean cosine 1 and mean angle 0; one drawn at
random has 0 and 90 deg. Last, per target category, C_LS summed along the shortest path from the
map's start (the sum of its link-state increases): the paper's principle behind C_LS is that it
is 0 there. Link states are the twin's true ones; outage cells are left out.
"""
from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

import numpy as np

# 8-neighbour offsets (dx, dy): columns ix, rows iy of the floor grid.
_NEIGHBOURS = [(dx, dy) for dy in (-1, 0, 1) for dx in (-1, 0, 1) if (dx, dy) != (0, 0)]
LINK_STATES = ("LOS", "1-NLOS", "2+-NLOS")


def descent_direction(geodesic: np.ndarray) -> np.ndarray:
    """World azimuth (rad) of the steepest descent of a geodesic grid [H, W] (rows iy = +y, columns
    ix = +x): the 8-neighbour with the largest drop per metre of centre distance. NaN where the
    cell is unreachable or no neighbour is lower (the target's cell)."""
    g = np.asarray(geodesic, np.float64)
    h, w = g.shape
    pad = np.pad(g, 1, constant_values=np.inf)
    best = np.zeros((h, w))
    out = np.full((h, w), np.nan)
    for dx, dy in _NEIGHBOURS:
        nbr = pad[1 + dy:1 + dy + h, 1 + dx:1 + dx + w]
        with np.errstate(invalid="ignore"):
            drop = (g - nbr) / math.hypot(dx, dy)
        better = np.isfinite(drop) & (drop > best)
        best = np.where(better, drop, best)
        out = np.where(better, math.atan2(dy, dx), out)
    return np.where(np.isfinite(g), out, np.nan)


def blurred_ascent(snr_db: np.ndarray, valid: np.ndarray, sigma_cells: float) -> np.ndarray:
    """World azimuth (rad) of the central-difference gradient of the SNR [H, W] after a normalised
    Gaussian blur (std sigma_cells) over the valid cells; NaN where the cell or a 4-neighbour is
    invalid or the gradient is zero. The same as the C++ WirelessField.with_blurred_ascent
    (tests/test_shaping.py checks the two against each other)."""
    r = max(1, int(math.ceil(3 * sigma_cells)))
    k = np.exp(-0.5 * (np.arange(-r, r + 1) / sigma_cells) ** 2)

    def conv1(v):  # "same" alignment even where the kernel is longer than the row
        return np.convolve(v, k, "full")[r:r + len(v)]

    def conv(z):
        return np.apply_along_axis(conv1, 1, np.apply_along_axis(conv1, 0, z))

    m = valid.astype(np.float64)
    with np.errstate(invalid="ignore", divide="ignore"):
        s = np.where(valid, conv(np.where(valid, snr_db, 0.0)) / conv(m), np.nan)
    gx = np.full_like(s, np.nan)
    gy = np.full_like(s, np.nan)
    gx[:, 1:-1] = s[:, 2:] - s[:, :-2]
    gy[1:-1, :] = s[2:, :] - s[:-2, :]
    ok = valid & np.isfinite(gx) & np.isfinite(gy) & ((gx != 0) | (gy != 0))
    return np.where(ok, np.arctan2(gy, gx), np.nan)


def field_arrays(field) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(total SNR dB, AoA of path 1 rad, valid) [H, W] of a field; valid: traced and not in outage
    (SNR 0 and AoA NaN elsewhere)."""
    ls = field.link_state()
    snr = np.zeros(ls.shape)
    aoa = np.full(ls.shape, np.nan)
    valid = (ls >= 0) & (ls <= 2)
    for iy, ix in zip(*np.nonzero(valid)):
        ch = field.channel(int(ix), int(iy))
        snr[iy, ix] = ch["total_snr_db"]
        if ch["paths"]:
            aoa[iy, ix] = ch["paths"][0]["aoa"]
    return snr, aoa, valid


def task_alignment(plan, field, target_index: int, stride: int = 2, min_distance: float = 1.0,
                   smooth_m: tuple[float, ...] = (), geo: np.ndarray | None = None) -> dict[tuple[str, str], np.ndarray]:
    """Cosines against the geodesic descent, keyed (direction, link state), for one task (geo: the
    task's plan.geodesic, when the caller already has it)."""
    geo = plan.geodesic(target_index) if geo is None else geo
    ref = descent_direction(geo)
    ls = field.link_state()
    ox, oy, cell, _, _ = field.grid
    _, tx, ty, _ = plan.targets[target_index]
    h, w = ls.shape
    snr, aoa, valid = field_arrays(field)
    ys, xs = np.mgrid[0:h, 0:w]
    directions = {
        "aoa": aoa,
        "snr_ascent": field.snr_ascent(),
        "straight_line": np.arctan2(ty - (oy + (ys + 0.5) * cell), tx - (ox + (xs + 0.5) * cell)),
    }
    for s in smooth_m:
        directions[f"snr_ascent_{s:g}m"] = blurred_ascent(snr, valid, s / cell)
    keep = valid & np.isfinite(ref) & (geo >= min_distance)
    keep &= (ys % stride == 0) & (xs % stride == 0)
    out = {}
    for name, d in directions.items():
        for state, label in enumerate(LINK_STATES):
            sel = keep & (ls == state) & np.isfinite(d)
            out[(name, label)] = np.cos(d[sel] - ref[sel])
    return out


def shortest_path_link_states(plan, field, target_index: int, geo: np.ndarray | None = None) -> list[int]:
    """True link states (outage counted as 2+-NLOS, as the reward's masks do) of the cells on the
    shortest path from the plan's start to the target, following the geodesic descent cell by
    cell; empty if the start cannot reach the target (geo as in task_alignment)."""
    geo = plan.geodesic(target_index) if geo is None else geo
    ref = descent_direction(geo)
    ls = np.minimum(field.link_state(), 2)
    ox, oy, cell, w, h = field.grid
    sx, sy, _ = plan.start
    ix, iy = int((sx - ox) / cell), int((sy - oy) / cell)
    if not (0 <= ix < w and 0 <= iy < h) or not np.isfinite(geo[iy, ix]):
        return []
    states = [int(ls[iy, ix])]
    while geo[iy, ix] > 0:
        a = ref[iy, ix]
        ix, iy = ix + int(round(math.cos(a))), iy + int(round(math.sin(a)))
        states.append(int(ls[iy, ix]))
    return states


def link_rises(states: list[int]) -> int:
    """C_LS summed along a path: the total of its link-state increases."""
    return sum(max(0, b - a) for a, b in zip(states, states[1:]))


def summarize(per_task: list[dict]) -> list[tuple[str, str, int, float, float]]:
    """(direction, link state, cells, mean cosine, mean angle in deg) rows, over every task.

    Mean cosine and mean angle, not a share within some angle: the 8-neighbour directions sit on
    45 deg steps, which would count a share within 45 deg of a quantised direction high."""
    rows = []
    keys = sorted({k for t in per_task for k in t}, key=lambda k: (k[0], LINK_STATES.index(k[1])))
    for k in keys:
        v = np.concatenate([t[k] for t in per_task if k in t])
        if len(v):
            rows.append((k[0], k[1], len(v), float(v.mean()), float(np.degrees(np.arccos(np.clip(v, -1, 1))).mean())))
    return rows


def main(argv: list[str] | None = None) -> int:
    from wdt_train import envs
    from wdt_train.curriculum import parse_tasks

    ap = argparse.ArgumentParser(prog="python -m wdt_train.shaping", description=__doc__.split("\n")[0])
    ap.add_argument("--tasks", required=True, help="task spec, e.g. A..O (every target) or P7,P8")
    ap.add_argument("--maps-dir", default="maps")
    ap.add_argument("--field-cache", default=".cache/wdt/fields")
    ap.add_argument("--stride", type=int, default=2, help="every stride-th row and column of cells")
    ap.add_argument("--min-distance", type=float, default=1.0, help="m of geodesic distance to the target")
    ap.add_argument("--smooth-m", default="", help="comma-separated blur scales (m) of the SNR gradient")
    a = ap.parse_args(argv)
    if a.stride < 1:
        ap.error("--stride must be >= 1")
    smooth = tuple(float(s) for s in a.smooth_m.split(",") if s.strip())
    if any(not s > 0 for s in smooth):
        ap.error("--smooth-m: every scale must be > 0")
    refs = parse_tasks(a.tasks, Path(a.maps_dir))
    per_task = []
    rises = {}  # category -> C_LS along the shortest path from the start, per task
    t0 = time.monotonic()
    for k, ref in enumerate(refs, 1):
        plan = envs.load_plan(str(ref.map_file))
        field = envs.load_field(str(ref.map_file), ref.target_id, a.field_cache)
        ti = envs.target_index(plan, ref.target_id)
        geo = plan.geodesic(ti)  # one Dijkstra per task for both measures
        per_task.append(task_alignment(plan, field, ti, a.stride, a.min_distance, smooth, geo))
        path = shortest_path_link_states(plan, field, ti, geo)
        if path:
            rises.setdefault(plan.targets[ti][3], []).append(link_rises(path))
        dt = time.monotonic() - t0
        print(f"\r[shaping] {k}/{len(refs)} tasks, {k / dt:.2f} tasks/s, ETA {(len(refs) - k) * dt / k:.0f} s",
              end="", flush=True)
    print()
    print(f"{len(refs)} tasks; against the shortest path's direction (random: mean cos 0, mean angle 90 deg)")
    print(f"{'direction':18s} {'link state':10s} {'cells':>7s} {'mean cos':>9s} {'angle deg':>9s}")
    for name, state, n, mean, angle in summarize(per_task):
        print(f"{name:18s} {state:10s} {n:7d} {mean:+9.2f} {angle:9.0f}")
    print("C_LS along the shortest path from the start (the paper: the link state never rises on it):")
    for cat, r in sorted(rises.items()):
        print(f"  {cat:10s} {len(r):4d} tasks: never rises on {sum(x == 0 for x in r)}, mean C_LS {np.mean(r):.2f}, "
              f"max {max(r)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
