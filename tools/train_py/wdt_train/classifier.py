"""`python -m wdt_train classifier`: the WAN baseline's link-state classifier (docs/results.md).

Dataset: for every task (map, target) of the training maps (default A..O) N envs walk with
headings drawn uniformly from the 24 bins (decision steps through VecEnv, so the observations
carry the simulator's own measurement noise: 1 dB on SNR, 2/4 deg on LOS/NLOS angles, AoA
relative to the robot's heading). Each step after which the episode goes on gives one sample: the
observation (wireless 15, mask 5, total SNR) and the true link state of the cell it was taken at
(reward column "link_state", l_{t+1}, outage read as 2). Steps that ended an episode are skipped:
auto-reset has already replaced their observation with the next episode's first.

Model: (x - offset) * scale -> MLP (default 32-16, ReLU) -> "logits" [3] (0 LOS, 1 1-NLOS,
2 2+-NLOS). The normalisation lives in the .wdtm file: angles / pi (the predecessor's / 180 deg),
SNR and total SNR / 50 dB. The predecessor's "SNR / strongest SNR" is not a per-feature affine
map, which is all the format's normalisation expresses; the network gets the total SNR and the
mask instead and can form the ratios itself.

Evaluation: maps P..U (unseen), accuracy, balanced accuracy, the confusion matrix (rows true,
columns predicted) and per-map accuracy, written with the config to models/link_state.json.
"""
from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np
import torch
from torch import nn

from wdt_train import envs as envs_mod
from wdt_train import wdtm
from wdt_train.curriculum import parse_tasks
from wdt_train.contract import ING, OBS_GROUPS
from wdt_train.policy import HEADING_BINS, heading_of_bin, normalisation_for
from wdt_train.train import derive_seed, stderr_log

#: The classifier's inputs: the observation's first three groups (WAN's kClassifierGroups in C++).
GROUPS = {g: OBS_GROUPS[g] for g in ("wireless", "mask", "total_snr")}
assert list(GROUPS) == list(OBS_GROUPS)[:3], "WAN reads the observation's first three groups"
CLASSES = ("los", "nlos1", "nlos2")


def normalisation() -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Angles / pi, SNR and total SNR / 50 dB, mask as is (the policy's field scales)."""
    return normalisation_for(GROUPS)


class LinkStateMlp(nn.Module):
    """Raw (wireless, mask, total_snr) -> logits [3]; normalisation as buffers (exported)."""

    def __init__(self, layers=(32, 16)):
        super().__init__()
        for g, (off, sc) in normalisation().items():
            self.register_buffer(f"offset_{g}", torch.as_tensor(off))
            self.register_buffer(f"scale_{g}", torch.as_tensor(sc))
        mods, n = [], sum(GROUPS.values())
        for w in layers:
            mods.append(nn.Linear(n, int(w)))
            n = int(w)
        self.layers = nn.ModuleList(mods)
        self.head = nn.Linear(n, len(CLASSES))

    def forward(self, x: dict[str, torch.Tensor]) -> torch.Tensor:
        h = torch.cat([(x[g] - getattr(self, f"offset_{g}")) * getattr(self, f"scale_{g}") for g in GROUPS], -1)
        for l in self.layers:
            h = torch.relu(l(h))
        return self.head(h)

    def wdtm_graph(self, inputs=None, normalisation=None) -> wdtm.WdtmGraph:
        g = wdtm.WdtmGraph()
        names = [g.input(n, s, getattr(self, f"offset_{n}"), getattr(self, f"scale_{n}")) for n, s in GROUPS.items()]
        h = g.concat(names, out="obs")
        for i, l in enumerate(self.layers):
            h = g.relu(g.linear(h, l, out=f"fc.{i}", prefix=f"fc.{i}"), out=f"fc.{i}.act")
        g.linear(h, self.head, out="logits", prefix="head")
        g.output("logits")
        return g


def collect(tasks, samples_per_task: int, envs: int, seed: int, threads: int, field_cache: str, log=stderr_log):
    """Arrays (one per GROUPS entry, [S, size], label [S], task index [S])."""
    out = {k: [] for k in ("wireless", "mask", "total_snr", "label", "task")}
    t0 = time.perf_counter()
    for k, task in enumerate(tasks):
        env = envs_mod.TaskEnv([task], envs, seed=derive_seed(seed, task.name, "classifier"), threads=threads,
                               field_cache=field_cache)
        rng = np.random.default_rng(derive_seed(seed, task.name, "classifier-headings"))
        got = 0
        while got < samples_per_task:
            ing, done, _ = env.step(heading_of_bin(rng.integers(0, HEADING_BINS, envs)))
            obs = env.obs()
            keep = ~done
            for g in GROUPS:
                out[g].append(obs[g][keep])
            out["label"].append(ing[keep, ING["link_state"]].astype(np.int64))
            out["task"].append(np.full(int(keep.sum()), k))
            got += int(keep.sum())
        if (k + 1) % 20 == 0 or k + 1 == len(tasks):
            log(f"classifier: sampled {k + 1}/{len(tasks)} tasks ({time.perf_counter() - t0:.1f}s)")
    return {k: np.concatenate(v) for k, v in out.items()}


def confusion(labels: np.ndarray, pred: np.ndarray) -> np.ndarray:
    """[3, 3] counts, rows true class, columns predicted."""
    c = np.zeros((3, 3), np.int64)
    np.add.at(c, (labels, pred), 1)
    return c


def fit(model: LinkStateMlp, data: dict, epochs: int, seed: int, lr: float = 3e-3, batch: int = 512) -> list[float]:
    gen = torch.Generator().manual_seed(seed)
    x = {g: torch.as_tensor(data[g]) for g in GROUPS}
    y = torch.as_tensor(data["label"])
    opt = torch.optim.Adam(model.parameters(), lr=lr)
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, T_max=epochs)
    losses = []
    n = len(y)
    for _ in range(epochs):
        perm = torch.randperm(n, generator=gen)
        total = 0.0
        for i in range(0, n, batch):
            idx = perm[i:i + batch]
            loss = nn.functional.cross_entropy(model({g: t[idx] for g, t in x.items()}), y[idx])
            opt.zero_grad()
            loss.backward()
            opt.step()
            total += float(loss) * len(idx)
        sched.step()
        losses.append(total / n)
    return losses


@torch.no_grad()
def predict(model: LinkStateMlp, data: dict) -> np.ndarray:
    return model({g: torch.as_tensor(data[g]) for g in GROUPS}).argmax(-1).numpy()


def metrics(labels: np.ndarray, pred: np.ndarray) -> dict:
    c = confusion(labels, pred)
    recall = [float(c[i, i] / c[i].sum()) if c[i].sum() else float("nan") for i in range(3)]
    return {"samples": int(len(labels)), "accuracy": float(np.mean(labels == pred)),
            "balanced_accuracy": float(np.nanmean(recall)), "recall": dict(zip(CLASSES, recall)),
            "confusion_rows_true_cols_pred": c.tolist(),
            "class_share": dict(zip(CLASSES, (np.bincount(labels, minlength=3) / len(labels)).tolist()))}


def run(a, log=stderr_log) -> dict:
    torch.set_num_threads(max(1, a.torch_threads))
    torch.manual_seed(a.seed)
    t0 = time.perf_counter()
    train_tasks = parse_tasks(a.train_maps, Path(a.maps_dir))
    test_tasks = parse_tasks(a.test_maps, Path(a.maps_dir))
    envs = 16
    train = collect(train_tasks, a.samples_per_task, envs, a.seed, a.threads, a.field_cache, log)
    test = collect(test_tasks, a.samples_per_task, envs, a.seed + 1, a.threads, a.field_cache, log)
    t_data = time.perf_counter() - t0
    model = LinkStateMlp(a.layers)
    losses = fit(model, train, a.epochs, a.seed)
    model.eval()
    res_train = metrics(train["label"], predict(model, train))
    pred = predict(model, test)
    res_test = metrics(test["label"], pred)
    per_map = {}
    for k, t in enumerate(test_tasks):
        per_map.setdefault(t.map_name, []).append(k)
    res_test["per_map_accuracy"] = {
        m: float(np.mean((test["label"] == pred)[np.isin(test["task"], ks)])) for m, ks in per_map.items()}
    config = {"train_maps": a.train_maps, "test_maps": a.test_maps, "samples_per_task": a.samples_per_task,
              "envs": envs, "epochs": a.epochs, "layers": list(a.layers), "seed": a.seed, "lr": 3e-3, "batch": 512,
              "sampling": "heading-uniform decision-step walks in VecEnv (simulator noise), label = true link state"}
    out = Path(a.out)
    wdtm.export(model, out, metadata={"kind": "link_state_classifier", "classes": list(CLASSES), "config": config,
                                      "test_accuracy": res_test["accuracy"]})
    report = {"model": str(out), "config": config, "train": res_train, "test": res_test,
              "final_loss": losses[-1], "seconds": {"data": t_data, "total": time.perf_counter() - t0}}
    js = out.with_suffix(".json")
    js.write_text(json.dumps(report, indent=2) + "\n")
    log(f"classifier: train acc {res_train['accuracy']:.3f}, test ({a.test_maps}) acc {res_test['accuracy']:.3f} "
        f"(balanced {res_test['balanced_accuracy']:.3f}) -> {out}, {js}")
    return report
