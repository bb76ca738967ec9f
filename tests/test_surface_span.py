"""The compiled even-ground test of the cost-to-go surface rule equals its filter form."""

from __future__ import annotations

import numpy as np
import pytest

from bipedsim.planning.costtogo.classes import even_span_reference
from bipedsim.planning.kernels.surface_span import even_cells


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
