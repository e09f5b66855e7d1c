"""The GRU recurrence of a training chunk (truncated BPTT) with a hand-written backward pass.

`forward_sequence` runs nn.GRUCell's equations over T steps, the hidden state zeroed where an
episode starts. Done with autograd, every step records ~15 small ops and the backward walks
T x 15 graph nodes, each a Python-dispatched call of a few microseconds of work. Here the whole
recurrence is one autograd node:

- forward (no graph): the input projections x W_ih^T + b_ih of all T x B steps in one matmul, then
  per step only h W_hh^T + b_hh and the gates, in a TorchScript loop (no Python per op);
- backward: the exact gradient of those equations; the local derivatives of all steps at once,
  then the reverse loop (TorchScript) only chains them; the weight gradients are one matmul each
  over all steps.

The equations are torch's GRUCell (PyTorch docs; ATen's CPU gru_cell):
    r = sigmoid(x W_ir + b_ir + h W_hr + b_hr)
    z = sigmoid(x W_iz + b_iz + h W_hz + b_hz)
    n = tanh(x W_in + b_in + r * (h W_hn + b_hn))
    h' = n + z * (h - n)                      (= (1 - z) n + z h)
The values equal a GRUCell loop up to float rounding (the input projection is one matmul over all
steps instead of one per step); tests/test_ppo.py checks them and the gradients (float64, and a
finite-difference gradcheck) against the GRUCell loop.
"""
from __future__ import annotations

from typing import List

import torch
from torch import nn


@torch.jit.script
def _forward_loop(gi: torch.Tensor, h0: torch.Tensor, keep: torch.Tensor, resets: List[bool],
                  w_hh_t: torch.Tensor, b_hh: torch.Tensor):
    """Steps the recurrence from the input projections gi [T, B, 3H]; resets[t]: some state is
    zeroed before step t (keep[t] = 0 there). Returns the states [T, B, H], the hidden
    projections [T, B, 3H] and the gates r | z | n [T, B, 3H]."""
    T, B, H = gi.shape[0], gi.shape[1], h0.shape[1]
    hs = torch.empty(T, B, H, dtype=gi.dtype, device=gi.device)
    gh = torch.empty(T, B, 3 * H, dtype=gi.dtype, device=gi.device)
    gates = torch.empty(T, B, 3 * H, dtype=gi.dtype, device=gi.device)
    h = h0
    for t in range(T):
        if resets[t]:
            h = h * keep[t]
        g = torch.addmm(b_hh, h, w_hh_t)
        gh[t] = g
        rz = torch.sigmoid(gi[t, :, :2 * H] + g[:, :2 * H])
        n = torch.tanh(torch.addcmul(gi[t, :, 2 * H:], rz[:, :H], g[:, 2 * H:]))
        gates[t, :, :2 * H] = rz
        gates[t, :, 2 * H:] = n
        h = torch.addcmul(n, rz[:, H:], h - n)
        hs[t] = h
    return hs, gh, gates


@torch.jit.script
def _backward_loop(d_hs: torch.Tensor, keep: torch.Tensor, resets: List[bool], r: torch.Tensor,
                   z: torch.Tensor, dan_dh: torch.Tensor, daz_dh: torch.Tensor, dar_dan: torch.Tensor,
                   w_hh: torch.Tensor):
    """Reverse pass: the gradients of the input and hidden projections [T, B, 3H] and of h0."""
    T = d_hs.shape[0]
    d_gi = torch.empty(T, d_hs.shape[1], 3 * d_hs.shape[2], dtype=d_hs.dtype, device=d_hs.device)
    d_gh = torch.empty_like(d_gi)
    dh = d_hs[T - 1]
    for k in range(T):
        t = T - 1 - k
        da_n = dh * dan_dh[t]
        da_z = dh * daz_dh[t]
        da_r = da_n * dar_dan[t]
        d_gi[t] = torch.cat([da_r, da_z, da_n], 1)
        g = torch.cat([da_r, da_z, da_n * r[t]], 1)
        d_gh[t] = g
        dh = torch.addmm(dh * z[t], g, w_hh)
        if resets[t]:
            dh = dh * keep[t]
        if t > 0:
            dh = dh + d_hs[t - 1]
    return d_gi, d_gh, dh


class _GruSequence(torch.autograd.Function):
    @staticmethod
    def forward(ctx, x, h0, keep, w_ih, w_hh, b_ih, b_hh):
        # x [T, B, I], h0 [B, H], keep [T, B, 1] (0 where the state is zeroed before step t).
        T, B, _ = x.shape
        H = h0.shape[-1]
        resets = (keep[:, :, 0] == 0).any(1).tolist()
        gi = torch.addmm(b_ih, x.reshape(T * B, -1), w_ih.t()).reshape(T, B, 3 * H)
        hs, gh, gates = _forward_loop(gi, h0, keep, resets, w_hh.t(), b_hh)
        ctx.resets = resets
        ctx.save_for_backward(x, h0, keep, w_ih, w_hh, hs, gh, gates)
        return hs

    @staticmethod
    def backward(ctx, d_hs):
        x, h0, keep, w_ih, w_hh, hs, gh, gates = ctx.saved_tensors
        T, B, _ = x.shape
        H = h0.shape[-1]
        prev = torch.cat([h0.unsqueeze(0), hs[:-1]]) * keep  # the (masked) state each step started from
        r, z, n = gates[..., :H], gates[..., H:2 * H], gates[..., 2 * H:]
        # The local derivatives of all steps at once (a_n, a_z, a_r: the pre-activations of n, z, r).
        dan_dh = (1 - z) * (1 - n * n)         # d a_n / d h' (through n)
        daz_dh = (prev - n) * z * (1 - z)      # d a_z / d h' (through z)
        dar_dan = gh[..., 2 * H:] * r * (1 - r)  # d a_r / d a_n (through r * h_n)
        d_gi, d_gh, dh0 = _backward_loop(d_hs.contiguous(), keep, ctx.resets, r, z, dan_dh, daz_dh, dar_dan,
                                         w_hh)
        flat_gi = d_gi.reshape(T * B, 3 * H)
        flat_gh = d_gh.reshape(T * B, 3 * H)
        d_x = (flat_gi @ w_ih).reshape(x.shape) if ctx.needs_input_grad[0] else None
        d_w_ih = flat_gi.t() @ x.reshape(T * B, -1)
        d_w_hh = flat_gh.t() @ prev.reshape(T * B, H)
        return d_x, dh0, None, d_w_ih, d_w_hh, flat_gi.sum(0), flat_gh.sum(0)


def gru_sequence(cell: nn.GRUCell, x: torch.Tensor, h0: torch.Tensor, starts: torch.Tensor) -> torch.Tensor:
    """The GRUCell `cell` over x [T, B, I] from h0 [B, H], the state zeroed before step t where
    starts[t] = 1 (an episode starts there). Returns every step's new state [T, B, H]."""
    keep = (1.0 - starts).unsqueeze(-1).to(x.dtype)
    return _GruSequence.apply(x, h0, keep, cell.weight_ih, cell.weight_hh, cell.bias_ih, cell.bias_hh)
