"""Offscreen video: renderer choice, cameras, overlays, heads-up line, recording and reading back."""

from __future__ import annotations

import math
from collections.abc import Iterator
from pathlib import Path

import imageio
import numpy as np
import pybullet as p
import pytest

import bipedsim  # noqa: F401  (imports pybullet quietly)
from bipedsim.errors import OptionsError, RendererError
from bipedsim.pbclient import connect
from bipedsim.render import renderer as renderer_mod
from bipedsim.render import video as video_mod
from bipedsim.render.camera import CameraRig, FollowCamera, FollowCameraConfig, overhead_view
from bipedsim.render.hud import draw_hud, hud_text
from bipedsim.render.overlays import PARK_XYZ, Overlays, OverlayState
from bipedsim.render.renderer import Renderer, egl_available, render, resolve_renderer
from bipedsim.render.video import VideoConfig, VideoRecorder, client_bounds_xy
from bipedsim.world import load_world
from bipedsim.world.scene import BuildingScene

W, H = 320, 240
MAGENTA = (1.0, 0.0, 1.0, 1.0)


class Stage:
    """The terrain world plus a magenta stand-in for the robot, in its own client."""

    def __init__(self) -> None:
        self.world = load_world("terrain")
        self.scene = BuildingScene.create(self.world)
        self.client = self.scene.client
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=(0.3, 0.3, 0.6), rgbaColor=MAGENTA,
                                  physicsClientId=self.client)
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=(0.3, 0.3, 0.6), physicsClientId=self.client)
        self.body = p.createMultiBody(0, col, vis, basePosition=(1.0, 2.0, 0.6), physicsClientId=self.client)

    def place(self, x: float, y: float) -> None:
        p.resetBasePositionAndOrientation(self.body, (x, y, 0.6), (0, 0, 0, 1), physicsClientId=self.client)

    def state(self, i: int, x: float, y: float = 2.0) -> OverlayState:
        feet = tuple((x + 0.25 * k, y + (0.1 if k % 2 else -0.1), 0.0, 0.0, "left" if k % 2 else "right")
                     for k in range(1, 6))
        done = tuple((1.0 + 0.25 * k, 2.0, 0.0, 0.0, "right") for k in range(i))
        return OverlayState(plan_footholds=feet, plan_partial=i % 2 == 1, executed_footholds=done,
                            graph_vertices=dict(self.world.graph.vertices), graph_edges=self.world.graph.edges,
                            route=tuple(self.world.graph.vertices), subgoal_xy=(x + 2.0, y), robot_xy=(x, y),
                            hud_text=hud_text(i, 0.5 * i, "walking"))


@pytest.fixture(scope="module")
def stage() -> Iterator[Stage]:
    s = Stage()
    yield s
    s.scene.close()


def magenta_mask(img: np.ndarray) -> np.ndarray:
    r, g, b = (img[..., k].astype(int) for k in range(3))
    return (r > 150) & (b > 150) & (g < 110)


def record(stage: Stage, path: Path, n: int, camera: str = "overhead") -> list[np.ndarray]:
    cfg = VideoConfig(width=W, height=H, camera=camera, renderer="tiny", fps=10)
    written = []
    with VideoRecorder(stage.client, cfg, path) as rec:
        rec.check()
        for i in range(n):
            x = 2.0 + 1.5 * i
            stage.place(x, 2.0)
            written.append(rec.frame(stage.state(i, x)))
        assert rec.frames_written == n
    return written


def test_recording_reads_back_with_moving_robot(stage: Stage, tmp_path: Path) -> None:
    path = tmp_path / "run.mp4"
    n = 6
    record(stage, path, n)
    frames = [np.asarray(f) for f in imageio.mimread(path)]
    assert len(frames) == n
    assert all(f.shape == (H, W, 3) for f in frames)
    assert all(float(f.std()) > 10.0 for f in frames)  # not blank
    xs = []
    for f in frames:
        mask = magenta_mask(f)
        assert mask.sum() > 5, "the stand-in robot is visible"
        xs.append(float(np.nonzero(mask)[1].mean()))
    assert np.all(np.diff(xs) > 5.0), f"the robot's pixels move right: {xs}"


def test_interrupted_recording_is_playable(stage: Stage, tmp_path: Path) -> None:
    path = tmp_path / "cut.mp4"
    cfg = VideoConfig(width=W, height=H, camera="follow", renderer="tiny", fps=10)
    with pytest.raises(KeyboardInterrupt), VideoRecorder(stage.client, cfg, path) as rec:
        rec.check()
        for i in range(3):
            rec.frame(stage.state(i, 2.0 + 0.2 * i))
        raise KeyboardInterrupt
    assert len(imageio.mimread(path)) == 3


def test_close_without_frames_still_leaves_a_video(stage: Stage, tmp_path: Path) -> None:
    path = tmp_path / "empty.mp4"
    rec = VideoRecorder(stage.client, VideoConfig(width=W, height=H, renderer="tiny"), path)
    rec.check()
    rec.close()
    rec.close()  # idempotent
    assert len(imageio.mimread(path)) == 1
    with pytest.raises(RendererError):
        rec.frame(OverlayState())


def test_render_scale_keeps_frame_size(stage: Stage, tmp_path: Path) -> None:
    stage.place(3.0, 2.0)
    cfg = VideoConfig(width=W, height=H, camera="overhead", renderer="tiny", render_scale=0.5)
    with VideoRecorder(stage.client, cfg, tmp_path / "half.mp4") as rec:
        img = rec.frame(stage.state(0, 3.0))
    assert img.shape == (H, W, 3) and magenta_mask(img).sum() > 5


def test_both_mode_has_an_inset(stage: Stage, tmp_path: Path) -> None:
    stage.place(3.0, 2.0)
    cfg = VideoConfig(width=W, height=H, camera="both", renderer="tiny")
    with VideoRecorder(stage.client, cfg, tmp_path / "both.mp4") as rec:
        img = rec.frame(stage.state(0, 3.0))
    iw, ih = rec.rig.inset_size_px
    assert iw % 16 == 0 and ih % 16 == 0
    x0 = W - iw - 16
    # The white border around the inset.
    assert np.all(img[16 - 1, x0:x0 + iw] == 255)


def test_overlays_are_pooled_and_invisible_to_rays(stage: Stage) -> None:
    c = stage.client
    overlays = Overlays(c)
    state = stage.state(4, 5.0)
    overlays.apply(state)
    n_bodies = p.getNumBodies(physicsClientId=c)
    ids = set(overlays.body_ids())
    assert len(overlays.plan.bodies) == 5 and len(overlays.executed.bodies) == 4
    # Fewer footholds: no body removed or added, the extra ones parked.
    overlays.apply(stage.state(1, 5.0))
    overlays.apply(state)
    assert p.getNumBodies(physicsClientId=c) == n_bodies
    parked = p.getBasePositionAndOrientation(overlays.executed.bodies[3].body, physicsClientId=c)[0]
    overlays.apply(stage.state(1, 5.0))
    parked = p.getBasePositionAndOrientation(overlays.executed.bodies[3].body, physicsClientId=c)[0]
    assert parked[2] == pytest.approx(PARK_XYZ[2])
    # A ray straight down through a planned foothold hits the floor, not the overlay.
    x, y, z, _, _ = state.plan_footholds[0]
    overlays.apply(state)
    hit = p.rayTest((x, y, 1.0), (x, y, -1.0), physicsClientId=c)[0]
    assert hit[0] not in ids and hit[0] >= 0
    overlays.apply(OverlayState())  # park everything before other tests render


def test_overlay_state_validates() -> None:
    with pytest.raises(OptionsError):
        OverlayState(plan_footholds=((0.0, 0.0, 0.0, 0.0, "middle"),))
    with pytest.raises(OptionsError):
        OverlayState(graph_vertices={"a": (0.0, 0.0)}, graph_edges=(("a", "b"),))
    with pytest.raises(OptionsError):
        OverlayState(route=("nowhere",))
    s = OverlayState(graph_vertices={"a": (0.0, 0.0), "b": (1.0, 0.0), "c": (1.0, 1.0)}, route=("a", "b", "c"))
    assert s.route_edges() == [("a", "b"), ("b", "c")]


def test_video_config_validates() -> None:
    VideoConfig()
    for bad in ({"width": 1000}, {"height": 700}, {"fps": 0}, {"camera": "drone"}, {"renderer": "vulkan"},
                {"frames_per_step": 0}, {"quality": 11}, {"render_scale": 0.0}):
        with pytest.raises(OptionsError):
            VideoConfig(**bad)  # type: ignore[arg-type]


def test_renderer_fallback_and_explicit_failure(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(renderer_mod, "egl_available", lambda: (False, "no EGL in this test"))
    assert resolve_renderer("auto") == "tiny"
    assert resolve_renderer("tiny") == "tiny"
    with pytest.raises(RendererError, match="no EGL"):
        resolve_renderer("egl")
    with pytest.raises(RendererError):
        resolve_renderer("vulkan")
    c = connect()
    try:
        assert Renderer.open(c, "auto").name == "tiny"
        with pytest.raises(RendererError):
            Renderer.open(c, "egl")
    finally:
        p.disconnect(c)


def test_recorder_check_fails_before_work(stage: Stage, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(renderer_mod, "egl_available", lambda: (False, "no EGL in this test"))
    rec = VideoRecorder(stage.client, VideoConfig(width=W, height=H, renderer="egl"), tmp_path / "x.mp4")
    with pytest.raises(RendererError):
        rec.check()
    assert not (tmp_path / "x.mp4").exists()
    bad = VideoRecorder(stage.client, VideoConfig(width=W, height=H, renderer="tiny", codec="nosuchcodec"),
                        tmp_path / "y.mp4")
    with pytest.raises(RendererError, match="nosuchcodec"):
        bad.check()

    def no_ffmpeg() -> str:
        raise RuntimeError("no ffmpeg")

    import imageio_ffmpeg

    monkeypatch.setattr(imageio_ffmpeg, "get_ffmpeg_exe", no_ffmpeg)
    with pytest.raises(RendererError, match="ffmpeg"):
        video_mod.check_encoder("libx264")


def test_egl_renders_when_available() -> None:
    ok, reason = egl_available()
    if not ok:
        pytest.skip(reason)
    c = connect()
    try:
        r = Renderer.open(c, "egl")
        assert r.name == "egl"
        scene = BuildingScene.create(load_world("terrain"), client=c)
        img = r.render(overhead_view(client_bounds_xy(c), W / H), W, H)
        assert img.shape == (H, W, 3) and img.dtype == np.uint8 and img.std() > 10
        # Opening again on the same client finds the plugin; a late explicit EGL on a filled client fails.
        assert Renderer.open(c, "auto").name == "egl"
        scene.close()
    finally:
        p.disconnect(c)
    c = connect()
    try:
        BuildingScene.create(load_world("terrain"), client=c)
        with pytest.raises(RendererError, match="before"):
            Renderer.open(c, "egl")
        assert Renderer.open(c, "auto").name == "tiny"
    finally:
        p.disconnect(c)


def test_render_shape_and_overhead_framing(stage: Stage) -> None:
    bounds = client_bounds_xy(stage.client)
    (x0, y0), (x1, y1) = bounds
    assert x1 - x0 >= 17.0 - 1e-6 and y1 - y0 >= 4.0 - 1e-6
    view = overhead_view(bounds, W / H)
    assert view.eye_xyz[2] > 0 and view.target_xyz[2] == 0.0
    img = render(stage.client, view, W, H)
    assert img.shape == (H, W, 3) and img.dtype == np.uint8


def test_follow_camera_smooths_and_snaps() -> None:
    cam = FollowCamera(FollowCameraConfig(smoothing_time_s=0.5))
    first = cam.update((0.0, 0.0), 0.0, 1 / 30)
    assert first.eye_xyz[0] < 0 < first.target_xyz[0]  # behind, looking ahead
    assert first.eye_xyz[2] > first.target_xyz[2]  # above
    moved = cam.update((1.0, 0.0), 0.0, 1 / 30)
    step = moved.eye_xyz[0] - first.eye_xyz[0]
    assert 0.0 < step < 0.2  # trails, does not jump
    for _ in range(300):
        last = cam.update((1.0, 0.0), math.pi / 2, 1 / 30)
    assert last.eye_xyz[1] == pytest.approx(-3.2, abs=1e-3)  # turned to face +y
    # A wall behind the robot (the eye's ray is blocked below 4 m) raises the camera, smoothly, without diving in.
    c = FollowCameraConfig()
    walled = FollowCamera(c, clearance=lambda a, b: 1.0 if b[2] >= 4.0 else 0.25)
    view = walled.update((0.0, 0.0), 0.0, 1 / 30)
    assert view.eye_xyz[2] >= 4.0 and view.eye_xyz[0] <= -c.min_distance_m  # snaps on the first frame
    cam = FollowCamera(c, clearance=lambda a, b: 1.0)
    cam.update((0.0, 0.0), 0.0, 1 / 30)
    cam.clearance = walled.clearance
    eyes = [cam.update((0.0, 0.0), 0.0, 1 / 30).eye_xyz for _ in range(90)]
    steps = [math.dist(a, b) for a, b in zip(eyes, eyes[1:], strict=False)]
    assert max(steps) < 0.15  # no jump between frames
    assert eyes[-1][2] >= 3.9 and eyes[-1][0] <= -c.min_distance_m + 1e-6


def test_camera_rig_modes() -> None:
    bounds = ((0.0, 0.0), (40.0, 24.0))
    assert len(CameraRig("follow", 1280, 720, bounds).viewports((1, 1), 0, 0.03)) == 1
    assert len(CameraRig("overhead", 1280, 720, bounds).viewports((1, 1), 0, 0.03)) == 1
    both = CameraRig("both", 1280, 720, bounds).viewports((1, 1), 0, 0.03)
    assert len(both) == 2
    inset = both[1]
    assert inset.width_px % 16 == 0 and inset.height_px % 16 == 0
    assert inset.x_px + inset.width_px <= 1280 and inset.y_px + inset.height_px <= 720
    with pytest.raises(OptionsError):
        CameraRig("drone", 1280, 720, bounds)


def test_hud_draws_a_band() -> None:
    frame = np.full((H, W, 3), 200, np.uint8)
    out = draw_hud(frame, hud_text(3, 1.25, "replanning: edge a-b blocked"))
    assert out.shape == frame.shape and out.dtype == np.uint8
    assert np.all(frame == 200)  # input untouched
    band = out[-20:]
    assert band.mean() < 150  # darkened
    assert (band > 230).any()  # white text
    assert np.array_equal(out[:H // 2], frame[:H // 2])
    assert draw_hud(frame, "") is frame
    assert hud_text(3, 1.25, "walking") == "step 3 | t = 1.2 s | walking"


def test_status_line_holds_state_changes_and_shows_the_distance_to_goal() -> None:
    from types import SimpleNamespace

    from bipedsim.render.status import StatusLine, along_route_m

    assert along_route_m([[0, 0], [4, 0], [4, 3]], (1.0, 0.5)) == pytest.approx(0.5 + 3 + 3)
    status = StatusLine(hold_s=2.0)
    fps, per_cycle = 10, 4
    texts = []
    for step, state in enumerate(["walking", "replanning: edge a-b blocked"] + ["walking"] * 6, start=1):
        record = SimpleNamespace(step=step, sim_time_s=float(step), state=state)
        status.cycle(record, fps)
        texts += [status.frame_text(record, 12.34) for _ in range(per_cycle)]
    held = [t for t in texts if "replanning: edge a-b blocked" in t]
    assert "step 3 | t = 3.0 s | 12.3 m to goal | walking | step 2: replanning: edge a-b blocked" in texts
    assert len(held) >= 2 * fps  # at least 2 s of video, though the state lasted one cycle (4 frames)
    assert all("12.3 m to goal" in t for t in texts)
    assert texts[0] == "step 1 | t = 1.0 s | 12.3 m to goal | walking"


def test_title_card_wraps_long_descriptions_and_frames_carry_a_legend() -> None:
    from PIL import Image, ImageDraw

    from bipedsim.render.cards import wrap_to_width
    from bipedsim.render.hud import LEGEND, draw_legend, font

    draw = ImageDraw.Draw(Image.new("RGB", (10, 10)))
    face = font(20)
    text = "Two east-west halls; the short one is blocked wall to wall by crates too tall to step over."
    parts = wrap_to_width(draw, text, face, 300)
    assert len(parts) > 1 and " ".join(parts) == text
    assert all(draw.textlength(p, font=face) <= 300 for p in parts)
    frame = np.full((360, 640, 3), 200, np.uint8)
    out = draw_legend(frame)
    corner = out[:len(LEGEND) * 12, :80]
    assert corner.mean() < 150 and np.array_equal(out[200:], frame[200:])
    left = tuple(round(255 * c) for c in LEGEND[0][1])
    assert (np.abs(out[:40, :40].astype(int) - left).sum(axis=2) < 3).any()  # the left-foot swatch


def test_sensor_rays_are_rods_from_the_sensor_to_the_hits(stage: Stage) -> None:
    c = stage.client
    overlays = Overlays(c)
    origin = (2.0, 2.0, 1.2)
    hits = ((4.0, 2.0, 0.0), (2.0, 3.5, 0.0), (3.0, 3.0, 0.05))
    overlays.apply(OverlayState(rays=tuple((origin, h) for h in hits)))
    bodies = overlays.rays.body_ids()
    assert len(bodies) == 3
    for body in bodies:
        (mx, my, mz), quat = p.getBasePositionAndOrientation(body, physicsClientId=c)
        axis = np.array(p.getMatrixFromQuaternion(quat)).reshape(3, 3)[:, 2]  # the rod's +z in the world
        # the rod starts at the sensor: its midpoint minus half its length along its axis is the origin
        half = math.dist(origin, (mx, my, mz))
        assert np.allclose(np.array((mx, my, mz)) - half * axis, origin, atol=1e-6)
        assert any(np.allclose(axis, (np.array(h) - origin) / math.dist(h, origin), atol=1e-6) for h in hits)
    hit = p.rayTest((3.0, 2.0, 1.0), (3.0, 2.0, -1.0), physicsClientId=c)[0]
    assert hit[0] not in bodies  # rays are visual only
    overlays.apply(OverlayState())
    assert all(p.getBasePositionAndOrientation(b, physicsClientId=c)[0][2] == pytest.approx(PARK_XYZ[2])
               for b in bodies)


def test_a_live_frame_shows_rays_of_the_last_scan() -> None:
    from bipedsim.execution.executive import Executive
    from bipedsim.execution.options import RunOptions
    from bipedsim.render.run_video import RAYS_SHOWN, executive_state

    ex = Executive(load_world("trap"), RunOptions(max_steps=2))
    try:
        ex.run()
        record = ex.report.cycles[-1]
        state = executive_state(ex, record, "")
        scan = ex.stages.perception.last_scan
        assert scan is not None and len(state.rays) == RAYS_SHOWN
        assert all(np.allclose(a, scan.origin_xyz) for a, _ in state.rays)
        assert {b for _, b in state.rays} <= {tuple(q) for q in scan.points_xyz.tolist()}
        assert executive_state(ex, None, "").rays == ()  # cards show no rays
    finally:
        ex.close()
