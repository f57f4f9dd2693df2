"""ROS 1 bags (format 2.0), read chunk by chunk with numpy, without rosbags' per-message reader.

Layout (http://wiki.ros.org/Bags/Format/2.0): the line ``#ROSBAG V2.0``, then records
``header length (uint32), header, data length (uint32), data``; a header is fields
``length (uint32), name=value``, in any order, ``op`` giving the record's kind. A bag is a
BagHeader (``index_pos``, ``conn_count``, ``chunk_count``; padded to 4 KiB), Chunks (``compression``
none/bz2/lz4, ``size``: their data is MessageData and Connection records), each followed by one
IndexData per connection in it (``ver`` 1, ``conn``, ``count``; data: ``count`` x (time, offset in
the uncompressed chunk)), and at ``index_pos`` the Connection records and one ChunkInfo per chunk
(``ver`` 1, ``chunk_pos``, ``start_time``, ``end_time``, ``count``; data: ``count`` x (conn, messages)).

Indexed reading: the ChunkInfos give each chunk's position and time range; a chunk holding no
selected connection is skipped without decompressing it; the IndexData after a chunk gives every
message's offset, and numpy gathers their headers and data (a MessageData header is always
``op``, ``conn`` and ``time``: 38 bytes). A bag whose ``index_pos`` is 0 or damaged (a recording
that was cut: rosbag writes the index last) is scanned: chunks and their IndexData are found
record by record, connections inside the chunks, and the chunk the file ends in is read as far
as it decompresses.
"""

from __future__ import annotations

import logging
import os
import struct
from collections.abc import Iterator
from dataclasses import dataclass, field
from enum import IntEnum
from pathlib import Path
from typing import BinaryIO

import numpy as np

from replay.sources.blocks import Block, ContainerError, Messages, ReadStats, Window, merge_blocks, read_at
from replay.sources.cdr import gather
from replay.sources.compression import CorruptData, decompress, decompress_prefix
from replay.sources.names import normalize_msgtype

logger = logging.getLogger(__name__)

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
#: Chunks that claim to decompress to more than this are corrupt.
MAX_CHUNK_BYTES = 1 << 30
MAX_HEADER_BYTES = 1 << 20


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


def _field(fields: dict[str, bytes], name: str, layout: struct.Struct) -> int:
    value = fields.get(name)
    if value is None or len(value) != layout.size:
        raise Malformed(f"header field {name!r} missing or of the wrong size")
    return int(layout.unpack(value)[0])


def _time(fields: dict[str, bytes], name: str) -> int:
    value = fields.get(name)
    if value is None or len(value) != TIME.size:
        raise Malformed(f"header field {name!r} missing or of the wrong size")
    sec, nsec = TIME.unpack(value)
    return sec * 1_000_000_000 + nsec


def _op(fields: dict[str, bytes]) -> int:
    value = fields.get("op")
    if value is None or len(value) != 1:
        raise Malformed("record without an op field")
    return value[0]


@dataclass(frozen=True, slots=True)
class Connection:
    id: int
    topic: str
    msgtype: str  # ROS 2 spelling (pkg/msg/Name)


@dataclass(slots=True)
class ChunkRef:
    """One chunk: where its data is, its time range, and where its IndexData records are."""

    pos: int  # file offset of the Chunk record
    start_ns: int
    compression: str = "none"
    size: int = 0  # uncompressed
    data_pos: int = 0
    data_len: int = 0
    #: conn -> (log times, record offsets in the uncompressed chunk), from the IndexData
    index: dict[int, tuple[np.ndarray, np.ndarray]] | None = None
    counts: dict[int, int] = field(default_factory=dict)  # from the ChunkInfo
    complete: bool = True  # False: the file ends inside this chunk
    unreadable: bool = False
    #: messages found by walking the chunk at open: conn -> (log, starts, lengths)
    walked: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] | None = None


class Ros1Bag:
    """An open ROS 1 bag: connections, time range, messages in blocks (see the module docstring)."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.files: tuple[Path, ...] = (path,)
        self.stats = ReadStats()
        self.connections: dict[int, Connection] = {}
        self.start_ns = 0
        self.end_ns = 0
        self._chunks: list[ChunkRef] = []
        self._declared: dict[int, int] | None = None
        self._last_ns = 0  # the latest log time the index (or the scan) knows of
        try:
            self._file: BinaryIO = path.open("rb")
        except OSError as err:
            raise ContainerError(f"cannot read: {err.strerror}") from err
        try:
            self._open()
        except BaseException:
            self._file.close()
            raise

    @property
    def topics(self) -> dict[str, str]:
        return {c.topic: c.msgtype for c in self.connections.values()}

    def ros_version(self, topic: str) -> int:
        return 1

    def close(self) -> None:
        self._file.close()

    def expected(self, topics: set[str]) -> int | None:
        if self._declared is None:
            return None
        ids = {cid for cid, c in self.connections.items() if c.topic in topics}
        return sum(n for cid, n in self._declared.items() if cid in ids)

    # --- records ------------------------------------------------------------------------------

    def _record(self, pos: int) -> tuple[dict[str, bytes], int, int, int]:
        """(header fields, data position, data length, end) of the record at ``pos``; the data
        length may exceed the file (the caller checks ``end``)."""
        head = read_at(self._file, pos, U32.size)
        if len(head) < U32.size:
            raise Malformed("file ends inside a record")
        (header_len,) = U32.unpack(head)
        if header_len > MAX_HEADER_BYTES:
            raise Malformed(f"record header of {header_len:,} bytes")
        blob = read_at(self._file, pos + U32.size, header_len + U32.size)
        if len(blob) < header_len + U32.size:
            raise Malformed("file ends inside a record header")
        fields = header_fields(blob[:header_len])
        (data_len,) = U32.unpack_from(blob, header_len)
        data_pos = pos + U32.size + header_len + U32.size
        return fields, data_pos, data_len, data_pos + data_len

    # --- opening ------------------------------------------------------------------------------

    def _open(self) -> None:
        self._size = os.fstat(self._file.fileno()).st_size
        if read_at(self._file, 0, len(MAGIC)) != MAGIC:
            raise ContainerError("not a ROS 1 bag of format 2.0")
        try:
            fields, _, _, end = self._record(len(MAGIC))
            if _op(fields) != Op.BAG_HEADER:
                raise Malformed("first record is not the bag header")
            index_pos = _field(fields, "index_pos", U64)
            conn_count = _field(fields, "conn_count", U32)
            chunk_count = _field(fields, "chunk_count", U32)
        except Malformed as err:
            raise ContainerError(f"damaged bag header ({err})") from err
        self._data_start = end
        reason = self._read_index(index_pos, conn_count, chunk_count)
        if reason:
            self.stats.scan = reason
            self.stats.damaged_index = True
            self.connections.clear()
            self._chunks = []
            self._scan()
            if index_pos >= self._size and self.stats.cut_at is None:  # the index was cut off
                self.stats.cut_at = self._size
        times = [c.start_ns for c in self._chunks if c.start_ns]
        if times:
            self.start_ns = min(times)
            self.end_ns = max(self._last_ns, self.start_ns)
        if not self.connections and self.stats.cut_at is not None:
            raise ContainerError(f"cut at byte {self.stats.cut_at:,} before any complete connection")

    def _read_index(self, index_pos: int, conn_count: int, chunk_count: int) -> str:
        """Connections and ChunkInfos at ``index_pos``; returns why they cannot be used ("" if they can)."""
        if index_pos == 0:
            return "no index (the recording was not closed)"
        if not self._data_start <= index_pos < self._size:
            return f"index position {index_pos:,} outside the file"
        pos = index_pos
        chunks: list[ChunkRef] = []
        ends: list[int] = []
        declared: dict[int, int] = {}
        try:
            for _ in range(conn_count):
                fields, data_pos, data_len, pos = self._record(pos)
                if _op(fields) != Op.CONNECTION or pos > self._size:
                    raise Malformed("expected a connection record")
                connection = self._connection(fields, read_at(self._file, data_pos, data_len))
                self.connections[connection.id] = connection
            for _ in range(chunk_count):
                fields, data_pos, data_len, pos = self._record(pos)
                if _op(fields) != Op.CHUNK_INFO or _field(fields, "ver", U32) != 1 or pos > self._size:
                    raise Malformed("expected a chunk info record")
                entries = np.frombuffer(read_at(self._file, data_pos, data_len), CHUNK_INFO_ENTRY)
                chunk_pos = _field(fields, "chunk_pos", U64)
                if not self._data_start <= chunk_pos < index_pos:
                    raise Malformed(f"chunk position {chunk_pos:,} outside the data")
                counts = dict(zip(entries["conn"].tolist(), entries["count"].tolist(), strict=True))
                for cid, n in counts.items():
                    declared[cid] = declared.get(cid, 0) + n
                chunks.append(ChunkRef(chunk_pos, _time(fields, "start_time"), counts=counts))
                ends.append(_time(fields, "end_time"))
        except (Malformed, ValueError) as err:
            return f"damaged index ({err})"
        self._chunks = chunks
        self._last_ns = max(ends, default=0)
        self._declared = declared
        return ""

    def _connection(self, fields: dict[str, bytes], data: bytes) -> Connection:
        conn = _field(fields, "conn", U32)
        details = header_fields(data)
        try:
            topic = fields["topic"].decode()
            msgtype = details["type"].decode()
        except (KeyError, UnicodeDecodeError) as err:
            raise Malformed(f"connection record without topic or type ({err})") from err
        return Connection(conn, topic, normalize_msgtype(msgtype))

    def _scan(self) -> None:
        """Walk the records after the bag header: chunks, their IndexData, connections."""
        pos = self._data_start
        last: ChunkRef | None = None
        while pos < self._size:
            try:
                fields, data_pos, data_len, end = self._record(pos)
                op = _op(fields)
            except Malformed as err:
                self.stats.cut_at = pos
                if pos + U32.size <= self._size and "file ends" not in str(err):
                    self.stats.notes.append(f"damaged record at byte {pos:,} ({err}): read up to it")
                break
            if end > self._size:
                if op == Op.CHUNK:
                    self._add_chunk(fields, pos, data_pos, self._size - data_pos, complete=False)
                self.stats.cut_at = pos
                break
            try:
                if op == Op.CHUNK:
                    last = self._add_chunk(fields, pos, data_pos, data_len, complete=True)
                elif op == Op.INDEX_DATA and last is not None:
                    self._add_index(last, fields, read_at(self._file, data_pos, data_len))
                elif op == Op.CONNECTION:
                    connection = self._connection(fields, read_at(self._file, data_pos, data_len))
                    self.connections[connection.id] = connection
            except Malformed as err:
                self.stats.notes.append(f"damaged record at byte {pos:,} ({err}): skipped")
            pos = end
        for chunk in self._chunks:
            self._walk_at_open(chunk)

    def _add_chunk(
        self, fields: dict[str, bytes], pos: int, data_pos: int, data_len: int, complete: bool
    ) -> ChunkRef:
        compression = fields.get("compression", b"").decode("latin-1")
        size = _field(fields, "size", U32)
        chunk = ChunkRef(pos, 0, compression, size, data_pos, data_len, complete=complete)
        self._chunks.append(chunk)
        return chunk

    @staticmethod
    def _add_index(chunk: ChunkRef, fields: dict[str, bytes], data: bytes) -> None:
        if _field(fields, "ver", U32) != 1:
            raise Malformed("index data of an unknown version")
        conn = _field(fields, "conn", U32)
        if len(data) % INDEX_ENTRY.itemsize:
            raise Malformed("index data with a partial entry")
        entries = np.frombuffer(data, INDEX_ENTRY)
        log = entries["sec"].astype(np.int64) * 1_000_000_000 + entries["nsec"].astype(np.int64)
        if chunk.index is None:
            chunk.index = {}
        chunk.index[conn] = (log, entries["offset"].astype(np.int64))

    def _walk_at_open(self, chunk: ChunkRef) -> None:
        """Decompress a chunk found by the scan: its connections, its time range, and (without
        IndexData) its messages, kept so reading need not walk it again."""
        data = self._chunk_data(chunk)
        if data is None:
            chunk.unreadable = True
            return
        offsets = [] if chunk.index is None or not chunk.complete else [o for _, o in chunk.index.values()]
        walk = walk_holes(data, np.concatenate(offsets)) if offsets else walk_chunk(data)
        for fields, blob in walk.connections:
            try:
                connection = self._connection(fields, blob)
            except Malformed:
                continue
            self.connections.setdefault(connection.id, connection)
        if not offsets:
            chunk.index = None
            chunk.walked = walk.arrays()
            if walk.damaged_at is not None and chunk.complete:
                self.stats.corrupt(f"chunk at byte {chunk.pos:,}", f"damaged at its byte {walk.damaged_at:,}")
        logs = [a[0] for a in (chunk.walked or {}).values()] + [a[0] for a in (chunk.index or {}).values()]
        if logs:
            times = np.concatenate(logs)
            if len(times):
                chunk.start_ns = int(times.min())
                self._last_ns = max(self._last_ns, int(times.max()))

    # --- reading ------------------------------------------------------------------------------

    def windows(self, topics: set[str]) -> Iterator[Window]:
        """The messages of ``topics`` in log-time order (see :func:`merge_blocks`)."""
        return merge_blocks(self.blocks(topics))

    def blocks(self, topics: set[str]) -> list[Block]:
        wanted = {cid: c.topic for cid, c in self.connections.items() if c.topic in topics}
        return [Block(c.start_ns, _ChunkLoader(self, c, wanted)) for c in self._chunks]

    def _chunk_data(self, chunk: ChunkRef) -> bytes | None:
        where = f"chunk at byte {chunk.pos:,}"
        if chunk.data_len == 0 and chunk.size == 0 and not self._locate(chunk):
            return None
        if not 0 <= chunk.size <= MAX_CHUNK_BYTES:
            self.stats.corrupt(where, f"declares {chunk.size:,} bytes")
            return None
        raw = read_at(self._file, chunk.data_pos, chunk.data_len)
        if not chunk.complete:
            return decompress_prefix(raw, chunk.compression, chunk.size)
        try:
            return decompress(raw, chunk.compression, chunk.size)
        except CorruptData as err:
            self.stats.corrupt(where, str(err))
            return None

    def _locate(self, chunk: ChunkRef) -> bool:
        """Read the Chunk record a ChunkInfo points at, and the IndexData after it."""
        where = f"chunk at byte {chunk.pos:,}"
        try:
            fields, data_pos, data_len, end = self._record(chunk.pos)
            if _op(fields) != Op.CHUNK or end > self._size:
                raise Malformed("no chunk record where the index says")
            chunk.compression = fields.get("compression", b"").decode("latin-1")
            chunk.size = _field(fields, "size", U32)
            chunk.data_pos, chunk.data_len = data_pos, data_len
            pos = end
            index: dict[int, tuple[np.ndarray, np.ndarray]] = {}
            chunk.index = index
            for _ in range(len(chunk.counts)):
                fields, data_pos, data_len, pos = self._record(pos)
                if _op(fields) != Op.INDEX_DATA or pos > self._size:
                    break
                self._add_index(chunk, fields, read_at(self._file, data_pos, data_len))
            if set(index) != set(chunk.counts):
                chunk.index = None  # incomplete: walk the chunk instead
        except Malformed as err:
            self.stats.corrupt(where, str(err))
            chunk.unreadable = True
            return False
        return True


class _ChunkLoader:
    def __init__(self, bag: Ros1Bag, chunk: ChunkRef, wanted: dict[int, str]) -> None:
        self.bag, self.chunk, self.wanted = bag, chunk, wanted

    def __call__(self) -> dict[str, list[Messages]] | None:
        chunk, bag, wanted = self.chunk, self.bag, self.wanted
        if chunk.unreadable:
            return None
        listed = _connections_in(chunk)
        if listed is not None and not listed & set(wanted):
            return {}
        data = bag._chunk_data(chunk)
        if data is None:
            return None
        buf = np.frombuffer(data, np.uint8)
        found: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] | None = None
        if chunk.index is not None and chunk.complete:
            found = {}
            for cid, (_, offsets) in chunk.index.items():
                if cid not in wanted:
                    continue
                spans = message_spans(buf, offsets)
                if spans is None:
                    found = None
                    break
                found[cid] = spans
        if found is None:
            arrays = chunk.walked
            if arrays is None:
                walk = walk_chunk(data, set(wanted))
                arrays = walk.arrays()
                if walk.damaged_at is not None and chunk.complete:
                    bag.stats.corrupt(
                        f"chunk at byte {chunk.pos:,}", f"damaged at its byte {walk.damaged_at:,}"
                    )
            found = {cid: a for cid, a in arrays.items() if cid in wanted}
        out: dict[str, list[Messages]] = {}
        for cid, (log, starts, lengths) in found.items():
            out.setdefault(wanted[cid], []).append(Messages(buf, log, starts, lengths))
            bag.stats.messages += len(log)
        return out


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
            op = _op(fields)
            if op == Op.MESSAGE_DATA:
                conn = _field(fields, "conn", U32)
                if wanted is None or conn in wanted:
                    found = messages.setdefault(conn, ([], [], []))
                    found[0].append(_time(fields, "time"))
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


def _connections_in(chunk: ChunkRef) -> set[int] | None:
    """The connections a chunk holds messages of, as far as known before decompressing it."""
    if chunk.counts:
        return set(chunk.counts)
    if chunk.index is not None:
        return set(chunk.index)
    if chunk.walked is not None:
        return set(chunk.walked)
    return None
