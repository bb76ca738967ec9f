"""Title and end cards of a run video: a few lines of text on a dimmed still of the whole building.

The title card names the world and summarises the options; the end card gives the outcome, steps, path
length and replans. Both are drawn with Pillow over an overhead still of the scene (see
:meth:`bipedsim.render.video.VideoRecorder.card`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from PIL import Image, ImageDraw

from bipedsim.execution.report import RunReport, option_value
from bipedsim.render.hud import font


@dataclass(frozen=True)
class CardStyle:
    """Look of a card.

    Attributes:
        heading_fraction: size of the first line's font as a fraction of the frame height.
        body_fraction: size of the other lines' font as a fraction of the frame height.
        dim: how much the still behind the text is darkened, 0..1.
        text_rgb: text colour.
    """

    heading_fraction: float = 0.065
    body_fraction: float = 0.036
    dim: float = 0.55
    text_rgb: tuple[int, int, int] = (255, 255, 255)


def draw_card(frame: np.ndarray, lines: Sequence[str], style: CardStyle | None = None) -> np.ndarray:
    """Darken ``frame`` and write ``lines`` centred on it, the first as a heading.

    Args:
        frame: (h, w, 3) uint8 RGB image; not modified.
        lines: the heading, then body lines (empty strings leave a gap).
        style: look of the card.

    Returns:
        (h, w, 3) uint8 RGB image.
    """
    s = style or CardStyle()
    h, w = frame.shape[:2]
    img = Image.fromarray((frame.astype(np.float32) * (1.0 - s.dim)).astype(np.uint8))
    draw = ImageDraw.Draw(img)
    sizes = [max(12, round(h * (s.heading_fraction if i == 0 else s.body_fraction))) for i in range(len(lines))]
    wrapped: list[str] = []
    wrapped_sizes: list[int] = []
    for line, size in zip(lines, sizes, strict=True):  # wrap what is wider than the frame, at word breaks
        for part in wrap_to_width(draw, line, font(size), 0.92 * w):
            wrapped.append(part)
            wrapped_sizes.append(size)
    lines = wrapped
    fonts = [font(size) for size in wrapped_sizes]
    heights = [round(f.size * 1.45) for f in fonts]  # type: ignore[union-attr]
    y = (h - sum(heights)) / 2
    for line, face, lh in zip(lines, fonts, heights, strict=True):
        if line:
            width = draw.textlength(line, font=face)
            draw.text(((w - width) / 2, y), line, font=face, fill=s.text_rgb)
        y += lh
    return np.asarray(img)


def wrap_to_width(draw: Any, line: str, face: Any, max_width_px: float) -> list[str]:
    """``line`` split at spaces into pieces no wider than ``max_width_px`` in ``face`` (a long word stays whole)."""
    if not line or draw.textlength(line, font=face) <= max_width_px:
        return [line]
    out: list[str] = []
    current = ""
    for word in line.split(" "):
        trial = f"{current} {word}" if current else word
        if current and draw.textlength(trial, font=face) > max_width_px:
            out.append(current)
            current = word
        else:
            current = trial
    out.append(current)
    return out


def title_lines(world_name: str, options: Mapping[str, Any], description: str = "") -> list[str]:
    """The title card of a run of ``world_name`` with ``options`` (a :class:`RunOptions` as a dict)."""
    def opt(path: str, default: Any = None) -> Any:
        return option_value(options, path, default)

    expansions = opt("footsteps.budget_expansions")
    budget = f"{expansions} expansions" if expansions is not None else f"{opt('footsteps.budget_s', 0):g} s"
    lines = [world_name]
    if description:
        lines.append(description)  # wrapped to the frame's width by draw_card
    lines += ["",
              f"seed {opt('seed')} | subgoal {opt('subgoal.method')} | "
              f"heuristic {opt('footsteps.heuristic')} | footstep budget {budget}",
              f"sensor range {opt('sensor.range_m', 0):g} m | "
              f"route linking {opt('route.linking')} | "
              f"step {opt('step_duration_s', 0):g} s"]
    return lines


def end_lines(report: RunReport | Mapping[str, Any]) -> list[str]:
    """The end card of a finished run (its report, or the report as a dict)."""
    r = RunReport.coerce(report)
    outcome = "goal reached" if r.reached_goal else f"failed: {r.failure or 'unknown'}"
    blocked = r.blocked_edge_pairs()
    lines = [outcome,
             f"{r.steps} steps | path {float(r.path_length_m):.2f} m | {r.sim_time_s:g} s simulated",
             f"{r.replans} replan{'s' if r.replans != 1 else ''}"
             + (f" | blocked: {', '.join(f'{u}-{v}' for u, v in blocked)}" if blocked else "")]
    return lines
