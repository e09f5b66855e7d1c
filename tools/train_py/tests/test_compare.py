"""wdt_train.compare: paired differences by hand on a made-up episodes table."""
import math

import pytest

from wdt_train import compare


def _row(method, target, seed, cat, success, npl, spl, model=0):
    return {"method": method, "map": "P", "target": str(target), "seed": str(seed), "category": str(cat),
            "success": str(success), "npl": str(npl), "spl": str(spl), "model": str(model)}


def test_pairs_by_task_and_averages_models():
    rows = [
        # pirl has two models on (P1, seed 0): success 1 and 0 -> 0.5; npl 2 and 4 -> 3
        _row("pirl", 1, 0, 0, 1, 2.0, 0.5, 0), _row("pirl", 1, 0, 0, 0, 4.0, 0.0, 1),
        _row("pirl", 1, 1, 0, 1, 1.0, 1.0, 0), _row("pirl", 1, 1, 0, 1, 1.0, 1.0, 1),
        _row("wan", 1, 0, 0, 0, 5.0, 0.0), _row("wan", 1, 1, 0, 1, 2.0, 0.5),
        _row("wan", 9, 0, 2, 1, 1.0, 1.0),  # no pirl episode on this task: not paired
    ]
    out = compare.paired(rows, "pirl")
    los = next(r for r in out if r["category"] == "LOS")
    assert los["pairs"] == 2
    # differences: success (0.5 - 0, 1 - 1) -> mean 0.25; npl (3 - 5, 1 - 2) -> mean -1.5
    assert los["success"][0] == pytest.approx(0.25) and los["npl"][0] == pytest.approx(-1.5)
    half = compare.t975(1) * math.sqrt(((0.5 - 0.25) ** 2 + (0.0 - 0.25) ** 2) / 1 / 2)
    assert los["success"][2] - los["success"][0] == pytest.approx(half)
    assert [r["category"] for r in out] == ["LOS", "all"]  # no 2+-NLOS pairs


def test_t_quantile_matches_the_tables():
    assert compare.t975(10) == pytest.approx(2.228, abs=2e-3)
    assert compare.t975(100) == pytest.approx(1.984, abs=1e-3)
