"""PPO (clipped surrogate, Schulman et al. 2017) for the recurrent actor-critic: rollout buffer of
T decisions x N envs, GAE(gamma, lambda), and an update with truncated BPTT over each chunk
(the GRU re-run from the chunk's stored initial hidden state, zeroed where episodes start).

Time-limit truncation (the 1000-primitive horizon) is treated as terminal: the horizon is part of
the task (the paper's episodes end there), and it keeps the update simple.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Mapping

import numpy as np
import torch
from torch import nn

from wdt_train.policy import OBS_GROUPS, GruActorCritic


@dataclass
class PpoConfig:
    lr: float = 1e-3
    gamma: float = 0.99
    gae_lambda: float = 0.95
    clip: float = 0.2
    epochs: int = 4
    minibatches: int = 2          # split over envs (each keeps its whole chunk for BPTT)
    value_coef: float = 0.5
    entropy_coef: float = 0.01
    max_grad_norm: float = 0.5
    rollout: int = 32             # decisions per env per update (BPTT length)
    reward_scale: float = 0.1     # rewards are multiplied by this before GAE (keeps the value loss from
                                  # dominating the clipped gradient: returns reach ~100 unscaled)
    discount: str = "decision"    # "decision": gamma per decision; "primitive": gamma^k for a decision of
                                  # k primitives (the semi-MDP form: the time cost is per primitive, and
                                  # per-decision discounting makes many one-primitive decisions cheaper
                                  # than one long one)

    def to_json(self) -> dict:
        return asdict(self)


def make_optimizer(net: nn.Module, cfg: PpoConfig) -> torch.optim.Optimizer:
    """Adam (eps 1e-5), fused: one kernel over all parameters instead of ~10 small ops per
    parameter tensor (a third of the optimiser's time on the CPU; the same update within float
    rounding)."""
    return torch.optim.Adam(net.parameters(), lr=cfg.lr, eps=1e-5, fused=True)


DISCOUNTS = ("decision", "primitive")


def step_discounts(cfg: PpoConfig, primitives: np.ndarray) -> float | np.ndarray:
    """gamma per decision, or gamma^k per decision of k primitives (k >= 1: a decision that could
    not act still passes one step of time)."""
    if cfg.discount == "decision":
        return cfg.gamma
    if cfg.discount == "primitive":
        return cfg.gamma ** np.maximum(np.asarray(primitives, np.float64), 1.0)
    raise ValueError(f"discount: {cfg.discount!r}: expected one of {', '.join(DISCOUNTS)}")


def gae(rewards: np.ndarray, values: np.ndarray, dones: np.ndarray, last_value: np.ndarray,
        gamma: float | np.ndarray, lam: float) -> tuple[np.ndarray, np.ndarray]:
    """Generalised advantage estimation over [T, N] arrays; gamma a scalar or per step [T, N].

    dones[t] = 1 if the episode ended with step t (no bootstrap across it); last_value [N] is
    V(s_T), the state after the last step. Returns (advantages, returns), both [T, N]:
        delta_t = r_t + gamma V_{t+1} (1 - done_t) - V_t,  A_t = delta_t + gamma lam (1 - done_t) A_{t+1}.
    """
    rewards = np.asarray(rewards, np.float64)
    values = np.asarray(values, np.float64)
    dones = np.asarray(dones, np.float64)
    T = rewards.shape[0]
    adv = np.zeros_like(rewards)
    next_v = np.asarray(last_value, np.float64)
    acc = np.zeros_like(next_v)
    gammas = np.broadcast_to(np.asarray(gamma, np.float64), rewards.shape)
    for t in range(T - 1, -1, -1):
        nd = 1.0 - dones[t]
        delta = rewards[t] + gammas[t] * next_v * nd - values[t]
        acc = delta + gammas[t] * lam * nd * acc
        adv[t] = acc
        next_v = values[t]
    return adv, adv + values


class Rollout:
    """Storage of one chunk: obs groups [T, N, n], actions, log-probs, values, rewards, dones,
    starts [T, N] (1 where the hidden state was zero before step t) and h0 [N, H]."""

    def __init__(self, T: int, N: int, hidden: int, groups=None):
        self.T, self.N = T, N
        self.groups = {g: n for g, n in OBS_GROUPS.items() if groups is None or g in groups}
        self.obs = {g: np.zeros((T, N, n), np.float32) for g, n in self.groups.items()}
        self.actions = np.zeros((T, N), np.int64)
        self.logp = np.zeros((T, N), np.float32)
        self.values = np.zeros((T, N), np.float32)
        self.rewards = np.zeros((T, N), np.float32)
        self.dones = np.zeros((T, N), np.float32)
        self.starts = np.zeros((T, N), np.float32)
        self.primitives = np.zeros((T, N), np.float32)
        self.h0 = np.zeros((N, hidden), np.float32)
        self.t = 0

    def add(self, obs: Mapping[str, np.ndarray], start: np.ndarray, action, logp, value, reward, done,
            primitives=0) -> None:
        t = self.t
        self.primitives[t] = primitives
        for g, n in self.groups.items():
            self.obs[g][t] = np.asarray(obs[g], np.float32).reshape(self.N, n)
        self.starts[t] = start
        self.actions[t] = action
        self.logp[t] = logp
        self.values[t] = value
        self.rewards[t] = reward
        self.dones[t] = done
        self.t += 1

    @property
    def full(self) -> bool:
        return self.t >= self.T


def ppo_update(net: GruActorCritic, opt: torch.optim.Optimizer, ro: Rollout, last_value: np.ndarray,
               cfg: PpoConfig, gen: torch.Generator, device: torch.device) -> dict[str, float]:
    """PPO epochs over the chunk (first ro.t steps); minibatches are groups of envs. Returns the
    mean losses, entropy, approximate KL and clip fraction."""
    T = ro.t
    adv, ret = gae(ro.rewards[:T] * cfg.reward_scale, ro.values[:T], ro.dones[:T], last_value,
                   step_discounts(cfg, ro.primitives[:T]), cfg.gae_lambda)
    adv_t = torch.as_tensor(adv, dtype=torch.float32, device=device)
    ret_t = torch.as_tensor(ret, dtype=torch.float32, device=device)
    obs = {g: torch.as_tensor(a[:T], device=device) for g, a in ro.obs.items()}
    act = torch.as_tensor(ro.actions[:T], device=device)
    old_logp = torch.as_tensor(ro.logp[:T], device=device)
    starts = torch.as_tensor(ro.starts[:T], device=device)
    h0 = torch.as_tensor(ro.h0, device=device)
    N = ro.N
    mb = max(1, min(cfg.minibatches, N))
    stats = {"policy_loss": 0.0, "value_loss": 0.0, "entropy": 0.0, "approx_kl": 0.0, "clip_frac": 0.0}
    count = 0
    for _ in range(cfg.epochs):
        perm = torch.randperm(N, generator=gen).to(device)
        for idx in perm.chunk(mb):
            logits, values = net.forward_sequence({g: o[:, idx] for g, o in obs.items()}, h0[idx], starts[:, idx])
            logp_all = torch.log_softmax(logits, dim=-1)
            logp = logp_all.gather(-1, act[:, idx].unsqueeze(-1)).squeeze(-1)
            entropy = -(logp_all.exp() * logp_all).sum(-1).mean()
            a = adv_t[:, idx]
            a = (a - a.mean()) / (a.std(unbiased=False) + 1e-8)
            ratio = torch.exp(logp - old_logp[:, idx])
            pg = -torch.min(ratio * a, torch.clamp(ratio, 1 - cfg.clip, 1 + cfg.clip) * a).mean()
            vl = 0.5 * (values - ret_t[:, idx]).pow(2).mean()
            loss = pg + cfg.value_coef * vl - cfg.entropy_coef * entropy
            opt.zero_grad(set_to_none=True)
            loss.backward()
            nn.utils.clip_grad_norm_(net.parameters(), cfg.max_grad_norm)
            opt.step()
            with torch.no_grad():
                d = logp - old_logp[:, idx]
                stats["approx_kl"] += float(((d.exp() - 1) - d).mean())
                stats["clip_frac"] += float(((ratio - 1).abs() > cfg.clip).float().mean())
            stats["policy_loss"] += float(pg)
            stats["value_loss"] += float(vl)
            stats["entropy"] += float(entropy)
            count += 1
    return {k: v / max(count, 1) for k, v in stats.items()}


class Actor:
    """Acting side of the recurrent policy over N envs: keeps the hidden state, zeroes it for envs
    whose episode just ended (auto-reset), samples (or takes the argmax of) headings."""

    def __init__(self, net: GruActorCritic, n: int, device: torch.device):
        self.net, self.n, self.device = net, n, device
        self.h = net.initial_state(n, device)
        self.start = np.ones(n, np.float32)  # 1: the hidden state is zero before the next step

    def reset(self) -> None:
        self.h = self.net.initial_state(self.n, self.device)
        self.start[:] = 1.0

    @torch.no_grad()
    def act(self, obs_t: Mapping[str, torch.Tensor], gen: torch.Generator | None, greedy: bool = False):
        """One decision: returns (actions [N] int64, logp [N], value [N]) as numpy; h advances."""
        logits, value, self.h = self.net(obs_t, self.h)
        logp_all = torch.log_softmax(logits, dim=-1)
        if greedy:
            a = logits.argmax(-1)
        else:
            a = torch.multinomial(logp_all.exp().cpu(), 1, generator=gen).squeeze(-1).to(logits.device)
        lp = logp_all.gather(-1, a.unsqueeze(-1)).squeeze(-1)
        self.start = np.zeros(self.n, np.float32)  # h is no longer an episode's first
        return a.cpu().numpy(), lp.cpu().numpy(), value.cpu().numpy()

    @torch.no_grad()
    def value(self, obs_t: Mapping[str, torch.Tensor]) -> np.ndarray:
        """V of the current observations without advancing the hidden state (bootstrap)."""
        _, v, _ = self.net(obs_t, self.h)
        return v.cpu().numpy()

    def episode_done(self, done: np.ndarray) -> None:
        """Zero the hidden state of envs whose episode ended: their next observation is a new
        episode's first (auto-reset)."""
        d = np.asarray(done).astype(bool)
        self.start = d.astype(np.float32)
        if d.any():
            self.h[torch.as_tensor(d, device=self.device)] = 0.0
