"""Progress of long work on stderr: a tqdm bar on a terminal, plain occasional lines elsewhere.

On a terminal the bar is redrawn in place (done of total, elapsed, time left, rate, and a state such as
``walking`` or ``replanning: edge a-b blocked``). Anywhere else (a pipe, a log file, CI) nothing is redrawn:
one plain line at most every ``log_interval_s`` seconds, with no carriage returns or escape codes, so logs
stay readable. The environment variable ``BIPEDSIM_PROGRESS_INTERVAL_S`` sets that interval (e.g. ``5`` in CI).
"""

from __future__ import annotations

import os
import sys
import time
from typing import TextIO

from tqdm import tqdm

#: The bar on a terminal: ``run office  23%|###      | 69/300 cycles [00:12<00:40, 5.6 cycles/s] walking``.
BAR_FORMAT = "{desc} {percentage:3.0f}%|{bar}| {n_fmt}/{total_fmt} {unit} [{elapsed}<{remaining}, {rate_fmt}]{postfix}"
#: The same without a known total.
COUNT_FORMAT = "{desc} {n_fmt} {unit} [{elapsed}, {rate_fmt}]{postfix}"


def is_terminal(stream: TextIO) -> bool:
    """Whether ``stream`` is an interactive terminal (so a bar may be redrawn in place)."""
    return bool(getattr(stream, "isatty", lambda: False)())


def _env_interval_s() -> float:
    try:
        return max(0.0, float(os.environ.get("BIPEDSIM_PROGRESS_INTERVAL_S", "30")))
    except ValueError:
        return 30.0


class Progress:
    """Done of a total (which may grow), with a state text, on a terminal bar or as plain log lines.

    Args:
        total: work expected (None: unknown; counts without a bar). May be changed by :meth:`update`.
        label: what is being done, before the bar (``run office``, ``render``, ``sweep``).
        unit: the unit of the count, plural (``cycles``, ``runs``, ``frames``).
        stream: where to write (stderr by default).
        interval_s: least time between redraws on a terminal.
        log_interval_s: least time between plain lines elsewhere (the first one after this long); None:
            ``BIPEDSIM_PROGRESS_INTERVAL_S`` from the environment, else 30 s.
        hold_s: a state other than the first one given (e.g. ``replanning``) stays shown at least this long.
    """

    def __init__(self, total: int | None = None, label: str = "run", unit: str = "steps", stream: TextIO | None = None,
                 interval_s: float = 0.2, log_interval_s: float | None = None, hold_s: float = 2.0) -> None:
        self.stream = stream if stream is not None else sys.stderr
        self.terminal = is_terminal(self.stream)
        self.label = label
        self.unit = unit
        self.total = total
        self.done = 0
        self.state = ""
        self.log_interval_s = log_interval_s if log_interval_s is not None else _env_interval_s()
        self.hold_s = hold_s
        self._t0 = time.monotonic()
        self._last_line = self._t0
        self._lines = 0
        self._base_state: str | None = None
        self._held_until = -float("inf")
        self._closed = False
        self._bar: tqdm | None = None
        if self.terminal:
            self._bar = tqdm(total=total, desc=label, unit=unit, file=self.stream, mininterval=interval_s,
                             dynamic_ncols=True, leave=True, bar_format=BAR_FORMAT if total else COUNT_FORMAT)

    def update(self, done: int | None = None, total: int | None = None, state: str | None = None) -> None:
        """Set the count (absolute), the total and the state; redraw or log when due."""
        if self._closed:
            return
        if state is not None:
            self._set_state(state)
        if total is not None and total != self.total:
            self.total = total
            if self._bar is not None:
                self._bar.total = total
                self._bar.bar_format = BAR_FORMAT
        if done is not None:
            step, self.done = done - self.done, done
        else:
            step = 0
        if self._bar is not None:
            self._bar.set_postfix_str(self.state, refresh=False)
            if step:
                self._bar.update(step)  # redraws when ``interval_s`` has passed
            elif state is not None or total is not None:
                self._bar.refresh()
            return
        now = time.monotonic()
        if now - self._last_line >= self.log_interval_s:
            self._write_line(now)

    def _set_state(self, state: str) -> None:
        now = time.monotonic()
        if self._base_state is None:
            self._base_state = state
        if state != self._base_state:  # an event (longer search, replanning): hold it on screen
            self.state, self._held_until = state, now + self.hold_s
        elif now >= self._held_until:
            self.state = state

    def line(self) -> str:
        """The plain text of the progress now (what a non-terminal gets, one per line)."""
        elapsed = time.monotonic() - self._t0
        count = f"{self.done}/{self.total}" if self.total else f"{self.done}"
        state = f", {self.state}" if self.state else ""
        return f"{self.label}: {count} {self.unit}{state} ({elapsed:.0f} s elapsed)"

    def _write_line(self, now: float) -> None:
        self.stream.write(self.line() + "\n")
        self.stream.flush()
        self._last_line = now
        self._lines += 1

    def close(self) -> None:
        """End the bar (left on screen); elsewhere a last line if any was written. Idempotent."""
        if self._closed:
            return
        self._closed = True
        if self._bar is not None:
            self._bar.set_postfix_str(self.state, refresh=False)
            self._bar.close()
        elif self._lines:
            self._write_line(time.monotonic())

    def __enter__(self) -> Progress:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
