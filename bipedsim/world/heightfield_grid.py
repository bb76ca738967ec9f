"""Height grids of a world's ``heightfields``: read from a file (``.npy`` metres, ``.png`` grey levels) or made
as procedural rubble from a seed.

A grid is (ny, nx) float64 heights above the floor [m]; row 0 is the rectangle's low-y edge and column 0 its
low-x edge (a PNG is flipped so that its top row is the high-y edge, as an image is looked at from above).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

#: Spacing of the grid points of procedural rubble [m] (at most; finer for small bumps).
RUBBLE_SPACING_M = 0.02


class GridFileError(ValueError):
    """A grid file cannot be read or holds no valid heights; the message says why."""


def read_grid(path: Path, scale: float) -> np.ndarray:
    """The heights of a grid file: ``.npy`` in metres (times ``scale``), ``.png`` grey 0-255 as ``0..scale`` m.

    Raises:
        GridFileError: missing file, unknown suffix, unreadable, not 2-D, fewer than 2 x 2 points, negative or
            non-finite heights.
    """
    if not path.is_file():
        raise GridFileError(f"grid file not found: {path}")
    suffix = path.suffix.lower()
    try:
        if suffix == ".npy":
            grid = np.asarray(np.load(path, allow_pickle=False), dtype=np.float64) * scale
        elif suffix == ".png":
            from PIL import Image

            with Image.open(path) as im:
                grid = np.asarray(im.convert("L"), dtype=np.float64)[::-1] * (scale / 255.0)
        else:
            raise GridFileError(f"grid file must be .npy or .png, got {path.name}")
    except (OSError, ValueError) as exc:
        if isinstance(exc, GridFileError):
            raise
        raise GridFileError(f"cannot read grid file {path} ({exc.__class__.__name__})") from None
    if grid.ndim != 2 or min(grid.shape) < 2:
        raise GridFileError(f"grid file {path.name} must hold a 2-D grid of at least 2 x 2, got shape {grid.shape}")
    if not np.all(np.isfinite(grid)) or grid.min() < 0:
        raise GridFileError(f"grid file {path.name} holds negative or non-finite heights")
    return np.ascontiguousarray(grid)


def rubble_grid(size_xy: tuple[float, float], seed: int, max_height_m: float, bump_size_m: float) -> np.ndarray:
    """Procedural rubble over a ``size_xy`` [m] rectangle: smooth random bumps about ``bump_size_m`` across.

    Uniform random heights on a lattice of ``bump_size_m`` spacing are interpolated (cubic spline) onto grid
    points at most :data:`RUBBLE_SPACING_M` apart and clipped to ``0..max_height_m``. The same seed gives the
    same grid.

    Returns:
        (ny, nx) float64 heights [m].
    """
    spacing = min(RUBBLE_SPACING_M, bump_size_m / 4)
    nx = max(2, int(math.ceil(size_xy[0] / spacing)) + 1)
    ny = max(2, int(math.ceil(size_xy[1] / spacing)) + 1)
    cx = int(math.ceil(size_xy[0] / bump_size_m)) + 2
    cy = int(math.ceil(size_xy[1] / bump_size_m)) + 2
    coarse = np.random.default_rng(seed).uniform(0.0, 1.0, size=(cy, cx))
    gy, gx = np.meshgrid(np.linspace(0.0, size_xy[1], ny) / bump_size_m,
                         np.linspace(0.0, size_xy[0], nx) / bump_size_m, indexing="ij")
    from scipy import ndimage  # imported here: only rubble needs it

    fine = ndimage.map_coordinates(coarse, [gy + 0.5, gx + 0.5], order=3, mode="nearest")
    return np.clip(fine, 0.0, 1.0) * max_height_m
