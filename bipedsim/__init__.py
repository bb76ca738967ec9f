"""bipedsim: a PyBullet simulator of a three-tiered planner for biped navigation.

The public API is re-exported here; the ``bipedsim`` command uses nothing else.
"""

from __future__ import annotations

import logging

from bipedsim.pbclient import import_quietly

import_quietly()

from bipedsim.errors import BipedsimError, InputError, SpecError, WorldSpecError  # noqa: E402
from bipedsim.world.spec import World, load_world  # noqa: E402

__all__ = [
    "BipedsimError",
    "InputError",
    "SpecError",
    "World",
    "WorldSpecError",
    "load_world",
]

__version__ = "0.1.0"

logging.getLogger(__name__).addHandler(logging.NullHandler())
