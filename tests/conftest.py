"""Shared fixtures: one seed for all randomness, and small real drives written with DriveWriter.

The seed is printed in the test header (``pytest -s`` not needed) and can be set with
``REPLAY_TEST_SEED=<int>`` to reproduce a failure.
"""

from __future__ import annotations

import os

# Tests talk to loopback only: a Ray cluster started by a test binds 127.0.0.1 (Ray reads this at
# import, in the test process and in every worker it starts).
os.environ.setdefault("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0")
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest

from replay.drive_writer import DriveWriter
from replay.records import CameraImage, GpsFix, TextMessage

DEFAULT_SEED = 20261212
#: A drive's clock starts here (2026-01-01T00:00:00Z) so stamps look like real epoch times.
T0_NS = 1_767_225_600_000_000_000


def _seed() -> int:
    return int(os.environ.get("REPLAY_TEST_SEED", DEFAULT_SEED))


def pytest_report_header() -> str:
    return f"replay test seed: {_seed()} (set REPLAY_TEST_SEED to change)"


@pytest.fixture
def seed() -> int:
    return _seed()


@pytest.fixture
def rng(seed: int) -> np.random.Generator:
    return np.random.default_rng(seed)


@dataclass
class SmallDrive:
    """The messages of a small drive, kept so a test can compare what it reads with what was written."""

    gps: list[GpsFix] = field(default_factory=list)
    can: list[tuple[int, int, bytes]] = field(default_factory=list)  # (t_ns, id, data)
    images: list[CameraImage] = field(default_factory=list)
    texts: list[TextMessage] = field(default_factory=list)

    def write(self, path: Path, fmt: str = "mcap", **kwargs: object) -> Path:
        """Write every message in time order with :class:`DriveWriter`; returns ``path``."""
        Item = GpsFix | CameraImage | TextMessage | tuple[int, int, bytes]
        events: list[tuple[int, int, Item]] = []
        events += [(f.t_ns, 0, f) for f in self.gps]
        events += [(c[0], 1, c) for c in self.can]
        events += [(i.t_ns, 2, i) for i in self.images]
        events += [(t.t_ns, 3, t) for t in self.texts]
        events.sort(key=lambda e: (e[0], e[1]))
        with DriveWriter(path, fmt, **kwargs) as writer:  # type: ignore[arg-type]
            for _, _, item in events:
                if isinstance(item, GpsFix):
                    writer.write_gps(item)
                elif isinstance(item, CameraImage):
                    writer.write_image(item)
                elif isinstance(item, TextMessage):
                    writer.write_text(item)
                else:
                    writer.write_can(*item)
        return path


def random_small_drive(rng: np.random.Generator, seconds: float = 3.0, t0_ns: int = T0_NS) -> SmallDrive:
    """GPS at 10 Hz (some without fix or covariance), CAN at 100 Hz on three IDs, one 10 Hz camera,
    ECS/TCS strings once a second. Times carry a little jitter so streams interleave."""
    drive = SmallDrive()
    n10 = int(seconds * 10)
    for i in range(n10):
        t = t0_ns + i * 100_000_000 + int(rng.integers(0, 1_000_000))
        cov = None if i % 4 == 3 else tuple(float(v) for v in np.diag(rng.uniform(0.5, 4.0, 3)).ravel())
        status = -1 if i % 7 == 5 else 0
        drive.gps.append(
            GpsFix(t, "/gps/fix", 48.1 + 1e-5 * i, 11.5 + 2e-5 * i, 520.0 + rng.normal(), status, cov)
        )
        jpeg = b"\xff\xd8" + rng.bytes(int(rng.integers(10, 200))) + b"\xff\xd9"
        drive.images.append(
            CameraImage(t + 3_000_000, "/camera/front/image/compressed", "front", jpeg, "jpeg")
        )
    for i in range(int(seconds * 100)):
        for k, can_id in enumerate((344, 401, 402)):
            t = t0_ns + i * 10_000_000 + k * 1_000_000 + 500_000
            drive.can.append((t, can_id, rng.bytes(8)))
    for i in range(int(seconds)):
        t = t0_ns + i * 1_000_000_000 + 50_000_000
        drive.texts.append(TextMessage(t, "/ecs", "ecs", ["Dry", "Wet", "Snow"][i % 3]))
        drive.texts.append(TextMessage(t + 1, "/tcs", "tcs", ["FreeFlow", "Congested"][i % 2]))
    return drive


@pytest.fixture
def small_drive(rng: np.random.Generator) -> SmallDrive:
    return random_small_drive(rng)


@pytest.fixture
def make_small_drive(rng: np.random.Generator) -> Callable[..., SmallDrive]:
    """``make_small_drive(seconds=3.0, t0_ns=T0_NS)`` -> a new random :class:`SmallDrive`."""

    def make(seconds: float = 3.0, t0_ns: int = T0_NS) -> SmallDrive:
        return random_small_drive(rng, seconds, t0_ns)

    return make


# ---- hand-made OpenStreetMap files (real XML read by the real osmium reader) ----------------------

#: Origin of the hand-made maps: a local frame in metres (x east, y north) around it.
HAND_MAP_ORIGIN = (60.0, 25.0)


def write_hand_map(
    path: Path,
    nodes: dict[int, tuple[float, float]],
    ways: list[tuple[int, list[int], dict[str, str]]],
    origin: tuple[float, float] = HAND_MAP_ORIGIN,
) -> Path:
    """An OSM XML file of *nodes* (id -> local x, y metres around *origin*) and *ways*
    (id, node ids, tags), projected with the same LocalProjection the classifier uses."""
    from geo.projection import LocalProjection

    proj = LocalProjection(*origin)
    lines = ["<?xml version='1.0' encoding='UTF-8'?>", '<osm version="0.6" generator="tests">']
    for nid, (x, y) in nodes.items():
        lat, lon = proj.point_to_geodetic(x, y)
        lines.append(f'  <node id="{nid}" version="1" lat="{lat:.9f}" lon="{lon:.9f}"/>')
    for wid, refs, tags in ways:
        lines.append(f'  <way id="{wid}" version="1">')
        lines += [f'    <nd ref="{r}"/>' for r in refs]
        lines += [f'    <tag k="{k}" v="{v}"/>' for k, v in tags.items()]
        lines.append("  </way>")
    lines.append("</osm>")
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path
