"""The GRU recurrence of a training chunk (truncated BPTT) with a hand-written backward pass.

`forward_sequence` runs nn.GRUCell's equations over T steps, the hidden state zeroed where an
episode starts. Done with autograd, every step records ~15 small ops and the backward walks
T x 15 graph nodes: on the 2-core CPU that was ~60 % of a PPO minibatch's time for 32 x 8 steps.
Here the whole recurrence is one autograd node:

- forward (no graph): the input projections x W_ih^T + b_ih of all T x B steps in one matmul, then
  per step only h W_hh^T + b_hh and the gates, saving r, z, n, h_n-gate and the (masked) previous
  state;
- backward: the exact gradient of those equations, step by step in reverse (plain tensor ops), the
  weight gradients as one matmul each over all steps.

The equations are torch's GRUCell (PyTorch docs; ATen's CPU gru_cell):
    r = sigmoid(x W_ir + b_ir + h W_hr + b_hr)
    z = sigmoid(x W_iz + b_iz + h W_hz + b_hz)
    n = tanh(x W_in + b_in + r * (h W_hn + b_hn))
    h' = n + z * (h - n)                      (= (1 - z) n + z h)
The values equal a GRUCell loop up to float rounding (the input projection is one matmul over all
steps instead of one per step); tests/test_ppo.py checks them and the gradients (gradcheck in
float64) against the GRUCell loop.
"""
from __future__ import annotations

import torch
from torch import nn


class _GruSequence(torch.autograd.Function):
    @staticmethod
    def forward(ctx, x, h0, keep, w_ih, w_hh, b_ih, b_hh):
        # x [T, B, I], h0 [B, H], keep [T, B, 1] (0 where the state is zeroed before step t).
        T, B, _ = x.shape
        H = h0.shape[-1]
        gi = torch.addmm(b_ih, x.reshape(T * B, -1), w_ih.t()).reshape(T, B, 3 * H)
        w_hh_t = w_hh.t()
        hs = x.new_empty(T, B, H)
        prev = x.new_empty(T, B, H)   # the masked state each step starts from
        gates = x.new_empty(T, B, 3 * H)  # r, z, n
        hn = x.new_empty(T, B, H)     # h W_hn + b_hn (the reset gate multiplies it)
        h = h0
        for t in range(T):
            hp = torch.mul(h, keep[t], out=prev[t])
            gh = torch.addmm(b_hh, hp, w_hh_t)
            g = gates[t]
            rz = torch.sigmoid(gi[t, :, :2 * H] + gh[:, :2 * H], out=g[:, :2 * H])
            h_n = gh[:, 2 * H:]
            hn[t] = h_n
            n = torch.tanh(torch.addcmul(gi[t, :, 2 * H:], rz[:, :H], h_n), out=g[:, 2 * H:])
            h = torch.addcmul(n, rz[:, H:], hp - n, out=hs[t])
        ctx.save_for_backward(x, keep, w_ih, w_hh, prev, gates, hn)
        return hs

    @staticmethod
    def backward(ctx, d_hs):
        x, keep, w_ih, w_hh, prev, gates, hn = ctx.saved_tensors
        T, B, _ = x.shape
        H = prev.shape[-1]
        r, z, n = gates[..., :H], gates[..., H:2 * H], gates[..., 2 * H:]
        # The local derivatives of all steps at once (few, large ops), so that the reverse loop
        # only chains them: a_n, a_z, a_r are the pre-activations of n, z, r.
        dan_dh = (1 - z) * (1 - n * n)         # d a_n / d h' (through n)
        daz_dh = (prev - n) * z * (1 - z)      # d a_z / d h' (through z)
        dar_dan = hn * r * (1 - r)             # d a_r / d a_n (through r * h_n)
        d_gi = x.new_empty(T, B, 3 * H)        # gradient of the input projections (r, z, n)
        d_gh = x.new_empty(T, B, 3 * H)        # gradient of h W_hh^T + b_hh
        dh = d_hs[T - 1]
        for t in range(T - 1, -1, -1):
            gi_t, gh_t = d_gi[t], d_gh[t]
            da_n = torch.mul(dh, dan_dh[t], out=gi_t[:, 2 * H:])
            torch.mul(dh, daz_dh[t], out=gi_t[:, H:2 * H])
            torch.mul(da_n, dar_dan[t], out=gi_t[:, :H])
            gh_t[:, :2 * H] = gi_t[:, :2 * H]
            torch.mul(da_n, r[t], out=gh_t[:, 2 * H:])
            dh = torch.addmm(dh * z[t], gh_t, w_hh) * keep[t]
            if t > 0:
                dh = dh + d_hs[t - 1]
        flat_gi = d_gi.reshape(T * B, 3 * H)
        flat_gh = d_gh.reshape(T * B, 3 * H)
        d_x = (flat_gi @ w_ih).reshape(x.shape) if ctx.needs_input_grad[0] else None
        d_w_ih = flat_gi.t() @ x.reshape(T * B, -1)
        d_w_hh = flat_gh.t() @ prev.reshape(T * B, H)
        return d_x, dh, None, d_w_ih, d_w_hh, flat_gi.sum(0), flat_gh.sum(0)


def gru_sequence(cell: nn.GRUCell, x: torch.Tensor, h0: torch.Tensor, starts: torch.Tensor) -> torch.Tensor:
    """The GRUCell `cell` over x [T, B, I] from h0 [B, H], the state zeroed before step t where
    starts[t] = 1 (an episode starts there). Returns every step's new state [T, B, H]."""
    keep = (1.0 - starts).unsqueeze(-1).to(x.dtype)
    return _GruSequence.apply(x, h0, keep, cell.weight_ih, cell.weight_hh, cell.bias_ih, cell.bias_hh)
