"""Bindings of the simulator: shapes, dtypes, zero-copy views, reward ingredients against values
recomputed from the true poses, determinism, errors as wdt.WdtError."""
import math
import os
import pathlib

import numpy as np
import pytest

wdt = pytest.importorskip("wdt")

ROOT = pathlib.Path(__file__).resolve().parents[3]
ROOM = ROOT / "tests" / "data" / "scene" / "room.yaml"



def noiseless():
    c = wdt.SimConfig()
    c.actuation = wdt.MotionNoise(0.0, 0.0, 0.0)
    c.odometry = wdt.MotionNoise(0.0, 0.0, 0.0)
    return c


def test_shapes_dtypes_and_views(room):
    plan, field = room
    env = wdt.VecEnv([wdt.Task(plan, field, 0)], 4, wdt.SimConfig(), seed=3, threads=2)
    assert env.wireless.shape == (4, 15) and env.wireless.dtype == np.float32
    assert env.mask.shape == (4, 5) and env.total_snr.shape == (4,)
    assert env.pose.shape == (4, 3) and env.prev.shape == (4, 2)
    assert env.reward.shape == (4, len(wdt.REWARD_COLUMNS)) and env.reward.dtype == np.float32
    assert env.done.dtype == np.uint8 and env.episode_steps.dtype == np.int32
    assert wdt.SimConfig().mapping  # mapping is on by default (docs/simulator.md): the 2 x M x M map
    assert env.map_size == 96
    off = wdt.SimConfig()
    off.mapping = False
    assert wdt.VecEnv([wdt.Task(plan, field, 0)], 1, off, seed=3).map_size == 0
    view = env.pose
    assert not view.flags.owndata  # a view over the C++ buffer
    env.step(np.zeros(4, dtype=np.int32))
    assert np.shares_memory(view, env.pose)
    assert np.all(env.prev[:, 0] == 0.0)
    assert np.all(env.mask.sum(axis=1) >= 1)  # the room's start cell sees the target


def test_reward_ingredients_match_true_poses(room):
    plan, field = room
    cfg = noiseless()
    # Dead reckoning: the scan matcher may move an exact estimate by a quantum of its search
    # (0.75 deg), and this checks the pose column against the true motion.
    cfg.localize = False
    env = wdt.VecEnv([wdt.Task(plan, field, 0)], 1, cfg, seed=1)
    tid, tx, ty, _ = plan.targets[0]
    col = {n: i for i, n in enumerate(wdt.REWARD_COLUMNS)}
    for action in [0, 0, 2, 0, 1]:
        before = env.true_pose(0)
        env.step(np.array([action], dtype=np.int32))
        after = env.true_pose(0)
        d0 = math.hypot(before[0] - tx, before[1] - ty)
        d1 = math.hypot(after[0] - tx, after[1] - ty)
        r = env.reward[0]
        assert r[col["dist_euclid"]] == pytest.approx(d0 - d1, abs=1e-5)
        assert r[col["primitives"]] == 1.0
        assert r[col["collision"]] == 0.0
        # Noise off: the estimate from the start equals the true motion.
        sx, sy, sphi = plan.start
        dx, dy = after[0] - sx, after[1] - sy
        assert env.pose[0, 0] == pytest.approx(math.cos(sphi) * dx + math.sin(sphi) * dy, abs=1e-5)
    # AoA error column equals the squared wrapped difference it documents: an F step moves along
    # the heading, so with the wireless noise off the error is the observed relative AoA squared.
    cfg = noiseless()
    quiet = wdt.WirelessNoise()
    quiet.snr_db, quiet.angle_los, quiet.angle_nlos = 0.0, 0.0, 0.0
    cfg.wireless = quiet
    env2 = wdt.VecEnv([wdt.Task(plan, field, 0)], 1, cfg, seed=1)
    rel_aoa = float(env2.wireless[0, 0])
    env2.step(np.array([0], dtype=np.int32))
    assert env2.reward[0, col["aoa_mask"]] == 1.0  # the start is 1-NLOS (the pillar hides the Tx)
    assert env2.reward[0, col["aoa_error"]] == pytest.approx(rel_aoa * rel_aoa, abs=1e-5)
    assert rel_aoa != 0.0


def test_same_seed_same_trajectory_any_threads(room):
    plan, field = room
    outs = []
    for threads in (1, 2):
        env = wdt.VecEnv([wdt.Task(plan, field, 0)], 3, wdt.SimConfig(), seed=42, threads=threads)
        rng = np.random.default_rng(0)
        acc = []
        for _ in range(50):
            env.step(rng.integers(0, 3, 3).astype(np.int32))
            acc.append(np.concatenate([env.pose.ravel(), env.wireless.ravel(), env.reward.ravel()]).copy())
        outs.append(np.stack(acc))
    assert np.array_equal(outs[0], outs[1])


def test_localize_moves_only_the_estimate(room):
    # The world's scan matcher is on by default (SimConfig.localize); it corrects the pose the
    # policy reads, never the truth: the same noise draws give the same true poses either way.
    plan, field = room
    assert wdt.SimConfig().localize and wdt.SimConfig().subgoal_lax_retry
    runs = []
    for localize in (True, False):
        cfg = wdt.SimConfig()
        cfg.localize = localize
        env = wdt.VecEnv([wdt.Task(plan, field, 0)], 1, cfg, seed=11)
        poses, truths = [], []
        for a in [1] * 18 + [0, 0] + [2] * 18:  # turns on the spot pile up heading noise
            env.step(np.array([a], dtype=np.int32))
            poses.append(env.pose[0].copy())
            truths.append(env.true_pose(0))
        runs.append((np.array(poses), np.array(truths)))
    (est_on, true_on), (est_off, true_off) = runs
    assert np.array_equal(true_on, true_off)
    assert not np.array_equal(est_on, est_off)


def test_errors_are_wdt_errors(room, tmp_path):
    plan, field = room
    with pytest.raises(wdt.WdtError):
        wdt.load_floor_plan(str(tmp_path / "missing.yaml"))
    with pytest.raises(wdt.WdtError):
        wdt.Task(plan, field, 7)
    env = wdt.VecEnv([wdt.Task(plan, field, 0)], 2)
    with pytest.raises(wdt.WdtError):
        env.step(np.array([0, 5], dtype=np.int32))
    with pytest.raises(wdt.WdtError):
        env.step(np.array([0], dtype=np.int32))
    assert issubclass(wdt.WdtError, ValueError)


def test_wrapper_decision_steps_mapping_and_image(room, tmp_path):
    plan, field = room
    cfg = wdt.SimConfig()
    cfg.mapping = True
    cfg.map_size = 32
    from wdt.gym import WdtVectorEnv

    env = WdtVectorEnv([wdt.Task(plan, field, 0)], 2, cfg, seed=5, action="heading")
    obs, _ = env.reset(seed=5)
    assert obs["map"].shape == (2, 2, 32, 32)
    assert obs["map"][:, 1].sum() > 0  # the first scan explored cells
    obs, rew, term, trunc, info = env.step(np.array([[0.0], [1.0]], dtype=np.float32))
    ing = info["ingredients"]
    assert ing.shape == (2, len(wdt.REWARD_COLUMNS)) and rew.shape == (2,)
    assert np.all(ing[:, wdt.ING["primitives"]] >= 1)
    assert term.dtype == bool and trunc.shape == (2,)
    single = env.single_action_space
    assert single.contains(np.array([0.5], np.float32)) and not single.contains(np.array([4.0], np.float32))
    rgb, det = env.env.camera(0)
    assert rgb.shape == (72, 96, 3) and rgb.dtype == np.uint8
    out = tmp_path / "episode.png"
    poses = np.array([plan.start, env.env.true_pose(0)], dtype=np.float64)
    wdt.write_episode_image(str(out), plan, field, 0, [(poses, (0, 128, 0), "true")])
    assert out.read_bytes()[1:4] == b"PNG"


def test_field_without_a_cache_folder_writes_nothing(tmp_path, monkeypatch):
    """cache_dir defaults to None: the field is traced and no file appears in the working directory
    (a default of path() once reached Python as '.' and cached there)."""
    plan = wdt.load_floor_plan(str(ROOM))
    monkeypatch.chdir(tmp_path)
    field = wdt.load_or_trace_field(plan, 0, rays=20000, max_depth=2, threads=1)
    assert field is not None
    assert list(tmp_path.iterdir()) == []
    cache = tmp_path / "cache"
    wdt.load_or_trace_field(plan, 0, cache, rays=20000, max_depth=2, threads=1)
    assert len(list(cache.glob("field_*.wdtf"))) == 1
