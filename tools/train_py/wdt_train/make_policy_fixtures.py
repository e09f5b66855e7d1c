"""Writes the small .wdtm fixtures of the C++ navigator tests (tests/data/policy/).

  const_heading.wdtm   a policy with the trainer's input groups whose logits always pick bin 6 of
                       24 (90 deg left): checks the Learned navigator's plumbing and bin mapping
  always_los.wdtm      a link-state classifier that always says LOS (WAN follows the AoA)
  always_nlos2.wdtm    one that always says 2+-NLOS (WAN explores)

Run: python -m wdt_train.make_policy_fixtures (deterministic output).
"""
from __future__ import annotations

import pathlib

import torch

from wdt_train import wdtm
from wdt_train.classifier import GROUPS as CLASSIFIER_GROUPS
from wdt_train.contract import OBS_GROUPS

OUT = pathlib.Path(__file__).resolve().parents[3] / "tests" / "data" / "policy"


def _linear(n_in: int, n_out: int, bias: list[float] | None = None) -> torch.nn.Linear:
    lin = torch.nn.Linear(n_in, n_out)
    with torch.no_grad():
        lin.weight.zero_()
        lin.bias.zero_()
        if bias is not None:
            lin.bias.copy_(torch.tensor(bias))
    return lin


def const_heading(path: pathlib.Path, bin_index: int = 6, bins: int = 24) -> None:
    g = wdtm.WdtmGraph()
    xs = [g.input(name, size) for name, size in OBS_GROUPS.items()]
    h = g.state("h", 4)
    x = g.concat(xs, out="obs")
    torch.manual_seed(0)
    enc = torch.nn.Linear(sum(OBS_GROUPS.values()), 8)
    e = g.tanh(g.linear(x, enc, out="enc"), out="enc_act")
    gru = torch.nn.GRUCell(8, 4)
    h2 = g.gru_cell(e, h, gru, out="h_next")
    g.update("h", h2)
    logits = [0.0] * bins
    logits[bin_index] = 5.0
    g.linear(h2, _linear(4, bins, logits), out="logits")
    g.linear(h2, _linear(4, 1), out="value")
    g.output("logits", "value")
    path.write_bytes(g.to_bytes({"heading_bins": bins, "policy": "fixture"}))


def classifier(path: pathlib.Path, label: int) -> None:
    g = wdtm.WdtmGraph()
    xs = [g.input(name, size) for name, size in CLASSIFIER_GROUPS.items()]
    x = g.concat(xs, out="obs")
    logits = [0.0, 0.0, 0.0]
    logits[label] = 5.0
    g.linear(x, _linear(sum(CLASSIFIER_GROUPS.values()), 3, logits), out="logits")
    g.output("logits")
    path.write_bytes(g.to_bytes({"classes": ["los", "nlos1", "nlos2"], "fixture": True}))


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    const_heading(OUT / "const_heading.wdtm")
    classifier(OUT / "always_los.wdtm", 0)
    classifier(OUT / "always_nlos2.wdtm", 2)
    print(f"wrote fixtures to {OUT}")


if __name__ == "__main__":
    main()
