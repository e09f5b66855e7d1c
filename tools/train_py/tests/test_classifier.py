"""WAN's link-state classifier: the walks it learns from, its history, and the export the C++ runtime
runs (WanNavigator feeds it the same observation stream, see tests/policy/navigator_test.cpp)."""
import numpy as np
import pytest
import torch

from wdt_train import classifier as C
from wdt_train import wdtm
from wdt_train.curriculum import parse_tasks
from wdt_train.envs import native

from conftest import ROOT


@pytest.fixture(scope="module")
def streams(tmp_path_factory):
    cache = str(tmp_path_factory.mktemp("fields"))
    tasks = parse_tasks("P7", ROOT / "maps")
    return tasks, C.collect(tasks, 64, 4, seed=3, threads=1, field_cache=cache, log=lambda *_: None)


def test_streams_restart_history_at_episode_starts_and_leave_first_rows_unscored(streams):
    _, d = streams
    assert d["wireless"].shape == (16, 4, 15) and d["label"].shape == (16, 4)
    # Row 0 is every walk's first observation: it is fed but carries no label.
    assert d["start"][0].all() and not d["valid"][0].any()
    # Elsewhere a row is scored exactly when it does not start an episode.
    np.testing.assert_array_equal(d["valid"][1:], ~d["start"][1:])
    assert set(np.unique(d["label"][d["valid"]])) <= {0, 1, 2}


def test_walk_behaviour_is_seeded_and_made_of_runs():
    a, b = C.WalkBehaviour(8, 5), C.WalkBehaviour(8, 5)
    seq_a = np.stack([a.next() for _ in range(50)])
    seq_b = np.stack([b.next() for _ in range(50)])
    np.testing.assert_array_equal(seq_a, seq_b)
    assert set(np.unique(seq_a)) == {0, 1, 2}
    # Runs: consecutive actions repeat far more often than independent draws would (~0.44).
    assert np.mean(seq_a[1:] == seq_a[:-1]) > 0.7


def test_history_changes_the_decision(streams):
    # The GRU's logits at a row depend on the rows before it: the same observation after another
    # history gives other logits (a single-observation classifier would give the same).
    _, d = streams
    torch.manual_seed(0)
    m = C.LinkStateGru((8,), 8)
    x = {g: torch.as_tensor(d[g][5, :1]) for g in C.GROUPS}
    fresh, _ = m(x, torch.zeros(1, 8))
    _, h = C.stream_logits(m, {k: v[:, :1] for k, v in d.items() if k != "task"}, 0, 5, None)
    after, _ = m(x, h)
    assert not torch.allclose(fresh, after, atol=1e-4)


def test_exported_gru_equals_pytorch_on_a_walk_with_episode_restarts(streams, tmp_path):
    _, d = streams
    torch.manual_seed(1)
    m = C.LinkStateGru((16,), 12)
    out = tmp_path / "ls.wdtm"
    wdtm.export(m, out, metadata={"kind": "link_state_classifier"})
    nm = native().NnModel(str(out))
    assert dict(nm.states) == {"h": 12}
    assert [n for n, _ in nm.inputs] == list(C.GROUPS)  # WAN binds these by name
    # A restart in the middle of the stream: the state returns to zero there on both sides.
    data = {k: v.copy() for k, v in d.items()}
    data["start"][7, 2] = True
    with torch.no_grad():
        ref, _ = C.stream_logits(m, data, 0, data["label"].shape[0], None)
    state = nm.new_state(4)
    for t in range(data["label"].shape[0]):
        for c in np.flatnonzero(data["start"][t]):
            state.reset(int(c))
        got = nm.step({g: np.ascontiguousarray(data[g][t]) for g in C.GROUPS}, state)["logits"]
        np.testing.assert_allclose(got, ref[t].numpy(), atol=1e-5, rtol=0)
    pred = C.runtime_predict(str(out), data)
    np.testing.assert_array_equal(pred, ref.argmax(-1).numpy())


def test_fit_learns_the_labels_of_a_separable_stream():
    # Label = sign of the strongest path's SNR: a GRU fit on it must get it nearly right; the loss
    # is taken on the valid rows only (the unlabelled rows carry a wrong label on purpose).
    rng = np.random.default_rng(0)
    T, Cn = 24, 64
    d = {"wireless": rng.normal(0, 20, (T, Cn, 15)).astype(np.float32),
         "mask": np.ones((T, Cn, 5), np.float32), "total_snr": rng.normal(0, 10, (T, Cn, 1)).astype(np.float32)}
    d["label"] = np.where(d["wireless"][:, :, 10] > 0, 0, 2).astype(np.int64)
    d["start"] = np.zeros((T, Cn), bool)
    d["start"][0] = True
    d["valid"] = ~d["start"]
    d["label"][0] = 1
    torch.manual_seed(0)
    m = C.LinkStateGru((16,), 16)
    losses = C.fit(m, d, epochs=40, seed=0, lr=1e-2, batch=32, chunk=8)
    assert losses[-1] < 0.5 * losses[0]
    pred = C.predict(m, d)
    assert np.mean(pred[d["valid"]] == d["label"][d["valid"]]) > 0.9
    assert 1 not in set(np.unique(pred[d["valid"]]))
