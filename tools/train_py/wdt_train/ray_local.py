"""A Ray cluster on this machine for tests and measurements: a head node and further worker
nodes started with `ray start` (each with its own CPUs and object store), joined by this process,
and stopped on exit. A real cluster is started the same way on its machines, or with `ray up`
(docs/scale.md).

Every node is on this machine and is addressed through 127.0.0.1; Ray itself turns a loopback
node address into the machine's own interface address (ray._private.services.
resolve_ip_for_localhost) and its servers listen on all interfaces, so the traffic stays on this
machine but is not confined to the loopback device."""
from __future__ import annotations

import contextlib
import os
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

RAY = str(Path(sys.executable).parent / "ray")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _ray(args: list[str], env: dict, timeout: float) -> None:
    r = subprocess.run([RAY, *args], env=env, capture_output=True, text=True, timeout=timeout)
    if r.returncode != 0:
        raise RuntimeError(f"ray {' '.join(args)} exited {r.returncode}: {(r.stdout + r.stderr)[-2000:]}")


@contextlib.contextmanager
def local_cluster(nodes: int = 2, cpus_per_node: int = 1, object_store_bytes: int = 100 * 1000 * 1000,
                  timeout_s: float = 120.0):
    """Yields the address ("127.0.0.1:PORT") of a cluster of `nodes` nodes, this process
    connected to it (wdt_train.ray_eval.connect). Every step is bounded by timeout_s."""
    import ray

    from wdt_train.ray_eval import connect

    port = _free_port()
    temp = tempfile.mkdtemp(prefix="wdtray", dir="/tmp")  # short: Ray's socket paths are length-limited
    path = os.pathsep.join(p or os.getcwd() for p in sys.path)
    env = {**os.environ, "PYTHONPATH": path, "RAY_USAGE_STATS_ENABLED": "0"}
    node = [f"--num-cpus={cpus_per_node}",
            f"--object-store-memory={object_store_bytes}", "--disable-usage-stats"]
    address = f"127.0.0.1:{port}"
    try:
        _ray(["start", "--head", f"--port={port}", "--include-dashboard=false", f"--temp-dir={temp}", *node], env,
             timeout_s)
        for _ in range(nodes - 1):
            _ray(["start", f"--address={address}", *node], env, timeout_s)
        connect(address)
        deadline = time.time() + timeout_s
        while sum(n["Alive"] for n in ray.nodes()) < nodes:
            if time.time() > deadline:
                raise RuntimeError(f"the Ray nodes did not all join in {timeout_s:.0f} s")
            time.sleep(0.5)
        yield address
    finally:
        if ray.is_initialized():
            ray.shutdown()
        # `ray stop` ends the Ray processes of this machine's user: the ones started above.
        subprocess.run([RAY, "stop", "--force"], env=env, capture_output=True, timeout=timeout_s)
