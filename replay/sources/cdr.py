"""Fast paths for the serialized messages of a drive: ROS 2 CDR and ROS 1, without rosbags.

rosbags' generic deserializer costs about 20 us a message; GPS fixes, images and IMU samples
come at 10-100 Hz and CAN frames at 600 Hz, so their bytes are read here directly. Two kinds:

* per message (:func:`fast_navsatfix`, :func:`fast_compressed_image`): ``struct`` on one
  message's bytes, returning ``None`` for anything unexpected (big-endian CDR, lengths that do not
  fit, invalid UTF-8), which the caller then hands to rosbags' deserializer;
* per batch (:func:`header_batch`, :func:`gather`, :func:`imu_batch`): N messages lying in one
  buffer at ``starts``/``lengths`` are parsed with numpy, with an ``ok`` mask for the messages whose
  bytes do not have the expected layout (the caller deserializes those one by one).

Layouts. ROS 2 CDR: a 4-byte encapsulation header (``00 01`` = little-endian CDR), then the
fields, each aligned to its size *relative to the byte after that header*; strings are a uint32
length (with the NUL) and the bytes; sequences a uint32 count and the elements. ROS 1: the same
fields with no alignment and no encapsulation header; strings without the NUL; the Header has a
leading ``seq`` and unsigned seconds.
"""

from __future__ import annotations

import struct
from typing import NamedTuple

import numpy as np

from replay.records import CameraImage, GpsFix

#: Encapsulation header of little-endian CDR (the only one the fast paths read).
CDR_LE = b"\x00\x01"
CDR_LE_WORD = int.from_bytes(b"\x00\x01\x00\x00", "little")
CDR_ENCAPSULATION = 4  # bytes before the first field; alignment is relative to this offset

# ROS 2 std_msgs/Header: builtin_interfaces/Time (int32 sec, uint32 nanosec), string frame_id.
CDR_HEADER = struct.Struct("<4siII")  # encapsulation, sec, nanosec, frame_id length
# ROS 1 std_msgs/Header: uint32 seq, time (uint32 secs, uint32 nsecs), string frame_id.
ROS1_HEADER = struct.Struct("<IIII")  # seq, secs, nsecs, frame_id length
U32 = struct.Struct("<I")
U16 = struct.Struct("<H")  # NavSatStatus.service follows the int8 status
#: latitude, longitude, altitude, position_covariance[9], position_covariance_type (uint8)
NAVSAT_TAIL = struct.Struct("<12dB")
#: sensor_msgs/msg/Imu after its Header: orientation (x, y, z, w), orientation_covariance[9],
#: angular_velocity (x, y, z), angular_velocity_covariance[9], linear_acceleration (x, y, z),
#: linear_acceleration_covariance[9]: 37 float64.
IMU_DOUBLES = 37
IMU_ANGULAR_VELOCITY = 4 + 9  # index of angular_velocity.x among the 37 doubles
IMU_LINEAR_ACCELERATION = 4 + 9 + 3 + 9


def cdr_align(pos: int, size: int) -> int:
    """Offset ``pos`` (into a CDR message) moved up to a multiple of ``size`` past the header."""
    return CDR_ENCAPSULATION + (-(-(pos - CDR_ENCAPSULATION) // size)) * size


# --- per message ----------------------------------------------------------------------------------


def header_stamp(raw: bytes, ros_version: int) -> tuple[int, int] | None:
    """(stamp in ns, offset after frame_id) of a message that starts with a std_msgs/Header."""
    if ros_version == 1:
        if len(raw) < ROS1_HEADER.size:
            return None
        _, sec, nanosec, length = ROS1_HEADER.unpack_from(raw)
        end = ROS1_HEADER.size + length
    else:
        if len(raw) < CDR_HEADER.size or raw[:2] != CDR_LE:
            return None
        _, sec, nanosec, length = CDR_HEADER.unpack_from(raw)
        end = CDR_HEADER.size + length
    if end > len(raw):
        return None
    return sec * 1_000_000_000 + nanosec, end


def read_string(raw: bytes, pos: int, ros_version: int) -> tuple[str, int] | None:
    """A string at ``pos``: (text, offset after it), or None when it does not fit or is not UTF-8."""
    if ros_version == 2:
        pos = cdr_align(pos, 4)
    if pos + U32.size > len(raw):
        return None
    (length,) = U32.unpack_from(raw, pos)
    end = pos + U32.size + length
    if end > len(raw):
        return None
    text_end = end - 1 if ros_version == 2 and length else end  # CDR strings carry their NUL
    try:
        return raw[pos + U32.size : text_end].decode(), end
    except UnicodeDecodeError:
        return None  # left to rosbags' deserializer, which reports it


def fast_navsatfix(raw: bytes, topic: str, log_time: int, ros_version: int = 2) -> GpsFix | None:
    """A ``sensor_msgs/msg/NavSatFix`` straight from its bytes (time: stamp, else log time)."""
    header = header_stamp(raw, ros_version)
    if header is None:
        return None
    stamp, pos = header
    if pos + 1 > len(raw):
        return None
    status = int.from_bytes(raw[pos : pos + 1], "little", signed=True)  # NavSatStatus.status: int8
    if ros_version == 2:
        pos = cdr_align(cdr_align(pos + 1, 2) + U16.size, 8)  # past NavSatStatus.service (uint16)
    else:
        pos += 1 + U16.size
    if pos + NAVSAT_TAIL.size > len(raw):
        return None
    lat, lon, alt, *covariance, covariance_type = NAVSAT_TAIL.unpack_from(raw, pos)
    cov = tuple(covariance) if covariance_type != 0 else None
    return GpsFix(stamp or log_time, topic, lat, lon, alt, status, cov)


def fast_compressed_image(
    raw: bytes, topic: str, log_time: int, camera: str, ros_version: int = 2
) -> CameraImage | None:
    """A ``sensor_msgs/msg/CompressedImage`` straight from its bytes (the data is not copied twice)."""
    header = header_stamp(raw, ros_version)
    if header is None:
        return None
    stamp, pos = header
    fmt = read_string(raw, pos, ros_version)
    if fmt is None:
        return None
    image_format, pos = fmt
    if ros_version == 2:
        pos = cdr_align(pos, 4)
    if pos + U32.size > len(raw):
        return None
    (size,) = U32.unpack_from(raw, pos)
    begin = pos + U32.size
    if begin + size > len(raw):
        return None
    return CameraImage(stamp or log_time, topic, camera, raw[begin : begin + size], image_format)


# --- per batch ------------------------------------------------------------------------------------


def gather(buf: np.ndarray, offsets: np.ndarray, width: int) -> np.ndarray:
    """(N, width) bytes of ``buf`` from each offset; reads past the end are clamped (mask them)."""
    n = len(offsets)
    if not len(buf):
        return np.zeros((n, width), np.uint8)
    index = np.minimum(np.asarray(offsets, np.int64)[:, None] + np.arange(width), len(buf) - 1)
    return buf[np.maximum(index, 0)]


class HeaderBatch(NamedTuple):
    """The std_msgs/Header of N messages: stamps, where the next field starts, and a validity mask."""

    stamp_ns: np.ndarray  # (N,) int64; 0 = no stamp
    body: np.ndarray  # (N,) int64 absolute offset after frame_id
    ok: np.ndarray  # (N,) bool


def header_batch(buf: np.ndarray, starts: np.ndarray, lengths: np.ndarray, ros_version: int) -> HeaderBatch:
    """The Headers of N messages at ``buf[starts[i] : starts[i] + lengths[i]]``."""
    starts = np.asarray(starts, np.int64)
    ends = starts + np.asarray(lengths, np.int64)
    ok = lengths >= 16
    head = gather(buf, np.where(ok, starts, 0), 16)
    words = np.ascontiguousarray(head).view("<u4")  # (N, 4): encapsulation|seq, sec, nanosec, frame_id length
    strlen = words[:, 3].astype(np.int64)
    if ros_version == 2:
        ok &= words[:, 0] == CDR_LE_WORD
        sec = words[:, 1].view("<i4").astype(np.int64)
    else:
        sec = words[:, 1].astype(np.int64)
    body = starts + 16 + strlen
    ok &= body <= ends
    stamp = sec * 1_000_000_000 + words[:, 2].astype(np.int64)
    return HeaderBatch(np.where(ok, stamp, 0), np.where(ok, body, starts), ok)


def cdr_align_batch(pos: np.ndarray, starts: np.ndarray, size: int) -> np.ndarray:
    """Absolute offsets ``pos`` aligned to ``size`` within messages that begin at ``starts``."""
    rel = pos - starts - CDR_ENCAPSULATION
    return starts + CDR_ENCAPSULATION + (-(-rel // size)) * size


class ImuBatch(NamedTuple):
    """Angular velocity (rad/s) and linear acceleration (m/s^2) of N sensor_msgs/msg/Imu."""

    stamp_ns: np.ndarray  # (N,) int64
    angular_velocity: np.ndarray  # (N, 3) float64, body frame (REP-103: x forward, y left, z up)
    linear_acceleration: np.ndarray  # (N, 3) float64
    ok: np.ndarray  # (N,) bool


def imu_batch(buf: np.ndarray, starts: np.ndarray, lengths: np.ndarray, ros_version: int) -> ImuBatch:
    """N ``sensor_msgs/msg/Imu`` messages parsed at once (37 float64 after the Header)."""
    header = header_batch(buf, starts, lengths, ros_version)
    body = header.body
    if ros_version == 2:
        body = cdr_align_batch(body, np.asarray(starts, np.int64), 8)
    size = IMU_DOUBLES * 8
    ok = header.ok & (body + size <= np.asarray(starts, np.int64) + np.asarray(lengths, np.int64))
    doubles = np.ascontiguousarray(gather(buf, np.where(ok, body, 0), size)).view("<f8")
    angular = doubles[:, IMU_ANGULAR_VELOCITY : IMU_ANGULAR_VELOCITY + 3].astype(np.float64)
    linear = doubles[:, IMU_LINEAR_ACCELERATION : IMU_LINEAR_ACCELERATION + 3].astype(np.float64)
    return ImuBatch(header.stamp_ns, angular, linear, ok)
