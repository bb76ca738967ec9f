"""Upper bounds on what one input may ask for, so that a typo fails at once with a clear line instead of
exhausting memory or hanging.

Each limit has a default and an environment variable that raises it (``BIPEDSIM_MAX_MAP_CELLS=100000000``); the
error message names both. Sweep size also has a command-line option (``bipedsim sweep --max-runs``).

| limit | default | environment variable |
| --- | --- | --- |
| cells of one raster (height map, cost grid, occupancy) | 25,000,000 | ``BIPEDSIM_MAX_MAP_CELLS`` |
| side of a world [m] | 5,000 | ``BIPEDSIM_MAX_WORLD_SIDE_M`` |
| rays of one sensor scan | 1,000,000 | ``BIPEDSIM_MAX_RAYS`` |
| footstep expansions per cycle | 100,000,000 | ``BIPEDSIM_MAX_EXPANSIONS`` |
| side of a video frame [px] | 8,192 | ``BIPEDSIM_MAX_FRAME_SIDE_PX`` |
| pixels of a map image | 50,000,000 | ``BIPEDSIM_MAX_IMAGE_PIXELS`` |
| runs of one sweep | 10,000 | ``BIPEDSIM_MAX_RUNS`` (or ``--max-runs``) |
| YAML nodes added by aliases | 100,000 | ``BIPEDSIM_MAX_ALIAS_NODES`` |
| seed | 2**63 - 1 | (fixed) |
"""

from __future__ import annotations

import os
from dataclasses import dataclass

#: The largest seed (numpy's generators take any non-negative integer; reports store a signed 64-bit one).
MAX_SEED = 2**63 - 1


@dataclass(frozen=True)
class Limit:
    """One bound: its default and the environment variable that raises it.

    Attributes:
        what: what is counted, for messages (``cells per map``).
        default: the bound when the variable is not set.
        env: the environment variable that overrides it.
        unit: the unit shown after the number (may be empty).
    """

    what: str
    default: float
    env: str
    unit: str = ""

    @property
    def value(self) -> float:
        """The bound now: the environment variable's value when it is a positive number, else the default."""
        text = os.environ.get(self.env, "").strip()
        if text:
            try:
                v = float(text)
            except ValueError:
                return self.default
            if v > 0:
                return v
        return self.default

    def exceeded(self, amount: float) -> str | None:
        """None when ``amount`` is within the bound, else the reason to report (limit and how to raise it)."""
        if amount <= self.value:
            return None
        unit = f" {self.unit}" if self.unit else ""
        return (f"{self.what} {_fmt(amount)}{unit} exceeds the limit of {_fmt(self.value)}{unit} "
                f"(set {self.env} to raise it)")


def _fmt(x: float) -> str:
    return f"{int(x):,}" if float(x).is_integer() and abs(x) < 1e15 else f"{x:.3g}"


MAP_CELLS = Limit("cells per map", 25_000_000, "BIPEDSIM_MAX_MAP_CELLS")
WORLD_SIDE_M = Limit("world side", 5_000, "BIPEDSIM_MAX_WORLD_SIDE_M", "m")
RAYS = Limit("rays per scan", 1_000_000, "BIPEDSIM_MAX_RAYS")
EXPANSIONS = Limit("footstep expansions per cycle", 100_000_000, "BIPEDSIM_MAX_EXPANSIONS")
FRAME_SIDE_PX = Limit("video frame side", 8_192, "BIPEDSIM_MAX_FRAME_SIDE_PX", "px")
IMAGE_PIXELS = Limit("map image pixels", 50_000_000, "BIPEDSIM_MAX_IMAGE_PIXELS")
SWEEP_RUNS = Limit("runs per sweep", 10_000, "BIPEDSIM_MAX_RUNS")
ALIAS_NODES = Limit("YAML nodes added by aliases", 100_000, "BIPEDSIM_MAX_ALIAS_NODES")


def cells_of(size_xy: tuple[float, float], cell_size_m: float) -> float:
    """Cells of a raster covering ``size_xy`` [m] at ``cell_size_m`` (a float: never overflows)."""
    return (float(size_xy[0]) / cell_size_m + 1.0) * (float(size_xy[1]) / cell_size_m + 1.0)
