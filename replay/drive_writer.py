"""Writing drives (for the simulator, the tests and the benchmark) with rosbags' writers.

``DriveWriter(path, fmt)`` writes a bare MCAP file (``fmt="mcap"``: a rosbag2 MCAP bag written to a
temporary directory whose ``.mcap`` file is then moved to ``path``), a rosbag2 directory
(``fmt="rosbag2"``, MCAP storage unless ``storage="sqlite3"``) or a ROS 1 bag (``fmt="ros1"``).
``compression="zstd"`` compresses the MCAP chunks (rosbags' ``CompressionMode.STORAGE``; CAN frames
shrink about 4:1, JPEG frames not at all); readers decompress chunk by chunk. rosbags' writer offers
zstd only (its ``CompressionFormat`` has no lz4, though its reader reads lz4 chunks); ROS 1 bags
and sqlite3 storage have no chunks to compress (rosbag2's per-message / whole-file modes would
take the reader off its chunk fast path), so those combinations are refused.
Header stamps and log times are the record's ``t_ns``. Callers write in time order.

CAN frames are the bulk of a drive (2.16 M per hour), so their bytes are packed here with numpy /
struct rather than by rosbags' generic serializer; :meth:`DriveWriter.write_can_batch` packs a whole
array of frames at once. A record's own ``topic`` is used when it is non-empty, else the writer's
default for its role (``topics``: role -> name; camera topics are per camera name).
"""

from __future__ import annotations

import logging
import os
import shutil
from collections.abc import Mapping
from pathlib import Path
from types import TracebackType
from typing import Any, Literal

import numpy as np

from replay.can import CAN_TYPE, serialize_can_cdr, serialize_can_ros1
from replay.errors import DriveError
from replay.records import CameraImage, GpsFix, TextMessage
from replay.sources import COMPRESSED_IMAGE_TYPE, GPS_TYPE, IMAGE_TYPE, STRING_TYPE, typestore_for

logger = logging.getLogger(__name__)

DEFAULT_TOPICS: dict[str, str] = {"gps": "/gps/fix", "can": "/can/rx", "ecs": "/ecs", "tcs": "/tcs"}
COMPRESSED_FORMATS = ("jpeg", "jpg", "png")
Compression = Literal["none", "zstd"]
COMPRESSIONS: tuple[str, ...] = ("none", "zstd")


def default_camera_topic(camera: str, compressed: bool) -> str:
    return f"/camera/{camera}/image/compressed" if compressed else f"/camera/{camera}/image_raw"


class DriveWriter:
    """Context manager writing GPS, CAN, camera and ECS/TCS text messages to one drive file."""

    def __init__(
        self,
        path: str | os.PathLike[str],
        fmt: Literal["mcap", "rosbag2", "ros1"] = "mcap",
        topics: Mapping[str, str] | None = None,
        storage: Literal["mcap", "sqlite3"] = "mcap",
        compression: Compression = "none",
    ) -> None:
        if fmt not in ("mcap", "rosbag2", "ros1"):
            raise DriveError(f"{path}: unknown drive format {fmt!r} (expected mcap, rosbag2 or ros1)")
        if compression not in COMPRESSIONS:
            raise DriveError(f"{path}: unknown compression {compression!r} (rosbags writes none or zstd)")
        self.path = Path(path)
        self.fmt = fmt
        self.storage = "mcap" if fmt == "mcap" else storage
        if compression != "none" and (fmt == "ros1" or self.storage != "mcap"):
            container = "a ROS 1 bag" if fmt == "ros1" else "sqlite3 storage"
            raise DriveError(f"{path}: {compression} compression is for MCAP storage only, not {container}")
        #: MCAP chunk compression ("none" or "zstd")
        self.compression: Compression = compression
        self.topics = {**DEFAULT_TOPICS, **(topics or {})}
        self._ros1 = fmt == "ros1"
        self._store = typestore_for(1 if self._ros1 else 2)
        self._types = self._store.types
        self._connections: dict[str, Any] = {}
        self._writer: Any = None
        self._bag_dir: Path | None = None

    # --- lifecycle ---

    def open(self) -> DriveWriter:
        if self.path.exists():
            raise DriveError(f"{self.path}: already exists; refusing to overwrite a drive")
        if self._ros1:
            from rosbags.rosbag1 import Writer as Ros1Writer

            self._writer = Ros1Writer(self.path)
        else:
            from rosbags.rosbag2 import StoragePlugin
            from rosbags.rosbag2 import Writer as Ros2Writer

            plugin = StoragePlugin.SQLITE3 if self.storage == "sqlite3" else StoragePlugin.MCAP
            # A bare .mcap is the MCAP file of a rosbag2 written next to it, moved into place on close.
            bare = self.fmt == "mcap"
            # The scratch bag's name is recorded in the file's rosbag2 metadata. zstd drives use the
            # name of the zstd rewrite that made the earlier drives, so a re-made drive is byte-identical.
            scratch = "partial" if self.compression == "none" else f"{self.compression}-partial"
            self._bag_dir = self.path.with_name(f".{self.path.name}.{scratch}") if bare else self.path
            if bare and self._bag_dir.is_dir():  # left by a writer that died: ours to replace
                shutil.rmtree(self._bag_dir)
            self._writer = Ros2Writer(self._bag_dir, version=9, storage_plugin=plugin)
            if self.compression == "zstd":
                from rosbags.rosbag2 import CompressionFormat, CompressionMode

                # STORAGE mode: the MCAP chunks are compressed, the file stays one readable MCAP
                self._writer.set_compression(CompressionMode.STORAGE, CompressionFormat.ZSTD)
        try:
            self._writer.open()
        except Exception as err:  # rosbags' WriterError (one per container) or an OSError
            self._writer = None
            raise DriveError(f"{self.path}: cannot write a drive here: {err}") from err
        return self

    def close(self) -> None:
        if self._writer is None:
            return
        writer, self._writer = self._writer, None
        writer.close()
        if self.fmt == "mcap" and self._bag_dir is not None:
            os.replace(self._bag_dir / f"{self._bag_dir.name}.mcap", self.path)
            shutil.rmtree(self._bag_dir)

    def __enter__(self) -> DriveWriter:
        return self.open()

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()

    # --- writing ---

    def declare(self, record: GpsFix | CameraImage | TextMessage | Literal["can"]) -> None:
        """Add the topic *record* (or ``"can"``, the CAN topic) is written to, before its first message.

        Topics are otherwise added at their first message; declaring every stream up front puts
        all schemas and channels at the start of the file's first chunk, in the declared order.
        """
        if record == "can":
            self._connection(self.topics["can"], CAN_TYPE)
        elif isinstance(record, CameraImage):
            self._connection(*self._image_topic(record))
        elif isinstance(record, GpsFix):
            self._connection(record.topic or self.topics["gps"], GPS_TYPE)
        else:
            self._connection(record.topic or self.topics[record.role], STRING_TYPE)

    def write_gps(self, fix: GpsFix) -> None:
        t = self._types
        cov = np.zeros(9, dtype=np.float64) if fix.covariance is None else np.asarray(fix.covariance, float)
        msg = t[GPS_TYPE](
            header=self._header(fix.t_ns),
            status=t["sensor_msgs/msg/NavSatStatus"](status=fix.status, service=1),
            latitude=fix.lat,
            longitude=fix.lon,
            altitude=fix.alt,
            position_covariance=cov,
            position_covariance_type=0 if fix.covariance is None else 3,
        )
        self._write(fix.topic or self.topics["gps"], GPS_TYPE, fix.t_ns, msg)

    def write_can(self, t_ns: int, can_id: int, data: bytes, is_extended: bool = False) -> None:
        """One raw frame; ``data`` up to 8 bytes (dlc = its length, zero-padded on the wire)."""
        if len(data) > 8:
            raise ValueError(f"CAN data longer than 8 bytes: {len(data)}")
        if self._ros1:
            raw = serialize_can_ros1(t_ns, can_id, data, is_extended, len(data))
            self._write_raw(self.topics["can"], CAN_TYPE, t_ns, raw)
            return
        padded = np.frombuffer(data.ljust(8, b"\0"), np.uint8)[None, :]
        rows = serialize_can_cdr(
            np.array([t_ns]), np.array([can_id]), padded, np.array([is_extended]), np.array([len(data)])
        )
        self._write_raw(self.topics["can"], CAN_TYPE, t_ns, rows.tobytes())

    def write_can_batch(
        self,
        t_ns: np.ndarray,
        can_id: np.ndarray,
        data: np.ndarray,
        is_extended: np.ndarray | None = None,
        dlc: np.ndarray | None = None,
    ) -> None:
        """N frames at once (``t_ns`` non-decreasing, ``data`` (N, 8) uint8); packed with numpy."""
        n = len(t_ns)
        ext = np.zeros(n, bool) if is_extended is None else np.asarray(is_extended, bool)
        lengths = np.full(n, 8, np.uint8) if dlc is None else np.asarray(dlc, np.uint8)
        data = np.asarray(data, np.uint8).reshape(n, 8)
        topic = self.topics["can"]
        if self._ros1:
            for i in range(n):
                raw = serialize_can_ros1(int(t_ns[i]), int(can_id[i]), data[i].tobytes(), bool(ext[i]), 8)
                self._write_raw(topic, CAN_TYPE, int(t_ns[i]), raw)
            return
        rows = serialize_can_cdr(t_ns, can_id, data, ext, lengths)
        blob = rows.tobytes()
        size = rows.dtype.itemsize
        connection = self._connection(topic, CAN_TYPE)
        write = self._writer.write
        for i, t in enumerate(np.asarray(t_ns, np.int64).tolist()):
            write(connection, t, blob[i * size : (i + 1) * size])

    def write_image(self, image: CameraImage) -> None:
        t = self._types
        topic, msgtype = self._image_topic(image)
        pixels = np.frombuffer(image.data, dtype=np.uint8)
        if msgtype == COMPRESSED_IMAGE_TYPE:
            msg = t[msgtype](header=self._header(image.t_ns), format=image.format, data=pixels)
        else:
            msg = t[msgtype](
                header=self._header(image.t_ns),
                height=image.height,
                width=image.width,
                encoding=image.format,
                is_bigendian=0,
                step=image.step,
                data=pixels,
            )
        self._write(topic, msgtype, image.t_ns, msg)

    def write_text(self, text: TextMessage) -> None:
        msg = self._types[STRING_TYPE](data=text.text)
        self._write(text.topic or self.topics[text.role], STRING_TYPE, text.t_ns, msg)

    # --- internals ---

    @staticmethod
    def _image_topic(image: CameraImage) -> tuple[str, str]:
        """(topic, message type) of a camera image: compressed (JPEG, PNG) or raw."""
        compressed = image.format.lower() in COMPRESSED_FORMATS
        msgtype = COMPRESSED_IMAGE_TYPE if compressed else IMAGE_TYPE
        return image.topic or default_camera_topic(image.camera, compressed), msgtype

    def _header(self, t_ns: int) -> Any:
        sec, nanosec = divmod(int(t_ns), 1_000_000_000)
        stamp = self._types["builtin_interfaces/msg/Time"](sec=sec, nanosec=nanosec)
        if self._ros1:
            return self._types["std_msgs/msg/Header"](seq=0, stamp=stamp, frame_id="")
        return self._types["std_msgs/msg/Header"](stamp=stamp, frame_id="")

    def _connection(self, topic: str, msgtype: str) -> Any:
        connection = self._connections.get(topic)
        if connection is None:
            if self._writer is None:
                raise DriveError(f"{self.path}: writer is not open")
            connection = self._writer.add_connection(topic, msgtype, typestore=self._store)
            self._connections[topic] = connection
        elif connection.msgtype != msgtype:
            raise DriveError(
                f"{self.path}: topic {topic} already carries {connection.msgtype}, not {msgtype}"
            )
        return connection

    def _write(self, topic: str, msgtype: str, t_ns: int, msg: object) -> None:
        if self._ros1:
            raw = self._store.serialize_ros1(msg, msgtype)
        else:
            raw = self._store.serialize_cdr(msg, msgtype)
        self._write_raw(topic, msgtype, t_ns, raw)

    def _write_raw(self, topic: str, msgtype: str, t_ns: int, raw: bytes | memoryview) -> None:
        self._writer.write(self._connection(topic, msgtype), int(t_ns), raw)
