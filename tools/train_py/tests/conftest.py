"""Shared test set-up: the suite must leave the work tree as it found it (`git status` clean)."""
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]
ROOM = ROOT / "tests" / "data" / "scene" / "room.yaml"


def _stray_fields():
    """Field-cache files in the folders a test run starts from (they belong in tmp_path)."""
    folders = {pathlib.Path.cwd(), ROOT, ROOT / "tools" / "train_py", ROOT / "tools" / "train_py" / "tests"}
    return {p for d in folders if d.is_dir() for p in d.glob("field_*.wdtf")}


@pytest.fixture(autouse=True, scope="session")
def no_fields_left_in_the_work_tree():
    before = _stray_fields()
    yield
    left = sorted(str(p) for p in _stray_fields() - before)
    assert not left, f"the test wrote traced fields outside tmp_path: {left}"


@pytest.fixture(scope="module")
def room(tmp_path_factory):
    """The test room and its target-1 field, traced cheaply into tmp_path (not into the cwd)."""
    wdt = pytest.importorskip("wdt")
    plan = wdt.load_floor_plan(str(ROOM))
    cache = str(tmp_path_factory.mktemp("fields"))
    field = wdt.load_or_trace_field(plan, 0, cache, rays=20000, max_depth=2, threads=1)
    return plan, field
