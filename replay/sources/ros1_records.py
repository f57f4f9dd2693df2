"""ROS 1 bag records (format 2.0, http://wiki.ros.org/Bags/Format/2.0): layouts and parsing.

A record is ``header length (uint32), header, data length (uint32), data``; a header is fields
``length (uint32), name=value`` in any order. :func:`header_fields` parses one; the MessageData
records of a chunk are read at once with numpy (:func:`message_spans`), or one after the other
(:func:`walk_chunk`); :func:`walk_holes` finds the records an index does not list.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from enum import IntEnum

import numpy as np

from replay.sources.cdr import gather

MAGIC = b"#ROSBAG V2.0\n"


class Op(IntEnum):
    """ROS 1 bag record kinds (the ``op`` header field)."""

    MESSAGE_DATA = 0x02
    BAG_HEADER = 0x03
    INDEX_DATA = 0x04
    CHUNK = 0x05
    CHUNK_INFO = 0x06
    CONNECTION = 0x07


U32 = struct.Struct("<I")
U64 = struct.Struct("<Q")
TIME = struct.Struct("<II")  # secs, nsecs
INDEX_ENTRY = np.dtype([("sec", "<u4"), ("nsec", "<u4"), ("offset", "<u4")])
CHUNK_INFO_ENTRY = np.dtype([("conn", "<u4"), ("count", "<u4")])
#: A MessageData header: the fields op (1 byte), conn (uint32) and time (8 bytes), each with its
#: uint32 length and "name=": 8 + 13 + 17 bytes.
MESSAGE_HEADER_SIZE = 38
#: Where the op field (``\x04\x00\x00\x00op=\x02``) can start within that header (any field order).
MESSAGE_OP_FIELD = b"\x04\x00\x00\x00op=\x02"
MESSAGE_OP_POSITIONS = (0, 13, 17, 30)
#: ... and the time field (``\x0d\x00\x00\x00time=`` and 8 bytes).
MESSAGE_TIME_FIELD = b"\x0d\x00\x00\x00time="
MESSAGE_TIME_POSITIONS = (0, 8, 13, 21)


class Malformed(ValueError):
    """A record that does not parse."""


def header_fields(blob: bytes) -> dict[str, bytes]:
    """A record header's fields (name -> raw value)."""
    fields: dict[str, bytes] = {}
    pos = 0
    while pos < len(blob):
        if pos + U32.size > len(blob):
            raise Malformed("header ends inside a field length")
        (size,) = U32.unpack_from(blob, pos)
        start, end = pos + U32.size, pos + U32.size + size
        if end > len(blob):
            raise Malformed("header field longer than its header")
        name, sep, value = blob[start:end].partition(b"=")
        if not sep:
            raise Malformed("header field without '='")
        fields[name.decode("latin-1")] = value
        pos = end
    return fields


def field_value(fields: dict[str, bytes], name: str, layout: struct.Struct) -> int:
    value = fields.get(name)
    if value is None or len(value) != layout.size:
        raise Malformed(f"header field {name!r} missing or of the wrong size")
    return int(layout.unpack(value)[0])


def time_value(fields: dict[str, bytes], name: str) -> int:
    value = fields.get(name)
    if value is None or len(value) != TIME.size:
        raise Malformed(f"header field {name!r} missing or of the wrong size")
    sec, nsec = TIME.unpack(value)
    return sec * 1_000_000_000 + nsec


def op_of(fields: dict[str, bytes]) -> int:
    value = fields.get("op")
    if value is None or len(value) != 1:
        raise Malformed("record without an op field")
    return value[0]


def message_spans(buf: np.ndarray, offsets: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """(log times, data starts, data lengths) of the MessageData records at ``offsets`` of a chunk
    (the times from the records' own headers), or None when any offset does not hold a whole
    MessageData record (then the chunk is walked)."""
    n = len(buf)
    if not len(offsets):
        return offsets, offsets, offsets
    head_size = U32.size + MESSAGE_HEADER_SIZE + U32.size
    if offsets.min() < 0 or offsets.max() + head_size > n:
        return None
    head = gather(buf, offsets, head_size)
    header_len = head[:, : U32.size].view("<u4")[:, 0]
    data_len = head[:, U32.size + MESSAGE_HEADER_SIZE :].view("<u4")[:, 0].astype(np.int64)
    fields = head[:, U32.size : U32.size + MESSAGE_HEADER_SIZE]
    is_message = _field_at(fields, MESSAGE_OP_FIELD, MESSAGE_OP_POSITIONS) >= 0
    time_at = _field_at(fields, MESSAGE_TIME_FIELD, MESSAGE_TIME_POSITIONS)
    starts = offsets + head_size
    valid = (header_len == MESSAGE_HEADER_SIZE) & is_message & (time_at >= 0) & (starts + data_len <= n)
    if not valid.all():
        return None
    value = time_at + len(MESSAGE_TIME_FIELD)
    words = gather(head.reshape(-1), np.arange(len(offsets)) * head_size + U32.size + value, TIME.size)
    sec_nsec = words.view("<u4").astype(np.int64)
    return sec_nsec[:, 0] * 1_000_000_000 + sec_nsec[:, 1], starts, data_len


def _field_at(fields: np.ndarray, pattern: bytes, positions: tuple[int, ...]) -> np.ndarray:
    """Per row, where in the header ``pattern`` (a field's length and name) starts, or -1.

    A bag's writer puts the fields in one order, so the position found in the first row is tried
    on every row at once first; only rows that differ try the others."""
    found = np.full(len(fields), -1, np.int64)
    if not len(fields):
        return found
    first_row = fields[0].tobytes()
    order = sorted(positions, key=lambda at: first_row[at : at + len(pattern)] != pattern)
    for at in order:
        todo = found < 0
        if not todo.any():
            break
        hit = np.ones(len(fields), bool)
        for begin in range(0, len(pattern), 8):  # compare 8 bytes at a time, as integers
            piece = pattern[begin : begin + 8]
            word = int.from_bytes(piece.ljust(8, b"\0"), "little")
            columns = np.zeros((len(fields), 8), np.uint8)
            columns[:, : len(piece)] = fields[:, at + begin : at + begin + len(piece)]
            hit &= columns.view("<u8")[:, 0] == word
        found[todo & hit] = at
    return found


@dataclass
class ChunkWalk:
    messages: dict[int, tuple[list[int], list[int], list[int]]]
    connections: list[tuple[dict[str, bytes], bytes]]
    damaged_at: int | None

    def arrays(self) -> dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]]:
        return {
            cid: (np.asarray(log, np.int64), np.asarray(starts, np.int64), np.asarray(lengths, np.int64))
            for cid, (log, starts, lengths) in self.messages.items()
        }


def walk_chunk(data: bytes, wanted: set[int] | None = None) -> ChunkWalk:
    """Every record of a decompressed chunk, in order, up to its end or the first damaged record."""
    messages: dict[int, tuple[list[int], list[int], list[int]]] = {}
    connections: list[tuple[dict[str, bytes], bytes]] = []
    n = len(data)
    pos = 0
    damaged: int | None = None
    while pos < n:
        if pos + U32.size > n:
            damaged = pos
            break
        (header_len,) = U32.unpack_from(data, pos)
        data_len_at = pos + U32.size + header_len
        if data_len_at + U32.size > n:
            damaged = pos
            break
        (data_len,) = U32.unpack_from(data, data_len_at)
        start = data_len_at + U32.size
        end = start + data_len
        if end > n:
            damaged = pos
            break
        try:
            fields = header_fields(data[pos + U32.size : data_len_at])
            op = op_of(fields)
            if op == Op.MESSAGE_DATA:
                conn = field_value(fields, "conn", U32)
                if wanted is None or conn in wanted:
                    found = messages.setdefault(conn, ([], [], []))
                    found[0].append(time_value(fields, "time"))
                    found[1].append(start)
                    found[2].append(data_len)
            elif op == Op.CONNECTION:
                connections.append((fields, data[start:end]))
        except Malformed:
            damaged = pos
            break
        pos = end
    return ChunkWalk(messages, connections, damaged)


def walk_holes(data: bytes, offsets: np.ndarray) -> ChunkWalk:
    """The records of a chunk that its IndexData does not list (its connections): the messages at
    ``offsets`` are stepped over with numpy, the rest walked. A bad offset walks the whole chunk."""
    buf = np.frombuffer(data, np.uint8)
    order = np.sort(np.asarray(offsets, np.int64))
    n = len(buf)
    if not len(order) or order[0] < 0 or order[-1] + 2 * U32.size > n:
        return walk_chunk(data)
    header_len = _u32_at(buf, order)
    data_len_at = order + U32.size + header_len
    if (data_len_at + U32.size > n).any():
        return walk_chunk(data)
    ends = data_len_at + U32.size + _u32_at(buf, data_len_at)
    if (ends > n).any() or (ends[:-1] > order[1:]).any():
        return walk_chunk(data)
    holes = [(0, int(order[0]))] if order[0] > 0 else []
    gaps = np.flatnonzero(ends[:-1] != order[1:])
    holes += [(int(ends[i]), int(order[i + 1])) for i in gaps.tolist()]
    if ends[-1] < n:
        holes.append((int(ends[-1]), n))
    walk = ChunkWalk({}, [], None)
    for begin, end in holes:
        part = walk_chunk(data[begin:end])
        walk.connections.extend(part.connections)
        if part.damaged_at is not None and walk.damaged_at is None:
            walk.damaged_at = begin + part.damaged_at
    return walk


def _u32_at(buf: np.ndarray, offsets: np.ndarray) -> np.ndarray:
    return (
        np.ascontiguousarray(buf[offsets[:, None] + np.arange(U32.size)]).view("<u4")[:, 0].astype(np.int64)
    )
