"""Fast paths for the serialized messages of a drive: ROS 2 CDR and ROS 1, without rosbags.

rosbags' generic deserializer costs about 20 us a message; GPS fixes, images and IMU samples
come at 10-100 Hz and CAN frames at 600 Hz, so their bytes are read here directly.

N messages lying in one buffer at ``starts``/``lengths`` (a decompressed chunk) are parsed with
numpy (:func:`header_batch`, :func:`navsatfix_batch`, :func:`compressed_image_batch`,
:func:`imu_batch`; CAN frames in :mod:`~replay.sources.can_wire`), with an ``ok`` mask for the
messages whose bytes do not have the expected layout (big-endian CDR, lengths that do not fit):
the caller hands those to rosbags' deserializer one by one.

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
from numpy.lib.stride_tricks import sliding_window_view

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
NAVSAT_DOUBLES = 12
#: sensor_msgs/msg/Imu after its Header: orientation (x, y, z, w), orientation_covariance[9],
#: angular_velocity (x, y, z), angular_velocity_covariance[9], linear_acceleration (x, y, z),
#: linear_acceleration_covariance[9]: 37 float64.
IMU_DOUBLES = 37
IMU_ANGULAR_VELOCITY = 4 + 9  # index of angular_velocity.x among the 37 doubles
IMU_LINEAR_ACCELERATION = 4 + 9 + 3 + 9


def cdr_align(pos: int, size: int) -> int:
    """Offset ``pos`` (into a CDR message) moved up to a multiple of ``size`` past the header."""
    return CDR_ENCAPSULATION + (-(-(pos - CDR_ENCAPSULATION) // size)) * size


# --- per batch ------------------------------------------------------------------------------------


def gather(buf: np.ndarray, offsets: np.ndarray, width: int) -> np.ndarray:
    """(N, width) bytes of ``buf`` from each offset (a copy); bytes past the end of ``buf`` read as
    zeros and negative offsets as offset 0 (the caller masks such rows as not ok).

    Rows of a sliding-window view are picked by one fancy index: a memcpy per row, 7x faster than
    an (N, width) index array."""
    offsets = np.maximum(np.asarray(offsets, np.int64), 0)
    if not len(offsets):
        return np.zeros((0, width), np.uint8)
    if int(offsets.max()) + width > len(buf):
        buf = np.concatenate([buf, np.zeros(width, np.uint8)])
        offsets = np.minimum(offsets, len(buf) - width)
    return sliding_window_view(buf, width)[offsets]


class HeaderBatch(NamedTuple):
    """The std_msgs/Header of N messages: stamps, where the next field starts, and a validity mask."""

    stamp_ns: np.ndarray  # (N,) int64; 0 = no stamp
    body: np.ndarray  # (N,) int64 absolute offset after frame_id
    ok: np.ndarray  # (N,) bool


def header_batch(buf: np.ndarray, starts: np.ndarray, lengths: np.ndarray, ros_version: int) -> HeaderBatch:
    """The Headers of N messages at ``buf[starts[i] : starts[i] + lengths[i]]``."""
    starts = np.asarray(starts, np.int64)
    ends = starts + np.asarray(lengths, np.int64)
    ok = lengths >= CDR_HEADER.size
    head = gather(buf, np.where(ok, starts, 0), CDR_HEADER.size)
    words = np.ascontiguousarray(head).view("<u4")  # (N, 4): encapsulation|seq, sec, nanosec, frame_id length
    strlen = words[:, 3].astype(np.int64)
    if ros_version == 2:
        ok &= words[:, 0] == CDR_LE_WORD
        sec = words[:, 1].view("<i4").astype(np.int64)
    else:
        sec = words[:, 1].astype(np.int64)
    body = starts + CDR_HEADER.size + strlen  # the ROS 1 header has the same size (seq for encapsulation)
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


class NavSatFixBatch(NamedTuple):
    """N sensor_msgs/msg/NavSatFix: stamps, status, (latitude, longitude, altitude, covariance[9])."""

    stamp_ns: np.ndarray  # (N,) int64
    status: np.ndarray  # (N,) int8
    values: np.ndarray  # (N, 12) float64
    covariance_type: np.ndarray  # (N,) uint8
    ok: np.ndarray  # (N,) bool


def navsatfix_batch(
    buf: np.ndarray, starts: np.ndarray, lengths: np.ndarray, ros_version: int
) -> NavSatFixBatch:
    """N ``sensor_msgs/msg/NavSatFix`` parsed at once: NavSatStatus (int8 status, uint16 service),
    then :data:`NAVSAT_TAIL` (aligned to 8 in CDR)."""
    starts = np.asarray(starts, np.int64)
    ends = starts + np.asarray(lengths, np.int64)
    header = header_batch(buf, starts, lengths, ros_version)
    status_at = header.body
    if ros_version == 2:
        tail_at = cdr_align_batch(cdr_align_batch(status_at + 1, starts, 2) + U16.size, starts, 8)
    else:
        tail_at = status_at + 1 + U16.size
    ok = header.ok & (tail_at + NAVSAT_TAIL.size <= ends)
    status = gather(buf, np.where(ok, status_at, 0), 1)[:, 0].view(np.int8)
    tail = gather(buf, np.where(ok, tail_at, 0), NAVSAT_TAIL.size)
    doubles = NAVSAT_DOUBLES * 8
    values = np.ascontiguousarray(tail[:, :doubles]).view("<f8").astype(np.float64)
    return NavSatFixBatch(header.stamp_ns, status, values, tail[:, doubles], ok)


class ImageBatch(NamedTuple):
    """N sensor_msgs/msg/CompressedImage: stamps, where each format string and data lie."""

    stamp_ns: np.ndarray  # (N,) int64
    format_at: np.ndarray  # (N,) int64 first byte of the format text
    format_len: np.ndarray  # (N,) int64 its length (without the NUL of CDR)
    data_at: np.ndarray  # (N,) int64
    data_len: np.ndarray  # (N,) int64
    ok: np.ndarray  # (N,) bool


def compressed_image_batch(
    buf: np.ndarray, starts: np.ndarray, lengths: np.ndarray, ros_version: int
) -> ImageBatch:
    """N ``sensor_msgs/msg/CompressedImage``: string format, uint8[] data (each a uint32 length,
    4-aligned in CDR); the bytes stay in ``buf`` (the caller slices them)."""
    starts = np.asarray(starts, np.int64)
    ends = starts + np.asarray(lengths, np.int64)
    header = header_batch(buf, starts, lengths, ros_version)
    cdr = ros_version == 2
    format_at = cdr_align_batch(header.body, starts, 4) if cdr else header.body
    ok = header.ok & (format_at + U32.size <= ends)
    format_len = _u32(buf, np.where(ok, format_at, 0))
    size_at = format_at + U32.size + format_len
    if cdr:
        size_at = cdr_align_batch(size_at, starts, 4)
    ok &= size_at + U32.size <= ends
    data_len = _u32(buf, np.where(ok, size_at, 0))
    data_at = size_at + U32.size
    ok &= data_at + data_len <= ends
    text_len = np.maximum(format_len - 1, 0) if cdr else format_len  # CDR strings carry their NUL
    return ImageBatch(header.stamp_ns, format_at + U32.size, text_len, data_at, data_len, ok)


def _u32(buf: np.ndarray, offsets: np.ndarray) -> np.ndarray:
    return gather(buf, offsets, U32.size).view("<u4")[:, 0].astype(np.int64)
