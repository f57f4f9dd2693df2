"""The ROS wire format of ``can_msgs/msg/Frame`` (kept here, unchanged, until it moves to replay.sources).

:func:`parse_can_buffer`, :func:`serialize_can_cdr`, ... are how :mod:`replay.sources` reads and
:mod:`replay.drive_writer` writes ``can_msgs/msg/Frame`` in bulk, without rosbags' generic
per-message (de)serializer. They are re-exported by :mod:`replay.can`.
"""

from __future__ import annotations

import struct

import numpy as np

CAN_TYPE = "can_msgs/msg/Frame"

# --- the ROS wire format of can_msgs/msg/Frame -------------------------------------------------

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
_CDR_LE_HEADER = b"\x00\x01\x00\x00"
_CDR_LE_WORD = int(np.frombuffer(_CDR_LE_HEADER, "<u4")[0])


def serialize_can_cdr(
    t_ns: np.ndarray, can_id: np.ndarray, data: np.ndarray, is_extended: np.ndarray, dlc: np.ndarray
) -> np.ndarray:
    """CDR bytes of N frames (empty frame_id) as an (N,) structured array; ``.tobytes()`` per row."""
    n = len(t_ns)
    out = np.zeros(n, dtype=CAN_CDR_EMPTY_ID)
    out["encap"] = np.frombuffer(_CDR_LE_HEADER, "<u4")[0]
    sec, nanosec = np.divmod(np.asarray(t_ns, dtype=np.int64), 1_000_000_000)
    out["sec"] = sec
    out["nanosec"] = nanosec
    out["frame_id_len"] = 1
    out["id"] = can_id
    out["is_extended"] = is_extended
    out["dlc"] = dlc
    out["data"] = data
    return out


#: ROS 1 serialization of can_msgs/Frame: Header(seq u32, stamp secs/nsecs u32, frame_id string)
#: then id, is_rtr, is_extended, is_error, dlc, data[8]; no alignment.
_ROS1_CAN = struct.Struct("<IIII")
_ROS1_CAN_TAIL = struct.Struct("<IBBBB8s")


def serialize_can_ros1(t_ns: int, can_id: int, data: bytes, is_extended: bool, dlc: int) -> bytes:
    sec, nanosec = divmod(t_ns, 1_000_000_000)
    return _ROS1_CAN.pack(0, sec, nanosec, 0) + _ROS1_CAN_TAIL.pack(
        can_id, 0, int(is_extended), 0, dlc, data.ljust(8, b"\0")
    )


def parse_can_frames(raws: list[bytes], log_times: list[int], ros_version: int) -> dict[str, np.ndarray]:
    """Parse N serialized can_msgs/msg/Frame messages at once (see :func:`parse_can_buffer`)."""
    n = len(raws)
    lengths = np.fromiter(map(len, raws), dtype=np.int64, count=n)
    starts = np.zeros(n, dtype=np.int64)
    np.cumsum(lengths[:-1], out=starts[1:])
    buf = np.frombuffer(b"".join(raws), dtype=np.uint8)
    return parse_can_buffer(buf, starts, lengths, np.asarray(log_times, np.int64), ros_version)


def parse_can_buffer(
    buf: np.ndarray, starts: np.ndarray, lengths: np.ndarray, log_times: np.ndarray, ros_version: int
) -> dict[str, np.ndarray]:
    """Parse N serialized can_msgs/msg/Frame messages lying at ``buf[starts[i]:starts[i]+lengths[i]]``.

    Returns arrays ``t_ns`` (header stamp, else log time), ``can_id``, ``is_extended``, ``dlc``,
    ``data`` (N, 8) and ``ok`` (False where the bytes did not have the expected layout; the caller
    deserializes those one by one). The common case (CDR, empty frame_id, 36 bytes) is one gather
    viewed through a structured dtype; otherwise the fields are gathered at per-message offsets
    computed from each frame_id length.
    """
    n = len(starts)
    size = CAN_CDR_EMPTY_ID.itemsize
    if ros_version == 2 and n and (lengths == size).all():
        if starts[-1] - starts[0] == (n - 1) * size:  # contiguous: a view, no copy
            rows = buf[starts[0] : starts[0] + n * size].view(CAN_CDR_EMPTY_ID)
        else:
            rows = buf[starts[:, None] + np.arange(size)].reshape(-1).view(CAN_CDR_EMPTY_ID)
        ok = (rows["encap"] == _CDR_LE_WORD) & (rows["frame_id_len"] == 1)
        if ok.all():
            columns = (
                rows["sec"],
                rows["nanosec"],
                rows["id"],
                rows["is_extended"],
                rows["dlc"],
                rows["data"],
            )
            return _frames_result(*columns, log_times, ok)
    ok = lengths >= 16
    safe = np.where(ok, starts, 0)

    def gather(offsets: np.ndarray, width: int) -> np.ndarray:
        if not len(buf):
            return np.zeros((n, width), np.uint8)
        return buf[np.minimum(offsets[:, None] + np.arange(width), len(buf) - 1)]

    head = gather(safe, 16)
    words = np.ascontiguousarray(head).view("<u4")  # (N, 4): encap|seq, sec, nanosec, frame_id length
    strlen = words[:, 3].astype(np.int64)
    if ros_version == 2:
        ok &= (head[:, 0] == 0) & (head[:, 1] == 1)  # CDR little-endian only; others fall back
        body = safe + 4 + ((12 + strlen + 3) & ~3)
    else:
        body = safe + 16 + strlen
    ok &= body + 16 <= starts + lengths
    fields = gather(np.where(ok, body, 0), 16)
    can_id = np.ascontiguousarray(fields[:, :4]).view("<u4")[:, 0]
    sec = words[:, 1].view("<i4")
    return _frames_result(
        sec, words[:, 2], can_id, fields[:, 5], fields[:, 7], fields[:, 8:16], log_times, ok
    )


def _frames_result(
    sec: np.ndarray,
    nanosec: np.ndarray,
    can_id: np.ndarray,
    is_extended: np.ndarray,
    dlc: np.ndarray,
    data: np.ndarray,
    log_times: np.ndarray,
    ok: np.ndarray,
) -> dict[str, np.ndarray]:
    stamp = sec.astype(np.int64) * 1_000_000_000 + nanosec.astype(np.int64)
    log = np.asarray(log_times, dtype=np.int64)
    return {
        "t_ns": np.where(stamp != 0, stamp, log),
        "can_id": can_id.astype(np.uint32),
        "is_extended": is_extended.astype(bool),
        "dlc": dlc.astype(np.uint8),
        "data": np.ascontiguousarray(data, dtype=np.uint8),
        "ok": ok,
    }
