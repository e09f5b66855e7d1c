"""The learned policy of the contract in tools/train_py/README.md: a GRU actor-critic acting at the
decision level over K = 24 relative headings, exported to `.wdtm` for the C++ `Learned` navigator.

    obs groups (raw) -> (x - offset) * scale -> concat -> [Linear + act] * L -> GRUCell
        -> "logits" [24] (actor), "value" [1] (critic)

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
from wdt_train.contract import OBS_GROUPS, OBS_LAYOUT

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
    "last_action": 0.5, "last_heading": 1.0 / math.pi,
}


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
    ):
        super().__init__()
        if activation not in _ACTIVATIONS:
            raise ValueError(f"activation {activation!r}: expected one of {sorted(_ACTIVATIONS)}")
        self.groups = dict(groups or OBS_GROUPS)
        self.activation = activation
        self.hidden_size = int(hidden)
        self.bins = int(bins)
        norm = dict(default_normalisation())
        norm.update(normalisation or {})
        for g, n in self.groups.items():
            off, sc = norm.get(g, (np.zeros(n), np.ones(n)))
            self.register_buffer(f"offset_{g}", torch.as_tensor(np.asarray(off, np.float32)).reshape(n))
            self.register_buffer(f"scale_{g}", torch.as_tensor(np.asarray(sc, np.float32)).reshape(n))
        n_in = sum(self.groups.values())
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

    def encode(self, obs: Mapping[str, torch.Tensor]) -> torch.Tensor:
        """Normalised concat + MLP, for any leading shape [..., size]."""
        xs = [(obs[g] - getattr(self, f"offset_{g}")) * getattr(self, f"scale_{g}") for g in self.groups]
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
        x = self.encode(obs)
        h = h0
        outs = []
        for t in range(x.shape[0]):
            h = h * (1.0 - starts[t]).unsqueeze(-1)
            h = self.gru(x[t], h)
            outs.append(h)
        hs = torch.stack(outs)
        return self.actor(hs), self.critic(hs).squeeze(-1)

    def wdtm_graph(self, inputs=None, normalisation=None) -> wdtm.WdtmGraph:
        """The manifest of the contract: inputs in OBS_GROUPS order, state "h", outputs
        "logits" and "value"."""
        if inputs is not None or normalisation is not None:
            raise ValueError("GruActorCritic carries its own groups and normalisation")
        return wdtm.actor_critic_graph(self, self.hidden_size, actor_out="logits", critic_out="value")


def export_policy(net: GruActorCritic, path: str | Path, policy: str, config: Mapping[str, Any],
                  extra: Mapping[str, Any] | None = None) -> Path:
    """Writes the policy's `.wdtm` with the contract's metadata (heading_bins, policy, config; the
    exporter adds git_revision)."""
    meta = {"heading_bins": net.bins, "policy": policy, "config": dict(config), "kind": "learned_policy"}
    meta.update(extra or {})
    return wdtm.export(net.cpu(), path, metadata=meta)


def obs_to_torch(obs: Mapping[str, np.ndarray], device: Any = None) -> dict[str, torch.Tensor]:
    """Numpy observation groups [B, n] (or [B] for total_snr) -> float32 tensors [B, n]."""
    out = {}
    for g, n in OBS_GROUPS.items():
        a = np.asarray(obs[g], dtype=np.float32)
        out[g] = torch.as_tensor(a.reshape(a.shape[0], n), device=device)
    return out
