"""Learning curves from multitask task logs: the series against a hand-computed log, bad rows."""
import numpy as np
import pytest

from wdt_train import curves

HEADER = "task_pos,task,map,target,category,episodes,successes,solved,decisions,primitives,updates,seconds,total_episodes,last10_rate\n"


def write_log(path, rows):
    path.write_text(HEADER + "".join(f"{i},mix{i},mix,0,mix,{e},{s},0,{d},0,50,1.0,0,0.5\n"
                                     for i, (e, s, d) in enumerate(rows, start=1)))
    return path


def test_curve_is_successes_over_episodes_at_cumulative_decisions(tmp_path):
    log = write_log(tmp_path / "a.tasks.csv", [(200, 50, 25600), (100, 60, 25600), (250, 200, 25600)])
    d, r = curves.read_curve(log)
    assert d.tolist() == [25600, 51200, 76800]
    np.testing.assert_allclose(r, [0.25, 0.6, 0.8])
    np.testing.assert_allclose(curves.moving_mean(r, 2), [0.25, 0.425, 0.7])


def test_plot_writes_a_png(tmp_path):
    log = write_log(tmp_path / "a.tasks.csv", [(200, 50, 25600), (100, 60, 25600)])
    out = curves.plot(curves.parse_runs([f"pirl={log}"]), tmp_path / "c.png", window=1)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_bad_input_names_the_file(tmp_path):
    bad = tmp_path / "bad.tasks.csv"
    bad.write_text(HEADER + "1,mix1,mix,0,mix,many,1,0,25600,0,50,1.0,0,0.5\n")
    with pytest.raises(ValueError, match=r"bad.tasks.csv:2: not a training task row"):
        curves.read_curve(bad)
    empty = tmp_path / "empty.tasks.csv"
    empty.write_text(HEADER)
    with pytest.raises(ValueError, match="empty.tasks.csv: no stage rows"):
        curves.read_curve(empty)
    with pytest.raises(ValueError, match="expected LABEL=PATH"):
        curves.parse_runs(["just-a-path.csv"])
