"""Nearest-neighbour queries on the map's points (local metres): one k-d tree behind two queries.

The roadway classifier asks for the k nearest road pieces (and urban nodes within a reach) of a
whole block of positions at once; the map clusters intersection nodes closer than 20 m. Both
were ``scipy.spatial.cKDTree``; the tree is now pykdtree's (``pykdtree.kdtree.KDTree``, C with
OpenMP, numpy only), which answers the same ``query(points, k, distance_upper_bound)`` with the
same neighbours in the same order. Why: ``import scipy.spatial`` costs 0.29 s (it pulls in
scipy.sparse, scipy.linalg, scipy.special and numpy.testing) against 1.4 ms, and every drive with
a map paid it before its first frame (benchmarks/bench_startup.py). ``tests/test_spatial.py``
keeps cKDTree as the oracle.

pykdtree's own conventions are hidden here: it returns ``uint32`` indices (here ``intp``), and for
``k`` larger than the tree it returns junk in the missing slots (here ``inf`` and ``n``, as for a
neighbour beyond ``distance_upper_bound``).
"""

from __future__ import annotations

import os
from collections.abc import Iterator

import numpy as np


def _import_single_threaded() -> type:
    """pykdtree's KDTree, its OpenMP runtime started with one thread.

    pykdtree parallelises a query with OpenMP (its own copy of GNU libgomp), and libgomp's thread
    pool does not survive a fork: a child forked after a query (``replay DRIVE``'s second process,
    after a test or a notebook classified positions) hangs in its first query. One thread has no
    pool, and the blocks of 100 positions queried here gain nothing from more. libgomp reads
    ``OMP_NUM_THREADS`` once, when its library loads (with this import); the variable is restored
    after it, so no other library is affected. (A process that imported pykdtree before this module
    keeps the runtime it started then.)
    """
    saved = os.environ.get("OMP_NUM_THREADS")
    os.environ["OMP_NUM_THREADS"] = "1"
    try:
        from pykdtree.kdtree import KDTree as tree
    finally:
        if saved is None:
            del os.environ["OMP_NUM_THREADS"]
        else:
            os.environ["OMP_NUM_THREADS"] = saved
    return tree


KDTree = _import_single_threaded()


class PointIndex:
    """A k-d tree over ``(n, 2)`` points (n >= 1)."""

    def __init__(self, points: np.ndarray) -> None:
        self.points = np.ascontiguousarray(points, dtype=np.float64)
        if self.points.ndim != 2 or len(self.points) == 0:
            raise ValueError(f"a point index needs (n >= 1, d) points, not shape {self.points.shape}")
        self.n = len(self.points)
        self._tree = KDTree(self.points)

    def __reduce__(self) -> tuple[type[PointIndex], tuple[np.ndarray]]:
        return PointIndex, (self.points,)  # the C tree does not pickle; rebuilt from its points

    def query(
        self, xy: np.ndarray, k: int, distance_upper_bound: float | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """The *k* nearest points of each row of *xy*, nearest first: ``(distance, index)``, each
        ``(m, k)``. A neighbour missing (fewer than *k* points, or none within the bound) has
        distance ``inf`` and index ``n``; so has every neighbour of a row with a non-finite
        coordinate (cKDTree raised; the classifier moves such rows far away before asking)."""
        queries = np.ascontiguousarray(xy, dtype=np.float64).reshape(-1, self.points.shape[1])
        m = len(queries)
        if m == 0:
            return np.empty((0, k)), np.empty((0, k), dtype=np.intp)
        found = min(k, self.n)
        dist, idx = self._tree.query(queries, k=found, distance_upper_bound=distance_upper_bound)
        dist = np.asarray(dist, dtype=np.float64).reshape(m, found)
        idx = np.asarray(idx).reshape(m, found).astype(np.intp)
        missing = idx >= self.n
        dist[missing] = np.inf
        idx[missing] = self.n
        if found < k:
            dist = np.hstack((dist, np.full((m, k - found), np.inf)))
            idx = np.hstack((idx, np.full((m, k - found), self.n, dtype=np.intp)))
        return dist, idx

    def pairs_within(self, radius: float) -> Iterator[tuple[int, int]]:
        """Every pair ``(i, j)``, ``i < j``, of points at most *radius* apart (each pair once)."""
        k = min(8, self.n)
        while True:
            dist, idx = self.query(self.points, k, distance_upper_bound=radius)
            # a row whose k-th neighbour is within the radius may have more: ask for more
            if k == self.n or not np.isfinite(dist[:, -1]).any():
                break
            k = min(2 * k, self.n)
        rows = np.repeat(np.arange(self.n), k).reshape(self.n, k)
        keep = (idx < self.n) & (idx > rows)
        yield from zip(rows[keep].tolist(), idx[keep].tolist(), strict=True)
