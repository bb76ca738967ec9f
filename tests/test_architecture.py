"""The architecture contracts of pyproject.toml (import-linter) hold, and catch an upward import."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
LINT_IMPORTS = Path(sys.executable).with_name("lint-imports")

pytestmark = pytest.mark.skipif(not LINT_IMPORTS.exists(), reason="import-linter is not installed")


def _lint(tree: Path) -> subprocess.CompletedProcess[str]:
    env = {"PYTHONPATH": str(tree), "PATH": "/usr/bin:/bin"}
    return subprocess.run([str(LINT_IMPORTS), "--no-cache", str(tree / "pyproject.toml")], cwd=tree, env=env,
                          capture_output=True, text=True, timeout=300)


def _copy(tmp_path: Path) -> Path:
    tree = tmp_path / "tree"
    shutil.copytree(ROOT / "bipedsim", tree / "bipedsim", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy(ROOT / "pyproject.toml", tree / "pyproject.toml")
    return tree


def test_the_package_keeps_every_contract(tmp_path: Path) -> None:
    res = _lint(_copy(tmp_path))
    assert res.returncode == 0, res.stdout[-3000:]
    assert "BROKEN" not in res.stdout


@pytest.mark.parametrize(("module", "line", "contract"), [
    ("planning/footsteps/types.py", "import bipedsim.execution.report", "Layers"),  # planning -> execution
    ("planning/footsteps/lattice.py", "import bipedsim.planning.route", "Planning tiers"),  # tier -> tier
    ("world/model.py", "import bipedsim.maps.occupancy", "Layers"),  # the model below maps
])
def test_an_upward_or_sideways_import_breaks_a_contract(tmp_path: Path, module: str, line: str,
                                                         contract: str) -> None:
    tree = _copy(tmp_path)
    path = tree / "bipedsim" / module
    path.write_text(path.read_text() + f"\n{line}  # noqa\n")
    res = _lint(tree)
    assert res.returncode != 0
    assert contract in res.stdout and "BROKEN" in res.stdout
