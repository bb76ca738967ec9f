"""The array-backed binary min-heap (numba) of both searches: the footstep A* and the grid Dijkstra.

A heap is two parallel arrays, ``keys`` (float64) and ``items`` (int64), plus its size, the number of entries
in use. Deletion is lazy: improving an item's key pushes it again, and the search skips the stale entries it
pops (items it has already closed). :func:`heap_push` needs room for one more entry: a search reserves room for
the pushes of one expansion with :func:`heap_reserve` (which doubles full arrays), so that a push never allocates
and the hot loop never swaps arrays.

Ties: entries with equal keys leave in an order fixed by the sequence of pushes and pops alone, so a search
over the same input pops the same sequence on every machine.
"""

from __future__ import annotations

import numba
import numpy as np


@numba.njit(cache=True)
def heap_new(capacity: int) -> tuple[np.ndarray, np.ndarray]:
    """Empty heap arrays: keys (capacity,) float64 and items (capacity,) int64 (capacity at least 1)."""
    n = max(1, capacity)
    return np.empty(n, np.float64), np.empty(n, np.int64)


@numba.njit(cache=True)
def heap_reserve(keys: np.ndarray, items: np.ndarray, size: int, room: int) -> tuple[np.ndarray, np.ndarray]:
    """The heap arrays with space for ``room`` more entries: the same arrays, or copies, doubled until they fit.

    Args:
        keys, items: the heap arrays.
        size: entries in use.
        room: entries about to be pushed.
    """
    cap = keys.shape[0]
    if size + room <= cap:
        return keys, items
    while size + room > cap:
        cap *= 2
    nk = np.empty(cap, np.float64)
    ni = np.empty(cap, np.int64)
    nk[:size] = keys[:size]
    ni[:size] = items[:size]
    return nk, ni


@numba.njit(cache=True, inline="always")
def heap_push(keys: np.ndarray, items: np.ndarray, size: int, key: float, item: int) -> int:
    """Insert ``item`` with ``key`` (the arrays must have room: :func:`heap_reserve`).

    Args:
        keys: (capacity,) float64 heap keys.
        items: (capacity,) int64 heap items.
        size: entries in use (less than the capacity).
        key: the new entry's key.
        item: the new entry's item.

    Returns:
        the new size.
    """
    i = size
    while i > 0:
        p = (i - 1) >> 1
        if keys[p] <= key:
            break
        keys[i] = keys[p]
        items[i] = items[p]
        i = p
    keys[i] = key
    items[i] = item
    return size + 1


@numba.njit(cache=True)
def heap_pop(keys: np.ndarray, items: np.ndarray, size: int) -> tuple[int, int]:
    """Remove the entry with the smallest key (``size`` must be positive; its key is ``keys[0]`` before).

    Returns:
        (item, new size).
    """
    top = items[0]
    size -= 1
    if size > 0:
        key = keys[size]
        item = items[size]
        i = 0
        while True:
            c = 2 * i + 1
            if c >= size:
                break
            if c + 1 < size and keys[c + 1] < keys[c]:
                c += 1
            if keys[c] >= key:
                break
            keys[i] = keys[c]
            items[i] = items[c]
            i = c
        keys[i] = key
        items[i] = item
    return top, size
