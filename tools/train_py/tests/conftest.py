"""Shared test set-up: the suite must leave the work tree as it found it (`git status` clean)."""
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]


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
