"""What every container reader gives the drive: messages in blocks, in log-time order.

A container (:mod:`~replay.sources.mcap`, :mod:`~replay.sources.ros1`,
:mod:`~replay.sources.rosbag2`) knows its topics and yields :class:`Window` values: for each
selected topic, the serialized messages as one buffer with their log times and byte spans
(:class:`Messages`), and a ``floor_ns`` below which no later window has a log time. The drive
decodes a window's messages in bulk (CAN with numpy) and releases it; memory holds one window.

Blocks are the container's natural units (MCAP and ROS 1 chunks, runs of unchunked messages).
:func:`merge_blocks` turns blocks whose time ranges may overlap (chunks of a file written out of
order) into windows in log-time order: blocks are loaded in the order of their start times and a
window holds every loaded message older than the next block's start. Blocks that do not overlap
(every recorder's output) are loaded one at a time; overlapping ones stay loaded until their
messages are due, so an out-of-order file costs memory in proportion to the overlap, never fails.

Reading problems are counted in :class:`ReadStats` (one per container) and reported once by the
drive; a container raises :class:`ContainerError` only when nothing can be read at all.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import BinaryIO, NamedTuple

import numpy as np

NEVER = 2**63 - 1  # a floor no log time reaches: the container's last window


def read_at(f: BinaryIO, offset: int, size: int) -> bytes:
    """``size`` bytes of ``f`` at ``offset``; fewer (or none) past the end of the file, whatever
    a damaged field claims (the read never allocates more than the file holds)."""
    end = os.fstat(f.fileno()).st_size
    if offset < 0 or size <= 0 or offset >= end:
        return b""
    return os.pread(f.fileno(), min(size, end - offset), offset)


class ContainerError(Exception):
    """The container cannot be read at all; the message does not repeat the file's name."""


class Messages(NamedTuple):
    """N serialized messages of one topic at ``buf[starts[i] : starts[i] + lengths[i]]``."""

    buf: np.ndarray  # (B,) uint8
    log_ns: np.ndarray  # (N,) int64, the container's log (receive) time
    starts: np.ndarray  # (N,) int64
    lengths: np.ndarray  # (N,) int64

    @property
    def n(self) -> int:
        return len(self.log_ns)

    def select(self, index: np.ndarray | slice) -> Messages:
        return Messages(self.buf, self.log_ns[index], self.starts[index], self.lengths[index])

    def raw(self, k: int) -> bytes:
        """Message ``k``'s bytes (a copy: records never keep a view of a container buffer)."""
        begin = int(self.starts[k])
        return self.buf[begin : begin + int(self.lengths[k])].tobytes()


def sorted_by_log_time(messages: Messages) -> Messages:
    """``messages`` in log-time order (stable: ties keep the container's order)."""
    log = messages.log_ns
    if len(log) < 2 or bool((log[1:] >= log[:-1]).all()):
        return messages
    return messages.select(np.argsort(log, kind="stable"))


class Window(NamedTuple):
    """Messages of the selected topics, and the log time no later window's messages fall below."""

    items: list[tuple[str, Messages]]  # (topic, messages), possibly several per topic
    floor_ns: int


@dataclass
class ReadStats:
    """How much of a container was read, and what was skipped (for :attr:`Drive.read_report`)."""

    messages: int = 0  # messages of the selected topics handed to the drive
    expected: int | None = None  # messages of the selected topics the container declares, if known
    corrupt_blocks: int = 0  # chunks (or other units) skipped because they could not be read
    first_corrupt: str = ""  # what was wrong with the first of them, where
    lost_messages: int = 0  # messages known to exist and not read (damaged index entries, ...)
    damaged_spans: int = 0  # spans of a file that hold no record, read around (MCAP scan)
    first_span: str = ""  # where the first of them is, and what was found there
    cut_at: int | None = None  # byte offset where a file cut short ends
    cut_file: str = ""  # which file of the drive that is, when it has several
    scan: str = ""  # why the container was read by a linear scan instead of its index, if it was
    damaged_index: bool = False  # the scan was because the index is damaged (not merely absent)
    notes: list[str] = field(default_factory=list)  # other one-line remarks, in order

    @property
    def partial(self) -> bool:
        damaged = self.corrupt_blocks or self.damaged_spans or self.lost_messages
        return bool(damaged or self.cut_at is not None)

    def corrupt(self, where: str, cause: str) -> None:
        self.corrupt_blocks += 1
        if not self.first_corrupt:
            self.first_corrupt = f"{where}: {cause}"

    def skipped_span(self, start: int, end: int, found: str) -> None:
        self.damaged_spans += 1
        if not self.first_span:
            self.first_span = f"bytes {start:,}-{end:,}: {found}"

    def merge(self, other: ReadStats, name: str = "") -> None:
        """Add ``other`` (the counts of the drive's file ``name``) to these counts."""
        self.messages += other.messages
        if other.expected is not None:
            self.expected = (self.expected or 0) + other.expected
        self.corrupt_blocks += other.corrupt_blocks
        self.first_corrupt = self.first_corrupt or other.first_corrupt
        self.damaged_spans += other.damaged_spans
        self.first_span = self.first_span or other.first_span
        self.lost_messages += other.lost_messages
        if other.cut_at is not None and self.cut_at is None:
            self.cut_at, self.cut_file = other.cut_at, other.cut_file or name
        self.scan = self.scan or other.scan
        self.damaged_index = self.damaged_index or other.damaged_index
        self.notes.extend(other.notes)


class Block(NamedTuple):
    """A unit of a container: its first log time (as declared) and how to read its messages.

    ``load`` returns the block's messages per topic (only the topics asked for), or None when the
    block is unreadable (the loader has counted it in the container's :class:`ReadStats`).
    """

    start_ns: int
    load: Callable[[], dict[str, list[Messages]] | None]


def merge_blocks(blocks: Sequence[Block]) -> Iterator[Window]:
    """Windows in log-time order from ``blocks`` (any order; time ranges may overlap)."""
    order = sorted(range(len(blocks)), key=lambda i: blocks[i].start_ns)
    loaded: list[list[_Cursor]] = []
    for rank, index in enumerate(order):
        contents = blocks[index].load()
        if contents:
            loaded.append(
                [_Cursor(topic, sorted_by_log_time(m)) for topic, parts in contents.items() for m in parts]
            )
        limit = blocks[order[rank + 1]].start_ns if rank + 1 < len(order) else NEVER
        items: list[tuple[str, Messages]] = []
        for cursors in loaded:
            for cursor in cursors:
                part = cursor.take_before(limit)
                if part is not None:
                    items.append((cursor.topic, part))
        loaded = [kept for kept in ([c for c in block if not c.done] for block in loaded) if kept]
        yield Window(items, limit)


class _Cursor:
    """The not yet emitted messages of one topic in one loaded block."""

    __slots__ = ("messages", "position", "topic")

    def __init__(self, topic: str, messages: Messages) -> None:
        self.topic = topic
        self.messages = messages
        self.position = 0

    @property
    def done(self) -> bool:
        return self.position >= self.messages.n

    def take_before(self, limit: int) -> Messages | None:
        """The messages logged before ``limit`` (all of them for :data:`NEVER`)."""
        log = self.messages.log_ns
        end = len(log) if limit == NEVER else int(np.searchsorted(log, limit, side="left"))
        if end <= self.position:
            return None
        part = self.messages.select(slice(self.position, end))
        self.position = end
        return part


def chain_windows(sources: Iterable[tuple[int, Callable[[], Iterator[Window]]]]) -> Iterator[Window]:
    """The windows of consecutive files (each ``(start_ns, windows)``, in time order), one after
    the other; a file's last window is floored at the next file's start instead of :data:`NEVER`."""
    listed = sorted(sources, key=lambda s: s[0])
    for i, (_, windows) in enumerate(listed):
        cap = listed[i + 1][0] if i + 1 < len(listed) else NEVER
        for window in windows():
            yield Window(window.items, min(window.floor_ns, cap))
