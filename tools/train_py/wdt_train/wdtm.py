"""Exporter and reader of `.wdtm` weight files (docs/wdtm_format.md), the format the C++ runtime
(include/wdt/nn/model.hpp) runs. Needs numpy and xxhash; torch is needed only to take weights
from torch modules.

A network is described explicitly with a :class:`WdtmGraph`: each builder call records one op of
the manifest and copies the weights of the given torch module. For the standard recurrent
actor-critic (observation groups -> concat -> MLP -> GRUCell -> actor and critic heads) use
:class:`RecurrentActorCritic`, which is a torch module and knows its own graph::

    net = RecurrentActorCritic({"wireless": 15, "pose": 3}, hidden=(64,), gru=32, actions=3)
    export(net, "models/pirl.wdtm", metadata={"config": cfg})
    f = read("models/pirl.wdtm")          # round trip: f.tensors, f.manifest, f.metadata

Checksum: xxHash64 (seed 0) of every byte before the final 8, computed here with the xxhash
package (:func:`xxh64`) and by wdt::hash64 (libxxhash) in C++.
"""
from __future__ import annotations

import json
import os
import struct
import subprocess
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

import numpy as np
import xxhash

MAGIC = b"WDTM"
VERSION = 1
ENDIAN_MARKER = 0x01020304
HEADER_BYTES = 32
DATA_ALIGN = 16
OPS = ("Linear", "ReLU", "Tanh", "ELU", "Sigmoid", "Softmax", "Concat", "GRUCell", "Conv2d", "Flatten")

# --------------------------------------------------------------------------------------------
# Checksum.


def xxh64(data: bytes, seed: int = 0) -> int:
    """xxHash64 of data: XXH64() of libxxhash, through the xxhash package, as wdt::hash64 in C++."""
    return xxhash.xxh64_intdigest(data, seed)


# --------------------------------------------------------------------------------------------
# Container bytes.


def pack(manifest: Mapping[str, Any] | str, data: bytes) -> bytes:
    """Header + manifest + zero padding + data + checksum (the layout of docs/wdtm_format.md)."""
    text = manifest if isinstance(manifest, str) else json.dumps(manifest, sort_keys=True, separators=(",", ":"))
    mbytes = text.encode("utf-8")
    if len(data) % 4:
        raise ValueError("data section must hold whole float32 values")
    head = struct.pack("<4sIIIQQ", MAGIC, VERSION, ENDIAN_MARKER, 0, len(mbytes), len(data))
    body = head + mbytes
    body += b"\0" * (-len(body) % DATA_ALIGN)
    body += data
    return body + struct.pack("<Q", xxh64(body))


def unpack(blob: bytes, name: str = "<bytes>") -> tuple[dict, bytes]:
    """Checks the container (as the C++ reader does) and returns (manifest dict, data bytes)."""
    if len(blob) < HEADER_BYTES:
        raise ValueError(f"{name}: header: truncated ({len(blob)} bytes)")
    magic, version, marker, reserved, mlen, dlen = struct.unpack_from("<4sIIIQQ", blob, 0)
    if magic != MAGIC:
        raise ValueError(f"{name}: header.magic: bad magic")
    if version != VERSION:
        raise ValueError(f"{name}: header.version: unknown version {version}")
    if marker != ENDIAN_MARKER or reserved != 0:
        raise ValueError(f"{name}: header: bad endianness marker or reserved field")
    data_off = HEADER_BYTES + mlen + (-(HEADER_BYTES + mlen) % DATA_ALIGN)
    total = data_off + dlen + 8
    if len(blob) != total:
        raise ValueError(f"{name}: file: {len(blob)} bytes, header announces {total}")
    (stored,) = struct.unpack_from("<Q", blob, total - 8)
    if stored != xxh64(blob[: total - 8]):
        raise ValueError(f"{name}: checksum: mismatch")
    manifest = json.loads(blob[HEADER_BYTES : HEADER_BYTES + mlen].decode("utf-8"))
    return manifest, bytes(blob[data_off : data_off + dlen])


# --------------------------------------------------------------------------------------------
# Graph builder.


def _f32(t: Any) -> np.ndarray:
    if hasattr(t, "detach"):
        t = t.detach().cpu().numpy()
    a = np.ascontiguousarray(np.asarray(t, dtype="<f4"))
    if not np.all(np.isfinite(a)):
        raise ValueError("non-finite weight")
    return a


@dataclass
class WdtmGraph:
    """Records the ops of a network and the weights they use, in the manifest's terms.

    Every builder method returns the name of the value it defines; values are per-agent vectors
    [n] or maps [C, H, W]. Shapes are tracked so mistakes show here, not in C++.
    """

    inputs: list = field(default_factory=list)
    states: list = field(default_factory=list)
    ops: list = field(default_factory=list)
    outputs: list = field(default_factory=list)
    tensors: dict = field(default_factory=dict)  # name -> float32 array (insertion order kept)
    shapes: dict = field(default_factory=dict)  # value name -> shape tuple

    # -- values ---------------------------------------------------------------------------------
    def _define(self, name: str, shape: Sequence[int]) -> str:
        if name in self.shapes:
            raise ValueError(f"value {name!r} defined twice")
        self.shapes[name] = tuple(int(d) for d in shape)
        return name

    def _auto(self, out: str | None, kind: str) -> str:
        return out or f"{kind.lower()}{len(self.ops)}"

    def _tensor(self, name: str, value: Any) -> str:
        if name in self.tensors:
            raise ValueError(f"tensor {name!r} added twice")
        self.tensors[name] = _f32(value)
        return name

    def _shape(self, v: str) -> tuple:
        if v not in self.shapes:
            raise ValueError(f"value {v!r} is not defined")
        return self.shapes[v]

    def input(self, name: str, shape: int | Sequence[int], offset: Any = None, scale: Any = None) -> str:
        """An observation group. The runtime feeds the model (x - offset) * scale per feature."""
        shape = (shape,) if isinstance(shape, int) else tuple(shape)
        entry: dict = {"name": name, "shape": list(shape)}
        n = int(np.prod(shape))
        if (offset is None) != (scale is None):
            raise ValueError("normalisation needs both offset and scale")
        if offset is not None:
            off, sc = _f32(offset).reshape(-1), _f32(scale).reshape(-1)
            if off.size != n or sc.size != n:
                raise ValueError(f"input {name!r}: offset/scale need {n} entries")
            entry["offset"] = self._tensor(f"norm.{name}.offset", off)
            entry["scale"] = self._tensor(f"norm.{name}.scale", sc)
        self.inputs.append(entry)
        return self._define(name, shape)

    def state(self, name: str, size: int) -> str:
        """A recurrent state of `size` floats (zero at reset); bind its next value with update()."""
        self.states.append({"name": name, "size": int(size), "update": None})
        return self._define(name, (size,))

    def update(self, state: str, value: str) -> None:
        """The value that becomes `state` for the next step."""
        for s in self.states:
            if s["name"] == state:
                if self._shape(value) != (s["size"],):
                    raise ValueError(f"state {state!r}: value {value!r} has shape {self._shape(value)}")
                s["update"] = value
                return
        raise ValueError(f"no state {state!r}")

    def output(self, *values: str) -> None:
        """Marks values as named model outputs (their value names are the output names)."""
        for v in values:
            self._shape(v)
            self.outputs.append(v)

    # -- ops ------------------------------------------------------------------------------------
    def _op(self, kind: str, inputs: Sequence[str], out: str, shape: Sequence[int], **attrs: Any) -> str:
        self.ops.append({"op": kind, "inputs": list(inputs), "outputs": [out], **attrs})
        return self._define(out, shape)

    def linear(self, x: str, module: Any, out: str | None = None, prefix: str | None = None) -> str:
        """y = W x + b with torch.nn.Linear's weight [out, in] and bias [out]."""
        (n_in,) = self._vector(x)
        w = _f32(module.weight)
        if w.shape[1] != n_in:
            raise ValueError(f"Linear expects {w.shape[1]} inputs, {x!r} has {n_in}")
        out = self._auto(out, "linear")
        prefix = prefix or out
        attrs = {"weight": self._tensor(f"{prefix}.weight", w)}
        if module.bias is not None:
            attrs["bias"] = self._tensor(f"{prefix}.bias", module.bias)
        return self._op("Linear", [x], out, (w.shape[0],), **attrs)

    def _vector(self, x: str) -> tuple:
        s = self._shape(x)
        if len(s) != 1:
            raise ValueError(f"value {x!r} has shape {s}; use flatten() first")
        return s

    def relu(self, x: str, out: str | None = None) -> str:
        return self._op("ReLU", [x], self._auto(out, "relu"), self._shape(x))

    def tanh(self, x: str, out: str | None = None) -> str:
        return self._op("Tanh", [x], self._auto(out, "tanh"), self._shape(x))

    def sigmoid(self, x: str, out: str | None = None) -> str:
        return self._op("Sigmoid", [x], self._auto(out, "sigmoid"), self._shape(x))

    def elu(self, x: str, alpha: float = 1.0, out: str | None = None) -> str:
        return self._op("ELU", [x], self._auto(out, "elu"), self._shape(x), alpha=float(alpha))

    def softmax(self, x: str, out: str | None = None) -> str:
        """Softmax over a vector's features (torch.softmax(x, dim=-1) on [batch, n])."""
        return self._op("Softmax", [x], self._auto(out, "softmax"), self._vector(x))

    def activation(self, name: str, x: str, out: str | None = None) -> str:
        """Op by activation name: relu, tanh, elu, sigmoid."""
        return {"relu": self.relu, "tanh": self.tanh, "elu": self.elu, "sigmoid": self.sigmoid}[name](x, out=out)

    def concat(self, xs: Iterable[str], out: str | None = None) -> str:
        xs = list(xs)
        n = sum(self._vector(x)[0] for x in xs)
        return self._op("Concat", xs, self._auto(out, "concat"), (n,))

    def flatten(self, x: str, out: str | None = None) -> str:
        """[C, H, W] -> [C*H*W] in C, H, W order (torch.flatten(x, 1) on NCHW)."""
        return self._op("Flatten", [x], self._auto(out, "flatten"), (int(np.prod(self._shape(x))),))

    def gru_cell(self, x: str, h: str, module: Any, out: str | None = None, prefix: str | None = None) -> str:
        """torch.nn.GRUCell: gates r, z, n in PyTorch's order; returns the new hidden state."""
        (n_in,) = self._vector(x)
        (hs,) = self._vector(h)
        if module.input_size != n_in or module.hidden_size != hs:
            raise ValueError(f"GRUCell({module.input_size}, {module.hidden_size}) does not fit x {n_in}, h {hs}")
        out = self._auto(out, "gru")
        prefix = prefix or out
        attrs = {
            "weight_ih": self._tensor(f"{prefix}.weight_ih", module.weight_ih),
            "weight_hh": self._tensor(f"{prefix}.weight_hh", module.weight_hh),
        }
        if module.bias:
            attrs["bias_ih"] = self._tensor(f"{prefix}.bias_ih", module.bias_ih)
            attrs["bias_hh"] = self._tensor(f"{prefix}.bias_hh", module.bias_hh)
        return self._op("GRUCell", [x, h], out, (hs,), **attrs)

    def conv2d(self, x: str, module: Any, out: str | None = None, prefix: str | None = None) -> str:
        """torch.nn.Conv2d with zero padding, dilation 1, groups 1 (anything else is refused)."""
        s = self._shape(x)
        if len(s) != 3:
            raise ValueError(f"Conv2d needs a [C, H, W] value, {x!r} is {s}")
        if tuple(module.dilation) != (1, 1) or module.groups != 1 or module.padding_mode != "zeros":
            raise ValueError("only dilation 1, groups 1 and zero padding are supported")
        if isinstance(module.padding, str):
            raise ValueError("give Conv2d padding as numbers, not 'same'/'valid'")
        w = _f32(module.weight)
        co, ci, kh, kw = w.shape
        if ci != s[0]:
            raise ValueError(f"Conv2d expects {ci} channels, {x!r} has {s[0]}")
        (sh, sw), (ph, pw) = module.stride, module.padding
        oh, ow = (s[1] + 2 * ph - kh) // sh + 1, (s[2] + 2 * pw - kw) // sw + 1
        out = self._auto(out, "conv")
        prefix = prefix or out
        attrs = {"weight": self._tensor(f"{prefix}.weight", w), "stride": [sh, sw], "padding": [ph, pw]}
        if module.bias is not None:
            attrs["bias"] = self._tensor(f"{prefix}.bias", module.bias)
        return self._op("Conv2d", [x], out, (co, oh, ow), **attrs)

    # -- serialisation --------------------------------------------------------------------------
    def to_bytes(self, metadata: Mapping[str, Any] | None = None) -> bytes:
        for s in self.states:
            if s["update"] is None:
                raise ValueError(f"state {s['name']!r} has no update value")
        if not self.outputs:
            raise ValueError("the graph has no outputs")
        chunks, entries, off = [], [], 0
        for name, arr in self.tensors.items():
            entries.append({"name": name, "shape": list(arr.shape), "offset": off})
            chunks.append(arr.tobytes())
            off += arr.nbytes
        manifest = {
            "format": "wdtm",
            "inputs": self.inputs,
            "states": self.states,
            "ops": self.ops,
            "outputs": self.outputs,
            "tensors": entries,
            "metadata": dict(metadata or {}),
        }
        return pack(manifest, b"".join(chunks))


def actor_critic_graph(net: Any, hidden_size: int, actor_out: str, critic_out: str) -> WdtmGraph:
    """The graph of a recurrent actor-critic module: named input groups with their normalisation
    (attributes groups, offset_<name>, scale_<name>) -> concat -> mlp layers with `activation`
    -> GRUCell `gru` (state "h") -> heads `actor` and `critic`, exported as `actor_out` and
    `critic_out`. Shared by RecurrentActorCritic and the trainer's policy network."""
    g = WdtmGraph()
    names = [g.input(n, size, getattr(net, f"offset_{n}"), getattr(net, f"scale_{n}")) for n, size in net.groups.items()]
    x = g.concat(names, out="obs")
    for i, layer in enumerate(net.mlp):
        x = g.activation(net.activation, g.linear(x, layer, out=f"mlp.{i}", prefix=f"mlp.{i}"), out=f"mlp.{i}.act")
    h = g.state("h", hidden_size)
    h_next = g.gru_cell(x, h, net.gru, out="h_next", prefix="gru")
    g.update("h", h_next)
    g.linear(h_next, net.actor, out=actor_out, prefix="actor")
    g.linear(h_next, net.critic, out=critic_out, prefix="critic")
    g.output(actor_out, critic_out)
    return g


def _git_revision() -> str | None:
    try:
        return subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=os.path.dirname(__file__), capture_output=True, text=True, timeout=5, check=True
        ).stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        return None


def export(
    model: Any,
    path: str | os.PathLike,
    inputs: Mapping[str, int | Sequence[int]] | None = None,
    normalisation: Mapping[str, tuple[Any, Any]] | None = None,
    metadata: Mapping[str, Any] | None = None,
) -> Path:
    """Writes a `.wdtm` file and returns its path.

    model: a WdtmGraph, or an object with ``wdtm_graph(inputs=..., normalisation=...)`` (as
    RecurrentActorCritic) returning one; inputs / normalisation are passed to that method
    (normalisation: group -> (offset, scale), the runtime computing (x - offset) * scale).
    metadata: free-form JSON-able dict; "git_revision" is added when known and absent.
    """
    if isinstance(model, WdtmGraph):
        if inputs is not None or normalisation is not None:
            raise ValueError("a WdtmGraph already names its inputs and normalisation")
        graph = model
    elif hasattr(model, "wdtm_graph"):
        graph = model.wdtm_graph(inputs=inputs, normalisation=normalisation)
    else:
        raise TypeError("export() needs a WdtmGraph or a module with wdtm_graph()")
    meta = dict(metadata or {})
    if "git_revision" not in meta:
        rev = _git_revision()
        if rev:
            meta["git_revision"] = rev
    blob = graph.to_bytes(meta)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + f".tmp.{os.getpid()}")
    tmp.write_bytes(blob)
    os.replace(tmp, path)  # atomic: a reader never sees half a file
    return path


@dataclass
class WdtmFile:
    """A `.wdtm` file read back: manifest (dict), tensors by name (float32 arrays), metadata."""

    version: int
    manifest: dict
    tensors: dict
    metadata: dict


def read(path: str | os.PathLike) -> WdtmFile:
    """Reads and checks a `.wdtm` file (container, checksum, tensor bounds, finite values)."""
    blob = Path(path).read_bytes()
    manifest, data = unpack(blob, str(path))
    tensors = {}
    for t in manifest["tensors"]:
        n = int(np.prod(t["shape"]))
        off = t["offset"]
        if off % 4 or off + 4 * n > len(data):
            raise ValueError(f"{path}: tensors[{t['name']}]: out of the data section")
        arr = np.frombuffer(data, dtype="<f4", count=n, offset=off).reshape(t["shape"]).copy()
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"{path}: tensors[{t['name']}]: non-finite weight")
        tensors[t["name"]] = arr
    return WdtmFile(VERSION, manifest, tensors, manifest.get("metadata", {}))


# --------------------------------------------------------------------------------------------
# The standard recurrent actor-critic.


try:  # torch is needed only for modules; reading and writing files needs numpy alone
    import torch
    from torch import nn
except ImportError:  # pragma: no cover
    torch = None

if torch is not None:

    class RecurrentActorCritic(nn.Module):
        """obs groups -> normalise -> concat -> MLP -> GRUCell -> actor head (logits) & critic head.

        forward(obs, h) takes raw observations (dict of [B, n] tensors) and h [B, gru] and returns
        (logits, value, h_next). The exported graph has inputs named after the groups (with the
        normalisation), state "h", and outputs "actor" [actions] and "critic" [1].
        """

        def __init__(
            self,
            groups: Mapping[str, int],
            hidden: Sequence[int] = (64,),
            gru: int = 32,
            actions: int = 3,
            activation: str = "tanh",
            normalisation: Mapping[str, tuple[Any, Any]] | None = None,
        ):
            super().__init__()
            self.groups = dict(groups)
            self.activation = activation
            self.gru_size = gru
            for g, n in self.groups.items():
                off, sc = (normalisation or {}).get(g, (np.zeros(n), np.ones(n)))
                self.register_buffer(f"offset_{g}", torch.as_tensor(np.asarray(off, np.float32)).reshape(n))
                self.register_buffer(f"scale_{g}", torch.as_tensor(np.asarray(sc, np.float32)).reshape(n))
            layers, n_in = [], sum(self.groups.values())
            for n in hidden:
                layers.append(nn.Linear(n_in, n))
                n_in = n
            self.mlp = nn.ModuleList(layers)
            self.gru = nn.GRUCell(n_in, gru)
            self.actor = nn.Linear(gru, actions)
            self.critic = nn.Linear(gru, 1)

        def _act(self, x):
            return {"relu": torch.relu, "tanh": torch.tanh, "elu": torch.nn.functional.elu, "sigmoid": torch.sigmoid}[
                self.activation
            ](x)

        def forward(self, obs: Mapping[str, Any], h):
            xs = [(obs[g] - getattr(self, f"offset_{g}")) * getattr(self, f"scale_{g}") for g in self.groups]
            x = torch.cat(xs, dim=-1)
            for layer in self.mlp:
                x = self._act(layer(x))
            h_next = self.gru(x, h)
            return self.actor(h_next), self.critic(h_next), h_next

        def wdtm_graph(self, inputs=None, normalisation=None) -> WdtmGraph:
            if inputs is not None and dict(inputs) != self.groups:
                raise ValueError(f"inputs {dict(inputs)} differ from the module's groups {self.groups}")
            if normalisation is not None:
                raise ValueError("RecurrentActorCritic carries its normalisation; pass it to the constructor")
            return actor_critic_graph(self, self.gru_size, actor_out="actor", critic_out="critic")
