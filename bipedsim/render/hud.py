"""The heads-up line drawn on every video frame: step number, simulated time and the executive's state.

Drawn with Pillow on a dark translucent band along the bottom of the frame, in DejaVu Sans when the system has
it (Pillow's own scalable font otherwise), at a size that reads well at the frame's resolution.
"""

from __future__ import annotations

import functools
import logging
from dataclasses import dataclass

import numpy as np
from PIL import Image, ImageDraw, ImageFont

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


def hud_text(step: int, time_s: float, state: str) -> str:
    """The standard heads-up line, e.g. ``"step 12 | t = 8.4 s | replanning: edge a-b blocked"``."""
    return f"step {step} | t = {time_s:.1f} s | {state}"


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
