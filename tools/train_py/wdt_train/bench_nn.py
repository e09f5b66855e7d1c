"""Times one policy step in PyTorch and, on the same weights, in the C++ runtime (nn_bench), and
prints the ratio (bench/: C++ >= 10x faster at batch 1).

    python -m wdt_train.bench_nn [--cpp build/h-nn/bench/micro/nn_bench] [--batches 1 64]

The policy is the standard RecurrentActorCritic: wireless 15 + pose 3 (normalised) -> Linear 64
tanh -> Linear 64 tanh -> GRUCell 64 -> actor 3 / critic 1, the architecture nn_bench builds by
itself. PyTorch is timed with torch.set_num_threads(1) and with its default thread count, under
torch.no_grad() in eval mode (the cheapest way to run a torch module step by step).
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

from wdt_train import wdtm


def make_policy(seed: int = 0):
    torch.manual_seed(seed)
    net = wdtm.RecurrentActorCritic(
        {"wireless": 15, "pose": 3}, hidden=(64, 64), gru=64, actions=3, activation="tanh",
        normalisation={"wireless": (np.zeros(15), np.full(15, 1 / 30))},
    )
    return net.eval()


def time_torch(net, batch: int, threads: int | None, min_time: float = 1.0) -> float:
    """Median-of-5 seconds per step."""
    old = torch.get_num_threads()
    if threads:
        torch.set_num_threads(threads)
    try:
        gen = torch.Generator().manual_seed(1)
        obs = {"wireless": torch.randn(batch, 15, generator=gen) * 30, "pose": torch.randn(batch, 3, generator=gen)}
        h = torch.zeros(batch, 64)
        with torch.no_grad():
            for _ in range(200):
                _, _, h = net(obs, h)
            n, t0 = 0, time.perf_counter()
            while time.perf_counter() - t0 < 0.2:
                net(obs, h)
                n += 1
            reps = max(100, int(n * min_time / 5 / 0.2))
            samples = []
            for _ in range(5):
                t0 = time.perf_counter()
                for _ in range(reps):
                    _, _, h = net(obs, h)
                samples.append((time.perf_counter() - t0) / reps)
        return float(np.median(samples))
    finally:
        torch.set_num_threads(old)


def time_cpp(binary: Path, model: Path) -> dict[int, float]:
    """Seconds per step (CPU time) by batch from nn_bench on the exported model."""
    env = dict(os.environ, WDT_NN_BENCH_MODEL=str(model))
    out = subprocess.run([str(binary), "--benchmark_format=json", "--benchmark_repetitions=3",
                          "--benchmark_report_aggregates_only=true"], env=env, check=True, capture_output=True, text=True)
    res = {}
    for b in json.loads(out.stdout)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            batch = int(b["run_name"].split("/")[-1])
            scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3}[b["time_unit"]]
            res[batch] = b["cpu_time"] * scale
    return res


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    root = Path(__file__).resolve().parents[3]
    ap.add_argument("--cpp", type=Path, default=root / "build" / "release" / "bench" / "micro" / "nn_bench")
    ap.add_argument("--batches", type=int, nargs="+", default=[1, 64])
    args = ap.parse_args()
    net = make_policy()
    with tempfile.TemporaryDirectory() as tmp:
        model = wdtm.export(net, Path(tmp) / "policy.wdtm", metadata={"purpose": "bench_nn"})
        cpp = time_cpp(args.cpp, model) if args.cpp.exists() else {}
    if not cpp:
        print(f"(C++ bench {args.cpp} not found: PyTorch numbers only)")
    default_threads = torch.get_num_threads()
    print(f"policy step, seconds per step (torch {torch.__version__}, default threads = {default_threads})")
    print(f"{'batch':>5} {'torch 1 thr':>12} {'torch default':>14} {'C++':>10} {'ratio (1 thr)':>14} {'ratio (default)':>16}")
    for b in args.batches:
        t1 = time_torch(net, b, 1)
        td = time_torch(net, b, None)
        c = cpp.get(b)
        r1 = f"{t1 / c:.1f}x" if c else "-"
        rd = f"{td / c:.1f}x" if c else "-"
        cs = f"{c * 1e6:.2f}us" if c else "-"
        print(f"{b:>5} {t1 * 1e6:>10.2f}us {td * 1e6:>12.2f}us {cs:>10} {r1:>14} {rd:>16}")


if __name__ == "__main__":
    main()
