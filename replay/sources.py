"""Reading drives: a bare MCAP file, a rosbag2 directory (sqlite3 or MCAP storage) or a ROS 1 bag.

:func:`open_drive` finds the topics of each role by message type (contract: gps, can, camera,
ecs, tcs), and :meth:`Drive.records` yields :mod:`replay.records` values in time order. GPS,
images and strings are few and go through rosbags' deserializer; CAN frames are the bulk of a
drive (600 a second), so their bytes are parsed in numpy batches (:func:`replay.can.parse_can_buffer`),
never one by one.

Containers are opened with rosbags: ``rosbag1.Reader``, ``rosbag2.Reader`` (directories), and for a
bare ``.mcap`` its MCAP storage reader ``rosbag2.storage_mcap.McapReader`` directly. (rosbags 0.11
can read a bare ``.mcap`` through ``AnyReader`` too; the storage reader is used because its parsed
summary, the chunk and message indexes, lets :meth:`Drive._groups_per_chunk` pull every CAN message
out of a decompressed chunk with numpy: 8x faster than rosbags' per-message iterator on a one-hour
drive.) Everything else (sqlite3 storage, compressed or multi-file bags, ROS 1, MCAP without
indexes) goes through rosbags' message iterator, CAN still parsed in batches.

A truncated MCAP (cut mid-file: no summary, no footer) is refused by rosbags, so it is read by
:func:`_scan_truncated_mcap`, a small forward scan of the records that keeps every complete message
before the cut and says so in :attr:`Drive.warnings`.
"""

from __future__ import annotations

import heapq
import itertools
import logging
import mmap
import struct
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from types import TracebackType
from typing import Any, BinaryIO

import numpy as np

from replay.can import CAN_TYPE, parse_can_buffer, parse_can_frames
from replay.errors import DriveError
from replay.records import CameraImage, CanBatch, DriveRecord, GpsFix, SignalSamples, TextMessage

logger = logging.getLogger(__name__)

# --- message types -------------------------------------------------------------------------------

GPS_TYPE = "sensor_msgs/msg/NavSatFix"
COMPRESSED_IMAGE_TYPE = "sensor_msgs/msg/CompressedImage"
IMAGE_TYPE = "sensor_msgs/msg/Image"
STRING_TYPE = "std_msgs/msg/String"

#: can_msgs/msg/Frame is not in rosbags' shipped stores; its definition (same in ROS 1 and ROS 2).
CAN_FRAME_MSG = """\
std_msgs/Header header
uint32 id
bool is_rtr
bool is_extended
bool is_error
uint8 dlc
uint8[8] data
"""

ROLES = ("gps", "can", "camera", "ecs", "tcs")
ROLE_TYPES: dict[str, tuple[str, ...]] = {
    "gps": (GPS_TYPE,),
    "can": (CAN_TYPE,),
    "camera": (COMPRESSED_IMAGE_TYPE, IMAGE_TYPE),
    "ecs": (STRING_TYPE,),
    "tcs": (STRING_TYPE,),
}


def typestore_for(ros_version: int) -> Any:
    """A rosbags typestore for ROS 1 or ROS 2 with can_msgs/msg/Frame registered."""
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    store = get_typestore(Stores.ROS1_NOETIC if ros_version == 1 else Stores.ROS2_HUMBLE)
    store.register(get_types_from_msg(CAN_FRAME_MSG, CAN_TYPE))
    return store


def camera_name(topic: str) -> str:
    """The camera's name from its topic: /camera/front/image/compressed -> "front".

    The segment after a segment called ``camera``/``cameras``/``cam`` when there is one, else the topic's
    segments without the usual image suffixes, joined with "_" (/front_cam/image_raw -> "front_cam").
    """
    parts = [p for p in topic.split("/") if p]
    for i, part in enumerate(parts[:-1]):
        if part in ("camera", "cameras", "cam"):
            return parts[i + 1]
    suffixes = {"image", "image_raw", "image_color", "image_rect", "compressed", "raw"}
    kept = [p for p in parts if p not in suffixes]
    return "_".join(kept) if kept else "camera"


# --- opening a drive -----------------------------------------------------------------------------

_MCAP_MAGIC = b"\x89MCAP0\r\n"
_ROS1_MAGIC = b"#ROSBAG V2.0\n"
#: Records are held this long (by log time) so that header stamps a little behind log time still
#: come out in order; bounded in count as well so a drive with wild stamps cannot exhaust memory.
REORDER_WINDOW_NS = 500_000_000
REORDER_MAX_RECORDS = 20_000
#: CAN frames of one topic are gathered into batches of at most this many frames / this long.
CAN_BATCH_FRAMES = 4096
#: Undecodable messages warned about per topic; more are only counted (Drive.undecodable).
UNDECODABLE_WARNINGS = 5
CAN_BATCH_SPAN_NS = 1_000_000_000


@dataclass(frozen=True, slots=True)
class _ScanConnection:
    """A channel found by the truncated-MCAP scan (same attributes rosbags' Connection has)."""

    id: int
    topic: str
    msgtype: str


_READ_ERRORS: tuple[type[BaseException], ...] = (
    OSError,
    ValueError,
    KeyError,
    IndexError,
    struct.error,
    EOFError,
)


def _rosbags_errors() -> tuple[type[BaseException], ...]:
    import sqlite3

    from rosbags.rosbag1 import ReaderError as Ros1ReaderError
    from rosbags.rosbag2 import ReaderError as Ros2ReaderError

    return (*_READ_ERRORS, Ros1ReaderError, Ros2ReaderError, sqlite3.Error)


def open_drive(path: str | Path, topics: Mapping[str, str] | None = None) -> Drive:
    """Open a drive (bare ``.mcap``, rosbag2 directory or ROS 1 ``.bag``) for reading.

    ``topics`` overrides the choice of topic per role (``{"gps": "/ublox/fix"}``). Raises
    :class:`DriveError` naming the file when it is missing, not a bag, unreadable, or when an
    override names an unknown role or a topic the drive lacks.
    """
    drive = Drive(Path(path))
    try:
        drive._select_topics(topics or {})
    except BaseException:
        drive.close()
        raise
    return drive


class Drive:
    """An open drive: its streams per role, time range, and its records in time order.

    ``streams``: role -> topics used (gps, can, ecs, tcs: at most one each; camera: all).
    ``start_ns``/``end_ns``: the first and last log time in the container (for drives written by
    :class:`~replay.drive_writer.DriveWriter` the same as the header stamps). ``warnings``: what
    the reader noticed (truncation, ignored topics, records out of order), one line each.
    """

    def __init__(self, path: Path) -> None:
        self.path = path
        self.warnings: list[str] = []
        self.streams: dict[str, list[str]] = {role: [] for role in ROLES}
        self.start_ns = 0
        self.end_ns = 0
        self._reader: Any = None
        self._ros_version = 2
        self._store: Any = None
        self._scan_connections: list[_ScanConnection] | None = None
        self._selected: dict[str, str] = {}  # topic -> role
        self._types: dict[str, str] = {}  # selected topic -> message type
        self.late_records = 0
        self.undecodable_can = 0
        #: topic -> messages skipped because they could not be decoded (warned about up to a limit)
        self.undecodable: dict[str, int] = {}
        self._chunks: list[Any] = []  # indexed MCAP chunks: read by _groups_per_chunk
        self._chunk_channels: dict[int, str] = {}  # MCAP channel id -> topic, for _groups_per_chunk
        self._file: BinaryIO | None = None
        self._open()

    # --- opening ---

    def _open(self) -> None:
        path = self.path
        if not path.exists():
            raise DriveError(f"{path}: no such file or directory")
        errors = _rosbags_errors()
        if path.is_dir():
            if not (path / "metadata.yaml").is_file():
                raise DriveError(f"{path}: a directory without metadata.yaml is not a rosbag2 bag")
            self._open_rosbag2(errors)
            return
        try:
            with path.open("rb") as f:
                magic = f.read(13)
        except OSError as err:
            raise DriveError(f"{path}: cannot read: {err.strerror}") from err
        if magic.startswith(_MCAP_MAGIC):
            self._open_mcap(errors)
        elif magic.startswith(_ROS1_MAGIC):
            self._open_ros1(errors)
        else:
            raise DriveError(f"{path}: not a drive (neither an MCAP file nor a ROS 1 bag)")

    def _open_rosbag2(self, errors: tuple[type[BaseException], ...]) -> None:
        from rosbags.rosbag2 import Reader

        try:
            reader = Reader(self.path)
            reader.open()
        except errors as err:
            raise DriveError(f"{self.path}: unreadable rosbag2 bag: {err}") from err
        self._reader = reader
        self._store = typestore_for(2)
        self.start_ns, self.end_ns = reader.start_time, max(reader.end_time - 1, reader.start_time)
        # One uncompressed MCAP file (the usual `ros2 bag record -s mcap`): read it chunk by chunk.
        from rosbags.rosbag2.storage_mcap import McapReader

        storages = getattr(reader.storage, "storages", [])
        if len(storages) == 1 and isinstance(storages[0], McapReader) and not reader.compression_mode:
            self._use_chunks(storages[0])

    def _use_chunks(self, mcap: Any) -> None:
        """Read ``mcap`` (an open rosbags McapReader) through its chunk and message indexes."""
        if mcap.chunks and all(c.message_index_offsets or not c.channel_count for c in mcap.chunks):
            self._chunks = list(mcap.chunks)
            self._chunk_channels = {c.id: c.topic for c in mcap.connections}
            self._file = Path(mcap.path).open("rb")  # noqa: SIM115 (closed by Drive.close)

    def _open_mcap(self, errors: tuple[type[BaseException], ...]) -> None:
        from rosbags.rosbag2.storage_mcap import McapReader

        self._store = typestore_for(2)
        reader = McapReader(self.path)
        try:
            reader.open()
        except errors as err:
            if "end magic" not in str(err):
                raise DriveError(f"{self.path}: unreadable MCAP file: {err}") from err
            # No footer: a recording cut short. Scan forward and keep what is complete.
            logger.debug("%s: rosbags refused the MCAP (%s); scanning forward", self.path, err)
            self._open_truncated_mcap()
            return
        self._reader = reader
        self._use_chunks(reader)
        meta = reader.metadata
        self.start_ns, self.end_ns = meta.start_time, max(meta.end_time - 1, meta.start_time)

    def _open_truncated_mcap(self) -> None:
        connections, start, end, count, data_complete = _scan_truncated_mcap_summary(self.path)
        if data_complete:  # cut inside the summary section: every message is there
            self.warnings.append(
                f"{self.path}: truncated MCAP (summary and footer lost); read all {count} messages"
            )
        else:
            self.warnings.append(
                f"{self.path}: truncated MCAP (no footer); read {count} complete messages before the cut"
            )
        self._scan_connections = connections
        self.start_ns, self.end_ns = start, end

    def _open_ros1(self, errors: tuple[type[BaseException], ...]) -> None:
        from rosbags.rosbag1 import Reader

        try:
            reader = Reader(self.path)
            reader.open()
        except errors as err:
            raise DriveError(f"{self.path}: unreadable ROS 1 bag: {err}") from err
        self._reader = reader
        self._ros_version = 1
        self._store = typestore_for(1)
        self.start_ns, self.end_ns = reader.start_time, max(reader.end_time - 1, reader.start_time)

    @property
    def _connections(self) -> list[Any]:
        if self._scan_connections is not None:
            return list(self._scan_connections)
        return list(self._reader.connections)

    def _select_topics(self, overrides: Mapping[str, str]) -> None:
        by_type = {GPS_TYPE: "gps", CAN_TYPE: "can", COMPRESSED_IMAGE_TYPE: "camera", IMAGE_TYPE: "camera"}
        topic_types: dict[str, str] = {}
        for conn in self._connections:
            topic_types[conn.topic] = conn.msgtype
        for topic, msgtype in sorted(topic_types.items()):
            role = by_type.get(msgtype)
            if role is None and msgtype == STRING_TYPE:
                name = topic.lower()
                role = "ecs" if "ecs" in name else "tcs" if "tcs" in name else None
            if role is not None:
                self.streams[role].append(topic)
        for role, topic in overrides.items():
            if role not in ROLES:
                raise DriveError(f"{self.path}: unknown topic role {role!r} (roles: {', '.join(ROLES)})")
            if topic not in topic_types:
                raise DriveError(f"{self.path}: no topic {topic} for role {role}")
            if topic_types[topic] not in ROLE_TYPES[role]:
                raise DriveError(
                    f"{self.path}: topic {topic} carries {topic_types[topic]}, not what role {role} needs "
                    f"({' or '.join(ROLE_TYPES[role])})"
                )
            self.streams[role] = [topic]
        for role in ("gps", "can", "ecs", "tcs"):
            if len(self.streams[role]) > 1:
                chosen, *ignored = self.streams[role]
                self.warnings.append(
                    f"{self.path}: several {role} topics; using {chosen}, ignoring {', '.join(ignored)}"
                    f" (choose with --topic {role}=/name)"
                )
                self.streams[role] = [chosen]
        self._selected = {topic: role for role, names in self.streams.items() for topic in names}
        self._types = {topic: topic_types[topic] for topic in self._selected}

    # --- reading ---

    def _record_groups(self) -> Iterator[tuple[list[DriveRecord], int]]:
        """Decoded records in groups, each with a log time no later message falls below."""
        if self._chunks:
            return self._groups_per_chunk()
        return self._groups_per_message(self._raw_messages())

    def _raw_messages(self) -> Iterator[tuple[str, int, bytes]]:
        """(topic, log time, raw bytes) of the selected topics, in log-time order."""
        if self._scan_connections is not None:
            wanted = {c.id: c.topic for c in self._scan_connections if c.topic in self._selected}
            for channel_id, log_time, raw in _scan_truncated_mcap(self.path):
                topic = wanted.get(channel_id)
                if topic is not None:
                    yield topic, log_time, raw
            return
        connections = [c for c in self._reader.connections if c.topic in self._selected]
        if not connections:
            return
        try:
            for conn, log_time, raw in self._reader.messages(connections):
                yield conn.topic, log_time, raw
        except _rosbags_errors() as err:
            self.warnings.append(f"{self.path}: stopped reading at a corrupt part: {err}")
            logger.warning(self.warnings[-1])

    def _groups_per_message(
        self, messages: Iterator[tuple[str, int, bytes]]
    ) -> Iterator[tuple[list[DriveRecord], int]]:
        """Decode message by message, gathering each CAN topic's frames into batches."""
        can_pending: dict[str, tuple[list[bytes], list[int]]] = {}
        for topic, log_time, raw in messages:
            role = self._selected[topic]
            group: list[DriveRecord] = []
            if role == "can":
                raws, logs = can_pending.setdefault(topic, ([], []))
                raws.append(raw)
                logs.append(log_time)
                if len(raws) >= CAN_BATCH_FRAMES or log_time - logs[0] >= CAN_BATCH_SPAN_NS:
                    del can_pending[topic]
                    frames = parse_can_frames(raws, logs, self._ros_version)
                    group.extend(self._can_batches(topic, frames, raws.__getitem__))
            else:
                record = self._decode(topic, role, log_time, raw)
                if record is not None:
                    group.append(record)
            yield group, min((logs[0] for _, logs in can_pending.values()), default=log_time)
        for topic, (raws, logs) in can_pending.items():
            frames = parse_can_frames(raws, logs, self._ros_version)
            last: list[DriveRecord] = [*self._can_batches(topic, frames, raws.__getitem__)]
            yield last, 2**63 - 1

    def _groups_per_chunk(self) -> Iterator[tuple[list[DriveRecord], int]]:
        """Indexed MCAP: one group per chunk; CAN frames found through the chunk's message index
        and parsed straight out of the decompressed chunk with numpy, no per-message Python."""
        chunks = sorted(self._chunks, key=lambda c: c.message_start_time)
        wanted = {cid: topic for cid, topic in self._chunk_channels.items() if topic in self._selected}
        for i, chunk in enumerate(chunks):
            # later chunks start no earlier than the next one: nothing later has a smaller log time
            watermark = chunks[i + 1].message_start_time if i + 1 < len(chunks) else 2**63 - 1
            if not any(cid in wanted for cid in chunk.message_index_offsets):
                continue
            try:
                data, index = self._read_chunk(chunk)
            except _rosbags_errors() as err:
                self.warnings.append(
                    f"{self.path}: skipped an unreadable chunk at byte {chunk.chunk_start_offset}: {err}"
                )
                logger.warning(self.warnings[-1])
                continue
            group: list[DriveRecord] = []
            for channel_id, (log_times, offsets) in index.items():
                topic = wanted.get(channel_id)
                if topic is None:
                    continue
                starts, lengths = self._message_spans(data, offsets)
                if len(starts) < len(offsets):
                    log_times = log_times[: len(starts)]
                role = self._selected[topic]
                if role == "can":
                    frames = parse_can_buffer(data, starts, lengths, log_times, self._ros_version)
                    group.extend(self._can_batches(topic, frames, _message_bytes(data, starts, lengths)))
                    continue
                for log_time, begin, size in zip(
                    log_times.tolist(), starts.tolist(), lengths.tolist(), strict=True
                ):
                    record = self._decode(topic, role, log_time, data[begin : begin + size].tobytes())
                    if record is not None:
                        group.append(record)
            yield group, watermark

    def _message_spans(self, data: np.ndarray, offsets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(start, length) of each message's payload in a chunk, from its Message record offset.

        A record is opcode (1 byte), length (8), channel (2), sequence (4), log and publish time
        (16), payload. Entries from the first that does not point at a whole Message record on are
        dropped, with a warning (a corrupt index).
        """
        if len(data) < 31:
            return offsets[:0], offsets[:0]
        inside = offsets + 31 <= len(data)
        safe = np.where(inside, offsets, 0)
        lengths = data[safe[:, None] + np.arange(1, 9)].view("<u8")[:, 0].astype(np.int64) - 22
        starts = safe + 31
        valid = inside & (data[safe] == 0x05) & (lengths >= 0) & (starts + lengths <= len(data))
        if not valid.all():
            first_bad = int(np.argmin(valid))
            self.warnings.append(
                f"{self.path}: corrupt message index; dropped {len(valid) - first_bad} messages of a chunk"
            )
            logger.warning(self.warnings[-1])
            return starts[:first_bad], lengths[:first_bad]
        return starts, lengths

    def _read_chunk(self, chunk: Any) -> tuple[np.ndarray, dict[int, tuple[np.ndarray, np.ndarray]]]:
        """A chunk's decompressed records (uint8) and, per channel, its (log times, offsets) index."""
        from rosbags.rosbag2.storage_mcap import decompress

        f = self._file
        assert f is not None
        f.seek(chunk.chunk_start_offset + 9 + 24)
        (crc,) = struct.unpack("<I", f.read(4))
        f.seek(chunk.chunk_start_offset + 9 + 40 + len(chunk.compression))
        raw = decompress(f.read(chunk.compressed_size), chunk.compression, chunk.uncompressed_size, crc)
        index: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        for channel_id, offset in chunk.message_index_offsets.items():
            f.seek(offset + 9 + 2)
            (size,) = struct.unpack("<I", f.read(4))
            pairs = np.frombuffer(f.read(size), dtype="<u8").reshape(-1, 2)
            if len(pairs):
                index[channel_id] = (pairs[:, 0].astype(np.int64), pairs[:, 1].astype(np.int64))
        return np.frombuffer(raw, dtype=np.uint8), index

    def records(self) -> Iterator[DriveRecord]:
        """Every record of the selected topics in time order (header stamp, else log time).

        A bounded reorder buffer (heap keyed ``(t_ns, seq)``) absorbs header stamps that lag their
        log time by up to ``REORDER_WINDOW_NS``; a record later than that is yielded as soon as it
        is read and counted in ``late_records``. CAN frames come as :class:`CanBatch` keyed by their
        first frame's time.
        """
        heap: list[tuple[int, int, DriveRecord]] = []
        seq = itertools.count()
        last_out = -(2**63)
        for group, log_floor in self._record_groups():
            for record in group:
                key = int(record.t_ns[0]) if isinstance(record, CanBatch | SignalSamples) else record.t_ns
                heapq.heappush(heap, (int(key), next(seq), record))
            watermark = log_floor - REORDER_WINDOW_NS
            while heap and (heap[0][0] < watermark or len(heap) > REORDER_MAX_RECORDS):
                key, _, record = heapq.heappop(heap)
                if key < last_out:
                    self.late_records += 1
                last_out = max(last_out, key)
                yield record
        while heap:
            key, _, record = heapq.heappop(heap)
            if key < last_out:
                self.late_records += 1
            last_out = max(last_out, key)
            yield record
        if self.late_records:
            self.warnings.append(
                f"{self.path}: {self.late_records} records came more than "
                f"{REORDER_WINDOW_NS / 1e9:g} s out of time order"
            )

    def _can_batches(
        self, topic: str, frames: dict[str, np.ndarray], raw_at: Callable[[int], bytes]
    ) -> list[CanBatch]:
        """CanBatches of at most CAN_BATCH_FRAMES frames, time-sorted; frames the numpy parser
        could not read (``ok`` False: big-endian CDR, odd lengths) go through rosbags one by one."""
        for i in np.flatnonzero(~frames["ok"]).tolist():
            try:
                msg = self._deserialize(raw_at(i), CAN_TYPE)
            except _READ_ERRORS:
                self.undecodable_can += 1
                frames["can_id"][i], frames["dlc"][i] = 0xFFFFFFFF, 0  # never in a DBC: counted unknown
                continue
            stamp = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
            if stamp:
                frames["t_ns"][i] = stamp
            frames["can_id"][i] = msg.id
            frames["is_extended"][i] = msg.is_extended
            frames["dlc"][i] = msg.dlc
            frames["data"][i] = np.asarray(msg.data, np.uint8)[:8]
        t_ns = frames["t_ns"]
        if (t_ns[1:] < t_ns[:-1]).any():
            order = np.argsort(t_ns, kind="stable")
            frames = {k: v[order] for k, v in frames.items()}
        return [
            CanBatch(
                topic,
                frames["t_ns"][lo:hi],
                frames["can_id"][lo:hi],
                frames["is_extended"][lo:hi],
                frames["dlc"][lo:hi],
                frames["data"][lo:hi],
                np.zeros(len(frames["t_ns"][lo:hi]), bool),
                np.zeros(len(frames["t_ns"][lo:hi]), bool),
            )
            for lo in range(0, len(frames["t_ns"]), CAN_BATCH_FRAMES)
            for hi in [lo + CAN_BATCH_FRAMES]
        ]

    def _deserialize(self, raw: bytes, msgtype: str) -> Any:
        """rosbags' deserializer; its SerdeError (a bad message) becomes a ValueError like ours."""
        from rosbags.serde import SerdeError

        try:
            if self._ros_version == 1:
                return self._store.deserialize_ros1(raw, msgtype)
            return self._store.deserialize_cdr(raw, msgtype)
        except SerdeError as err:
            raise ValueError(str(err) or type(err).__name__) from err

    def _skipped_undecodable(self, msgtype: str, topic: str, err: BaseException) -> None:
        """Warn about the first few undecodable messages of a topic, then only count them."""
        count = self.undecodable.get(topic, 0) + 1
        self.undecodable[topic] = count
        if count <= UNDECODABLE_WARNINGS:
            last = count == UNDECODABLE_WARNINGS
            more = " (further ones on this topic are counted, not listed)" if last else ""
            self.warnings.append(f"{self.path}: skipped an undecodable {msgtype} on {topic}: {err}{more}")

    def _decode(self, topic: str, role: str, log_time: int, raw: bytes) -> DriveRecord | None:
        msgtype = self._types[topic]
        if self._ros_version == 2:  # the two per-frame message types straight from their CDR bytes
            fast = _FAST_CDR.get(msgtype)
            record = fast(raw, topic, log_time) if fast is not None else None
            if record is not None:
                return record
        try:
            msg = self._deserialize(raw, msgtype)
        except _READ_ERRORS as err:
            self._skipped_undecodable(msgtype, topic, err)
            return None
        if role == "ecs" or role == "tcs":
            return TextMessage(log_time, topic, role, msg.data)
        stamp = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        t_ns = stamp or log_time
        if role == "gps":
            cov = None
            if msg.position_covariance_type != 0:
                cov = tuple(float(v) for v in msg.position_covariance)
            return GpsFix(
                t_ns,
                topic,
                float(msg.latitude),
                float(msg.longitude),
                float(msg.altitude),
                int(msg.status.status),
                cov,
            )
        name = camera_name(topic)
        data = bytes(msg.data)
        if msgtype == COMPRESSED_IMAGE_TYPE:
            return CameraImage(t_ns, topic, name, data, msg.format)
        return CameraImage(
            t_ns, topic, name, data, msg.encoding, int(msg.width), int(msg.height), int(msg.step)
        )

    # --- lifecycle ---

    def close(self) -> None:
        file, self._file = self._file, None
        if file is not None:
            file.close()
        reader, self._reader = self._reader, None
        if reader is not None:
            reader.close()

    def __enter__(self) -> Drive:
        return self

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()


# --- CDR fast paths ------------------------------------------------------------------------------
# NavSatFix and CompressedImage come at the frame rate and more; rosbags' generic deserializer
# costs about 20 us a message. These read the little-endian CDR layout directly (alignment is
# relative to the payload after the 4-byte encapsulation header) and return None for anything
# unexpected (big-endian, lengths that do not fit), which then goes through rosbags as before.

_CDR_LE = b"\x00\x01"
_STAMP = struct.Struct("<iI")
_U32 = struct.Struct("<I")
_NAVSAT_TAIL = struct.Struct("<12dB")  # latitude, longitude, altitude, covariance[9], covariance type


def _cdr_align(pos: int, size: int) -> int:
    """*pos* (an offset into the message) moved up to a multiple of *size* within the payload."""
    return 4 + (-(-(pos - 4) // size)) * size


def _cdr_header(raw: bytes) -> tuple[int, int] | None:
    """(stamp in ns, offset after frame_id) of a little-endian CDR message starting with a Header."""
    if len(raw) < 16 or raw[:2] != _CDR_LE:
        return None
    sec, nanosec = _STAMP.unpack_from(raw, 4)
    (length,) = _U32.unpack_from(raw, 12)
    end = 16 + length
    if end > len(raw):
        return None
    return sec * 1_000_000_000 + nanosec, end


def _cdr_string(raw: bytes, pos: int) -> tuple[str, int] | None:
    """A CDR string (uint32 length with its NUL, bytes) at *pos*: (text, offset after it)."""
    pos = _cdr_align(pos, 4)
    if pos + 4 > len(raw):
        return None
    (length,) = _U32.unpack_from(raw, pos)
    end = pos + 4 + length
    if end > len(raw):
        return None
    try:
        return raw[pos + 4 : end - 1 if length else end].decode(), end
    except UnicodeDecodeError:
        return None  # not a valid string: left to rosbags' deserializer, which reports it


def _fast_navsatfix(raw: bytes, topic: str, log_time: int) -> GpsFix | None:
    header = _cdr_header(raw)
    if header is None:
        return None
    stamp, pos = header
    status = int.from_bytes(raw[pos : pos + 1], "little", signed=True)  # NavSatStatus.status: int8
    pos = _cdr_align(_cdr_align(pos + 1, 2) + 2, 8)  # past NavSatStatus.service (uint16)
    if pos + _NAVSAT_TAIL.size > len(raw):
        return None
    lat, lon, alt, *covariance, covariance_type = _NAVSAT_TAIL.unpack_from(raw, pos)
    cov = tuple(covariance) if covariance_type != 0 else None
    return GpsFix(stamp or log_time, topic, lat, lon, alt, status, cov)


def _fast_compressed_image(raw: bytes, topic: str, log_time: int) -> CameraImage | None:
    header = _cdr_header(raw)
    if header is None:
        return None
    stamp, pos = header
    fmt = _cdr_string(raw, pos)
    if fmt is None:
        return None
    image_format, pos = fmt
    pos = _cdr_align(pos, 4)
    if pos + 4 > len(raw):
        return None
    (size,) = _U32.unpack_from(raw, pos)
    if pos + 4 + size > len(raw):
        return None
    data = raw[pos + 4 : pos + 4 + size]
    return CameraImage(stamp or log_time, topic, camera_name(topic), data, image_format)


_FAST_CDR: dict[str, Callable[[bytes, str, int], DriveRecord | None]] = {
    GPS_TYPE: _fast_navsatfix,
    COMPRESSED_IMAGE_TYPE: _fast_compressed_image,
}


def _message_bytes(data: np.ndarray, starts: np.ndarray, lengths: np.ndarray) -> Callable[[int], bytes]:
    """Message k of a chunk as bytes (for the rare frame the numpy parser leaves to rosbags)."""

    def message(k: int) -> bytes:
        return data[starts[k] : starts[k] + lengths[k]].tobytes()

    return message


# --- truncated MCAP ------------------------------------------------------------------------------

_OP_SCHEMA, _OP_CHANNEL, _OP_MESSAGE, _OP_CHUNK, _OP_FOOTER, _OP_DATA_END = 0x03, 0x04, 0x05, 0x06, 0x02, 0x0F


def _iter_mcap_records(path: Path) -> Iterator[tuple[int, memoryview]]:
    """(opcode, body) of every complete top-level record, and inside chunks, until the file ends.

    Stops silently at a record cut short; the caller knows from the footer's absence that the file
    was truncated.
    """
    with path.open("rb") as f:  # mapped, not read: a truncated drive may still be hours long
        data = memoryview(mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ))
    pos = len(_MCAP_MAGIC)
    end = len(data)
    while pos + 9 <= end:
        op = data[pos]
        (length,) = struct.unpack_from("<Q", data, pos + 1)
        body_start = pos + 9
        if body_start + length > end:
            return
        body = data[body_start : body_start + length]
        pos = body_start + length
        if op == _OP_CHUNK:
            chunk = _chunk_records(body)
            if chunk is None:
                return
            yield from chunk
        else:
            yield op, body
        if op in (_OP_FOOTER, _OP_DATA_END):
            return


def _chunk_records(body: memoryview) -> list[tuple[int, memoryview]] | None:
    uncompressed_size = struct.unpack_from("<Q", body, 16)[0]
    (name_len,) = struct.unpack_from("<I", body, 28)
    compression = bytes(body[32 : 32 + name_len]).decode()
    (size,) = struct.unpack_from("<Q", body, 32 + name_len)
    payload = body[40 + name_len : 40 + name_len + size]
    try:
        if compression == "lz4":
            from lz4.frame import decompress as lz4_decompress

            raw = memoryview(lz4_decompress(bytes(payload)))
        elif compression == "zstd":
            from backports import zstd

            raw = memoryview(zstd.decompress(bytes(payload)))
        elif compression == "":
            raw = payload
        else:
            return None
    except Exception:  # each decompressor has its own error types; the readable part ends here
        return None
    if len(raw) != uncompressed_size:
        return None
    records: list[tuple[int, memoryview]] = []
    pos = 0
    while pos + 9 <= len(raw):
        op = raw[pos]
        (length,) = struct.unpack_from("<Q", raw, pos + 1)
        records.append((op, raw[pos + 9 : pos + 9 + length]))
        pos += 9 + length
    return records


def _read_str(body: memoryview, pos: int) -> tuple[str, int]:
    (n,) = struct.unpack_from("<I", body, pos)
    return bytes(body[pos + 4 : pos + 4 + n]).decode(), pos + 4 + n


def _scan_truncated_mcap_summary(path: Path) -> tuple[list[_ScanConnection], int, int, int, bool]:
    """Channels, first/last log time, message count and whether a footer was found."""
    schemas: dict[int, str] = {}
    connections: list[_ScanConnection] = []
    start, end, count, complete = 2**63 - 1, 0, 0, False
    for op, body in _iter_mcap_records(path):
        if op == _OP_SCHEMA:
            (schema_id,) = struct.unpack_from("<H", body, 0)
            schemas[schema_id] = _read_str(body, 2)[0]
        elif op == _OP_CHANNEL:
            channel_id, schema_id = struct.unpack_from("<HH", body, 0)
            topic, _ = _read_str(body, 4)
            connections.append(_ScanConnection(channel_id, topic, schemas.get(schema_id, "")))
        elif op == _OP_MESSAGE:
            (log_time,) = struct.unpack_from("<Q", body, 6)
            start, end, count = min(start, log_time), max(end, log_time), count + 1
        elif op in (_OP_FOOTER, _OP_DATA_END):
            complete = True
    if not count:
        start = 0
    return connections, start, end, count, complete


def _scan_truncated_mcap(path: Path) -> Iterator[tuple[int, int, bytes]]:
    """(channel id, log time, raw bytes) of every complete message, in file order."""
    for op, body in _iter_mcap_records(path):
        if op == _OP_MESSAGE:
            channel_id, _, log_time = struct.unpack_from("<HIQ", body, 0)
            yield channel_id, log_time, bytes(body[22:])
