"""rosbag2 directories: ``metadata.yaml`` and storage files (MCAP or sqlite3), any compression.

``metadata.yaml`` (``rosbag2_bagfile_information``) names the storage (``storage_identifier``
mcap or sqlite3), its files (``relative_file_paths``), the compression (``compression_mode``
``file``: each storage file compressed whole, ``foo.mcap.zstd``; ``message``: every message's data
compressed on its own; ``storage``/none: plain files, MCAP chunks compressed by the MCAP writer),
and the message count per topic. Each MCAP file is read by :class:`~replay.sources.mcap.McapFile`
(so a cut one is read up to the cut); a whole-file-compressed one is first decompressed as a stream
into a temporary file (as far as it decompresses, for a cut one). sqlite3 files are read with the
standard library, in timestamp order, a few thousand rows at a time; one that sqlite refuses (a
damaged page, a file cut short) is read page by page (:mod:`~replay.sources.sqlite_pages`).

Messages compressed one by one are decompressed per window, only for the selected topics, before
the window is decoded in bulk like any other.

A directory without ``metadata.yaml`` (the recorder was killed before writing it) is read from
the ``.mcap`` / ``.db3`` files it holds, with a warning.
"""

from __future__ import annotations

import logging
import sqlite3
import tempfile
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any
from urllib.parse import quote

import numpy as np
from ruamel.yaml import YAML
from ruamel.yaml.error import YAMLError

from replay.sources.blocks import (
    NEVER,
    ContainerError,
    Messages,
    ReadStats,
    Window,
    chain_windows,
)
from replay.sources.compression import CorruptData, decompress_zstd_frames, open_zstd_file, zstd_message
from replay.sources.mcap import McapFile
from replay.sources.sqlite_pages import Damaged, PageReader, Salvage, message_data, salvage

logger = logging.getLogger(__name__)

METADATA = "metadata.yaml"
STORAGE_SUFFIXES = {"mcap": ".mcap", "sqlite3": ".db3"}
#: Rows fetched from sqlite3 at once (one window).
SQLITE_ROWS = 8192
#: A message decompresses to at most this many bytes (a 4K raw image is 50 MB).
MAX_MESSAGE_BYTES = 256 << 20
#: Bytes decompressed at a time when a whole file is zstd-compressed.
COPY_BLOCK = 1 << 20


@dataclass(frozen=True, slots=True)
class Metadata:
    storage: str  # "mcap" or "sqlite3"
    files: tuple[str, ...]
    compression_mode: str  # "", "file" or "message"
    compression_format: str
    topics: dict[str, str]  # topic -> type
    counts: dict[str, int]  # topic -> messages


def read_metadata(path: Path) -> Metadata:
    """``metadata.yaml`` of a rosbag2 directory; ContainerError when it does not parse."""
    try:
        document = YAML(typ="safe").load(path.read_text())
        info = document["rosbag2_bagfile_information"]
        storage = str(info.get("storage_identifier", "") or "")
        files = tuple(Path(str(p)).name for p in info.get("relative_file_paths") or ())
        mode = str(info.get("compression_mode", "") or "").lower()
        fmt = str(info.get("compression_format", "") or "").lower()
        topics: dict[str, str] = {}
        counts: dict[str, int] = {}
        for entry in info.get("topics_with_message_count") or ():
            meta = entry["topic_metadata"]
            topics[str(meta["name"])] = str(meta["type"])
            counts[str(meta["name"])] = int(entry.get("message_count", 0))
    except (OSError, UnicodeDecodeError, YAMLError, KeyError, TypeError, ValueError, AttributeError) as err:
        raise ContainerError(f"{METADATA}: {err}") from err
    if storage not in STORAGE_SUFFIXES:
        raise ContainerError(f"storage {storage!r} (this reader knows mcap and sqlite3)")
    if mode in ("none", "storage"):
        mode = ""
    if mode not in ("", "file", "message"):
        raise ContainerError(f"compression mode {mode!r}")
    if mode and fmt != "zstd":
        raise ContainerError(f"compression format {fmt!r} (this reader knows zstd)")
    return Metadata(storage, files, mode, fmt, topics, counts)


class Rosbag2:
    """An open rosbag2 directory (see the module docstring)."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.notes: list[str] = []
        self._scratch: tempfile.TemporaryDirectory[str] | None = None
        self._parts: list[McapFile | SqliteFile] = []
        meta_path = path / METADATA
        if meta_path.is_file():
            self.meta: Metadata | None = read_metadata(meta_path)
            names = self.meta.files
        else:
            self.meta = None
            names = tuple(
                sorted(p.name for p in path.iterdir() if p.suffix in (".mcap", ".db3") and p.is_file())
            )
            if not names:
                raise ContainerError(f"a directory without {METADATA} or storage files is not a rosbag2 bag")
            self.notes.append(f"no {METADATA} (the recording was not closed); reading {', '.join(names)}")
        self.files = tuple(
            sorted({path / METADATA, *(path / n for n in names)} & {p for p in path.iterdir() if p.is_file()})
        ) or (path,)
        try:
            for name in names:
                self._parts.append(self._open_part(path / name))
        except BaseException:
            self.close()
            raise
        self.start_ns = min((p.start_ns for p in self._parts if p.start_ns), default=0)
        self.end_ns = max((p.end_ns for p in self._parts), default=0)

    def _open_part(self, file: Path) -> McapFile | SqliteFile:
        if not file.is_file():
            raise ContainerError(f"storage file {file.name} is missing")
        name = file.name
        if self.meta is not None and self.meta.compression_mode == "file":
            file = self._decompressed(file)
        storage = self.meta.storage if self.meta is not None else None
        if storage is None:
            storage = "sqlite3" if file.suffix == ".db3" else "mcap"
        try:
            if storage == "mcap":
                return McapFile(file)
            return SqliteFile(file)
        except ContainerError as err:
            raise ContainerError(f"{name}: {err}") from err

    def _decompressed(self, file: Path) -> Path:
        """A whole-file zstd storage file decompressed into a temporary file (as far as it goes)."""
        if self._scratch is None:
            self._scratch = tempfile.TemporaryDirectory(prefix="replay-rosbag2-")
        target = Path(self._scratch.name) / file.name.removesuffix(".zstd")
        read = open_zstd_file(str(file))
        with target.open("wb") as out:
            try:
                while block := read(COPY_BLOCK):
                    out.write(block)
            except CorruptData as err:
                self.notes.append(f"{file.name} decompresses only to byte {out.tell():,} ({err})")
        return target

    @property
    def topics(self) -> dict[str, str]:
        found: dict[str, str] = {}
        for part in self._parts:
            found.update(part.topics)
        return found

    def ros_version(self, topic: str) -> int:
        for part in self._parts:
            if topic in part.topics:
                return part.ros_version(topic)
        return 2

    @property
    def stats(self) -> ReadStats:
        total = ReadStats(notes=list(self.notes))
        for part in self._parts:
            total.merge(part.stats, part.path.name)
        return total

    def expected(self, topics: set[str]) -> int | None:
        if self.meta is not None and self.meta.counts:
            return sum(n for topic, n in self.meta.counts.items() if topic in topics)
        counts = [part.expected(topics) for part in self._parts]
        return None if any(c is None for c in counts) else sum(c or 0 for c in counts)

    def windows(self, topics: set[str]) -> Iterator[Window]:
        sources: list[tuple[int, Callable[[], Iterator[Window]]]] = []
        for part in self._parts:
            sources.append((part.start_ns, _windows_of(part, topics)))
        windows = chain_windows(sources)
        if self.meta is not None and self.meta.compression_mode == "message":
            return (self._decompressed_window(w) for w in windows)
        return windows

    def _decompressed_window(self, window: Window) -> Window:
        stats = self._parts[0].stats
        items = []
        for topic, messages in window.items:
            decompressed = decompress_messages(messages, stats)
            if decompressed.n:
                items.append((topic, decompressed))
        return Window(items, window.floor_ns)

    def close(self) -> None:
        for part in self._parts:
            part.close()
        self._parts = []
        if self._scratch is not None:
            self._scratch.cleanup()
            self._scratch = None


def _windows_of(part: McapFile | SqliteFile, topics: set[str]) -> Callable[[], Iterator[Window]]:
    if isinstance(part, McapFile):
        return lambda: part.windows(topics)
    return lambda: part.windows(topics)


def decompress_messages(messages: Messages, stats: ReadStats) -> Messages:
    """Messages whose data is each one zstd frame, decompressed: all in one call when every frame
    declares its size, else one by one (undecompressable ones dropped and counted)."""
    bulk = decompress_zstd_frames(messages.buf, messages.starts, messages.lengths, MAX_MESSAGE_BYTES)
    if bulk is not None:
        return Messages(bulk[0], messages.log_ns, bulk[1], bulk[2])
    pieces: list[bytes] = []
    keep: list[int] = []
    for k in range(messages.n):
        try:
            pieces.append(zstd_message(messages.raw(k), MAX_MESSAGE_BYTES))
        except CorruptData as err:
            stats.corrupt(f"a zstd-compressed message logged at {int(messages.log_ns[k])} ns", str(err))
            stats.lost_messages += 1
            continue
        keep.append(k)
    lengths = np.fromiter(map(len, pieces), np.int64, len(pieces))
    starts = np.zeros(len(pieces), np.int64)
    if len(pieces) > 1:
        np.cumsum(lengths[:-1], out=starts[1:])
    buf = np.frombuffer(b"".join(pieces), np.uint8)
    return Messages(buf, messages.log_ns[keep], starts, lengths)


class SqliteFile:
    """One sqlite3 storage file of a rosbag2 bag, opened read-only. A file sqlite cannot read (a
    damaged page, a file cut short) is read page by page instead (:mod:`~replay.sources.sqlite_pages`):
    at open when sqlite refuses it, or from where a query failed."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.stats = ReadStats()
        self._ids: dict[str, int] = {}
        self._types: dict[str, str] = {}
        self._salvage: tuple[Salvage, PageReader] | None = None
        try:
            self._db = sqlite3.connect(f"file:{quote(str(path))}?mode=ro&immutable=1", uri=True)
        except sqlite3.Error as err:
            raise ContainerError(f"unreadable sqlite3 file: {err}") from err
        try:
            for topic_id, name, msgtype, serialization in self._db.execute(
                "SELECT id, name, type, serialization_format FROM topics"
            ):
                if serialization == "cdr":
                    self._ids[name] = int(topic_id)
                    self._types[name] = str(msgtype)
            first, last, count = self._db.execute(
                "SELECT MIN(timestamp), MAX(timestamp), COUNT(*) FROM messages"
            ).fetchone()
            self._indexed = bool(
                self._db.execute(
                    "SELECT count(*) FROM sqlite_master WHERE type = 'index' AND name = 'timestamp_idx'"
                ).fetchone()[0]
            )
        except sqlite3.Error as err:
            self._db.close()
            self._read_pages(err)
            return
        self.start_ns = int(first or 0)
        self.end_ns = int(last or 0)
        self._count = int(count or 0)

    def _read_pages(self, err: sqlite3.Error) -> None:
        """Fall back on the page scan; :class:`ContainerError` when it finds nothing to read."""
        try:
            found, reader = salvage(self.path)
        except OSError as os_err:
            raise ContainerError(f"unreadable sqlite3 file: {err} ({os_err.strerror})") from err
        if not found.topics or not len(found.rowid):
            reader.close()
            raise ContainerError(f"unreadable sqlite3 file: {err} (no topic and message rows in its pages)")
        self._salvage = found, reader
        self.stats.corrupt(
            "sqlite3 database",
            f"{err}; read page by page: {len(found.rowid):,} messages found"
            + (f", {found.skipped:,} damaged rows skipped" if found.skipped else ""),
        )
        for topic_id, (name, msgtype, serialization) in found.topics.items():
            if serialization == "cdr" and name not in self._ids:
                self._ids[name] = topic_id
                self._types[name] = msgtype
        self.start_ns = int(found.timestamp.min())
        self.end_ns = int(found.timestamp.max())
        self._count = len(found.rowid)

    @property
    def topics(self) -> dict[str, str]:
        return dict(self._types)

    def ros_version(self, topic: str) -> int:
        return 2

    def expected(self, topics: set[str]) -> int | None:
        return None

    def windows(self, topics: set[str]) -> Iterator[Window]:
        ids = {self._ids[t]: t for t in topics if t in self._ids}
        if not ids:
            return
        if self._salvage is not None:
            yield from self._salvaged_windows(ids, set())
            return
        order = "timestamp, id" if self._indexed else "id"
        marks = ", ".join("?" * len(ids))
        query = (f"SELECT topic_id, timestamp, data, id FROM messages WHERE topic_id IN ({marks}) "
                 f"ORDER BY {order}")
        done: set[int] = set()
        try:
            cursor = self._db.execute(query, list(ids))
            while rows := cursor.fetchmany(SQLITE_ROWS):
                yield _window(rows, ids, NEVER if len(rows) < SQLITE_ROWS else int(rows[-1][1]))
                self.stats.messages += len(rows)
                done.update(int(r[3]) for r in rows)
        except sqlite3.DatabaseError as err:
            try:
                self._read_pages(err)
            except ContainerError:
                self.stats.corrupt("sqlite3 database", str(err))
                return
            yield from self._salvaged_windows(ids, done)

    def _salvaged_windows(self, ids: dict[int, str], done: set[int]) -> Iterator[Window]:
        """The messages of topics ``ids`` the page scan found (but the rows in ``done``), in
        timestamp order; a message whose data cannot be read is counted lost."""
        assert self._salvage is not None
        found, reader = self._salvage
        keep = np.isin(found.topic_id, list(ids))
        if done:
            keep &= ~np.isin(found.rowid, list(done))
        index = np.flatnonzero(keep)
        for lo in range(0, len(index), SQLITE_ROWS):
            part = index[lo : lo + SQLITE_ROWS]
            rows = []
            buf = reader.buf
            for topic_id, stamp, cell, at, size in zip(
                found.topic_id[part].tolist(), found.timestamp[part].tolist(), found.cell[part].tolist(),
                found.data_at[part].tolist(), found.data_len[part].tolist(), strict=True,
            ):
                try:  # a row wholly in its page is one slice; one with overflow pages is followed
                    data = bytes(buf[at : at + size]) if at >= 0 else message_data(reader, cell)
                    rows.append((topic_id, stamp, data))
                except Damaged:
                    self.stats.lost_messages += 1
            last = lo + SQLITE_ROWS >= len(index)
            if rows:
                yield _window(rows, ids, NEVER if last else int(found.timestamp[part[-1]]))
                self.stats.messages += len(rows)

    def close(self) -> None:
        if self._salvage is not None:
            self._salvage[1].close()
        self._db.close()  # closed already when the page scan ran at open; closing again is harmless


def _window(rows: list[Any], ids: dict[int, str], floor: int) -> Window:
    by_topic: dict[int, list[Any]] = {}
    for row in rows:
        by_topic.setdefault(row[0], []).append(row)
    items = []
    for topic_id, topic_rows in by_topic.items():
        datas = [bytes(r[2]) for r in topic_rows]
        lengths = np.fromiter(map(len, datas), np.int64, len(datas))
        starts = np.zeros(len(datas), np.int64)
        if len(datas) > 1:
            np.cumsum(lengths[:-1], out=starts[1:])
        log = np.fromiter((int(r[1]) for r in topic_rows), np.int64, len(topic_rows))
        items.append(
            (ids[topic_id], Messages(np.frombuffer(b"".join(datas), np.uint8), log, starts, lengths))
        )
    return Window(items, floor)
