"""Curriculum order and stop rule, task-spec parsing, the Fig. 4 plot from two task logs."""
from __future__ import annotations

import csv
import pathlib

import pytest

ROOM_MESH = pathlib.Path(__file__).resolve().parents[3] / "tests" / "data" / "scene" / "room.obj"

from wdt_train import fig4
from wdt_train.curriculum import SuccessWindow, expand_maps, parse_tasks


def test_stop_rule_needs_more_than_six_of_the_last_ten():
    w = SuccessWindow()
    for s in [0] * 4 + [1] * 5:
        w.add(s)
    assert not w.solved  # only 9 episodes so far
    w.add(1)
    assert not w.solved and w.rate == pytest.approx(0.6)  # 6 of 10 is not more than 6
    w.add(1)  # drops the oldest 0: 7 of 10
    assert w.solved and w.rate == pytest.approx(0.7)
    w.add(0)  # drops a 0, adds a 0: still 7
    assert w.solved
    w.add(0)  # drops a 0 (the last of the first four)... the window is 1 x 0, 7 x 1, 2 x 0 -> 7
    assert w.solved
    w.add(0)  # drops the last early 0: 7 x 1, 3 x 0 -> 7
    w.add(0)  # drops a 1: 6 of 10
    assert not w.solved


def test_expand_maps():
    assert expand_maps("A..O") == list("ABCDEFGHIJKLMNO")
    assert expand_maps("A..C,F, P..Q") == ["A", "B", "C", "F", "P", "Q"]
    with pytest.raises(ValueError):
        expand_maps("C..A")


def _map(path, name, ids):
    """A map file the C++ reader accepts (the fixture room's mesh), with these target ids."""
    lines = ["wdt_map: 1", f"name: {name}", f"mesh: {ROOM_MESH}", "units: m", "up_axis: z",
             "start: {x: 0.6, y: 0.6, heading_deg: 90}", "targets:"]
    lines += [f"  - {{id: {i}, x: 1.0, y: 2.0, category: {c}}}" for i, c in ids]
    path.write_text("\n".join(lines) + "\n")


def test_parse_tasks_in_curriculum_order(tmp_path):
    pytest.importorskip("wdt")  # the targets are read by the C++ map reader
    _map(tmp_path / "A.yaml", "A", [(1, "los"), (2, "nlos1"), (3, "candidate")])
    _map(tmp_path / "B.yaml", "B", [(1, "los"), (4, "nlos2")])
    tasks = parse_tasks("A..B", tmp_path)
    assert [t.name for t in tasks] == ["A1", "A2", "A3", "B1", "B4"]
    assert [t.name for t in parse_tasks("B4,A2", tmp_path)] == ["B4", "A2"]
    t = parse_tasks(f"{tmp_path / 'A.yaml'}:3", tmp_path)
    assert t[0].map_name == "A" and t[0].target_id == 3
    with pytest.raises(ValueError, match="no target with id 9"):
        parse_tasks("A9", tmp_path)
    with pytest.raises(FileNotFoundError, match="C.yaml"):
        parse_tasks("C", tmp_path)


def _log(path, episodes):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["task", "map", "target", "episodes"])
        w.writeheader()
        for (m, t), e in episodes.items():
            w.writerow({"task": f"{m}{t}", "map": m, "target": t, "episodes": e})


def test_fig4_totals_and_png(tmp_path):
    a = {(m, t): 10 * t for m in "AI" for t in range(1, 11)}
    b = {(m, t): 100 for m in "AIB" for t in range(1, 11)}
    _log(tmp_path / "p.csv", a)
    _log(tmp_path / "n.csv", b)
    rows_a, rows_b = fig4.read_task_log(tmp_path / "p.csv"), fig4.read_task_log(tmp_path / "n.csv")
    common = set(rows_a) & set(rows_b)
    # PIRL: per map LOS 10+20+30 = 60, 1-NLOS 40+50+60 = 150, 2+-NLOS 70+80+90+100 = 340; two maps
    assert list(fig4.totals(rows_a, common)) == [120, 300, 680]
    assert list(fig4.totals(rows_b, common)) == [600, 600, 800]  # map B is not common
    out = fig4.plot(tmp_path / "p.csv", tmp_path / "n.csv", tmp_path / "fig4.png")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
