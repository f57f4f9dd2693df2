"""A drive: one container opened, its streams chosen, its records in time order.

The steps of :meth:`Drive.records`, each a module of its own:

1. the container yields windows of serialized messages in log-time order
   (:mod:`~replay.sources.mcap`, :mod:`~replay.sources.rosbag2`, :mod:`~replay.sources.ros1`);
2. each topic's messages are decoded in bulk by the decoder its message type has in the registry
   (:mod:`~replay.sources.registry`, :mod:`~replay.sources.decode`); CAN frames and IMU samples of
   a topic are joined into time-sorted arrays, cut into batches;
3. the time rules put the records on the drive's clock (:mod:`~replay.sources.timeline`): a reorder
   buffer, then gaps, rogue islands and late records.

Nothing here knows a container's layout or a message's bytes. What was read, and what could not
be, is said once: warnings at open (a cut file, a damaged index, several topics for a role) and
when :meth:`Drive.records` is exhausted (:attr:`Drive.read_report`, :attr:`Drive.partial`).
"""

from __future__ import annotations

import logging
import os
import stat
from collections.abc import Iterator, Mapping
from pathlib import Path
from types import TracebackType
from typing import NamedTuple, Protocol

from replay.errors import DriveError
from replay.records import CanBatch, DriveRecord, SignalSamples
from replay.sources.blocks import ContainerError, ReadStats, Window
from replay.sources.decode import DecodeContext, Stream
from replay.sources.mcap import MAGIC as MCAP_MAGIC
from replay.sources.mcap import McapFile
from replay.sources.registry import MESSAGE_KINDS, SelectionError, select_streams
from replay.sources.ros1 import MAGIC as ROS1_MAGIC
from replay.sources.ros1 import Ros1Bag
from replay.sources.rosbag2 import Rosbag2
from replay.sources.timeline import (
    TimelineConfig,
    TimelineStats,
    concat_sorted,
    reorder_timed,
    segment_timed,
    split_at_holes,
    timeline_warnings,
)

logger = logging.getLogger(__name__)

#: CAN frames (and IMU samples) of one topic per batch at most.
CAN_BATCH_FRAMES = 4096


class Container(Protocol):
    """What :class:`Drive` needs of a container reader."""

    @property
    def topics(self) -> dict[str, str]: ...  # topic -> message type (ROS 2 spelling)

    @property
    def stats(self) -> ReadStats: ...

    start_ns: int
    end_ns: int
    #: every file of the container (a rosbag2 directory: its metadata and storage files)
    files: tuple[Path, ...]

    def ros_version(self, topic: str) -> int: ...

    def expected(self, topics: set[str]) -> int | None: ...

    def windows(self, topics: set[str]) -> Iterator[Window]: ...

    def close(self) -> None: ...


class _Counts(NamedTuple):
    messages: int
    corrupt: int
    lost: int

    @classmethod
    def of(cls, stats: ReadStats) -> _Counts:
        return cls(stats.messages, stats.corrupt_blocks, stats.lost_messages)


def open_drive(
    path: str | Path, topics: Mapping[str, str] | None = None, *, timeline: TimelineConfig | None = None
) -> Drive:
    """Open a drive (bare ``.mcap``, rosbag2 directory or ROS 1 ``.bag``) for reading.

    ``topics`` overrides the choice of topic per role (``{"gps": "/ublox/fix"}``); ``timeline`` the
    thresholds of the time rules. Raises :class:`DriveError` naming the file when it is missing,
    not a drive, unreadable, or when an override names an unknown role or a topic the drive lacks.
    """
    path = Path(path)
    container, kind = _open_container(path)
    try:
        return Drive(path, container, kind, topics or {}, timeline or TimelineConfig())
    except BaseException:
        container.close()
        raise


def _open_container(path: Path) -> tuple[Container, str]:
    try:
        mode = path.stat().st_mode
    except FileNotFoundError:
        raise DriveError(f"{path}: no such file or directory") from None
    except OSError as err:
        raise DriveError(f"{path}: cannot read: {err.strerror}") from err
    if stat.S_ISDIR(mode):
        return _container(path, "rosbag2 bag", Rosbag2), "rosbag2 bag"
    if not stat.S_ISREG(mode):
        raise DriveError(
            f"{path}: not a regular file (a drive is an MCAP file, a ROS 1 bag or a rosbag2 directory)"
        )
    try:
        with path.open("rb") as f:
            magic = f.read(max(len(MCAP_MAGIC), len(ROS1_MAGIC)))
            size = os.fstat(f.fileno()).st_size
            f.seek(max(size - len(MCAP_MAGIC), 0))
            tail = f.read(len(MCAP_MAGIC))
    except OSError as err:
        raise DriveError(f"{path}: cannot read: {err.strerror}") from err
    if magic.startswith(MCAP_MAGIC):
        return _container(path, "MCAP file", McapFile), "MCAP file"
    if magic.startswith(ROS1_MAGIC):
        return _container(path, "ROS 1 bag", Ros1Bag), "ROS 1 bag"
    if tail == MCAP_MAGIC and size >= 2 * len(MCAP_MAGIC):  # an MCAP file with a damaged start
        return _container(path, "MCAP file", McapFile), "MCAP file"
    if path.suffix.lower() == ".bag":  # a ROS 1 bag with a damaged start: Ros1Bag looks for records
        try:
            return Ros1Bag(path), "ROS 1 bag"
        except ContainerError as err:
            if not str(err).startswith("not a ROS 1 bag"):
                raise DriveError(f"{path}: unreadable ROS 1 bag: {err}") from err
    raise DriveError(f"{path}: not a drive (neither an MCAP file nor a ROS 1 bag)")


def _container(path: Path, kind: str, reader: type[McapFile] | type[Ros1Bag] | type[Rosbag2]) -> Container:
    try:
        return reader(path)
    except ContainerError as err:
        raise DriveError(f"{path}: unreadable {kind}: {err}") from err


class Drive:
    """An open drive: its streams per role, time range, and its records in time order.

    ``streams``: role -> topics used (camera: all of its topics; the other roles at most one).
    ``files``: every file the drive consists of (a rosbag2 directory's metadata and storage files).
    ``start_ns``/``end_ns``: the first and last log time the container declares at open; once
    :meth:`records` is exhausted, the first and last time of the records it yielded (rogue times
    never widen them). ``warnings``: what the reader noticed, one line each, each once.
    ``partial``: whether some of the drive could not be read (a cut, corrupt chunks), with
    ``read_report`` saying how much was read, both final once :meth:`records` is exhausted.
    """

    def __init__(
        self,
        path: Path,
        container: Container,
        kind: str,
        overrides: Mapping[str, str],
        config: TimelineConfig,
    ) -> None:
        self.path = path
        self.kind = kind
        self.config = config
        self.overrides: dict[str, str] = dict(overrides)  # role -> topic, as asked (replay.ahead)
        self._container: Container | None = container
        self.files: tuple[Path, ...] = container.files
        self.start_ns = container.start_ns
        self.end_ns = max(container.end_ns, container.start_ns)
        self.warnings: list[str] = []
        self._cut_warning: str | None = None
        self.undecodable: dict[str, int] = {}
        self.undecodable_can = 0
        self.late_records = 0
        self.read_report = ""
        self._added: list[str] = []  # warnings of later stages (add_warning)
        self.timeline = TimelineStats()
        opened = container.stats
        self.partial = opened.partial
        self._at_open = _Counts.of(opened)
        self._opening_warnings(opened)
        topic_types = container.topics
        try:
            self.streams, notes = select_streams(topic_types, overrides)
        except SelectionError as err:
            raise DriveError(f"{path}: {err}") from err
        for note in notes:
            self._warn(note)
        self._streams = {
            topic: Stream(topic, role, topic_types[topic], container.ros_version(topic))
            for role, topics in self.streams.items()
            for topic in topics
        }

    # --- warnings -----------------------------------------------------------------------------

    def add_warning(self, line: str) -> None:
        """A warning of a later stage about this drive (a line without the path; said once); kept
        when the reading of another process is adopted (:meth:`adopt_reading`)."""
        self._added.append(line)
        self._warn(line)

    def _warn(self, line: str) -> None:
        text = f"{self.path}: {line}"
        if text not in self.warnings:
            self.warnings.append(text)
            logger.debug(text)

    def _opening_warnings(self, stats: ReadStats) -> None:
        kind = self.kind
        if stats.cut_at is not None:
            self._cut_warning = (
                f"truncated {kind} (cut inside the record at byte {stats.cut_at:,}{_of(stats)}); "
                "reading every complete message before the cut"
            )
            self._warn(self._cut_warning)
        elif stats.scan.startswith("no footer"):
            self._warn(f"truncated {kind} (summary and footer lost); reading every message by a linear scan")
        elif stats.damaged_index:
            self._warn(f"{stats.scan}; reading by a linear scan")
        for note in stats.notes:
            self._warn(note)

    # --- reading ------------------------------------------------------------------------------

    def records(self) -> Iterator[DriveRecord]:
        """Every record of the selected topics in time order (header stamp, else log time).

        CAN frames come as :class:`CanBatch` and IMU samples as :class:`SignalSamples`, keyed by
        their first sample's time; :class:`Gap` records mark where every stream fell silent (see
        :mod:`~replay.sources.timeline` for the time rules). Memory holds a window of the container
        and the reorder buffer, never the whole drive.
        """
        container = self._container
        if container is None:
            raise DriveError(f"{self.path}: the drive is closed")
        self.timeline = stats = TimelineStats()
        context = DecodeContext(self.config, stats)
        before = _Counts.of(container.stats)
        windows = container.windows(set(self._streams))
        ordered = reorder_timed(self._decoded(windows, context), self.config, stats)
        first: int | None = None
        last = -(2**63)
        try:
            for start, end, record in segment_timed(ordered, self.config, stats):
                if first is None:
                    first = start
                if end > last:
                    last = end
                yield record
        except OSError as err:  # the disk, not the data: nothing more can be read
            raise DriveError(f"{self.path}: read error: {err.strerror or err}") from err
        self._finish(context, before, first, last)

    def _decoded(
        self, windows: Iterator[Window], context: DecodeContext
    ) -> Iterator[tuple[list[DriveRecord], int]]:
        """Each window's messages decoded; array records of a topic joined, sorted and batched."""
        gap_ns = self.config.gap_ns
        for window in windows:
            group: list[DriveRecord] = []
            arrays: dict[str, list[CanBatch | SignalSamples]] = {}
            for topic, messages in window.items:
                stream = self._streams[topic]
                for record in MESSAGE_KINDS[stream.msgtype].decode(stream, messages, context):
                    if isinstance(record, CanBatch | SignalSamples):
                        arrays.setdefault(topic, []).append(record)
                    else:
                        group.append(record)
            for parts in arrays.values():
                group.extend(split_at_holes(concat_sorted(parts), gap_ns, CAN_BATCH_FRAMES))
            yield group, window.floor_ns

    def _finish(self, context: DecodeContext, before: _Counts, first: int | None, last: int) -> None:
        """Counters, warnings, the report and the span, once every record has been yielded."""
        container = self._container
        assert container is not None
        stats = container.stats
        after = _Counts.of(stats)
        read = after.messages - before.messages
        corrupt = self._at_open.corrupt + after.corrupt - before.corrupt
        lost = self._at_open.lost + after.lost - before.lost
        self.undecodable = dict(context.undecodable)
        self.undecodable_can = context.undecodable_can
        self.late_records = self.timeline.out_of_order
        for line in context.examples:
            self._warn(line)
        for line in timeline_warnings(self.timeline, self.config):
            self._warn(line)
        expected = container.expected(set(self._streams))
        parts = [f"read {read:,} of ~{expected:,} messages" if expected else f"read {read:,} messages"]
        if corrupt:
            parts.append(
                f"{corrupt} corrupt chunk{'s' if corrupt > 1 else ''} skipped ({stats.first_corrupt})"
            )
        if stats.damaged_spans:
            spans = stats.damaged_spans
            parts.append(f"{spans} damaged span{'s' if spans > 1 else ''} read around ({stats.first_span})")
        if lost:
            parts.append(f"{lost:,} messages of damaged parts lost")
        if stats.cut_at is not None:
            parts.append(f"cut inside the record at byte {stats.cut_at:,}{_of(stats)}")
        if stats.scan and not (stats.cut_at is not None and stats.scan.startswith(("no footer", "no index"))):
            parts.append(f"read by a linear scan: {stats.scan}")
        self.read_report = "; ".join(parts)
        self.partial = bool(
            corrupt or lost or stats.damaged_spans or stats.cut_at is not None
            or (expected and read < expected)
        )
        if self.partial:
            # one line for the drive: the opening "truncated" warning is superseded by how much was read
            opening = f"{self.path}: {self._cut_warning}" if self._cut_warning else None
            if opening in self.warnings:
                self.warnings.remove(opening)
            what = f"truncated {self.kind}, read" if self._cut_warning else "read"
            self._warn(f"{what} only in part: {self.read_report}")
        if first is not None:
            self.start_ns, self.end_ns = first, max(first, last)

    #: What :meth:`records` finds and leaves on the drive once it is exhausted.
    _READING = ("warnings", "_cut_warning", "undecodable", "undecodable_can", "late_records", "read_report",
                "timeline", "partial", "start_ns", "end_ns")

    def reading_state(self) -> dict[str, object]:
        """What reading found (warnings, report, span ...), for another Drive of the same file."""
        return {name: getattr(self, name) for name in self._READING}

    def adopt_reading(self, state: Mapping[str, object]) -> None:
        """Take over what another Drive of this file found reading it (:mod:`replay.ahead`)."""
        for name in self._READING:
            setattr(self, name, state[name])
        self.warnings = list(self.warnings)
        for line in self._added:
            self._warn(line)

    # --- lifecycle ----------------------------------------------------------------------------

    def close(self) -> None:
        container, self._container = self._container, None
        if container is not None:
            container.close()

    def __enter__(self) -> Drive:
        return self

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()


def _of(stats: ReadStats) -> str:
    return f" of {stats.cut_file}" if stats.cut_file else ""
