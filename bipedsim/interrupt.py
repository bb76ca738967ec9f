"""Ctrl-C (SIGINT) and SIGTERM, handled alike by every command.

The CLI installs :func:`handling_signals` around a command. A signal then never lands as an exception inside
arbitrary code (a library loading its cache, a file half written): in ``"flag"`` mode the first signal only
sets a flag that the command's loops check (:func:`stop_requested`, e.g. the executive's ``run(stop=...)``),
and a second one raises :class:`KeyboardInterrupt` to stop at once; in ``"raise"`` mode (commands whose loops
wait on worker processes and already stop cleanly on ``KeyboardInterrupt``) every signal raises it, SIGTERM
included.

Exit status of an interrupted command, the same in every command: :data:`EXIT_SIGINT` (130) after Ctrl-C,
:data:`EXIT_SIGTERM` (143) after SIGTERM (what ``timeout`` and batch schedulers send).
"""

from __future__ import annotations

import signal
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any, Literal

#: Exit status after Ctrl-C (128 + SIGINT).
EXIT_SIGINT = 130
#: Exit status after SIGTERM (128 + SIGTERM).
EXIT_SIGTERM = 143

_state: dict[str, int | None] = {"signal": None}


def stop_requested() -> bool:
    """Whether a SIGINT or SIGTERM has arrived since the handlers were installed."""
    return _state["signal"] is not None


def received_signal() -> int | None:
    """The first signal received (``signal.SIGINT`` or ``signal.SIGTERM``), or None."""
    return _state["signal"]


def exit_status() -> int:
    """The exit status of an interrupted command: 143 after SIGTERM, else 130."""
    return EXIT_SIGTERM if _state["signal"] == signal.SIGTERM else EXIT_SIGINT


def describe() -> str:
    """``interrupted (Ctrl-C)`` or ``stopped by SIGTERM``, for the command's last line."""
    return "stopped by SIGTERM" if _state["signal"] == signal.SIGTERM else "interrupted (Ctrl-C)"


def request_stop(signum: int = signal.SIGINT) -> None:
    """Record a stop request as if ``signum`` had arrived (the first one wins)."""
    if _state["signal"] is None:
        _state["signal"] = int(signum)


def reset() -> None:
    """Forget any stop request (for tests and for a new command in the same process)."""
    _state["signal"] = None


@contextmanager
def handling_signals(mode: Literal["flag", "raise"] = "raise") -> Iterator[None]:
    """Handle SIGINT and SIGTERM alike while the block runs, then restore the previous handlers.

    Args:
        mode: ``"flag"``: the first signal sets the stop flag, a second raises ``KeyboardInterrupt``;
            ``"raise"``: every signal raises ``KeyboardInterrupt`` (and records which signal it was).
    """
    def handler(signum: int, frame: Any) -> None:
        first = _state["signal"] is None
        request_stop(signum)
        if mode == "raise" or not first:
            raise KeyboardInterrupt

    reset()
    previous = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        for s in previous:
            signal.signal(s, handler)
    except ValueError:  # not the main thread: leave the signals alone
        yield
        return
    try:
        yield
    finally:
        for s, h in previous.items():
            signal.signal(s, h)
