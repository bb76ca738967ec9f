"""MovingAI grid benchmarks: ``.map`` files and their ``version 1`` ``.scen`` scenario files.

A ``.map`` has four header lines (``type octile``, ``height H``, ``width W``, ``map``) and then H rows of W
characters. ``.`` and ``G`` (and ``S``, swamp) are free; ``@``, ``O``, ``T`` and ``W`` are blocked. Cell
``(x, y)`` is column x and row y counting from the top-left corner. In the world frame the map's top row is
the highest y: cell ``(x, y)`` has its centre at ``((x + 0.5) * c, (H - 1 - y + 0.5) * c)`` for cell size c.

A ``.scen`` starts with ``version 1``; every further line has 9 tab-separated fields
``bucket map W H start_x start_y goal_x goal_y optimal_length``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from bipedsim.errors import MapError
from bipedsim.grid import GridFrame
from bipedsim.maps.occupancy import OccupancyGrid

FREE_CHARS = ".GS"
BLOCKED_CHARS = "@OTW"


@dataclass(frozen=True)
class MovingAIMap:
    """A MovingAI grid map.

    Attributes:
        blocked: (height, width) bool in file order: row 0 is the file's first (top) row.
        type: the header's type word (``octile``).
        source: the file it was read from.
    """

    blocked: np.ndarray
    type: str = "octile"
    source: Path | None = None

    @property
    def height(self) -> int:
        return int(self.blocked.shape[0])

    @property
    def width(self) -> int:
        return int(self.blocked.shape[1])

    def to_grid(self, cell_size_m: float = 1.0) -> OccupancyGrid:
        """The map as an :class:`OccupancyGrid` (rows flipped so row 0 is the world's min y)."""
        return OccupancyGrid(np.ascontiguousarray(np.flipud(self.blocked)), self.frame(cell_size_m), source=self.source)

    def frame(self, cell_size_m: float = 1.0) -> GridFrame:
        """The world placement of :meth:`to_grid`'s grid: origin (0, 0), ``(height, width)`` cells."""
        return GridFrame((0.0, 0.0), float(cell_size_m), (self.height, self.width))

    def cell_center_xy(self, x: int, y: int, cell_size_m: float = 1.0) -> tuple[float, float]:
        """World position [m] of the centre of cell (column ``x``, row ``y`` from the top)."""
        cx, cy = self.frame(cell_size_m).cell_center_xy(x, self.height - 1 - y)
        return (float(cx), float(cy))


def _read_lines(path: Path) -> list[str]:
    try:
        text = path.read_text(encoding="ascii", errors="strict")
    except FileNotFoundError:
        raise MapError(str(path), "", "file not found") from None
    except IsADirectoryError:
        raise MapError(str(path), "", "is a directory, expected a MovingAI file") from None
    except UnicodeDecodeError:
        raise MapError(str(path), "", "not a text (ASCII) file") from None
    except OSError as exc:
        raise MapError(str(path), "", f"cannot read file ({exc.__class__.__name__})") from None
    return text.splitlines()


def _header_int(path: Path, lines: list[str], i: int, word: str) -> int:
    parts = lines[i].split() if i < len(lines) else []
    if len(parts) != 2 or parts[0] != word:
        raise MapError(str(path), word, f"header line {i + 1} must read '{word} N'", i + 1)
    try:
        n = int(parts[1])
    except ValueError:
        raise MapError(str(path), word, f"expected an integer, got {parts[1]!r}", i + 1) from None
    if n < 1:
        raise MapError(str(path), word, f"must be at least 1, got {n}", i + 1)
    return n


def read_movingai_map(path: str | Path) -> MovingAIMap:
    """Read and validate a MovingAI ``.map`` file.

    Raises:
        MapError: a bad header, a row of the wrong length, an unknown character or a wrong row count (with the
            line number).
    """
    p = Path(path)
    lines = _read_lines(p)
    head = lines[0].split() if lines else []
    if len(head) != 2 or head[0] != "type":
        raise MapError(str(p), "type", "line 1 must read 'type octile' (not a MovingAI map?)", 1)
    height = _header_int(p, lines, 1, "height")
    width = _header_int(p, lines, 2, "width")
    if len(lines) < 4 or lines[3].strip() != "map":
        raise MapError(str(p), "map", "line 4 must read 'map'", 4)
    rows = lines[4:]
    while rows and not rows[-1].strip():
        rows.pop()
    if len(rows) != height:
        raise MapError(str(p), "height", f"header says {height} rows, file has {len(rows)}", 2)
    table = np.full(256, 2, dtype=np.uint8)
    table[np.frombuffer(FREE_CHARS.encode(), dtype=np.uint8)] = 0
    table[np.frombuffer(BLOCKED_CHARS.encode(), dtype=np.uint8)] = 1
    blocked = np.zeros((height, width), dtype=bool)
    for i, row in enumerate(rows):
        line = i + 5
        if len(row) != width:
            raise MapError(str(p), "", f"row {i} has {len(row)} characters, expected width {width}", line)
        codes = table[np.frombuffer(row.encode("ascii"), dtype=np.uint8)]
        bad = np.flatnonzero(codes == 2)
        if bad.size:
            raise MapError(str(p), "", f"unknown character {row[bad[0]]!r} in column {bad[0]}", line)
        blocked[i] = codes == 1
    return MovingAIMap(blocked, head[1], p)


@dataclass(frozen=True)
class Scenario:
    """One problem of a ``.scen`` file.

    Attributes:
        bucket: the benchmark's difficulty bucket.
        map_name: the map file named in the line.
        map_size: (width, height) of that map in cells.
        start_cell: (column, row) from the top-left corner.
        goal_cell: (column, row).
        optimal_length: 8-connected optimal length in cells (straight 1, diagonal sqrt 2, no corner cutting).
        line: 1-based line in the file.
    """

    bucket: int
    map_name: str
    map_size: tuple[int, int]
    start_cell: tuple[int, int]
    goal_cell: tuple[int, int]
    optimal_length: float
    line: int


def read_scenarios(path: str | Path) -> tuple[Scenario, ...]:
    """Read a ``version 1`` MovingAI scenario file.

    Raises:
        MapError: no ``version 1`` line, a line without 9 tab-separated fields, or a field that is not a
            number (with the line number).
    """
    p = Path(path)
    lines = _read_lines(p)
    head = lines[0].split() if lines else []
    if len(head) != 2 or head[0] != "version" or head[1] not in ("1", "1.0"):
        raise MapError(str(p), "version", "line 1 must read 'version 1'", 1)
    out: list[Scenario] = []
    for i, text in enumerate(lines[1:], start=2):
        if not text.strip():
            continue
        f = text.split("\t")
        if len(f) != 9:
            raise MapError(str(p), "", f"expected 9 tab-separated fields, got {len(f)}", i)
        try:
            ints = [int(v) for v in (f[0], *f[2:8])]
            optimal = float(f[8])
        except ValueError:
            raise MapError(str(p), "", "fields 1 and 3-8 must be integers and field 9 a number", i) from None
        if not math.isfinite(optimal) or optimal < 0:
            raise MapError(str(p), "", f"optimal length must be a non-negative number, got {f[8]!r}", i)
        bucket, w, h, sx, sy, gx, gy = ints
        for name, x, y in (("start", sx, sy), ("goal", gx, gy)):
            if not (0 <= x < w and 0 <= y < h):
                raise MapError(str(p), "", f"{name} cell ({x}, {y}) is outside the {w}x{h} map", i)
        out.append(Scenario(bucket, f[1], (w, h), (sx, sy), (gx, gy), optimal, i))
    return tuple(out)


def check_scenarios(scenarios: tuple[Scenario, ...], amap: MovingAIMap, path: str | Path) -> None:
    """Check that every scenario fits ``amap``: same size, start and goal on free cells.

    Raises:
        MapError: naming the scenario file and line.
    """
    for s in scenarios:
        if s.map_size != (amap.width, amap.height):
            raise MapError(str(path), "", f"scenario is for a {s.map_size[0]}x{s.map_size[1]} map, "
                           f"the map is {amap.width}x{amap.height}", s.line)
        for name, (x, y) in (("start", s.start_cell), ("goal", s.goal_cell)):
            if amap.blocked[y, x]:
                raise MapError(str(path), "", f"{name} cell ({x}, {y}) is blocked in the map", s.line)
