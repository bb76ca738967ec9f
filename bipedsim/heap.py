"""Hand memory the process freed back to the operating system, so its resident size falls with it.

NumPy arrays of up to 128 KiB (a map tile, a cost-to-go tile) live on the C heap: freeing a few hundred MB
of them leaves the pages with the process until the allocator trims its heap. :func:`return_freed_memory`
collects Python's garbage and asks glibc's allocator to trim (``malloc_trim``); elsewhere only the
collection runs.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import gc
import sys
from functools import cache
from typing import Any


@cache
def _libc() -> Any:
    """glibc, or None where there is none (macOS, Windows, musl without ``malloc_trim``)."""
    if not sys.platform.startswith("linux"):
        return None
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        return libc if hasattr(libc, "malloc_trim") else None
    except OSError:
        return None


def return_freed_memory() -> bool:
    """Collect garbage and trim the C heap; True when the heap could be trimmed (glibc)."""
    gc.collect()
    libc = _libc()
    if libc is None:
        return False
    libc.malloc_trim(0)
    return True
