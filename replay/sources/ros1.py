"""ROS 1 bags (format 2.0), read chunk by chunk with numpy, without rosbags' per-message reader.

Layout (http://wiki.ros.org/Bags/Format/2.0): the line ``#ROSBAG V2.0``, then records
``header length (uint32), header, data length (uint32), data``; a header is fields
``length (uint32), name=value``, in any order, ``op`` giving the record's kind. A bag is a
BagHeader (``index_pos``, ``conn_count``, ``chunk_count``; padded to 4 KiB), Chunks (``compression``
none/bz2/lz4, ``size``: their data is MessageData and Connection records), each followed by one
IndexData per connection in it (``ver`` 1, ``conn``, ``count``; data: ``count`` x (time, offset in
the uncompressed chunk)), and at ``index_pos`` the Connection records and one ChunkInfo per chunk
(``ver`` 1, ``chunk_pos``, ``start_time``, ``end_time``, ``count``; data: ``count`` x (conn, messages)).
The layouts and their parsing are in :mod:`~replay.sources.ros1_records`.

Indexed reading: the ChunkInfos give each chunk's position and time range; a chunk holding no
selected connection is skipped without decompressing it; the IndexData after a chunk gives every
message's offset, and numpy gathers their headers and data (a MessageData header is always
``op``, ``conn`` and ``time``: 38 bytes). A bag whose ``index_pos`` is 0 or damaged (a recording
that was cut: rosbag writes the index last) is scanned: chunks and their IndexData are found
record by record, connections inside the chunks, and the chunk the file ends in is read as far
as it decompresses. Where the scan meets bytes that are no record (a span overwritten, inserted
or deleted), it resynchronises at the next plausible record (a header that parses with the ``op``
of a Chunk, IndexData, Connection or ChunkInfo, followed by another record) and reads on; the
Connection records of the index at the end name the connections whose own records were lost.
A ``.bag`` whose first bytes are damaged (no magic, or no bag header) is scanned the same way.
"""

from __future__ import annotations

import logging
import os
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import BinaryIO

import numpy as np

from replay.sources.blocks import Block, ContainerError, Messages, ReadStats, Window, merge_blocks, read_at
from replay.sources.compression import CorruptData, decompress, decompress_prefix
from replay.sources.names import normalize_msgtype
from replay.sources.ros1_records import (
    CHUNK_INFO_ENTRY,
    INDEX_ENTRY,
    MAGIC,
    U32,
    U64,
    Malformed,
    Op,
    field_value,
    header_fields,
    message_spans,
    op_of,
    time_value,
    walk_chunk,
    walk_holes,
)

logger = logging.getLogger(__name__)

__all__ = ["MAGIC", "Ros1Bag"]

#: Records a scan may resume at after damage, and what finds their candidates: the ``op`` field
#: (a 4-byte length, then ``op=``), which every record header has.
RESYNC_OPS = (Op.CHUNK, Op.INDEX_DATA, Op.CONNECTION, Op.CHUNK_INFO)
OP_FIELD = U32.pack(4) + b"op="
#: How far before its ``op`` field a record may start (the header fields before it: rosbag
#: writes ``compression`` and ``size`` first in a chunk's header, ``conn`` and ``topic`` in a
#: connection's).
MAX_FIELDS_BEFORE_OP = 1024
#: Bytes searched at once for the next record.
RESYNC_WINDOW = 4 << 20
#: Chunks that claim to decompress to more than this are corrupt.
MAX_CHUNK_BYTES = 1 << 30
MAX_HEADER_BYTES = 1 << 20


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
        damaged_start = read_at(self._file, 0, len(MAGIC)) != MAGIC
        try:
            fields, _, _, end = self._record(len(MAGIC))
            if op_of(fields) != Op.BAG_HEADER:
                raise Malformed("first record is not the bag header")
            index_pos = field_value(fields, "index_pos", U64)
            conn_count = field_value(fields, "conn_count", U32)
            chunk_count = field_value(fields, "chunk_count", U32)
            header = ""
        except Malformed as err:
            if not damaged_start:
                raise ContainerError(f"damaged bag header ({err})") from err
            index_pos = conn_count = chunk_count = 0
            end = len(MAGIC)
            header = f" ({err})"
        if damaged_start:
            # Only a .bag is opened without its magic (see replay.sources.drive): read what follows,
            # from the bag header's end, or without one from the first record found.
            if header:
                first = self._next_record(len(MAGIC))
                if first is None:
                    raise ContainerError("not a ROS 1 bag of format 2.0 (no magic, and no record found)")
                end = first
            self.stats.notes.append(
                f"damaged start (no ROS 1 bag magic{', no bag header' + header if header else ''}); "
                "read from the first intact record"
            )
        self._data_start = end
        reason = self._read_index(index_pos, conn_count, chunk_count) if not header else "no bag header"
        if reason:
            self.stats.scan = reason
            self.stats.damaged_index = not header  # a damaged start has its own warning (the note)
            self.connections.clear()
            self._chunks = []
            self._scan(index_pos)
            if index_pos >= self._size and self.stats.cut_at is None:  # the index was cut off
                self.stats.cut_at = self._size
        times = [c.start_ns for c in self._chunks if c.start_ns]
        if times:
            self.start_ns = min(times)
            self.end_ns = max(self._last_ns, self.start_ns)
        if not self.connections and self.stats.cut_at is not None:
            raise ContainerError(f"cut at byte {self.stats.cut_at:,} before any complete connection (the "
                                 f"file ends at byte {self._size:,}, inside the record that starts there)")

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
                if op_of(fields) != Op.CONNECTION or pos > self._size:
                    raise Malformed("expected a connection record")
                connection = self._connection(fields, read_at(self._file, data_pos, data_len))
                self.connections[connection.id] = connection
            for _ in range(chunk_count):
                fields, data_pos, data_len, pos = self._record(pos)
                if op_of(fields) != Op.CHUNK_INFO or field_value(fields, "ver", U32) != 1 or pos > self._size:
                    raise Malformed("expected a chunk info record")
                entries = np.frombuffer(read_at(self._file, data_pos, data_len), CHUNK_INFO_ENTRY)
                chunk_pos = field_value(fields, "chunk_pos", U64)
                if not self._data_start <= chunk_pos < index_pos:
                    raise Malformed(f"chunk position {chunk_pos:,} outside the data")
                counts = dict(zip(entries["conn"].tolist(), entries["count"].tolist(), strict=True))
                for cid, n in counts.items():
                    declared[cid] = declared.get(cid, 0) + n
                chunks.append(ChunkRef(chunk_pos, time_value(fields, "start_time"), counts=counts))
                ends.append(time_value(fields, "end_time"))
        except (Malformed, ValueError) as err:
            return f"damaged index ({err})"
        self._chunks = chunks
        self._last_ns = max(ends, default=0)
        self._declared = declared
        return ""

    def _connection(self, fields: dict[str, bytes], data: bytes) -> Connection:
        conn = field_value(fields, "conn", U32)
        details = header_fields(data)
        try:
            topic = fields["topic"].decode()
            msgtype = details["type"].decode()
        except (KeyError, UnicodeDecodeError) as err:
            raise Malformed(f"connection record without topic or type ({err})") from err
        return Connection(conn, topic, normalize_msgtype(msgtype))

    def _scan(self, index_pos: int) -> None:
        """Walk the records after the bag header: chunks, their IndexData, connections; across
        damage by resynchronising at the next plausible record (:meth:`_next_record`). A record
        that does not parse at or after the index the header points at ends the walk (the data is
        before it)."""
        pos = self._data_start
        last: ChunkRef | None = None
        index_at = index_pos if self._data_start < index_pos <= self._size else self._size
        while pos < self._size:
            try:
                fields, data_pos, data_len, end = self._record(pos)
                op = op_of(fields)
                past_end = end > self._size and op != Op.CHUNK
                damage = "a record running past the end of the file" if past_end else ""
            except Malformed as err:
                damage = str(err)
            if damage:
                if pos >= index_at:  # a damaged index: the data is all before it
                    break
                resume = self._next_record(pos + 1)
                if resume is None:
                    self.stats.cut_at = pos
                    cut = "file ends" in damage or "past the end" in damage  # a cut, not damage
                    if pos + U32.size <= self._size and not cut:
                        self.stats.notes.append(f"damaged record at byte {pos:,} ({damage}): read up to it")
                    break
                self.stats.skipped_span(pos, resume, damage)
                last = None
                pos = resume
                continue
            if end > self._size:  # a chunk the file ends in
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
                    self.connections.setdefault(connection.id, connection)
            except Malformed as err:
                self.stats.notes.append(f"damaged record at byte {pos:,} ({err}): skipped")
            pos = end
        for chunk in self._chunks:
            self._walk_at_open(chunk)

    def _next_record(self, start: int) -> int | None:
        """The first offset at or after ``start`` where a plausible record begins
        (:meth:`_plausible`), or None. Candidates are the ``op`` fields (found with ``bytes.find``)
        whose value is one of :data:`RESYNC_OPS`; the record starts at most
        :data:`MAX_FIELDS_BEFORE_OP` bytes before its field, with a header length reaching past it."""
        wanted = {int(op) for op in RESYNC_OPS}
        pos = start
        while pos < self._size:
            back = min(pos - start, MAX_FIELDS_BEFORE_OP + U32.size)  # the window starts this far back
            blob = read_at(self._file, pos - back, back + RESYNC_WINDOW + len(OP_FIELD) + 1)
            at = blob.find(OP_FIELD, back)
            while at >= 0 and at < back + RESYNC_WINDOW:
                if at + len(OP_FIELD) < len(blob) and blob[at + len(OP_FIELD)] in wanted:
                    for begin in range(max(0, at - MAX_FIELDS_BEFORE_OP - U32.size), at - U32.size + 1):
                        if begin + pos - back < start:
                            continue
                        (header_len,) = U32.unpack_from(blob, begin)
                        if begin + U32.size + header_len > at and header_len <= MAX_HEADER_BYTES:
                            found = begin + pos - back
                            if self._plausible(found, at + pos - back):
                                return found
                at = blob.find(OP_FIELD, at + 1)
            pos += RESYNC_WINDOW
        return None

    def _plausible(self, pos: int, field_at: int) -> bool:
        """Whether a record whose header holds the ``op`` field at ``field_at`` begins at ``pos``:
        its header parses, its op is one of :data:`RESYNC_OPS` (a chunk with a known compression),
        and it is followed by another record that parses (or by the end of the file)."""
        head = read_at(self._file, pos, U32.size)
        if len(head) < U32.size:
            return False
        (header_len,) = U32.unpack(head)
        if not pos + U32.size <= field_at < pos + U32.size + header_len or header_len > MAX_HEADER_BYTES:
            return False
        try:
            fields, _, _, end = self._record(pos)
            op = op_of(fields)
            if op not in RESYNC_OPS or end > self._size:
                return False
            if op == Op.CHUNK:
                compression = fields.get("compression", b"")
                if compression not in (b"none", b"bz2", b"lz4"):
                    return False
                if field_value(fields, "size", U32) > MAX_CHUNK_BYTES:
                    return False
            if end == self._size:
                return True
            next_fields, _, _, next_end = self._record(end)
            return op_of(next_fields) in set(Op) and next_end <= self._size
        except Malformed:
            return False

    def _add_chunk(
        self, fields: dict[str, bytes], pos: int, data_pos: int, data_len: int, complete: bool
    ) -> ChunkRef:
        compression = fields.get("compression", b"").decode("latin-1")
        size = field_value(fields, "size", U32)
        chunk = ChunkRef(pos, 0, compression, size, data_pos, data_len, complete=complete)
        self._chunks.append(chunk)
        return chunk

    @staticmethod
    def _add_index(chunk: ChunkRef, fields: dict[str, bytes], data: bytes) -> None:
        if field_value(fields, "ver", U32) != 1:
            raise Malformed("index data of an unknown version")
        conn = field_value(fields, "conn", U32)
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
            if op_of(fields) != Op.CHUNK or end > self._size:
                raise Malformed("no chunk record where the index says")
            chunk.compression = fields.get("compression", b"").decode("latin-1")
            chunk.size = field_value(fields, "size", U32)
            chunk.data_pos, chunk.data_len = data_pos, data_len
            pos = end
            index: dict[int, tuple[np.ndarray, np.ndarray]] = {}
            chunk.index = index
            for _ in range(len(chunk.counts)):
                fields, data_pos, data_len, pos = self._record(pos)
                if op_of(fields) != Op.INDEX_DATA or pos > self._size:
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


def _connections_in(chunk: ChunkRef) -> set[int] | None:
    """The connections a chunk holds messages of, as far as known before decompressing it."""
    if chunk.counts:
        return set(chunk.counts)
    if chunk.index is not None:
        return set(chunk.index)
    if chunk.walked is not None:
        return set(chunk.walked)
    return None
