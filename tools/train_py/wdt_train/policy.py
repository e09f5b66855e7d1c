"""The learned policy of the contract in tools/train_py/README.md: a GRU actor-critic acting at the
decision level over K = 24 relative headings, exported to `.wdtm` for the C++ `Learned` navigator.

    obs groups (raw) -> (x - offset) * scale -> concat -> [Linear + act] * L -> GRUCell
        -> "logits" [24] (actor), "value" [1] (critic)

With the map (the default, group local_map [2, 32, 32]: the robot's own map, egocentric), a small
CNN encodes it first and its 256 features join the concat after the vector groups:

    local_map [2, 32, 32] -> Conv2d(2, 16, 4, stride 4) ReLU      [16, 8, 8]: one 1 m patch each
                          -> Conv2d(16, 16, 3, stride 2, pad 1) ReLU [16, 4, 4]
                          -> Flatten [256]

(about 100 k multiply-adds per map: the PPO update re-runs it over every stored step, and a
3-layer stride-2 stack of 4x4 kernels cost 2.6x more for the same 256 features.)

The normalisation (offset, scale per feature) is part of the module and of the exported file, so
the C++ side feeds raw observations exactly as the environment gives them.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np
import torch
from torch import nn

from wdt_train import contract, wdtm
from wdt_train.contract import LOCAL_MAP, OBS_GROUPS, OBS_LAYOUT, OBS_SHAPES, REQUIRED_GROUPS
from wdt_train.gru_sequence import gru_sequence

#: Relative heading bins: bin k -> contract.heading_of_bin(k, K) relative to the estimated heading
#: (CCW +), the C++ mapping.
HEADING_BINS = 24

#: Scale of the SNR features (dB) and of the pose's x, y (m).
SNR_SCALE_DB = 50.0
POSE_SCALE_M = 10.0


def heading_of_bin(k: np.ndarray | int, bins: int = HEADING_BINS) -> np.ndarray:
    """Relative heading (rad, float32, in (-pi, pi]) of bin k: the C++ mapping (so bin K/2 is +pi
    here and in the benchmark alike)."""
    return contract.heading_of_bin(k, bins)


#: Scale per observation field (the model sees (x - 0) * scale): angles / pi, SNR / 50 dB, pose
#: x, y / 10 m, phi / pi, prev = (last action (-1..2) / 2, last heading / pi).
FIELD_SCALES: dict[str, float] = {
    "aoa": 1.0 / math.pi, "aod": 1.0 / math.pi, "snr": 1.0 / SNR_SCALE_DB, "valid": 1.0,
    "total_snr": 1.0 / SNR_SCALE_DB, "x": 1.0 / POSE_SCALE_M, "y": 1.0 / POSE_SCALE_M, "phi": 1.0 / math.pi,
    "last_action": 0.5, "last_heading": 1.0 / math.pi, "occupied": 1.0, "free": 1.0,
    "aoa_cos": 1.0, "aoa_sin": 1.0, "aod_cos": 1.0, "aod_sin": 1.0, "phi_unit": 1.0, "last_heading_unit": 1.0,
}

#: The map CNN: (out channels, kernel, stride, padding) per Conv2d + ReLU (32 -> 8 -> 4 cells).
MAP_CONVS = ((16, 4, 4, 0), (16, 3, 2, 1))


#: The optional group of unit vectors (cos, sin) of every angle (include/wdt/sim/observation.hpp).
BEARINGS = "bearings"


def policy_groups(use_map: bool = True, bearings: bool = False) -> dict[str, int]:
    """The input groups of a policy: the required vector groups, plus local_map when use_map and
    the bearings (the angles' unit vectors) when bearings."""
    return {g: n for g, n in OBS_GROUPS.items()
            if g in REQUIRED_GROUPS or (use_map and g == LOCAL_MAP) or (bearings and g == BEARINGS)}


def normalisation_for(groups) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """(offset, scale) per group of `groups`, filled field by field from the contract's layout."""
    out = {}
    for g in groups:
        scale = np.ones(OBS_GROUPS[g], np.float32)
        for name, (group, sl) in OBS_LAYOUT.items():
            if group == g:
                scale[sl] = FIELD_SCALES[name]
        out[g] = (np.zeros(OBS_GROUPS[g], np.float32), scale)
    return out


def default_normalisation() -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """(offset, scale) of every observation group (FIELD_SCALES). The model sees (x - offset) * scale."""
    return normalisation_for(OBS_GROUPS)


_ACTIVATIONS = {"tanh": torch.tanh, "relu": torch.relu, "elu": nn.functional.elu}


class GruActorCritic(nn.Module):
    """The contract's network. forward(obs, h) -> (logits [B, K], value [B], h_next [B, H]).

    obs: dict group -> float32 tensor [B, size] of raw observations; h: [B, hidden] (zero at an
    episode start; the caller resets it).
    """

    def __init__(
        self,
        mlp: Sequence[int] = (64,),
        hidden: int = 64,
        bins: int = HEADING_BINS,
        activation: str = "tanh",
        groups: Mapping[str, int] | None = None,
        normalisation: Mapping[str, tuple[Any, Any]] | None = None,
        map_features: int = 0,
    ):
        super().__init__()
        if activation not in _ACTIVATIONS:
            raise ValueError(f"activation {activation!r}: expected one of {sorted(_ACTIVATIONS)}")
        self.groups = dict(groups or policy_groups(True))
        self.activation = activation
        self.hidden_size = int(hidden)
        self.bins = int(bins)
        norm = dict(default_normalisation())
        norm.update(normalisation or {})
        for g, n in self.groups.items():
            if g == LOCAL_MAP:
                continue  # 0 / 1 already: fed as is (no normalisation in the file either)
            off, sc = norm.get(g, (np.zeros(n), np.ones(n)))
            self.register_buffer(f"offset_{g}", torch.as_tensor(np.asarray(off, np.float32)).reshape(n))
            self.register_buffer(f"scale_{g}", torch.as_tensor(np.asarray(sc, np.float32)).reshape(n))
        self.vector_groups = [g for g in self.groups if len(OBS_SHAPES[g]) == 1]
        self.map_group = LOCAL_MAP if LOCAL_MAP in self.groups else None
        n_in = sum(self.groups[g] for g in self.vector_groups)
        convs: list[nn.Module] = []
        if self.map_group:
            c, hh, ww = OBS_SHAPES[self.map_group]
            for co, k, st, pad in MAP_CONVS:
                convs.append(nn.Conv2d(c, co, k, stride=st, padding=pad))
                c, hh, ww = co, (hh + 2 * pad - k) // st + 1, (ww + 2 * pad - k) // st + 1
            n_map = c * hh * ww
            # map_features > 0: the CNN's features through Linear + activation to that many before
            # the concat, so that they do not outnumber the 26 vector features ~10 to 1 there.
            self.map_proj = nn.Linear(n_map, int(map_features)) if map_features > 0 else None
            n_in += int(map_features) if map_features > 0 else n_map
        else:
            self.map_proj = None
        self.map_features = int(map_features) if self.map_proj is not None else 0
        self.convs = nn.ModuleList(convs)
        layers = []
        for n in mlp:
            layers.append(nn.Linear(n_in, int(n)))
            n_in = int(n)
        self.mlp = nn.ModuleList(layers)
        self.gru = nn.GRUCell(n_in, self.hidden_size)
        self.actor = nn.Linear(self.hidden_size, self.bins)
        self.critic = nn.Linear(self.hidden_size, 1)
        # Small actor init: a near-uniform heading distribution at the start (PPO practice).
        with torch.no_grad():
            self.actor.weight.mul_(0.01)
            self.actor.bias.zero_()

    def initial_state(self, batch: int, device: Any = None) -> torch.Tensor:
        return torch.zeros(batch, self.hidden_size, device=device)

    def _norm(self, obs: Mapping[str, torch.Tensor], g: str) -> torch.Tensor:
        return (obs[g] - getattr(self, f"offset_{g}")) * getattr(self, f"scale_{g}")

    def encode(self, obs: Mapping[str, torch.Tensor]) -> torch.Tensor:
        """Normalised concat (vector groups, then the map CNN's features) + MLP, for any leading
        shape [..., size] (the map group flat, [..., C*H*W])."""
        xs = [self._norm(obs, g) for g in self.vector_groups]
        if self.map_group:
            m = obs[self.map_group]
            lead = m.shape[:-1]
            y = m.reshape(-1, *OBS_SHAPES[self.map_group])
            for conv in self.convs:
                y = torch.relu(conv(y))
            y = torch.flatten(y, 1)
            if self.map_proj is not None:
                y = _ACTIVATIONS[self.activation](self.map_proj(y))
            xs.append(y.reshape(*lead, -1))
        x = torch.cat(xs, dim=-1)
        act = _ACTIVATIONS[self.activation]
        for layer in self.mlp:
            x = act(layer(x))
        return x

    def forward(self, obs: Mapping[str, torch.Tensor], h: torch.Tensor):
        h_next = self.gru(self.encode(obs), h)
        return self.actor(h_next), self.critic(h_next).squeeze(-1), h_next

    def forward_sequence(self, obs: Mapping[str, torch.Tensor], h0: torch.Tensor, starts: torch.Tensor):
        """Truncated BPTT over a chunk: obs groups [T, B, size], h0 [B, H], starts [T, B] (1 where
        an episode starts at t: the hidden state is zeroed before step t). Returns logits [T, B, K],
        values [T, B]."""
        hs = gru_sequence(self.gru, self.encode(obs), h0, starts)
        return self.actor(hs), self.critic(hs).squeeze(-1)

    def wdtm_graph(self, inputs=None, normalisation=None) -> wdtm.WdtmGraph:
        """The manifest of the contract: inputs in OBS_GROUPS order (local_map as [C, H, W]),
        the map CNN, state "h", outputs "logits" and "value"."""
        if inputs is not None or normalisation is not None:
            raise ValueError("GruActorCritic carries its own groups and normalisation")
        if not self.map_group:
            return wdtm.actor_critic_graph(self, self.hidden_size, actor_out="logits", critic_out="value")
        g = wdtm.WdtmGraph()
        names = {n: g.input(n, OBS_SHAPES[n]) if n == self.map_group else
                 g.input(n, size, getattr(self, f"offset_{n}"), getattr(self, f"scale_{n}"))
                 for n, size in self.groups.items()}
        y = names[self.map_group]
        for i, conv in enumerate(self.convs):
            y = g.relu(g.conv2d(y, conv, out=f"convs.{i}", prefix=f"convs.{i}"), out=f"convs.{i}.relu")
        feats = g.flatten(y, out="map_features")
        if self.map_proj is not None:
            feats = g.activation(self.activation, g.linear(feats, self.map_proj, out="map_proj", prefix="map_proj"),
                                 out="map_proj.act")
        parts = [names[n] for n in self.vector_groups] + [feats]
        x = g.concat(parts, out="obs")
        for i, layer in enumerate(self.mlp):
            x = g.activation(self.activation, g.linear(x, layer, out=f"mlp.{i}", prefix=f"mlp.{i}"), out=f"mlp.{i}.act")
        h = g.state("h", self.hidden_size)
        h_next = g.gru_cell(x, h, self.gru, out="h_next", prefix="gru")
        g.update("h", h_next)
        g.linear(h_next, self.actor, out="logits", prefix="actor")
        g.linear(h_next, self.critic, out="value", prefix="critic")
        g.output("logits", "value")
        return g


def export_policy(net: GruActorCritic, path: str | Path, policy: str, config: Mapping[str, Any],
                  extra: Mapping[str, Any] | None = None) -> Path:
    """Writes the policy's `.wdtm` with the contract's metadata (heading_bins, policy, config; the
    exporter adds git_revision)."""
    meta = {"heading_bins": net.bins, "policy": policy, "config": dict(config), "kind": "learned_policy"}
    meta.update(extra or {})
    return wdtm.export(net.cpu(), path, metadata=meta)


def obs_to_torch(obs: Mapping[str, np.ndarray], device: Any = None, groups=None) -> dict[str, torch.Tensor]:
    """Numpy observation groups [B, n] (or [B] for total_snr, [B, C, H, W] for local_map) ->
    float32 tensors [B, n]; only `groups` when given, else every group present."""
    out = {}
    for g, n in OBS_GROUPS.items():
        if g not in obs or (groups is not None and g not in groups):
            continue
        a = np.asarray(obs[g], dtype=np.float32)
        out[g] = torch.as_tensor(a.reshape(a.shape[0], n), device=device)
    return out
