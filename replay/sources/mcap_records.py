"""MCAP records (https://mcap.dev/spec): the binary layouts, named, and their parsing.

A file is the magic, then records ``opcode (uint8), body length (uint64), body``; strings are a
uint32 length and UTF-8, maps a uint32 byte length and the entries. Bodies are parsed with a
:class:`Body` cursor whose reads raise :class:`Malformed` past the end of the record, so no
damaged length is ever trusted; many Message records of a chunk are read at once with numpy
(:func:`message_spans`), or one after the other (:func:`walk_chunk`) when a chunk has no index.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from enum import IntEnum
from typing import NamedTuple

import numpy as np

from replay.sources.cdr import gather

MAGIC = b"\x89MCAP0\r\n"


class Op(IntEnum):
    """MCAP record opcodes."""

    HEADER = 0x01
    FOOTER = 0x02
    SCHEMA = 0x03
    CHANNEL = 0x04
    MESSAGE = 0x05
    CHUNK = 0x06
    MESSAGE_INDEX = 0x07
    CHUNK_INDEX = 0x08
    ATTACHMENT = 0x09
    ATTACHMENT_INDEX = 0x0A
    STATISTICS = 0x0B
    METADATA = 0x0C
    METADATA_INDEX = 0x0D
    SUMMARY_OFFSET = 0x0E
    DATA_END = 0x0F


RECORD = struct.Struct("<BQ")  # opcode, body length
FOOTER_BODY = struct.Struct("<QQI")  # summary_start, summary_offset_start, summary_crc
FOOTER_SIZE = RECORD.size + FOOTER_BODY.size
#: Footer fields the summary CRC covers: its opcode, length, summary_start and summary_offset_start.
FOOTER_CRC_SPAN = FOOTER_SIZE - 4
MESSAGE_HEAD = struct.Struct("<HIQQ")  # channel_id, sequence, log_time, publish_time; then the payload
#: A whole Message record's prefix before its payload, read in one unpack while walking a chunk.
MESSAGE_RECORD_HEAD = struct.Struct("<BQHIQ")  # opcode, length, channel_id, sequence, log_time
MESSAGE_PAYLOAD = RECORD.size + MESSAGE_HEAD.size  # payload offset within a Message record
#: The same prefix as a numpy record, to read many Message records of a chunk at once.
MESSAGE_RECORD = np.dtype(
    [
        ("opcode", "u1"),
        ("length", "<u8"),
        ("channel", "<u2"),
        ("sequence", "<u4"),
        ("log_time", "<u8"),
        ("publish_time", "<u8"),
    ]
)
#: message_start_time, message_end_time, uncompressed_size, uncompressed_crc; then compression
#: (string) and the compressed records (uint64 length, bytes).
CHUNK_HEAD = struct.Struct("<QQQI")
#: Bytes read to parse a Chunk record's fields before its records (the compression name is short).
CHUNK_HEAD_MAX = 4096
#: message_start_time, message_end_time, chunk_start_offset, chunk_length; then
#: message_index_offsets (map<uint16, uint64>), message_index_length (uint64), compression
#: (string), compressed_size, uncompressed_size (uint64).
CHUNK_INDEX_HEAD = struct.Struct("<QQQQ")
CHUNK_INDEX_TAIL = struct.Struct("<QQ")  # compressed_size, uncompressed_size
#: message_count, schema_count, channel_count, attachment_count, metadata_count, chunk_count,
#: message_start_time, message_end_time; then channel_message_counts (map<uint16, uint64>).
STATISTICS_HEAD = struct.Struct("<QHIIIIQQ")
MESSAGE_INDEX_HEAD = struct.Struct("<HI")  # channel_id, byte length of the (log_time, offset) array
INDEX_ENTRY = np.dtype([("log_time", "<u8"), ("offset", "<u8")])
CHANNEL_ENTRY = struct.Struct("<HQ")  # one entry of a map<uint16, uint64>
CHANNEL_HEAD = struct.Struct("<HH")  # id, schema_id; then topic, message_encoding, metadata
U16 = struct.Struct("<H")
U32 = struct.Struct("<I")
U64 = struct.Struct("<Q")

#: Log times are uint64; beyond int64 they are damage, read as the latest time there is.
LATEST = 2**63 - 1


def log_times(raw: np.ndarray) -> np.ndarray:
    """uint64 log times as int64 nanoseconds: beyond int64 they are damage, read as :data:`LATEST`
    (a plain cast would make them negative: 1685 instead of "the far future")."""
    return np.minimum(raw, np.uint64(LATEST)).astype(np.int64)


class Malformed(ValueError):
    """A record body that does not parse."""


class Body:
    """A cursor over a record body: typed reads that raise :class:`Malformed` past its end."""

    __slots__ = ("data", "end", "pos")

    def __init__(self, data: bytes, pos: int = 0, end: int | None = None) -> None:
        self.data = data
        self.pos = pos
        self.end = len(data) if end is None else end

    def take(self, layout: struct.Struct) -> tuple[int, ...]:
        if self.pos + layout.size > self.end:
            raise Malformed("record shorter than its fields")
        values = layout.unpack_from(self.data, self.pos)
        self.pos += layout.size
        return values

    def raw(self, size: int) -> bytes:
        if size < 0 or self.pos + size > self.end:
            raise Malformed("length past the end of its record")
        out = self.data[self.pos : self.pos + size]
        self.pos += size
        return bytes(out)

    def string(self) -> str:
        (size,) = self.take(U32)
        try:
            return self.raw(size).decode()
        except UnicodeDecodeError as err:
            raise Malformed(f"string not UTF-8: {err}") from err

    def sized(self) -> bytes:
        (size,) = self.take(U32)
        return self.raw(size)

    def channel_map(self) -> dict[int, int]:
        """A map<uint16, uint64> (channel id -> offset or count)."""
        blob = self.sized()
        if len(blob) % CHANNEL_ENTRY.size:
            raise Malformed("map of channel entries with a partial entry")
        return dict(CHANNEL_ENTRY.iter_unpack(blob))


# --- record bodies --------------------------------------------------------------------------------


def schema_record(body: Body) -> tuple[int, str]:
    (schema_id,) = body.take(U16)
    return schema_id, body.string()


def channel_record(body: Body) -> tuple[int, int, str, str]:
    channel_id, schema_id = body.take(CHANNEL_HEAD)
    topic = body.string()
    encoding = body.string()
    return channel_id, schema_id, topic, encoding


class ChunkIndexFields(NamedTuple):
    """A ChunkIndex record: where a chunk is, its time range, sizes and MessageIndex offsets."""

    start_ns: int
    end_ns: int
    offset: int  # of the Chunk record
    records_offset: int  # of its compressed records
    compressed_size: int
    uncompressed_size: int
    compression: str
    index_offsets: dict[int, int]  # channel id -> offset of its MessageIndex record


def chunk_index_record(body: Body) -> ChunkIndexFields:
    start_ns, end_ns, offset, length = body.take(CHUNK_INDEX_HEAD)
    start_ns, end_ns = min(start_ns, LATEST), min(end_ns, LATEST)
    index_offsets = body.channel_map()
    body.take(U64)  # message_index_length
    compression = body.string()
    compressed_size, uncompressed_size = body.take(CHUNK_INDEX_TAIL)
    records_offset = offset + RECORD.size + CHUNK_HEAD.size + U32.size + len(compression.encode()) + U64.size
    if records_offset + compressed_size > offset + length:
        raise Malformed("chunk index with sizes that do not fit its chunk")
    fields = (offset, records_offset, compressed_size, uncompressed_size, compression, index_offsets)
    return ChunkIndexFields(start_ns, end_ns, *fields)


class ChunkFields(NamedTuple):
    """A Chunk record's fields before its records (read from the record itself)."""

    start_ns: int
    end_ns: int
    uncompressed_size: int
    crc: int
    compression: str
    records_offset: int  # file offset of the compressed records
    records_size: int


def chunk_record(pos: int, head: bytes, length: int) -> ChunkFields:
    """The Chunk record at file offset ``pos`` (``head``: the first bytes of its body)."""
    body = Body(head)
    start_ns, end_ns, uncompressed_size, crc = body.take(CHUNK_HEAD)
    start_ns, end_ns = min(start_ns, LATEST), min(end_ns, LATEST)
    compression = body.string()
    (records_size,) = body.take(U64)
    records_offset = pos + RECORD.size + body.pos
    if records_offset + records_size > pos + RECORD.size + length:
        raise Malformed("chunk records longer than the chunk")
    return ChunkFields(start_ns, end_ns, uncompressed_size, crc, compression, records_offset, records_size)


def message_spans(
    buf: np.ndarray, offsets: np.ndarray, channel_id: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """(log times, payload starts, payload lengths) of the Message records at ``offsets`` of a
    chunk (the log times from the records themselves, not from the index), or None when any offset
    does not hold a whole Message record of ``channel_id``."""
    n = len(buf)
    if not len(offsets):
        return offsets, offsets, offsets
    if offsets.min() < 0 or offsets.max() + MESSAGE_PAYLOAD > n:
        return None
    rows = gather(buf, offsets, MESSAGE_PAYLOAD).reshape(-1).view(MESSAGE_RECORD)
    lengths = rows["length"].astype(np.int64) - MESSAGE_HEAD.size
    starts = offsets + MESSAGE_PAYLOAD
    valid = (rows["opcode"] == Op.MESSAGE) & (rows["channel"] == channel_id) & (lengths >= 0)
    valid &= starts + lengths <= n
    if not valid.all():
        return None
    return log_times(rows["log_time"]), starts, lengths


@dataclass
class ChunkWalk:
    """What walking a chunk's records found."""

    messages: dict[int, tuple[list[int], list[int], list[int]]]
    schemas: dict[int, str]
    channels: list[tuple[int, int, str, str]]
    damaged_at: int | None  # chunk offset of the first record that did not parse

    def arrays(self) -> dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]]:
        return {
            cid: (np.asarray(log, np.int64), np.asarray(starts, np.int64), np.asarray(lengths, np.int64))
            for cid, (log, starts, lengths) in self.messages.items()
        }


def walk_chunk(data: bytes, wanted: set[int] | None = None) -> ChunkWalk:
    """Every record of a decompressed chunk, in order, up to the end or the first damaged record."""
    messages: dict[int, tuple[list[int], list[int], list[int]]] = {}
    schemas: dict[int, str] = {}
    channels: list[tuple[int, int, str, str]] = []
    n = len(data)
    pos = 0
    damaged: int | None = None
    unpack_message = MESSAGE_RECORD_HEAD.unpack_from
    while pos < n:
        if pos + MESSAGE_RECORD_HEAD.size <= n:
            op, length, channel_id, _, log_time = unpack_message(data, pos)
        elif pos + RECORD.size <= n:
            op, length = RECORD.unpack_from(data, pos)
            channel_id = log_time = -1
        else:
            damaged = pos
            break
        end = pos + RECORD.size + length
        if end > n:
            damaged = pos
            break
        if op == Op.MESSAGE:
            if length < MESSAGE_HEAD.size or channel_id < 0:
                damaged = pos
                break
            if wanted is None or channel_id in wanted:
                found = messages.get(channel_id)
                if found is None:
                    found = messages[channel_id] = ([], [], [])
                found[0].append(min(log_time, LATEST))
                found[1].append(pos + MESSAGE_PAYLOAD)
                found[2].append(length - MESSAGE_HEAD.size)
        elif op in (Op.SCHEMA, Op.CHANNEL):
            try:
                body = Body(data, pos + RECORD.size, end)
                if op == Op.SCHEMA:
                    schema_id, name = schema_record(body)
                    schemas[schema_id] = name
                else:
                    channels.append(channel_record(body))
            except Malformed:
                damaged = pos
                break
        pos = end
    return ChunkWalk(messages, schemas, channels, damaged)
