"""Where the PPO update of a rollout runs: in line (the default, PPO as published) or on a
background thread while the next rollout is collected (`--overlap-update`).

With 2 cores the simulator (which releases the GIL while it steps) and the update can run at the
same time, so a loop iteration costs max(rollout, update) instead of their sum. The price is one
update of policy lag, as in APPO / IMPALA: rollout k+1 is collected by the weights after update
k-1 while update k runs; PPO's importance ratio is then taken against the policy that acted (the
stored log-probs), which is what its clipping is for. It changes the algorithm, so it is an option
and off by default.

Determinism holds in both modes: the background update reads only its own rollout, the training
network, the optimiser and its own generator, and the two threads meet at fixed points (the
acting network takes the new weights after the update, before the next is started), so thread
timing never changes a number.
"""
from __future__ import annotations

import copy
from concurrent.futures import Future, ThreadPoolExecutor
from typing import Any

import numpy as np
import torch

from wdt_train.policy import GruActorCritic
from wdt_train.ppo import PpoConfig, Rollout, ppo_update


class UpdateRunner:
    """Runs the PPO update of each rollout; `acting_net` is the network the actor must use.

    update(ro, last_value, info) starts the update of `ro` (bootstrapped from last_value) and
    returns the updates that finished since the last call as (stats, rollout, info) tuples: in line,
    this one; in the background, the previous one (none the first time). drain() waits for the one
    still running. `info` is the caller's, handed back with its update (e.g. counters to log).
    """

    def __init__(self, net: GruActorCritic, opt: torch.optim.Optimizer, cfg: PpoConfig, gen: torch.Generator,
                 device: torch.device, background: bool = False):
        self.net, self.opt, self.cfg, self.gen, self.device = net, opt, cfg, gen, device
        self.background = background
        self.acting_net = copy.deepcopy(net) if background else net
        self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="ppo-update") if background \
            else None
        self._pending: tuple[Future, Rollout, Any] | None = None

    def _run(self, ro: Rollout, last_value: np.ndarray) -> dict:
        return ppo_update(self.net, self.opt, ro, last_value, self.cfg, self.gen, self.device)

    def update(self, ro: Rollout, last_value: np.ndarray,
               info: Any = None) -> list[tuple[dict, Rollout, Any]]:
        if not self.background:
            return [(self._run(ro, last_value), ro, info)]
        finished = self.drain()
        self._pending = (self._pool.submit(self._run, ro, last_value), ro, info)
        return finished

    def drain(self) -> list[tuple[dict, Rollout, Any]]:
        """Waits for the background update (if any); the acting network then takes its weights."""
        if self._pending is None:
            return []
        future, ro, info = self._pending
        self._pending = None
        stats = future.result()
        self.sync_acting_net()
        return [(stats, ro, info)]

    def sync_acting_net(self) -> None:
        """The acting network takes the training network's weights (no-op in line: they are one)."""
        if self.acting_net is not self.net:
            with torch.no_grad():
                for a, b in zip(self.acting_net.state_dict().values(), self.net.state_dict().values()):
                    a.copy_(b)

    def close(self) -> None:
        """Stops the worker thread (after the update it runs, whose result is dropped: call
        drain() first to keep it)."""
        if self._pool is not None:
            self._pool.shutdown(wait=True)
            self._pool = None
            self._pending = None

