"""The .wdtm exporter (wdt_train.wdtm): checksum, round trip, refusals, and parity of freshly
exported models between PyTorch and the C++ runtime (through wdt._native.NnModel)."""
from __future__ import annotations

import json
import struct

import numpy as np
import pytest
import torch

from wdt_train import make_golden, wdtm

try:
    from wdt import _native as native
except ImportError as exc:  # the build's python/ folder is not on sys.path
    native = None
    NATIVE_REASON = f"wdt._native is not importable ({exc}); build wdt_python and put build/<preset>/python on sys.path"
else:
    NATIVE_REASON = ""

needs_native = pytest.mark.skipif(native is None, reason=NATIVE_REASON)


def test_xxh64_matches_reference_vectors():
    # Published XXH64 values (seed 0) from the xxHash project.
    assert wdtm.xxh64(b"") == 0xEF46DB3751D8E999
    assert wdtm.xxh64(b"abc") == 0x44BC2CF5AD770999
    assert wdtm.xxh64(b"", seed=1) != wdtm.xxh64(b"")


def _actor_critic(seed: int = 7):
    torch.manual_seed(seed)
    net = wdtm.RecurrentActorCritic(
        {"wireless": 15, "pose": 3}, hidden=(24,), gru=8, actions=4, activation="tanh",
        normalisation={"wireless": (np.linspace(-10, 10, 15), np.full(15, 0.05))},
    )
    with torch.no_grad():
        for p in net.parameters():
            p.uniform_(-0.6, 0.6)
    return net.eval()


def test_round_trip_keeps_weights_layout_and_metadata(tmp_path):
    net = _actor_critic()
    path = wdtm.export(net, tmp_path / "ac.wdtm", metadata={"config": {"lr": 1e-4}})
    f = wdtm.read(path)
    assert f.version == 1
    np.testing.assert_array_equal(f.tensors["gru.weight_ih"], net.gru.weight_ih.detach().numpy())
    np.testing.assert_array_equal(f.tensors["actor.bias"], net.actor.bias.detach().numpy())
    np.testing.assert_array_equal(f.tensors["norm.wireless.offset"], np.linspace(-10, 10, 15).astype(np.float32))
    assert [g["name"] for g in f.manifest["inputs"]] == ["wireless", "pose"]
    assert f.manifest["states"] == [{"name": "h", "size": 8, "update": "h_next"}]
    assert f.manifest["outputs"] == ["actor", "critic"]
    assert f.metadata["config"] == {"lr": 1e-4}
    blob = bytearray(path.read_bytes())
    assert blob[:4] == b"WDTM" and struct.unpack_from("<II", blob, 4) == (1, 0x01020304)
    blob[-20] ^= 1
    (tmp_path / "bad.wdtm").write_bytes(bytes(blob))
    with pytest.raises(ValueError, match="checksum"):
        wdtm.read(tmp_path / "bad.wdtm")


def test_exporter_refuses_what_the_runtime_cannot_run():
    g = wdtm.WdtmGraph()
    m = g.input("map", (2, 8, 8))
    with pytest.raises(ValueError, match="dilation"):
        g.conv2d(m, torch.nn.Conv2d(2, 3, 3, dilation=2))
    with pytest.raises(ValueError, match="flatten"):
        g.linear(m, torch.nn.Linear(128, 4))
    v = g.input("v", 5)
    with pytest.raises(ValueError, match="expects 6 inputs"):
        g.linear(v, torch.nn.Linear(6, 2))
    with pytest.raises(ValueError, match="no outputs"):
        g.to_bytes()


def _torch_steps(net, obs_seq, resets, gru_size):
    """Reference: PyTorch module outputs (dict) and hidden state after every step."""
    batch = next(iter(obs_seq[0].values())).shape[0]
    h = torch.zeros(batch, gru_size) if gru_size else None
    result = []
    with torch.no_grad():
        for t, obs in enumerate(obs_seq):
            for a in resets.get(t, []) if h is not None else []:
                h[a] = 0
            outs, h = net({k: torch.from_numpy(v) for k, v in obs.items()}, h)
            result.append(({k: v.numpy() for k, v in outs.items()}, None if h is None else h.numpy().copy()))
    return result


def _native_steps(path, obs_seq, resets, batch):
    model = native.NnModel(str(path))
    state = model.new_state(batch)
    result = []
    for t, obs in enumerate(obs_seq):
        for a in resets.get(t, []):
            state.reset(a)
        outs = model.step(obs, state)
        result.append((outs, state.slot(0) if model.states else None))
    return result


class _Wrap(torch.nn.Module):
    def __init__(self, net):
        super().__init__()
        self.net = net

    def forward(self, obs, h):
        a, c, h = self.net(obs, h)
        return {"actor": a, "critic": c}, h


@needs_native
@pytest.mark.parametrize("arch", ["actor_critic", "conv", "mlp"])
def test_native_runtime_matches_pytorch(tmp_path, arch):
    rng = np.random.default_rng(3)
    batch, steps, resets = 4, 6, {2: [0], 4: [3, 1]}
    if arch == "actor_critic":
        net = _actor_critic()
        path = wdtm.export(net, tmp_path / "m.wdtm")
        ref, gru = _Wrap(net), 8
        shapes = {"wireless": (15,), "pose": (3,)}
    else:
        ref, _ = make_golden.build(arch, seed=77)
        path = wdtm.export(ref.graph(), tmp_path / "m.wdtm")
        gru = 0
        shapes = {"conv": {"map": (2, 8, 8), "vec": (5,)}, "mlp": {"wireless": (15,), "odom": (4,)}}[arch]
    obs_seq = [
        {k: (rng.standard_normal((batch, *s)) * (30 if k == "wireless" else 1)).astype(np.float32) for k, s in shapes.items()}
        for _ in range(steps)
    ]
    want = _torch_steps(ref, obs_seq, resets, gru)
    got = _native_steps(path, obs_seq, resets, batch)
    for (w_out, w_h), (g_out, g_h) in zip(want, got):
        assert set(g_out) == set(w_out)
        for k in w_out:
            np.testing.assert_allclose(g_out[k], w_out[k].reshape(batch, -1), atol=1e-5, rtol=0)
        if gru:
            np.testing.assert_allclose(g_h, w_h, atol=1e-5, rtol=0)
            assert np.abs(g_h).max() > 0.05  # the state really evolves


@needs_native
def test_native_runtime_reports_bad_files_and_inputs(tmp_path):
    path = wdtm.export(_actor_critic(), tmp_path / "m.wdtm")
    blob = bytearray(path.read_bytes())
    blob[100] ^= 0xFF
    (tmp_path / "bad.wdtm").write_bytes(bytes(blob))
    with pytest.raises(native.WdtError, match=r"bad\.wdtm: checksum: mismatch"):
        native.NnModel(str(tmp_path / "bad.wdtm"))
    model = native.NnModel(str(path))
    assert model.inputs == [("wireless", [15]), ("pose", [3])]
    assert len(json.loads(model.metadata_json)["git_revision"]) == 40  # added by export() from git
    state = model.new_state(2)
    with pytest.raises(native.WdtError, match="inputs.pose"):
        model.step({"wireless": np.zeros((2, 15), np.float32), "pose": np.zeros((2, 4), np.float32)}, state)
