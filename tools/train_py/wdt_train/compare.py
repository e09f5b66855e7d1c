"""`python -m wdt_train.compare results/X/episodes.csv --ref pirl`: paired differences of one
method against every other in a wdt_bench episodes.csv, per category and over all (mean and 95 %
Student t-interval over the pairs; a pair shares (map, target, seed), hence the world's noise).
A method with several models (training seeds, the csv's `model` column) is averaged over its
models within each pair. wdt_bench's own table5.md pairs only PIRL-WAN and each-vs-oracle; this
gives the paper's other comparisons (PIRL vs NPRL and both ablations) the same way."""
from __future__ import annotations

import argparse
import collections
import csv
import math

CATEGORIES = ("LOS", "1-NLOS", "2+-NLOS")
METRICS = ("success", "npl", "spl")


def t975(df: int) -> float:
    """The 0.975 quantile of Student's t (Cornish-Fisher expansion around the normal; < 0.1 % off
    for df >= 10, which every comparison here has)."""
    z = 1.959963985
    return (z + (z ** 3 + z) / (4 * df) + (5 * z ** 5 + 16 * z ** 3 + 3 * z) / (96 * df ** 2)
            + (3 * z ** 7 + 19 * z ** 5 + 17 * z ** 3 - 15 * z) / (384 * df ** 3))


def paired(rows: list[dict], ref: str) -> list[dict]:
    """One dict per (other method, category or 'all'): pairs, and (mean, lo, hi) per metric."""
    by_task = collections.defaultdict(list)
    for r in rows:
        by_task[(r["method"], r["map"], r["target"], r["seed"])].append(r)
    methods = list(dict.fromkeys(r["method"] for r in rows))
    out = []
    for other in (m for m in methods if m != ref):
        for cat in (0, 1, 2, None):
            diffs = {k: [] for k in METRICS}
            for (m, mp, t, s), mine in by_task.items():
                if m != ref or (cat is not None and int(mine[0]["category"]) != cat):
                    continue
                theirs = by_task.get((other, mp, t, s))
                if not theirs:
                    continue
                for k in METRICS:
                    diffs[k].append(sum(float(r[k]) for r in mine) / len(mine) -
                                    sum(float(r[k]) for r in theirs) / len(theirs))
            n = len(diffs["success"])
            if n < 2:
                continue
            row = {"method": other, "category": CATEGORIES[cat] if cat is not None else "all", "pairs": n}
            for k, v in diffs.items():
                mean = sum(v) / n
                half = t975(n - 1) * math.sqrt(sum((x - mean) ** 2 for x in v) / (n - 1) / n)
                row[k] = (mean, mean - half, mean + half)
            out.append(row)
    return out


def markdown(rows: list[dict], ref: str) -> str:
    lines = [f"| {ref} - method | category | pairs | success | NPL | SPL |", "|---|---|---:|---:|---:|---:|"]
    for r in rows:
        cells = [f"{m:+.2f} [{lo:+.2f}, {hi:+.2f}]" for m, lo, hi in (r[k] for k in METRICS)]
        lines.append(f"| {r['method']} | {r['category']} | {r['pairs']} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("episodes", help="a wdt_bench episodes.csv")
    ap.add_argument("--ref", default="pirl", help="the method compared with every other (default pirl)")
    a = ap.parse_args(argv)
    with open(a.episodes, newline="") as f:
        rows = list(csv.DictReader(f))
    if not any(r["method"] == a.ref for r in rows):
        raise SystemExit(f"wdt_train.compare: error: {a.episodes}: no episodes of method {a.ref!r}")
    print(markdown(paired(rows, a.ref), a.ref), end="")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
