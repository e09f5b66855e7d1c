"""Rewards of NPRL, PIRL and the ablations, composed from the environment's reward-ingredient
columns (include/wdt/sim/world.hpp, RewardColumn). One row per decision step.

Base (every policy), the paper's distance cost c_t as a per-step reward (eq. (1)):
    r_base = w_dist * d_geo + w_success * success - w_time * primitives
where d_geo = geodesic(t) - geodesic(t+1) in m (> 0 when the robot got closer). The geodesic
distance (over free floor cells) is used instead of the Euclidean one so that walking around a
wall is not punished; the success bonus and the small per-primitive time penalty make reaching
the target quickly the optimum. NPRL is r_base alone. `distance="euclid"` (train --distance-cost)
uses the straight-line decrease instead (the dist_euclid column), the paper's first reading.

PIRL, eq. (2), costs entering with a negative sign:
    r = r_base - lambda_LS * C_LS - lambda_AoA * C_AoA - lambda_SNR * C_SNR
    C_LS  = max(0, l_{t+1} - l_t)                              (link-state monotonicity)
    C_AoA = |Omega_hat - Omega_rx_1,t|^2 * 1{l_t != 2}          (follow the strongest AoA)
    C_SNR = |Omega_hat - nu_t|^2 * 1{l_t == 2} * 1{nu_t exists} (climb the SNR in 2+-NLOS)

Reading of the paper for C_SNR: eq. (2) and the definition C_SNR = sum |Omega_hat - nu_t|^2 carry
no indicator, but section IV f) introduces it as "a navigation heuristic in 2+-NLOS scenarios",
says it "is less helpful in the LOS and 1-NLOS, where grad g is relatively insubstantial", and the
SNR ablation (section V d) "replace[s] C_SNR with the relative distance cost in 2+-NLOS" -- which
only makes sense if C_SNR acts in 2+-NLOS alone. So C_SNR uses the complement of C_AoA's mask,
(1 - aoa_mask) (outage counts as 2+-NLOS, as the env's masks do), times the ascent mask (no
stronger neighbour: no direction to follow). All link states are the twin's true ones: they shape
the reward only and never reach the observation.

Ablations:
  pirl_no_snr: C_SNR replaced by the distance cost in 2+-NLOS, i.e. the term
               + lambda_D2 * d_geo * (1 - aoa_mask) (lambda_D2 calibrated like the others);
  pirl_no_ls:  lambda_LS = 0.

The lambdas come from `python -m wdt_train calibrate` (models/reward_weights.json), see
calibrate.py: each physics term's mean |per-step value| over heading-uniform rollouts on the
training tasks equals the distance cost's, so the terms claim about equal shares in (2).
"""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Mapping

import numpy as np

from wdt_train.contract import ING

# Columns of include/wdt/sim/observation.hpp (RewardColumn), by name through the bindings.
DIST_EUCLID = ING["dist_euclid"]
DIST_GEODESIC, LINK_INCREASE, AOA_ERROR, AOA_MASK, ASCENT_ERROR, ASCENT_MASK, SUCCESS, PRIMITIVES = (
    ING[n] for n in ("dist_geodesic", "link_increase", "aoa_error", "aoa_mask", "ascent_error", "ascent_mask",
                     "success", "primitives"))
REWARD_COLUMNS = len(ING)

POLICIES = ("nprl", "pirl", "pirl_no_snr", "pirl_no_ls")
# The distance cost's metric (eq. (1): "the Euclidean distance (or any distance metric, e.g.,
# geodesic distance)"). Geodesic is the default; Euclidean is the paper's first reading, under
# which walking round a wall costs reward and the shaping terms have something to add.
DISTANCES = ("geodesic", "euclid")


@dataclass
class RewardWeights:
    """Weights of every reward term (per decision step). Units: w_dist per m, w_time per primitive,
    lambda_AoA / lambda_SNR per rad^2, lambda_LS per link-state step, lambda_D2 per m."""

    w_dist: float = 1.0
    w_success: float = 10.0
    w_time: float = 0.01
    lambda_ls: float = 1.0
    lambda_aoa: float = 0.3
    lambda_snr: float = 0.3
    lambda_d2: float = 1.0
    source: str = "defaults"  # where the lambdas came from (calibration file or defaults)
    calibration: dict = field(default_factory=dict)

    def to_json(self) -> dict:
        return asdict(self)

    @staticmethod
    def from_json(d: Mapping) -> "RewardWeights":
        known = {k: d[k] for k in RewardWeights.__dataclass_fields__ if k in d}
        return RewardWeights(**known)


def load_weights(path: str | Path | None) -> RewardWeights:
    """Reads models/reward_weights.json (written by calibrate); defaults when path is None."""
    if path is None:
        return RewardWeights()
    p = Path(path)
    try:
        d = json.loads(p.read_text())
    except FileNotFoundError:
        raise FileNotFoundError(f"{p}: reward weights not found; run `python -m wdt_train calibrate` first") from None
    w = RewardWeights.from_json(d)
    w.source = str(p)
    return w


def terms(ing: np.ndarray, distance: str = "geodesic") -> dict[str, np.ndarray]:
    """Unweighted per-step terms from ingredient rows [N, 11] (float): the distance decrease
    (m, geodesic or euclid), success, primitives, and the three costs (>= 0) with their masks
    applied."""
    if distance not in DISTANCES:
        raise ValueError(f"distance cost {distance!r}: expected one of {DISTANCES}")
    ing = np.asarray(ing, dtype=np.float64)
    if ing.ndim != 2 or ing.shape[1] < REWARD_COLUMNS:
        raise ValueError(f"reward ingredients: expected [N, {REWARD_COLUMNS}], got {ing.shape}")
    aoa_mask = ing[:, AOA_MASK]
    nlos2 = 1.0 - aoa_mask
    dist = ing[:, DIST_GEODESIC if distance == "geodesic" else DIST_EUCLID]
    return {
        "dist": dist,
        "success": ing[:, SUCCESS],
        "primitives": ing[:, PRIMITIVES],
        "c_ls": ing[:, LINK_INCREASE],
        # The env already zeroes the errors where their own masks are 0; multiplying again keeps
        # this right for hand-made rows too.
        "c_aoa": ing[:, AOA_ERROR] * aoa_mask,
        "c_snr": ing[:, ASCENT_ERROR] * ing[:, ASCENT_MASK] * nlos2,
        "dist_nlos2": dist * nlos2,
    }


def compose(ing: np.ndarray, policy: str, w: RewardWeights, distance: str = "geodesic") -> np.ndarray:
    """Per-step reward [N] of a policy (see the module docstring); distance: the distance cost's
    metric (DISTANCES)."""
    if policy not in POLICIES:
        raise ValueError(f"policy {policy!r}: expected one of {POLICIES}")
    t = terms(ing, distance)
    r = w.w_dist * t["dist"] + w.w_success * t["success"] - w.w_time * t["primitives"]
    if policy == "nprl":
        return r
    lam_ls = 0.0 if policy == "pirl_no_ls" else w.lambda_ls
    r = r - lam_ls * t["c_ls"] - w.lambda_aoa * t["c_aoa"]
    if policy == "pirl_no_snr":
        r = r + w.lambda_d2 * t["dist_nlos2"]
    else:
        r = r - w.lambda_snr * t["c_snr"]
    return r


def calibrate_lambdas(ing: np.ndarray, base: RewardWeights | None = None) -> RewardWeights:
    """Lambdas such that each physics term, on the steps where it is active (non-zero), has the
    same mean magnitude as the distance cost |w_dist * d_geo| over all steps.

    Why per active step: matching means over *all* steps gives a rare term (a link-state increase
    occurs in ~2% of random steps) a weight ~50x its per-event size; that one penalty (~12.7 per
    event, more than the success bonus) then dominates the return and PPO learned nothing on A1
    in 60 updates, while with per-event matching (lambda_LS ~0.25) it solved A1. Equal per-event
    magnitude is the reading of "so that no one dominates the rest in magnitude" (section IV g)
    that keeps every term on the distance cost's scale. A term that never occurs gets lambda 0.
    """
    base = base or RewardWeights()
    t = terms(ing)
    ref = float(np.mean(np.abs(base.w_dist * t["dist"])))
    stats = {"steps": int(len(ing)), "mean_abs_dist_cost": ref, "matching": "per active step"}
    lam = {}
    for name, key in (("lambda_ls", "c_ls"), ("lambda_aoa", "c_aoa"), ("lambda_snr", "c_snr"), ("lambda_d2", "dist_nlos2")):
        active = t[key] != 0
        m = float(np.mean(np.abs(t[key][active]))) if active.any() else 0.0
        stats[f"mean_abs_active_{key}"] = m
        stats[f"active_share_{key}"] = float(np.mean(active))
        lam[name] = ref / m if m > 0 else 0.0
    w = RewardWeights(**{**asdict(base), **lam})
    w.calibration = stats
    w.source = "calibrate"
    return w
