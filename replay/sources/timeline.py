"""Time robustness: records in drive time, whatever clocks the loggers had.

Real loggers stamp the odd frame at boot time, put a GPS fix in 2037, run a CAN interface on an
uptime clock, or jump the system clock by days; the aligner makes one frame per tick between the
first and the last record, so one such stamp would make it fill decades with frames. These pure
functions over record iterators put every record on the drive's clock first. The rules, with the
thresholds of :class:`TimelineConfig`:

(a) **Header stamp or log time.** A record's time is its header stamp when that is non-zero and
    within ``max_stamp_skew_s`` of the container's log time (when it was recorded), else the log
    time. Far stamps are counted per topic (:func:`choose_times`); a whole stream on an uptime
    clock is thereby read on the recorder's clock.
(b) **Gaps.** Where every stream falls silent for more than ``gap_s``, the stream of records is cut
    and a :class:`~replay.records.Gap` record is yielded between the two parts; the aligner makes
    no frame across it and the estimator restarts after it (:func:`segment`). Arrays of samples
    (CAN batches, IMU samples) are first split where they themselves hold such a hole
    (:func:`split_at_holes`), so a gap is found at sample resolution.
(c) **Islands.** A part that lies more than ``gap_s`` away from the rest and holds fewer than
    ``min_island_records`` records (CAN frames and IMU samples count one each) or spans less than
    ``min_island_s`` is not data but rogue stamps (both stamp and log time wrong: a frame logged
    at boot time, a clock that jumped for a moment): it is dropped and counted. Deciding needs a
    look-ahead: the records after a gap are held until they qualify as data (then the gap is real)
    or another gap comes first (then they were an island); memory holds at most one such part. A
    drive in which no part ever qualifies (a handful of records) is kept whole, with its gaps.
(d) **Late records.** Records come out of a reorder buffer (:func:`reorder`) that sorts what
    arrives up to ``reorder_window_s`` behind (by the container's log-time floor); a record whose
    time is more than ``gap_s`` behind the latest record time yielded (a batch's first sample) is
    dropped and counted (array records lose only their late samples); one that is less late is
    yielded late and counted (the aligner gives it to the current frame).

Memory is bounded by the records that exist, never by the span of the clock: no rule allocates
anything per unit of time. Every count goes into one :class:`TimelineStats`, and
:func:`timeline_warnings` words it as one line per kind.
"""

from __future__ import annotations

import heapq
import itertools
import math
from collections import Counter
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from datetime import UTC, datetime

import numpy as np

from replay.records import CameraImage, CanBatch, DriveRecord, Gap, SignalSamples

NS = 1_000_000_000
ArrayRecord = CanBatch | SignalSamples


@dataclass(frozen=True, slots=True)
class TimelineConfig:
    """Thresholds of the time rules (see the module docstring)."""

    #: (a) a header stamp further than this from its log time is not trusted (seconds)
    max_stamp_skew_s: float = 60.0
    #: (b, d) silence in every stream longer than this is a gap; records later than this are dropped
    gap_s: float = 5.0
    #: (c) a part beyond a gap with fewer records than this ...
    min_island_records: int = 50
    #: (c) ... or spanning less than this (seconds) is rogue, not data
    min_island_s: float = 1.0
    #: (d) records up to this much behind are put back in order (seconds)
    reorder_window_s: float = 0.5
    #: the reorder buffer yields early beyond this many records or bytes (counted as late then)
    reorder_max_records: int = 20_000
    reorder_max_bytes: int = 256 << 20
    #: records held in islands before any part qualifies as data (c), beyond which the oldest go
    max_held_records: int = 100_000

    def __post_init__(self) -> None:
        for name in ("max_stamp_skew_s", "gap_s", "min_island_s", "reorder_window_s"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and math.isfinite(value) and value >= 0):
                raise ValueError(f"timeline {name} must be a finite number >= 0, not {value!r}")
        for name in ("min_island_records", "reorder_max_records", "reorder_max_bytes", "max_held_records"):
            value = getattr(self, name)
            if not (isinstance(value, int) and value >= 0):
                raise ValueError(f"timeline {name} must be an integer >= 0, not {value!r}")
        if self.gap_s <= self.reorder_window_s:
            raise ValueError(
                f"timeline gap_s ({self.gap_s}) must exceed reorder_window_s ({self.reorder_window_s})"
            )

    @property
    def gap_ns(self) -> int:
        return round(self.gap_s * NS)


@dataclass
class TimelineStats:
    """What the rules changed or dropped, per topic where it matters."""

    stamps_replaced: Counter[str] = field(default_factory=Counter)  # (a) topic -> records
    first_replaced: dict[str, tuple[int, int]] = field(default_factory=dict)  # topic -> (stamp, log)
    gaps: list[tuple[int, int]] = field(default_factory=list)  # (b) (start_ns, end_ns)
    rogue_dropped: Counter[str] = field(default_factory=Counter)  # (c) topic -> records
    first_rogue: tuple[str, int] | None = None  # (topic, t_ns)
    late_dropped: Counter[str] = field(default_factory=Counter)  # (d) topic -> records
    first_late: tuple[str, int, int] | None = None  # (topic, t_ns, how far behind in ns)
    out_of_order: int = 0  # records yielded behind an earlier one (late, or the buffer was full)


# --- records as spans of time ---------------------------------------------------------------------


def span(record: DriveRecord) -> tuple[int, int]:
    """(first, last) time of a record."""
    if isinstance(record, CanBatch | SignalSamples):
        return int(record.t_ns[0]), int(record.t_ns[-1])
    if isinstance(record, Gap):
        return record.start_ns, record.end_ns
    return record.t_ns, record.t_ns


def count(record: DriveRecord) -> int:
    """How many samples a record holds (CAN frames and IMU samples one each)."""
    if isinstance(record, CanBatch | SignalSamples):
        return len(record.t_ns)
    return 1


def size_bytes(record: DriveRecord) -> int:
    """Roughly the memory a record holds (for the reorder buffer's byte budget)."""
    if isinstance(record, CanBatch):
        return int(record.data.nbytes) + 24 * len(record.t_ns)
    if isinstance(record, SignalSamples):
        return 8 * len(record.t_ns) * (1 + len(record.values))
    if isinstance(record, CameraImage):
        return len(record.data) + 200
    return 200


def take(record: ArrayRecord, index: np.ndarray | slice) -> ArrayRecord:
    """The samples ``index`` of an array record, as a record of the same kind."""
    if isinstance(record, CanBatch):
        return CanBatch(
            record.topic,
            record.t_ns[index],
            record.can_id[index],
            record.is_extended[index],
            record.dlc[index],
            record.data[index],
            record.is_rtr[index],
            record.is_error[index],
        )
    return SignalSamples(
        record.topic, record.source, record.t_ns[index], {k: v[index] for k, v in record.values.items()}
    )


def concat_sorted(records: list[ArrayRecord]) -> ArrayRecord:
    """Array records of one topic joined into one, its samples in time order (stable)."""
    first = records[0]
    if len(records) == 1:
        joined = first
    elif isinstance(first, CanBatch):
        batches = [r for r in records if isinstance(r, CanBatch)]
        joined = CanBatch(
            first.topic,
            *(np.concatenate([getattr(b, name) for b in batches]) for name in _CAN_ARRAYS),
        )
    else:
        samples = [r for r in records if isinstance(r, SignalSamples)]
        names = list(first.values)
        joined = SignalSamples(
            first.topic,
            first.source,
            np.concatenate([s.t_ns for s in samples]),
            {k: np.concatenate([s.values[k] for s in samples]) for k in names},
        )
    t = joined.t_ns
    if len(t) > 1 and not bool((t[1:] >= t[:-1]).all()):
        joined = take(joined, np.argsort(t, kind="stable"))
    return joined


_CAN_ARRAYS = ("t_ns", "can_id", "is_extended", "dlc", "data", "is_rtr", "is_error")


def split_at_holes(record: ArrayRecord, gap_ns: int, max_samples: int) -> list[ArrayRecord]:
    """A time-sorted array record cut where consecutive samples are more than ``gap_ns`` apart and
    into pieces of at most ``max_samples`` (rule (b) at sample resolution; bounded batches)."""
    t = record.t_ns
    n = len(t)
    if n == 0:
        return []
    # in float: a rogue stamp near either end of int64 would overflow an integer difference
    cuts = (np.flatnonzero(np.diff(t.astype(np.float64)) > gap_ns) + 1).tolist()
    pieces: list[ArrayRecord] = []
    for lo, hi in itertools.pairwise([0, *cuts, n]):
        for begin in range(lo, hi, max_samples):
            end = min(begin + max_samples, hi)
            pieces.append(record if (begin, end) == (0, n) else take(record, slice(begin, end)))
    return pieces


# --- rule (a) -------------------------------------------------------------------------------------


def choose_times(
    stamp_ns: np.ndarray, log_ns: np.ndarray, config: TimelineConfig
) -> tuple[np.ndarray, np.ndarray]:
    """(time, far): the header stamp where non-zero and within the skew of the log time, else the
    log time; ``far`` marks the non-zero stamps that were replaced (rule (a))."""
    stamp = np.asarray(stamp_ns, np.int64)
    log = np.asarray(log_ns, np.int64)
    skew = round(config.max_stamp_skew_s * NS)
    far = (stamp != 0) & (np.abs(stamp.astype(np.float64) - log.astype(np.float64)) > skew)  # no overflow
    return np.where((stamp != 0) & ~far, stamp, log), far


def choose_time(stamp_ns: int, log_ns: int, config: TimelineConfig) -> tuple[int, bool]:
    """:func:`choose_times` for one record: (time, whether a non-zero stamp was replaced)."""
    if stamp_ns == 0:
        return log_ns, False
    if abs(stamp_ns - log_ns) > round(config.max_stamp_skew_s * NS):
        return log_ns, True
    return stamp_ns, False


def count_replaced(
    stats: TimelineStats, topic: str, stamps: np.ndarray, logs: np.ndarray, far: np.ndarray
) -> None:
    """Add the replaced stamps of one topic to ``stats`` (keeping the first for the warning)."""
    n = int(far.sum())
    if not n:
        return
    stats.stamps_replaced[topic] += n
    if topic not in stats.first_replaced:
        k = int(np.argmax(far))
        stats.first_replaced[topic] = (int(stamps[k]), int(logs[k]))


# --- rule (d): the reorder buffer -----------------------------------------------------------------


Timed = tuple[int, int, DriveRecord]
"""A record with its first and last time (computed once, carried through the rules)."""


def reorder(
    groups: Iterable[tuple[list[DriveRecord], int]], config: TimelineConfig, stats: TimelineStats
) -> Iterator[DriveRecord]:
    """Records in time order from groups of decoded records, each group with its container's
    log-time floor (no later group holds a record logged earlier).

    A heap keyed ``(first time, sequence)`` holds each record until the floor has passed its time
    by ``reorder_window_s``, or until it holds more than ``reorder_max_records`` records or
    ``reorder_max_bytes`` bytes; a record that comes out behind an earlier one is counted in
    ``stats.out_of_order``.
    """
    return (record for _, _, record in reorder_timed(groups, config, stats))


def reorder_timed(
    groups: Iterable[tuple[list[DriveRecord], int]], config: TimelineConfig, stats: TimelineStats
) -> Iterator[Timed]:
    """:func:`reorder`, yielding each record with its span."""
    heap: list[tuple[int, int, int, int, DriveRecord]] = []
    sequence = itertools.count()
    window = round(config.reorder_window_s * NS)
    max_records, max_bytes = config.reorder_max_records, config.reorder_max_bytes
    held_bytes = 0
    last_key = -(2**63)
    push, pop = heapq.heappush, heapq.heappop
    for group, floor in groups:
        for record in group:
            first, last = span(record)
            size = size_bytes(record)
            push(heap, (first, next(sequence), last, size, record))
            held_bytes += size
        watermark = floor - window
        while heap and (heap[0][0] < watermark or len(heap) > max_records or held_bytes > max_bytes):
            first, _, last, size, record = pop(heap)
            held_bytes -= size
            if first < last_key:
                stats.out_of_order += 1
            else:
                last_key = first
            yield first, last, record
    while heap:
        first, _, last, _, record = pop(heap)
        if first < last_key:
            stats.out_of_order += 1
        else:
            last_key = first
        yield first, last, record


# --- rules (b), (c), (d): segments ----------------------------------------------------------------


class _Part:
    """Records after a gap, held until they qualify as data or turn out to be an island."""

    __slots__ = ("end", "latest", "records", "samples", "start")

    def __init__(self, first: int, last: int, record: DriveRecord) -> None:
        self.records = [record]
        self.start, self.end, self.latest = first, last, first
        self.samples = count(record)

    def add(self, first: int, last: int, record: DriveRecord) -> None:
        self.records.append(record)
        self.start = min(self.start, first)
        self.end = max(self.end, last)
        self.latest = max(self.latest, first)
        self.samples += count(record)

    def is_data(self, config: TimelineConfig) -> bool:
        return self.samples >= config.min_island_records and self.end - self.start >= config.min_island_s * NS


def segment(
    records: Iterable[DriveRecord], config: TimelineConfig, stats: TimelineStats
) -> Iterator[DriveRecord]:
    """Records in time order with rules (b)-(d) applied: :class:`Gap` records between the parts,
    rogue islands and far-late records dropped (counted in ``stats``)."""
    timed = ((*span(record), record) for record in records)
    return (record for _, _, record in segment_timed(timed, config, stats))


def segment_timed(records: Iterable[Timed], config: TimelineConfig, stats: TimelineStats) -> Iterator[Timed]:
    """:func:`segment` on records with their spans."""
    gap = config.gap_ns
    data_end: int | None = None  # end of the data yielded so far (None: no part qualified yet)
    now = -(2**63)  # the latest first time yielded: records are late relative to this (d)
    pending: _Part | None = None
    held: list[_Part] = []  # islands seen before any part qualified (kept if none ever does)
    for first, last, record in records:
        if data_end is not None and first < now - gap:
            late = _drop_late(record, now - gap, now, stats)
            if late is None:
                continue
            record = late
            first, last = span(record)
        if pending is not None:
            if first > pending.end + gap:  # silence again: what was pending is an island
                held = _island(pending, data_end is not None, held, config, stats)
                pending = _Part(first, last, record)
            elif data_end is not None and last + gap < pending.start:  # late, but of the data before
                yield first, last, record
                data_end, now = max(data_end, last), max(now, first)
                continue
            else:
                pending.add(first, last, record)
        elif data_end is None or first > data_end + gap:
            pending = _Part(first, last, record)
        else:
            yield first, last, record
            if last > data_end:
                data_end = last
            if first > now:
                now = first
            continue
        if pending.is_data(config):
            if data_end is not None:
                yield _gap(data_end, pending.start, stats)
            else:
                _drop_held(held, stats)
                held = []
            for kept in pending.records:
                yield (*span(kept), kept)
            data_end, now = pending.end, max(now, pending.latest)
            pending = None
    if pending is not None:
        held = _island(pending, data_end is not None, held, config, stats)
    if data_end is None:  # nothing qualified as data: the drive is what there is
        previous: int | None = None
        for part in held:
            if previous is not None:
                yield _gap(previous, part.start, stats)
            for kept in part.records:
                yield (*span(kept), kept)
            previous = part.end


def _gap(start: int, end: int, stats: TimelineStats) -> Timed:
    stats.gaps.append((start, end))
    return start, end, Gap(start, end)


def _island(
    part: _Part, have_data: bool, held: list[_Part], config: TimelineConfig, stats: TimelineStats
) -> list[_Part]:
    """An island: dropped when there is data, else held (the oldest dropped beyond the bound)."""
    if have_data:
        _drop_held([part], stats)
        return held
    held.append(part)
    while sum(p.samples for p in held) > config.max_held_records and len(held) > 1:
        _drop_held([held.pop(0)], stats)
    return held


def _topic(record: DriveRecord) -> str:
    return "" if isinstance(record, Gap) else record.topic


def _drop_held(parts: list[_Part], stats: TimelineStats) -> None:
    for part in parts:
        for record in part.records:
            topic = _topic(record)
            stats.rogue_dropped[topic] += count(record)
            if stats.first_rogue is None:
                stats.first_rogue = (topic, span(record)[0])


def _drop_late(record: DriveRecord, limit: int, now: int, stats: TimelineStats) -> DriveRecord | None:
    """``record`` without its samples before ``limit`` (rule (d)); None when nothing is left."""
    first, _ = span(record)
    if first >= limit or isinstance(record, Gap):
        return record
    topic = _topic(record)
    if isinstance(record, CanBatch | SignalSamples):
        keep = record.t_ns >= limit
        dropped = int((~keep).sum())
        stats.late_dropped[topic] += dropped
        if stats.first_late is None:
            stats.first_late = (topic, first, now - first)
        return take(record, keep) if keep.any() else None
    stats.late_dropped[topic] += 1
    if stats.first_late is None:
        stats.first_late = (topic, first, now - first)
    return None


# --- warnings -------------------------------------------------------------------------------------

#: Gaps listed one by one in the warnings; the rest are summed up in one line.
LISTED_GAPS = 5


def format_time(t_ns: int) -> str:
    """An instant as ISO 8601 UTC (to the millisecond), or raw nanoseconds when out of range."""
    try:
        return (
            datetime.fromtimestamp(t_ns / NS, tz=UTC)
            .isoformat(timespec="milliseconds")
            .replace("+00:00", "Z")
        )
    except (OverflowError, OSError, ValueError):
        return f"{t_ns} ns"


def timeline_warnings(stats: TimelineStats, config: TimelineConfig) -> list[str]:
    """One line per kind of change the rules made (without the drive's name)."""
    lines: list[str] = []
    for topic, n in sorted(stats.stamps_replaced.items()):
        stamp, log = stats.first_replaced[topic]
        lines.append(
            f"{topic}: {n:,} header stamps more than {config.max_stamp_skew_s:g} s from their log time "
            f"(first {format_time(stamp)}, logged at {format_time(log)}); their log time is used"
        )
    rogue = sum(stats.rogue_dropped.values())
    if rogue and stats.first_rogue is not None:
        topic, t = stats.first_rogue
        lines.append(
            f"{rogue:,} records with timestamps far outside the drive dropped "
            f"(first at {format_time(t)} on {topic or 'a stream'}; {_by_topic(stats.rogue_dropped)})"
        )
    late = sum(stats.late_dropped.values())
    if late and stats.first_late is not None:
        topic, t, behind = stats.first_late
        lines.append(
            f"{late:,} records more than {config.gap_s:g} s behind the drive's time dropped "
            f"(first at {format_time(t)} on {topic}, {behind / NS:.1f} s behind; "
            f"{_by_topic(stats.late_dropped)})"
        )
    for start, end in stats.gaps[:LISTED_GAPS]:
        lines.append(
            f"gap of {(end - start) / NS:.1f} s at {format_time(start)}: "
            "no data, the estimator restarts after it"
        )
    if len(stats.gaps) > LISTED_GAPS:
        rest = stats.gaps[LISTED_GAPS:]
        total = sum(end - start for start, end in rest) / NS
        lines.append(
            f"{len(rest)} more gaps ({total:.1f} s in all): no data, the estimator restarts after each"
        )
    if stats.out_of_order:
        lines.append(
            f"{stats.out_of_order} records came more than {config.reorder_window_s:g} s out of time order"
        )
    return lines


def _by_topic(counts: Counter[str]) -> str:
    return ", ".join(f"{n:,} on {topic or 'a stream'}" for topic, n in counts.most_common(3))
