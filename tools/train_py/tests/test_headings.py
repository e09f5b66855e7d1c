"""wdt_train.headings: the greedy heading count of a policy and the follow-the-AoA probe of the
decision step, on the test room."""
from __future__ import annotations

import pytest
import torch

wdt = pytest.importorskip("wdt")
from conftest import ROOM  # noqa: E402
from wdt_train import envs, headings  # noqa: E402
from wdt_train.policy import GruActorCritic, policy_groups  # noqa: E402


def test_policy_headings_counts_the_bin_the_policy_picks(tmp_path):
    # A policy whose logits favour bin 3 (45 deg left) whatever it sees.
    net = GruActorCritic(groups=policy_groups(True))
    with torch.no_grad():
        net.actor.weight.zero_()
        net.actor.bias.zero_()
        net.actor.bias[3] = 10.0
    ref = envs.TaskRef(ROOM, "room", 1)
    every, straight = headings.policy_headings(net, [ref], str(tmp_path), decisions=6, horizon=200)
    assert every == {45: sum(every.values())} and 1 <= sum(every.values()) <= 6
    assert set(straight) <= {45}


def test_follow_aoa_reports_each_decision(tmp_path):
    ref = envs.TaskRef(ROOM, "room", 1)
    rows = headings.follow_aoa(ref, str(tmp_path), decisions=4, horizon=200)
    assert 1 <= len(rows) <= 4
    for prims, progress, blocked in rows:
        assert prims >= 1 and (not blocked or prims == 1)
    # Target 1 of the room is in sight of the start: walking along the AoA gets closer.
    assert sum(r[1] for r in rows) > 0.2
