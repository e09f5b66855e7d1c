"""Writes the C++ runtime's parity fixtures into tests/data/nn/ (committed, so the gtest needs no
torch): for each architecture a `<name>.wdtm` with random weights and `<name>.golden.json` with
the raw inputs of every step, the agents reset before it, and PyTorch's outputs and hidden
states after it.

    python -m wdt_train.make_golden [--out tests/data/nn]

Architectures: "mlp" (two groups, one normalised, ELU/Sigmoid/Softmax/Tanh heads), "gru_ac"
(RecurrentActorCritic: MLP + GRUCell actor-critic), "conv" (Conv2d + Flatten + MLP on a map
input plus a vector group). Values are written with 9 significant digits, which round-trips
float32 exactly.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import torch
from torch import nn

from wdt_train import wdtm

BATCH = 3
STEPS = 5
RESETS = {3: [1]}  # step -> agents whose hidden state is zeroed before that step


def _randomise(module: nn.Module, gen: torch.Generator, bound: float = 0.5) -> None:
    """Weights uniform in [-bound, bound]: larger than torch's defaults, so activations leave
    their linear range and a wrong gate order or layout cannot hide."""
    with torch.no_grad():
        for p in module.parameters():
            p.copy_(torch.empty_like(p).uniform_(-bound, bound, generator=gen))


class Mlp(nn.Module):
    """wireless (normalised) + odom -> Linear ELU(0.7) -> Linear Sigmoid -> probs (Softmax), value (Tanh)."""

    def __init__(self, gen: torch.Generator):
        super().__init__()
        self.offset = torch.empty(15).uniform_(-20, 20, generator=gen)
        self.scale = torch.empty(15).uniform_(0.02, 0.2, generator=gen)
        self.fc1, self.fc2 = nn.Linear(19, 32), nn.Linear(32, 16)
        self.pi, self.v = nn.Linear(16, 4), nn.Linear(16, 1, bias=False)

    def forward(self, obs, h=None):
        x = torch.cat([(obs["wireless"] - self.offset) * self.scale, obs["odom"]], dim=-1)
        x = torch.sigmoid(self.fc2(nn.functional.elu(self.fc1(x), alpha=0.7)))
        return {"probs": torch.softmax(self.pi(x), dim=-1), "value": torch.tanh(self.v(x))}, None

    def graph(self) -> wdtm.WdtmGraph:
        g = wdtm.WdtmGraph()
        w = g.input("wireless", 15, self.offset, self.scale)
        o = g.input("odom", 4)
        x = g.concat([w, o])
        x = g.sigmoid(g.linear(g.elu(g.linear(x, self.fc1, prefix="fc1"), alpha=0.7), self.fc2, prefix="fc2"))
        g.softmax(g.linear(x, self.pi, prefix="pi"), out="probs")
        g.tanh(g.linear(x, self.v, prefix="v"), out="value")
        g.output("probs", "value")
        return g


class GruAc(nn.Module):
    """The standard recurrent actor-critic of wdtm.RecurrentActorCritic."""

    def __init__(self, gen: torch.Generator):
        super().__init__()
        off = torch.empty(15).uniform_(-30, 30, generator=gen)
        sc = torch.empty(15).uniform_(0.02, 0.1, generator=gen)
        self.net = wdtm.RecurrentActorCritic(
            {"wireless": 15, "pose": 3}, hidden=(32, 24), gru=16, actions=3, activation="relu",
            normalisation={"wireless": (off.numpy(), sc.numpy())},
        )

    def forward(self, obs, h):
        logits, value, h_next = self.net(obs, h)
        return {"actor": logits, "critic": value}, h_next

    def graph(self) -> wdtm.WdtmGraph:
        return self.net.wdtm_graph()


class Conv(nn.Module):
    """map [2,8,8] -> Conv(3x3, s2, p1) ReLU -> Conv(3x2, s(1,2), p(1,0)) Tanh -> Flatten, + vec -> MLP."""

    def __init__(self, gen: torch.Generator):
        super().__init__()
        self.c1 = nn.Conv2d(2, 4, 3, stride=2, padding=1)
        self.c2 = nn.Conv2d(4, 3, (3, 2), stride=(1, 2), padding=(1, 0))
        self.fc = nn.Linear(3 * 4 * 2 + 5, 16)
        self.pi, self.v = nn.Linear(16, 5), nn.Linear(16, 1)

    def forward(self, obs, h=None):
        m = torch.tanh(self.c2(torch.relu(self.c1(obs["map"]))))
        x = torch.cat([torch.flatten(m, 1), obs["vec"]], dim=-1)
        x = torch.relu(self.fc(x))
        return {"actor": self.pi(x), "critic": self.v(x)}, None

    def graph(self) -> wdtm.WdtmGraph:
        g = wdtm.WdtmGraph()
        m = g.input("map", (2, 8, 8))
        v = g.input("vec", 5)
        m = g.tanh(g.conv2d(g.relu(g.conv2d(m, self.c1, prefix="c1")), self.c2, prefix="c2"))
        x = g.relu(g.linear(g.concat([g.flatten(m), v]), self.fc, prefix="fc"))
        g.linear(x, self.pi, out="actor", prefix="pi")
        g.linear(x, self.v, out="critic", prefix="v")
        g.output("actor", "critic")
        return g


def _inputs(name: str, gen: torch.Generator) -> dict:
    shapes = {
        "mlp": {"wireless": (15,), "odom": (4,)},
        "gru_ac": {"wireless": (15,), "pose": (3,)},
        "conv": {"map": (2, 8, 8), "vec": (5,)},
    }[name]
    scale = {"wireless": 40.0}
    return {k: torch.randn((BATCH, *s), generator=gen) * scale.get(k, 1.0) for k, s in shapes.items()}


def _fmt(t: torch.Tensor) -> list:
    return [float("%.9g" % v) for v in t.detach().numpy().astype(np.float32).reshape(-1)]


def build(name: str, seed: int) -> tuple[nn.Module, torch.Generator]:
    gen = torch.Generator().manual_seed(seed)
    net = {"mlp": Mlp, "gru_ac": GruAc, "conv": Conv}[name](gen)
    _randomise(net, gen)
    return net.eval(), gen


def golden(name: str, seed: int, out: Path) -> None:
    net, gen = build(name, seed)
    graph = net.graph()
    wdtm.export(graph, out / f"{name}.wdtm", metadata={"fixture": name, "seed": seed, "git_revision": "fixture"})
    hidden = 16 if name == "gru_ac" else 0
    h = torch.zeros(BATCH, hidden) if hidden else None
    steps = []
    with torch.no_grad():
        for t in range(STEPS):
            for a in RESETS.get(t, []) if h is not None else []:
                h[a] = 0.0
            obs = _inputs(name, gen)
            # Round inputs to what the file holds, so torch sees exactly what C++ will read.
            obs = {k: torch.tensor(np.array(_fmt(v), np.float32).reshape(v.shape)) for k, v in obs.items()}
            outs, h_next = net(obs, h)
            step = {
                "reset": RESETS.get(t, []) if h is not None else [],
                "inputs": {k: _fmt(v) for k, v in obs.items()},
                "outputs": {k: _fmt(v) for k, v in outs.items()},
                "states": {"h": _fmt(h_next)} if h_next is not None else {},
            }
            steps.append(step)
            h = h_next
    doc = {"model": f"{name}.wdtm", "batch": BATCH, "steps": steps}
    (out / f"{name}.golden.json").write_text(json.dumps(doc, separators=(",", ":")) + "\n")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    root = Path(__file__).resolve().parents[3]
    ap.add_argument("--out", type=Path, default=root / "tests" / "data" / "nn")
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    torch.set_num_threads(1)
    for i, name in enumerate(("mlp", "gru_ac", "conv")):
        golden(name, 1000 + i, args.out)
    total = sum(p.stat().st_size for p in args.out.iterdir() if p.is_file())
    print(f"wrote {args.out} ({total} bytes)")


if __name__ == "__main__":
    main()
