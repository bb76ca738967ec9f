"""bipedsim: a PyBullet simulator of a three-tiered planner for biped navigation.

The public API is re-exported here; the ``bipedsim`` command uses nothing else.
"""

from __future__ import annotations

import logging
from typing import TYPE_CHECKING

from bipedsim.pbclient import import_quietly

import_quietly()

from bipedsim.errors import BipedsimError, InputError, SpecError, WorldSpecError  # noqa: E402
from bipedsim.world import World, load_world  # noqa: E402

if TYPE_CHECKING:
    from bipedsim.execution.executive import Executive, run
    from bipedsim.execution.options import RunOptions, load_options
    from bipedsim.execution.report import RunReport
    from bipedsim.planning.world_plan import WorldPlan, plan

__all__ = [
    "BipedsimError",
    "Executive",
    "InputError",
    "RunOptions",
    "RunReport",
    "SpecError",
    "World",
    "WorldPlan",
    "WorldSpecError",
    "load_options",
    "load_world",
    "plan",
    "run",
]

__version__ = "0.1.0"

#: Imported on first use (they pull in the planners, so ``import bipedsim`` stays quick).
_LAZY = {
    "Executive": "bipedsim.execution.executive",
    "run": "bipedsim.execution.executive",
    "RunOptions": "bipedsim.execution.options",
    "load_options": "bipedsim.execution.options",
    "RunReport": "bipedsim.execution.report",
    "plan": "bipedsim.planning.world_plan",
    "WorldPlan": "bipedsim.planning.world_plan",
}


def __getattr__(name: str) -> object:
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'bipedsim' has no attribute {name!r}")

logging.getLogger(__name__).addHandler(logging.NullHandler())
