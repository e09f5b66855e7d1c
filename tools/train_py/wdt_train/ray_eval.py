"""`python -m wdt_train evaluate --ray ADDRESS --shards N -- <wdt_bench arguments>`: a benchmark
fanned out over a Ray cluster. Each of the N shards is a Ray task that runs the C++ wdt_bench on
its part of the episode list (`--shard K/N`) and returns its records file through Ray's object
store (a few hundred kB: the records with their paths); this process writes the parts into
<out>.parts/ and builds every report with `wdt_bench merge` -- byte-identical to a single
`wdt_bench <arguments>` run. The nodes need the same repository, build and maps; fields are
traced on first use into each node's --cache-dir (see docs/scale.md).
"""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

DEFAULT_BENCH = "build/release/bench/wdt_bench"


def connect(address: str, node_ip: str | None = None) -> None:
    """Joins the Ray cluster at address (once per process; node_ip: this process's address in it,
    e.g. 127.0.0.1 for a cluster on loopback). The workers get this process's Python path, so
    wdt_train and the wdt module import there as here."""
    import ray

    if ray.is_initialized():
        return
    path = os.pathsep.join(p or os.getcwd() for p in sys.path)  # "" (the current folder) made explicit
    kw = {"_node_ip_address": node_ip} if node_ip else {}
    ray.init(address=address, log_to_driver=False, runtime_env={"env_vars": {"PYTHONPATH": path}}, **kw)


def run_shard(bench: str, arguments: list[str], k: int, n: int, cwd: str) -> tuple[int, str, bytes]:
    """Runs wdt_bench on shard k/n in a scratch folder; returns (exit code, last lines of its
    output, the records file's bytes)."""
    import tempfile

    with tempfile.TemporaryDirectory(prefix=f"wdt_shard{k}_") as tmp:
        out = Path(tmp) / "part"
        r = subprocess.run([bench, *arguments, "--shard", f"{k}/{n}", "--out", str(out)], cwd=cwd,
                           capture_output=True, text=True)
        records = (out / "records.wdts").read_bytes() if r.returncode == 0 else b""
        tail = "\n".join((r.stdout + r.stderr).strip().splitlines()[-3:])
        return r.returncode, tail, records


def evaluate_ray(address: str, shards: int, arguments: list[str], out: str, bench: str = DEFAULT_BENCH,
                 log=None) -> Path:
    """The benchmark `wdt_bench <arguments>` in `shards` Ray tasks, merged into out."""
    import ray

    log = log or (lambda m: print(m, file=sys.stderr, flush=True))
    if shards < 1:
        raise ValueError(f"--shards {shards}: must be at least 1")
    for a in arguments:
        if a.split("=")[0] in ("--shard", "--out", "--write-maps"):
            raise ValueError(f"{a}: evaluate sets --shard and --out itself; give --out to evaluate")
    bench = str(Path(bench).resolve())
    if not Path(bench).is_file():
        raise FileNotFoundError(f"{bench}: wdt_bench not found (build it, or give --bench)")
    connect(address)
    task = ray.remote(num_cpus=1)(run_shard)
    cwd = os.getcwd()
    results = ray.get([task.remote(bench, list(arguments), k, shards, cwd) for k in range(1, shards + 1)])
    parts = Path(f"{out.rstrip('/')}.parts")
    shutil.rmtree(parts, ignore_errors=True)
    dirs = []
    for k, (rc, tail, records) in enumerate(results, start=1):
        if rc != 0:
            raise ValueError(f"shard {k}/{shards}: wdt_bench exited {rc}: {tail}")
        d = parts / f"shard{k}"
        d.mkdir(parents=True)
        (d / "records.wdts").write_bytes(records)
        dirs.append(str(d))
        log(f"shard {k}/{shards}: {tail.splitlines()[-1] if tail else ''}")
    r = subprocess.run([bench, "merge", *dirs, "--out", out], capture_output=True, text=True)
    if r.returncode != 0:
        raise ValueError(f"wdt_bench merge exited {r.returncode}: {r.stderr.strip()}")
    print(r.stdout, end="")
    shutil.rmtree(parts, ignore_errors=True)
    return Path(out)
