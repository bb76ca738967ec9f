"""The manual's build (`make docs`) fails on a broken link, a missing anchor or a page left out of the nav."""

from __future__ import annotations

import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

pytest.importorskip("mkdocs")


def _make_docs_flags() -> list[str]:
    """The flags the Makefile's docs target passes to ``mkdocs build``."""
    for line in (ROOT / "Makefile").read_text().splitlines():
        if "mkdocs build" in line:
            return shlex.split(line.split("mkdocs build", 1)[1])
    raise AssertionError("no `mkdocs build` line in the Makefile")


def _build(tmp_path: Path, index: str, extra_page: bool = False) -> subprocess.CompletedProcess[str]:
    docs = tmp_path / "docs"
    docs.mkdir(exist_ok=True)
    (docs / "index.md").write_text(index)
    (docs / "other.md").write_text("# Other\n\n## A section\n")
    if extra_page:
        (docs / "orphan.md").write_text("# Orphan\n")
    validation = (ROOT / "mkdocs.yml").read_text().split("validation:", 1)[1].split("\n\n", 1)[0]
    (tmp_path / "mkdocs.yml").write_text("site_name: t\nnav:\n  - index.md\n  - other.md\nvalidation:" + validation)
    return subprocess.run([sys.executable, "-m", "mkdocs", "build", *_make_docs_flags()], cwd=tmp_path,
                          capture_output=True, text=True, timeout=120)


def test_a_clean_manual_builds(tmp_path: Path) -> None:
    proc = _build(tmp_path, "# Home\n\nSee [the section](other.md#a-section).\n")
    assert proc.returncode == 0, proc.stderr


@pytest.mark.parametrize("index, orphan, message", [
    ("# Home\n\n[gone](missing.md)\n", False, "missing.md"),
    ("# Home\n\n[bad anchor](other.md#no-such-section)\n", False, "no-such-section"),
    ("# Home\n", True, "orphan.md"),
])
def test_breakage_fails_the_build(tmp_path: Path, index: str, orphan: bool, message: str) -> None:
    proc = _build(tmp_path, index, orphan)
    assert proc.returncode != 0 and message in proc.stderr, proc.stderr


def test_readme_links_and_pictures_exist() -> None:
    """README.md is outside the manual's build: its relative links and pictures are checked here."""
    text = (ROOT / "README.md").read_text()
    targets = [t.split("#", 1)[0] for t in re.findall(r"\]\(([^)\s]+)\)", text) if "://" not in t]
    assert targets, "the README links to nothing"
    missing = [t for t in targets if t and not (ROOT / t).exists()]
    assert not missing, f"README.md links to missing files: {missing}"
