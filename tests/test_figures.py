"""Every figure, rendered for a small world: its size, and that its elements are there (read from the artists)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from matplotlib.collections import LineCollection
from matplotlib.colors import to_rgb
from PIL import Image

import bipedsim
from bipedsim.cli import main
from bipedsim.execution.report import RunReport
from bipedsim.planning.route import AutoGraphConfig, RouteGraph, graph_from_world
from bipedsim.render import style
from bipedsim.render.figures import heightmap_figure, plt, save_png
from bipedsim.render.graph_figure import GraphPanel, graph_figure
from bipedsim.render.plan_figure import plan_figure
from bipedsim.render.topdown import topdown_figure
from bipedsim.sensing.heightmap import SURFACE, HeightMap
from bipedsim.world import World


def legend_texts(fig: Any) -> list[str]:
    assert len(fig.legends) == 1, "one figure legend"
    return [t.get_text() for t in fig.legends[0].get_texts()]


def outside_every_axes(fig: Any) -> bool:
    """Whether the figure legend overlaps none of the map axes."""
    fig.canvas.draw()
    box = fig.legends[0].get_window_extent()
    return not any(box.overlaps(ax.get_window_extent()) for ax in fig.axes)


def colorbar_top_m(fig: Any) -> float:
    bars = [ax for ax in fig.axes if ax.get_ylabel() == "terrain height [m]"]
    assert len(bars) == 1, "a height colour bar"
    return float(bars[0].get_ylim()[1])


def lines_of(fig: Any, colour: Any) -> list[Any]:
    return [ln for ax in fig.axes for ln in ax.get_lines() if np.allclose(to_rgb(ln.get_color()), colour)]


def png_size(fig: Any, path: Path) -> tuple[int, int]:
    save_png(fig, path)
    with Image.open(path) as im:
        return im.size


@pytest.fixture(scope="module")
def trap_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("run")
    assert main(["run", "trap", "--out", str(out), "--max-steps", "6", "--budget-expansions", "3000"]) == 1
    return out


def test_topdown_shows_obstacles_blocks_colorbar_and_an_outside_legend(trap_run: Path, tmp_path: Path) -> None:
    world = bipedsim.load_world("trap")
    report = RunReport.load(trap_run)
    u, v = report.route_graph().edges[0]
    report.blocked_edges = [[u, v]]
    report.edge_history = [{"edge": [u, v], "blocked_at_s": 3.0, "reason": "no progress", "expires_at_s": None,
                            "retried_at_s": None, "cleared_at_s": None, "stretch_xy": [[5.0, 5.0], [6.0, 5.0]]}]
    fig = topdown_figure(report, world, HeightMap.load_npz(trap_run / "sensed.npz"), 0.2, 0.1)
    texts = legend_texts(fig)
    for label in ("wall", "obstacle", "route graph", "first route", "blocked edge", "floor found blocked",
                  "left foot, stepped", "right foot, stepped", "start", "goal", "unknown"):
        assert label in texts
    assert outside_every_axes(fig)
    assert colorbar_top_m(fig) <= style.TERRAIN_CEILING_M
    assert len(lines_of(fig, style.BLOCKED)) == 2  # the edge and the stretch
    assert any(ln.get_linewidth() >= 6 for ln in lines_of(fig, style.BLOCKED))
    outlines = [c for c in fig.axes[0].collections if isinstance(c, LineCollection)
                and np.allclose(c.get_edgecolor()[0][:3], (0, 0, 0))]
    assert sum(len(c.get_segments()) for c in outlines) >= len(world.obstacles)  # obstacle outlines, one collection
    map_ax = fig.axes[0]
    feet = [p for p in map_ax.patches if np.allclose(p.get_facecolor()[:3], style.LEFT_EXECUTED)]
    assert len(feet) == sum(1 for f in report.foothold_records() if f.side == "left")
    w, h = png_size(fig, tmp_path / "topdown.png")
    assert 500 <= w <= 1600 and 350 <= h <= 1300


def test_topdown_draws_ramps_pits_and_uneven_ground_with_legend_entries(trap_run: Path) -> None:
    from bipedsim.render.terrain_features import HEIGHTFIELD_LABEL, PIT_LABEL, RAMP_LABEL, ramp_arrow_xy

    world = bipedsim.load_world("rough_terrain")  # two ramps (up and down), a trench, a rubble field
    fig = topdown_figure(RunReport.load(trap_run), world, None, 0.2, 0.1)
    patches = fig.axes[0].patches
    by_gid = {gid: [p for p in patches if p.get_gid() == gid] for gid in ("pit", "ramp", "ramp-arrow", "heightfield")}
    assert [len(by_gid[g]) for g in ("pit", "ramp", "ramp-arrow", "heightfield")] == [1, 2, 2, 1]
    pit = world.pits[0]
    assert np.allclose(by_gid["pit"][0].get_xy()[:4].mean(axis=0), pit.center_xy)  # a closed rectangle
    assert sum(by_gid["pit"][0].get_facecolor()[:3]) < 1.0, "pits are dark"
    assert by_gid["heightfield"][0].get_hatch()
    # each arrow points from the ramp's low end towards its high end
    for ramp in world.ramps:
        tail, head = ramp_arrow_xy(ramp)
        low = ramp.start_xy if ramp.rise_m >= 0 else ramp.end_xy
        assert math.dist(tail, low) < math.dist(head, low)
    texts = legend_texts(fig)
    for label in (PIT_LABEL, RAMP_LABEL, HEIGHTFIELD_LABEL):
        assert label in texts
    plt.close(fig)
    trap = topdown_figure(RunReport.load(trap_run), bipedsim.load_world("trap"), None, 0.2, 0.1)
    assert not [p for p in trap.axes[0].patches if p.get_gid() in by_gid]
    assert not {PIT_LABEL, RAMP_LABEL, HEIGHTFIELD_LABEL} & set(legend_texts(trap))


def test_video_legend_names_the_terrain_features_of_the_world() -> None:
    from bipedsim.render.hud import LEGEND
    from bipedsim.render.terrain_features import video_legend

    labels = [label for label, _ in video_legend(bipedsim.load_world("rough_terrain"))]
    assert labels[:len(LEGEND)] == [label for label, _ in LEGEND]
    assert labels[len(LEGEND):] == ["pit", "ramp", "uneven ground"]
    assert video_legend(bipedsim.load_world("trap")) == LEGEND


def test_plan_colours_are_scaled_to_the_terrain(terrain_world: World, terrain_truth: HeightMap,
                                                tmp_path: Path) -> None:
    result = bipedsim.plan(terrain_world, max_expansions=3000, heightmap=terrain_truth)
    fig = plan_figure(terrain_truth, result.plan, 0.2, 0.1, "terrain", result.goal_xy)
    top = colorbar_top_m(fig)
    assert 0.3 <= top <= 0.35, "the 0.32 m stairs top the scale, not the 2 m walls"
    texts = legend_texts(fig)
    assert {"left foot, planned", "right foot, planned", "start stance", "goal"} <= set(texts)
    assert any("taller than" in t for t in texts)
    assert outside_every_axes(fig)
    feet = [p for p in fig.axes[0].patches if p.get_hatch() is None]
    assert len(feet) == len(result.plan.footholds)
    image = fig.axes[0].get_images()[0].get_array()
    wall_cells = terrain_truth.heights_m > 1.0
    assert np.allclose(np.asarray(image)[wall_cells][:, :3], style.TALL)
    w, h = png_size(fig, tmp_path / "plan.png")
    assert 500 <= w <= 1700 and 250 <= h <= 1300


def test_graph_labels_are_readable_and_vertex_kinds_are_in_the_legend(tmp_path: Path) -> None:
    world = bipedsim.load_world("office")
    auto = graph_from_world(world, AutoGraphConfig(cell_size_m=0.1))
    panels = [GraphPanel("explicit", RouteGraph.from_spec(world.graph)),
              GraphPanel("generated", RouteGraph.from_spec(auto.to_spec(), generated=True), kinds=auto.kinds)]
    fig = graph_figure(world, panels)
    texts = legend_texts(fig)
    for kind in set(auto.kinds.values()):
        assert any(t.startswith(kind) or t.startswith({"end": "dead end"}.get(kind, kind)) for t in texts), kind
    labels = [t for t in fig.axes[0].texts]
    assert labels and min(t.get_fontsize() for t in labels) >= 8
    fig.canvas.draw()
    for ax in fig.axes:
        assert ax.yaxis.label.get_window_extent().x0 >= 0, "the y label is not clipped"
    assert outside_every_axes(fig)
    w, h = png_size(fig, tmp_path / "graph.png")
    assert 700 <= w <= 1900 and 700 <= h <= 2700


def test_sensed_map_is_cropped_to_the_scan_with_walls(tmp_path: Path) -> None:
    world = bipedsim.load_world("office")
    hm = HeightMap.empty(world.size_xy, 0.05)
    hm.state[80:120, 100:160] = SURFACE  # y 4..6 m, x 5..8 m
    fig = heightmap_figure(hm, "office", robot_pose=(6.0, 4.0, 1.57), world=world)
    ax = fig.axes[0]
    assert ax.get_xlim() == pytest.approx((4.5, 8.5)) and ax.get_ylim() == pytest.approx((3.5, 6.5))
    assert len(lines_of(fig, style.WALL)) == len(world.walls)
    assert {"walls", "unknown", "robot"} <= set(legend_texts(fig))
    assert outside_every_axes(fig)
    w, h = png_size(fig, tmp_path / "sensed.png")
    assert 450 <= w <= 1800 and 300 <= h <= 1300
    plt.close("all")
