"""The tiled height map holds exactly what the dense one does, and memory only where it was written."""

from __future__ import annotations

import numpy as np
import pytest

from bipedsim.errors import OptionsError, ReportError
from bipedsim.execution.stages.perception import stamp_soles
from bipedsim.planning.footsteps import Foothold, Stance
from bipedsim.robot.spec import load_robot
from bipedsim.sensing.heightmap import SIDE, SURFACE, UNKNOWN, HeightMap, fill_small_holes
from bipedsim.sensing.raycast import Scan, fuse_scan
from bipedsim.sensing.sparse_fill import fill_sparse_holes
from bipedsim.sensing.tiled_heightmap import TiledHeightMap
from bipedsim.tiles import TileStore

SIZE_XY = (14.0, 5.0)  # the scans reach x < 9.5 m only
CELL_M = 0.02


def random_scan(rng: np.random.Generator, noise_std_m: float) -> Scan:
    """Hits around a random sensor position: a floor, boxes on it (tops and faces), some hits off the map."""
    origin = np.array([rng.uniform(0.5, 6.5), rng.uniform(0.5, 4.5), 1.2])
    n = int(rng.integers(200, 3000))
    ang = rng.uniform(-np.pi, np.pi, n)
    dist = rng.uniform(0.1, 3.0, n)
    xy = origin[:2] + np.stack([np.cos(ang), np.sin(ang)], 1) * dist[:, None]
    z = np.where(rng.random(n) < 0.3, rng.choice([0.05, 0.2, 0.6], n), 0.0) + rng.normal(0, noise_std_m, n)
    pts = np.concatenate([xy, z[:, None]], axis=1)
    up = rng.random(n) < 0.85
    return Scan(origin_xyz=origin, points_xyz=pts, from_above=up, rays_cast=n, range_std_m=noise_std_m)


def assert_same(tiled: TiledHeightMap, dense: HeightMap) -> None:
    w = tiled.window((0, 0, dense.shape[1], dense.shape[0]))
    assert w.frame == dense.frame
    np.testing.assert_array_equal(w.heights_m.view(np.uint32), dense.heights_m.view(np.uint32))
    np.testing.assert_array_equal(w.state, dense.state)
    np.testing.assert_array_equal(w.variance_m2.view(np.uint32), dense.variance_m2.view(np.uint32))
    assert tiled.version == dense.version
    assert tiled.changed_box == dense.changed_box


@pytest.mark.parametrize("noise_std_m", [0.0, 0.01])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_tiled_fuse_carve_fill_equal_dense(seed: int, noise_std_m: float) -> None:
    rng = np.random.default_rng(seed)
    dense = HeightMap.empty(SIZE_XY, CELL_M)
    tiled = TiledHeightMap.empty(SIZE_XY, CELL_M, tile_cells=32)
    for _ in range(6):
        scan = random_scan(rng, noise_std_m)
        assert fuse_scan(tiled, scan, gap_fill_radius_m=0.1) == fuse_scan(dense, scan, gap_fill_radius_m=0.1)
        assert_same(tiled, dense)
    # the whole-map forms of the fillers (box None) as well
    assert fill_small_holes(tiled) == fill_small_holes(dense)
    assert fill_sparse_holes(tiled, 0.2) == fill_sparse_holes(dense, 0.2)
    assert_same(tiled, dense)
    assert (dense.state == SIDE).any() and (dense.state == SURFACE).any()
    assert tiled.tiles.allocated_cells < dense.shape[0] * dense.shape[1]


def test_tiled_sole_stamps_equal_dense() -> None:
    robot = load_robot("biped")
    dense = HeightMap.empty(SIZE_XY, CELL_M)
    tiled = TiledHeightMap.empty(SIZE_XY, CELL_M, tile_cells=32)
    stance = Stance(Foothold(1.0, 1.0, 0.05, 0.3, "left"), Foothold(1.1, 1.2, 0.05, 0.3, "right"))
    for hm in (dense, tiled):
        stamp_soles(hm, stance, robot)
    assert_same(tiled, dense)
    h, s = tiled.cells_at(*tiled.cell_index(np.array([[1.0, 1.0], [5.0, 4.0]])))
    assert s.tolist() == [SURFACE, UNKNOWN] and h[0] == np.float32(0.05) and h[1] == 0.0
    np.testing.assert_array_equal(tiled.height_at(np.array([[1.0, 1.0], [5.0, 4.0]])),
                                  dense.height_at(np.array([[1.0, 1.0], [5.0, 4.0]])))


def test_unwritten_map_reads_unknown_and_holds_nothing() -> None:
    hm = TiledHeightMap.empty((300.0, 300.0), CELL_M)  # 225 M cells: far past the dense limit
    assert hm.shape == (15000, 15000) and hm.tiles.allocated_cells == 0 and hm.explored() is None
    w = hm.window((100, 200, 400, 300))
    assert w.shape == (100, 300) and not w.state.any() and not w.heights_m.any() and not w.variance_m2.any()
    assert w.origin_xy == pytest.approx((2.0, 4.0))
    # writing only unknown cells allocates nothing
    with hm.edit((0, 0, 500, 500)) as e:
        e.version += 1
    assert hm.tiles.allocated_cells == 0 and hm.version == 1
    # a window is still held to the cell limit, with the message naming the limit
    with pytest.raises(OptionsError, match="BIPEDSIM_MAX_MAP_CELLS"):
        hm.window((0, 0, 15000, 15000))


def test_explored_box_and_npz_round_trip(tmp_path) -> None:
    hm = TiledHeightMap.empty((20.0, 20.0), CELL_M, tile_cells=64)
    hm.fuse(np.array([[10.01, 10.01, 0.1], [12.01, 11.01, 0.2]]), np.array([True, False]))
    assert hm.explored_box() == (448, 448, 640, 576)
    hm.save_npz(tmp_path / "sensed.npz")
    back = HeightMap.load_npz(tmp_path / "sensed.npz")
    assert back.origin_xy == pytest.approx((448 * CELL_M, 448 * CELL_M)) and back.shape == (128, 192)
    np.testing.assert_array_equal(back.height_at(np.array([[10.01, 10.01], [12.01, 11.01]])), [np.float32(0.1), np.nan])
    with np.load(tmp_path / "sensed.npz") as z:
        assert z["heights_m"].shape == (128, 192) and z["origin_xy"].tolist() == pytest.approx([8.96, 8.96])


def test_tile_store_reads_writes_and_tracks_versions() -> None:
    store = TileStore((10, 13), 4, {"a": np.float64, "b": bool})
    assert store.read((2, 3, 9, 8))["a"].shape == (5, 7)
    a = np.arange(35.0).reshape(5, 7)
    store.write((2, 3, 9, 8), {"a": a, "b": a > 30}, version=5)
    assert store.read((2, 3, 9, 8))["a"].tolist() == a.tolist()
    assert store.allocated_box() == (0, 0, 12, 8) and store.written_box(5) is None
    assert store.written_box(4) == (0, 0, 12, 8)
    g = store.gather(np.array([2, 8, 12]), np.array([3, 7, 9]))
    assert g["a"].tolist() == [0.0, 34.0, 0.0] and g["b"].tolist() == [False, True, False]


CAMPUS = """version: 1
name: campus_floor
size: [300.0, 300.0]
walls:
- [[0.0, 0.0], [300.0, 0.0]]
- [[300.0, 0.0], [300.0, 300.0]]
- [[300.0, 300.0], [0.0, 300.0]]
- [[0.0, 300.0], [0.0, 0.0]]
graph:
  vertices: {a: [150.0, 150.0], b: [152.0, 150.0]}
  edges: [[a, b]]
start: {position: [150.0, 150.0], yaw: 0.0}
goal: {position: [152.0, 150.0]}
"""


def test_executive_on_a_campus_allocates_nothing_until_sensed(tmp_path) -> None:
    from bipedsim.execution.executive import Executive
    from bipedsim.world import load_world

    path = tmp_path / "campus.yaml"
    path.write_text(CAMPUS)
    ex = Executive(load_world(path))
    try:
        assert ex.map.shape == (15000, 15000) and ex.map.tiles.allocated_cells == 0 and ex.map.nbytes == 0
        ex.start()
        ex.cycle()
        # one cycle's scans (4 m range) hold a few tiles of 2.56 m, not the 225 M cells of the world
        assert 0 < ex.map.tiles.allocated_cells < 50 * 128 * 128
        layer = ex.costtogo._layer
        assert layer is not None and 0 < layer.nbytes < 50 * 128 * 128 * 16
    finally:
        ex.close()


def scattered_map(rng: np.random.Generator) -> TiledHeightMap:
    """A 40 x 30 m map with a few sensed patches far apart (random heights, states and variances)."""
    hm = TiledHeightMap.empty((40.0, 30.0), CELL_M)
    for _ in range(4):
        ix0, iy0 = int(rng.integers(0, 1800)), int(rng.integers(0, 1300))
        with hm.edit((ix0, iy0, ix0 + 150, iy0 + 90)) as w:
            w.state[...] = rng.choice([UNKNOWN, SURFACE, SIDE], w.shape, p=[0.3, 0.5, 0.2])
            w.heights_m[...] = np.where(w.state != UNKNOWN, rng.uniform(0, 1, w.shape), 0).astype(np.float32)
            w.variance_m2[...] = np.where(w.state != UNKNOWN, rng.uniform(0, 1e-4, w.shape), 0).astype(np.float32)
            w.version += 1
    return hm


def test_overview_pools_blocks_of_a_large_explored_box() -> None:
    hm = scattered_map(np.random.default_rng(3))
    full = hm.explored()
    assert full is not None and hm.overview() is not None
    assert hm.overview().frame == full.frame  # small enough: the explored box itself
    pooled = hm.overview(max_cells=full.heights_m.size // 10)
    assert pooled is not None
    k = round(pooled.cell_size_m / CELL_M)
    assert k == 4 and pooled.origin_xy == full.origin_xy
    ny, nx = pooled.shape
    for i in range(300):  # every block against the rule, computed from the dense explored box
        cy, cx = np.random.default_rng(i).integers(0, (ny, nx))
        cut = (slice(cy * k, cy * k + k), slice(cx * k, cx * k + k))
        s, h = full.state[cut], full.heights_m[cut]
        if (s == SURFACE).any():
            assert pooled.state[cy, cx] == SURFACE and pooled.heights_m[cy, cx] == h[s == SURFACE].max()
        elif (s == SIDE).any():
            assert pooled.state[cy, cx] == SIDE and pooled.heights_m[cy, cx] == h[s == SIDE].max()
        else:
            assert pooled.state[cy, cx] == UNKNOWN and pooled.heights_m[cy, cx] == 0
        assert pooled.variance_m2[cy, cx] == full.variance_m2[cut].max()


def test_a_map_too_large_to_hold_densely_is_saved_by_tiles(tmp_path, monkeypatch) -> None:
    hm = scattered_map(np.random.default_rng(4))
    box = hm.explored_box()
    assert box is not None
    monkeypatch.setenv("BIPEDSIM_MAX_MAP_CELLS", str((box[2] - box[0]) * (box[3] - box[1]) - 1))
    hm.save_npz(tmp_path / "sensed.npz")
    with np.load(tmp_path / "sensed.npz") as z:  # plain numpy reads it
        assert "tile_heights_m" in z.files and "heights_m" not in z.files
    with pytest.raises(ReportError, match="tiled archive"):
        HeightMap.load_npz(tmp_path / "sensed.npz")
    back = TiledHeightMap.load_npz(tmp_path / "sensed.npz")
    assert back.frame.shape == hm.frame.shape and back.allocated_cells == hm.allocated_cells
    for key in hm.tiles.tiles:
        b = hm.tiles.tile_box(*key)
        a, c = hm.window(b), back.window(b)
        for name in ("heights_m", "state", "variance_m2"):
            np.testing.assert_array_equal(getattr(a, name), getattr(c, name))
    monkeypatch.delenv("BIPEDSIM_MAX_MAP_CELLS")
    hm.save_npz(tmp_path / "dense.npz")  # within the limit: the dense explored box, read back by either class
    dense = HeightMap.load_npz(tmp_path / "dense.npz")
    again = TiledHeightMap.load_npz(tmp_path / "dense.npz").window((0, 0, dense.shape[1], dense.shape[0]))
    np.testing.assert_array_equal(again.heights_m, dense.heights_m)
    np.testing.assert_array_equal(again.state, dense.state)


def test_a_malformed_tiled_archive_names_its_array(tmp_path) -> None:
    np.savez(tmp_path / "bad.npz", tile_heights_m=np.zeros((2, 4, 4), np.float32),
             tile_classes=np.zeros((2, 4, 4), np.uint8), tile_variance_m2=np.zeros((1, 4, 4), np.float32),
             tile_yx=np.zeros((2, 2), np.int64), tile_cells=np.int64(4), shape=np.array([8, 8]),
             cell_size_m=np.float64(0.02), origin_xy=np.zeros(2))
    with pytest.raises(ReportError, match="tile_heights_m"):
        TiledHeightMap.load_npz(tmp_path / "bad.npz")
    np.savez(tmp_path / "part.npz", tile_heights_m=np.zeros((1, 4, 4), np.float32))
    with pytest.raises(ReportError, match="tile_classes"):
        TiledHeightMap.load_npz(tmp_path / "part.npz")


def test_saved_archives_hold_what_a_dense_copy_would(tmp_path, monkeypatch) -> None:
    """Both formats, streamed from the tiles, equal member for member the archives written from whole arrays."""
    import zipfile

    def members(path) -> list[tuple[str, bytes]]:
        with zipfile.ZipFile(path) as z:
            return [(info.filename, z.read(info)) for info in z.infolist()]

    hm = TiledHeightMap.empty((40.0, 30.0), CELL_M)  # 2000 x 1500 cells: the last tile row and column are cut
    with hm.edit((1850, 1400, 2000, 1500)) as w:  # a patch in the cut corner tiles
        w.state[...], w.heights_m[...], w.variance_m2[...] = SURFACE, 0.25, 1e-5
        w.version += 1
    rng = np.random.default_rng(5)
    with hm.edit((300, 200, 500, 333)) as w:
        w.state[...] = rng.choice([UNKNOWN, SURFACE, SIDE], w.shape)
        w.heights_m[...] = rng.uniform(0, 1, w.shape).astype(np.float32)
        w.variance_m2[...] = rng.uniform(0, 1e-4, w.shape).astype(np.float32)
        w.version += 1
    hm.save_npz(tmp_path / "dense.npz")
    full = hm.explored()
    assert full is not None
    np.savez_compressed(tmp_path / "ref_dense.npz", heights_m=full.heights_m, classes=full.state,
                        class_names=np.array(["unknown", "surface", "side"]), variance_m2=full.variance_m2,
                        cell_size_m=np.float64(CELL_M), origin_xy=np.asarray(full.origin_xy, np.float64),
                        version=np.int64(1))
    assert members(tmp_path / "dense.npz") == members(tmp_path / "ref_dense.npz")

    box = hm.explored_box()
    assert box is not None
    monkeypatch.setenv("BIPEDSIM_MAX_MAP_CELLS", str((box[2] - box[0]) * (box[3] - box[1]) - 1))
    hm.save_npz(tmp_path / "tiled.npz")
    keys = sorted(hm.tiles.tiles)

    def stack(name: str) -> np.ndarray:
        return np.stack([np.pad(t := hm.tiles.tiles[k][name], ((0, 128 - t.shape[0]), (0, 128 - t.shape[1])))
                         for k in keys])

    np.savez_compressed(tmp_path / "ref_tiled.npz", tile_heights_m=stack("heights_m"), tile_classes=stack("state"),
                        tile_variance_m2=stack("variance_m2"), tile_yx=np.array(keys, np.int64),
                        tile_cells=np.int64(128), shape=np.array(hm.shape, np.int64),
                        class_names=np.array(["unknown", "surface", "side"]), cell_size_m=np.float64(CELL_M),
                        origin_xy=np.zeros(2), version=np.int64(2))
    assert members(tmp_path / "tiled.npz") == members(tmp_path / "ref_tiled.npz")
