"""Atomic writes: the target appears whole or not at all, with the permissions of a normally created file."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest

from bipedsim.atomic import atomic_path, write_json_atomic


def test_written_file_has_umask_permissions(tmp_path: Path) -> None:
    old = os.umask(0o022)
    try:
        write_json_atomic(tmp_path / "report.json", {"a": 1})
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "report.json").stat().st_mode) == 0o644
    assert (tmp_path / "report.json").read_text() == '{\n "a": 1\n}\n'


def test_failed_write_leaves_neither_target_nor_temporary(tmp_path: Path) -> None:
    with pytest.raises(RuntimeError), atomic_path(tmp_path / "out.txt") as tmp:
        tmp.write_text("half")
        raise RuntimeError("interrupted")
    assert list(tmp_path.iterdir()) == []
