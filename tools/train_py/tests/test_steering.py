"""wdt_train.steering against a hand-made explain.csv: which AoA each decision saw, how far it
turned, and the per-link-state summary computed by hand."""
from __future__ import annotations

import math

import pytest

from wdt_train import steering

HEADER = "step,command,decision,action,mode,aoa1_rad,link_state\n"


def _rows(lines):
    import csv
    import io

    return list(csv.DictReader(io.StringIO(HEADER + "".join(lines))))


def test_decisions_pair_the_previous_observation_with_the_turn(tmp_path):
    d20, d30 = math.radians(20), math.radians(-30)
    rows = _rows([
        # decision 1: skipped (no observation before it)
        "1,1,1,L,policy,0.5,0\n", f"2,1,1,F,policy,{d20},0\n",
        # decision 2 saw AoA 20 deg (row 2) in LOS: turned L L F = +20 deg
        "3,2,1,L,policy,0.1,0\n", "4,2,1,L,policy,0.1,0\n", f"5,2,1,F,policy,{d30},1\n",
        # decision 3 saw -30 deg in 1-NLOS: turned R F = -10 deg
        "6,3,1,R,policy,,1\n", "7,3,1,F,policy,,2\n",
        # decision 4 saw no path (row 7's empty AoA): skipped
        "8,4,1,L,policy,0.0,2\n",
    ])
    got = steering.decisions(rows)
    assert [(round(a, 9), t, l) for a, t, l in got] == [(20.0, 20.0, 0), (-30.0, -10.0, 1)]
    s = steering.summarise(got + [(0.0, 10.0, 0), (5.0, -10.0, 0)])
    los = s["LOS"]
    assert los["n"] == 3
    # (20, 20), (0, 10), (5, -10): mean |turn - AoA| = (0 + 10 + 15) / 3
    assert los["mean_abs_error"] == pytest.approx(25.0 / 3)
    # least squares: mean a = 25/3, mean t = 20/3; sxy / sxx
    ma, mt = 25 / 3, 20 / 3
    sxy = sum((a - ma) * (t - mt) for a, t in ((20, 20), (0, 10), (5, -10)))
    sxx = sum((a - ma) ** 2 for a in (20, 0, 5))
    assert los["slope"] == pytest.approx(sxy / sxx)
    assert los["straight_n"] == 2 and los["straight_mean_abs_turn"] == pytest.approx(10.0)
    assert "2+-NLOS" not in s


def test_main_reads_folders_and_names_bad_files(tmp_path, capsys):
    (tmp_path / "a").mkdir()
    (tmp_path / "a" / "explain.csv").write_text(HEADER + "1,1,1,F,policy,0.0,0\n2,2,1,L,policy,0.0,0\n")
    assert steering.main([str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "1 episodes, 1 decisions" in out and "| LOS | 1 |" in out
    (tmp_path / "b.csv").write_text("x,y\n1,2\n")
    with pytest.raises(SystemExit, match="b.csv: not a wdt_bench --explain file"):
        steering.main([str(tmp_path / "b.csv")])
    with pytest.raises(SystemExit, match="no such file"):
        steering.main([str(tmp_path / "missing")])
