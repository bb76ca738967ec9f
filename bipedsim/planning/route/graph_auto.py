"""``graph: auto``: a floor-plan graph generated from the walls (a pruned medial axis of the free space).

Steps, all on a raster of the floor plan (so an imported occupancy map works the same way):

1. Rasterise the walls tightly (:meth:`OccupancyRaster.from_walls`: a wall thinner than a cell widened to one,
   no wall grown, so a coarse raster keeps the cells of a 1 m door), at ``cell_size_m`` or, on a floor that
   would need more than ``max_cells`` cells, at the cell that keeps ``max_cells``
   (:meth:`AutoGraphConfig.cell_for`).
2. Euclidean distance transform of the free space with its feature transform (scipy). A free cell whose
   nearest wall cell differs a lot from that of a neighbour lies on the medial axis (ridge); only cells with
   at least ``min_clearance_m`` are kept. The ridge is thinned to one cell (Zhang-Suen, vectorised).
3. The ridge cells become a graph: junctions (3 or more branches), dead ends, and chains between them.
   Spurs into corners (clearance falling steadily to the end) and short stubs are pruned repeatedly.
4. Vertices: junctions, dead ends and door crossings (a clear local minimum of clearance along a chain).
   Each chain becomes straight edges, split at its farthest cell until every edge keeps a clearance margin
   on the raster, so no edge crosses a wall. An edge longer than ``max_edge_m`` is split into equal pieces.

Vertices are named ``j<i>`` (junction), ``e<i>`` (dead end), ``d<i>`` (door), ``b<i>`` (bend) and ``p<i>``
(path: a point splitting a long edge).
"""

from __future__ import annotations

import dataclasses
import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass

import networkx as nx
import numpy as np
from scipy import ndimage, sparse

from bipedsim.errors import OptionsError
from bipedsim.grid import FramedRaster, GridFrame
from bipedsim.world import GraphSpec, Wall, World

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class AutoGraphConfig:
    """Settings of graph generation.

    Attributes:
        cell_size_m: raster cell size [m]; coarser is faster (big imported maps: 0.1 or more). A floor of more
            than ``max_cells`` such cells is rasterised at the cell that keeps ``max_cells``
            (:meth:`cell_for`).
        max_cells: the most cells of the raster (a 320 x 320 m campus: 0.16 m cells).
        min_clearance_m: the skeleton runs only where the distance to a wall is at least this [m].
        corner_slope: a dead-end spur whose clearance falls by at least this many metres per metre of its
            length is a spur into a corner and is pruned (a corner bisector falls by about 0.71).
        min_spur_m: dead-end spurs shorter than this are pruned [m].
        merge_m: junctions closer than this along the skeleton are merged into one [m].
        door_rise_m: a door crossing is a local minimum of clearance with at least this rise on both
            sides within ``door_window_m`` [m].
        door_window_m: half-width of the window for door detection [m].
        edge_clearance_ratio: a straight edge keeps at least this fraction of the smallest clearance of the
            skeleton chain it replaces.
        min_component_m: skeleton components with less total length than this are dropped [m].
        max_edge_m: a longer straight edge is split into equal pieces by ``path`` vertices (a route across open
            ground steers to a vertex at most this far ahead) [m].
    """

    cell_size_m: float = 0.05
    min_clearance_m: float = 0.3
    corner_slope: float = 0.5
    min_spur_m: float = 0.5
    merge_m: float = 0.4
    door_rise_m: float = 0.15
    door_window_m: float = 1.5
    edge_clearance_ratio: float = 0.6
    min_component_m: float = 1.0
    max_edge_m: float = 5.0
    max_cells: int = 4_000_000

    def __post_init__(self) -> None:
        for name in ("cell_size_m", "min_clearance_m", "door_window_m", "max_edge_m", "max_cells"):
            if not getattr(self, name) > 0:
                raise OptionsError(f"auto graph {name} must be > 0, got {getattr(self, name)}")
        if not 0 < self.edge_clearance_ratio <= 1:
            raise OptionsError(f"auto graph edge_clearance_ratio must be in (0, 1], got {self.edge_clearance_ratio}")

    def cell_for(self, size_xy: tuple[float, float]) -> float:
        """The raster cell for a floor of ``size_xy`` [m]: ``cell_size_m``, coarser when that would make more than
        ``max_cells`` cells [m]."""
        return max(self.cell_size_m, math.sqrt(size_xy[0] * size_xy[1] / self.max_cells))


@dataclass(frozen=True, eq=False)
class OccupancyRaster(FramedRaster):
    """A top-down occupancy raster of the floor plan.

    Attributes:
        occupied: (ny, nx) bool, True where a wall (or unknown/out of bounds) is; row ``iy`` is y.
        frame: where the raster lies in the world (its shape is that of ``occupied``).
    """

    occupied: np.ndarray
    frame: GridFrame

    def __post_init__(self) -> None:
        if tuple(self.occupied.shape) != tuple(self.frame.shape):
            raise ValueError(f"occupancy raster of shape {self.occupied.shape} in a frame of shape {self.frame.shape}")

    @classmethod
    def from_walls(cls, walls: Sequence[Wall], size_xy: tuple[float, float], cell_size_m: float,
                   tight: bool = False) -> OccupancyRaster:
        """Rasterise wall rectangles over ``(0, 0)..size_xy``; the border ring of cells is occupied.

        A cell is occupied when its centre lies in a wall rectangle grown by half a cell. With ``tight``, the
        rectangle is only widened (and lengthened) where it is thinner (shorter) than one cell, to a cell
        measured along the raster's axes (``cell * (|cos| + |sin|)`` of its direction, so a slanted wall still
        makes a 4-connected line of cells): a gap between walls thicker than a cell then loses no cells, where
        the half-cell growth closes up to a cell of it (a 1 m door keeps 3 or 4 free 0.256 m cells, not 2 or 3).
        """
        nx_, ny_ = int(math.ceil(size_xy[0] / cell_size_m)), int(math.ceil(size_xy[1] / cell_size_m))
        frame = GridFrame((0.0, 0.0), cell_size_m, (ny_, nx_))
        occ = np.zeros(frame.shape, dtype=bool)
        grow = 0.0 if tight else 0.5 * cell_size_m
        for w in walls:
            (ax, ay), (bx, by) = w.start_xy, w.end_xy
            length = math.hypot(bx - ax, by - ay)
            ux, uy = (bx - ax) / length, (by - ay) / length
            ext = (w.thickness_m / 2 if getattr(w, "extend_ends", True) else 0.0) + grow
            half_l, half_t = length / 2 + ext, w.thickness_m / 2 + grow
            if tight:
                least = 0.5 * cell_size_m * (abs(ux) + abs(uy)) * (1.0 + 1e-6)  # centres on the edge count
                half_l, half_t = max(half_l, least), max(half_t, least)
            cx, cy = (ax + bx) / 2, (ay + by) / 2
            rx = abs(ux) * half_l + abs(uy) * half_t
            ry = abs(uy) * half_l + abs(ux) * half_t
            # the cells whose centres may lie in the rectangle, with a cell to spare on every side
            ix0, iy0, ix1, iy1 = frame.box_of(cx - rx - cell_size_m, cy - ry - cell_size_m,
                                              cx + rx + cell_size_m, cy + ry + cell_size_m)
            if ix0 >= ix1 or iy0 >= iy1:
                continue
            xs = frame.cell_center_xy(np.arange(ix0, ix1), 0)[0] - cx
            ys = frame.cell_center_xy(0, np.arange(iy0, iy1))[1] - cy
            along = xs[None, :] * ux + ys[:, None] * uy
            across = -xs[None, :] * uy + ys[:, None] * ux
            occ[iy0:iy1, ix0:ix1] |= (np.abs(along) <= half_l) & (np.abs(across) <= half_t)
        occ[0, :] = occ[-1, :] = True
        occ[:, 0] = occ[:, -1] = True
        return cls(occ, frame)

    def cell_centers_xy(self, flat: np.ndarray) -> np.ndarray:
        """(n, 2) float64 world positions of cells given by flat indices into :attr:`occupied`."""
        return self.frame.flat_centers_xy(flat)


@dataclass(frozen=True)
class AutoGraph:
    """A generated graph.

    Attributes:
        vertices: name -> (x, y) [m].
        edges: vertex name pairs.
        kinds: name -> ``junction``, ``end``, ``door``, ``bend`` or ``path``.
        clearance_m: name -> distance to the nearest wall cell [m].
    """

    vertices: dict[str, tuple[float, float]]
    edges: tuple[tuple[str, str], ...]
    kinds: dict[str, str]
    clearance_m: dict[str, float]

    def to_spec(self) -> GraphSpec:
        return GraphSpec(vertices=dict(self.vertices), edges=self.edges, auto=True)


def graph_from_world(world: World, config: AutoGraphConfig | None = None) -> AutoGraph:
    """Generate the floor-plan graph of ``world`` from its walls."""
    cfg = config or AutoGraphConfig()
    cell = cfg.cell_for(world.size_xy)
    if cell != cfg.cell_size_m:
        log.info("auto graph of a %g x %g m floor: %.3f m cells (at most %d)", *world.size_xy, cell, cfg.max_cells)
        cfg = dataclasses.replace(cfg, cell_size_m=cell)
    raster = OccupancyRaster.from_walls(world.walls, world.size_xy, cfg.cell_size_m, tight=True)
    return generate_graph(raster, cfg)


# ----- skeleton ------------------------------------------------------------------------------------------

_OFFSETS8 = ((-1, 0), (-1, 1), (0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1))  # Zhang-Suen P2..P9


def _ridge(free: np.ndarray, dist_m: np.ndarray, feat: np.ndarray, jump_cells: float,
           min_clearance_m: float) -> np.ndarray:
    """(ny, nx) bool cells whose nearest wall cell jumps by more than ``jump_cells`` to a neighbour's."""
    ridge = np.zeros_like(free)
    fy, fx = feat[0], feat[1]
    thr2 = jump_cells * jump_cells
    for axis in (0, 1):
        sl_a = (slice(None, -1), slice(None)) if axis == 0 else (slice(None), slice(None, -1))
        sl_b = (slice(1, None), slice(None)) if axis == 0 else (slice(None), slice(1, None))
        d2 = (fy[sl_a] - fy[sl_b]).astype(np.int64) ** 2 + (fx[sl_a] - fx[sl_b]).astype(np.int64) ** 2
        pair = (d2 > thr2) & free[sl_a] & free[sl_b]
        a_wins = dist_m[sl_a] >= dist_m[sl_b]  # one cell per pair keeps the ridge thin
        ridge[sl_a] |= pair & a_wins
        ridge[sl_b] |= pair & ~a_wins
    return ridge & (dist_m >= min_clearance_m)


def _thin(img: np.ndarray) -> np.ndarray:
    """Zhang-Suen thinning of a bool image, touching only the set cells each pass."""
    padded = np.pad(img, 1)
    w = padded.shape[1]
    offs = np.array([dy * w + dx for dy, dx in _OFFSETS8])
    flat = padded.ravel()
    while True:
        changed = False
        for step in (0, 1):
            idx = np.flatnonzero(flat)
            if idx.size == 0:
                break
            nb = flat[idx[:, None] + offs[None, :]].astype(np.int8)  # (n, 8): P2..P9
            b = nb.sum(axis=1)
            a = ((nb == 0) & (np.roll(nb, -1, axis=1) == 1)).sum(axis=1)
            p2, p4, p6, p8 = nb[:, 0], nb[:, 2], nb[:, 4], nb[:, 6]
            cond = ((p2 * p4 * p6 == 0) & (p4 * p6 * p8 == 0) if step == 0
                    else (p2 * p4 * p8 == 0) & (p2 * p6 * p8 == 0))
            delete = (b >= 2) & (b <= 6) & (a == 1) & cond
            if delete.any():
                flat[idx[delete]] = False
                changed = True
        if not changed:
            break
    return padded[1:-1, 1:-1].copy()


def _pixel_graph(skel: np.ndarray) -> sparse.csr_matrix:
    """8-connected adjacency of skeleton cells (flat indices), without diagonal shortcuts of L-corners."""
    ny, nx_ = skel.shape
    rows: list[np.ndarray] = []
    cols: list[np.ndarray] = []
    padded = np.pad(skel, 1)
    for dy, dx in ((0, 1), (1, 0), (1, 1), (1, -1)):
        src = skel & padded[1 + dy:1 + dy + ny, 1 + dx:1 + dx + nx_]
        if dy != 0 and dx != 0:
            corner_a = padded[1 + dy:1 + dy + ny, 1:1 + nx_]
            corner_b = padded[1:1 + ny, 1 + dx:1 + dx + nx_]
            src &= ~(corner_a | corner_b)
        iy, ix = np.nonzero(src)
        a = iy * nx_ + ix
        b = (iy + dy) * nx_ + (ix + dx)
        rows += [a, b]
        cols += [b, a]
    r = np.concatenate(rows) if rows else np.zeros(0, dtype=np.int64)
    c = np.concatenate(cols) if cols else np.zeros(0, dtype=np.int64)
    n = ny * nx_
    return sparse.csr_matrix((np.ones(r.size, dtype=np.int8), (r, c)), shape=(n, n))


def _trace(adj: sparse.csr_matrix, cells: np.ndarray, dist_m: np.ndarray) -> nx.MultiGraph:
    """Junction clusters and dead ends as nodes, chains of degree-2 cells as edges (attribute ``cells``)."""
    indptr, indices = adj.indptr, adj.indices
    deg = np.diff(indptr)
    dflat = dist_m.ravel()

    def nbrs(c: int) -> np.ndarray:
        return indices[indptr[c]:indptr[c + 1]]

    g = nx.MultiGraph()
    node_of: dict[int, int] = {}
    junction = [int(c) for c in cells if deg[c] >= 3]
    jset = set(junction)
    seen: set[int] = set()
    for c in junction:  # clusters of touching junction cells form one node
        if c in seen:
            continue
        stack, members = [c], []
        seen.add(c)
        while stack:
            x = stack.pop()
            members.append(x)
            for y in nbrs(x):
                y = int(y)
                if y in jset and y not in seen:
                    seen.add(y)
                    stack.append(y)
        rep = max(members, key=lambda m: (dflat[m], -m))
        nid = g.number_of_nodes()
        g.add_node(nid, cell=rep, kind="junction")
        for m in members:
            node_of[m] = nid
    for c in cells:
        c = int(c)
        if deg[c] == 1:
            nid = g.number_of_nodes()
            g.add_node(nid, cell=c, kind="end")
            node_of[c] = nid
    visited: set[int] = set()

    def walk(start: int, first: int) -> None:
        path = [g.nodes[node_of[start]]["cell"]] if start != g.nodes[node_of[start]]["cell"] else []
        path.append(start)
        prev, cur = start, first
        while cur not in node_of:
            visited.add(cur)
            path.append(cur)
            nxt = [int(y) for y in nbrs(cur) if int(y) != prev]
            if not nxt:
                break
            prev, cur = cur, nxt[0]
            if cur == path[0] or (cur in visited and cur not in node_of):
                break
        if cur in node_of:
            path.append(cur)
            end_rep = g.nodes[node_of[cur]]["cell"]
            if end_rep != cur:
                path.append(end_rep)
            g.add_edge(node_of[start], node_of[cur], cells=np.array(path, dtype=np.int64))

    done_steps: set[tuple[int, int]] = set()
    for c in list(node_of):
        for y in nbrs(c):
            y = int(y)
            if y in node_of:
                if node_of[y] != node_of[c] and (y, c) not in done_steps:
                    done_steps.add((c, y))
                    g.add_edge(node_of[c], node_of[y], cells=np.array(
                        [g.nodes[node_of[c]]["cell"], c, y, g.nodes[node_of[y]]["cell"]], dtype=np.int64))
                continue
            if y in visited:
                continue
            walk(c, y)
    for c in cells:  # loops with no junction at all: cut them open at one cell
        c = int(c)
        if deg[c] == 2 and c not in visited and c not in node_of:
            nid = g.number_of_nodes()
            g.add_node(nid, cell=c, kind="bend")
            node_of[c] = nid
            walk(c, int(nbrs(c)[0]))
    return g


def _chain_length_m(cells: np.ndarray, shape: tuple[int, int], cell_m: float) -> float:
    iy, ix = np.unravel_index(cells, shape)
    return float(np.hypot(np.diff(iy), np.diff(ix)).sum() * cell_m)


def _oriented(cells: np.ndarray, g: nx.MultiGraph, a: int) -> np.ndarray:
    """The chain's cells ordered to start at node ``a``."""
    return cells if cells[0] == g.nodes[a]["cell"] else cells[::-1]


def _merge_degree2(g: nx.MultiGraph) -> bool:
    changed = False
    for n in list(g.nodes):
        if n not in g or g.nodes[n]["kind"] == "bend" or g.degree(n) != 2:
            continue
        es = list(g.edges(n, keys=True, data="cells"))
        if len(es) != 2 or any(u == v for u, v, _, _ in es):
            continue
        (_, x, _, c1), (_, y, _, c2) = es
        part1 = _oriented(c1, g, x)  # x .. n
        part2 = _oriented(c2, g, n)  # n .. y
        g.remove_node(n)
        g.add_edge(x, y, cells=np.concatenate([part1, part2[1:]]))
        changed = True
    return changed


def _prune(g: nx.MultiGraph, dflat: np.ndarray, shape: tuple[int, int], cfg: AutoGraphConfig) -> None:
    cell = cfg.cell_size_m
    for _ in range(1000):
        changed = False
        spurs: dict[int, list[tuple[float, int]]] = {}
        for n in list(g.nodes):
            if g.degree(n) != 1:
                continue
            (_, j, cells), = g.edges(n, data="cells")
            if j == n or g.degree(j) < 3:
                continue
            length = _chain_length_m(cells, shape, cell)
            r_end = float(dflat[g.nodes[n]["cell"]])
            r_j = float(dflat[g.nodes[j]["cell"]])
            if length < cfg.min_spur_m or (r_j - r_end) >= cfg.corner_slope * length:
                spurs.setdefault(j, []).append((length, n))
        for j, found in spurs.items():
            found.sort()
            if len(found) >= g.degree(j):
                found = found[:-1]  # never strip a junction bare: keep its longest branch
            for _, n in found:
                g.remove_node(n)
                changed = True
        # merge junctions joined by a very short chain
        for u, v, k, cells in list(g.edges(keys=True, data="cells")):
            if u == v or u not in g or v not in g or not g.has_edge(u, v, k):
                continue
            if g.degree(u) < 3 or g.degree(v) < 3:
                continue
            if _chain_length_m(cells, shape, cell) >= cfg.merge_m:
                continue
            g.remove_edge(u, v, k)
            keep, drop = (u, v) if dflat[g.nodes[u]["cell"]] >= dflat[g.nodes[v]["cell"]] else (v, u)
            kc = g.nodes[keep]["cell"]
            for _, w, c in list(g.edges(drop, data="cells")):
                if w == drop:
                    g.add_edge(keep, keep, cells=np.concatenate([[kc], c, [kc]]))
                else:
                    g.add_edge(keep, w, cells=np.concatenate([[kc], _oriented(c, g, drop)]))
            g.remove_node(drop)
            changed = True
        changed = _merge_degree2(g) or changed
        if not changed:
            break


def _doors(cells: np.ndarray, r: np.ndarray, s: np.ndarray, cfg: AutoGraphConfig) -> list[int]:
    """Indices into ``cells`` of door crossings: clear local minima of clearance along the chain."""
    out: list[int] = []
    n = len(cells)
    tol = 0.5 * cfg.cell_size_m
    k = 1
    while k < n - 1:
        lo = np.searchsorted(s, s[k] - cfg.door_window_m)
        hi = np.searchsorted(s, s[k] + cfg.door_window_m, side="right")
        if r[k] > r[lo:hi].min() + 1e-12:
            k += 1
            continue
        end = k
        while end + 1 < n - 1 and abs(r[end + 1] - r[k]) <= tol:
            end += 1
        mid = (k + end) // 2
        left, right = r[lo:k], r[end + 1:hi]
        if left.size and right.size and left.max() - r[k] >= cfg.door_rise_m \
                and right.max() - r[k] >= cfg.door_rise_m:
            out.append(mid)
        k = end + 1
    return out


def _straight_edges(pts: np.ndarray, r: np.ndarray, dist_m: np.ndarray, raster: OccupancyRaster,
                    cfg: AutoGraphConfig) -> list[int]:
    """Indices of chain points kept as vertices so every straight piece keeps its clearance margin."""
    cell = raster.cell_size_m
    margin = max(1.5 * cell, cfg.edge_clearance_ratio * float(r.min()))
    ny, nx_ = dist_m.shape

    def clear(i: int, j: int) -> bool:
        a, b = pts[i], pts[j]
        n = max(2, int(math.ceil(np.linalg.norm(b - a) / (0.5 * cell))) + 1)
        t = np.linspace(0.0, 1.0, n)[:, None]
        q = a + t * (b - a)
        ix, iy = raster.frame.cell_index(q)
        ix, iy = np.clip(ix, 0, nx_ - 1), np.clip(iy, 0, ny - 1)
        return bool(dist_m[iy, ix].min() >= margin)

    keep = {0, len(pts) - 1}
    stack = [(0, len(pts) - 1)]
    while stack:
        i, j = stack.pop()
        if j - i < 2 or clear(i, j):
            continue
        a, b = pts[i], pts[j]
        d = b - a
        nrm = float(np.hypot(d[0], d[1]))
        seg = pts[i + 1:j]
        if nrm > 0:
            dev = np.abs(d[0] * (seg[:, 1] - a[1]) - d[1] * (seg[:, 0] - a[0])) / nrm
        else:
            dev = np.hypot(seg[:, 0] - a[0], seg[:, 1] - a[1])
        m = i + 1 + int(np.argmax(dev))
        keep.add(m)
        stack += [(i, m), (m, j)]
    return sorted(keep)


def generate_graph(raster: OccupancyRaster, config: AutoGraphConfig | None = None) -> AutoGraph:
    """Generate a floor-plan graph from an occupancy raster (see the module docstring for the steps)."""
    cfg = config or AutoGraphConfig()
    cell = raster.cell_size_m
    free = ~raster.occupied
    shape = free.shape
    dist_m, feat = ndimage.distance_transform_edt(free, sampling=cell, return_indices=True)
    jump = max(3.0, cfg.min_clearance_m / cell)
    skel = _thin(_ridge(free, dist_m, feat, jump, cfg.min_clearance_m))
    cells = np.flatnonzero(skel)
    g = _trace(_pixel_graph(skel), cells, dist_m)
    dflat = dist_m.ravel()
    _prune(g, dflat, shape, cfg)
    for comp in list(nx.connected_components(g)):
        total = sum(_chain_length_m(c, shape, cell) for _, _, c in g.subgraph(comp).edges(data="cells"))
        if total < cfg.min_component_m:
            g.remove_nodes_from(comp)

    # Vertices at nodes, doors and bends; straight edges along chains.
    points: dict[int, tuple[str, int]] = {}  # cell -> (kind, cell)
    out_edges: list[tuple[int, int]] = []
    for n, data in g.nodes(data=True):
        kind = data["kind"]
        if kind == "junction" and g.degree(n) <= 2:
            kind = "bend" if g.degree(n) == 2 else "end"
        points[data["cell"]] = (kind, data["cell"])
    for u, _v, c in g.edges(data="cells"):
        cells_c = _oriented(c, g, u)
        iy, ix = np.unravel_index(cells_c, shape)
        s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(iy), np.diff(ix)))]) * cell
        r = dflat[cells_c]
        cuts = [0] + _doors(cells_c, r, s, cfg) + [len(cells_c) - 1]
        if cells_c[0] == cells_c[-1] and len(cuts) == 2 and len(cells_c) > 2:
            cuts = [0, len(cells_c) // 2, len(cells_c) - 1]  # a loop: open it at its far side
        for k in cuts[1:-1]:
            points.setdefault(int(cells_c[k]), ("door", int(cells_c[k])))
        pts_all = raster.cell_centers_xy(cells_c)
        for a, b in zip(cuts[:-1], cuts[1:], strict=True):
            if b <= a:
                continue
            sub = _straight_edges(pts_all[a:b + 1], r[a:b + 1], dist_m, raster, cfg)
            idx = [a + i for i in sub]
            for k in idx[1:-1]:
                points.setdefault(int(cells_c[k]), ("bend", int(cells_c[k])))
            for i, j in zip(idx[:-1], idx[1:], strict=True):
                ci, cj = int(cells_c[i]), int(cells_c[j])
                if ci != cj:
                    out_edges.append((ci, cj))

    order = {"junction": "j", "end": "e", "door": "d", "bend": "b"}
    names: dict[int, str] = {}
    vertices: dict[str, tuple[float, float]] = {}
    kinds: dict[str, str] = {}
    clearance: dict[str, float] = {}
    for kind, prefix in order.items():
        cs = np.array(sorted(c for c, (k, _) in points.items() if k == kind), dtype=np.int64)
        if cs.size == 0:
            continue
        xy = raster.cell_centers_xy(cs)
        for i, o in enumerate(np.lexsort((xy[:, 1], xy[:, 0]))):
            name = f"{prefix}{i}"
            names[int(cs[o])] = name
            vertices[name] = (round(float(xy[o, 0]), 4), round(float(xy[o, 1]), 4))
            kinds[name] = kind
            clearance[name] = float(dflat[cs[o]])
    edge_set: set[tuple[str, str]] = set()
    for ci, cj in out_edges:
        na, nb = names[ci], names[cj]
        edge_set.add((na, nb) if na <= nb else (nb, na))
    edge_set = _split_long_edges(edge_set, vertices, kinds, clearance, dist_m, raster, cfg.max_edge_m)
    log.info("auto graph: %d vertices, %d edges (%d skeleton cells at %.3f m)", len(vertices), len(edge_set),
             cells.size, cell)
    return AutoGraph(vertices, tuple(sorted(edge_set)), kinds, clearance)


def _split_long_edges(edges: set[tuple[str, str]], vertices: dict[str, tuple[float, float]], kinds: dict[str, str],
                      clearance: dict[str, float], dist_m: np.ndarray, raster: OccupancyRaster,
                      max_edge_m: float) -> set[tuple[str, str]]:
    """Edges no longer than ``max_edge_m``: a longer one becomes equal pieces joined by ``path`` vertices
    ``p<i>`` on it (named in order of x, then y; added to ``vertices``, ``kinds`` and ``clearance``).

    The route tier steers to one vertex at a time, so a long edge across open ground would make a far subgoal.
    A piece of a straight edge keeps the edge's clearance.
    """
    kept: set[tuple[str, str]] = set()
    pieces: list[tuple[str, str, list[tuple[float, float]]]] = []
    for na, nb in sorted(edges):
        (ax, ay), (bx, by) = vertices[na], vertices[nb]
        n = int(math.ceil(math.hypot(bx - ax, by - ay) / max_edge_m)) if math.isfinite(max_edge_m) else 1
        if n <= 1:
            kept.add((na, nb))
            continue
        pieces.append((na, nb, [(round(ax + (bx - ax) * k / n, 4), round(ay + (by - ay) * k / n, 4))
                                for k in range(1, n)]))
    points = [p for _, _, pts in pieces for p in pts]
    if not points:
        return kept
    xy = np.array(points, dtype=float)
    name_of = {int(o): f"p{i}" for i, o in enumerate(np.lexsort((xy[:, 1], xy[:, 0])))}
    ix, iy = raster.frame.cell_index(xy)
    ny, nx_ = dist_m.shape
    ix, iy = np.clip(ix, 0, nx_ - 1), np.clip(iy, 0, ny - 1)
    k = 0
    for na, nb, pts in pieces:
        chain = [na]
        for p in pts:
            name = name_of[k]
            vertices[name], kinds[name], clearance[name] = p, "path", float(dist_m[iy[k], ix[k]])
            chain.append(name)
            k += 1
        chain.append(nb)
        kept.update((u, v) if u <= v else (v, u) for u, v in zip(chain[:-1], chain[1:], strict=True))
    return kept
