"""Training over the real C++ simulator (needs wdt._native with the VecEnv bindings): a short,
seeded PPO run on task A1 (horizon 300 primitives) lifts the success rate far above the untrained
policy's, for two seeds; a run stopped at a task boundary and resumed equals an uninterrupted one."""
from __future__ import annotations

import csv
from pathlib import Path

import pytest
import torch

ROOT = Path(__file__).resolve().parents[3]
MAPS = ROOT / "maps"

try:
    from wdt import _native as native

    if not hasattr(native, "VecEnv"):
        raise ImportError("wdt._native has no VecEnv (simulator bindings not built)")
except ImportError as exc:
    native = None
    REASON = f"wdt._native simulator bindings not importable ({exc}); build wdt_python, set PYTHONPATH"
else:
    REASON = ""

pytestmark = pytest.mark.skipif(native is None or not (MAPS / "A.yaml").exists(), reason=REASON or "maps/A.yaml missing")


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    return str(tmp_path_factory.mktemp("fields"))


def _cfg(tmp, cache, **kw):
    from wdt_train.train import TrainConfig

    base = dict(policy="pirl", out=str(tmp / "p.wdtm"), tasks="A1", maps_dir=str(MAPS),
                weights=str(ROOT / "models" / "reward_weights.json"), envs=16, seed=1, horizon=300,
                max_episodes_per_task=100000, success_need=10, max_updates_total=60, field_cache=cache,
                progress_every_s=1e9)
    base.update(kw)
    return TrainConfig(**base)


@pytest.mark.parametrize("seed", [1, 2])
def test_short_training_beats_the_untrained_policy(tmp_path, cache, seed):
    from wdt_train.curriculum import parse_tasks
    from wdt_train.policy import GruActorCritic
    from wdt_train.train import evaluate, paths_for, train

    task = parse_tasks("A1", MAPS)[0]
    torch.manual_seed(seed)
    before = evaluate(GruActorCritic(), task, 32, seed=99, horizon=300, field_cache=cache, greedy=True)
    cfg = _cfg(tmp_path, cache, seed=seed)
    train(cfg, log=lambda m: None)
    net = GruActorCritic()
    net.load_state_dict(torch.load(paths_for(cfg.out)["ckpt"], weights_only=False)["net"])
    after = evaluate(net, task, 32, seed=99, horizon=300, field_cache=cache, greedy=True)
    assert before["success_rate"] <= 0.1
    assert after["success_rate"] >= 0.6, (before, after)


def test_resume_at_a_task_boundary_equals_an_uninterrupted_run(tmp_path, cache):
    from wdt_train.train import paths_for, train

    kw = dict(tasks="A1,A2", max_episodes_per_task=40, max_updates_total=0, success_need=6)
    a = _cfg(tmp_path / "a", cache, **kw)
    train(a, log=lambda m: None)
    b = _cfg(tmp_path / "b", cache, stop_after_tasks=1, **kw)
    train(b, log=lambda m: None)
    assert len(list(csv.DictReader(open(paths_for(b.out)["tasks"])))) == 1
    b.stop_after_tasks = 0
    train(b, resume=True, log=lambda m: None)
    ra = list(csv.DictReader(open(paths_for(a.out)["tasks"])))
    rb = list(csv.DictReader(open(paths_for(b.out)["tasks"])))
    keys = ("task", "episodes", "successes", "decisions", "primitives", "updates")
    assert [[r[k] for k in keys] for r in ra] == [[r[k] for k in keys] for r in rb]
    wa = torch.load(paths_for(a.out)["ckpt"], weights_only=False)["net"]
    wb = torch.load(paths_for(b.out)["ckpt"], weights_only=False)["net"]
    for k in wa:
        assert torch.equal(wa[k], wb[k]), k


def test_multitask_resume_at_a_stage_boundary_equals_an_uninterrupted_run(tmp_path, cache):
    """The shipped models' regime: episodes drawn across tasks, checkpointed every stage."""
    from wdt_train.train import paths_for, train

    kw = dict(tasks="A1,A2", regime="multitask", updates=4, stage_updates=2, max_updates_total=0)
    a = _cfg(tmp_path / "a", cache, **kw)
    train(a, log=lambda m: None)
    b = _cfg(tmp_path / "b", cache, stop_after_tasks=1, **kw)
    train(b, log=lambda m: None)
    assert len(list(csv.DictReader(open(paths_for(b.out)["tasks"])))) == 1
    b.stop_after_tasks = 0
    train(b, resume=True, log=lambda m: None)
    ra = list(csv.DictReader(open(paths_for(a.out)["updates"])))
    rb = list(csv.DictReader(open(paths_for(b.out)["updates"])))
    keys = ("update", "task", "decisions", "mean_reward", "policy_loss", "value_loss", "entropy")
    assert len(ra) == 4 and [[r[k] for k in keys] for r in ra] == [[r[k] for k in keys] for r in rb]
    wa = torch.load(paths_for(a.out)["ckpt"], weights_only=False)["net"]
    wb = torch.load(paths_for(b.out)["ckpt"], weights_only=False)["net"]
    assert any(k.startswith("convs.") for k in wa)  # the map CNN is part of what resumes
    for k in wa:
        assert torch.equal(wa[k], wb[k]), k
    # A resume that asks for another regime is refused, naming the field.
    b.regime = "curriculum"
    with pytest.raises(ValueError, match="config.regime"):
        train(b, resume=True, log=lambda m: None)


def test_overlap_update_is_one_update_stale_reproducible_and_resumes(tmp_path, cache):
    """--overlap-update: the update of chunk k runs on a thread while chunk k+1 is collected with
    the weights before it. The threads meet at fixed points, so two runs (and a resumed one) are
    equal; against the in-line run the first chunk is the same (both act with the initial
    weights), the second is not (in line it is collected after the first update)."""
    from wdt_train.train import paths_for, train

    kw = dict(tasks="A1,A2", regime="multitask", updates=4, stage_updates=2, max_updates_total=0)
    a = _cfg(tmp_path / "a", cache, overlap_update=True, **kw)
    train(a, log=lambda m: None)
    b = _cfg(tmp_path / "b", cache, overlap_update=True, stop_after_tasks=1, **kw)
    train(b, log=lambda m: None)
    b.stop_after_tasks = 0
    train(b, resume=True, log=lambda m: None)
    c = _cfg(tmp_path / "c", cache, **kw)
    train(c, log=lambda m: None)
    ra, rb, rc = (list(csv.DictReader(open(paths_for(x.out)["updates"]))) for x in (a, b, c))
    keys = ("update", "task", "decisions", "mean_reward", "policy_loss", "value_loss", "entropy")
    assert [r["update"] for r in ra] == ["1", "2", "3", "4"]
    assert [[r[k] for k in keys] for r in ra] == [[r[k] for k in keys] for r in rb]
    wa = torch.load(paths_for(a.out)["ckpt"], weights_only=False)["net"]
    wb = torch.load(paths_for(b.out)["ckpt"], weights_only=False)["net"]
    for k in wa:
        assert torch.equal(wa[k], wb[k]), k
    assert ra[0]["mean_reward"] == rc[0]["mean_reward"]
    assert ra[1]["mean_reward"] != rc[1]["mean_reward"]


def test_random_starts_spread_the_episodes_and_follow_the_seed(cache):
    from wdt_train import envs as envs_mod
    from wdt_train.curriculum import parse_tasks

    task = parse_tasks("A1", MAPS)[0]
    plan_start = native.load_floor_plan(str(task.map_file)).start

    def starts(random_starts, seed=3):
        env = envs_mod.TaskEnv([task], 8, seed=seed, field_cache=cache, random_starts=random_starts)
        return [tuple(round(v, 9) for v in env.true_pose(i)) for i in range(8)]

    fixed = starts(0.0)
    assert all(abs(p[0] - plan_start[0]) < 1e-9 and abs(p[1] - plan_start[1]) < 1e-9 for p in fixed)
    drawn = starts(2.0)
    assert len(set(drawn)) == 8, drawn               # eight different starts
    assert drawn == starts(2.0)                      # the same seed draws the same ones
    assert drawn != starts(2.0, seed=4)
    with pytest.raises(Exception, match="vec_env.random_starts"):
        starts(-1.0)


def test_random_starts_train_and_are_recorded(tmp_path, cache):
    import json

    from wdt_train.train import paths_for, train

    cfg = _cfg(tmp_path, cache, random_starts=2.0, max_updates_total=2)
    train(cfg, log=lambda m: None)
    assert json.loads(paths_for(cfg.out)["config"].read_text())["config"]["random_starts"] == 2.0


def test_a_blurred_snr_ascent_is_the_target_of_the_ascent_error(cache):
    import math

    import numpy as np

    from wdt_train import envs as envs_mod
    from wdt_train.curriculum import parse_tasks
    from wdt_train.rewards import ASCENT_ERROR, ASCENT_MASK, AOA_ERROR

    task = parse_tasks("A3", MAPS)[0]  # both ascents are defined at its start cell
    field = envs_mod.load_field(str(task.map_file), task.target_id, cache)
    ox, oy, cell, _, _ = field.grid

    def first_step(blur):
        env = envs_mod.TaskEnv([task], 1, seed=3, field_cache=cache, snr_ascent_blur_m=blur)
        x, y, phi = env.true_pose(0)
        ing, _, _ = env.step(np.zeros(1, np.float32))  # relative heading 0: Omega_hat = phi
        return ing[0], phi, (int((y - oy) / cell), int((x - ox) / cell))

    for blur, nu_grid in ((0.0, field.snr_ascent()), (2.0, field.with_blurred_ascent(2.0).snr_ascent())):
        ing, phi, (iy, ix) = first_step(blur)
        nu = float(nu_grid[iy, ix])
        assert not math.isnan(nu) and ing[ASCENT_MASK] == 1.0
        e = math.remainder(phi - nu, 2 * math.pi)
        assert ing[ASCENT_ERROR] == pytest.approx(e * e, abs=1e-5)
    plain, _, _ = first_step(0.0)
    blurred, _, _ = first_step(2.0)
    assert plain[AOA_ERROR] == blurred[AOA_ERROR]  # only nu_t changes
    assert plain[ASCENT_ERROR] != blurred[ASCENT_ERROR]


def test_the_snr_ascent_blur_and_distance_cost_are_recorded_and_checked_on_resume(tmp_path, cache):
    import json

    from wdt_train.train import paths_for, train

    cfg = _cfg(tmp_path, cache, snr_ascent_blur_m=2.0, distance_cost="euclid", max_updates_total=2,
               regime="multitask", updates=4, stage_updates=2)
    train(cfg, log=lambda m: None)
    recorded = json.loads(paths_for(cfg.out)["config"].read_text())["config"]
    assert recorded["snr_ascent_blur_m"] == 2.0 and recorded["distance_cost"] == "euclid"
    with pytest.raises(ValueError, match="snr_ascent_blur_m"):
        train(_cfg(tmp_path, cache, snr_ascent_blur_m=1.0, distance_cost="euclid", max_updates_total=4,
                   regime="multitask", updates=4, stage_updates=2), log=lambda m: None, resume=True)
    with pytest.raises(ValueError, match="distance_cost"):
        train(_cfg(tmp_path, cache, snr_ascent_blur_m=2.0, max_updates_total=4, regime="multitask", updates=4,
                   stage_updates=2), log=lambda m: None, resume=True)
