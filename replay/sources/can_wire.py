"""The ROS wire format of raw CAN frames, read and written in bulk with numpy.

Two message types carry raw frames (role ``can``):

* ``can_msgs/msg/Frame`` (ROS 1 and ROS 2): ``header, uint32 id, bool is_rtr, bool is_extended,
  bool is_error, uint8 dlc, uint8[8] data``: classic CAN, 8 data bytes;
* ``ros2_socketcan_msgs/msg/FdFrame`` (ROS 2, autowarefoundation/ros2_socketcan): ``header,
  uint32 id, bool is_extended, bool is_error, uint8 len, uint8[<=64] data``: CAN FD, up to 64
  bytes (no remote frames in CAN FD).

:func:`parse_can_buffer` / :func:`parse_can_fd_buffer` read N messages lying in one buffer (a
decompressed chunk) into arrays: no per-frame Python. :func:`serialize_can_cdr` and friends are
what :class:`replay.drive_writer.DriveWriter` writes. Offsets are named by the layouts below.
"""

from __future__ import annotations

import struct

import numpy as np

from replay.sources.cdr import CDR_LE_WORD, cdr_align_batch, gather, header_batch

CAN_TYPE = "can_msgs/msg/Frame"
CAN_FD_TYPE = "ros2_socketcan_msgs/msg/FdFrame"
CLASSIC_BYTES = 8
FD_BYTES = 64

#: Message definitions (not in rosbags' shipped stores); the same text for ROS 1 and ROS 2.
CAN_FRAME_MSG = """\
std_msgs/Header header
uint32 id
bool is_rtr
bool is_extended
bool is_error
uint8 dlc
uint8[8] data
"""
CAN_FD_FRAME_MSG = """\
std_msgs/Header header
uint32 id
bool is_extended
bool is_error
uint8 len
uint8[<=64] data
"""
#: ROS 1 has no bounded sequences; the wire format of ``uint8[]`` is the same (uint32 count, bytes).
CAN_FD_FRAME_MSG_ROS1 = CAN_FD_FRAME_MSG.replace("uint8[<=64]", "uint8[]")

#: CDR (little-endian) of a can_msgs/msg/Frame with an empty frame_id: encapsulation header,
#: stamp sec/nanosec, frame_id length 1 + NUL + 3 pad bytes, id, is_rtr, is_extended, is_error, dlc,
#: data[8]. Offsets in CDR are aligned relative to the byte after the 4-byte encapsulation header.
CAN_CDR_EMPTY_ID = np.dtype(
    [
        ("encap", "<u4"),
        ("sec", "<i4"),
        ("nanosec", "<u4"),
        ("frame_id_len", "<u4"),
        ("frame_id", "u1", (4,)),
        ("id", "<u4"),
        ("is_rtr", "u1"),
        ("is_extended", "u1"),
        ("is_error", "u1"),
        ("dlc", "u1"),
        ("data", "u1", (8,)),
    ]
)
#: The fields of can_msgs/msg/Frame after the Header (4-aligned in CDR, unaligned in ROS 1).
CAN_FRAME_BODY = np.dtype(
    [
        ("id", "<u4"),
        ("is_rtr", "u1"),
        ("is_extended", "u1"),
        ("is_error", "u1"),
        ("dlc", "u1"),
        ("data", "u1", (8,)),
    ]
)
#: ros2_socketcan_msgs/msg/FdFrame after the Header, up to the data count: CDR pads one byte so
#: the uint32 count is 4-aligned; ROS 1 does not.
FD_FRAME_BODY_CDR = np.dtype(
    [("id", "<u4"), ("is_extended", "u1"), ("is_error", "u1"), ("len", "u1"), ("pad", "u1"), ("count", "<u4")]
)
FD_FRAME_BODY_ROS1 = np.dtype(
    [("id", "<u4"), ("is_extended", "u1"), ("is_error", "u1"), ("len", "u1"), ("count", "<u4")]
)
_CDR_LE_HEADER = b"\x00\x01\x00\x00"
#: ROS 1 std_msgs/Header with an empty frame_id: seq, secs, nsecs, frame_id length.
_ROS1_HEADER = struct.Struct("<IIII")
_ROS1_CAN_BODY = struct.Struct("<IBBBB8s")  # id, is_rtr, is_extended, is_error, dlc, data
_CDR_HEADER_EMPTY_ID = struct.Struct("<4siII4s")  # encapsulation, sec, nanosec, len 1, NUL + pad
_CDR_FD_BODY = struct.Struct("<IBBBxI")  # id, is_extended, is_error, len, (pad), data count
_ROS1_FD_BODY = struct.Struct("<IBBBI")

CanFrames = dict[str, np.ndarray]
"""Parsed frames: ``t_ns`` (header stamp, else log time), ``stamp_ns`` (0 = none), ``log_ns``,
``can_id``, ``is_extended``, ``dlc``, ``data`` (N, 8) or (N, 64), ``is_rtr``, ``is_error`` and ``ok``
(False where the bytes did not have the expected layout: the caller deserializes those one by one)."""


# --- writing --------------------------------------------------------------------------------------


def serialize_can_cdr(
    t_ns: np.ndarray,
    can_id: np.ndarray,
    data: np.ndarray,
    is_extended: np.ndarray,
    dlc: np.ndarray,
    is_rtr: np.ndarray | None = None,
    is_error: np.ndarray | None = None,
) -> np.ndarray:
    """CDR bytes of N classic frames (empty frame_id) as an (N,) structured array; ``.tobytes()`` per row."""
    n = len(t_ns)
    out = np.zeros(n, dtype=CAN_CDR_EMPTY_ID)
    out["encap"] = CDR_LE_WORD
    sec, nanosec = np.divmod(np.asarray(t_ns, dtype=np.int64), 1_000_000_000)
    out["sec"] = sec
    out["nanosec"] = nanosec
    out["frame_id_len"] = 1
    out["id"] = can_id
    out["is_extended"] = is_extended
    out["dlc"] = dlc
    out["data"] = data
    if is_rtr is not None:
        out["is_rtr"] = is_rtr
    if is_error is not None:
        out["is_error"] = is_error
    return out


def serialize_can_ros1(
    t_ns: int,
    can_id: int,
    data: bytes,
    is_extended: bool,
    dlc: int,
    is_rtr: bool = False,
    is_error: bool = False,
) -> bytes:
    """ROS 1 bytes of one classic frame (empty frame_id)."""
    sec, nanosec = divmod(t_ns, 1_000_000_000)
    body = _ROS1_CAN_BODY.pack(
        can_id, int(is_rtr), int(is_extended), int(is_error), dlc, data.ljust(8, b"\0")
    )
    return _ROS1_HEADER.pack(0, sec, nanosec, 0) + body


def serialize_can_fd(
    t_ns: int, can_id: int, data: bytes, is_extended: bool, is_error: bool, ros_version: int
) -> bytes:
    """CDR (ROS 2) or ROS 1 bytes of one ``ros2_socketcan_msgs/msg/FdFrame`` (empty frame_id)."""
    if len(data) > FD_BYTES:
        raise ValueError(f"CAN FD data longer than {FD_BYTES} bytes: {len(data)}")
    sec, nanosec = divmod(t_ns, 1_000_000_000)
    flags = (int(is_extended), int(is_error), len(data))
    if ros_version == 1:
        return _ROS1_HEADER.pack(0, sec, nanosec, 0) + _ROS1_FD_BODY.pack(can_id, *flags, len(data)) + data
    header = _CDR_HEADER_EMPTY_ID.pack(_CDR_LE_HEADER, sec, nanosec, 1, b"")
    return header + _CDR_FD_BODY.pack(can_id, *flags, len(data)) + data


# --- reading --------------------------------------------------------------------------------------


def parse_can_frames(raws: list[bytes], log_times: list[int], ros_version: int) -> CanFrames:
    """Parse N serialized can_msgs/msg/Frame messages at once (see :func:`parse_can_buffer`)."""
    buf, starts, lengths = pack_messages(raws)
    return parse_can_buffer(buf, starts, lengths, np.asarray(log_times, np.int64), ros_version)


def pack_messages(raws: list[bytes]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """N messages joined into one buffer: (buffer, starts, lengths)."""
    n = len(raws)
    lengths = np.fromiter(map(len, raws), dtype=np.int64, count=n)
    starts = np.zeros(n, dtype=np.int64)
    np.cumsum(lengths[:-1], out=starts[1:])
    return np.frombuffer(b"".join(raws), dtype=np.uint8), starts, lengths


def parse_can_buffer(
    buf: np.ndarray, starts: np.ndarray, lengths: np.ndarray, log_times: np.ndarray, ros_version: int
) -> CanFrames:
    """Parse N serialized can_msgs/msg/Frame messages lying at ``buf[starts[i]:starts[i]+lengths[i]]``.

    The common case (CDR, empty frame_id, 36 bytes) is one gather viewed through
    :data:`CAN_CDR_EMPTY_ID`; otherwise the fields are gathered at per-message offsets computed from
    each frame_id length.
    """
    starts = np.asarray(starts, np.int64)
    lengths = np.asarray(lengths, np.int64)
    n = len(starts)
    size = CAN_CDR_EMPTY_ID.itemsize
    if ros_version == 2 and n and (lengths == size).all():
        if starts[-1] - starts[0] == (n - 1) * size:  # contiguous: a view, no copy
            rows = buf[starts[0] : starts[0] + n * size].view(CAN_CDR_EMPTY_ID)
        else:
            rows = gather(buf, starts, size).reshape(-1).view(CAN_CDR_EMPTY_ID)
        ok = (rows["encap"] == CDR_LE_WORD) & (rows["frame_id_len"] == 1)
        if ok.all():
            stamp = rows["sec"].astype(np.int64) * 1_000_000_000 + rows["nanosec"].astype(np.int64)
            return _frames(stamp, rows, log_times, ok)
    header = header_batch(buf, starts, lengths, ros_version)
    body = header.body
    if ros_version == 2:
        body = cdr_align_batch(body, starts, 4)
    ok = header.ok & (body + CAN_FRAME_BODY.itemsize <= starts + lengths)
    fields = np.ascontiguousarray(gather(buf, np.where(ok, body, 0), CAN_FRAME_BODY.itemsize))
    rows = fields.reshape(-1).view(CAN_FRAME_BODY)
    return _frames(header.stamp_ns, rows, log_times, ok)


def parse_can_fd_buffer(
    buf: np.ndarray, starts: np.ndarray, lengths: np.ndarray, log_times: np.ndarray, ros_version: int
) -> CanFrames:
    """Parse N ``ros2_socketcan_msgs/msg/FdFrame`` messages: ``data`` is (N, 64), zero past ``dlc``.

    ``dlc`` is the smaller of the ``len`` field and the data count; a count above 64 is not ok.
    """
    starts = np.asarray(starts, np.int64)
    lengths = np.asarray(lengths, np.int64)
    header = header_batch(buf, starts, lengths, ros_version)
    layout = FD_FRAME_BODY_CDR if ros_version == 2 else FD_FRAME_BODY_ROS1
    body = header.body
    if ros_version == 2:
        body = cdr_align_batch(body, starts, 4)
    ok = header.ok & (body + layout.itemsize <= starts + lengths)
    rows = np.ascontiguousarray(gather(buf, np.where(ok, body, 0), layout.itemsize)).reshape(-1).view(layout)
    count = rows["count"].astype(np.int64)
    data_start = body + layout.itemsize
    ok &= (count <= FD_BYTES) & (data_start + count <= starts + lengths)
    data = gather(buf, np.where(ok, data_start, 0), FD_BYTES)
    dlc = np.minimum(rows["len"].astype(np.int64), np.where(ok, count, 0))
    data = np.where(np.arange(FD_BYTES) < dlc[:, None], data, 0).astype(np.uint8)
    return {
        "t_ns": np.where(header.stamp_ns != 0, header.stamp_ns, np.asarray(log_times, np.int64)),
        "stamp_ns": header.stamp_ns,
        "log_ns": np.asarray(log_times, np.int64),
        "can_id": rows["id"].astype(np.uint32),
        "is_extended": rows["is_extended"].astype(bool),
        "dlc": dlc.astype(np.uint8),
        "data": data,
        "is_rtr": np.zeros(len(starts), bool),
        "is_error": rows["is_error"].astype(bool),
        "ok": ok,
    }


def _frames(stamp: np.ndarray, rows: np.ndarray, log_times: np.ndarray, ok: np.ndarray) -> CanFrames:
    """Columns of classic frames from a structured view holding id, flags, dlc and data."""
    log = np.asarray(log_times, dtype=np.int64)
    return {
        "t_ns": np.where(stamp != 0, stamp, log),
        "stamp_ns": np.asarray(stamp, np.int64),
        "log_ns": log,
        "can_id": rows["id"].astype(np.uint32),
        "is_extended": rows["is_extended"].astype(bool),
        "dlc": np.minimum(rows["dlc"], CLASSIC_BYTES).astype(np.uint8),
        "data": np.ascontiguousarray(rows["data"], dtype=np.uint8),
        "is_rtr": rows["is_rtr"].astype(bool),
        "is_error": rows["is_error"].astype(bool),
        "ok": ok,
    }
