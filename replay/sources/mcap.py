"""Bare MCAP files: an indexed chunk reader, and a linear scan for files whose index cannot be used.

Layout (https://mcap.dev/spec): magic, then records ``opcode (uint8), body length (uint64),
body``; a data section (Header, Schemas, Channels, Chunks each followed by its MessageIndexes,
or bare Messages), a DataEnd, a summary section (Schemas, Channels, Statistics, ChunkIndexes, ...),
a Footer pointing at the summary, and the magic again. The record layouts, named, and their
parsing are in :mod:`~replay.sources.mcap_records`; this module decides what to read.

Two ways to read, chosen at open:

* **indexed**: the footer points at a summary that parses (and matches its CRC when it has one),
  holds the channels and one ChunkIndex per chunk. Chunks are read one at a time; a chunk whose
  MessageIndexes list none of the selected channels is not even decompressed; messages are found
  through the MessageIndexes with numpy (no per-message Python), or by walking the decompressed
  chunk when it has no MessageIndexes or they do not match the chunk.
* **scan**: no footer (a file cut short), a damaged summary, or a summary without chunk indexes or
  channels. The data section is walked record by record; chunks are decompressed at open to find
  the channels they define, and read again by their MessageIndexes (or walked) when reading. The
  last chunk of a cut file is read as far as it decompresses; messages outside chunks are sorted
  by log time. Where the walk meets bytes that are no record (a span overwritten, inserted or
  deleted, a length field hit), it **resynchronises**: it searches on for the next offset where a
  plausible record begins (a data-section opcode, a body inside the file, fields that parse, and
  another record right after it) and reads on from there, so damage in the middle costs the
  records it hit, not the rest of the file. Past the DataEnd it reads the summary's Schemas and
  Channels, so messages whose Channel record was lost with a damaged chunk are still named.

A file whose first bytes are damaged (no magic at the start) but that ends with the MCAP magic is
read the same way, from the first plausible record.

A chunk that does not decompress, does not match its CRC or is not where its index says is
skipped and counted (:class:`~replay.sources.blocks.ReadStats`); reading goes on at the next one.
"""

from __future__ import annotations

import logging
import os
import zlib
from array import array
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import BinaryIO

import numpy as np

from replay.sources.blocks import Block, ContainerError, Messages, ReadStats, Window, merge_blocks, read_at
from replay.sources.compression import CorruptData, decompress, decompress_prefix
from replay.sources.mcap_records import (
    CHUNK_HEAD_MAX,
    FOOTER_BODY,
    FOOTER_CRC_SPAN,
    FOOTER_SIZE,
    INDEX_ENTRY,
    LATEST,
    MAGIC,
    MESSAGE_HEAD,
    MESSAGE_INDEX_HEAD,
    MESSAGE_PAYLOAD,
    RECORD,
    STATISTICS_HEAD,
    Body,
    ChunkIndexFields,
    Malformed,
    Op,
    channel_record,
    chunk_index_record,
    chunk_record,
    log_times,
    message_spans,
    schema_record,
    walk_chunk,
)
from replay.sources.names import normalize_msgtype

logger = logging.getLogger(__name__)

__all__ = ["MAGIC", "McapFile"]

#: Chunks that claim to decompress to more than this are corrupt (real chunks are 1-100 MiB).
MAX_CHUNK_BYTES = 1 << 30
#: Messages outside chunks are read in runs of this many (per run one buffer).
UNCHUNKED_RUN = 8192
#: Bytes read at once by the linear scan.
SCAN_WINDOW = 4 << 20
#: Reasons for a linear scan that are no damage: the writer did not index the file (or did not
#: finish it: the cut itself is reported).
INDEX_ABSENT = (
    "too short for a footer",
    "no footer (the file was cut short)",
    "no summary section",
    "summary without chunk indexes",
    "summary without every channel",
)
#: Records a linear scan may resume at after damage: what a data section is made of.
RESYNC_OPS = np.array(
    [Op.SCHEMA, Op.CHANNEL, Op.MESSAGE, Op.CHUNK, Op.MESSAGE_INDEX, Op.ATTACHMENT, Op.METADATA, Op.DATA_END],
    np.uint8,
)
#: Chunk compressions a resynchronised Chunk record may name.
COMPRESSIONS = ("", "zstd", "lz4")
#: The largest Schema or Channel record believed (real ones are a few KiB).
MAX_DEFINITION_BYTES = 1 << 24
#: Message encodings read: CDR (ROS 2) and ROS 1 serialization.
ENCODINGS = {"cdr": 2, "ros1": 1}


@dataclass(frozen=True, slots=True)
class Channel:
    """An MCAP channel: its topic, message type (schema name) and serialization."""

    id: int
    topic: str
    msgtype: str
    encoding: str

    @property
    def ros_version(self) -> int | None:
        return ENCODINGS.get(self.encoding)


@dataclass(slots=True)
class ChunkRef:
    """Where one chunk's compressed records are, and what its index says about them."""

    offset: int  # file offset of the Chunk record
    start_ns: int
    end_ns: int
    compression: str
    records_offset: int  # file offset of the compressed records
    records_size: int  # compressed bytes (fewer when the file is cut inside this chunk)
    uncompressed_size: int
    crc: int
    #: channel id -> file offset of its MessageIndex record
    index_offsets: dict[int, int] = field(default_factory=dict)
    #: whether index_offsets lists every channel of the chunk (the index is complete)
    index_known: bool = False
    complete: bool = True  # False: the file ends inside this chunk
    unreadable: bool = False  # found so (and counted) at open
    #: messages found by walking the chunk at open (scan mode), per channel: (log, starts, lengths)
    walked: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] | None = None


class McapFile:
    """An open MCAP file: its channels, log-time range, and its messages in windows.

    Raises :class:`ContainerError` when the file is not an MCAP file or holds no readable
    channel. Everything else (a damaged summary, a cut, corrupt chunks) is read around and
    recorded in :attr:`stats`.
    """

    def __init__(self, path: Path) -> None:
        self.path = path
        self.files: tuple[Path, ...] = (path,)
        self.stats = ReadStats()
        self.channels: dict[int, Channel] = {}
        self.start_ns = 0
        self.end_ns = 0
        self._chunks: list[ChunkRef] = []
        #: messages outside chunks, per channel: log times, payload offsets, lengths (8 bytes each)
        self._unchunked: dict[int, tuple[array[int], array[int], array[int]]] = {}
        self._channel_counts: dict[int, int] | None = None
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
        """topic -> message type, for the channels whose encoding can be read."""
        return {
            c.topic: normalize_msgtype(c.msgtype) for c in self.channels.values() if c.ros_version is not None
        }

    def ros_version(self, topic: str) -> int:
        for channel in self.channels.values():
            if channel.topic == topic and channel.ros_version is not None:
                return channel.ros_version
        raise KeyError(topic)

    def close(self) -> None:
        self._file.close()

    # --- opening ----------------------------------------------------------------------------

    def _open(self) -> None:
        size = os.fstat(self._file.fileno()).st_size
        self._size = size
        #: the file ends as an MCAP file does (its start may be damaged; a record running past the
        #: end is damage, not a cut)
        tail = read_at(self._file, size - len(MAGIC), len(MAGIC)) if size >= 2 * len(MAGIC) else b""
        self._ends_as_mcap = tail == MAGIC
        if read_at(self._file, 0, len(MAGIC)) != MAGIC:
            if not self._ends_as_mcap:
                raise ContainerError("not an MCAP file (bad magic)")
            # The start is damaged, the end is an MCAP file's: read what follows the damage.
            self.stats.notes.append(
                "damaged start (no MCAP magic at byte 0); read from the first intact record"
            )
        reason = self._read_summary(size)
        if reason:
            self.stats.scan = reason
            self.stats.damaged_index = reason not in INDEX_ABSENT
            self._scan(size)
        kept = {cid: c for cid, c in self.channels.items() if c.ros_version is not None}
        if not kept and not self.channels and self.stats.cut_at is not None:
            raise ContainerError(f"cut at byte {self.stats.cut_at:,} before any complete channel (the file "
                                 f"ends at byte {size:,}, inside the record that starts there)")
        times = [(c.start_ns, c.end_ns) for c in self._chunks if c.start_ns or c.end_ns]
        for logs, _, _ in self._unchunked.values():
            if logs:
                values = np.frombuffer(logs, np.int64)
                times.append((int(values.min()), int(values.max())))
        if times:
            self.start_ns = min(t[0] for t in times)
            self.end_ns = max(t[1] for t in times)

    def _read_summary(self, size: int) -> str:
        """Read the summary; returns why it cannot be used ("" when it can)."""
        if size < len(MAGIC) + FOOTER_SIZE + len(MAGIC):
            return "too short for a footer"
        tail = read_at(self._file, size - FOOTER_SIZE - len(MAGIC), FOOTER_SIZE + len(MAGIC))
        if tail[-len(MAGIC) :] != MAGIC:
            return "no footer (the file was cut short)"
        op, length = RECORD.unpack_from(tail)
        if op != Op.FOOTER or length != FOOTER_BODY.size:
            return "damaged footer"
        summary_start, _summary_offset_start, summary_crc = FOOTER_BODY.unpack_from(tail, RECORD.size)
        footer_at = size - FOOTER_SIZE - len(MAGIC)
        if summary_start == 0:
            return "no summary section"
        if not len(MAGIC) <= summary_start <= footer_at:
            return f"footer points at a summary at byte {summary_start:,}, outside the file"
        if footer_at - summary_start > MAX_CHUNK_BYTES:
            return "summary section too large"
        summary = read_at(self._file, summary_start, footer_at - summary_start + FOOTER_CRC_SPAN)
        if summary_crc and zlib.crc32(summary) != summary_crc:
            return "summary section does not match its CRC"
        try:
            chunk_indexes, statistics = self._parse_summary(summary, footer_at - summary_start)
        except Malformed as err:
            self.channels.clear()
            return f"damaged summary section ({err})"
        if not chunk_indexes:
            self.channels.clear()
            return "summary without chunk indexes"
        if not self.channels or (statistics is not None and statistics[2] != len(self.channels)):
            self.channels.clear()
            return "summary without every channel"
        if statistics is not None and statistics[5] != len(chunk_indexes):
            self.channels.clear()
            return "summary without every chunk index"
        self._chunks = [c for c in chunk_indexes if self._chunk_in_file(c, summary_start)]
        if len(self._chunks) < len(chunk_indexes):
            self.channels.clear()
            self._chunks = []
            return "chunk index pointing outside the data section"
        return ""

    def _chunk_in_file(self, chunk: ChunkRef, data_end: int) -> bool:
        return len(MAGIC) <= chunk.offset and chunk.records_offset + chunk.records_size <= data_end

    def _parse_summary(self, summary: bytes, end: int) -> tuple[list[ChunkRef], tuple[int, ...] | None]:
        schemas: dict[int, str] = {}
        channels: list[tuple[int, int, str, str]] = []
        chunks: list[ChunkRef] = []
        statistics: tuple[int, ...] | None = None
        pos = 0
        while pos < end:
            if pos + RECORD.size > end:
                raise Malformed("summary ends inside a record header")
            op, length = RECORD.unpack_from(summary, pos)
            body_end = pos + RECORD.size + length
            if body_end > end:
                raise Malformed(f"record at summary byte {pos} longer than the summary")
            body = Body(summary, pos + RECORD.size, body_end)
            if op == Op.SCHEMA:
                schema_id, name = schema_record(body)
                schemas[schema_id] = name
            elif op == Op.CHANNEL:
                channels.append(channel_record(body))
            elif op == Op.CHUNK_INDEX:
                chunks.append(_chunk_ref(chunk_index_record(body)))
            elif op == Op.STATISTICS:
                statistics = body.take(STATISTICS_HEAD)
                self._channel_counts = body.channel_map()
            elif op == 0:
                raise Malformed(f"no record (zeros) at summary byte {pos}")
            # Any other opcode is a record this reader does not know: skipped by its length, as
            # the spec's backward compatibility within a major version asks (0x10-0x7F: records
            # of a later minor version; 0x80-0xFF: private ones).
            pos = body_end
        for channel_id, schema_id, topic, encoding in channels:
            self.channels[channel_id] = Channel(channel_id, topic, schemas.get(schema_id, ""), encoding)
        return chunks, statistics

    def expected(self, topics: set[str]) -> int | None:
        """Messages of ``topics`` the summary's statistics declare (None without statistics)."""
        if self._channel_counts is None:
            return None
        ids = {cid for cid, c in self.channels.items() if c.topic in topics}
        return sum(count for cid, count in self._channel_counts.items() if cid in ids)

    # --- the linear scan --------------------------------------------------------------------

    def _scan(self, size: int) -> None:
        """Walk the data section: channels, chunks (with their MessageIndexes), bare messages;
        across damage by resynchronising at the next plausible record (:meth:`_next_record`)."""
        schemas: dict[int, str] = {}
        channels: dict[int, tuple[int, int, str, str]] = {}
        window = _ScanWindow(self._file, size)
        pos = len(MAGIC)
        last_chunk: ChunkRef | None = None
        ended = False  # a DataEnd or Footer record was reached: every message is there
        while pos + RECORD.size <= size:
            op, length = RECORD.unpack_from(window.get(pos, RECORD.size))
            body = pos + RECORD.size
            end = body + length
            if op in (Op.DATA_END, Op.FOOTER):
                ended = True
                if op == Op.DATA_END and end <= size:
                    self._summary_definitions(window, end, size, schemas, channels)
                break
            damage = ""
            if op == 0:  # zeros: space a recorder reserved and never wrote, or a span wiped
                damage = "zeros"
            elif end > size:
                if op == Op.CHUNK and not self._ends_as_mcap:  # the file was cut inside this chunk
                    self._add_cut_chunk(pos, window, size)
                    self.stats.cut_at = pos
                    break
                damage = "no record (its length runs past the end of the file)"
            elif Op.DATA_END < op < 0x80 and not self._record_starts(window, end, size):
                # 0x80-0xFF are private records, and 0x10-0x7F those of a later minor version
                # when another record follows: both are skipped by their length. An opcode of
                # neither kind followed by no record is damage.
                damage = f"no record (unknown opcode {op:#x})"
            if not damage:
                if op == Op.MESSAGE_INDEX and last_chunk is not None:
                    head = window.get(body, MESSAGE_INDEX_HEAD.size)
                    if len(head) == MESSAGE_INDEX_HEAD.size:
                        last_chunk.index_offsets[MESSAGE_INDEX_HEAD.unpack_from(head)[0]] = pos
                elif last_chunk is not None:  # the chunk's MessageIndexes (if any) are complete
                    last_chunk.index_known = bool(last_chunk.index_offsets)
                    last_chunk = None
                try:
                    self._scan_record(window, op, pos, length, schemas, channels)
                    if op == Op.CHUNK:
                        last_chunk = self._chunks[-1]
                except Malformed as err:
                    damage = str(err)
            if damage:
                resume = self._next_record(window, pos + 1, size)
                if resume is None:  # nothing to read after it: the file ends (or was cut) here
                    if op != 0 and end <= size:
                        self.stats.notes.append(f"damaged record at byte {pos:,} ({damage}): read up to it")
                    self.stats.cut_at = pos
                    break
                self.stats.skipped_span(pos, resume, damage)
                if last_chunk is not None:  # its MessageIndexes may be among the damaged bytes
                    last_chunk.index_offsets.clear()
                    last_chunk = None
                pos = resume
                continue
            pos = end
        else:
            if pos < size:
                self.stats.cut_at = pos
        if last_chunk is not None and ended:
            last_chunk.index_known = bool(last_chunk.index_offsets)
        if not ended and self.stats.cut_at is None:
            self.stats.cut_at = size
        for chunk in self._chunks:  # channels defined inside chunks
            self._walk_at_open(chunk, schemas, channels)
        for channel_id, schema_id, topic, encoding in channels.values():
            self.channels[channel_id] = Channel(channel_id, topic, schemas.get(schema_id, ""), encoding)

    def _scan_record(
        self,
        window: _ScanWindow,
        op: int,
        pos: int,
        length: int,
        schemas: dict[int, str],
        channels: dict[int, tuple[int, int, str, str]],
    ) -> None:
        """Take in one data-section record the scan found (raises :class:`Malformed`)."""
        body = pos + RECORD.size
        if op == Op.CHUNK:
            head = window.get(body, min(length, CHUNK_HEAD_MAX))
            self._chunks.append(self._chunk_record(pos, head, length))
        elif op == Op.MESSAGE:
            self._bare_message(pos, window.get(body, MESSAGE_HEAD.size), length)
        elif op in (Op.SCHEMA, Op.CHANNEL):
            if length > MAX_CHUNK_BYTES:
                raise Malformed(f"a {Op(op).name.lower()} record of {length:,} bytes")
            record_body = Body(window.get(body, length))
            if op == Op.SCHEMA:
                schema_id, name = schema_record(record_body)
                schemas[schema_id] = name
            else:
                record = channel_record(record_body)
                channels[record[0]] = record

    def _summary_definitions(
        self,
        window: _ScanWindow,
        pos: int,
        size: int,
        schemas: dict[int, str],
        channels: dict[int, tuple[int, int, str, str]],
    ) -> None:
        """The Schemas and Channels of the summary section after the DataEnd at ``pos``: the
        definitions of channels whose own records were lost with a damaged chunk (those found in
        the data section win)."""
        found_schemas: dict[int, str] = {}
        found_channels: dict[int, tuple[int, int, str, str]] = {}
        while pos + RECORD.size <= size:
            op, length = RECORD.unpack_from(window.get(pos, RECORD.size))
            end = pos + RECORD.size + length
            if op not in (Op.SCHEMA, Op.CHANNEL) or length > MAX_DEFINITION_BYTES or end > size:
                break  # the definitions come first in a summary; anything else ends them
            try:
                self._scan_record(window, op, pos, length, found_schemas, found_channels)
            except Malformed:
                break
            pos = end
        schemas.update({k: v for k, v in found_schemas.items() if k not in schemas})
        channels.update({k: v for k, v in found_channels.items() if k not in channels})

    def _next_record(self, window: _ScanWindow, start: int, size: int) -> int | None:
        """The first offset at or after ``start`` where a plausible record begins
        (:meth:`_plausible`), or None. Candidates are found with numpy: an opcode of
        :data:`RESYNC_OPS` whose uint64 length is below 2**40 (its three high bytes zero)."""
        pos = start
        while pos + RECORD.size <= size:
            buf = np.frombuffer(window.get(pos, min(SCAN_WINDOW, size - pos)), np.uint8)
            n = len(buf) - RECORD.size + 1
            if n <= 0:
                break
            head = buf[:n]
            candidates = np.isin(head, RESYNC_OPS) & (buf[6 : 6 + n] == 0) & (buf[7 : 7 + n] == 0)
            candidates &= buf[8 : 8 + n] == 0
            for i in np.flatnonzero(candidates):
                if self._plausible(window, pos + int(i), size):
                    return pos + int(i)
            pos += n
        return None

    def _plausible(self, window: _ScanWindow, pos: int, size: int) -> bool:
        """Whether a record of :data:`RESYNC_OPS` that parses begins at ``pos``, followed by the
        start of another record (or the end of the file)."""
        op, length = RECORD.unpack_from(window.get(pos, RECORD.size))
        body = pos + RECORD.size
        end = body + length
        if end > size:
            return False
        try:
            if op == Op.CHUNK:
                fields = chunk_record(pos, window.get(body, min(length, CHUNK_HEAD_MAX)), length)
                if fields.compression not in COMPRESSIONS or fields.uncompressed_size > MAX_CHUNK_BYTES:
                    return False
            elif op in (Op.SCHEMA, Op.CHANNEL):
                if length > MAX_DEFINITION_BYTES:
                    return False
                record_body = Body(window.get(body, length))
                if op == Op.SCHEMA:
                    schema_record(record_body)
                else:
                    channel_record(record_body)
            elif op == Op.MESSAGE:
                if length < MESSAGE_HEAD.size:
                    return False
            elif op == Op.MESSAGE_INDEX:
                head = window.get(body, MESSAGE_INDEX_HEAD.size)
                if len(head) < MESSAGE_INDEX_HEAD.size:
                    return False
                _, entries = MESSAGE_INDEX_HEAD.unpack_from(head)
                if entries % INDEX_ENTRY.itemsize or MESSAGE_INDEX_HEAD.size + entries != length:
                    return False
            elif op == Op.DATA_END:
                return length == 4
        except Malformed:
            return False
        return self._record_starts(window, end, size)

    @staticmethod
    def _record_starts(window: _ScanWindow, pos: int, size: int) -> bool:
        """Whether a known record's header that fits in the file is at ``pos``, or the file
        ends there (at most its closing magic after it)."""
        if pos + RECORD.size > size:
            return pos >= size - len(MAGIC)
        op, length = RECORD.unpack_from(window.get(pos, RECORD.size))
        return 0 < op <= Op.DATA_END and pos + RECORD.size + length <= size

    @staticmethod
    def _chunk_record(pos: int, head: bytes, length: int) -> ChunkRef:
        fields = chunk_record(pos, head, length)
        return ChunkRef(
            pos,
            fields.start_ns,
            fields.end_ns,
            fields.compression,
            fields.records_offset,
            fields.records_size,
            fields.uncompressed_size,
            fields.crc,
        )

    def _add_cut_chunk(self, pos: int, window: _ScanWindow, size: int) -> None:
        """The chunk the file ends in: kept for the messages its first part holds."""
        try:
            chunk = self._chunk_record(pos, window.get(pos + RECORD.size, CHUNK_HEAD_MAX), 2**62)
        except Malformed:
            return
        chunk.records_size = max(0, min(chunk.records_size, size - chunk.records_offset))
        chunk.complete = False
        self._chunks.append(chunk)

    def _bare_message(self, pos: int, head: bytes, length: int) -> None:
        if len(head) < MESSAGE_HEAD.size or length < MESSAGE_HEAD.size:
            raise Malformed("message record shorter than its header")
        channel_id, _, log_time, _ = MESSAGE_HEAD.unpack_from(head)
        found = self._unchunked.get(channel_id)
        if found is None:
            found = self._unchunked[channel_id] = (array("q"), array("q"), array("q"))
        logs, starts, lengths = found
        logs.append(min(log_time, LATEST))
        starts.append(pos + MESSAGE_PAYLOAD)
        lengths.append(length - MESSAGE_HEAD.size)

    def _walk_at_open(
        self, chunk: ChunkRef, schemas: dict[int, str], channels: dict[int, tuple[int, int, str, str]]
    ) -> None:
        """Decompress a chunk found by the scan for the schemas and channels it defines; keep the
        messages found when it has no MessageIndexes, so reading need not walk it again."""
        data = self._chunk_data(chunk)
        if data is None:
            chunk.unreadable = True
            return
        walk = walk_chunk(data)
        schemas.update(walk.schemas)
        for record in walk.channels:
            channels[record[0]] = record
        if not chunk.index_known:
            chunk.walked = walk.arrays()
            if walk.damaged_at is not None and chunk.complete:
                self.stats.corrupt(
                    f"chunk at byte {chunk.offset:,}",
                    f"damaged at its byte {walk.damaged_at:,} (the messages before it were read)",
                )

    # --- reading ----------------------------------------------------------------------------

    def windows(self, topics: set[str]) -> Iterator[Window]:
        """The messages of ``topics`` in log-time order (see :func:`merge_blocks`)."""
        return merge_blocks(self.blocks(topics))

    def blocks(self, topics: set[str]) -> list[Block]:
        """The blocks holding messages of ``topics``."""
        wanted = {cid: c.topic for cid, c in self.channels.items() if c.topic in topics}
        blocks = [Block(c.start_ns, _ChunkLoader(self, c, wanted)) for c in self._chunks]
        for channel_id, (logs, starts, lengths) in self._unchunked.items():
            topic = wanted.get(channel_id)
            if topic is None or not logs:
                continue
            log = np.frombuffer(logs, np.int64)
            order = np.argsort(log, kind="stable")
            log = log[order]
            begin = np.frombuffer(starts, np.int64)[order]
            size = np.frombuffer(lengths, np.int64)[order]
            for lo in range(0, len(log), UNCHUNKED_RUN):
                hi = lo + UNCHUNKED_RUN
                loader = _RunLoader(self, topic, log[lo:hi], begin[lo:hi], size[lo:hi])
                blocks.append(Block(int(log[lo]), loader))
        return blocks

    def _chunk_data(self, chunk: ChunkRef) -> bytes | None:
        """A chunk's decompressed records, or None (counted) when they cannot be read."""
        where = f"chunk at byte {chunk.offset:,}"
        if not 0 <= chunk.uncompressed_size <= MAX_CHUNK_BYTES:
            self.stats.corrupt(where, f"declares {chunk.uncompressed_size:,} bytes")
            return None
        raw = read_at(self._file, chunk.records_offset, chunk.records_size)
        if not chunk.complete:
            return decompress_prefix(raw, chunk.compression, chunk.uncompressed_size)
        if len(raw) != chunk.records_size:
            self.stats.corrupt(where, "ends past the end of the file")
            return None
        try:
            data = decompress(raw, chunk.compression, chunk.uncompressed_size)
        except CorruptData as err:
            self.stats.corrupt(where, str(err))
            return None
        if chunk.crc and zlib.crc32(data) != chunk.crc:
            self.stats.corrupt(where, "does not match its CRC")
            return None
        return data

    def verify_chunk(self, chunk: ChunkRef) -> bool:
        """Whether the Chunk record is where the summary's index says, with the same sizes; takes
        the record's CRC (the index does not carry it)."""
        head = read_at(self._file, chunk.offset, RECORD.size + CHUNK_HEAD_MAX)
        if len(head) < RECORD.size:
            return False
        op, length = RECORD.unpack_from(head)
        if op != Op.CHUNK:
            return False
        try:
            found = self._chunk_record(chunk.offset, head[RECORD.size :], length)
        except Malformed:
            return False
        same = (found.compression, found.records_offset, found.records_size, found.uncompressed_size) == (
            chunk.compression,
            chunk.records_offset,
            chunk.records_size,
            chunk.uncompressed_size,
        )
        chunk.crc = found.crc
        return same

    def message_index(self, offset: int, channel_id: int) -> tuple[np.ndarray, np.ndarray] | None:
        """(log times, record offsets) of one MessageIndex record, or None when it is not one."""
        head = read_at(self._file, offset, RECORD.size + MESSAGE_INDEX_HEAD.size)
        if len(head) < RECORD.size + MESSAGE_INDEX_HEAD.size:
            return None
        op, length = RECORD.unpack_from(head)
        found_channel, size = MESSAGE_INDEX_HEAD.unpack_from(head, RECORD.size)
        if op != Op.MESSAGE_INDEX or found_channel != channel_id or size % INDEX_ENTRY.itemsize:
            return None
        if MESSAGE_INDEX_HEAD.size + size > length or size > MAX_CHUNK_BYTES:
            return None
        blob = read_at(self._file, offset + RECORD.size + MESSAGE_INDEX_HEAD.size, size)
        if len(blob) != size:
            return None
        entries = np.frombuffer(blob, INDEX_ENTRY)
        return log_times(entries["log_time"]), entries["offset"].astype(np.int64)


class _ChunkLoader:
    """Block loader of one chunk: the wanted channels' messages, through its index or by walking."""

    def __init__(self, mcap: McapFile, chunk: ChunkRef, wanted: dict[int, str]) -> None:
        self.mcap = mcap
        self.chunk = chunk
        self.wanted = wanted

    def __call__(self) -> dict[str, list[Messages]] | None:
        chunk, wanted, mcap = self.chunk, self.wanted, self.mcap
        if chunk.unreadable:
            return None
        if chunk.index_known and not any(cid in wanted for cid in chunk.index_offsets):
            return {}
        if chunk.walked is not None and not any(cid in wanted for cid in chunk.walked):
            return {}
        if not mcap.stats.scan and not mcap.verify_chunk(chunk):
            mcap.stats.corrupt(f"chunk at byte {chunk.offset:,}", "not where the chunk index says")
            return None
        data = mcap._chunk_data(chunk)
        if data is None:
            return None
        buf = np.frombuffer(data, np.uint8)
        indexed = self._indexed(buf) if chunk.index_known else None
        found = indexed if isinstance(indexed, dict) else self._walked(data)
        if isinstance(indexed, int):  # the index did not match the chunk: count what it lost
            mcap.stats.lost_messages += max(0, indexed - sum(len(a[0]) for a in found.values()))
        out: dict[str, list[Messages]] = {}
        for channel_id, (log, starts, lengths) in found.items():
            out.setdefault(wanted[channel_id], []).append(Messages(buf, log, starts, lengths))
            mcap.stats.messages += len(log)
        return out

    def _walked(self, data: bytes) -> dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]]:
        """The wanted messages found by walking the chunk (at open, or now)."""
        chunk, mcap = self.chunk, self.mcap
        arrays = chunk.walked
        if arrays is None:
            walk = walk_chunk(data, set(self.wanted))
            arrays = walk.arrays()
            if walk.damaged_at is not None and chunk.complete:
                mcap.stats.corrupt(
                    f"chunk at byte {chunk.offset:,}",
                    f"damaged at its byte {walk.damaged_at:,} (the messages before it were read)",
                )
        return {cid: a for cid, a in arrays.items() if cid in self.wanted}

    def _indexed(self, buf: np.ndarray) -> dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] | int:
        """Messages through the chunk's MessageIndexes; when an entry does not point at a Message
        record of its channel, the number of wanted messages the index lists instead (the chunk is
        then walked)."""
        out: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
        listed = 0
        matches = True
        for channel_id, offset in self.chunk.index_offsets.items():
            if channel_id not in self.wanted:
                continue
            index = self.mcap.message_index(offset, channel_id)
            if index is None:
                matches = False
                continue
            _, offsets = index
            listed += len(offsets)
            spans = message_spans(buf, offsets, channel_id) if matches else None
            if spans is None:
                matches = False
                continue
            out[channel_id] = spans
        return out if matches else listed


class _RunLoader:
    """Block loader of a run of messages outside chunks (read from the file, in log-time order)."""

    def __init__(self, mcap: McapFile, topic: str, log: np.ndarray, starts: np.ndarray, lengths: np.ndarray):
        self.mcap, self.topic, self.log, self.starts, self.lengths = mcap, topic, log, starts, lengths

    def __call__(self) -> dict[str, list[Messages]]:
        f = self.mcap._file
        lo, hi = int(self.starts.min()), int((self.starts + self.lengths).max())
        if hi - lo <= 4 * int(self.lengths.sum()) + SCAN_WINDOW:  # close together: one read
            buf = np.frombuffer(read_at(f, lo, hi - lo), np.uint8)
            starts = self.starts - lo
        else:  # scattered over the file (written out of order): one read each
            pieces = [read_at(f, int(s), int(n)) for s, n in zip(self.starts, self.lengths, strict=True)]
            buf = np.frombuffer(b"".join(pieces), np.uint8)
            starts = np.zeros(len(pieces), np.int64)
            np.cumsum(self.lengths[:-1], out=starts[1:])
        self.mcap.stats.messages += len(self.log)
        return {self.topic: [Messages(buf, self.log, starts, self.lengths)]}


class _ScanWindow:
    """Reads of a file through a large buffer, for walking many small records."""

    def __init__(self, f: BinaryIO, size: int) -> None:
        self.f, self.size = f, size
        self.start, self.data = 0, b""

    def get(self, pos: int, n: int) -> bytes:
        if not (self.start <= pos and pos + n <= self.start + len(self.data)):
            if n > SCAN_WINDOW:
                return read_at(self.f, pos, n)
            self.start, self.data = pos, read_at(self.f, pos, SCAN_WINDOW)
        begin = pos - self.start
        return self.data[begin : begin + n]


def _chunk_ref(index: ChunkIndexFields) -> ChunkRef:
    """A chunk as the summary's ChunkIndex describes it (its CRC is read from the chunk itself)."""
    start_ns, end_ns, offset, records_offset, compressed_size, uncompressed_size, compression, offsets = index
    return ChunkRef(
        offset,
        start_ns,
        end_ns,
        compression,
        records_offset,
        compressed_size,
        uncompressed_size,
        0,
        offsets,
        index_known=bool(offsets),
    )
