"""ROS map_server maps: a YAML file naming a PGM/PNG occupancy image.

Meaning of the YAML keys (as in ROS map_server and Nav2's nav2_map_server):

- ``image``: the image file, relative to the YAML file's folder.
- ``resolution``: metres per pixel.
- ``origin: [x, y, yaw]``: pose of the lower-left corner of the lower-left pixel in the map frame; image row 0
  is the top of the map.
- ``negate`` (0/1): when 0 a pixel value ``v`` (channels averaged, alpha ignored) means occupancy
  ``(255 - v) / 255``; when 1, ``v / 255``.
- ``occupied_thresh``, ``free_thresh``: occupancy above the first is occupied, below the second free, in
  between unknown. ``mode`` ``trinary`` (default) and ``scale`` classify the same way here; ``raw`` reads
  ``v`` as occupancy in percent (``v > 100`` unknown).

The grid becomes the world frame (see :mod:`bipedsim.maps.occupancy`); the origin pose is kept as its
:class:`~bipedsim.world.model.MapFrame`.
"""

from __future__ import annotations

import dataclasses
import logging
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import numpy as np

from bipedsim import limits
from bipedsim.errors import MapError
from bipedsim.maps.occupancy import OccupancyGrid
from bipedsim.specio import SpecReader
from bipedsim.world.model import MapFrame

log = logging.getLogger(__name__)

#: Cell states of :func:`read_ros_map_states`.
FREE, OCCUPIED, UNKNOWN = 0, 1, 2

ROS_MAP_KEYS = ("image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode")

UnknownPolicy = Literal["wall", "free"]


@dataclass(frozen=True)
class RosMapInfo:
    """The validated contents of a map_server YAML file.

    Attributes:
        yaml_path: the YAML file.
        image_path: the occupancy image, resolved against the YAML file's folder.
        resolution_m: edge of one pixel [m].
        origin_xy: map-frame position of the lower-left corner of the lower-left pixel [m].
        origin_yaw_rad: rotation of the image about that corner [rad].
        negate: whether white means occupied.
        occupied_thresh: occupancy above which a pixel is occupied, in [0, 1].
        free_thresh: occupancy below which a pixel is free, in [0, 1].
        mode: ``trinary``, ``scale`` or ``raw``.
    """

    yaml_path: Path
    image_path: Path
    resolution_m: float
    origin_xy: tuple[float, float]
    origin_yaw_rad: float
    negate: bool
    occupied_thresh: float
    free_thresh: float
    mode: str = "trinary"

    @property
    def map_frame(self) -> MapFrame:
        """The pose of the world frame (the grid) in the map frame: the image's lower-left corner."""
        return MapFrame(self.origin_xy, self.origin_yaw_rad)


def read_ros_map_info(path: str | Path) -> RosMapInfo:
    """Read and validate a map_server YAML file (the image is only checked to exist).

    Raises:
        MapError: missing file or key, a value out of range, a missing image (file, key and line named).
    """
    r = SpecReader.from_file(path, MapError)
    d = r.mapping(r.data, "", ROS_MAP_KEYS)
    image = r.resolve_path(r.require(d, "image"), "image")
    if not image.is_file():
        r.fail("image", f"image file not found: {image}")
    resolution = r.number(r.require(d, "resolution"), "resolution", positive=True)
    origin = r.vector(r.require(d, "origin"), "origin", 3)
    negate_value = d.get("negate", 0)
    if negate_value not in (0, 1) or isinstance(negate_value, float):
        r.fail("negate", f"must be 0 or 1, got {negate_value!r}")
    occ = r.number(r.require(d, "occupied_thresh"), "occupied_thresh", minimum=0.0, maximum=1.0)
    free = r.number(r.require(d, "free_thresh"), "free_thresh", minimum=0.0, maximum=1.0)
    if free > occ:
        r.fail("free_thresh", f"must not exceed occupied_thresh ({free:g} > {occ:g})")
    mode = r.string(d.get("mode", "trinary"), "mode", ("trinary", "scale", "raw"))
    return RosMapInfo(Path(path), image, resolution, (origin[0], origin[1]), origin[2], bool(negate_value),
                      occ, free, mode)


def _image_values(info: RosMapInfo) -> np.ndarray:
    """Pixel values (H, W) float64 in image row order, colour channels averaged, alpha dropped."""
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(info.image_path) as opened:  # reads the header only: the size is known before decoding
            too_big = limits.IMAGE_PIXELS.exceeded(float(opened.size[0]) * float(opened.size[1]))
            if too_big is not None:
                raise MapError(str(info.yaml_path), "image", f"{info.image_path} is {opened.size[0]}x{opened.size[1]} "
                               f"px: {too_big}")
            opened.load()
            im: Image.Image = opened
            mode = im.mode
            if mode == "P":
                im = im.convert("RGBA")
                mode = "RGBA"
            elif mode not in ("L", "LA", "RGB", "RGBA", "I;16", "I", "1"):
                im = im.convert("RGB")
                mode = "RGB"
            a = np.asarray(im)
    except (UnidentifiedImageError, OSError, ValueError, Image.DecompressionBombError) as exc:
        why = " ".join(str(exc).split())[:200]
        raise MapError(str(info.yaml_path), "image", f"cannot read image {info.image_path} ({why})") from None
    if mode == "1":
        return a.astype(np.float64) * 255.0
    if mode in ("I;16", "I"):
        return a.astype(np.float64) * (255.0 / 65535.0)
    if a.ndim == 2:
        return a.astype(np.float64)
    channels = a.shape[2] - (1 if mode in ("LA", "RGBA") else 0)
    return a[:, :, :channels].astype(np.float64).mean(axis=2)


def read_ros_map_states(info: RosMapInfo) -> np.ndarray:
    """Classify every pixel as FREE, OCCUPIED or UNKNOWN.

    Returns:
        (ny, nx) uint8 in world row order: row 0 is the image's bottom row (the map's min y).
    """
    v = _image_values(info)
    if v.size == 0:
        raise MapError(str(info.yaml_path), "image", f"image {info.image_path} is empty")
    if info.mode == "raw":
        known = v <= 100.0
        occ = np.where(known, v / 100.0, 0.0)
    else:
        known = np.ones(v.shape, dtype=bool)
        occ = v / 255.0 if info.negate else (255.0 - v) / 255.0
    states = np.full(v.shape, UNKNOWN, dtype=np.uint8)
    states[known & (occ > info.occupied_thresh)] = OCCUPIED
    states[known & (occ < info.free_thresh)] = FREE
    return np.ascontiguousarray(np.flipud(states))


#: ``floor_only``: a pixel is clearly free when its occupancy is below this fraction of ``free_thresh``.
CLEAR_FLOOR_FRACTION = 0.5


def load_ros_map(path: str | Path, unknown: UnknownPolicy = "wall", floor_only: bool = False) -> OccupancyGrid:
    """Read a map_server map into an :class:`OccupancyGrid` in the world frame.

    Args:
        path: the map's YAML file.
        unknown: ``wall`` (default) or ``free``: how unknown pixels are read.
        floor_only: mark every pixel as occupied except the clearly free ones (occupancy below
            ``CLEAR_FLOOR_FRACTION`` x ``free_thresh``): the floor the map's sensor saw, for choosing where a
            robot may start. UPenn Levine's grey surroundings (occupancy 0.15, just under its free_thresh
            0.196) are free for map_server but not clear floor.

    Raises:
        MapError: the YAML or the image is missing or invalid.
    """
    info = read_ros_map_info(path)
    if floor_only:
        info = dataclasses.replace(info, free_thresh=info.free_thresh * CLEAR_FLOOR_FRACTION)
    states = read_ros_map_states(info)
    occupied = states == OCCUPIED
    if unknown == "wall" or floor_only:
        occupied |= states == UNKNOWN
    log.debug("%s: %dx%d px at %g m, %d occupied", path, states.shape[1], states.shape[0], info.resolution_m,
              int(occupied.sum()))
    return OccupancyGrid.of(occupied, info.resolution_m, info.map_frame, Path(path))
