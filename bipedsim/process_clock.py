"""The process's start on the monotonic clock, so a command's summary can count all the time it took."""

from __future__ import annotations

import os
import time


def _process_start_s() -> float:
    """When this process started, on :func:`time.monotonic`'s clock [s] (Linux: from ``/proc``; else now)."""
    try:
        with open("/proc/self/stat", encoding="ascii") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        ticks = int(fields[19])  # starttime: clock ticks after boot
        with open("/proc/uptime", encoding="ascii") as f:
            uptime_s = float(f.read().split()[0])
        age_s = uptime_s - ticks / os.sysconf("SC_CLK_TCK")
        return time.monotonic() - max(0.0, age_s)
    except (OSError, ValueError, IndexError):
        return time.monotonic()


#: Monotonic time [s] of the process's start (imports included).
PROCESS_START_S = _process_start_s()
