"""The heads-up line drawn on every video frame (step, simulated time, distance to goal, state, a recent event)
and the video's small colour legend.

Drawn with Pillow on a dark translucent band along the bottom of the frame, in DejaVu Sans when the system has
it (Pillow's own scalable font otherwise), at a size that reads well at the frame's resolution.
"""

from __future__ import annotations

import functools
import logging
from dataclasses import dataclass

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from bipedsim.render import style

log = logging.getLogger(__name__)

FONT_FILES = ("DejaVuSans.ttf", "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")

Font = ImageFont.FreeTypeFont | ImageFont.ImageFont


@dataclass(frozen=True)
class HudStyle:
    """Look of the heads-up line.

    Attributes:
        font_fraction: font size as a fraction of the frame height (at least ``min_font_px``).
        min_font_px: smallest font size [px].
        band_alpha: opacity of the dark band behind the text, 0..1.
        text_rgb: text colour.
    """

    font_fraction: float = 0.032
    min_font_px: int = 12
    band_alpha: float = 0.6
    text_rgb: tuple[int, int, int] = (255, 255, 255)


def hud_text(step: int, time_s: float, state: str, goal_m: float | None = None, event: str = "") -> str:
    """The standard heads-up line, e.g. ``"step 12 | t = 8.4 s | 17.3 m to goal | walking | step 11: replanning"``.

    Args:
        step: steps taken.
        time_s: simulated time [s].
        state: the cycle's state text.
        goal_m: distance left to the goal along the route [m] (None: not shown).
        event: a recent state change held on screen (e.g. ``"step 11: replanning: edge a-b blocked"``).
    """
    parts = [f"step {step}", f"t = {time_s:.1f} s"]
    if goal_m is not None:
        parts.append(f"{goal_m:.1f} m to goal")
    parts.append(state)
    if event and not event.endswith(f": {state}"):
        parts.append(event)
    return " | ".join(parts)


#: The video's legend: (label, RGB in 0..1), drawn small in the top-left corner of every walking frame.
LEGEND = (("left foot", style.LEFT), ("right foot", style.RIGHT), ("stepped (dark)", style.LEFT_EXECUTED),
          ("route", style.ROUTE), ("blocked", style.BLOCKED), ("subgoal", style.SUBGOAL),
          ("sensor rays", style.RAY))


def draw_legend(frame: np.ndarray, entries: tuple[tuple[str, tuple[float, float, float]], ...] = LEGEND,
                font_fraction: float = 0.022, min_font_px: int = 10) -> np.ndarray:
    """A small legend (colour swatch and label per entry) on a dark box in the top-left corner of ``frame``.

    Args:
        frame: (h, w, 3) uint8 RGB image; not modified.
        entries: (label, RGB in 0..1) pairs.
        font_fraction: font size as a fraction of the frame height.
        min_font_px: smallest font size [px].

    Returns:
        (h, w, 3) uint8 RGB image.
    """
    h, w = frame.shape[:2]
    size = max(min_font_px, round(h * font_fraction))
    face = font(size)
    pad = max(2, size // 3)
    row = size + pad
    img = Image.fromarray(frame.copy())
    draw = ImageDraw.Draw(img)
    width = int(max(draw.textlength(label, font=face) for label, _ in entries)) + size + 3 * pad
    height = len(entries) * row + pad
    box = np.asarray(img)[:height, :width].astype(np.float32) * 0.45
    img.paste(Image.fromarray(box.astype(np.uint8)), (0, 0))
    draw = ImageDraw.Draw(img)
    for i, (label, rgb) in enumerate(entries):
        y = pad + i * row
        colour = tuple(int(round(255 * c)) for c in rgb)
        draw.rectangle((pad, y + 2, pad + size - 2, y + size - 2), fill=colour, outline=(190, 190, 190))
        draw.text((2 * pad + size, y), label, font=face, fill=(255, 255, 255))
    return np.asarray(img)


@functools.lru_cache(maxsize=16)
def font(size_px: int) -> Font:
    """DejaVu Sans (or Pillow's scalable default) at ``size_px`` pixels (cached)."""
    for name in FONT_FILES:
        try:
            return ImageFont.truetype(name, size_px)
        except OSError:
            continue
    log.debug("DejaVuSans not found; using Pillow's default font")
    return ImageFont.load_default(size=size_px)


def draw_hud(frame: np.ndarray, text: str, style: HudStyle | None = None) -> np.ndarray:
    """Draw ``text`` on a dark band along the bottom of ``frame``.

    Args:
        frame: (h, w, 3) uint8 RGB image; not modified.
        text: one line (empty: the frame is returned unchanged).
        style: look of the band and text.

    Returns:
        (h, w, 3) uint8 RGB image with the line drawn.
    """
    if not text:
        return frame
    s = style or HudStyle()
    h, w = frame.shape[:2]
    size = max(s.min_font_px, round(h * s.font_fraction))
    face = font(size)
    pad = max(2, size // 3)
    band_h = min(h, size + 2 * pad)
    out = frame.copy()
    band = out[h - band_h:].astype(np.float32)
    out[h - band_h:] = (band * (1.0 - s.band_alpha)).astype(np.uint8)
    img = Image.fromarray(out)
    ImageDraw.Draw(img).text((pad * 2, h - band_h + pad), text, font=face, fill=s.text_rgb)
    return np.asarray(img)
