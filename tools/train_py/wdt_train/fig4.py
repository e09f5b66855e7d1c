"""`python -m wdt_train fig4 --pirl models/pirl.tasks.csv --nprl models/nprl.tasks.csv`: the
paper's Fig. 4 from two training logs: episodes per task on maps A and I (targets 1..10, PIRL vs
NPRL side by side) and the totals per category (LOS 1-3, 1-NLOS 4-6, 2+-NLOS 7-10) over every map
both logs trained."""
from __future__ import annotations

import csv
from pathlib import Path

import numpy as np


def read_task_log(path: str | Path) -> dict[str, dict]:
    """task name ("A3") -> row of a <out>.tasks.csv (episodes as int). The last row wins if a task
    appears twice (a resumed run)."""
    rows = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            r["episodes"] = int(r["episodes"])
            r["target"] = int(r["target"])
            rows[r["task"]] = r
    if not rows:
        raise ValueError(f"{path}: no task rows")
    return rows


def category_of_target(target: int) -> int:
    """0 LOS (1-3), 1 1-NLOS (4-6), 2 2+-NLOS (7-10), by the paper's target numbering."""
    return 0 if target <= 3 else (1 if target <= 6 else 2)


def totals(rows: dict[str, dict], tasks: set[str]) -> np.ndarray:
    t = np.zeros(3)
    for name in tasks:
        r = rows[name]
        t[category_of_target(r["target"])] += r["episodes"]
    return t


def plot(pirl: str | Path, nprl: str | Path, out: str | Path, maps=("A", "I")) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    a, b = read_task_log(pirl), read_task_log(nprl)
    fig, axes = plt.subplots(1, len(maps) + 1, figsize=(5 * (len(maps) + 1), 3.6))
    width = 0.4
    for ax, m in zip(axes, maps):
        ids = np.arange(1, 11)
        pa = [a.get(f"{m}{i}", {}).get("episodes", np.nan) for i in ids]
        pb = [b.get(f"{m}{i}", {}).get("episodes", np.nan) for i in ids]
        ax.bar(ids - width / 2, pa, width, label="PIRL", color="#1f77b4")
        ax.bar(ids + width / 2, pb, width, label="NPRL", color="#d62728")
        for x in (3.5, 6.5):
            ax.axvline(x, color="grey", lw=0.8, ls=":")
        ax.set_xticks(ids)
        ax.set_xlabel(f"task on map {m} (1-3 LOS, 4-6 1-NLOS, 7-10 2+-NLOS)")
        ax.set_ylabel("training episodes")
        ax.set_title(f"Map {m}")
        ax.legend()
    common = set(a) & set(b)
    ta, tb = totals(a, common), totals(b, common)
    ax = axes[-1]
    x = np.arange(3)
    ax.bar(x - width / 2, ta, width, label=f"PIRL ({int(ta.sum())})", color="#1f77b4")
    ax.bar(x + width / 2, tb, width, label=f"NPRL ({int(tb.sum())})", color="#d62728")
    ax.set_xticks(x, ["LOS", "1-NLOS", "2+-NLOS"])
    ax.set_ylabel("training episodes")
    ax.set_title(f"Totals over {len(common)} common tasks")
    ax.legend()
    fig.tight_layout()
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out
