"""Writing drives (for the simulator, the tests and the benchmark) with rosbags' writers.

``DriveWriter(path, fmt)`` writes a bare MCAP file (``fmt="mcap"``: a rosbag2 MCAP bag written to a
temporary directory whose ``.mcap`` file is then moved to ``path``), a rosbag2 directory
(``fmt="rosbag2"``, MCAP storage unless ``storage="sqlite3"``) or a ROS 1 bag (``fmt="ros1"``).

Compression, as each container has it (rosbags writes these; the reader reads them all):

* MCAP (bare or rosbag2): ``compression="zstd"`` compresses the MCAP chunks (``compression_mode``
  ``"storage"``, the default: CAN frames shrink about 4:1, JPEG frames not at all);
* rosbag2 (MCAP or sqlite3 storage): ``compression="zstd"`` with ``compression_mode="message"``
  (every message's data on its own) or ``"file"`` (each storage file whole, ``.mcap.zstd``);
* ROS 1: ``compression="bz2"`` or ``"lz4"`` (the chunks); ``chunk_bytes`` sets the chunk size.

Anything else (lz4 MCAP chunks: rosbags' writer has no lz4; zstd in a ROS 1 bag) is refused.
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

from replay.errors import DriveError
from replay.records import CameraImage, GpsFix, TextMessage
from replay.sources.can_wire import (
    CAN_FD_TYPE,
    CAN_TYPE,
    CLASSIC_BYTES,
    serialize_can_cdr,
    serialize_can_fd,
    serialize_can_ros1,
)
from replay.sources.names import COMPRESSED_IMAGE_TYPE, GPS_TYPE, IMAGE_TYPE, IMU_TYPE, STRING_TYPE
from replay.sources.typestore import typestore_for

logger = logging.getLogger(__name__)

DEFAULT_TOPICS: dict[str, str] = {
    "gps": "/gps/fix",
    "can": "/can/rx",
    "can_fd": "/can/fd/rx",
    "imu": "/imu/data",
    "ecs": "/ecs",
    "tcs": "/tcs",
}
COMPRESSED_FORMATS = ("jpeg", "jpg", "png")
Compression = Literal["none", "zstd", "bz2", "lz4"]
CompressionMode = Literal["storage", "message", "file"]
COMPRESSIONS: tuple[str, ...] = ("none", "zstd", "bz2", "lz4")
COMPRESSION_MODES: tuple[str, ...] = ("storage", "message", "file")
#: Standard gravity, written as the IMU's z acceleration (REP-103: z up).
GRAVITY = 9.80665


def default_camera_topic(camera: str, compressed: bool) -> str:
    return f"/camera/{camera}/image/compressed" if compressed else f"/camera/{camera}/image_raw"


class DriveWriter:
    """Context manager writing GPS, CAN (classic and FD), IMU, camera and ECS/TCS text messages to
    one drive file."""

    def __init__(
        self,
        path: str | os.PathLike[str],
        fmt: Literal["mcap", "rosbag2", "ros1"] = "mcap",
        topics: Mapping[str, str] | None = None,
        storage: Literal["mcap", "sqlite3"] = "mcap",
        compression: Compression = "none",
        compression_mode: CompressionMode = "storage",
        chunk_bytes: int | None = None,
    ) -> None:
        if fmt not in ("mcap", "rosbag2", "ros1"):
            raise DriveError(f"{path}: unknown drive format {fmt!r} (expected mcap, rosbag2 or ros1)")
        if compression not in COMPRESSIONS:
            raise DriveError(
                f"{path}: unknown compression {compression!r} (expected {', '.join(COMPRESSIONS)})"
            )
        if compression_mode not in COMPRESSION_MODES:
            raise DriveError(f"{path}: unknown compression mode {compression_mode!r}")
        self.path = Path(path)
        self.fmt = fmt
        self.storage = "mcap" if fmt == "mcap" else storage
        self._check_compression(compression, compression_mode)
        #: "none", "zstd" (MCAP chunks, or rosbag2 per message / per file) or "bz2"/"lz4" (ROS 1 chunks)
        self.compression: Compression = compression
        self.compression_mode: CompressionMode = compression_mode
        self.chunk_bytes = chunk_bytes
        self.topics = {**DEFAULT_TOPICS, **(topics or {})}
        self._ros1 = fmt == "ros1"
        self._store = typestore_for(1 if self._ros1 else 2)
        self._types = self._store.types
        self._connections: dict[str, Any] = {}
        self._writer: Any = None
        self._bag_dir: Path | None = None

    def _check_compression(self, compression: str, mode: str) -> None:
        """Refuse what rosbags cannot write (see the module docstring), before anything is written."""
        path = self.path
        if compression == "none":
            return
        if self.fmt == "ros1":
            if compression not in ("bz2", "lz4"):
                raise DriveError(f"{path}: {compression} compression is not for a ROS 1 bag (bz2 or lz4 is)")
            return
        if compression != "zstd":
            raise DriveError(f"{path}: unknown compression {compression!r} for MCAP (rosbags writes zstd)")
        if mode == "storage" and self.storage != "mcap":
            raise DriveError(
                f"{path}: zstd compression is for MCAP storage only, not sqlite3 storage "
                "(compression_mode='message' or 'file' compress a rosbag2 bag of either storage)"
            )
        if mode != "storage" and self.fmt != "rosbag2":
            raise DriveError(f"{path}: compression mode {mode!r} is for a rosbag2 directory")

    # --- lifecycle ---

    def open(self) -> DriveWriter:
        from rosbags.rosbag1 import Writer as Ros1Writer
        from rosbags.rosbag1 import WriterError as Ros1WriterError
        from rosbags.rosbag2 import CompressionFormat, StoragePlugin
        from rosbags.rosbag2 import CompressionMode as Ros2CompressionMode
        from rosbags.rosbag2 import Writer as Ros2Writer
        from rosbags.rosbag2 import WriterError as Ros2WriterError

        if self.path.exists():
            raise DriveError(f"{self.path}: already exists; refusing to overwrite a drive")
        if self._ros1:
            self._writer = Ros1Writer(self.path)
            if self.compression != "none":
                self._writer.set_compression(Ros1Writer.CompressionFormat[self.compression.upper()])
            if self.chunk_bytes is not None:
                self._writer.chunk_threshold = self.chunk_bytes
        else:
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
                mode = Ros2CompressionMode[self.compression_mode.upper()]
                # STORAGE: the MCAP chunks are compressed, the file stays one readable MCAP
                self._writer.set_compression(mode, CompressionFormat.ZSTD)
        try:
            self._writer.open()
        except (Ros1WriterError, Ros2WriterError, OSError) as err:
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

    def declare(self, record: GpsFix | CameraImage | TextMessage | Literal["can", "can_fd", "imu"]) -> None:
        """Add the topic *record* (or ``"can"``, ``"can_fd"``, ``"imu"``: that stream's topic) is
        written to, before its first message.

        Topics are otherwise added at their first message; declaring every stream up front puts
        all schemas and channels at the start of the file's first chunk, in the declared order.
        """
        if record == "can":
            self._connection(self.topics["can"], CAN_TYPE)
        elif record == "can_fd":
            self._connection(self.topics["can_fd"], CAN_FD_TYPE)
        elif record == "imu":
            self._connection(self.topics["imu"], IMU_TYPE)
        elif isinstance(record, CameraImage):
            self._connection(*self._image_topic(record))
        elif isinstance(record, GpsFix):
            self._connection(record.topic or self.topics["gps"], GPS_TYPE)
        elif isinstance(record, TextMessage):
            self._connection(record.topic or self.topics[record.role], STRING_TYPE)
        else:
            raise ValueError(f"nothing to declare for {record!r}")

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

    def write_can(
        self,
        t_ns: int,
        can_id: int,
        data: bytes,
        is_extended: bool = False,
        is_rtr: bool = False,
        is_error: bool = False,
    ) -> None:
        """One classic frame (``can_msgs/msg/Frame``); ``data`` up to 8 bytes (dlc = its length,
        zero-padded on the wire)."""
        if len(data) > CLASSIC_BYTES:
            raise ValueError(f"CAN data longer than {CLASSIC_BYTES} bytes: {len(data)}")
        padded = np.frombuffer(data.ljust(CLASSIC_BYTES, b"\0"), np.uint8)[None, :]
        self.write_can_batch(
            np.array([t_ns]),
            np.array([can_id]),
            padded,
            np.array([is_extended]),
            np.array([len(data)]),
            np.array([is_rtr]),
            np.array([is_error]),
        )

    def write_can_batch(
        self,
        t_ns: np.ndarray,
        can_id: np.ndarray,
        data: np.ndarray,
        is_extended: np.ndarray | None = None,
        dlc: np.ndarray | None = None,
        is_rtr: np.ndarray | None = None,
        is_error: np.ndarray | None = None,
    ) -> None:
        """N classic frames at once (``t_ns`` non-decreasing, ``data`` (N, 8) uint8); packed with numpy."""
        n = len(t_ns)
        ext = np.zeros(n, bool) if is_extended is None else np.asarray(is_extended, bool)
        rtr = np.zeros(n, bool) if is_rtr is None else np.asarray(is_rtr, bool)
        err = np.zeros(n, bool) if is_error is None else np.asarray(is_error, bool)
        lengths = np.full(n, CLASSIC_BYTES, np.uint8) if dlc is None else np.asarray(dlc, np.uint8)
        data = np.asarray(data, np.uint8).reshape(n, CLASSIC_BYTES)
        topic = self.topics["can"]
        connection = self._connection(topic, CAN_TYPE)
        write = self._writer.write
        times = np.asarray(t_ns, np.int64).tolist()
        if self._ros1:
            for i, t in enumerate(times):
                raw = serialize_can_ros1(
                    t,
                    int(can_id[i]),
                    data[i].tobytes(),
                    bool(ext[i]),
                    int(lengths[i]),
                    bool(rtr[i]),
                    bool(err[i]),
                )
                write(connection, t, raw)
            return
        rows = serialize_can_cdr(t_ns, can_id, data, ext, lengths, rtr, err)
        blob = rows.tobytes()
        size = rows.dtype.itemsize
        for i, t in enumerate(times):
            write(connection, t, blob[i * size : (i + 1) * size])

    def write_can_fd(
        self, t_ns: int, can_id: int, data: bytes, is_extended: bool = False, is_error: bool = False
    ) -> None:
        """One CAN FD frame (``ros2_socketcan_msgs/msg/FdFrame``, up to 64 bytes) to the ``can_fd`` topic."""
        raw = serialize_can_fd(int(t_ns), int(can_id), data, is_extended, is_error, 1 if self._ros1 else 2)
        self._write_raw(self.topics["can_fd"], CAN_FD_TYPE, int(t_ns), raw)

    def write_imu(
        self,
        t_ns: int,
        angular_velocity: tuple[float, float, float],
        linear_acceleration: tuple[float, float, float],
        topic: str = "",
    ) -> None:
        """One ``sensor_msgs/msg/Imu`` in the REP-103 body frame (x forward, y left, z up):
        ``angular_velocity`` in rad/s (z positive turning left), ``linear_acceleration`` in m/s^2
        (include gravity on z as a real IMU does). Orientation is unknown (covariance[0] = -1)."""
        t = self._types
        vector = t["geometry_msgs/msg/Vector3"]
        unknown = np.zeros(9, np.float64)
        unknown[0] = -1.0  # REP-145 / sensor_msgs: orientation not provided
        msg = t[IMU_TYPE](
            header=self._header(t_ns),
            orientation=t["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0),
            orientation_covariance=unknown,
            angular_velocity=vector(*(float(v) for v in angular_velocity)),
            angular_velocity_covariance=np.zeros(9, np.float64),
            linear_acceleration=vector(*(float(v) for v in linear_acceleration)),
            linear_acceleration_covariance=np.zeros(9, np.float64),
        )
        self._write(topic or self.topics["imu"], IMU_TYPE, t_ns, msg)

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
