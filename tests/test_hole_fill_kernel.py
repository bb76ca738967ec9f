"""The compiled hole filling against the scipy.ndimage formulation of the rule, bit for bit."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage

from bipedsim.sensing.heightmap import CLUSTER_SIGMAS, SIDE, SURFACE, UNKNOWN, HeightMap, fill_small_holes


def reference_fill(h: np.ndarray, s: np.ndarray, var: np.ndarray, passes: int = 2, min_neighbours: int = 6,
                   flat_tol_m: float = 0.01) -> int:
    """The rule as scipy.ndimage filters computed it over a box's views, before the kernel; in place."""
    noisy = bool(var.any())
    kernel = np.ones((3, 3), bool)
    kernel[1, 1] = False
    filled = 0
    for _ in range(passes):
        known = s == SURFACE
        n = ndimage.convolve(known.astype(np.int16), kernel.astype(np.int16), mode="constant")
        hi = ndimage.maximum_filter(np.where(known, h, -np.inf), footprint=kernel, mode="constant", cval=-np.inf)
        lo = ndimage.minimum_filter(np.where(known, h, np.inf), footprint=kernel, mode="constant", cval=np.inf)
        total = ndimage.convolve(np.where(known, h, 0.0).astype(np.float64), kernel.astype(np.float64),
                                 mode="constant")
        tol: np.ndarray | float = flat_tol_m
        if noisy:
            var_hi = ndimage.maximum_filter(np.where(known, var, 0.0), footprint=kernel, mode="constant")
            tol = flat_tol_m + CLUSTER_SIGMAS * np.sqrt(var_hi)
        hole = (s == UNKNOWN) & (n >= min_neighbours) & (hi - lo <= tol)
        if not hole.any():
            break
        h[hole] = (total[hole] / n[hole]).astype(np.float32)
        if noisy:
            var_total = ndimage.convolve(np.where(known, var, 0.0).astype(np.float64), kernel.astype(np.float64),
                                         mode="constant")
            var[hole] = (var_total[hole] / n[hole]).astype(np.float32)
        s[hole] = SURFACE
        filled += int(hole.sum())
    return filled


def random_map(rng: np.random.Generator, noisy: bool) -> HeightMap:
    """Mostly-known floor with holes, steps, side cells, and heights at the flatness tolerance's edge."""
    ny, nx = int(rng.integers(4, 40)), int(rng.integers(4, 40))
    hm = HeightMap.empty((nx * 0.02, ny * 0.02), 0.02)
    ny, nx = hm.shape
    hm.state[:] = rng.choice(np.array([UNKNOWN, SURFACE, SIDE], np.uint8), size=(ny, nx), p=[0.25, 0.7, 0.05])
    base = np.where(rng.random((ny, nx)) < 0.1, 0.3, 0.0)
    spread = rng.choice(np.array([0.0, 0.004, 0.01, 0.02]))
    hm.heights_m[:] = np.where(hm.state != UNKNOWN, base + rng.uniform(0.0, spread, (ny, nx)) + 0.1, 0.0)
    hm.heights_m[rng.random((ny, nx)) < 0.05] = np.float32(0.11)  # exact spreads of 0.01 with 0.1 cells
    if noisy:
        hm.variance_m2[:] = np.where(hm.state == SURFACE, rng.uniform(0.0, 2e-5, (ny, nx)), 0.0)
    return hm


@pytest.mark.parametrize("noisy", [False, True])
def test_fill_small_holes_matches_the_filter_rule_bit_for_bit(noisy: bool) -> None:
    rng = np.random.default_rng(11 + noisy)
    total_filled = 0
    for _ in range(200):
        hm = random_map(rng, noisy)
        ref = hm.copy()
        ny, nx = hm.shape
        box = None
        if rng.random() < 0.6:
            x0, y0 = int(rng.integers(0, nx)), int(rng.integers(0, ny))
            box = (x0, y0, int(rng.integers(x0, nx + 1)), int(rng.integers(y0, ny + 1)))
        passes = int(rng.integers(1, 4))
        filled = fill_small_holes(hm, box, passes=passes)
        ix0, iy0, ix1, iy1 = box if box is not None else (0, 0, nx, ny)
        ix0, iy0, ix1, iy1 = max(0, ix0 - passes), max(0, iy0 - passes), min(nx, ix1 + passes), min(ny, iy1 + passes)
        ref_filled = 0
        if ix1 - ix0 >= 3 and iy1 - iy0 >= 3:
            cut = (slice(iy0, iy1), slice(ix0, ix1))
            ref_filled = reference_fill(ref.heights_m[cut], ref.state[cut], ref.variance_m2[cut], passes)
        assert filled == ref_filled
        assert np.array_equal(hm.heights_m.view(np.uint32), ref.heights_m.view(np.uint32))
        assert np.array_equal(hm.state, ref.state)
        assert np.array_equal(hm.variance_m2.view(np.uint32), ref.variance_m2.view(np.uint32))
        total_filled += filled
    assert total_filled > 100  # the cases exercise the filling, not only its refusals


@pytest.mark.parametrize("noisy", [False, True])
def test_flatness_boundary_is_decided_as_numpy_decides_it(noisy: bool) -> None:
    """Neighbour spreads within a few float32 steps of the tolerance: the same cells are filled."""
    rng = np.random.default_rng(2)
    decisions = set()
    for _ in range(40):
        low = np.float32(rng.uniform(0.0, 0.5))
        var = np.float32(rng.uniform(1e-6, 1e-4)) if noisy else np.float32(0.0)
        tol = np.float32(0.01) + np.float32(CLUSTER_SIGMAS) * np.sqrt(var)
        high = np.float32(low + tol)
        for _ in range(8):
            high = np.nextafter(high, np.float32(-1.0))
        for _ in range(16):
            hm = HeightMap.empty((0.06, 0.06), 0.02)
            hm.state[:] = SURFACE
            hm.state[1, 1] = UNKNOWN
            hm.heights_m[:] = low
            hm.heights_m[0, 2] = high
            hm.variance_m2[0, 0] = var
            ref = hm.copy()
            filled = fill_small_holes(hm, passes=1)
            assert filled == reference_fill(ref.heights_m, ref.state, ref.variance_m2, passes=1)
            assert np.array_equal(hm.heights_m.view(np.uint32), ref.heights_m.view(np.uint32))
            decisions.add(filled)
            high = np.nextafter(high, np.float32(1.0))
    assert decisions == {0, 1}
