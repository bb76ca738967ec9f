"""Batched PyBullet raycasts, chunked below PyBullet's silent batch-size limit."""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from operator import itemgetter

import numpy as np
import pybullet as p

#: A batch must hold FEWER than 16,384 rays: at 16,384 PyBullet silently returns nothing (numpy input).
MAX_RAYS_PER_BATCH = 16_383


@dataclass(frozen=True)
class RayHits:
    """Results of a ray batch.

    Attributes:
        hit: (n,) bool, True where the ray hit something.
        fraction: (n,) float hit fraction along the ray (1.0 for a miss).
        position: (n, 3) float hit points in the world frame (ray end for a miss).
        normal: (n, 3) float surface normals at the hits (zeros for a miss).
        body: (n,) int body ids hit (-1 for a miss).
    """

    hit: np.ndarray
    fraction: np.ndarray
    position: np.ndarray
    normal: np.ndarray
    body: np.ndarray


def cast_rays(client: int, ray_from: np.ndarray, ray_to: np.ndarray, num_threads: int = 0) -> RayHits:
    """Cast rays ``ray_from[i] -> ray_to[i]`` ((n, 3) float each) in ``client``.

    ``num_threads=0`` lets PyBullet use every core.
    """
    a = np.ascontiguousarray(ray_from, dtype=np.float64).reshape(-1, 3)
    b = np.ascontiguousarray(ray_to, dtype=np.float64).reshape(-1, 3)
    n = len(a)
    body = np.empty(n, np.int64)
    frac = np.empty(n)
    nrm = np.empty((n, 3))
    for s in range(0, n, MAX_RAYS_PER_BATCH):
        e = min(n, s + MAX_RAYS_PER_BATCH)
        res = p.rayTestBatch(a[s:e], b[s:e], numThreads=num_threads, physicsClientId=client)
        if len(res) != e - s:
            raise RuntimeError(f"rayTestBatch returned {len(res)} results for {e - s} rays")
        # np.fromiter over itemgetter is about 4x faster than zip(*res) into arrays.
        body[s:e] = np.fromiter(map(itemgetter(0), res), np.int64, e - s)
        frac[s:e] = np.fromiter(map(itemgetter(2), res), np.float64, e - s)
        nrm[s:e] = np.fromiter(itertools.chain.from_iterable(map(itemgetter(4), res)), np.float64,
                               3 * (e - s)).reshape(-1, 3)
    hit = body >= 0
    frac = np.where(hit, frac, 1.0)
    pos = a + frac[:, None] * (b - a)
    return RayHits(hit=hit, fraction=frac, position=pos, normal=nrm, body=body)
