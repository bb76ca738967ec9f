"""Free-space carving with its block skipping against the plain sample-by-sample loop, cell for cell."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bipedsim.sensing.carve import CARVE_MARGIN_M, CARVE_SIGMAS, carve_free_space
from bipedsim.sensing.heightmap import SIDE, SURFACE, UNKNOWN, HeightMap


def reference_carve(heights: np.ndarray, state: np.ndarray, variance: np.ndarray, x0: float, y0: float,
                    cell: float, origins: np.ndarray, points: np.ndarray, margin: float, sigmas: float) -> int:
    """Every sample of every ray tested (the rule without skipping), in place."""
    ny, nx = heights.shape
    step = 0.7 * cell
    carved = 0
    for r in range(points.shape[0]):
        ox, oy, oz = origins[r]
        dx, dy, dz = points[r, 0] - ox, points[r, 1] - oy, points[r, 2] - oz
        length = math.sqrt(dx * dx + dy * dy + dz * dz)
        horizontal = math.sqrt(dx * dx + dy * dy)
        if horizontal < cell:
            continue
        n = int(length * (1.0 - cell / horizontal) / step)
        for k in range(n):
            t = (k + 0.5) * step / length
            ix = math.floor((ox + t * dx - x0) / cell)
            iy = math.floor((oy + t * dy - y0) / cell)
            if ix < 0 or iy < 0 or ix >= nx or iy >= ny:
                continue
            if state[iy, ix] != 0 and heights[iy, ix] > oz + t * dz + margin + sigmas * math.sqrt(variance[iy, ix]):
                state[iy, ix], heights[iy, ix], variance[iy, ix] = 0, 0.0, 0.0
                carved += 1
    return carved


@pytest.mark.parametrize("noisy", [False, True])
def test_carving_matches_every_sample_tested(noisy: bool) -> None:
    rng = np.random.default_rng(23 + noisy)
    carved_total = 0
    for _ in range(12):
        hm = HeightMap.empty((2.4, 1.8), 0.02, origin_xy=(-0.3, 0.2))
        ny, nx = hm.shape
        hm.state[:] = rng.choice(np.array([UNKNOWN, SURFACE, SIDE], np.uint8), (ny, nx), p=[0.3, 0.6, 0.1])
        hm.heights_m[:] = np.where(hm.state != UNKNOWN, rng.uniform(0.0, 0.02, (ny, nx)), 0.0)
        for _ in range(6):  # boxes and stale obstacles of every height, some above the sensor
            x, y = int(rng.integers(0, nx - 10)), int(rng.integers(0, ny - 10))
            w, h = int(rng.integers(1, 20)), int(rng.integers(1, 20))
            hm.heights_m[y:y + h, x:x + w] = rng.uniform(0.05, 1.6)
            hm.state[y:y + h, x:x + w] = rng.choice(np.array([SURFACE, SIDE], np.uint8))
        if noisy:
            hm.variance_m2[:] = np.where(hm.state != UNKNOWN, rng.uniform(0.0, 1e-3, (ny, nx)), 0.0)
        origin = np.array([rng.uniform(-0.5, 2.3), rng.uniform(0.0, 2.2), rng.uniform(0.3, 1.4)])
        m = 300
        points = np.column_stack([rng.uniform(-0.8, 2.6, m), rng.uniform(-0.2, 2.4, m), rng.uniform(-0.05, 1.8, m)])
        ref = hm.copy()
        carved = carve_free_space(hm, origin, points)
        x0, y0 = ref.origin_xy
        ref_carved = reference_carve(ref.heights_m, ref.state, ref.variance_m2, x0, y0, ref.cell_size_m,
                                     np.broadcast_to(origin, points.shape), points, CARVE_MARGIN_M, CARVE_SIGMAS)
        assert carved == ref_carved
        assert np.array_equal(hm.state, ref.state)
        assert np.array_equal(hm.heights_m, ref.heights_m) and np.array_equal(hm.variance_m2, ref.variance_m2)
        carved_total += carved
    assert carved_total > 100
