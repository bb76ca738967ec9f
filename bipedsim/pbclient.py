"""Importing and connecting to PyBullet.

PyBullet writes its build time to stderr when it is imported; :func:`import_quietly` (called when
``bipedsim`` is imported) points file descriptor 2 at /dev/null for that moment so users do not see it.
"""

from __future__ import annotations

import os
import sys
from typing import Any


def import_quietly() -> None:
    """Import pybullet with fd 2 silenced (no-op when already imported)."""
    if "pybullet" in sys.modules:
        return
    try:
        sys.stderr.flush()
        saved = os.dup(2)
    except (OSError, ValueError, AttributeError):
        import pybullet  # noqa: F401

        return
    try:
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 2)
        os.close(null)
        import pybullet  # noqa: F401
    finally:
        os.dup2(saved, 2)
        os.close(saved)


def connect(mode: int | None = None, options: str = "") -> int:
    """Open a PyBullet client (DIRECT mode by default) and return its id."""
    import pybullet as p

    kwargs: dict[str, Any] = {"options": options} if options else {}
    return int(p.connect(p.DIRECT if mode is None else mode, **kwargs))
