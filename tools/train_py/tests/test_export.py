"""The exported policy (wdt_train.policy.export_policy) follows the learned-policy contract and its
outputs through the C++ runtime (wdt._native.NnModel) equal PyTorch's on a recorded observation
sequence with per-agent episode resets (1e-5)."""
from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from wdt_train import wdtm
from wdt_train.contract import OBS_SHAPES
from wdt_train.policy import OBS_GROUPS, GruActorCritic, export_policy, obs_to_torch, policy_groups

try:
    from wdt import _native as native
except ImportError as exc:
    native = None
    REASON = f"wdt._native is not importable ({exc}); build wdt_python and put build/<dir>/python on PYTHONPATH"
else:
    REASON = ""


def _net(hidden=16, use_map=True, map_features=0, bearings=False):
    torch.manual_seed(11)
    net = GruActorCritic(mlp=(32,), hidden=hidden, groups=policy_groups(use_map, bearings), map_features=map_features)
    with torch.no_grad():  # weights large enough that every unit leaves its linear range
        for p in net.parameters():
            p.uniform_(-0.5, 0.5)
    return net.eval()


def _recorded_sequence(steps=12, batch=3, seed=4):
    """Observations as the env gives them (raw units: rad, dB, m)."""
    rng = np.random.default_rng(seed)
    seq = []
    for _ in range(steps):
        mask = (rng.random((batch, 5)) > 0.4).astype(np.float32)
        w = np.concatenate([rng.uniform(-np.pi, np.pi, (batch, 10)), rng.uniform(0, 50, (batch, 5))], 1) * np.tile(mask, 3)
        seq.append({"wireless": w.astype(np.float32), "mask": mask,
                    "total_snr": rng.uniform(-100, 55, (batch, 1)).astype(np.float32),
                    "pose": np.concatenate([rng.uniform(-12, 12, (batch, 2)), rng.uniform(-np.pi, np.pi, (batch, 1))], 1).astype(np.float32),
                    "prev": np.stack([rng.integers(-1, 3, batch), rng.uniform(-np.pi, np.pi, batch)], 1).astype(np.float32),
                    "local_map": _maps(rng, batch),
                    "bearings": rng.uniform(-1, 1, (batch, 24)).astype(np.float32)})
    return seq


def _maps(rng, batch):
    """Egocentric maps [batch, 2 * 32 * 32]: a wall band at a random row and column per agent,
    free cells around, unknown beyond. Not symmetric, so a wrong flatten order (C, H, W vs
    H, W, C, or rows vs columns) changes the CNN's output."""
    out = np.zeros((batch, 2, 32, 32), np.float32)
    for b in range(batch):
        r, c = rng.integers(2, 30, 2)
        out[b, 1, : r + 3, : c + 5] = 1.0
        out[b, 0, r, :c] = 1.0
        out[b, 0, :r, c] = 1.0
        out[b, 1][out[b, 0] > 0] = 0.0
    return out.reshape(batch, -1)


def test_manifest_follows_the_contract(tmp_path):
    net = _net()
    path = export_policy(net, tmp_path / "p.wdtm", "pirl", {"lr": 3e-4})
    f = wdtm.read(path)
    # The default policy reads every group but the optional bearings, in the contract's order.
    assert [(g["name"], g["shape"]) for g in f.manifest["inputs"]] == [(k, list(OBS_SHAPES[k])) for k in OBS_GROUPS
                                                                         if k != "bearings"]
    assert [o["op"] for o in f.manifest["ops"]][:5] == ["Conv2d", "ReLU", "Conv2d", "ReLU", "Flatten"]
    assert "offset" not in f.manifest["inputs"][-1]  # local_map: 0 / 1, fed as is
    assert f.manifest["outputs"] == ["logits", "value"]
    assert f.manifest["states"][0]["size"] == 16
    assert f.metadata["heading_bins"] == 24 and f.metadata["policy"] == "pirl"
    assert f.metadata["config"] == {"lr": 3e-4}
    assert "git_revision" in f.metadata
    # Normalisation in the file: angles / pi, SNR / 50 dB, pose x, y / 10 m.
    sc = f.tensors["norm.wireless.scale"]
    np.testing.assert_allclose(sc[:10], 1 / np.pi, rtol=1e-7)
    np.testing.assert_allclose(sc[10:], 1 / 50, rtol=1e-7)
    np.testing.assert_allclose(f.tensors["norm.pose.scale"], [0.1, 0.1, 1 / np.pi], rtol=1e-7)
    np.testing.assert_allclose(f.tensors["norm.total_snr.scale"], [0.02], rtol=1e-7)


@pytest.mark.skipif(native is None, reason=REASON)
@pytest.mark.parametrize("use_map,map_features,bearings", [(True, 0, False), (False, 0, False), (True, 8, False),
                                                          (True, 0, True)],
                         ids=["map", "no_map", "map_projected", "map_bearings"])
def test_cpp_runtime_matches_pytorch_on_a_recorded_sequence(tmp_path, use_map, map_features, bearings):
    net = _net(use_map=use_map, map_features=map_features, bearings=bearings)
    if map_features:  # the concat takes the projection's 8 features, not the CNN's 256
        assert net.mlp[0].in_features == 26 + 8
    if bearings:  # the unit vectors join the vector features
        assert net.mlp[0].in_features == 26 + 24 + 256
    path = export_policy(net, tmp_path / "p.wdtm", "nprl", {})
    model = native.NnModel(str(path))
    seq = _recorded_sequence()
    batch = 3
    state = model.new_state(batch)
    h = torch.zeros(batch, 16)
    resets = {4: [0], 7: [1, 2]}  # episode starts: hidden state zeroed before these steps
    for t, obs in enumerate(seq):
        for i in resets.get(t, []):
            state.reset(i)
            h[i] = 0.0
        obs = {g: a for g, a in obs.items() if g in net.groups}
        out = model.step(obs, state)
        with torch.no_grad():
            logits, value, h = net(obs_to_torch(obs), h)
        np.testing.assert_allclose(out["logits"], logits.numpy(), atol=1e-5, rtol=0)
        np.testing.assert_allclose(out["value"][:, 0], value.numpy(), atol=1e-5, rtol=0)
        np.testing.assert_allclose(state.slot(0), h.numpy(), atol=1e-5, rtol=0)
    meta = json.loads(model.metadata_json)
    assert meta["heading_bins"] == 24 and meta["policy"] == "nprl"
