"""The bipedsim error hierarchy.

Every failure a user can cause or meet derives from :class:`BipedsimError`. The CLI turns these into one
clear line on stderr and exit status 2 (bad input) or 1 (a run that did not succeed); users never see a
traceback for their own mistakes. Everything a user can get wrong (a file, a key, an option) raises an
:class:`InputError`::

    BipedsimError
        InputError                  bad input; the CLI exits with status 2
            SpecError               a YAML or map file: path, key, line, reason
                WorldSpecError, RobotSpecError, MapError, SweepSpecError, ReportError
            OptionsError            a command-line option or an options/config value
            RendererError           a renderer, encoder or display that is not available
        SimulationError             not the user's input
"""

from __future__ import annotations


class BipedsimError(Exception):
    """Root of every error bipedsim raises on purpose."""


class InputError(BipedsimError):
    """Bad input from the user: a file, a key or an option. The CLI exits with status 2."""


class SpecError(InputError):
    """A YAML file (world, robot, options, sweep) is missing, unreadable or invalid.

    Attributes:
        path: the file, as given.
        key: the key path inside the document, e.g. ``obstacles[3].size`` (empty for the whole file).
        line: 1-based line number in the file when YAML knows it, else None.
        reason: what is wrong.
    """

    def __init__(self, path: str, key: str, reason: str, line: int | None = None) -> None:
        self.path = str(path)
        self.key = key
        self.reason = reason
        self.line = line
        where = self.path
        if line is not None:
            where += f":{line}"
        if key:
            where += f": {key}"
        super().__init__(f"{where}: {reason}")


class WorldSpecError(SpecError):
    """A world file is invalid."""


class RobotSpecError(SpecError):
    """A robot description file is invalid."""


class MapError(SpecError):
    """A floor-plan map (ROS map_server YAML or image, MovingAI ``.map`` or ``.scen``) is missing or invalid."""


class SweepSpecError(SpecError):
    """A sweep file (``SWEEP.yaml``) is invalid."""


class ReportError(SpecError):
    """A run report (``report.json``) or another output of a run (``footholds.csv``, ``sensed.npz``) is missing,
    unreadable or lacks what is asked of it."""


class OptionsError(InputError):
    """A command-line option or an options/config value is invalid."""


class RendererError(InputError):
    """The requested renderer, encoder or display is not available."""


class SimulationError(BipedsimError):
    """Something went wrong inside the simulation that is not the user's input."""
