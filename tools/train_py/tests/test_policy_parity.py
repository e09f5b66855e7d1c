"""One policy contract, two code paths: an exported map-aware .wdtm run greedily through the
training path (TaskEnv = the C++ VecEnv, the PyTorch network, Actor) and through wdt_bench's
Learned navigator (World + Eigen runtime, `wdt_bench --explain`) on the same (map, target, seed)
must take the same decisions and follow the same trajectory, decision by decision."""
from __future__ import annotations

import csv
import math
import pathlib
import subprocess

import numpy as np
import pytest
import torch

wdt = pytest.importorskip("wdt")
from wdt_train import envs  # noqa: E402
from wdt_train.curriculum import TaskRef  # noqa: E402
from wdt_train.policy import GruActorCritic, export_policy, heading_of_bin, obs_to_torch, policy_groups  # noqa: E402
from wdt_train.ppo import Actor  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[3]
BENCH = pathlib.Path(wdt.__file__).resolve().parents[2] / "bench" / "wdt_bench"
MAP, TARGET, SEED, HORIZON = "A", 3, 1, 160

pytestmark = pytest.mark.skipif(not BENCH.exists(), reason=f"{BENCH} not built (cmake --build ... --target wdt_bench)")


def _policy(use_map: bool, bearings: bool = False) -> GruActorCritic:
    """A seeded random policy with clear argmax margins (a large actor head), so float32
    rounding differences between PyTorch and Eigen cannot flip a greedy decision."""
    torch.manual_seed(8)
    net = GruActorCritic(groups=policy_groups(use_map, bearings))
    with torch.no_grad():
        net.actor.weight.normal_(0.0, 2.0)
        net.mlp[0].weight.normal_(0.0, 1.0)  # let the observation, not the bias, drive the choice
    return net


def _python_path(net, cache: pathlib.Path):
    env = envs.TaskEnv([TaskRef(ROOT / "maps" / f"{MAP}.yaml", MAP, TARGET)], 1, seed=0,
                       field_cache=str(cache / "fields"), config=envs.sim_config(HORIZON))
    env.reset_env(0, 0, wdt.world_seed(MAP, TARGET, SEED))
    actor = Actor(net, 1, torch.device("cpu"))
    obs = env.obs(net.groups)
    bins, poses, prims, margins = [], [], [], []
    with torch.no_grad():
        while True:
            logits, _, _ = net(obs_to_torch(obs, None, net.groups), actor.h)
            top = torch.topk(logits[0], 2).values
            margins.append(float(top[0] - top[1]))
            a, _, _ = actor.act(obs_to_torch(obs, None, net.groups), None, greedy=True)
            ing, done, success = env.step(heading_of_bin(a))
            bins.append(int(a[0]))
            poses.append(env.true_pose(0))
            prims.append(int(ing[0, wdt.ING["primitives"]]))
            if done[0]:
                return bins, poses, prims, bool(success[0]), margins
            obs = env.obs(net.groups)


def _bench_path(model: pathlib.Path, cache: pathlib.Path, out: pathlib.Path):
    subprocess.run([str(BENCH), "--explain", f"{model}:{MAP}:{TARGET}:{SEED}", "--maps-dir", str(ROOT / "maps"),
                    "--cache-dir", str(cache), "--horizon", str(HORIZON), "--out", str(out), "--no-lcm", "--quiet"],
                   check=True, capture_output=True, text=True, timeout=600)
    rows = list(csv.DictReader(open(out / "explain.csv")))
    # The last primitive of each navigator command is where that decision left the robot.
    ends, counts = {}, {}
    for r in rows:
        c = int(r["command"])
        ends[c] = (float(r["true_x"]), float(r["true_y"]), float(r["true_phi"]))
        counts[c] = counts.get(c, 0) + 1
    order = sorted(ends)
    return [ends[c] for c in order], [counts[c] for c in order], float(rows[-1]["distance_to_target_m"])


@pytest.mark.parametrize("use_map,bearings", [(True, False), (False, False), (True, True)],
                         ids=["map", "no_map", "map_bearings"])
def test_training_path_and_benchmark_navigator_agree_step_by_step(tmp_path, use_map, bearings):
    net = _policy(use_map, bearings)
    model = export_policy(net, tmp_path / "parity.wdtm", "pirl", {"test": "parity"})
    net = _policy(use_map, bearings)  # export moved the net to the CPU; rebuild for a clean state
    cache = tmp_path / "cache"
    # wdt_bench first: it traces the field into the cache the Python side then reads.
    bench_poses, bench_prims, _ = _bench_path(model, cache, tmp_path / "out")
    bins, poses, prims, _, margins = _python_path(net, cache)
    assert min(margins) > 1e-3, "a near-tie: the check would depend on rounding"
    assert len(bench_poses) == len(poses), (len(bench_poses), len(poses))
    assert bench_prims == prims
    # explain.csv prints 4 decimals; a different decision anywhere moves the robot by >= 0.1 m / 15 deg.
    # The VecEnv auto-resets in the episode's last step, so its last pose is the next start: compare
    # up to the step before (the last decision's primitives are compared above).
    np.testing.assert_allclose(np.array(bench_poses[:-1]), np.array(poses[:-1]), atol=6e-5)
    assert len(set(bins)) > 1, "the policy should not be constant"
    if use_map:
        assert len(poses) > 5


def test_heading_bin_of_exactly_pi_maps_to_plus_pi_on_both_sides():
    # Bin K/2 of K = 24 is +pi (wrap to (-pi, pi]) in the trainer and, through the same C++
    # function, in the Learned navigator; prev's last_heading then reads the same on both paths.
    h = heading_of_bin(np.array([12]), 24)
    assert h.dtype == np.float32 and h[0] == np.float32(math.pi)
    assert wdt.heading_of_bin(np.array([12]), 24)[0] == np.float32(math.pi)
