"""The Eigen runtime at each kernel level (WDT_NN_ISA) against PyTorch, in one run.

    PYTHONPATH=tools/train_py python bench/nn_isa.py [--cpp build/release/bench/micro/nn_bench]
        [--rounds 5] [--batches 1 64] [--isas builtin v2 v3 v4] [--json out.json]

One policy step of the standard RecurrentActorCritic (wdt_train.bench_nn: wireless 15 + pose 3 ->
Linear 64 tanh -> Linear 64 tanh -> GRUCell 64 -> actor 3 / critic 1), on the same exported
weights in PyTorch (torch.set_num_threads(1), no_grad, eval) and in nn_bench under each
WDT_NN_ISA. Both sides are timed in CPU seconds of the timing process (PyTorch with one thread,
so its process time is its thread's), which a loaded machine inflates far less than wall time;
wall times are printed too. Rounds alternate PyTorch and every level so that the load of a shared
machine hits all of them alike; each number is the median over the rounds of each round's median,
and every ratio is taken between numbers of this run. Levels the CPU cannot run are left out
(nn_bench refuses them).
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import tempfile
from pathlib import Path

import time

import numpy as np
import torch

from wdt_train import bench_nn, wdtm  # the policy and the export, shared with bench_nn.py


def time_torch(net, batch: int, reps_time: float = 0.5) -> tuple[float, float]:
    """(CPU, wall) seconds per step, medians of 5 samples, torch.set_num_threads(1)."""
    old = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        gen = torch.Generator().manual_seed(1)
        obs = {"wireless": torch.randn(batch, 15, generator=gen) * 30, "pose": torch.randn(batch, 3, generator=gen)}
        h = torch.zeros(batch, 64)
        with torch.no_grad():
            for _ in range(200):
                _, _, h = net(obs, h)
            n, t0 = 0, time.process_time()
            while time.process_time() - t0 < 0.1:
                net(obs, h)
                n += 1
            reps = max(50, int(n * reps_time / 5 / 0.1))
            cpu, wall = [], []
            for _ in range(5):
                c0, w0 = time.process_time(), time.perf_counter()
                for _ in range(reps):
                    _, _, h = net(obs, h)
                cpu.append((time.process_time() - c0) / reps)
                wall.append((time.perf_counter() - w0) / reps)
        return float(np.median(cpu)), float(np.median(wall))
    finally:
        torch.set_num_threads(old)


def time_cpp(binary: Path, model: Path, isa: str) -> dict[int, tuple[float, float]] | None:
    """(CPU, wall) seconds per step by batch at one kernel level, or None when this CPU cannot run it."""
    env = dict(os.environ, WDT_NN_BENCH_MODEL=str(model), WDT_NN_ISA=isa)
    out = subprocess.run([str(binary), "--benchmark_format=json", "--benchmark_repetitions=3",
                          "--benchmark_report_aggregates_only=true", "--benchmark_min_time=0.2"],
                         env=env, capture_output=True, text=True)
    if out.returncode != 0:
        if "cannot run" in out.stderr:
            return None
        raise SystemExit(f"nn_bench (WDT_NN_ISA={isa}) failed: {out.stderr.strip()}")
    if "using the built-in baseline" in out.stderr:
        raise SystemExit(f"nn_bench (WDT_NN_ISA={isa}) fell back: {out.stderr.strip()}")
    res = {}
    for b in json.loads(out.stdout)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3}[b["time_unit"]]
            res[int(b["run_name"].split("/")[-1])] = (b["cpu_time"] * scale, b["real_time"] * scale)
    return res


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    root = Path(__file__).resolve().parents[1]
    ap.add_argument("--cpp", type=Path, default=root / "build" / "release" / "bench" / "micro" / "nn_bench")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--batches", type=int, nargs="+", default=[1, 64])
    ap.add_argument("--isas", nargs="+", default=["builtin", "v2", "v3", "v4"])
    ap.add_argument("--json", type=Path, help="also write the per-round numbers here")
    args = ap.parse_args()
    if not args.cpp.exists():
        raise SystemExit(f"nn_isa: error: --cpp {args.cpp}: not found (build the target nn_bench)")
    net = bench_nn.make_policy()
    torch_t: dict[int, list[tuple[float, float]]] = {b: [] for b in args.batches}
    cpp_t: dict[str, dict[int, list[tuple[float, float]]]] = {isa: {b: [] for b in args.batches} for isa in args.isas}
    isas = list(args.isas)
    with tempfile.TemporaryDirectory() as tmp:
        model = wdtm.export(net, Path(tmp) / "policy.wdtm", metadata={"purpose": "nn_isa"})
        for r in range(args.rounds):
            for b in args.batches:
                torch_t[b].append(time_torch(net, b))
            for isa in list(isas):
                res = time_cpp(args.cpp, model, isa)
                if res is None:
                    print(f"(WDT_NN_ISA={isa}: this CPU cannot run it; left out)")
                    isas.remove(isa)
                    continue
                for b in args.batches:
                    cpp_t[isa][b].append(res[b])
            print(f"round {r + 1}/{args.rounds} done", flush=True)
    def med(samples: list[tuple[float, float]], k: int) -> float:
        return statistics.median(x[k] for x in samples)

    base = isas[0]
    print(f"\npolicy step, seconds per step, medians of {args.rounds} alternating rounds "
          f"(torch {torch.__version__}, 1 thread; ratios > 1: C++ faster)")
    print(f"{'batch':>5} {'ISA':>8} {'C++ CPU':>10} {'torch CPU':>10} {'torch/C++':>10} {f'{base}/ISA':>11}"
          f" {'C++ wall':>10} {'torch wall':>11} {'wall ratio':>10}")
    for b in args.batches:
        for isa in isas:
            c, t = med(cpp_t[isa][b], 0), med(torch_t[b], 0)
            cw, tw = med(cpp_t[isa][b], 1), med(torch_t[b], 1)
            print(f"{b:>5} {isa:>8} {c * 1e6:>8.2f}us {t * 1e6:>8.2f}us {t / c:>9.2f}x "
                  f"{med(cpp_t[base][b], 0) / c:>10.2f}x {cw * 1e6:>8.2f}us {tw * 1e6:>9.2f}us {tw / cw:>9.2f}x")
    if args.json:
        args.json.write_text(json.dumps({"torch": torch_t, "cpp": {i: cpp_t[i] for i in isas}}, indent=1) + "\n")


if __name__ == "__main__":
    main()
