"""A compressed NumPy archive (``.npz``) written array by array, a large array in chunks, atomically.

``numpy.savez_compressed`` needs every array whole in memory at once; :class:`NpzStream` writes the same
archive (a zip of ``NAME.npy`` members, deflated, zip64, each with the header ``numpy.save`` writes) from
arrays handed over in pieces, so a map held in tiles is saved without a dense copy of it. ``numpy.load``
reads the archive as it reads one of ``savez_compressed``: the same names in the same order, the same header
and the same bytes in every member.
"""

from __future__ import annotations

import zipfile
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np

from bipedsim.atomic import atomic_path

#: Bytes handed to the compressor at a time (as ``numpy.save`` does), so its output stays small.
_WRITE_BYTES = 16 * 1024**2


class NpzStream:
    """An open ``.npz`` archive being written (see :func:`npz_stream`)."""

    def __init__(self, archive: zipfile.ZipFile) -> None:
        self._zip = archive

    def array(self, name: str, value: Any) -> None:
        """Add a whole array as member ``NAME.npy`` (as ``savez_compressed`` would)."""
        a = np.asanyarray(value)
        self.chunks(name, a.shape, a.dtype, [a])

    def chunks(self, name: str, shape: tuple[int, ...], dtype: np.dtype | type,
               parts: Iterable[np.ndarray]) -> None:
        """Add member ``NAME.npy``: a C-ordered array of ``shape`` and ``dtype`` whose elements ``parts`` yield
        in order (each part any shape; its elements are cast to ``dtype``).

        Raises:
            ValueError: the parts hold more or fewer elements than ``shape``.
        """
        dt = np.dtype(dtype)
        expected = int(np.prod(shape, dtype=np.int64))
        header = {"descr": np.lib.format.dtype_to_descr(dt), "fortran_order": False, "shape": tuple(shape)}
        written = 0
        with self._zip.open(f"{name}.npy", "w", force_zip64=True) as member:
            np.lib.format.write_array_header_1_0(member, header)
            for part in parts:
                a = np.ascontiguousarray(part, dtype=dt)
                written += a.size
                if written > expected:
                    raise ValueError(f"{name}: parts hold more than the {expected} elements of shape {shape}")
                _write_buffer(member, a)
        if written != expected:
            raise ValueError(f"{name}: parts hold {written} elements, shape {shape} needs {expected}")


@contextmanager
def npz_stream(path: str | Path) -> Iterator[NpzStream]:
    """Write a compressed ``.npz`` archive at ``path`` member by member; it replaces ``path`` only when the
    block ends without an error (no half archive is ever seen there)."""
    with atomic_path(path) as tmp, open(tmp, "wb") as f, \
            zipfile.ZipFile(f, mode="w", compression=zipfile.ZIP_DEFLATED, allowZip64=True) as archive:
        yield NpzStream(archive)


def _write_buffer(member: Any, a: np.ndarray) -> None:
    """Write a C-contiguous array's bytes in pieces of at most :data:`_WRITE_BYTES`, without copying it."""
    flat = a.reshape(-1)
    step = max(1, _WRITE_BYTES // max(1, a.itemsize))
    for i in range(0, flat.size, step):
        member.write(flat[i:i + step].data.cast("B"))
