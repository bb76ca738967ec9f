"""Argument helpers shared by subcommands."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from bipedsim.errors import OptionsError


def parse_pose(text: str) -> tuple[float, float, float]:
    """``"X,Y,YAW"`` (yaw in radians; ``X,Y`` alone means yaw 0) -> (x, y, yaw)."""
    try:
        parts = [float(v) for v in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected X,Y,YAW numbers, got {text!r}") from None
    if len(parts) == 2:
        parts.append(0.0)
    if len(parts) != 3 or not all(math.isfinite(v) for v in parts):
        raise argparse.ArgumentTypeError(f"expected X,Y,YAW, got {text!r}")
    return parts[0], parts[1], parts[2]


def positive_float(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not (v > 0 and math.isfinite(v)):
        raise argparse.ArgumentTypeError(f"must be a positive number, got {text!r}")
    return v


def nonneg_float(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not (v >= 0 and math.isfinite(v)):
        raise argparse.ArgumentTypeError(f"must be a non-negative number, got {text!r}")
    return v


def out_dir(path: str | None, default: str) -> Path:
    """Create and return the output folder: ``path``, or ``runs/<default>`` (a world or sweep name in ``default``
    never leads out of ``runs/``: see :func:`run_folder_name`)."""
    d = Path(path) if path else Path("runs") / run_folder_name(default.removeprefix("runs/"))
    try:
        d.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OptionsError(f"--out {d}: cannot create folder ({exc.strerror})") from None
    return d


def refuse_overwriting_inputs(out: str | Path, inputs: list[Path], option: str = "--out") -> None:
    """Raise :class:`OptionsError` when the output ``out`` is one of the ``inputs`` (the same file, however named)
    or an existing folder."""
    target = Path(out)
    if target.is_dir():
        raise OptionsError(f"{option} {target}: is a folder, expected a file name")
    for src in inputs:
        try:
            same = target.exists() and src.exists() and target.samefile(src)
        except OSError:
            same = False
        if same or target.resolve() == src.resolve():
            raise OptionsError(f"{option} {target}: is an input of this command ({src}); choose another file")


def run_folder_name(name: str) -> str:
    """A name safe as one folder under ``runs/``: path separators, ``..`` and odd characters replaced by ``_``."""
    cleaned = "".join(c if c.isalnum() or c in "-_.+=" else "_" for c in name).strip(".")
    return cleaned[:120] or "run"


def positive_int(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None
    if v < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {text!r}")
    return v


def parse_frame_size(text: str) -> tuple[int, int]:
    """``"WIDTHxHEIGHT"`` -> (width, height) in pixels (multiples of 16 are checked by the video config)."""
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise OptionsError(f"--size {text!r}: expected WIDTHxHEIGHT, e.g. 1280x720") from None
    return w, h


def add_video_arguments(p: argparse.ArgumentParser) -> None:
    """Camera, renderer, frame size, render scale and frame rate of a video (defaults as in ``VideoConfig``)."""
    p.add_argument("--camera", choices=("follow", "overhead", "both"), default="follow", help="video camera")
    p.add_argument("--renderer", choices=("auto", "egl", "tiny"), default="auto", help="offscreen renderer")
    p.add_argument("--size", default="1280x720", metavar="WxH", help="video frame size (multiples of 16)")
    p.add_argument("--render-scale", type=float, default=0.5, metavar="F",
                   help="render at this fraction of the frame size and scale up (1 = sharp, slower)")
    p.add_argument("--fps", type=positive_int, default=30, help="video frames per second")
