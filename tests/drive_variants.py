"""Builders for the reading tests: one drive, written every way the writers allow, and read back.

``rich_drive(rng)`` is a small drive with every stream the reader knows (GPS, classic CAN with a
few remote and error frames, a camera, ECS/TCS strings, an IMU). ``write_drive`` writes it with
:class:`replay.drive_writer.DriveWriter` (rosbags' writers: bare MCAP, rosbag2 with MCAP or
sqlite3 storage and each compression mode, ROS 1 with each compression); ``rewrite_mcap`` copies a
bare MCAP file message by message (bytes unchanged) with the ``mcap`` library's writer under any
of its options (chunk size, compression, chunking, index kinds, CRCs, message order).
``read_stream`` reads a drive into a :class:`Stream`, a normal form of its records that does not
depend on how CAN frames were cut into batches, so two containers compare exactly.
"""

from __future__ import annotations

import io
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from replay.drive_writer import DriveWriter
from replay.records import CameraImage, CanBatch, DriveRecord, Gap, GpsFix, SignalSamples, TextMessage
from replay.sources import open_drive

#: A drive's clock starts here (2026-01-01T00:00:00Z), as in conftest.
T0_NS = 1_767_225_600_000_000_000


@dataclass
class RichDrive:
    """The messages of a drive with every stream; times are header stamps and log times."""

    gps: list[GpsFix] = field(default_factory=list)
    #: (t_ns, id, data, is_extended, is_rtr, is_error)
    can: list[tuple[int, int, bytes, bool, bool, bool]] = field(default_factory=list)
    images: list[CameraImage] = field(default_factory=list)
    texts: list[TextMessage] = field(default_factory=list)
    #: (t_ns, angular velocity xyz rad/s, linear acceleration xyz m/s^2)
    imu: list[tuple[int, tuple[float, float, float], tuple[float, float, float]]] = field(
        default_factory=list
    )

    def events(self) -> list[tuple[int, int, Any]]:
        out: list[tuple[int, int, Any]] = []
        out += [(f.t_ns, 0, f) for f in self.gps]
        out += [(c[0], 1, ("can", c)) for c in self.can]
        out += [(i.t_ns, 2, i) for i in self.images]
        out += [(t.t_ns, 3, t) for t in self.texts]
        out += [(m[0], 4, ("imu", m)) for m in self.imu]
        out.sort(key=lambda e: (e[0], e[1]))
        return out


def rich_drive(rng: np.random.Generator, seconds: float = 4.0, t0_ns: int = T0_NS) -> RichDrive:
    """GPS and camera at 10 Hz, CAN at 100 Hz on three IDs (one extended; every 97th frame a
    remote request, every 101st an error frame, some shorter than 8 bytes), IMU at 50 Hz, ECS/TCS
    strings once a second. Times carry jitter so the streams interleave."""
    drive = RichDrive()
    for i in range(int(seconds * 10)):
        t = t0_ns + i * 100_000_000 + int(rng.integers(0, 1_000_000))
        cov = None if i % 4 == 3 else tuple(float(v) for v in np.diag(rng.uniform(0.5, 4.0, 3)).ravel())
        status = -1 if i % 7 == 5 else 0
        lat, lon = 60.17 + 1e-5 * i, 24.94 + 2e-5 * i
        drive.gps.append(GpsFix(t, "/gps/fix", lat, lon, 20.0 + float(rng.normal()), status, cov))
        jpeg = b"\xff\xd8" + rng.bytes(int(rng.integers(10, 300))) + b"\xff\xd9"
        drive.images.append(
            CameraImage(t + 3_000_000, "/camera/front/image/compressed", "front", jpeg, "jpeg")
        )
    k = 0
    for i in range(int(seconds * 100)):
        for j, (can_id, extended) in enumerate(((344, False), (401, False), (0x18DAF110, True))):
            t = t0_ns + i * 10_000_000 + j * 1_000_000 + 500_000
            k += 1
            rtr, error = k % 97 == 0, k % 101 == 0
            size = 0 if rtr else 8 - (k % 3 == 0) * 3
            drive.can.append((t, can_id, rng.bytes(size), extended, rtr, error))
    for i in range(int(seconds * 50)):
        t = t0_ns + i * 20_000_000 + 7_000_000
        yaw = 0.3 * np.sin(i / 20)
        drive.imu.append((t, (0.0, 0.0, float(yaw)), (float(rng.normal()), float(rng.normal()), 9.80665)))
    for i in range(int(seconds)):
        t = t0_ns + i * 1_000_000_000 + 50_000_000
        drive.texts.append(TextMessage(t, "/vehicle/ecs", "ecs", ["Dry", "Wet", "Snow"][i % 3]))
        drive.texts.append(TextMessage(t + 1, "/vehicle/tcs", "tcs", ["FreeFlow", "Congested"][i % 2]))
    return drive


def write_drive(drive: RichDrive, path: Path, fmt: str = "mcap", **kwargs: Any) -> Path:
    """Every message of ``drive`` in time order with :class:`DriveWriter`; returns ``path``."""
    with DriveWriter(path, fmt, **kwargs) as writer:  # type: ignore[arg-type]
        for _, _, item in drive.events():
            if isinstance(item, GpsFix):
                writer.write_gps(item)
            elif isinstance(item, CameraImage):
                writer.write_image(item)
            elif isinstance(item, TextMessage):
                writer.write_text(item)
            elif item[0] == "can":
                t, can_id, data, extended, rtr, error = item[1]
                writer.write_can(t, can_id, data, extended, rtr, error)
            else:
                t, angular, linear = item[1]
                writer.write_imu(t, angular, linear)
    return path


def rewrite_mcap(
    src: Path,
    dst: Path,
    *,
    shuffle: np.random.Generator | None = None,
    **options: Any,
) -> Path:
    """Copy the bare MCAP file ``src`` to ``dst`` with the ``mcap`` writer and ``options``
    (``chunk_size``, ``compression`` "none"/"lz4"/"zstd", ``use_chunking``, ``index_types``,
    ``repeat_channels``, ``use_statistics``, ``use_summary_offsets``, ``enable_crcs``); every
    message's bytes and log time unchanged, in file order or shuffled."""
    from mcap.reader import make_reader
    from mcap.writer import CompressionType, Writer

    compression = {"none": CompressionType.NONE, "lz4": CompressionType.LZ4, "zstd": CompressionType.ZSTD}[
        options.pop("compression", "zstd")
    ]
    with src.open("rb") as f:
        reader = make_reader(f)
        messages = [(channel, message) for _, channel, message in reader.iter_messages(log_time_order=False)]
        summary = reader.get_summary()
    assert summary is not None
    if shuffle is not None:
        order = shuffle.permutation(len(messages))
        messages = [messages[i] for i in order]
    out = io.BytesIO()
    writer = Writer(out, compression=compression, **options)
    writer.start(profile="ros2", library="replay tests")
    schema_ids = {
        sid: writer.register_schema(s.name, s.encoding, s.data) for sid, s in summary.schemas.items()
    }
    channel_ids = {
        cid: writer.register_channel(c.topic, c.message_encoding, schema_ids[c.schema_id], c.metadata)
        for cid, c in summary.channels.items()
    }
    for sequence, (channel, message) in enumerate(messages):
        writer.add_message(
            channel_ids[channel.id], message.log_time, message.data, message.publish_time, sequence
        )
    writer.finish()
    dst.write_bytes(out.getvalue())
    return dst


@dataclass
class Stream:
    """A drive's records in a normal form: per kind, in time order, CAN frames one per row."""

    gps: list[GpsFix]
    images: list[CameraImage]
    texts: list[TextMessage]
    gaps: list[Gap]
    can: np.ndarray  # structured: t_ns, can_id, is_extended, dlc, data, is_rtr, is_error
    imu: dict[str, np.ndarray]  # t_ns and each signal
    warnings: list[str]
    partial: bool
    report: str

    def same_records(self, other: Stream) -> bool:
        return (
            self.gps == other.gps
            and self.images == other.images
            and self.texts == other.texts
            and self.gaps == other.gaps
            and np.array_equal(self.can, other.can)
            and self.imu.keys() == other.imu.keys()
            and all(np.array_equal(self.imu[k], other.imu[k]) for k in self.imu)
        )


CAN_ROW = np.dtype(
    [
        ("t_ns", "<i8"),
        ("can_id", "<u4"),
        ("is_extended", "?"),
        ("dlc", "u1"),
        ("data", "u1", (8,)),
        ("is_rtr", "?"),
        ("is_error", "?"),
    ]
)


def record_time(record: DriveRecord) -> int:
    return int(record.t_ns[0]) if isinstance(record, CanBatch | SignalSamples) else int(record.t_ns)


def normal_form(records: list[DriveRecord], warnings: list[str], partial: bool, report: str) -> Stream:
    times = [record_time(r) for r in records]
    if not any("out of time order" in w for w in warnings):
        assert times == sorted(times), "records out of time order without a warning"
    batches = [r for r in records if isinstance(r, CanBatch)]
    rows = np.zeros(sum(len(b.t_ns) for b in batches), CAN_ROW)
    at = 0
    for batch in batches:
        assert (np.diff(batch.t_ns) >= 0).all()
        n = len(batch.t_ns)
        part = rows[at : at + n]
        for name in ("t_ns", "can_id", "is_extended", "dlc", "is_rtr", "is_error"):
            part[name] = getattr(batch, name)
        part["data"] = batch.data[:, :8]
        at += n
    rows = rows[np.argsort(rows["t_ns"], kind="stable")]
    samples = [r for r in records if isinstance(r, SignalSamples)]
    imu: dict[str, np.ndarray] = {}
    if samples:
        imu["t_ns"] = np.concatenate([s.t_ns for s in samples])
        for name in samples[0].values:
            imu[name] = np.concatenate([s.values[name] for s in samples])
    return Stream(
        [r for r in records if isinstance(r, GpsFix)],
        [r for r in records if isinstance(r, CameraImage)],
        [r for r in records if isinstance(r, TextMessage)],
        [r for r in records if isinstance(r, Gap)],
        rows,
        imu,
        warnings,
        partial,
        report,
    )


def read_stream(path: Path, **kwargs: Any) -> Stream:
    """Every record of the drive at ``path`` in :class:`Stream` form."""
    with open_drive(path, **kwargs) as drive:
        records = list(drive.records())
        return normal_form(records, list(drive.warnings), drive.partial, drive.read_report)


def expected_stream(drive: RichDrive) -> Stream:
    """The :class:`Stream` a reader must give for ``drive`` (what was written)."""
    rows = np.zeros(len(drive.can), CAN_ROW)
    for i, (t, can_id, data, extended, rtr, error) in enumerate(drive.can):
        rows[i] = (t, can_id, extended, len(data), np.frombuffer(data.ljust(8, b"\0"), np.uint8), rtr, error)
    rows = rows[np.argsort(rows["t_ns"], kind="stable")]
    imu: dict[str, np.ndarray] = {}
    if drive.imu:
        imu = {
            "t_ns": np.array([m[0] for m in drive.imu], np.int64),
            "yaw_rate": np.degrees(np.array([m[1][2] for m in drive.imu])),
            "long_accel": np.array([m[2][0] for m in drive.imu]),
            "lat_accel": np.array([m[2][1] for m in drive.imu]),
        }
    return Stream(list(drive.gps), list(drive.images), list(drive.texts), [], rows, imu, [], False, "")


def mcap_chunk_bounds(path: Path) -> list[int]:
    """The start and end offsets of every chunk of an MCAP file, sorted (from its summary)."""
    from mcap.reader import make_reader

    with path.open("rb") as f:
        summary = make_reader(f).get_summary()
    assert summary is not None
    bounds = []
    for chunk in summary.chunk_indexes:
        bounds += [chunk.chunk_start_offset, chunk.chunk_start_offset + chunk.chunk_length]
    return sorted(set(bounds))
