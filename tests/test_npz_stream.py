"""A streamed ``.npz`` archive holds member for member what ``numpy.savez_compressed`` writes."""

from __future__ import annotations

import zipfile

import numpy as np
import pytest

from bipedsim.sensing.npz_stream import npz_stream


def members(path) -> list[tuple[str, bytes]]:
    """Each member's name and uncompressed bytes, in archive order."""
    with zipfile.ZipFile(path) as z:
        return [(info.filename, z.read(info)) for info in z.infolist()]


def test_a_streamed_archive_equals_savez_compressed(tmp_path) -> None:
    rng = np.random.default_rng(0)
    big = rng.normal(size=(37, 11)).astype(np.float32)
    states = rng.integers(0, 3, (37, 11)).astype(np.uint8)
    np.savez_compressed(tmp_path / "ref.npz", big=big, states=states, names=np.array(["unknown", "surface"]),
                        cell=np.float64(0.02), empty=np.zeros((0, 0), np.float32), yx=np.array([[1, 2]], np.int64))
    with npz_stream(tmp_path / "out.npz") as z:
        z.chunks("big", big.shape, np.float32, [big[:5], big[5:6], big[6:]])  # bands of rows
        z.chunks("states", states.shape, np.uint8, (states[i] for i in range(len(states))))
        z.array("names", np.array(["unknown", "surface"]))
        z.array("cell", np.float64(0.02))
        z.chunks("empty", (0, 0), np.float32, [])
        z.array("yx", np.array([[1, 2]], np.int64))
    assert members(tmp_path / "out.npz") == members(tmp_path / "ref.npz")
    with np.load(tmp_path / "out.npz") as back:
        np.testing.assert_array_equal(back["big"], big)
        assert back["names"].tolist() == ["unknown", "surface"] and back["cell"] == 0.02


def test_parts_of_the_wrong_size_leave_no_archive(tmp_path) -> None:
    target = tmp_path / "out.npz"
    with pytest.raises(ValueError, match="needs 12"), npz_stream(target) as z:
        z.chunks("a", (3, 4), np.float32, [np.zeros((2, 4))])
    with pytest.raises(ValueError, match="more than"), npz_stream(target) as z:
        z.chunks("a", (3, 4), np.float32, [np.zeros((2, 4)), np.zeros((2, 4))])
    assert list(tmp_path.iterdir()) == []
