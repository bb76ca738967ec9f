"""A footstep set written as robot YAML: the ``footsteps:`` block, or a robot description with its set replaced.

The description's own text is kept (its comments included): only the top-level ``footsteps:`` block is cut
out and the new one put in its place, and the ``urdf:`` line is rewritten when the copy lives in another
folder. The result is read back with :func:`bipedsim.robot.spec.parse_robot` before it is returned, so what
is written is always a valid description whose footsteps are the ones given.
"""

from __future__ import annotations

import json
import os
import re
from collections.abc import Sequence
from pathlib import Path

from bipedsim.errors import RobotSpecError
from bipedsim.robot.spec import RobotSpec, parse_robot
from bipedsim.robot.spec_types import Footstep
from bipedsim.specio import SpecReader

_TOP_KEY = re.compile(r"^[A-Za-z_][\w-]*\s*:")
_URDF_LINE = re.compile(r"^urdf\s*:.*$")


def _num(value: float, digits: int) -> str:
    """A short decimal for ``value`` rounded to ``digits`` (``0.2``, ``-0.3927``, ``0``)."""
    v = round(float(value), digits)
    return f"{v + 0.0:.{digits}f}".rstrip("0").rstrip(".") if v else "0.0"


def footsteps_block(footsteps: Sequence[Footstep], comment: str = "") -> str:
    """The YAML ``footsteps:`` block (one flow mapping per transition), with ``comment`` lines above it."""
    lines = [f"# {line}".rstrip() for line in comment.splitlines()] if comment else []
    lines.append("footsteps:")
    for f in footsteps:
        lines.append(f"  - {{dx: {_num(f.dx_m, 4)}, dy: {_num(f.dy_m, 4)}, dyaw: {_num(f.dyaw_rad, 4)}, "
                     f"cost: {_num(f.cost, 3)}}}")
    return "\n".join(lines) + "\n"


def _block_span(lines: list[str]) -> tuple[int, int] | None:
    """``[start, end)`` line indices of the top-level ``footsteps:`` block, trailing comments and blanks left
    out (they belong to what follows); None when there is none."""
    start = next((i for i, line in enumerate(lines) if re.match(r"^footsteps\s*:", line)), None)
    if start is None:
        return None
    end = start + 1
    while end < len(lines) and not _TOP_KEY.match(lines[end]):
        end += 1
    while end > start + 1 and (not lines[end - 1].strip() or lines[end - 1].lstrip().startswith("#")):
        end -= 1
    return start, end


def description_with_footsteps(robot: RobotSpec, footsteps: Sequence[Footstep], out_path: Path,
                               comment: str = "") -> str:
    """The text of ``robot``'s description with its footstep set replaced, to be written at ``out_path``.

    Raises:
        RobotSpecError: the description has no file to copy, or the copy would not read back as the same robot
            with these footsteps (it names the description's file).
    """
    if robot.source is None:
        raise RobotSpecError("", "", "the robot description has no file to copy")
    text = Path(robot.source).read_text(encoding="utf-8")
    lines = text.splitlines()
    block = footsteps_block(footsteps, comment).rstrip("\n").splitlines()
    span = _block_span(lines)
    if span is None:
        lines += block
    else:
        lines[span[0]:span[1]] = block
    out_dir = Path(os.path.abspath(out_path)).parent
    if out_dir != Path(robot.source).resolve().parent:
        rel = os.path.relpath(robot.urdf_path, out_dir)
        lines = [f"urdf: {json.dumps(rel)}" if _URDF_LINE.match(line) else line for line in lines]
    new_text = "\n".join(lines) + "\n"
    back = parse_robot(SpecReader.from_text(new_text, out_path, RobotSpecError))
    if back.footsteps != tuple(footsteps) or back.urdf_path.resolve() != robot.urdf_path.resolve():
        raise RobotSpecError(str(robot.source), "footsteps", "the derived set cannot be written into a copy of this "
                             "file (write it with --out - and paste it)")
    return new_text
