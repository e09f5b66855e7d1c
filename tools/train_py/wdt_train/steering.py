"""`python -m wdt_train.steering DIR_OR_CSV...`: how closely a navigator's decisions follow the
strongest path's AoA, from `wdt_bench --explain` step files (explain.csv).

Per decision (a run of rows with one `command` index) it pairs
  - the AoA of path 1 the navigator saw when it decided: the observation after the previous
    decision's last primitive (a row's wireless columns are read after its action; the first
    decision of an episode has no such row and is skipped), with that row's true link state;
  - the turn the decision made: turn_deg x (left turns - right turns) over its primitives.
A navigator that walks along the AoA turns by about the AoA (slope 1, small |turn - AoA|) and
barely turns when the path arrives straight ahead. Printed per true link state: decisions, the
least-squares slope of turn on AoA, mean |turn - AoA| and mean |turn| where |AoA| < 7.5 deg
(half a heading bin)."""
from __future__ import annotations

import argparse
import csv
import math
from pathlib import Path

LINK_NAMES = ("LOS", "1-NLOS", "2+-NLOS")
STRAIGHT_DEG = 7.5


def decisions(rows: list[dict], turn_deg: float = 10.0) -> list[tuple[float, float, int]]:
    """(AoA seen at the decision in deg, turn made in deg, true link state) per decision after the
    first; decisions whose observation had no path are skipped."""
    out = []
    prev_last: dict | None = None  # last row of the previous decision
    i = 0
    while i < len(rows):
        cmd = rows[i]["command"]
        j = i
        turn = 0.0
        while j < len(rows) and rows[j]["command"] == cmd:
            a = rows[j]["action"]
            turn += turn_deg if a == "L" else -turn_deg if a == "R" else 0.0
            j += 1
        if prev_last is not None and prev_last["aoa1_rad"] != "":
            out.append((math.degrees(float(prev_last["aoa1_rad"])), turn, int(prev_last["link_state"])))
        prev_last = rows[j - 1]
        i = j
    return out


def summarise(pairs: list[tuple[float, float, int]]) -> dict[str, dict[str, float]]:
    """Per link state name: n, slope, mean_abs_error, straight_n, straight_mean_abs_turn."""
    out = {}
    for ls, name in enumerate(LINK_NAMES):
        p = [(a, t) for a, t, l in pairs if l == ls]
        if not p:
            continue
        n = len(p)
        mx = sum(a for a, _ in p) / n
        my = sum(t for _, t in p) / n
        sxx = sum((a - mx) ** 2 for a, _ in p)
        sxy = sum((a - mx) * (t - my) for a, t in p)
        straight = [abs(t) for a, t in p if abs(a) < STRAIGHT_DEG]
        out[name] = {
            "n": n,
            "slope": sxy / sxx if sxx > 0 else float("nan"),
            "mean_abs_error": sum(abs(t - a) for a, t in p) / n,
            "straight_n": len(straight),
            "straight_mean_abs_turn": sum(straight) / len(straight) if straight else float("nan"),
        }
    return out


def read_files(paths: list[str]) -> list[Path]:
    files = []
    for p in map(Path, paths):
        if p.is_dir():
            files += sorted(p.rglob("explain.csv"))
        elif p.is_file():
            files.append(p)
        else:
            raise SystemExit(f"wdt_train.steering: error: {p}: no such file or folder")
    if not files:
        raise SystemExit("wdt_train.steering: error: no explain.csv found in " + ", ".join(paths))
    return files


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m wdt_train.steering", description=__doc__.split("\n")[0])
    ap.add_argument("paths", nargs="+", help="explain.csv files or folders holding them (searched recursively)")
    ap.add_argument("--turn-deg", type=float, default=10.0, help="one turn primitive (deg, the simulator's default)")
    a = ap.parse_args(argv)
    pairs = []
    files = read_files(a.paths)
    for f in files:
        with open(f, newline="") as fh:
            rows = list(csv.DictReader(fh))
        if rows and not {"command", "action", "aoa1_rad", "link_state"} <= rows[0].keys():
            raise SystemExit(f"wdt_train.steering: error: {f}: not a wdt_bench --explain file")
        pairs += decisions(rows, a.turn_deg)
    print(f"{len(files)} episodes, {len(pairs)} decisions")
    print("| link state | decisions | slope of turn on AoA | mean abs(turn - AoA) (deg) | mean abs(turn), abs(AoA) < 7.5 deg |")
    print("|---|---:|---:|---:|---:|")
    for name, s in summarise(pairs).items():
        print(f"| {name} | {s['n']} | {s['slope']:.2f} | {s['mean_abs_error']:.1f} | "
              f"{s['straight_mean_abs_turn']:.1f} ({s['straight_n']}) |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
