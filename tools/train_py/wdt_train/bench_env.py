"""Python-side cost of stepping the C++ simulator through the bindings.

Measures, on one thread, the time per ``VecEnv.step`` call for a few batch sizes (wireless-only
primitive steps, and the ``wdt.gym.WdtVectorEnv`` gymnasium wrapper on top) and reports env-steps/s and the
per-call overhead. The fixed per-call overhead is estimated as the time of an N = 1 call minus one
env step's share of the N = 256 call.

    PYTHONPATH=build/<preset>/python python -m wdt_train.bench_env [--map tests/data/scene/room.yaml]
"""
from __future__ import annotations

import argparse
import pathlib
import time

import numpy as np


def _time_calls(fn, seconds: float) -> float:
    """Seconds per call of fn, measured over at least `seconds` of wall time."""
    fn()
    calls, start = 0, time.perf_counter()
    while True:
        for _ in range(100):
            fn()
        calls += 100
        elapsed = time.perf_counter() - start
        if elapsed >= seconds:
            return elapsed / calls


def main(argv=None) -> int:
    import wdt
    from wdt.gym import WdtVectorEnv

    root = pathlib.Path(__file__).resolve().parents[3]
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--map", default=str(root / "tests" / "data" / "scene" / "room.yaml"))
    ap.add_argument("--seconds", type=float, default=1.0, help="measuring time per case")
    args = ap.parse_args(argv)

    plan = wdt.load_floor_plan(args.map)
    field = wdt.load_or_trace_field(plan, 0, rays=20000, max_depth=2, threads=1)
    task = wdt.Task(plan, field, 0)
    rng = np.random.default_rng(0)
    per_step = {}
    print(f"{'case':<28}{'N':>6}{'us/call':>12}{'env-steps/s':>14}")
    for n in (1, 16, 256):
        env = wdt.VecEnv([task], n, wdt.SimConfig(), seed=1, threads=1)
        actions = rng.integers(0, 3, (64, n)).astype(np.int32)
        i = [0]

        def step():
            env.step(actions[i[0] & 63])
            i[0] += 1

        t = _time_calls(step, args.seconds)
        per_step[n] = t / n
        print(f"{'VecEnv.step (bindings)':<28}{n:>6}{t * 1e6:>12.2f}{n / t:>14.0f}")
        wrapped = WdtVectorEnv([task], n, wdt.SimConfig(), seed=1)

        def wstep():
            wrapped.step(actions[i[0] & 63])
            i[0] += 1

        t = _time_calls(wstep, args.seconds)
        print(f"{'WdtVectorEnv.step (gym)':<28}{n:>6}{t * 1e6:>12.2f}{n / t:>14.0f}")
    overhead = per_step[1] - per_step[256]
    print(f"fixed per-call overhead of the bindings: about {overhead * 1e6:.2f} us "
          f"(N=1 call minus one env step at N=256)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
