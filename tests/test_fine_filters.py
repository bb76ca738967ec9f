"""The compiled window filters of the cost-to-go fine rules equal their filter forms."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage

from bipedsim.planning.costtogo.classes import even_span_reference
from bipedsim.planning.kernels.fine_filters import even_cells, floor_min


@pytest.mark.parametrize("shape", [(1, 1), (3, 7), (40, 33), (64, 64)])
def test_even_cells_equal_the_filters(shape: tuple[int, int]) -> None:
    rng = np.random.default_rng(sum(shape))
    heights = np.where(rng.random(shape) < 0.1, 2.5, 0.0).astype(np.float32)
    rough = rng.random(shape) < 0.5
    heights[rough] += (rng.random(int(rough.sum())) * 0.05).astype(np.float32)
    walkable = rng.random(shape) < 0.8
    want = walkable & even_span_reference(heights, 0.03, 1e-6)
    got = even_cells(heights, walkable, 0.03, 1e-6)
    assert got.dtype == bool and np.array_equal(got, want)


def test_even_cells_on_flat_and_stepped_ground() -> None:
    heights = np.zeros((20, 20), np.float32)
    walkable = np.ones((20, 20), bool)
    assert not even_cells(heights, walkable, 0.03, 1e-6).any()  # no span: flat floor, factor 1
    heights[:, 10:] = 0.02  # a 2 cm step: even ground within 2 cells of it, nothing else
    got = even_cells(heights, walkable, 0.03, 1e-6)
    assert got[:, 8:12].all() and not got[:, :8].any() and not got[:, 12:].any()
    heights[:, 10:] = 0.5  # a tall step is no even ground
    assert not even_cells(heights, walkable, 0.03, 1e-6).any()


@pytest.mark.parametrize(("shape", "size"), [((1, 1), 1), ((1, 1), 27), ((5, 3), 3), ((40, 33), 5), ((70, 130), 27),
                                             ((130, 70), 9)])
def test_floor_min_of_all_surface_cells_equals_the_square_minimum_filter(shape: tuple[int, int], size: int) -> None:
    rng = np.random.default_rng(size)
    values = rng.uniform(-1, 3, shape).astype(np.float32)
    values[rng.random(shape) < 0.2] = np.inf  # no floor evidence
    want = ndimage.minimum_filter(values, size=size, mode="nearest")
    everywhere = np.ones(shape, np.uint8), np.zeros(shape, bool)  # every cell a surface cell, none a gap
    got = floor_min(values, *everywhere, 1, size)
    assert got.dtype == np.float32 and np.array_equal(got, want)


def test_floor_min_equals_the_filter_of_the_floor_source() -> None:
    rng = np.random.default_rng(5)
    shape = (90, 61)
    heights = rng.uniform(-0.5, 2.5, shape).astype(np.float32)
    state = rng.integers(0, 3, shape).astype(np.uint8)
    gap = rng.random(shape) < 0.1
    source = np.where((state == 1) & ~gap, heights, np.float32(np.inf)).astype(np.float32)
    for size in (1, 3, 27):
        want = ndimage.minimum_filter(source, size=size, mode="nearest")
        assert np.array_equal(floor_min(heights, state, gap, 1, size), want)
