"""Reading any supported floor-plan map into an :class:`~bipedsim.maps.occupancy.OccupancyGrid`.

A ROS map_server map is named by its YAML file (``.yaml``/``.yml``), a MovingAI map by its ``.map`` file.
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from bipedsim.errors import OptionsError
from bipedsim.maps.occupancy import OccupancyGrid
from bipedsim.world.model import FloorplanSpec

MapKind = Literal["ros_map", "movingai"]


def map_kind(path: str | Path) -> MapKind:
    """``ros_map`` for a ``.yaml``/``.yml`` file, ``movingai`` for a ``.map`` file.

    Raises:
        OptionsError: any other file name.
    """
    suffix = Path(path).suffix.lower()
    if suffix in (".yaml", ".yml"):
        return "ros_map"
    if suffix == ".map":
        return "movingai"
    raise OptionsError(f"{path}: not a map (expected a ROS map_server .yaml or a MovingAI .map file)")


def load_map_grid(path: str | Path, *, kind: MapKind | None = None, unknown: Literal["wall", "free"] = "wall",
                  cell_size_m: float | None = None, floor_only: bool = False) -> OccupancyGrid:
    """Read a map file into an occupancy grid in the world frame.

    Args:
        path: the map file.
        kind: ``ros_map`` or ``movingai``; None: from the file name (:func:`map_kind`).
        unknown: ROS maps: read unknown pixels as ``wall`` (default) or ``free``.
        cell_size_m: MovingAI: metres per cell (None: 1 m). ROS: coarsen to this cell size, which must be an
            integer multiple of the map resolution (a coarse cell is a wall if any of its pixels is).
        floor_only: ROS: only clearly free pixels are free (see :func:`~bipedsim.maps.rosmap.load_ros_map`);
            for choosing start and goal. MovingAI maps have no such distinction.

    Raises:
        MapError: the map is missing or invalid.
        OptionsError: ``cell_size_m`` does not fit the map.
    """
    from bipedsim.maps.movingai import read_movingai_map
    from bipedsim.maps.rosmap import load_ros_map

    kind = kind or map_kind(path)
    if kind == "movingai":
        return read_movingai_map(path).to_grid(1.0 if cell_size_m is None else cell_size_m)
    grid = load_ros_map(path, unknown, floor_only)
    if cell_size_m is None:
        return grid
    ratio = cell_size_m / grid.cell_size_m
    factor = round(ratio)
    if factor < 1 or abs(ratio - factor) > 1e-6 * max(1.0, ratio):
        raise OptionsError(f"cell size {cell_size_m:g} m is not an integer multiple of the resolution "
                           f"{grid.cell_size_m:g} m of {path}")
    return grid.coarsen(factor)


def load_floorplan_grid(spec: FloorplanSpec) -> OccupancyGrid:
    """The occupancy grid named by a world's ``floorplan`` key."""
    return load_map_grid(spec.path, kind=spec.kind, unknown=spec.unknown, cell_size_m=spec.cell_size_m)
