"""Fig. 6 tooling (wdt_train.interpret): the input-gradient code against closed forms on hand-made
models, the deterministic choice of positions on a hand-made link-state grid, the .wdtm loader
against the checkpoint's network, and a tiny end-to-end run over the native simulator (skipped
without wdt._native)."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import torch

from wdt_train import interpret
from wdt_train.policy import HEADING_BINS, GruActorCritic, export_policy

ROOT = Path(__file__).resolve().parents[3]


class Aoa1Only(torch.nn.Module):
    """logits_k = c_k * aoa_1 (raw rad): only AoA_1 matters."""

    hidden_size = 1

    def __init__(self):
        super().__init__()
        self.c = torch.linspace(-1.0, 2.0, HEADING_BINS)

    def forward(self, obs, h):
        return self.c * obs["wireless"][:, :1], None, h


def _obs(b, rng):
    return interpret.first_decision_obs(rng.normal(size=(b, 15)).astype(np.float32),
                                        np.ones((b, 5), np.float32), rng.normal(size=(b,)).astype(np.float32))


def test_gradient_only_aoa1_and_closed_form():
    rng = np.random.default_rng(3)
    obs = _obs(7, rng)
    net = Aoa1Only()
    actions = torch.tensor([0, 5, 23, 11, 11, 2, 17])
    g = interpret.input_gradients(net, obs, actions)
    assert g.shape == (7, 16)
    assert np.all(g[:, 1:] == 0.0)
    # d/dx log softmax(c x)_a = c_a - sum_j p_j c_j
    x = obs["wireless"][:, 0].numpy().astype(np.float64)
    c = net.c.numpy().astype(np.float64)
    z = np.outer(x, c)
    p = np.exp(z - z.max(1, keepdims=True))
    p /= p.sum(1, keepdims=True)
    want = np.abs(c[actions.numpy()] - p @ c)
    np.testing.assert_allclose(g[:, 0], want, rtol=1e-5, atol=1e-7)
    # Normalised-input gradient: raw gradient / scale.
    scales = np.full(16, 0.5)
    np.testing.assert_allclose(interpret.input_gradients(net, obs, actions, scales)[:, 0], want / 0.5, rtol=1e-5)


def test_gradient_of_gru_policy_with_one_live_input():
    torch.manual_seed(0)
    net = GruActorCritic(mlp=[8], hidden=6)
    with torch.no_grad():
        w = net.mlp[0].weight
        keep = w[:, 10].clone()  # input column 10 = SNR_1
        w.zero_()
        w[:, 10] = keep
        net.actor.weight.normal_()
    rng = np.random.default_rng(1)
    obs = _obs(5, rng)
    g = interpret.input_gradients(net, obs, torch.tensor([1, 2, 3, 4, 5]))
    assert np.all(g[:, np.arange(16) != 10] == 0.0)
    assert np.all(g[:, 10] > 0.0)
    # Finite difference on SNR_1 (raw dB) for sample 0.
    def logp(v):
        o = {k: t[:1].clone() for k, t in obs.items()}
        o["wireless"][0, 10] = v
        with torch.no_grad():
            return float(torch.log_softmax(net(o, net.initial_state(1))[0], -1)[0, 1])
    v0 = float(obs["wireless"][0, 10])
    fd = (logp(v0 + 1e-2) - logp(v0 - 1e-2)) / 2e-2
    assert abs(abs(fd) - g[0, 10]) < 1e-3 * max(1.0, abs(fd))


def test_pick_positions_deepest_cell_per_state():
    link = np.full((9, 12), -1, np.int8)
    link[1:8, 1:6] = 0      # a 7x5 LOS block: deepest cell its centre (3, 4) at depth 3
    link[1:4, 6:11] = 1     # a 3x5 1-NLOS strip: depth 2 along its middle row, tie broken by centroid
    link[4:8, 6:11] = 2
    ascent = np.full(link.shape, np.nan, np.float32)
    ascent[4:8, 6:11] = 0.3
    ascent[5, 8] = np.nan   # an undefined nu_t is not a 2+-NLOS pick
    p = interpret.pick_positions(link, ascent)
    assert p[0] == (3, 4, 3)
    assert p[1] == (8, 2, 2)
    assert p[2][2] == 1 and (p[2][0], p[2][1]) != (8, 5)  # the hole leaves no interior cell
    assert np.isfinite(ascent[p[2][1], p[2][0]]) and link[p[2][1], p[2][0]] == 2
    assert 2 not in interpret.pick_positions(link, np.full(link.shape, np.nan, np.float32))
    ex = np.zeros(link.shape, bool)
    ex[4, 3] = True         # excluding the LOS centre moves the pick off it, depth drops to 2
    q = interpret.pick_positions(link, ascent, exclude=ex)[0]
    assert q[2] == 2 and (q[0], q[1]) != (3, 4) and not ex[q[1], q[0]]


def test_load_policy_wdtm_equals_checkpoint(tmp_path):
    torch.manual_seed(2)
    net = GruActorCritic(mlp=[16], hidden=5)
    cfg = {"mlp": [16], "hidden": 5, "activation": "tanh", "policy": "pirl"}
    torch.save({"net": net.state_dict(), "config": cfg}, tmp_path / "m.ckpt.pt")
    export_policy(net, tmp_path / "m.wdtm", "pirl", cfg)
    a, _ = interpret.load_policy(tmp_path / "m.ckpt.pt")
    b, bcfg = interpret.load_policy(tmp_path / "m.wdtm")
    assert bcfg["hidden"] == 5
    obs = _obs(4, np.random.default_rng(0))
    with torch.no_grad():
        la = a(obs, a.initial_state(4))[0]
        lb = b(obs, b.initial_state(4))[0]
        ln = net(obs, net.initial_state(4))[0]
    torch.testing.assert_close(la, ln)
    torch.testing.assert_close(lb, ln)


def test_wrap():
    np.testing.assert_allclose(interpret.wrap([math.pi, -math.pi, 3 * math.pi / 2, 0.1]),
                               [-math.pi, -math.pi, -math.pi / 2, 0.1])


try:
    from wdt import _native as native

    if not hasattr(native, "observe_wireless"):
        raise ImportError("wdt._native has no observe_wireless (rebuild wdt_python)")
except ImportError as exc:
    native, REASON = None, f"wdt._native not importable with observe_wireless ({exc})"
else:
    REASON = ""


@pytest.fixture(scope="module")
def field_cache(tmp_path_factory):
    """Fields traced by these tests go to a temporary folder, never into the work tree."""
    return str(tmp_path_factory.mktemp("fields"))


@pytest.mark.skipif(native is None, reason=REASON or "no native")
def test_observe_wireless_noise_statistics(field_cache):
    """The binding draws the C++ noise model: at a LOS cell, AoA_1 spread 2 deg, SNR spread 1 dB."""
    plan = native.load_floor_plan(str(ROOT / "maps" / "A.yaml"))
    field = native.load_or_trace_field(plan, 0, field_cache)
    link = np.asarray(field.link_state())
    ys, xs = np.nonzero(link == 0)
    ix, iy = int(xs[len(xs) // 2]), int(ys[len(ys) // 2])
    ox, oy, cell, _, _ = field.grid
    ch = field.channel(ix, iy)
    assert ch["link_state"] == 0 and ch["paths"][0]["interactions"] == 0 and ch["paths"][0]["sequence"] == []
    phi = 0.7
    f, m, t = native.observe_wireless(field, ox + (ix + 0.5) * cell, oy + (iy + 0.5) * cell, phi,
                                      native.WirelessNoise(), 5, 4000)
    assert f.shape == (4000, 15) and m.shape == (4000, 5) and t.shape == (4000,)
    d = interpret.wrap(f[:, 0] - (ch["paths"][0]["aoa"] - phi))
    assert abs(np.degrees(d.std()) - 2.0) < 0.15 and abs(np.degrees(d.mean())) < 0.15
    s = f[:, 10] - ch["paths"][0]["snr_db"]
    assert abs(s.std() - 1.0) < 0.06
    assert abs(t.mean() - ch["total_snr_db"]) < 0.06


@pytest.mark.skipif(native is None or not (ROOT / "maps" / "A.yaml").exists(), reason=REASON or "maps/A.yaml missing")
def test_interpret_tiny_end_to_end(tmp_path, field_cache):
    torch.manual_seed(4)
    net = GruActorCritic(mlp=[8], hidden=4)
    cfg = {"mlp": [8], "hidden": 4, "activation": "tanh", "policy": "pirl"}
    torch.save({"net": net.state_dict(), "config": cfg}, tmp_path / "m.ckpt.pt")
    plan = native.load_floor_plan(str(ROOT / "maps" / "A.yaml"))
    target = None
    for tid, *_ in plan.targets:  # the first target whose field has all three states
        f = native.load_or_trace_field(plan, interpret_target_index(plan, tid), field_cache)
        if set(interpret.pick_positions(np.asarray(f.link_state()), np.asarray(f.snr_ascent()))) == {0, 1, 2}:
            target = int(tid)
            break
    if target is None:
        pytest.skip("no target of map A has all three link states")
    s = interpret.run(tmp_path / "m.ckpt.pt", ROOT / "maps" / "A.yaml", target, tmp_path / "out",
                      field_cache=field_cache, samples=20)
    out = tmp_path / "out"
    names = ["fig6a_los.png", "fig6b_nlos1.png", "fig6c_nlos2.png",
             "fig6d_los_grad.png", "fig6e_nlos1_grad.png", "fig6f_nlos2_grad.png", "fig6.json"]
    for n in names:
        assert (out / n).stat().st_size > 0, n
    js = json.loads((out / "fig6.json").read_text())
    assert js == json.loads(json.dumps(s))
    assert [p["link_state"] for p in js["positions"]] == ["LOS", "1-NLOS", "2+-NLOS"]
    for p in js["positions"]:
        assert 0.0 <= p["mean_dev_from_aoa_deg"]["sampled"] <= 180.0
        assert p["most_sensitive_feature"] in interpret.FEATURES
    assert js["positions"][2]["nu_t_world_deg"] is not None
    assert all(p["tx_distance_m"] >= 3.0 for p in js["positions"])


def interpret_target_index(plan, tid):
    from wdt_train.envs import target_index

    return target_index(plan, int(tid))
