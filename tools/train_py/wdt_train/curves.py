"""`python -m wdt_train curves LABEL=RUN.tasks.csv ... --out curves.png`: learning curves of
multitask runs, training success per stage against the decisions trained so far.

A multitask stage is `--stage-updates` PPO updates on episodes drawn across all tasks; its row in
<out>.tasks.csv holds the episodes it finished, their successes and its decisions. The curve is
successes / episodes per stage, plotted at the cumulative decisions after that stage, with a
moving mean over `window` stages (the per-stage rate swings by +-0.1 on 100-300 episodes).
"""
from __future__ import annotations

import csv
from pathlib import Path

import numpy as np


def read_curve(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """(cumulative decisions, success rate) per stage of one run's <out>.tasks.csv."""
    decisions, rates = [], []
    total = 0
    with open(path, newline="") as f:
        for line, r in enumerate(csv.DictReader(f), start=2):
            try:
                episodes, successes, d = int(r["episodes"]), int(r["successes"]), int(r["decisions"])
            except (KeyError, TypeError, ValueError) as e:
                raise ValueError(f"{path}:{line}: not a training task row ({e})") from None
            total += d
            decisions.append(total)
            rates.append(successes / episodes if episodes else 0.0)
    if not rates:
        raise ValueError(f"{path}: no stage rows")
    return np.asarray(decisions, np.int64), np.asarray(rates)


def moving_mean(x: np.ndarray, window: int) -> np.ndarray:
    """Mean of the last `window` values at each position (fewer at the start)."""
    c = np.cumsum(np.insert(np.asarray(x, np.float64), 0, 0.0))
    idx = np.arange(1, len(x) + 1)
    lo = np.maximum(0, idx - window)
    return (c[idx] - c[lo]) / (idx - lo)


def plot(runs: list[tuple[str, str | Path]], out: str | Path, window: int = 5) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    for label, path in runs:
        d, r = read_curve(path)
        ax.plot(d / 1e6, moving_mean(r, window), label=label)
    ax.set_xlabel("decisions trained (millions)")
    ax.set_ylabel(f"training success per stage (mean of {window})")
    ax.set_ylim(0, 1)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(out.name + ".tmp.png")
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    tmp.replace(out)
    return out


def parse_runs(specs: list[str]) -> list[tuple[str, str]]:
    runs = []
    for s in specs:
        label, sep, path = s.partition("=")
        if not sep or not label or not path:
            raise ValueError(f"{s}: expected LABEL=PATH.tasks.csv")
        runs.append((label, path))
    return runs
