"""`python -m wdt_train classifier`: the WAN baseline's link-state classifier (tools/train_py/README.md).

Dataset: for every task (map, target) of the training maps (default A..O) 16 envs walk with
primitive actions shaped like WAN's (WalkBehaviour: runs of forward moves and of turns) through
VecEnv, so the observations carry the simulator's own measurement noise (1 dB on SNR, 2/4 deg on
LOS/NLOS angles, AoA relative to the robot's heading). Every observation is kept in its walk's
stream, in order (collect()): the model sees the history WAN sees, one observation per act().
Its label is the true link state of the cell it was taken at (the reward column "link_state" of
the step that led there, outage read as 2); an episode's first observation has none and is fed
but not scored.

Model: (x - offset) * scale -> Linear-ReLU (default 32) -> GRU cell (state "h", 32) -> "logits" [3]
(0 LOS, 1 1-NLOS, 2 2+-NLOS); `--model mlp` drops the GRU (the last observation only). The
normalisation lives in the .wdtm file: angles / pi, SNR and total SNR / 50 dB. The predecessor's
"SNR / strongest SNR" is not a per-feature affine map, which is all the format's normalisation
expresses; the network gets the total SNR and the mask instead and can form the ratios itself.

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
    """Observation streams of primitive-action walks, one column per (task, env).

    Returns {group: [T, C, size], "label": [T, C], "valid": [T, C], "start": [T, C], "task": [C]}:
    row t is the observation the robot has before its t-th action, as WAN's act() sees it (row 0 an
    episode's first). "start" marks an episode's first observation (the history restarts there,
    as WanNavigator::reset restarts it); "label" is the true link state of the cell the observation
    was taken at and "valid" says whether it is known: the first observation of an episode has no
    label (the reward column l_{t+1} belongs to a step), so it is fed to the model but not scored.
    """
    steps = max(2, samples_per_task // envs)
    cols = {g: [] for g in GROUPS}
    labels, valid, start, task_of = [], [], [], []
    t0 = time.perf_counter()
    for k, task in enumerate(tasks):
        env = envs_mod.TaskEnv([task], envs, seed=derive_seed(seed, task.name, "classifier"), threads=threads,
                               field_cache=field_cache)
        walker = WalkBehaviour(envs, derive_seed(seed, task.name, "classifier-walk"))
        seq = {g: [] for g in GROUPS}
        lab, val, st = [], [], []
        first = np.ones(envs, bool)
        label = np.zeros(envs, np.int64)
        for _ in range(steps):
            obs = env.obs()
            for g in GROUPS:
                seq[g].append(obs[g])
            lab.append(label.copy())
            val.append(~first)
            st.append(first.copy())
            ing, done = env.step_primitive(walker.next())
            label = ing[:, ING["link_state"]].astype(np.int64)
            first = done  # auto-reset: the next observation is a new episode's first
            walker.restart(done)
        for g in GROUPS:
            cols[g].append(np.stack(seq[g]))
        labels.append(np.stack(lab))
        valid.append(np.stack(val))
        start.append(np.stack(st))
        task_of.append(np.full(envs, k))
        if (k + 1) % 20 == 0 or k + 1 == len(tasks):
            log(f"classifier: sampled {k + 1}/{len(tasks)} tasks ({time.perf_counter() - t0:.1f}s)")
    out = {g: np.concatenate(v, axis=1) for g, v in cols.items()}
    out.update(label=np.concatenate(labels, axis=1), valid=np.concatenate(valid, axis=1),
               start=np.concatenate(start, axis=1), task=np.concatenate(task_of))
    return out


class WalkBehaviour:
    """The walks the samples come from, shaped like WAN's own: runs of forward moves (1..8) and of
    turns to one side (1..9 steps of 10 deg), drawn per env from a seeded generator."""

    def __init__(self, envs: int, seed: int):
        self.rng = np.random.default_rng(seed)
        self.action = np.zeros(envs, np.int32)
        self.left = np.zeros(envs, np.int64)

    def restart(self, done: np.ndarray) -> None:
        self.left[done] = 0

    def next(self) -> np.ndarray:
        new = self.left <= 0
        n = int(new.sum())
        if n:
            forward = self.rng.random(n) < 0.6
            self.action[new] = np.where(forward, 0, self.rng.integers(1, 3, n))
            self.left[new] = np.where(forward, self.rng.integers(1, 9, n), self.rng.integers(1, 10, n))
        self.left -= 1
        return self.action.copy()


def confusion(labels: np.ndarray, pred: np.ndarray) -> np.ndarray:
    """[3, 3] counts, rows true class, columns predicted."""
    c = np.zeros((3, 3), np.int64)
    np.add.at(c, (labels, pred), 1)
    return c


class LinkStateGru(nn.Module):
    """Raw (wireless, mask, total_snr) of one step + hidden state h -> (logits [3], h_next): the
    normalised observation through Linear-ReLU into a GRU cell, the logits read from its state. The
    GRU carries the history WAN has seen since the episode started (exported state "h", zero at
    WanNavigator::reset), so SNR and AoA changes over the last steps take part in the decision."""

    def __init__(self, layers=(32,), hidden: int = 32):
        super().__init__()
        for g, (off, sc) in normalisation().items():
            self.register_buffer(f"offset_{g}", torch.as_tensor(off))
            self.register_buffer(f"scale_{g}", torch.as_tensor(sc))
        mods, n = [], sum(GROUPS.values())
        for w in layers:
            mods.append(nn.Linear(n, int(w)))
            n = int(w)
        self.layers = nn.ModuleList(mods)
        self.hidden = int(hidden)
        self.gru = nn.GRUCell(n, self.hidden)
        self.head = nn.Linear(self.hidden, len(CLASSES))

    def forward(self, x: dict[str, torch.Tensor], h: torch.Tensor):
        z = torch.cat([(x[g] - getattr(self, f"offset_{g}")) * getattr(self, f"scale_{g}") for g in GROUPS], -1)
        for l in self.layers:
            z = torch.relu(l(z))
        h_next = self.gru(z, h)
        return self.head(h_next), h_next

    def wdtm_graph(self, inputs=None, normalisation=None) -> wdtm.WdtmGraph:
        g = wdtm.WdtmGraph()
        names = [g.input(n, s, getattr(self, f"offset_{n}"), getattr(self, f"scale_{n}")) for n, s in GROUPS.items()]
        z = g.concat(names, out="obs")
        for i, l in enumerate(self.layers):
            z = g.relu(g.linear(z, l, out=f"fc.{i}", prefix=f"fc.{i}"), out=f"fc.{i}.act")
        h = g.state("h", self.hidden)
        h_next = g.gru_cell(z, h, self.gru, out="gru", prefix="gru")
        g.update("h", h_next)
        g.linear(h_next, self.head, out="logits", prefix="head")
        g.output("logits")
        return g


def stream_logits(model: nn.Module, data: dict, t0: int, t1: int, h: torch.Tensor | None):
    """Logits [t1 - t0, C, 3] of rows t0..t1 of the streams and the state after them (an MLP: None).
    The state restarts at zero where "start" is set, as it does at WanNavigator::reset."""
    out = []
    for t in range(t0, t1):
        x = {g: torch.as_tensor(data[g][t]) for g in GROUPS}
        if isinstance(model, LinkStateGru):
            keep = torch.as_tensor(~data["start"][t], dtype=torch.float32).unsqueeze(-1)
            h = (torch.zeros(len(keep), model.hidden) if h is None else h) * keep
            logits, h = model(x, h)
        else:
            logits = model(x)
        out.append(logits)
    return torch.stack(out), h


def fit(model: nn.Module, data: dict, epochs: int, seed: int, lr: float = 3e-3, batch: int = 512,
        chunk: int = 32) -> list[float]:
    """Adam on the cross entropy of the labelled rows. The streams are cut into chunks of `chunk` steps
    (truncated back-propagation through time) over column batches of `batch`; the state runs on
    from one chunk to the next, detached, so the network learns from histories as long as WAN's."""
    gen = torch.Generator().manual_seed(seed)
    y = torch.as_tensor(data["label"])
    w = torch.as_tensor(data["valid"], dtype=torch.float32)
    opt = torch.optim.Adam(model.parameters(), lr=lr)
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, T_max=epochs)
    losses = []
    steps, cols = y.shape
    for _ in range(epochs):
        perm = torch.randperm(cols, generator=gen).numpy()
        total, count = 0.0, 0.0
        for i in range(0, cols, batch):
            idx = perm[i:i + batch]
            part = {g: data[g][:, idx] for g in (*GROUPS, "start")}
            h = None
            for t0 in range(0, steps, chunk):
                t1 = min(steps, t0 + chunk)
                logits, h = stream_logits(model, part, t0, t1, h)
                if h is not None:
                    h = h.detach()
                wt = w[t0:t1, idx]
                ce = nn.functional.cross_entropy(logits.reshape(-1, 3), y[t0:t1, idx].reshape(-1), reduction="none")
                loss = (ce * wt.reshape(-1)).sum() / wt.sum().clamp(min=1.0)
                opt.zero_grad()
                loss.backward()
                opt.step()
                total += float(loss) * float(wt.sum())
                count += float(wt.sum())
        sched.step()
        losses.append(total / max(count, 1.0))
    return losses


@torch.no_grad()
def predict(model: nn.Module, data: dict) -> np.ndarray:
    """Predicted class [T, C] of every row (the streams run from their first row)."""
    logits, _ = stream_logits(model, data, 0, data["label"].shape[0], None)
    return logits.argmax(-1).numpy()


def metrics(labels: np.ndarray, pred: np.ndarray) -> dict:
    c = confusion(labels, pred)
    recall = [float(c[i, i] / c[i].sum()) if c[i].sum() else float("nan") for i in range(3)]
    return {"samples": int(len(labels)), "accuracy": float(np.mean(labels == pred)),
            "balanced_accuracy": float(np.nanmean(recall)), "recall": dict(zip(CLASSES, recall)),
            "confusion_rows_true_cols_pred": c.tolist(),
            "class_share": dict(zip(CLASSES, (np.bincount(labels, minlength=3) / len(labels)).tolist()))}


def runtime_predict(model_file: str, data: dict) -> np.ndarray:
    """Predicted class [T, C] of a .wdtm classifier run by the C++ runtime (wdt.NnModel) over the
    streams, its state restarted where an episode starts: how WAN runs it (outage rows included)."""
    from wdt_train.envs import native
    m = native().NnModel(str(model_file))
    steps, cols = data["label"].shape
    state = m.new_state(cols)
    pred = np.zeros((steps, cols), np.int64)
    for t in range(steps):
        for c in np.flatnonzero(data["start"][t]):
            state.reset(int(c))
        out = m.step({g: np.ascontiguousarray(data[g][t]) for g in GROUPS}, state)
        pred[t] = np.asarray(out["logits"]).argmax(-1)
    return pred


def scored(data: dict, pred: np.ndarray, tasks) -> dict:
    """metrics() over the labelled rows, with the accuracy per map."""
    v = data["valid"]
    res = metrics(data["label"][v], pred[v])
    per_map: dict[str, list[int]] = {}
    for k, t in enumerate(tasks):
        per_map.setdefault(t.map_name, []).append(k)
    hit = (data["label"] == pred) & v
    res["per_map_accuracy"] = {}
    for name, ks in per_map.items():
        cols = np.isin(data["task"], ks)
        res["per_map_accuracy"][name] = float(hit[:, cols].sum() / max(1, v[:, cols].sum()))
    return res


def _write_json_atomic(path: Path, obj) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(obj, indent=2) + "\n")
    tmp.replace(path)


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
    model = LinkStateGru(a.layers, a.hidden) if a.model == "gru" else LinkStateMlp(a.layers)
    losses = fit(model, train, a.epochs, a.seed, lr=a.lr, batch=a.batch, chunk=a.chunk)
    model.eval()
    res_train = scored(train, predict(model, train), train_tasks)
    res_test = scored(test, predict(model, test), test_tasks)
    compared = {}
    for other in a.compare:
        compared[other] = scored(test, runtime_predict(other, test), test_tasks)
        log(f"classifier: {other} on the same test streams: acc {compared[other]['accuracy']:.3f} "
            f"(balanced {compared[other]['balanced_accuracy']:.3f})")
    config = {"train_maps": a.train_maps, "test_maps": a.test_maps, "samples_per_task": a.samples_per_task,
              "envs": envs, "epochs": a.epochs, "model": a.model, "layers": list(a.layers),
              "hidden": a.hidden if a.model == "gru" else None, "seed": a.seed, "lr": a.lr, "batch": a.batch,
              "chunk": a.chunk,
              "sampling": "primitive-action walks in VecEnv (runs of forward moves and turns, simulator noise), "
                          "label = true link state of the observation's cell"}
    out = Path(a.out)
    wdtm.export(model, out, metadata={"kind": "link_state_classifier", "classes": list(CLASSES), "config": config,
                                      "test_accuracy": res_test["accuracy"]})
    report = {"model": str(out), "config": config, "train": res_train, "test": res_test,
              "compared_on_test": compared, "final_loss": losses[-1],
              "seconds": {"data": t_data, "total": time.perf_counter() - t0}}
    js = out.with_suffix(".json")
    _write_json_atomic(js, report)
    log(f"classifier: train acc {res_train['accuracy']:.3f}, test ({a.test_maps}) acc {res_test['accuracy']:.3f} "
        f"(balanced {res_test['balanced_accuracy']:.3f}) -> {out}, {js}")
    return report
