"""The policy's map input (group local_map, include/wdt/sim/local_map.hpp): the egocentric crop of
a hand-made map at a known pose, cell by cell, and the VecEnv's local_map rows against the crop of
the env's own projected map at its pose estimate."""
import math

import numpy as np
import pytest

wdt = pytest.importorskip("wdt")
from wdt_train import contract  # noqa: E402

S = wdt.LOCAL_MAP_CELLS
D = wdt.LOCAL_MAP_CELL


def hand_map():
    """40 x 40 cells of 0.25 m from (0, 0): one obstacle cell (ix 20, iy 30), one explored free cell
    (ix 24, iy 20), one explored cell of probability exactly 0.5 (ix 10, iy 20: free, the planner's
    rule is > 0.5), the rest unexplored."""
    m = np.zeros((2, 40, 40), np.float32)
    m[0, 30, 20], m[1, 30, 20] = 0.9, 1.0
    m[0, 20, 24], m[1, 20, 24] = 0.2, 1.0
    m[0, 20, 10], m[1, 20, 10] = 0.5, 1.0
    return m


def test_contract_shape_and_fields():
    assert wdt.OBS_SHAPES["local_map"] == (2, S, S) and wdt.OBS_GROUPS["local_map"] == 2 * S * S
    assert (S, D) == (32, 0.25)
    assert contract.OBS_LAYOUT["occupied"] == ("local_map", slice(0, S * S, 1))
    assert contract.OBS_LAYOUT["free"] == ("local_map", slice(S * S, 2 * S * S, 1))
    assert contract.REQUIRED_GROUPS == ("wireless", "mask", "total_snr", "pose", "prev")


def test_crop_facing_plus_y_reads_the_hand_checked_cells():
    # Robot at (5, 5) facing +y: ahead = +y, left = -x. Crop cell (i, j) centre: ahead (15.5 - i) d,
    # left (15.5 - j) d. Obstacle cell x in [5, 5.25), y in [7.5, 7.75): left -0.125 -> j 16,
    # ahead 2.625 -> i 5. Free cell x in [6, 6.25), y in [5, 5.25): left -1.125 -> j 20, ahead
    # 0.125 -> i 15. The p = 0.5 cell x in [2.5, 2.75), y in [5, 5.25): left 2.375 -> j 6, i 15.
    crop = wdt.local_map(hand_map(), 0.0, 0.0, 0.25, 5.0, 5.0, math.pi / 2)
    assert crop.shape == (2, S, S) and crop.dtype == np.float32
    occupied, free = crop
    assert occupied[5, 16] == 1.0 and free[5, 16] == 0.0
    assert free[15, 20] == 1.0 and occupied[15, 20] == 0.0
    assert free[15, 6] == 1.0 and occupied[15, 6] == 0.0
    # Nothing else is known: unexplored cells read 0 in both channels.
    assert occupied.sum() == 1.0 and free.sum() == 2.0


def test_crop_turns_with_the_heading_and_is_blank_off_the_map():
    m = hand_map()
    # Facing -x from (5, 5): ahead = -x, left = -y. The free cell (centre 6.125, 5.125) lies
    # behind: ahead -1.125 -> i 20, left -0.125 -> j 16.
    crop = wdt.local_map(m, 0.0, 0.0, 0.25, 5.0, 5.0, math.pi)
    assert crop[1, 20, 16] == 1.0 and crop[1].sum() == 2.0
    # Obstacle (5.125, 7.625) from (5, 5) facing -x: ahead -0.125 -> i 16, left -2.625 -> j 26.
    assert crop[0, 16, 26] == 1.0 and crop[0].sum() == 1.0
    # Far off the map: every crop cell falls outside, all unknown.
    assert wdt.local_map(m, 0.0, 0.0, 0.25, 100.0, 100.0, 0.3).sum() == 0.0


def test_bad_map_shape_is_an_error_naming_the_argument():
    with pytest.raises(wdt.WdtError, match="map: expected float32 \\[2, H, W\\]"):
        wdt.local_map(np.zeros((3, 4, 4), np.float32), 0.0, 0.0, 0.25, 0.0, 0.0, 0.0)


def test_vec_env_local_map_is_the_crop_of_its_own_map_at_the_estimate(room):
    plan, field = room
    env = wdt.VecEnv([wdt.Task(plan, field, 0)], 2, wdt.SimConfig(), seed=5)
    rng = np.random.default_rng(3)
    seen_obstacle = False
    for _ in range(6):
        env.step_heading(rng.uniform(-math.pi, math.pi, 2).astype(np.float32))
        for i in range(2):
            ox, oy, cell = env.map_origin(i)
            x, y, phi = env.estimated_pose(i)
            want = wdt.local_map(np.ascontiguousarray(env.map[i]), ox, oy, cell, x, y, phi)
            np.testing.assert_array_equal(env.local_map[i], want)
            seen_obstacle |= bool(env.local_map[i][0].sum() > 0)
    assert seen_obstacle, "the room's walls should show in the crop within a few decisions"
    # Mapping off: the group is there and all unknown.
    cfg = wdt.SimConfig()
    cfg.mapping = False
    off = wdt.VecEnv([wdt.Task(plan, field, 0)], 1, cfg, seed=5)
    off.step_heading(np.zeros(1, np.float32))
    assert off.local_map.shape == (1, 2, S, S) and off.local_map.sum() == 0.0
