"""Salvage of a damaged sqlite3 storage file of a rosbag2 bag, page by page.

sqlite refuses a query as soon as its b-tree walk meets a damaged page ("database disk image is
malformed"), so one bad page, or a file cut short, costs every message. The table rows themselves
sit in leaf pages that stand on their own; this module reads them directly, as sqlite's own
``.recover`` does, for the two tables rosbag2 writes:

* ``topics (id INTEGER PRIMARY KEY, name TEXT, type TEXT, serialization_format TEXT,
  offered_qos_profiles TEXT, ...)``
* ``messages (id INTEGER PRIMARY KEY, topic_id INTEGER, timestamp INTEGER, data BLOB)``

Format (https://www.sqlite.org/fileformat.html): pages of ``page_size`` bytes (the 100-byte header
at the start of page 1 gives it; candidates are tried when the header is damaged), each a b-tree
page whose first byte is its type; a table leaf page (0x0D) holds cells ``payload size (varint),
rowid (varint), payload``, the payload's tail in a chain of overflow pages when it does not fit.
A payload is a record: a header of serial types (varints), then the values. A row is taken when
its record has the shape of one of the two tables; a cell that does not parse, or whose overflow
chain leads outside the file or loops, is skipped and counted. Nothing here trusts an interior
page, the schema or the free list.
"""

from __future__ import annotations

import mmap
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

MAGIC = b"SQLite format 3\x00"
TABLE_LEAF = 0x0D
#: Page sizes tried, most likely first, when the header does not give one.
PAGE_SIZES = (4096, 1024, 2048, 8192, 16384, 32768, 65536, 512)


class Damaged(ValueError):
    """A cell or record that does not parse."""


def varint(buf: bytes | mmap.mmap, pos: int, end: int) -> tuple[int, int]:
    """A sqlite varint at ``pos`` (1-9 bytes, big-endian, 7 bits a byte, the ninth 8): (value, next)."""
    value = 0
    for i in range(9):
        if pos + i >= end:
            raise Damaged("varint past the end")
        byte = buf[pos + i]
        if i == 8:
            return (value << 8) | byte, pos + 9
        value = (value << 7) | (byte & 0x7F)
        if byte < 0x80:
            return value, pos + i + 1
    raise AssertionError("unreachable")


def _size_of(serial: int) -> int:
    if serial < 12:
        return (0, 1, 2, 3, 4, 6, 8, 8, 0, 0, -1, -1)[serial]
    return (serial - 12) // 2 if serial % 2 == 0 else (serial - 13) // 2


@dataclass
class Salvage:
    """What the page scan found: topics (id -> name, type, serialization) and the messages'
    rowid, topic id, timestamp and where their payload starts (page, cell offset)."""

    path: Path
    page_size: int
    topics: dict[int, tuple[str, str, str]] = field(default_factory=dict)
    rowid: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    topic_id: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    timestamp: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    cell: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))  # file offset of the cell
    #: file offset and length of the data blob when the row lies wholly in its page (else -1, 0)
    data_at: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    data_len: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    skipped: int = 0  # cells of message-shaped pages that did not parse
    lost: int = 0  # messages whose data could not be read (a broken overflow chain)


class PageReader:
    """Cells and payloads of a sqlite3 file's pages, read from a memory map."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self._file = path.open("rb")
        size = path.stat().st_size
        self.size = size
        self.buf: bytes | mmap.mmap = b""
        if size:
            self.buf = mmap.mmap(self._file.fileno(), 0, access=mmap.ACCESS_READ)
        self.page_size, self.usable = self._geometry()

    def close(self) -> None:
        if isinstance(self.buf, mmap.mmap):
            self.buf.close()
        self._file.close()

    def _geometry(self) -> tuple[int, int]:
        buf = self.buf
        if self.size >= 100 and bytes(buf[:16]) == MAGIC:
            raw = int.from_bytes(buf[16:18], "big")
            size = 65536 if raw == 1 else raw
            reserved = buf[20]
            if size in PAGE_SIZES and reserved < size // 2:
                return size, size - reserved
        # A damaged header: the size under which the most pages are table leaf pages whose every
        # cell pointer falls inside the page (read as a smaller size, a leaf's cells, packed at its
        # end, fall outside; read as a larger one, only every second or fourth page is a start).
        best, best_count = PAGE_SIZES[0], 0
        span = min(self.size, 16 << 20)
        for size in PAGE_SIZES:
            self.page_size = self.usable = size
            count = sum(1 for page in range(2, span // size + 1) if self.leaf_cells(page, strict=True))
            if count > best_count:
                best, best_count = size, count
        return best, best

    def leaf_cells(self, page: int, strict: bool = False) -> list[int]:
        """File offsets of the cells of page ``page`` (1-based) if it is a table leaf page (those
        whose pointer falls inside the page; ``strict``: none unless all do)."""
        base = (page - 1) * self.page_size
        head = base + (100 if page == 1 else 0)
        if head + 8 > self.size or self.buf[head] != TABLE_LEAF:
            return []
        count = int.from_bytes(self.buf[head + 3 : head + 5], "big")
        end = base + self.page_size
        pointers = head + 8
        if pointers + 2 * count > min(end, self.size):
            return []
        out = []
        for i in range(count):
            offset = int.from_bytes(self.buf[pointers + 2 * i : pointers + 2 * i + 2], "big")
            if pointers + 2 * count <= base + offset < end:
                out.append(base + offset)
            elif strict:
                return []
        return out

    def local_size(self, total: int) -> int:
        """How many of a table-leaf cell's ``total`` payload bytes are in its page (the rest is in
        overflow pages), by the file format's rule."""
        most = self.usable - 35
        if total <= most:
            return total
        least = (self.usable - 12) * 32 // 255 - 23
        k = least + (total - least) % (self.usable - 4)
        return k if k <= most else least

    def payload(self, cell: int, limit: int | None = None) -> tuple[int, bytes]:
        """(rowid, payload) of the table-leaf cell at file offset ``cell``: the local part, then the
        overflow chain (at most ``limit`` bytes, when given); :class:`Damaged` if it does not parse."""
        page_end = (cell // self.page_size + 1) * self.page_size
        end = min(page_end, self.size)
        total, pos = varint(self.buf, cell, end)
        rowid, pos = varint(self.buf, pos, end)
        usable = self.usable
        local = self.local_size(total)
        want = total if limit is None else min(total, limit)
        if pos + local > end:
            raise Damaged("cell past the end of its page")
        parts = [bytes(self.buf[pos : pos + min(local, want)])]
        got = min(local, want)
        if got < want:
            next_page = int.from_bytes(self.buf[pos + local : pos + local + 4], "big")
            seen = set()
            while got < want:
                if not 1 <= next_page <= self.size // self.page_size or next_page in seen:
                    raise Damaged("overflow chain outside the file or looping")
                seen.add(next_page)
                start = (next_page - 1) * self.page_size
                next_page = int.from_bytes(self.buf[start : start + 4], "big")
                take = min(usable - 4, want - got)
                parts.append(bytes(self.buf[start + 4 : start + 4 + take]))
                got += take
        return rowid, b"".join(parts)


def _serials(buf: bytes) -> tuple[int, list[int]] | None:
    """(header size, serial types) of the record at the start of ``buf``, or None when its header
    does not fit in ``buf``."""
    header_size, pos = varint(buf, 0, len(buf))
    if not 1 <= header_size <= len(buf):
        return None
    serials = []
    while pos < header_size:
        serial, pos = varint(buf, pos, header_size)
        serials.append(serial)
    return header_size, serials


def record(payload: bytes) -> list[int | bytes | None]:
    """The values of a record (integers, blobs and texts as bytes, NULL as None; floats as None)."""
    parsed = _serials(payload)
    if parsed is None:
        raise Damaged("record header outside its payload")
    header_size, serials = parsed
    if 10 in serials or 11 in serials:
        raise Damaged("reserved serial type")
    values: list[int | bytes | None] = []
    pos = header_size
    for serial in serials:
        size = _size_of(serial)
        if pos + size > len(payload):
            raise Damaged("value past the end of its record")
        if serial == 0 or serial == 7:
            values.append(None)
        elif serial <= 6:
            values.append(int.from_bytes(payload[pos : pos + size], "big", signed=True))
        elif serial in (8, 9):
            values.append(serial - 8)
        else:
            values.append(payload[pos : pos + size])
        pos += size
    return values


#: The leading bytes of a message cell read at open (the record's header and its integers).
HEAD_BYTES = 64


def salvage(path: Path) -> tuple[Salvage, PageReader]:
    """Every row of ``topics`` and ``messages`` the pages of ``path`` still hold. Each page is
    copied out of the map once and its cells parsed from the copy (a cell whose record head does
    not fit its page goes through :meth:`PageReader.payload`)."""
    reader = PageReader(path)
    found = Salvage(path, reader.page_size)
    rows: dict[int, tuple[int, int, int, int, int]] = {}
    size, page_size = reader.size, reader.page_size
    for page in range(1, size // page_size + (1 if size % page_size else 0) + 1):
        cells = reader.leaf_cells(page)
        if not cells:
            continue
        base = (page - 1) * page_size
        data = bytes(reader.buf[base : min(base + page_size, size)])
        for cell in cells:
            try:
                at = cell - base
                total, pos = varint(data, at, len(data))
                rowid, pos = varint(data, pos, len(data))
                local = reader.local_size(total)
                if pos + local > len(data):
                    raise Damaged("cell past the end of its page")
                if local >= min(total, HEAD_BYTES):
                    head = data[pos : pos + min(local, HEAD_BYTES)]
                else:
                    rowid, head = reader.payload(cell, HEAD_BYTES)
                values = _head_values(head)
            except Damaged:
                found.skipped += 1
                continue
            if values is None:
                continue
            kind, topic_id, timestamp, data_off, data_len = values
            if kind == "topic":
                try:
                    _, full = reader.payload(cell)
                    topic = record(full)
                except Damaged:
                    found.skipped += 1
                    continue
                texts = [v.decode("utf-8", "replace") for v in topic[1:4] if isinstance(v, bytes)]
                if len(texts) == 3:
                    found.topics.setdefault(rowid, (texts[0], texts[1], texts[2]))
            else:
                whole = total <= local and data_off + data_len <= total
                data_at = base + pos + data_off if whole else -1
                rows.setdefault(rowid, (topic_id, timestamp, cell, data_at, data_len))
    ids = np.fromiter(rows, np.int64, len(rows))
    table = np.array(list(rows.values()), np.int64).reshape(-1, 5)
    order = np.lexsort((ids, table[:, 1])) if len(ids) else np.zeros(0, np.int64)
    found.rowid, found.topic_id = ids[order], table[order, 0]
    found.timestamp, found.cell = table[order, 1], table[order, 2]
    found.data_at, found.data_len = table[order, 3], table[order, 4]
    return found, reader


def _head_values(head: bytes) -> tuple[str, int, int, int, int] | None:
    """("message", topic_id, timestamp, data offset in the payload, data length) or ("topic", 0, 0,
    0, 0) from the first bytes of a record, or None for a row of another shape (the schema's)."""
    parsed = _serials(head)
    if parsed is None:
        return None
    header_size, serials = parsed
    if len(serials) == 4 and serials[0] == 0 and serials[1] in (1, 2, 3, 4, 8, 9) \
            and serials[2] in (1, 2, 3, 4, 5, 6, 8, 9) and serials[3] >= 12 and serials[3] % 2 == 0:
        pos = header_size
        numbers = []
        for serial in serials[1:3]:
            size = _size_of(serial)
            if pos + size > len(head):
                raise Damaged("record head cut")
            value = int.from_bytes(head[pos : pos + size], "big", signed=True)
            numbers.append(serial - 8 if serial in (8, 9) else value)
            pos += size
        return "message", numbers[0], numbers[1], pos, _size_of(serials[3])
    if len(serials) >= 5 and serials[0] == 0 and all(s >= 13 and s % 2 == 1 for s in serials[1:5]):
        return "topic", 0, 0, 0, 0
    return None


def message_data(reader: PageReader, cell: int) -> bytes:
    """The ``data`` blob of the message row whose cell is at ``cell`` (:class:`Damaged` if lost)."""
    _, payload = reader.payload(cell)
    values = record(payload)
    data = values[3] if len(values) == 4 else None
    if not isinstance(data, bytes):
        raise Damaged("message row without data")
    return data
