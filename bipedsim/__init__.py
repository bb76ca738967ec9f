"""bipedsim: a PyBullet simulator of a three-tiered planner for biped navigation.

The public API is what ``__all__`` names (and what ``dir(bipedsim)`` shows); the ``bipedsim`` command uses
nothing else::

    import bipedsim

    world = bipedsim.load_world("terrain")
    report = bipedsim.run(world, bipedsim.RunOptions(seed=0))
    result = bipedsim.plan(world)  # full-knowledge footstep plan, cost-to-go heuristic

    with bipedsim.RerunLog("trap.rrd") as rerun_log:  # needs pip install 'bipedsim[rerun]'
        bipedsim.run(world, observers=[rerun_log])
"""

from __future__ import annotations

import importlib as _importlib
import logging as _logging
from typing import TYPE_CHECKING as _TYPE_CHECKING

from bipedsim.pbclient import import_quietly as _import_quietly

_import_quietly()

from bipedsim.errors import (  # noqa: E402
    BipedsimError,
    InputError,
    MapError,
    OptionsError,
    RendererError,
    ReportError,
    RobotSpecError,
    SimulationError,
    SpecError,
    SweepSpecError,
    WorldSpecError,
)
from bipedsim.robot.spec import Footstep, LegGeometry, RobotSpec, load_robot  # noqa: E402
from bipedsim.world import World, load_world  # noqa: E402

if _TYPE_CHECKING:
    from bipedsim.execution.executive import Executive, run
    from bipedsim.execution.options import RunOptions, load_options
    from bipedsim.execution.report import RunReport
    from bipedsim.planning.world_plan import WorldPlan, plan
    from bipedsim.robot.biped import KinematicBiped

__all__ = [
    "BipedsimError",
    "Executive",
    "Footstep",
    "InputError",
    "KinematicBiped",
    "LegGeometry",
    "MapError",
    "OptionsError",
    "RendererError",
    "RerunLog",
    "ReportError",
    "RobotSpec",
    "RobotSpecError",
    "RunOptions",
    "RunReport",
    "SimulationError",
    "SpecError",
    "SweepSpecError",
    "World",
    "WorldPlan",
    "WorldSpecError",
    "load_options",
    "load_robot",
    "load_world",
    "plan",
    "run",
    "__version__",
]

__version__ = "0.1.0"

#: Imported on first use (they pull in the planners and PyBullet, so ``import bipedsim`` stays quick).
#: ``RerunLog`` is not imported for type checkers either: the lower layers import this package (``__version__``).
_LAZY = {
    "Executive": "bipedsim.execution.executive",
    "run": "bipedsim.execution.executive",
    "RunOptions": "bipedsim.execution.options",
    "load_options": "bipedsim.execution.options",
    "RunReport": "bipedsim.execution.report",
    "plan": "bipedsim.planning.world_plan",
    "WorldPlan": "bipedsim.planning.world_plan",
    "KinematicBiped": "bipedsim.robot.biped",
    "RerunLog": "bipedsim.render.rerun_log",
}


def __getattr__(name: str) -> object:
    if name in _LAZY:
        value = getattr(_importlib.import_module(_LAZY[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'bipedsim' has no attribute {name!r}")


def __dir__() -> list[str]:
    """The public API (``__all__``) only, so ``dir(bipedsim)`` and tab completion show what is meant for use."""
    return sorted(__all__)


_logging.getLogger(__name__).addHandler(_logging.NullHandler())
