"""Finding bundled worlds and robots, from a source checkout or an installed package."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

_SOURCE_ROOT = Path(__file__).resolve().parents[1]


def bundled_dir(kind: str) -> Path:
    """Folder holding the bundled ``worlds`` or ``robots``.

    In a source checkout these are the top-level ``worlds/`` and ``robots/`` folders; an installed package
    carries them as the ``bipedsim.worlds`` and ``bipedsim.robots`` package data.
    """
    src = _SOURCE_ROOT / kind
    if (src / "__init__.py").is_file() or src.is_dir() and (_SOURCE_ROOT / "pyproject.toml").is_file():
        return src
    return Path(str(resources.files(f"bipedsim.{kind}")))


def bundled_worlds() -> list[str]:
    """Names of the bundled worlds, sorted."""
    return sorted(p.stem for p in bundled_dir("worlds").glob("*.yaml"))


def resolve_world(name_or_path: str | Path) -> Path:
    """A world path as given, or the bundled world of that name (``office`` -> ``worlds/office.yaml``)."""
    p = Path(name_or_path)
    if p.exists() or p.suffix in (".yaml", ".yml") or len(p.parts) > 1:
        return p
    return bundled_dir("worlds") / f"{p.name}.yaml"


def resolve_robot(name_or_path: str | Path) -> Path:
    """A robot description path as given, or the bundled one of that name (``biped``)."""
    p = Path(name_or_path)
    if p.exists() or p.suffix in (".yaml", ".yml") or len(p.parts) > 1:
        return p
    return bundled_dir("robots") / f"{p.name}.yaml"
