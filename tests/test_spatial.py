"""geo.spatial's k-d tree (pykdtree) against scipy's cKDTree, the tree it replaced (the oracle)."""

from __future__ import annotations

import pickle
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial import cKDTree

from geo.spatial import PointIndex


@pytest.fixture(scope="module")
def points() -> np.ndarray:
    rng = np.random.default_rng(7)
    # road-like: clustered along lines, with many near-duplicates as densified segments have
    line = np.linspace(0, 3000, 4000)
    xy = np.column_stack((line, 0.3 * line + rng.normal(0, 2, len(line))))
    return np.vstack((xy, rng.uniform(-500, 3500, (3000, 2))))


@pytest.mark.parametrize("k", [1, 3, 8])
@pytest.mark.parametrize("bound", [None, 5.0, 60.0])
def test_query_matches_ckdtree(points: np.ndarray, k: int, bound: float | None) -> None:
    rng = np.random.default_rng(k)
    queries = rng.uniform(-600, 3600, (2500, 2))
    ours = PointIndex(points).query(queries, k, distance_upper_bound=bound)
    theirs = cKDTree(points).query(queries, k=k, distance_upper_bound=np.inf if bound is None else bound)
    dist, idx = (np.asarray(a).reshape(len(queries), k) for a in theirs)
    np.testing.assert_array_equal(ours[1], idx)
    np.testing.assert_allclose(ours[0], dist, rtol=0, atol=1e-9)
    assert ours[1].dtype == np.intp


def test_more_neighbours_than_points_are_missing_as_in_ckdtree() -> None:
    pts = np.array([[0.0, 0.0], [10.0, 0.0], [0.0, 3.0]])
    dist, idx = PointIndex(pts).query(np.array([[1.0, 1.0], [50.0, 0.0]]), 5)
    ref_dist, ref_idx = cKDTree(pts).query(np.array([[1.0, 1.0], [50.0, 0.0]]), k=5)
    np.testing.assert_array_equal(idx, ref_idx)  # missing: index n (3), distance inf
    np.testing.assert_allclose(dist, ref_dist)
    dist, idx = PointIndex(pts).query(np.array([[1.0, 1.0]]), 2, distance_upper_bound=2.0)
    assert idx.tolist() == [[0, 3]] and np.isinf(dist[0, 1])


def test_a_non_finite_query_has_no_neighbours() -> None:
    dist, idx = PointIndex(np.array([[0.0, 0.0], [1.0, 1.0]])).query(
        np.array([[np.nan, 0.0], [np.inf, 1.0], [0.0, 0.1]]), 2)
    assert idx.tolist() == [[2, 2], [2, 2], [0, 1]] and np.isinf(dist[:2]).all()


def test_no_queries_and_no_points() -> None:
    dist, idx = PointIndex(np.zeros((4, 2))).query(np.empty((0, 2)), 3)
    assert dist.shape == idx.shape == (0, 3)
    with pytest.raises(ValueError, match="needs"):
        PointIndex(np.empty((0, 2)))


@pytest.mark.parametrize("radius", [0.5, 20.0, 150.0])
def test_pairs_within_matches_query_pairs(points: np.ndarray, radius: float) -> None:
    # 150 m around the dense line: hundreds of neighbours a point, so the k doubling is exercised
    ours = sorted(PointIndex(points).pairs_within(radius))
    assert ours == sorted(cKDTree(points).query_pairs(radius))
    assert all(i < j for i, j in ours)


def test_pickles_by_its_points(points: np.ndarray) -> None:
    index = pickle.loads(pickle.dumps(PointIndex(points)))
    np.testing.assert_array_equal(index.query(points[:50], 2)[1],
                                  cKDTree(points).query(points[:50], k=2)[1])


def test_a_process_forked_after_a_query_can_query() -> None:
    """libgomp's thread pool does not survive a fork: with pykdtree's OpenMP on more than one
    thread, a child forked after a query (replay DRIVE's second process after a notebook or a
    test classified positions) hung in its first query. OMP_NUM_THREADS=4 must not bring it back."""
    import os
    import subprocess
    import sys

    code = (
        "import os, numpy as np\n"
        "from geo.spatial import PointIndex\n"
        "rng = np.random.default_rng(0)\n"
        "index = PointIndex(rng.uniform(0, 100, (5000, 2)))\n"
        "index.query(rng.uniform(0, 100, (2000, 2)), 4)\n"
        "pid = os.fork()\n"
        "if pid == 0:\n"
        "    index.query(rng.uniform(0, 100, (2000, 2)), 4)\n"
        "    os._exit(0)\n"
        "print(os.waitpid(pid, 0)[1], os.environ['OMP_NUM_THREADS'])\n"
    )
    env = {**os.environ, "OMP_NUM_THREADS": "4"}
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60, env=env,
                         cwd=Path(__file__).resolve().parents[1])
    assert run.stdout.split() == ["0", "4"], run.stderr[-500:]  # the child ended; the variable restored
