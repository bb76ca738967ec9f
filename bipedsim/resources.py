"""Finding bundled worlds and robots, from a source checkout or an installed package."""

from __future__ import annotations

import difflib
from importlib import resources
from pathlib import Path

from bipedsim.errors import RobotSpecError, SpecError, WorldSpecError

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


def bundled_robots() -> list[str]:
    """Names of the bundled robot descriptions, sorted."""
    return sorted(p.stem for p in bundled_dir("robots").glob("*.yaml"))


def suggest(name: str, known: list[str], kind: str) -> str:
    """``"did you mean terrain? bundled worlds: a, b, c"`` for an unknown ``name`` among ``known``."""
    close = difflib.get_close_matches(name, known, n=1, cutoff=0.5)
    hint = f"did you mean {close[0]}? " if close else ""
    return f"no such file or bundled {kind}; {hint}bundled {kind}s: {', '.join(known) or '(none)'}"


def _resolve(name_or_path: str | Path, kind: str, known: list[str], error: type[SpecError]) -> Path:
    p = Path(name_or_path)
    if p.exists() or len(p.parts) > 1:
        return p
    if p.suffix in (".yaml", ".yml"):
        raise error(str(p), "", "file not found; " + suggest(p.stem, known, kind).split("; ", 1)[1])
    bundled = bundled_dir(f"{kind}s") / f"{p.name}.yaml"
    if bundled.is_file():
        return bundled
    raise error(str(p), "", suggest(p.name, known, kind))


def resolve_world(name_or_path: str | Path) -> Path:
    """A world path as given, or the bundled world of that name (``office`` -> ``worlds/office.yaml``).

    Raises:
        WorldSpecError: neither a file nor a bundled world; the message names the closest bundled world
            and lists them all.
    """
    return _resolve(name_or_path, "world", bundled_worlds(), WorldSpecError)


def resolve_robot(name_or_path: str | Path) -> Path:
    """A robot description path as given, or the bundled one of that name (``biped``).

    Raises:
        RobotSpecError: neither a file nor a bundled robot (closest name suggested, all listed).
    """
    return _resolve(name_or_path, "robot", bundled_robots(), RobotSpecError)
