"""Turn one ego's SUMO record into a drive file (GPS, CAN, camera) and its labels CSV."""

from __future__ import annotations

import heapq
import itertools
import logging
from collections import Counter
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import cantools
import numpy as np

from replay.drive_writer import DriveWriter
from replay.labels import LabelInterval, write_labels
from replay.records import CameraImage, GpsFix
from sim.can_encoding import EncodedFrames
from sim.gps_model import GpsErrorModel, gps_fixes
from sim.kinematics import Kinematics, kinematics_from_trace
from sim.labels import CONVENTIONS, DEFAULT_CONVENTION, drive_labels, intersections_passed, to_labels
from sim.network import Network
from sim.run import NO_SURROUNDINGS, EgoTrace, LaneChangeEvent, Surroundings
from sim.vehicle_signals import can_frames

logger = logging.getLogger(__name__)

DriveFormat = Literal["mcap", "rosbag2", "ros1"]
SUFFIX: dict[str, str] = {"mcap": ".mcap", "rosbag2": "", "ros1": ".bag"}
GPS_RATE_HZ = 10.0
CAMERA_RATE_HZ = 5.0
#: The drives' clock: 2026-06-01T06:00:00Z plus SUMO's simulation time (plus a day per seed).
CLOCK_ORIGIN_NS = 1_780_293_600_000_000_000


@dataclass(frozen=True)
class DriveOptions:
    """How each ego becomes a drive: container format, camera or not, the GPS receiver's error."""

    fmt: DriveFormat = "mcap"
    camera: bool = False
    gps: GpsErrorModel = field(default_factory=GpsErrorModel)
    vehicle: str = "reference"  #: a key of sim.vehicle_signals.VEHICLES
    #: the convention of ``<stem>.labels.csv``; every other one goes to ``<stem>.labels.<name>.csv``
    convention: str = DEFAULT_CONVENTION
    other_conventions: bool = True


def alternative_labels_path(labels_path: Path, convention: str) -> Path:
    """``<stem>.labels.<convention>.csv`` beside ``<stem>.labels.csv``."""
    return labels_path.with_name(labels_path.name.removesuffix(".labels.csv") + f".labels.{convention}.csv")


@dataclass(frozen=True)
class DriveSummary:
    """What was written for one ego: files, duration and the count of each labelled maneuver."""

    drive_path: Path
    labels_path: Path
    duration_s: float
    maneuvers: Counter[str]
    labels: tuple[LabelInterval, ...]
    intersections: int


def clock_base_ns(seed: int) -> int:
    return CLOCK_ORIGIN_NS + seed * 86_400_000_000_000


def write_drive(
    network: Network,
    trace: EgoTrace,
    changes: Sequence[LaneChangeEvent],
    out_stem: Path,
    db: cantools.database.can.Database,
    rng: np.random.Generator,
    t_base_ns: int,
    options: DriveOptions,
    surroundings: Surroundings = NO_SURROUNDINGS,
) -> DriveSummary:
    """Write ``<out_stem><suffix>`` and ``<out_stem>.labels.csv`` for one ego."""
    kin = kinematics_from_trace(trace)
    t_ns = t_base_ns + np.round(trace.t_s * 1e9).astype(np.int64)
    _raw, intervals = drive_labels(network.net, trace, kin, changes, options.convention)
    labels = to_labels(intervals, t_ns)

    fixes = _gps(network, kin, t_ns, rng, options.gps)
    frames = can_frames(kin, t_base_ns, db, rng, vehicle=options.vehicle)
    images: Iterator[CameraImage] = iter(())
    if options.camera:
        from sim.camera import camera_images  # Pillow only when a camera is asked for

        images = camera_images(network, kin, t_ns, CAMERA_RATE_HZ, surroundings, trace.vehicle_id)

    drive_path = out_stem.with_name(out_stem.name + SUFFIX[options.fmt])
    labels_path = out_stem.with_name(out_stem.name + ".labels.csv")
    _write_streams(drive_path, options.fmt, fixes, frames, images, streams=3 if options.camera else 2)
    write_labels(labels_path, labels)
    if options.other_conventions:
        for name in CONVENTIONS:
            if name != options.convention:
                _raw, other = drive_labels(network.net, trace, kin, changes, name)
                write_labels(alternative_labels_path(labels_path, name), to_labels(other, t_ns))
    duration = float(trace.t_s[-1] - trace.t_s[0])
    counts = Counter(lab.maneuver for lab in labels)
    logger.info("%s: %.0f s, labels %s", drive_path, duration, dict(counts))
    intersections = intersections_passed(network.net, trace)
    return DriveSummary(drive_path, labels_path, duration, counts, tuple(labels), intersections)


def _gps(
    network: Network, kin: Kinematics, t_ns: np.ndarray, rng: np.random.Generator, model: GpsErrorModel
) -> list[GpsFix]:
    """Fixes at 10 Hz (every step of the 0.1 s simulation) at the true position plus GPS error."""
    every = max(1, round(1.0 / (GPS_RATE_HZ * (kin.t_s[1] - kin.t_s[0])))) if len(kin.t_s) > 1 else 1
    idx = np.arange(0, len(kin.t_s), every)
    lon, lat = network.net.convertXY2LonLat(kin.x[idx], kin.y[idx])
    east, north, up = model.errors(kin.t_s[idx], rng)
    return gps_fixes(t_ns[idx], np.asarray(lat), np.asarray(lon), east, north, up, model)


@dataclass(frozen=True)
class _CanRun:
    """Consecutive CAN frames (time order) written as one batch."""

    t_ns: np.ndarray
    can_id: np.ndarray
    data: np.ndarray


def _timeline(
    fixes: Sequence[GpsFix], frames: Sequence[EncodedFrames], images: Iterator[CameraImage]
) -> Iterator[_CanRun | GpsFix | CameraImage]:
    """Every record in time order: CAN frames in runs between the GPS fixes and images."""
    t_can = np.concatenate([f.t_ns for f in frames])
    order = np.argsort(t_can, kind="stable")
    t_can = t_can[order]
    ids = np.concatenate([np.full(len(f.t_ns), f.can_id, np.uint32) for f in frames])[order]
    data = np.concatenate([f.data for f in frames])[order]
    others: Iterator[tuple[int, int, GpsFix | CameraImage]] = heapq.merge(
        ((fix.t_ns, 0, fix) for fix in fixes), ((img.t_ns, 1, img) for img in images), key=lambda r: r[:2]
    )
    written = 0
    for t, _kind, record in others:
        upto = int(np.searchsorted(t_can, t, side="right"))
        if upto > written:
            yield _CanRun(t_can[written:upto], ids[written:upto], data[written:upto])
            written = upto
        yield record
    if written < len(t_can):
        yield _CanRun(t_can[written:], ids[written:], data[written:])


def _write_streams(
    path: Path,
    fmt: DriveFormat,
    fixes: Sequence[GpsFix],
    frames: Sequence[EncodedFrames],
    images: Iterator[CameraImage],
    streams: int,
) -> None:
    """Write the :func:`_timeline`, every one of its *streams* (2 or 3) declared before the first message.

    Declaring all topics up front puts their channels at the head of the first chunk, which is
    also the layout of the drives made before the writer compressed (they were rewritten with
    every channel first): the same seed still gives the same file, byte for byte.
    """
    timeline = _timeline(fixes, frames, images)
    head: list[_CanRun | GpsFix | CameraImage] = []
    first_of_stream: dict[type, _CanRun | GpsFix | CameraImage] = {}
    for item in timeline:  # the records up to the first of the last stream to start
        head.append(item)
        first_of_stream.setdefault(type(item), item)
        if len(first_of_stream) == streams:
            break
    # zstd MCAP chunks: CAN frames compress about 4:1 (ROS 1 bags have no chunk compression here)
    with DriveWriter(path, fmt=fmt, compression="none" if fmt == "ros1" else "zstd") as writer:
        for first in first_of_stream.values():
            writer.declare("can" if isinstance(first, _CanRun) else first)
        for item in itertools.chain(head, timeline):
            if isinstance(item, _CanRun):
                writer.write_can_batch(item.t_ns, item.can_id, item.data)
            elif isinstance(item, GpsFix):
                writer.write_gps(item)
            else:
                writer.write_image(item)
