"""wdt_train.shaping: the shortest path's direction, the blurred SNR gradient, and their agreement
with the AoA on the test room."""
from __future__ import annotations

import math

import numpy as np
import pytest

from wdt_train import shaping


def test_descent_points_along_the_shortest_path_in_world_azimuth():
    # An open 11 x 9 grid, distances to the cell (ix 8, iy 2); rows are +y, columns +x.
    ys, xs = np.mgrid[0:9, 0:11]
    geo = np.hypot(xs - 8, ys - 2) * 0.25
    geo[6, 1] = np.inf  # an unreachable cell has no direction
    d = shaping.descent_direction(geo)
    assert d[2, 0] == pytest.approx(0.0)  # due -x of the target: head +x
    assert d[8, 8] == pytest.approx(-math.pi / 2)  # due +y of it: head -y
    assert d[0, 10] == pytest.approx(3 * math.pi / 4)  # south-east of it: head north-west
    assert math.isnan(d[2, 8]) and math.isnan(d[6, 1])


def test_descent_goes_round_a_wall():
    # A wall column ix 5 open only at iy 0; the target is at (ix 8, iy 4). From (ix 3, iy 4) the
    # shortest way is up towards the gap, not straight at the target (+x).
    free = np.ones((5, 10), bool)
    free[1:, 5] = False
    geo = np.full(free.shape, np.inf)
    # Hand-computed 4-connected distances (unit steps) suffice for the direction.
    geo[4, 8] = 0.0
    for _ in range(60):
        for iy in range(5):
            for ix in range(10):
                if free[iy, ix]:
                    for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                        jx, jy = ix + dx, iy + dy
                        if 0 <= jx < 10 and 0 <= jy < 5 and free[jy, jx]:
                            geo[iy, ix] = min(geo[iy, ix], geo[jy, jx] + 1)
    d = shaping.descent_direction(geo)
    assert math.sin(d[4, 3]) < -0.5  # towards iy 0, the gap


def test_blurred_ascent_of_a_ramp_points_up_it_everywhere_inside():
    ys, xs = np.mgrid[0:20, 0:24]
    snr = 2.0 * ys - 1.0 * xs  # rises towards +y and -x
    valid = np.ones(snr.shape, bool)
    valid[0, 0] = False
    a = shaping.blurred_ascent(snr, valid, 1.5)
    inner = a[6:-6, 6:-6]  # beyond the kernel (3 sigma + 1) from the edges
    assert np.allclose(inner, math.atan2(2.0, -1.0), atol=1e-6)
    assert np.isnan(a[0, 0]) and np.isnan(a[:, 0]).all()  # no central difference at the edge


@pytest.fixture(scope="module")
def room_alignment(room):
    plan, field = room
    return shaping.task_alignment(plan, field, 0, stride=1, min_distance=0.5, smooth_m=(1.0,))


def test_the_room_in_los_the_aoa_and_the_straight_line_follow_the_shortest_path(room_alignment):
    # The room's target 1 is in sight of most of the room: its LOS AoA is the straight line, which
    # is the shortest path's way out of each cell up to the 45-deg steps of the grid.
    los_aoa = room_alignment[("aoa", "LOS")]
    los_line = room_alignment[("straight_line", "LOS")]
    assert len(los_aoa) > 50 and len(los_line) == len(los_aoa)
    assert los_line.mean() > 0.9
    assert los_aoa.mean() > 0.85
    assert {k[0] for k in room_alignment} == {"aoa", "snr_ascent", "snr_ascent_1m", "straight_line"}


def test_summarize_reports_every_direction_and_state_with_cells(room_alignment):
    rows = shaping.summarize([room_alignment, room_alignment])
    by = {(r[0], r[1]): r for r in rows}
    n = len(room_alignment[("aoa", "LOS")])
    name, state, cells, mean, angle = by[("aoa", "LOS")]
    assert cells == 2 * n
    assert mean == pytest.approx(float(room_alignment[("aoa", "LOS")].mean()))
    assert 0 <= angle < 35  # mean cos > 0.85 -> mostly small angles


def test_cli_prints_the_table(tmp_path, capsys):
    pytest.importorskip("wdt")
    from conftest import ROOM

    rc = shaping.main(["--tasks", f"{ROOM}:1", "--maps-dir", str(ROOM.parent), "--field-cache", str(tmp_path),
                       "--stride", "3"])
    out = capsys.readouterr().out
    assert rc == 0 and "straight_line" in out and "LOS" in out


def test_the_plans_geodesic_is_the_rewards_distance_over_the_floor(room):
    plan, field = room
    geo = plan.geodesic(0)
    free = plan.free_grid().astype(bool)
    ox, oy, cell, w, h = field.grid
    _, tx, ty, _ = plan.targets[0]
    ix, iy = int((tx - ox) / cell), int((ty - oy) / cell)
    assert geo.shape == free.shape == (h, w)
    assert geo[iy, ix] == 0.0
    assert np.isinf(geo[~free]).all()
    ys, xs = np.nonzero(np.isfinite(geo))
    euclid = np.hypot(xs - ix, ys - iy) * cell
    assert (geo[ys, xs] >= euclid - 1e-4).all()  # never shorter than the straight line
    assert np.median(geo[ys, xs] / np.maximum(euclid, cell)) < 1.1  # an open room: close to it
    with pytest.raises(Exception, match="target_index"):
        plan.geodesic(len(plan.targets))


def test_link_rises_sums_the_increases_only():
    assert shaping.link_rises([2, 2, 1, 0, 0]) == 0
    assert shaping.link_rises([0, 1, 0, 1, 2, 1]) == 3  # 0->1, 0->1, 1->2
    assert shaping.link_rises([]) == 0


def test_the_shortest_path_from_the_start_walks_the_geodesic_down_to_the_target(room):
    plan, field = room
    states = shaping.shortest_path_link_states(plan, field, 0)
    geo = plan.geodesic(0)
    ox, oy, cell, _, _ = field.grid
    sx, sy, _ = plan.start
    g0 = geo[int((sy - oy) / cell), int((sx - ox) / cell)]
    steps = len(states) - 1
    # Each step is one cell straight (cell m) or diagonal (cell sqrt 2 m) down the geodesic.
    assert g0 / (cell * math.sqrt(2)) - 1e-6 <= steps <= g0 / cell + 1e-6
    assert set(states) <= {0, 1, 2}
    assert states[-1] == 0  # the target's own cell sees the Tx


@pytest.mark.parametrize("sigma_m", [0.3, 1.0])
def test_the_native_blurred_ascent_is_the_probes(room, sigma_m):
    plan, field = room
    snr, _, valid = shaping.field_arrays(field)
    ox, oy, cell, _, _ = field.grid
    want = shaping.blurred_ascent(snr, valid, sigma_m / cell)
    got = field.with_blurred_ascent(sigma_m).snr_ascent()
    assert (np.isnan(got) == np.isnan(want)).all()
    ok = ~np.isnan(want)
    assert ok.sum() > 50
    d = np.angle(np.exp(1j * (got[ok] - want[ok])))
    assert np.abs(d).max() < 1e-4
    # The field itself keeps its 8-neighbour ascent (a copy was blurred), and the blur changes it.
    assert np.nanmax(np.abs(np.angle(np.exp(1j * (field.snr_ascent() - got))))) > 0.1
    with pytest.raises(Exception, match="snr_ascent_blur_m"):
        field.with_blurred_ascent(0.0)
