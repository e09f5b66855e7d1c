"""`python -m wdt_train interpret --model models/pirl.wdtm --map maps/P.yaml --target 7 --out docs/images/`:
the paper's Fig. 6 (section V c) for a trained policy.

At one LOS, one 1-NLOS and one 2+-NLOS cell of a target's wireless field (the deepest cell of each
link-state region, see pick_positions) the simulator's wireless measurement is drawn `samples`
times (wdt._native.observe_wireless: the C++ noise model of wdt/sim/sensors.hpp, SNR 1 dB, angles
2 deg on LOS paths / 4 deg on NLOS paths). Each draw goes through the policy as the first decision
of an episode (fresh hidden state, pose (0, 0, 0), prev (-1, 0)) with the robot facing `phi`
(world), or, by default (phi None), a heading drawn uniformly per draw: the trained policies'
choices depend strongly on the heading, so one fixed heading shows one slice of the behaviour. Outputs, into `out`:

- fig6{a,b,c}_<state>.png: histograms of the world-frame moving direction phi + heading(k), k
  sampled from the softmax and k = argmax, against the strongest path's noise-free AoA (world) and
  the field's SNR steepest-ascent direction nu_t at that cell.
- fig6{d,e,f}_<state>.png: mean |d log pi(k* | o) / d x_i| over the draws, k* = argmax, x_i the
  *normalised* input (what the network sees: angles / pi, SNR / 50 dB), for the 15 wireless
  features and the total SNR.
- fig6.json: per position the mean angular deviations and the most sensitive feature.

Why the normalised input: raw features mix rad and dB, so raw gradients compare units, not
sensitivities; d/dx_norm = (d/dx_raw) / scale.
"""
from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Mapping

import numpy as np
import torch

from wdt_train.contract import NO_ACTION, OBS_GROUPS, OBS_LAYOUT, field, with_bearings
from wdt_train.policy import HEADING_BINS, GruActorCritic, heading_of_bin, policy_groups

STATE_NAMES = ("LOS", "1-NLOS", "2+-NLOS")
STATE_KEYS = ("los", "nlos1", "nlos2")
#: Labels of the wireless group's features, in the group's order, then the total SNR.
_WIRELESS_LABELS = {"aoa": "AoA", "aod": "AoD", "snr": "SNR"}
FEATURES = [""] * OBS_GROUPS["wireless"]
for _name, (_group, _sl) in OBS_LAYOUT.items():
    if _group == "wireless":
        for _i, _j in enumerate(range(*_sl.indices(OBS_GROUPS["wireless"]))):
            FEATURES[_j] = f"{_WIRELESS_LABELS[_name]}{_i + 1}"
FEATURES.append("total SNR")
N_FEATURES = len(FEATURES)


def wrap(a):
    """Angle(s) wrapped to [-pi, pi)."""
    return np.mod(np.asarray(a, dtype=np.float64) + np.pi, 2.0 * np.pi) - np.pi


# ----------------------------------------------------------------------------------------------
# The policy.

def load_policy(path: str | Path) -> tuple[GruActorCritic, dict]:
    """A trained GruActorCritic (eval mode, CPU) from a `<X>.ckpt.pt` checkpoint or an exported
    `<X>.wdtm`, and the run's config."""
    path = Path(path)
    if path.suffix == ".wdtm":
        from wdt_train import wdtm

        f = wdtm.read(path)
        cfg = dict(f.metadata.get("config", {}))
        state = {}
        for name, arr in f.tensors.items():
            if name.startswith("norm."):
                _, g, kind = name.split(".")
                state[f"{kind}_{g}"] = torch.as_tensor(arr)
            else:
                state[name] = torch.as_tensor(arr)
    else:
        ck = torch.load(path, map_location="cpu", weights_only=False)
        cfg, state = dict(ck.get("config", {})), ck["net"]
    # The weights tell whether the model reads the map (its CNN); pre-map models have none.
    use_map = any(k.startswith("convs.") for k in state)
    bearings = "offset_bearings" in state
    net = GruActorCritic(mlp=cfg.get("mlp", [64]), hidden=cfg.get("hidden", 64),
                         activation=cfg.get("activation", "tanh"), groups=policy_groups(use_map, bearings),
                         map_features=int(cfg.get("map_features", 0)))
    net.load_state_dict(state)
    net.eval()
    return net, cfg


def first_decision_obs(features: np.ndarray, mask: np.ndarray, total: np.ndarray) -> dict[str, torch.Tensor]:
    """Observation groups [B, n] of an episode's first decision: the given wireless draws, pose
    (0, 0, 0) relative to the start, prev (-1 no primitive yet, heading 0), and for a map-aware
    policy an empty local_map (nothing known: the probe isolates the wireless input)."""
    b = features.shape[0]
    obs = {g: np.zeros((b, n), np.float32) for g, n in OBS_GROUPS.items()}
    obs["wireless"][:] = np.asarray(features, np.float32).reshape(b, OBS_GROUPS["wireless"])
    obs["mask"][:] = np.asarray(mask, np.float32).reshape(b, OBS_GROUPS["mask"])
    obs["total_snr"][:] = np.asarray(total, np.float32).reshape(b, OBS_GROUPS["total_snr"])
    field(obs, "last_action")[:] = NO_ACTION
    return {g: torch.as_tensor(a) for g, a in with_bearings(obs).items()}


def input_gradients(net: torch.nn.Module, obs: Mapping[str, torch.Tensor], actions: torch.Tensor,
                    scales: np.ndarray | None = None) -> np.ndarray:
    """Per-sample |d log pi(a_b | o_b) / d x| for x = the 15 wireless features and the total SNR,
    [B, 16], with a zero hidden state. `net(obs, h)` returns (logits [B, K], ...) and must treat
    samples independently (so one backward of the summed log-probabilities gives every sample's
    gradient). With `scales` (16 per-feature input scales) the raw gradient is divided by them:
    the gradient with respect to the normalised input x * scale."""
    obs = {k: v.detach().clone() for k, v in obs.items()}
    obs["wireless"].requires_grad_(True)
    obs["total_snr"].requires_grad_(True)
    if "bearings" in obs:  # the angles reach the policy through their unit vectors too
        obs = with_bearings(obs)
    b = obs["wireless"].shape[0]
    hidden = getattr(net, "hidden_size", 1)
    logits = net(obs, torch.zeros(b, hidden))[0]
    logp = torch.log_softmax(logits, dim=-1).gather(1, actions.long().reshape(b, 1)).sum()
    gw, gt = torch.autograd.grad(logp, [obs["wireless"], obs["total_snr"]], allow_unused=True)
    # An input the model never reads has no gradient: zero.
    gw = torch.zeros_like(obs["wireless"]) if gw is None else gw
    gt = torch.zeros_like(obs["total_snr"]) if gt is None else gt
    g = torch.cat([gw, gt], dim=1).abs().numpy().astype(np.float64)
    if scales is not None:
        g = g / np.asarray(scales, np.float64).reshape(1, N_FEATURES)
    return g


def _input_scales(net: GruActorCritic) -> np.ndarray:
    return np.concatenate([net.scale_wireless.numpy(), net.scale_total_snr.numpy()]).astype(np.float64)


# ----------------------------------------------------------------------------------------------
# Positions.

def _erode_depth(region: np.ndarray, max_depth: int = 20) -> np.ndarray:
    """Chebyshev depth of every cell inside a boolean region: 1 + the number of 3x3 erosions it
    survives (0 outside); the grid border counts as outside."""
    depth = np.zeros(region.shape, np.int32)
    cur = region.copy()
    for d in range(1, max_depth + 1):
        depth[cur] = d
        p = np.pad(cur, 1, constant_values=False)
        nxt = np.ones_like(cur)
        for dy in (0, 1, 2):
            for dx in (0, 1, 2):
                nxt &= p[dy:dy + cur.shape[0], dx:dx + cur.shape[1]]
        if not nxt.any():
            break
        cur = nxt
    return depth


def pick_positions(link: np.ndarray, ascent: np.ndarray,
                   exclude: np.ndarray | None = None) -> dict[int, tuple[int, int, int]]:
    """Link state -> (ix, iy, depth): the cell of that state farthest (Chebyshev, in cells) from any
    cell of another state, outage or untraced cell; ties go to the cell nearest the region's
    centroid, then the lowest row-major index (deterministic). A 2+-NLOS cell must also have a
    defined nu_t. Cells where `exclude` (bool [H, W]) is set count as outside every region. States
    absent from the field are missing from the result."""
    out = {}
    h, w = link.shape
    for s in (0, 1, 2):
        region = link == s
        if s == 2:
            region &= np.isfinite(ascent)
        if exclude is not None:
            region &= ~exclude
        if not region.any():
            continue
        depth = _erode_depth(region)
        best = depth.max()
        ys, xs = np.nonzero(depth == best)
        cy, cx = np.nonzero(region)
        my, mx = cy.mean(), cx.mean()
        d2 = (ys - my) ** 2 + (xs - mx) ** 2
        order = np.lexsort((ys * w + xs, d2))
        i = order[0]
        out[s] = (int(xs[i]), int(ys[i]), int(best))
    return out


# ----------------------------------------------------------------------------------------------
# The experiment.

def _plot_hist(path: Path, title: str, phi: float, sampled: np.ndarray, argmax: np.ndarray,
               aoa: float, nu: float | None, bins: int) -> None:
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5.0, 3.2))
    step = 360.0 / bins
    # Bin edges centred on the heading bins (world = phi + 2 pi k / K).
    start = math.degrees(wrap(phi)) - step / 2
    edges = start + step * np.arange(-bins, bins + 1)
    edges = edges[(edges >= -180 - step) & (edges <= 180 + step)]
    dsam = np.degrees(wrap(sampled))
    darg = np.degrees(wrap(argmax))
    ax.hist(dsam, bins=edges, color="#1f77b4", alpha=0.75, label="sampled")
    ax.hist(darg, bins=edges, histtype="step", color="black", lw=1.2, label="argmax")
    ax.axvline(math.degrees(wrap(aoa)), color="#d62728", lw=2, label="AoA path 1")
    if nu is not None and np.isfinite(nu):
        ax.axvline(math.degrees(wrap(nu)), color="#2ca02c", lw=2, ls="--", label=r"$\nu_t$ (SNR ascent)")
    ax.set_xlim(-180, 180)
    ax.set_xticks(np.arange(-180, 181, 60))
    ax.set_xlabel("moving direction, world (deg)")
    ax.set_ylabel("count")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def _plot_grad(path: Path, title: str, g: np.ndarray) -> None:
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5.0, 3.0))
    palette = {"AoA": "#d62728", "AoD": "#9467bd", "SNR": "#2ca02c", "total SNR": "#8c564b"}
    colours = [palette[f.rstrip("0123456789")] for f in FEATURES]
    ax.bar(np.arange(N_FEATURES), g, color=colours)
    ax.set_xticks(np.arange(N_FEATURES), FEATURES, rotation=70, fontsize=7)
    ax.set_ylabel(r"mean $|\partial \log\pi / \partial x|$", fontsize=8)
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def run(model: str | Path, map_file: str | Path, target_id: int, out: str | Path,
        field_cache: str = ".cache/wdt/fields", samples: int = 1000, phi: float | None = None,
        seed: int = 1, tracer_rays: int | None = None, min_tx_distance: float = 3.0) -> dict:
    """The whole experiment (module docstring); returns the summary written to <out>/fig6.json."""
    import matplotlib

    matplotlib.use("Agg")
    from wdt_train.envs import native, target_index

    n = native()
    torch.manual_seed(0)
    net, cfg = load_policy(model)
    plan = n.load_floor_plan(str(map_file))
    ti = target_index(plan, int(target_id))
    Path(field_cache).mkdir(parents=True, exist_ok=True)
    kw = {} if tracer_rays is None else {"rays": int(tracer_rays)}
    field = n.load_or_trace_field(plan, ti, str(field_cache), **kw)
    link = np.asarray(field.link_state())
    ascent = np.asarray(field.snr_ascent())
    ox, oy, cell, _, _ = field.grid
    # Cells near the Tx are excluded: there an episode is all but over (success radius 0.5 m), and
    # the LOS region's deepest cell would otherwise sit next to the Tx.
    h, w = link.shape
    cx = ox + (np.arange(w) + 0.5) * cell
    cy = oy + (np.arange(h) + 0.5) * cell
    tx = field.tx
    near = np.hypot(cx[None, :] - tx[0], cy[:, None] - tx[1]) < float(min_tx_distance)
    picks = pick_positions(link, ascent, exclude=near)
    missing = [STATE_NAMES[s] for s in (0, 1, 2) if s not in picks]
    if missing:
        raise ValueError(f"{map_file}: target {target_id}: the field has no {', '.join(missing)} cell; pick another --target")

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    scales = _input_scales(net)
    gen = torch.Generator().manual_seed(int(seed))
    summary = {"model": str(model), "policy": cfg.get("policy"), "map": str(map_file), "target": int(target_id),
               "samples": int(samples), "phi_deg": None if phi is None else math.degrees(phi), "seed": int(seed),
               "min_tx_distance_m": float(min_tx_distance), "tx_xy_m": [float(field.tx[0]), float(field.tx[1])],
               "gradient": "mean |d log pi(argmax | o) / d x_norm|, x_norm = raw * scale (angles / pi, SNR / 50 dB)",
               "features": FEATURES, "positions": []}
    for s, (ix, iy, depth) in sorted(picks.items()):
        x, y = ox + (ix + 0.5) * cell, oy + (iy + 0.5) * cell
        ch = field.channel(ix, iy)
        aoa = float(ch["paths"][0]["aoa"])
        nu = float(ascent[iy, ix])
        nu_opt = nu if np.isfinite(nu) else None
        base_seed = (int(seed) * 1000003 + s) & 0xFFFFFFFFFFFFFFFF
        if phi is None:
            # A heading per draw, uniform: the robot may reach the cell facing any way.
            phis = np.random.default_rng(base_seed).uniform(-np.pi, np.pi, int(samples))
            draws = [n.observe_wireless(field, x, y, float(p), n.WirelessNoise(), base_seed + 1 + i, 1)
                     for i, p in enumerate(phis)]
            feats, mask, total = (np.concatenate([d[j] for d in draws]) for j in range(3))
        else:
            phis = np.full(int(samples), float(phi))
            feats, mask, total = n.observe_wireless(field, x, y, float(phi), n.WirelessNoise(), base_seed, int(samples))
        obs = first_decision_obs(feats, mask, total)
        with torch.no_grad():
            logits = net(obs, net.initial_state(int(samples)))[0]
        probs = torch.softmax(logits, dim=-1)
        k_s = torch.multinomial(probs, 1, generator=gen).squeeze(1)
        k_a = logits.argmax(dim=-1)
        d_s = wrap(phis + heading_of_bin(k_s.numpy()).astype(np.float64))
        d_a = wrap(phis + heading_of_bin(k_a.numpy()).astype(np.float64))
        grads = input_gradients(net, obs, k_a, scales).mean(axis=0)
        letter_h, letter_g = "abc"[s], "def"[s]
        title = (f"{cfg.get('policy', '?')} {Path(map_file).stem}{target_id} {STATE_NAMES[s]} cell ({ix}, {iy}) "
                 f"= ({x:.2f}, {y:.2f}) m, {samples} draws, "
                 + ("heading uniform" if phi is None else f"heading {math.degrees(phi):.0f} deg"))
        _plot_hist(out / f"fig6{letter_h}_{STATE_KEYS[s]}.png", title, 0.0 if phi is None else phi, d_s, d_a, aoa,
                   nu_opt, HEADING_BINS)
        _plot_grad(out / f"fig6{letter_g}_{STATE_KEYS[s]}_grad.png", f"{cfg.get('policy', '?')} {STATE_NAMES[s]}: input sensitivity", grads)

        def dev(d, ref):
            return None if ref is None else float(np.degrees(np.abs(wrap(d - ref))).mean())

        top = int(np.argmax(grads))
        summary["positions"].append({
            "link_state": STATE_NAMES[s], "cell": [ix, iy], "xy_m": [x, y], "region_depth_cells": depth,
            "tx_distance_m": float(math.hypot(x - field.tx[0], y - field.tx[1])),
            "n_paths": len(ch["paths"]), "total_snr_db": float(ch["total_snr_db"]),
            "aoa1_world_deg": math.degrees(aoa), "nu_t_world_deg": None if nu_opt is None else math.degrees(nu),
            "mean_dev_from_aoa_deg": {"sampled": dev(d_s, aoa), "argmax": dev(d_a, aoa)},
            "mean_dev_from_nu_deg": {"sampled": dev(d_s, nu_opt), "argmax": dev(d_a, nu_opt)},
            "argmax_world_circular_mean_deg": float(np.degrees(np.arctan2(np.sin(d_a).mean(), np.cos(d_a).mean()))),
            "argmax_world_resultant_length": float(np.hypot(np.sin(d_a).mean(), np.cos(d_a).mean())),
            "uniform_expected_dev_deg": 90.0,
            "most_sensitive_feature": FEATURES[top],
            "gradient": {f: float(v) for f, v in zip(FEATURES, grads)},
        })
    (out / "fig6.json").write_text(json.dumps(summary, indent=2) + "\n")
    return summary


def format_summary(summary: dict) -> str:
    """One line per position: deviations (sampled / argmax) and the most sensitive feature."""
    lines = [f"{summary['policy']} on {Path(summary['map']).stem}{summary['target']}, {summary['samples']} draws:"]
    for p in summary["positions"]:
        a, v = p["mean_dev_from_aoa_deg"], p["mean_dev_from_nu_deg"]
        nu = "n/a" if v["sampled"] is None else f"{v['sampled']:.1f} / {v['argmax']:.1f}"
        lines.append(f"  {p['link_state']:8s} cell {tuple(p['cell'])}: dev from AoA1 {a['sampled']:.1f} / {a['argmax']:.1f} deg, "
                     f"from nu_t {nu} deg (sampled / argmax); most sensitive: {p['most_sensitive_feature']}")
    return "\n".join(lines)


def fig4_totals(pirl_csv: str | Path, nprl_csv: str | Path, out_json: str | Path) -> dict:
    """Training episodes per category (LOS 1-3, 1-NLOS 4-6, 2+-NLOS 7-10) over the tasks both logs
    trained, PIRL vs NPRL (the totals of fig4.plot), written to out_json."""
    from wdt_train import fig4

    a, b = fig4.read_task_log(pirl_csv), fig4.read_task_log(nprl_csv)
    common = sorted(set(a) & set(b))
    ta, tb = fig4.totals(a, set(common)), fig4.totals(b, set(common))
    res = {"tasks": len(common), "categories": list(STATE_NAMES),
           "pirl": {"log": str(pirl_csv), "episodes": [int(v) for v in ta], "total": int(ta.sum()),
                    "solved": sum(int(a[t]["solved"]) for t in common)},
           "nprl": {"log": str(nprl_csv), "episodes": [int(v) for v in tb], "total": int(tb.sum()),
                    "solved": sum(int(b[t]["solved"]) for t in common)}}
    for m in ("A", "I"):  # the maps of the paper's per-task panels
        res[f"map_{m}"] = {"pirl": [a.get(f"{m}{i}", {}).get("episodes") for i in range(1, 11)],
                           "nprl": [b.get(f"{m}{i}", {}).get("episodes") for i in range(1, 11)]}
    Path(out_json).parent.mkdir(parents=True, exist_ok=True)
    Path(out_json).write_text(json.dumps(res, indent=2) + "\n")
    return res
