"""The compiled fusion kernel against the vectorised numpy formulation of the rule, bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

from bipedsim.sensing.fuse_kernel import fuse_hits
from bipedsim.sensing.heightmap import CLUSTER_SIGMAS, GATE_SIGMAS, HEIGHT_EPS_M, SIDE, SURFACE, UNKNOWN, HeightMap


def reference_fuse(heights: np.ndarray, state: np.ndarray, variance: np.ndarray, ix: np.ndarray, iy: np.ndarray,
                   z: np.ndarray, up: np.ndarray, var: np.ndarray) -> tuple[int, tuple[int, int, int, int]]:
    """The rule as numpy computed it before the kernel (np.unique, np.maximum.at, np.bincount), in place."""
    nx = heights.shape[1]
    flat = iy * nx + ix
    cells, inverse = np.unique(flat, return_inverse=True)
    zmax = np.full(len(cells), -np.inf)
    np.maximum.at(zmax, inverse, z)
    if not var.any() and not variance.ravel()[cells].any():
        top = np.full(len(cells), -np.inf)
        np.maximum.at(top, inverse, np.where(up, z, -np.inf))
        heights.ravel()[cells] = np.maximum(zmax, 0.0).astype(np.float32)
        state.ravel()[cells] = np.where(top >= zmax - HEIGHT_EPS_M, SURFACE, SIDE).astype(np.uint8)
    else:
        var_max = np.zeros(len(cells))
        np.maximum.at(var_max, inverse, var)
        gate = CLUSTER_SIGMAS * np.sqrt(2.0 * var_max) + HEIGHT_EPS_M
        upper = z >= (zmax - gate)[inverse]
        n_up = np.bincount(inverse[upper], minlength=len(cells)).astype(np.float64)
        z_new = np.bincount(inverse[upper], weights=z[upper], minlength=len(cells)) / n_up
        var_new = np.bincount(inverse[upper], weights=var[upper], minlength=len(cells)) / (n_up * n_up)
        top_hit = np.bincount(inverse[upper & up], minlength=len(cells)) > 0
        new_state = np.where(top_hit, SURFACE, SIDE).astype(np.uint8)
        z_new = np.where(top_hit, z_new, zmax)
        z_old = heights.ravel()[cells].astype(np.float64)
        var_old = variance.ravel()[cells].astype(np.float64)
        var_sum = var_old + var_new
        fuse = ((state.ravel()[cells] == SURFACE) & top_hit & (var_sum > 0)
                & (np.abs(z_new - z_old) <= GATE_SIGMAS * np.sqrt(var_sum) + HEIGHT_EPS_M))
        safe = np.where(fuse, var_sum, 1.0)
        z_out = np.where(fuse, (z_old * var_new + z_new * var_old) / safe, z_new)
        var_out = np.where(fuse, var_old * var_new / safe, var_new)
        heights.ravel()[cells] = np.maximum(z_out, 0.0).astype(np.float32)
        variance.ravel()[cells] = var_out.astype(np.float32)
        state.ravel()[cells] = new_state
    cy, cx = np.divmod(cells, nx)
    return len(cells), (int(cx.min()), int(cy.min()), int(cx.max()) + 1, int(cy.max()) + 1)


def random_case(rng: np.random.Generator, noisy: bool, noisy_map: bool) -> tuple[np.ndarray, ...]:
    """A map with every state, and a scan whose hits crowd into few cells (several hits per cell)."""
    ny, nx = int(rng.integers(3, 30)), int(rng.integers(3, 30))
    state = rng.choice(np.array([UNKNOWN, SURFACE, SIDE], np.uint8), size=(ny, nx))
    heights = np.where(state != UNKNOWN, rng.uniform(0.0, 0.5, (ny, nx)), 0.0).astype(np.float32)
    variance = np.zeros((ny, nx), np.float32)
    if noisy_map:
        variance = np.where(state == SURFACE, rng.uniform(0.0, 4e-4, (ny, nx)) * (rng.random((ny, nx)) < 0.8),
                            0.0).astype(np.float32)
    n = int(rng.integers(1, 400))
    ix = rng.integers(0, nx, n).astype(np.int64)
    iy = rng.integers(0, ny, n).astype(np.int64)
    # heights near the stored ones (fusion), near each other (clusters), exact repeats, and below the floor
    z = heights[iy, ix].astype(np.float64) + rng.normal(0.0, 0.02, n)
    wild = rng.random(n) < 0.2
    z[wild] = rng.uniform(-0.05, 0.6, int(wild.sum()))
    repeat = rng.random(n) < 0.1
    z[repeat] = np.round(z[repeat], 2)
    z[rng.random(n) < 0.05] = -0.01
    up = rng.random(n) < 0.7
    var = rng.uniform(0.0, 4e-4, n) * (rng.random(n) < 0.9) if noisy else np.zeros(n)
    return heights, state, variance, ix, iy, z, up, var


@pytest.mark.parametrize(("noisy", "noisy_map"), [(False, False), (True, False), (False, True), (True, True)])
def test_kernel_matches_numpy_rule_bit_for_bit(noisy: bool, noisy_map: bool) -> None:
    rng = np.random.default_rng(17 + 2 * noisy + noisy_map)
    for _ in range(150):
        heights, state, variance, ix, iy, z, up, var = random_case(rng, noisy, noisy_map)
        ref = (heights.copy(), state.copy(), variance.copy())
        n_ref, box_ref = reference_fuse(*ref, ix, iy, z, up, var)
        n, *box = fuse_hits(heights, state, variance, ix, iy, z, up, var, CLUSTER_SIGMAS, GATE_SIGMAS, HEIGHT_EPS_M)
        assert (n, tuple(box)) == (n_ref, box_ref)
        assert np.array_equal(heights.view(np.uint32), ref[0].view(np.uint32))
        assert np.array_equal(state, ref[1])
        assert np.array_equal(variance.view(np.uint32), ref[2].view(np.uint32))


def test_kernel_fuses_a_window_view_in_place() -> None:
    """A window of a larger map (a strided view) is updated where the map is, like the whole map would be."""
    rng = np.random.default_rng(5)
    heights, state, variance, ix, iy, z, up, var = random_case(rng, True, True)
    big = [np.zeros((heights.shape[0] + 4, heights.shape[1] + 6), a.dtype) for a in (heights, state, variance)]
    for b, a in zip(big, (heights, state, variance), strict=True):
        b[2:-2, 3:-3] = a
    views = [b[2:-2, 3:-3] for b in big]
    fuse_hits(*views, ix, iy, z, up, var, CLUSTER_SIGMAS, GATE_SIGMAS, HEIGHT_EPS_M)
    reference_fuse(heights, state, variance, ix, iy, z, up, var)
    for b, a in zip(big, (heights, state, variance), strict=True):
        assert np.array_equal(b[2:-2, 3:-3], a)
        assert not b[:2].any() and not b[:, :3].any()


def test_heightmap_fuse_uses_the_rule_on_noisy_repeated_scans() -> None:
    """Repeated noisy scans of a flat floor converge, as the min-variance fusion of the rule promises."""
    rng = np.random.default_rng(3)
    hm = HeightMap.empty((0.2, 0.2), 0.02)
    ref = hm.copy()
    for _ in range(20):
        xy = rng.uniform(0.0, 0.2, (300, 2))
        pts = np.column_stack([xy, 0.1 + rng.normal(0.0, 0.01, len(xy))])
        var = np.full(len(xy), 1e-4)
        touched = hm.fuse(pts, np.ones(len(xy), bool), var)
        rix, riy = ref.cell_index(pts[:, :2])
        n_ref, box = reference_fuse(ref.heights_m, ref.state, ref.variance_m2, rix, riy, pts[:, 2],
                                    np.ones(len(xy), bool), var)
        assert touched == n_ref and hm.changed_box == box
    assert np.array_equal(hm.heights_m, ref.heights_m) and np.array_equal(hm.variance_m2, ref.variance_m2)
    assert abs(float(np.mean(hm.heights_m)) - 0.1) < 0.002
