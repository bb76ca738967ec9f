"""Lay out the bundled ``campus`` world: buildings joined by outdoor paths over 320 x 320 m (run from the root).

``python scripts/make_campus.py [--scale S] [--data DIR] [--out PATH]`` writes ``worlds/campus.yaml``.

The campus (side ``320 * S`` m; ``S`` from 0.5 to 2) holds four buildings and hedged lawns:

- **Willow** (south-west): the walls of the ROS map ``rosmaps/willow-2010-02-18-0.10.yaml`` (56.6 x 60.8 m at
  0.1 m), read with :func:`bipedsim.maps.floorplan.load_map_grid` and merged into wall boxes as ``bipedsim
  import-map`` does, with an 8 m main entrance opened in its south face. The start is in its north-east lab.
- **Building 31** (south-east): the walls of ``rosmaps/building_31.yaml`` coarsened to 0.1 m.
- **North hall** (north-west, generated): offices on both sides of an east-west hallway, entered from the
  east.
- **Library** (north-east, generated): an open reading room with rows of shelves, entered from the south.
  The goal is in its north-west corner.

A hedged canal runs west to east across the middle of the campus, with its only crossing (a 58 m wide lawn
bridge) at its east end, so the walk from the start to the goal leaves Willow by its entrance, follows the
paths east between the southern lawns, crosses at the east and walks north-west into the library: a route
of about 600 m at scale 1. The imported walls are written into the world file, so the bundled world needs no map
files; the same inputs give the same file byte for byte.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

OUT = ROOT / "worlds" / "campus.yaml"
#: Side of the campus at scale 1 [m].
SIDE_M = 320.0
HEDGE_HEIGHT_M = 1.2
HEDGE_THICKNESS_M = 0.6
DOOR_M = 1.2
#: Start in Willow's north-east lab, in Willow's own frame (the lower-left corner of its map) [m].
WILLOW_START_LOCAL_XY = (44.5, 42.5)
#: Willow's main entrance: the map cells cleared in its south face, in its own frame ((x0, y0), (x1, y1)) [m].
WILLOW_ENTRANCE_LOCAL = ((21.5, 0.0), (29.5, 3.0))

Rect = tuple[float, float, float, float]  # x0, y0, x1, y1 [m]
Segment = tuple[tuple[float, float], tuple[float, float]]


def _num(v: float) -> str:
    """A float as YAML reads it back exactly to 1e-6 (never exponent notation, always with a dot)."""
    text = f"{v:.6f}".rstrip("0")
    text = text + "0" if text.endswith(".") else text
    return "0.0" if text in ("-0.0", "0.0") else text


def _data_dir(given: str | None) -> Path:
    if given:
        return Path(given)
    here = ROOT.parents[0] / "shared" / "data"
    return here if here.is_dir() else Path("/work/shared/data")


# ----- walls of generated buildings and hedges ------------------------------------------------------------

def _box_outline(r: Rect) -> list[Segment]:
    x0, y0, x1, y1 = r
    return [((x0, y0), (x1, y0)), ((x1, y0), (x1, y1)), ((x1, y1), (x0, y1)), ((x0, y1), (x0, y0))]


def _with_doors(a: float, b: float, fixed: float, doors: list[float], horizontal: bool,
                door_m: float = DOOR_M) -> list[Segment]:
    """A wall from ``a`` to ``b`` along x (``horizontal``) or y at ``fixed``, with door gaps centred at ``doors``."""
    cuts = [a]
    for d in sorted(doors):
        cuts += [d - door_m / 2, d + door_m / 2]
    cuts.append(b)
    out: list[Segment] = []
    for s, e in zip(cuts[::2], cuts[1::2], strict=True):
        if e - s > 1e-6:
            out.append(((s, fixed), (e, fixed)) if horizontal else ((fixed, s), (fixed, e)))
    return out


def north_hall(r: Rect, room_m: float = 5.0, hall_m: float = 2.4) -> list[Segment]:
    """Offices on both sides of an east-west hallway, entered from the east."""
    x0, y0, x1, y1 = r
    hy0 = (y0 + y1) / 2 - hall_m / 2
    hy1 = hy0 + hall_m
    n = max(2, int((x1 - x0) // room_m))
    xs = [x0 + (x1 - x0) * i / n for i in range(n + 1)]
    doors = [(a + b) / 2 for a, b in zip(xs[:-1], xs[1:], strict=True)]
    walls = [((x0, y0), (x1, y0)), ((x0, y1), (x1, y1)), ((x0, y0), (x0, y1))]
    walls += _with_doors(y0, y1, x1, [(hy0 + hy1) / 2], horizontal=False, door_m=hall_m)  # the entrance
    walls += _with_doors(x0, x1, hy0, doors, True) + _with_doors(x0, x1, hy1, doors, True)
    for x in xs[1:-1]:
        walls += [((x, y0), (x, hy0)), ((x, hy1), (x, y1))]
    return walls


def library(r: Rect, shelf_pitch_m: float = 3.0, aisle_m: float = 3.0) -> list[Segment]:
    """An open reading room entered by a 3 m door in the middle of its south face, with north-south rows of
    shelves (walls) leaving a cross aisle in the middle and aisles along the outer walls."""
    x0, y0, x1, y1 = r
    walls = [((x1, y0), (x1, y1)), ((x1, y1), (x0, y1)), ((x0, y1), (x0, y0))]
    walls += _with_doors(x0, x1, y0, [(x0 + x1) / 2], True, door_m=3.0)
    ym = (y0 + y1) / 2
    x = x0 + aisle_m + shelf_pitch_m
    while x < x1 - aisle_m - shelf_pitch_m + 1e-9:
        if abs(x - (x0 + x1) / 2) > 2.0:  # the entrance aisle stays open
            walls += [((x, y0 + aisle_m + 4.0), (x, ym - aisle_m / 2)), ((x, ym + aisle_m / 2), (x, y1 - aisle_m))]
        x += shelf_pitch_m
    return walls


# ----- imported floor plans ---------------------------------------------------------------------------------

def imported_walls(map_yaml: Path, cell_size_m: float, offset_xy: tuple[float, float],
                   clear_local: list[Rect] = ()) -> tuple[np.ndarray, tuple[float, float]]:
    """Wall boxes of a ROS map, read and merged by the project's map import, moved by ``offset_xy``.

    Args:
        map_yaml: the map_server YAML file.
        cell_size_m: coarsen the map to this cell [m] (an integer multiple of its resolution).
        offset_xy: where the map's lower-left corner lies on the campus [m].
        clear_local: rectangles of the map (its own frame) whose cells are made free first (an entrance).

    Returns:
        (n, 5) float64 rows ``x0, y0, x1, y1, thickness`` of flush wall segments on the campus [m], and the
        map's size [m].
    """
    from bipedsim.maps.floorplan import load_map_grid
    from bipedsim.maps.occupancy import OccupancyGrid

    grid = load_map_grid(map_yaml, cell_size_m=cell_size_m)
    occupied = grid.occupied.copy()
    c = grid.cell_size_m
    for x0, y0, x1, y1 in clear_local:
        occupied[int(round(y0 / c)):int(round(y1 / c)), int(round(x0 / c)):int(round(x1 / c))] = False
    grid = OccupancyGrid.of(occupied, c, grid.map_frame, grid.source)
    rows = [(w.start_xy[0] + offset_xy[0], w.start_xy[1] + offset_xy[1], w.end_xy[0] + offset_xy[0],
             w.end_xy[1] + offset_xy[1], w.thickness_m) for w in grid.walls(2.5)]
    return np.round(np.array(rows, dtype=float), 6), grid.size_xy


# ----- the campus ---------------------------------------------------------------------------------------------

def _disjoint(rects: dict[str, Rect], gap_m: float) -> None:
    names = list(rects)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            ra, rb = rects[a], rects[b]
            if ra[0] < rb[2] + gap_m and rb[0] < ra[2] + gap_m and ra[1] < rb[3] + gap_m and rb[1] < ra[3] + gap_m:
                raise SystemExit(f"make_campus: {a} and {b} come closer than {gap_m:g} m at this scale")


def campus(scale: float, data: Path) -> str:
    """The text of the campus world file at ``scale`` (side ``320 * scale`` m)."""
    s = scale
    side = SIDE_M * s
    rosmaps = data / "rosmaps"
    willow_at = (20.0 * s, 24.0 * s)
    willow, willow_size = imported_walls(rosmaps / "willow-2010-02-18-0.10.yaml", 0.1, willow_at,
                                         [(*WILLOW_ENTRANCE_LOCAL[0], *WILLOW_ENTRANCE_LOCAL[1])])
    b31_at = (side - 55.3 * s - 34.7, 30.0 * s)
    b31, b31_size = imported_walls(rosmaps / "building_31.yaml", 0.1, b31_at)
    willow_rect = (*willow_at, willow_at[0] + willow_size[0], willow_at[1] + willow_size[1])
    b31_rect = (*b31_at, b31_at[0] + b31_size[0], b31_at[1] + b31_size[1])
    canal_y0 = max(150.0 * s, willow_rect[3] + 14.0 * s)  # small scales: north of Willow
    canal = (0.0, canal_y0, side - 58.0 * s, canal_y0 + 10.0 * s)
    hall_rect = (20.0 * s, 200.0 * s, 110.0 * s, 260.0 * s)
    library_rect = (200.0 * s, 210.0 * s, 280.0 * s, 280.0 * s)
    wx1, bx0 = willow_rect[2], b31_rect[0]
    mid = (wx1 + bx0) / 2
    lawns = {
        "lawn_sw": (wx1 + 14.0 * s, 14.0 * s, mid - 6.0 * s, 70.0 * s),
        "lawn_se": (mid + 6.0 * s, 14.0 * s, bx0 - 14.0 * s, 70.0 * s),
        "lawn_s": (wx1 + 14.0 * s, 84.0 * s, bx0 - 14.0 * s, 136.0 * s),
        "lawn_n": (130.0 * s, max(176.0 * s, canal[3] + 16.0 * s), 180.0 * s, 300.0 * s),
    }
    _disjoint({"willow": willow_rect, "building_31": b31_rect, "canal": canal, "north_hall": hall_rect,
               "library": library_rect, **lawns}, 8.0 * s)
    goal = (library_rect[0] + 3.0, library_rect[3] - 3.0)  # the library's north-west corner
    start = (willow_at[0] + WILLOW_START_LOCAL_XY[0], willow_at[1] + WILLOW_START_LOCAL_XY[1])

    lines = [
        "# Laid out by scripts/make_campus.py; the walls of Willow and Building 31 are imported from ROS maps.",
        "version: 1",
        "name: campus",
        f"description: 'A {side:g} x {side:g} m campus: four buildings (two imported from ROS maps) joined by "
        "paths between hedged lawns and over one bridge; the walk from Willow''s lab to the library is about "
        f"{600 * s:.0f} m.'",
        f"size: [{_num(side)}, {_num(side)}]",
        "wall_height: 2.5",
        "wall_thickness: 0.2",
        "walls:",
    ]
    lines.append("# Willow (imported)")
    lines += _flush_rows(willow)
    lines.append("# Building 31 (imported)")
    lines += _flush_rows(b31)
    lines.append("# north hall")
    lines += [f"- [[{_num(a[0])}, {_num(a[1])}], [{_num(b[0])}, {_num(b[1])}]]" for a, b in north_hall(hall_rect)]
    lines.append("# library")
    lines += [f"- [[{_num(a[0])}, {_num(a[1])}], [{_num(b[0])}, {_num(b[1])}]]" for a, b in library(library_rect)]
    lines.append("# the canal and the lawns, hedged")
    for r in (canal, *lawns.values()):
        for a, b in _box_outline(r):
            lines.append(f"- {{from: [{_num(a[0])}, {_num(a[1])}], to: [{_num(b[0])}, {_num(b[1])}], "
                         f"thickness: {_num(HEDGE_THICKNESS_M)}, height: {_num(HEDGE_HEIGHT_M)}}}")
    lines += [
        "graph: auto",
        f"start: {{position: [{_num(start[0])}, {_num(start[1])}], yaw: {_num(round(math.pi / 2, 3))}}}",
        f"goal: {{position: [{_num(goal[0])}, {_num(goal[1])}]}}",
        "",
    ]
    return "\n".join(lines)


def _flush_rows(rows: np.ndarray) -> list[str]:
    return [f"- {{from: [{_num(x0)}, {_num(y0)}], to: [{_num(x1)}, {_num(y1)}], thickness: {_num(t)}, "
            "extend_ends: false}" for x0, y0, x1, y1, t in rows]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scale", type=float, default=1.0,
                    help="scale of the outdoor layout and the generated buildings, 0.5 to 2 (default 1: 320 m)")
    ap.add_argument("--data", default=None, help="the shared data folder holding rosmaps/ (default: ../shared/data)")
    ap.add_argument("--out", default=str(OUT), help=f"world file to write (default {OUT.relative_to(ROOT)})")
    args = ap.parse_args(argv)
    if not 0.5 <= args.scale <= 2.0:
        ap.error(f"--scale {args.scale:g}: must be from 0.5 to 2")
    from bipedsim.atomic import write_text_atomic
    from bipedsim.errors import WorldSpecError
    from bipedsim.specio import SpecReader
    from bipedsim.world import parse_world

    text = campus(args.scale, _data_dir(args.data))
    out = Path(args.out)
    world = parse_world(SpecReader.from_text(text, out, WorldSpecError))
    write_text_atomic(out, text)
    print(f"wrote {out}: {world.size_xy[0]:g} x {world.size_xy[1]:g} m, {len(world.walls)} walls, "
          f"{len(text) / 1e6:.2f} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
