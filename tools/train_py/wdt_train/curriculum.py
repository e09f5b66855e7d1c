"""The training curriculum of section V: tasks A1, A2, ..., A10, B1, ..., O10 in order; each task
runs until more than 6 of the last 10 episodes succeeded, or for at most max_episodes episodes
(1000 in the paper)."""
from __future__ import annotations

import re
from collections import deque
from dataclasses import dataclass
from pathlib import Path

TRAIN_MAPS = tuple("ABCDEFGHIJKLMNO")
TEST_MAPS = tuple("PQRSTU")


@dataclass(frozen=True)
class TaskRef:
    """One curriculum task: a map file and a target id (1-based, as "A3")."""

    map_file: Path
    map_name: str
    target_id: int

    @property
    def name(self) -> str:
        return f"{self.map_name}{self.target_id}"


def expand_maps(spec: str) -> list[str]:
    """'A..O' -> ['A', ..., 'O']; 'A,C,E' -> ['A', 'C', 'E']; combinations 'A..C,F'."""
    out: list[str] = []
    for part in (p.strip() for p in spec.split(",")):
        if not part:
            continue
        m = re.fullmatch(r"([A-Za-z])\.\.([A-Za-z])", part)
        if m:
            a, b = m.group(1).upper(), m.group(2).upper()
            if a > b:
                raise ValueError(f"map range {part!r}: start after end")
            out += [chr(c) for c in range(ord(a), ord(b) + 1)]
        else:
            out.append(part)
    return out


GEN_FLOORS = re.compile(r"gen:(\d+)(?::(\d+))?")
FLOORS_DIR = Path(".cache/wdt/floors")  # where wdt_bench --maps gen:N keeps them (its default --cache-dir)


def parse_tasks(spec: str, maps_dir: Path, target_ids=None, floors_dir: Path = FLOORS_DIR) -> list[TaskRef]:
    """Tasks from a spec of maps ('A..O') and/or single tasks ('A3', 'room:1' for a map file or
    name with an explicit target). Without an explicit target, every target of the map file in
    file order (target_ids, if given, restricts them). Map names resolve to maps_dir/<name>.yaml;
    anything ending in .yaml is a path. 'gen:N' / 'gen:N:SEED': the N generated test floors of
    wdt_bench --maps gen:N[:SEED] (made by the C++ generator under floors_dir, or reused)."""
    from wdt_train.envs import native, read_target_ids  # lazy: keeps this module importable without wdt

    items: list[str] = []
    for item in expand_maps(spec):
        if item.startswith("gen:"):
            if not GEN_FLOORS.fullmatch(item):
                native().generated_floors(item, str(floors_dir))  # raises the C++ one-line error
            items += [str(f) for f in native().generated_floors(item, str(floors_dir))]
        else:
            items.append(item)
    tasks: list[TaskRef] = []
    for item in items:
        explicit = None
        m = re.fullmatch(r"([A-Z])(\d+)", item)
        if m:
            name, explicit = m.group(1), int(m.group(2))
        elif ":" in item:
            name, t = item.rsplit(":", 1)
            explicit = int(t)
        else:
            name = item
        f = Path(name) if name.endswith(".yaml") else maps_dir / f"{name}.yaml"
        if not f.is_file():
            raise FileNotFoundError(f"{f}: map file not found (task spec {item!r})")
        ids = read_target_ids(f)
        label = f.stem if name.endswith(".yaml") else name
        if explicit is not None:
            if explicit not in ids:
                raise ValueError(f"{f}: targets: no target with id {explicit} (task spec {item!r})")
            tasks.append(TaskRef(f.resolve(), label, explicit))
        else:
            tasks += [TaskRef(f.resolve(), label, i) for i in ids if target_ids is None or i in target_ids]
    if not tasks:
        raise ValueError(f"task spec {spec!r}: no tasks")
    return tasks


class SuccessWindow:
    """Stop rule of a task: more than `need` successes among the last `window` episodes."""

    def __init__(self, window: int = 10, need: int = 6):
        self.window, self.need = window, need
        self.last: deque = deque(maxlen=window)

    def add(self, success: bool) -> None:
        self.last.append(bool(success))

    @property
    def solved(self) -> bool:
        return len(self.last) == self.window and sum(self.last) > self.need

    @property
    def rate(self) -> float:
        return sum(self.last) / len(self.last) if self.last else 0.0
