"""Benchmark of the map and the RCS on the bundled OSM extracts.

Run from the repository root:  python benchmarks/bench_rcs.py [--positions 1000000] [--seed 1]

Prints, per extract: map load time (best of 5), classifier index build time, classify_many
throughput on random positions near roads (a random segment point plus 5 m Gaussian noise, random
heading), and update() (hysteresis, one position a call) throughput. Single-threaded.
"""

from __future__ import annotations

import argparse
import sys
import time
from collections import Counter
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from geo.osm_map import RoadMap  # noqa: E402
from geo.projection import LocalProjection  # noqa: E402
from geo.rcs import RoadwayClassifier  # noqa: E402

T = TypeVar("T")
EXTRACTS = ("helsinki_centre.osm.pbf", "e18_interchange.osm.pbf", "a10_koenigs_wusterhausen.osm")
BLOCK = 600  # frames per update_many call (a minute at 10 Hz)


def best_of(repeats: int, func: Callable[[], T]) -> tuple[float, T]:
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        result = func()
        best = min(best, time.perf_counter() - start)
    return best, result


def bench(path: Path, positions: int, seed: int) -> None:
    load_s, road_map = best_of(5, lambda: RoadMap.load(path))
    bounds = road_map.bounds
    projection = LocalProjection((bounds.min_lat + bounds.max_lat) / 2, (bounds.min_lon + bounds.max_lon) / 2)
    build_s, rc = best_of(3, lambda: RoadwayClassifier(road_map, projection))
    rng = np.random.default_rng(seed)
    starts, ends, _ = rc.indexed_segments()
    seg = rng.integers(0, len(starts), positions)
    frac = rng.uniform(0, 1, positions)[:, None]
    xy = starts[seg] + frac * (ends[seg] - starts[seg]) + rng.normal(0, 5.0, (positions, 2))
    heading = rng.uniform(-np.pi, np.pi, positions)
    start = time.perf_counter()
    out = rc.classify_many(xy[:, 0], xy[:, 1], heading)
    many_s = time.perf_counter() - start
    n_update = min(20_000, positions)
    start = time.perf_counter()
    for k in range(n_update):
        rc.update(k * 100_000_000, float(xy[k, 0]), float(xy[k, 1]), float(heading[k]))
    update_s = time.perf_counter() - start
    rc.reset()
    start = time.perf_counter()
    t_ns = np.arange(n_update, dtype=np.int64) * 100_000_000
    for k in range(0, n_update, BLOCK):
        end = min(k + BLOCK, n_update)
        rc.update_many(t_ns[k:end], xy[k:end, 0], xy[k:end, 1], heading[k:end])
    block_s = time.perf_counter() - start
    states = Counter(out["state"].tolist())
    print(f"{path.name}: {len(road_map.ways)} ways, {len(road_map.intersections)} intersections")
    print(f"  load              {load_s * 1000:8.1f} ms (best of 5)")
    print(f"  classifier build  {build_s * 1000:8.1f} ms ({len(starts)} indexed segments)")
    print(f"  classify_many     {positions / many_s:10,.0f} positions/s ({positions:,} in {many_s:.2f} s)")
    print(f"  update            {n_update / update_s:10,.0f} positions/s (one call each)")
    print(f"  update_many       {n_update / block_s:10,.0f} positions/s (blocks of {BLOCK})")
    print("  states            " + ", ".join(f"{s} {n / positions:.1%}" for s, n in states.most_common()))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--positions", type=int, default=1_000_000)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    print(f"seed {args.seed}")
    for name in EXTRACTS:
        bench(ROOT / "recordings" / name, args.positions, args.seed)


if __name__ == "__main__":
    main()
