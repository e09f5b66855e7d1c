"""Ray for evaluation and training, on a local cluster the test starts itself: a head and a
second worker node on this machine (joined at 127.0.0.1, 1 CPU and a 100 MB object store each),
stopped in teardown. Checks that a benchmark fanned out as Ray tasks (one wdt_bench --shard per task) and
merged equals a single wdt_bench run byte for byte, and that Ray training with one rollout
worker equals the local trainer over a few PPO updates (two workers: twice the decisions)."""
from __future__ import annotations

import csv
import subprocess
from pathlib import Path

import pytest
import torch

ray = pytest.importorskip("ray")
wdt = pytest.importorskip("wdt")

ROOT = Path(__file__).resolve().parents[3]
MAPS = ROOT / "maps"
ROOM = ROOT / "tests" / "data" / "scene" / "room.yaml"  # a small map: cheap fields
MODELS = ROOT / "models"
# wdt_bench of the same build as the wdt module (build/<preset>/python/wdt -> build/<preset>/bench).
BENCH = Path(wdt.__file__).resolve().parents[2] / "bench" / "wdt_bench"


@pytest.fixture(scope="module")
def cluster():
    """address of a 2-node Ray cluster on this machine, with this process connected to it."""
    from wdt_train.ray_local import local_cluster

    with local_cluster(nodes=2, cpus_per_node=1, object_store_bytes=100 * 1000 * 1000, timeout_s=120) as address:
        yield address


def _tree(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def test_cluster_has_two_nodes_on_this_machine(cluster):
    nodes = [n for n in ray.nodes() if n["Alive"]]
    assert len(nodes) == 2
    assert ray.cluster_resources()["CPU"] == 2
    # Both on this machine: the address this process has in the cluster.
    assert {n["NodeManagerAddress"] for n in nodes} == {ray.util.get_node_ip_address()}


def test_evaluate_on_ray_equals_a_single_run(cluster, tmp_path):
    from wdt_train.ray_eval import evaluate_ray

    assert BENCH.is_file(), f"{BENCH}: build wdt_bench"
    args = ["--maps", str(ROOM), "--targets", "1", "--seeds", "4", "--methods", "oracle,wan", "--maps-dir", str(MAPS),
            "--models-dir", str(MODELS), "--cache-dir", str(tmp_path / "cache"), "--no-lcm", "--quiet"]
    single = tmp_path / "single"
    r = subprocess.run([str(BENCH), *args, "--out", str(single)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    merged = evaluate_ray(cluster, 3, args, str(tmp_path / "merged"), bench=str(BENCH), log=lambda m: None)
    a, b = _tree(single), _tree(merged)
    assert sorted(a) == sorted(b)
    assert "trajectories/room1.png" in a and "episodes.csv" in a
    for name in a:
        assert a[name] == b[name], name
    assert len(a["episodes.csv"].decode().splitlines()) == 1 + 2 * 4
    assert not (tmp_path / "merged.parts").exists()


def _cfg(tmp: Path, cache: str, **kw):
    from wdt_train.ppo import PpoConfig
    from wdt_train.train import TrainConfig

    base = dict(policy="pirl", out=str(tmp / "p.wdtm"), tasks=f"{ROOM}:1", maps_dir=str(MAPS),
                weights=str(MODELS / "reward_weights.json"), envs=4, seed=3, horizon=150,
                max_episodes_per_task=100000, max_updates_total=3, field_cache=cache, progress_every_s=1e9,
                ppo={**PpoConfig().to_json(), "rollout": 16})
    base.update(kw)
    return TrainConfig(**base)


def _updates(cfg) -> list[list[str]]:
    from wdt_train.train import paths_for

    rows = list(csv.DictReader(open(paths_for(cfg.out)["updates"])))
    return [[v for k, v in r.items() if k != "seconds"] for r in rows]


def _decisions(cfg) -> list[int]:
    from wdt_train.train import paths_for

    return [int(r["decisions"]) for r in csv.DictReader(open(paths_for(cfg.out)["updates"]))]


def _net(cfg):
    from wdt_train.train import paths_for

    return torch.load(paths_for(cfg.out)["ckpt"], weights_only=False)["net"]


def test_ray_training_with_one_worker_equals_the_local_trainer(cluster, tmp_path):
    from wdt_train.ray_train import train_ray
    from wdt_train.train import train

    cache = str(tmp_path / "fields")
    local = _cfg(tmp_path / "local", cache)
    train(local, log=lambda m: None)
    one = _cfg(tmp_path / "ray1", cache)
    train_ray(one, cluster, 1, log=lambda m: None)
    assert len(_updates(local)) == 3
    assert _updates(one) == _updates(local)
    a, b = _net(local), _net(one)
    for k in a:
        assert torch.equal(a[k], b[k]), k
    # Two workers (one per node): twice the envs, so twice the decisions in the update, other weights.
    two = _cfg(tmp_path / "ray2", cache, max_updates_total=1)
    train_ray(two, cluster, 2, log=lambda m: None)
    assert len(_updates(two)) == 1
    assert _decisions(two)[0] == 2 * _decisions(local)[0]
    n2 = _net(two)
    assert any(not torch.equal(a[k], n2[k]) for k in a)
