"""A one-line progress bar on stderr, shown only when stderr is a terminal (quiet in logs and pipes)."""

from __future__ import annotations

import sys
import time
from typing import TextIO


class Progress:
    """Steps done of a total, with frames written, redrawn in place at most ``interval_s`` apart.

    Args:
        total_steps: steps expected (None: unknown, no bar, only counts).
        label: a word before the bar.
        stream: where to draw (stderr by default); nothing is written unless it is a terminal.
        interval_s: least time between redraws.
        width: bar width in characters.
        show_frames: also show the frame count.
    """

    def __init__(self, total_steps: int | None = None, label: str = "run", stream: TextIO | None = None,
                 interval_s: float = 0.2, width: int = 30, show_frames: bool = True) -> None:
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = bool(getattr(self.stream, "isatty", lambda: False)())
        self.total_steps = total_steps
        self.label = label
        self.interval_s = interval_s
        self.width = width
        self.show_frames = show_frames
        self.steps = 0
        self.frames = 0
        self._last_draw = -float("inf")
        self._drawn = False

    def line(self) -> str:
        """The text of the bar for the current counts."""
        if self.total_steps:
            done = min(1.0, self.steps / self.total_steps)
            n = round(done * self.width)
            bar = f"[{'#' * n}{'.' * (self.width - n)}] step {self.steps}/{self.total_steps}"
        else:
            bar = f"step {self.steps}"
        return f"{self.label} {bar}  frames {self.frames}" if self.show_frames else f"{self.label} {bar}"

    def update(self, steps: int | None = None, frames: int | None = None, force: bool = False) -> None:
        """Set the counts and redraw when due."""
        if steps is not None:
            self.steps = steps
        if frames is not None:
            self.frames = frames
        if not self.enabled:
            return
        now = time.monotonic()
        if force or now - self._last_draw >= self.interval_s:
            self.stream.write("\r" + self.line() + "\x1b[K")
            self.stream.flush()
            self._last_draw = now
            self._drawn = True

    def close(self) -> None:
        """Draw the final counts and end the line."""
        if self.enabled:
            self.update(force=True)
            self.stream.write("\n")
            self.stream.flush()
            self.enabled = False

    def __enter__(self) -> Progress:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
