"""The C++ observation / reward / heading contract as the Python side sees it: every name and
offset of the bindings against the arrays the C++ VecEnv writes, the trainer's views of one
scripted step, the decision-heading mapping, the step sizes, and the map targets read by the C++
map reader (no YAML regex)."""
import math
import pathlib

import numpy as np
import pytest

wdt = pytest.importorskip("wdt")
from wdt_train import contract, envs, policy, rewards  # noqa: E402
from wdt_train.classifier import GROUPS as CLASSIFIER_GROUPS  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[3]
ROOM = ROOT / "tests" / "data" / "scene" / "room.yaml"



def quiet_config():
    c = wdt.SimConfig()
    c.actuation = wdt.MotionNoise(0.0, 0.0, 0.0)
    c.odometry = wdt.MotionNoise(0.0, 0.0, 0.0)
    n = wdt.WirelessNoise()
    n.snr_db, n.angle_los, n.angle_nlos = 0.0, 0.0, 0.0
    c.wireless = n
    return c


def test_groups_fields_and_columns_match_the_arrays(room):
    plan, field = room
    env = wdt.VecEnv([wdt.Task(plan, field, 0)], 3, wdt.SimConfig(), seed=2)
    # Every group: the VecEnv array of that name, [N, size] ([N] for one feature).
    for g, size in wdt.OBS_GROUPS.items():
        a = env.observation(g)
        assert a.shape == (3, *wdt.OBS_SHAPES[g]) if size > 1 else a.shape == (3,), g
        assert np.shares_memory(a, getattr(env, g))
    # The fields tile each group exactly once, and the trainer's copies are the bindings'.
    for g, size in wdt.OBS_GROUPS.items():
        cover = np.zeros(size, int)
        for name, (group, sl) in wdt.OBS_LAYOUT.items():
            if group == g:
                cover[sl] += 1
        assert np.all(cover == 1), g
    assert contract.OBS_GROUPS == dict(wdt.OBS_GROUPS) and policy.OBS_GROUPS is contract.OBS_GROUPS
    assert list(CLASSIFIER_GROUPS) == list(wdt.OBS_GROUPS)[:3]
    # Reward columns: one per column of the array, in REWARD_COLUMNS order.
    assert env.reward.shape[1] == len(wdt.ING) == len(wdt.REWARD_COLUMNS) == rewards.REWARD_COLUMNS
    assert [wdt.ING[n] for n in wdt.REWARD_COLUMNS] == list(range(len(wdt.ING)))
    assert rewards.PRIMITIVES == wdt.ING["primitives"] and rewards.DIST_GEODESIC == wdt.ING["dist_geodesic"]
    assert wdt.NO_ACTION == -1


def test_one_scripted_step_reads_back_through_the_named_fields(room, tmp_path):
    """The trainer's views index what the C++ side wrote: after one noise-free forward, each named
    field equals the value recomputed from the true pose and the traced channel."""
    plan, field = room
    ref = envs.TaskRef(ROOM, "room", 1)
    env = envs.TaskEnv([ref], 1, seed=4, field_cache=str(tmp_path), config=quiet_config())
    # TaskEnv traces its own field with the default tracer; compare against that field.
    task_field = envs.load_field(str(ROOM), 1, str(tmp_path))
    e = env.env
    obs0 = env.obs()
    assert contract.field(obs0, "last_action")[0, 0] == wdt.NO_ACTION
    e.step(np.array([0], np.int32))  # one forward
    obs = env.obs()
    x, y, phi = e.true_pose(0)
    sx, sy, sphi = plan.start
    # pose: the estimate relative to the start, noise off = the true motion in the start frame.
    dx, dy = x - sx, y - sy
    assert contract.field(obs, "x")[0, 0] == pytest.approx(math.cos(sphi) * dx + math.sin(sphi) * dy, abs=1e-5)
    assert contract.field(obs, "y")[0, 0] == pytest.approx(-math.sin(sphi) * dx + math.cos(sphi) * dy, abs=1e-5)
    assert contract.field(obs, "phi")[0, 0] == pytest.approx(0.0, abs=1e-6)
    assert contract.field(obs, "last_action")[0, 0] == 0.0  # F
    # wireless: the channel at the true cell, AoA rotated into the robot's frame.
    ox, oy, cell, _, _ = task_field.grid
    ch = task_field.channel(int((x - ox) // cell), int((y - oy) // cell))
    paths = ch["paths"]
    n = len(paths)
    assert n >= 1
    snr, aoa, aod = (np.array([p[k] for p in paths], np.float32) for k in ("snr_db", "aoa", "aod"))
    rel = np.mod(aoa - phi + np.pi, 2 * np.pi) - np.pi
    np.testing.assert_allclose(contract.field(obs, "snr")[0, :n], snr, atol=1e-4)
    np.testing.assert_allclose(contract.field(obs, "aod")[0, :n], aod, atol=1e-5)
    np.testing.assert_allclose(np.cos(contract.field(obs, "aoa")[0, :n] - rel), 1.0, atol=1e-8)
    assert np.all(contract.field(obs, "valid")[0, :n] == 1) and np.all(contract.field(obs, "valid")[0, n:] == 0)
    assert contract.field(obs, "total_snr")[0, 0] == pytest.approx(ch["total_snr_db"], abs=1e-4)
    # bearings: the unit vectors of the angles above (0, 0 for an undetected path).
    np.testing.assert_allclose(contract.field(obs, "aoa_cos")[0, :n], np.cos(rel), atol=1e-5)
    np.testing.assert_allclose(contract.field(obs, "aoa_sin")[0, :n], np.sin(rel), atol=1e-5)
    np.testing.assert_allclose(contract.field(obs, "aod_sin")[0, :n], np.sin(aod), atol=1e-5)
    assert np.all(contract.field(obs, "aoa_cos")[0, n:] == 0) and np.all(contract.field(obs, "aod_cos")[0, n:] == 0)
    np.testing.assert_allclose(contract.field(obs, "phi_unit")[0], [1.0, 0.0], atol=1e-6)
    # The trainer's restatement (for observations made up in Python) equals what the C++ wrote.
    np.testing.assert_allclose(contract.with_bearings(obs)["bearings"], obs["bearings"], atol=1e-6)
    # The reward row by name: one primitive, no collision, the Euclidean progress.
    ing = np.array(e.reward)
    tx, ty = plan.targets[0][1], plan.targets[0][2]
    d0, d1 = math.hypot(sx - tx, sy - ty), math.hypot(x - tx, y - ty)
    assert ing[0, wdt.ING["primitives"]] == 1 and ing[0, wdt.ING["collision"]] == 0
    assert ing[0, wdt.ING["dist_euclid"]] == pytest.approx(d0 - d1, abs=1e-5)
    e.step(np.array([1], np.int32))  # a left turn: phi and last action change
    obs = env.obs()
    np.testing.assert_allclose(contract.with_bearings(obs)["bearings"], obs["bearings"], atol=1e-6)
    assert contract.with_bearings(obs)["bearings"].dtype == np.float32  # the model's float type
    import torch
    t = {g: torch.as_tensor(np.asarray(a)) for g, a in obs.items()}
    np.testing.assert_allclose(contract.with_bearings(t)["bearings"].numpy(), obs["bearings"], atol=1e-6)


def test_heading_of_bin_is_the_cpp_mapping(room):
    k = np.arange(24)
    h = wdt.heading_of_bin(k, 24)
    assert h.dtype == np.float32 and h.shape == (24,)
    np.testing.assert_array_equal(policy.heading_of_bin(k), h)
    assert h[12] == np.float32(math.pi) and h[12] > 0  # +pi, as the C++ navigator sends it
    np.testing.assert_allclose(np.cos(h - 2 * np.pi * k / 24), 1.0, atol=1e-12)
    with pytest.raises(wdt.WdtError, match="outside 0..23"):
        wdt.heading_of_bin(np.array([24]), 24)
    # prev reads the mapped heading back exactly.
    plan, field = room
    env = wdt.VecEnv([wdt.Task(plan, field, 0)], 1, quiet_config(), seed=1)
    env.step_heading(policy.heading_of_bin(np.array([12])))
    assert env.prev[0, wdt.OBS_LAYOUT["last_heading"][1]][0] == np.float32(math.pi)


def test_normalisation_is_unchanged_by_the_layout():
    """The shipped models and fixtures were exported with these scales: defining the layout once
    must not change a single value."""
    norm = policy.default_normalisation()
    inv_pi = np.float32(1 / math.pi)
    np.testing.assert_array_equal(norm["wireless"][1], np.array([1 / math.pi] * 10 + [1 / 50] * 5, np.float32))
    np.testing.assert_array_equal(norm["pose"][1], np.array([0.1, 0.1, inv_pi], np.float32))
    np.testing.assert_array_equal(norm["prev"][1], np.array([0.5, inv_pi], np.float32))
    np.testing.assert_array_equal(norm["total_snr"][1], np.array([1 / 50], np.float32))
    assert all(np.all(off == 0) for off, _ in norm.values())


def test_step_sizes_are_config_and_refused_off_the_lattice(room):
    plan, field = room
    c = wdt.SimConfig()
    assert c.forward_step == wdt.FORWARD_STEP == 0.25 and c.turn_step == pytest.approx(math.radians(10))
    c.turn_step = math.radians(7.0)
    with pytest.raises(wdt.WdtError, match="sim.turn_step: must divide 360 deg"):
        wdt.VecEnv([wdt.Task(plan, field, 0)], 1, c)
    c.turn_step = math.radians(15.0)
    c.odometry = wdt.MotionNoise(0.0, 0.0, 0.0)  # pose is the odometry estimate
    env = wdt.VecEnv([wdt.Task(plan, field, 0)], 1, c)
    env.step(np.array([1], np.int32))  # one left turn of 15 deg
    assert env.pose[0, wdt.OBS_LAYOUT["phi"][1]][0] == pytest.approx(math.radians(15.0), abs=1e-6)


def test_map_targets_come_from_the_cpp_reader():
    spec = wdt.load_map_spec(str(ROOM))
    assert spec["name"] == "room" and [t[0] for t in spec["targets"]] == [1, 2]
    assert envs.read_target_ids(ROOM) == [1, 2]
    assert envs.read_target_categories(ROOM) == {1: "los", 2: "candidate"}
    with pytest.raises(wdt.WdtError, match="map file not found"):
        envs.read_target_ids(ROOT / "no_such_map.yaml")
    assert not hasattr(envs, "_TARGET_RE")
