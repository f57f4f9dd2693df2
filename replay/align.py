"""Time alignment: a drive's records in, blocks of fixed-rate observation frames out.

Ticks are ``t0 + k * period`` from the time of the first record of each *segment* (default 10 Hz).
Frame ``k`` holds:

* ``signals[k, s]``: the latest value of canonical signal ``s`` decoded at or before the tick (NaN
  if never seen), and ``ages_s[k, s]`` its age in seconds (inf if never seen). CAN frames are
  decoded with the drive's DBC; :class:`~replay.records.SignalSamples` (an IMU) fill the signals
  the CAN signal map does not provide;
* ``gps``: the newest valid fix that fell in ``(T[k-1], T[k]]``, projected with the drive's
  :class:`~geo.projection.LocalProjection` (origin = the first valid fix). A fix is valid when its
  status is >= 0 and its latitude/longitude are finite, in range and not exactly (0, 0) (a
  receiver's "no position yet");
* the raw fixes, images and strings that fell in ``(T[k-1], T[k]]`` (frame 0 takes everything at
  ``t0``), per frame, for the recording.

Records come in time order (:meth:`replay.sources.Drive.records`), so tick ``T`` is complete as
soon as a record later than ``T`` arrives. Complete ticks are emitted in blocks of
``block_frames`` (:class:`AlignedBlock`), computed with ``np.searchsorted`` over the block, so
memory is bounded by a block plus one CAN batch. A :class:`~replay.records.Gap` record (the reader
saw no data in any stream for a long time) closes the segment: no frame is made across it, and
the next segment starts at the first record after it, its first block marked ``segment_start``.
After the last record the final partial interval is closed by one more tick.

The projection is created once, at the first valid fix, and handed forward in every block from
then on (:attr:`AlignedBlock.projection`): later stages never read it back from the aligner.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from estimator.observation import SIGNAL_NAMES, GpsBlock, Observation, ObservationBlock
from geo.projection import LocalProjection
from replay.can import CanDecoder, CanStats
from replay.records import CameraImage, CanBatch, DriveRecord, Gap, GpsFix, SignalSamples, TextMessage

logger = logging.getLogger(__name__)

#: Frames per block unless told otherwise (10 s at 10 Hz).
DEFAULT_BLOCK_FRAMES = 100
_NEVER = np.iinfo(np.int64).min  # "time" of a signal never received


def valid_fix(fix: GpsFix) -> bool:
    """A usable position: status >= 0, finite and in range, and not the receiver's (0, 0)."""
    lat, lon = fix.lat, fix.lon
    return (
        fix.status >= 0
        and math.isfinite(lat)
        and math.isfinite(lon)
        and -90.0 <= lat <= 90.0
        and -180.0 <= lon <= 180.0
        and not (lat == 0.0 and lon == 0.0)
    )


@dataclass(frozen=True, slots=True)
class AlignedBlock:
    """One block of frames: the estimator's observations and the raw messages of each frame."""

    observations: ObservationBlock
    fixes: list[list[GpsFix]]
    images: list[list[CameraImage]]
    texts: list[list[TextMessage]]
    #: The drive's projection (origin = first valid fix), None until a valid fix has been seen.
    projection: LocalProjection | None
    #: The gap this block's segment starts after (None for the drive's first segment).
    gap: Gap | None = None

    def __len__(self) -> int:
        return len(self.observations)

    def bundles(self) -> Iterator[FrameBundle]:
        """The block frame by frame, as :class:`FrameBundle` s."""
        for i in range(len(self)):
            yield FrameBundle(self.observations.frame(i), self.fixes[i], self.images[i], self.texts[i])


@dataclass(frozen=True, slots=True)
class FrameBundle:
    """One tick: the estimator's observation and the raw messages that fell in its interval."""

    observation: Observation
    fixes: list[GpsFix] = field(default_factory=list)
    images: list[CameraImage] = field(default_factory=list)
    texts: list[TextMessage] = field(default_factory=list)


@dataclass
class AlignStats:
    frames: int = 0
    segments: int = 0
    fixes: int = 0
    invalid_fixes: int = 0
    #: records earlier than one before them (the reader counts and reports them)
    late_records: int = 0
    #: IMU samples of signals the CAN signal map provides (CAN wins)
    imu_overridden: int = 0

    def warnings(self, path: object) -> list[str]:
        lines = []
        if self.fixes and self.invalid_fixes == self.fixes:
            lines.append(f"{path}: no valid GPS fix in {self.fixes} fixes: no position, no map")
        elif self.invalid_fixes:
            lines.append(f"{path}: {self.invalid_fixes} of {self.fixes} GPS fixes invalid (no fix, "
                         "non-finite, out of range or at (0, 0)) and skipped")
        return lines


class Aligner:
    """Fixed-rate frames from time-ordered records; one instance per drive.

    ``can_stats`` counts this drive's CAN decoding (the decoder itself is shared by a run).
    """

    def __init__(
        self, decoder: CanDecoder, rate_hz: float = 10.0, block_frames: int = DEFAULT_BLOCK_FRAMES
    ) -> None:
        if not (rate_hz > 0 and math.isfinite(rate_hz)):
            raise ValueError(f"frame rate must be positive and finite, not {rate_hz}")
        if block_frames < 1:
            raise ValueError(f"block_frames must be >= 1, not {block_frames}")
        self.decoder = decoder
        self.rate_hz = rate_hz
        self.period_ns = round(1e9 / rate_hz)
        if self.period_ns < 1:
            raise ValueError(f"frame rate {rate_hz} Hz is above 1 GHz")
        self.block_frames = block_frames
        self.stats = AlignStats()
        self.can_stats = CanStats()
        self._projection: LocalProjection | None = None
        self._can_signals = frozenset(decoder.signals)

    @property
    def projection(self) -> LocalProjection | None:
        """The drive's projection once a valid fix was seen (the blocks carry it forward too)."""
        return self._projection

    def reading_state(self) -> tuple[AlignStats, CanStats, LocalProjection | None]:
        """What aligning a drive found, for the aligner of a process that did not read it."""
        return self.stats, self.can_stats, self._projection

    def adopt_reading(self, state: tuple[AlignStats, CanStats, LocalProjection | None]) -> None:
        """Take over another aligner's :meth:`reading_state` (:mod:`replay.ahead`)."""
        self.stats, self.can_stats, self._projection = state

    # --- the two ways out: blocks (the pipeline) and frames (notebooks, tests) ---

    def blocks(self, records: Iterable[DriveRecord]) -> Iterator[AlignedBlock]:
        """Blocks of at most ``block_frames`` frames, in order, each once all its records are seen."""
        state: _Pending | None = None
        next_index = 0
        gap: Gap | None = None
        last_time = 0
        for record in records:
            if isinstance(record, Gap):
                if state is not None:
                    yield from self._close(state, last_time)
                    next_index = state.next_index
                    state = None
                gap = record
                continue
            key = int(record.t_ns[0]) if isinstance(record, CanBatch | SignalSamples) else record.t_ns
            if state is None:
                state = _Pending(t0_ns=key, first_index=next_index, gap=gap)
                self.stats.segments += 1
                gap = None
                last_time = key
            if key < last_time:
                # Late (the reader keeps time order but for records far behind their log time):
                # placed at the latest time seen, so where it lands never depends on the blocks.
                self.stats.late_records += 1
            key = max(key, state.horizon)
            state.horizon = key
            self._add(state, record, key)
            last_time = max(last_time, _last_time(record))
            complete = (key - 1 - state.t0_ns) // self.period_ns  # every tick before `key` is done
            while complete - state.next_tick + 1 >= self.block_frames:
                yield self._finalise(state, state.next_tick + self.block_frames - 1)
        if state is not None:
            yield from self._close(state, last_time)

    def frames(self, records: Iterable[DriveRecord]) -> Iterator[FrameBundle]:
        """The same frames one by one (:class:`FrameBundle`), for notebooks and tests."""
        for block in self.blocks(records):
            yield from block.bundles()

    # --- collecting ---

    def _add(self, state: _Pending, record: DriveRecord, floor_ns: int) -> None:
        """Keep *record* for the ticks to come; no time of it counts as earlier than *floor_ns*."""
        if isinstance(record, CanBatch):
            for name, (t_ns, values) in self.decoder.decode(record, self.can_stats).items():
                state.samples[name].append((np.maximum(t_ns, floor_ns), values))
        elif isinstance(record, SignalSamples):
            for name, values in record.values.items():
                if name not in state.samples:
                    continue
                if name in self._can_signals:
                    self.stats.imu_overridden += len(values)
                    continue
                t_ns = np.maximum(np.asarray(record.t_ns, np.int64), floor_ns)
                state.samples[name].append((t_ns, np.asarray(values, np.float64)))
        else:
            state.others.append((max(_last_time(record), floor_ns), record))

    # --- emitting ---

    def _close(self, state: _Pending, last_time: int) -> Iterator[AlignedBlock]:
        """The segment's remaining ticks: up to the last tick at or before the last record.

        A segment of D seconds gives floor(D * rate) + 1 frames; records of the partial interval
        after the last tick (under one period) join the final frame.
        """
        final = max((last_time - state.t0_ns) // self.period_ns, state.next_tick)
        while final - state.next_tick + 1 > self.block_frames:
            yield self._finalise(state, state.next_tick + self.block_frames - 1)
        yield self._finalise(state, final, closing=True)

    def _finalise(self, state: _Pending, last_tick: int, closing: bool = False) -> AlignedBlock:
        """Emit ticks ``state.next_tick .. last_tick`` (``closing``: the segment's last ones)."""
        first = state.next_tick
        ticks = state.t0_ns + np.arange(first, last_tick + 1, dtype=np.int64) * self.period_ns
        values, ages = self._signal_table(state, ticks)
        per_tick = self._distribute(state, first, last_tick, closing)
        n = len(ticks)
        fixes: list[list[GpsFix]] = [[] for _ in range(n)]
        images: list[list[CameraImage]] = [[] for _ in range(n)]
        texts: list[list[TextMessage]] = [[] for _ in range(n)]
        by_type: dict[type, list[list[Any]]] = {GpsFix: fixes, CameraImage: images, TextMessage: texts}
        for row, raw in per_tick:
            for r in raw:
                by_type[type(r)][row].append(r)
        gps = self._measure(fixes, n)
        observations = ObservationBlock(
            index=state.first_index + np.arange(first, last_tick + 1, dtype=np.int64),
            t_ns=ticks,
            signals=values,
            ages_s=ages,
            gps=gps,
            segment=self.stats.segments - 1,
            segment_start=first == 0,
        )
        self.stats.frames += n
        state.next_tick = last_tick + 1
        gap = state.gap if first == 0 else None
        return AlignedBlock(observations, fixes, images, texts, self._projection, gap)

    def _signal_table(self, state: _Pending, ticks: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(ticks x signals) latest values and ages."""
        values = np.full((len(ticks), len(SIGNAL_NAMES)), np.nan)
        ages = np.full((len(ticks), len(SIGNAL_NAMES)), np.inf)
        horizon = int(ticks[-1])
        for column, name in enumerate(SIGNAL_NAMES):
            latest_t, latest_v = state.latest[name]
            chunks = state.samples[name]
            if not chunks and latest_t == _NEVER:
                continue
            t = np.concatenate([np.array([latest_t], np.int64), *(c[0] for c in chunks)])
            v = np.concatenate([np.array([latest_v]), *(c[1] for c in chunks)])
            if (np.diff(t) < 0).any():  # several CAN topics, or a late batch
                order = np.argsort(t, kind="stable")
                t, v = t[order], v[order]
            index = np.searchsorted(t, ticks, side="right") - 1  # >= 0: the sentinel is oldest
            seen = t[index] != _NEVER
            values[:, column] = np.where(seen, v[index], np.nan)
            ages[seen, column] = (ticks[seen] - t[index][seen]) / 1e9
            done = int(np.searchsorted(t, horizon, side="right"))
            state.latest[name] = (int(t[done - 1]), float(v[done - 1]))
            state.samples[name] = [(t[done:], v[done:])] if done < len(t) else []
        return values, ages

    def _distribute(
        self, state: _Pending, first: int, last: int, closing: bool = False
    ) -> list[tuple[int, list[DriveRecord]]]:
        """Assign pending non-CAN records to the ticks ``first..last`` (the rest stay pending):
        ``(row, its records in time order)`` for each row that has any, rows ascending.

        ``closing``: no tick follows, so records after ``last`` go to the final tick, not lost.
        """
        buckets: dict[int, list[DriveRecord]] = {}
        keep: list[tuple[int, DriveRecord]] = []
        for t_ns, record in state.others:
            tick = -(-(t_ns - state.t0_ns) // self.period_ns)  # first tick at or after it
            if tick > last and not closing:
                keep.append((t_ns, record))
                continue
            buckets.setdefault(max(min(tick, last), first) - first, []).append(record)
        state.others = keep
        for bucket in buckets.values():
            bucket.sort(key=_last_time)
        return sorted(buckets.items())

    def _measure(self, fixes: list[list[GpsFix]], n: int) -> GpsBlock:
        """The block's GPS rows: each frame's newest valid fix, projected (one call per block)."""
        gps = GpsBlock.empty(n)
        rows: list[int] = []
        for row, frame_fixes in enumerate(fixes):
            if not frame_fixes:
                continue
            self.stats.fixes += len(frame_fixes)
            valid = [f for f in frame_fixes if valid_fix(f)]
            self.stats.invalid_fixes += len(frame_fixes) - len(valid)
            if not valid:
                continue
            fix = max(valid, key=_last_time)
            if self._projection is None:
                first = min(valid, key=_last_time)
                self._projection = LocalProjection(first.lat, first.lon)
                logger.info("local projection origin: lat %.7f lon %.7f", first.lat, first.lon)
            rows.append(row)
            gps.t_ns[row] = fix.t_ns
            gps.lat[row], gps.lon[row], gps.alt[row] = fix.lat, fix.lon, fix.alt
            if fix.covariance is not None:
                c = fix.covariance  # row-major 3x3 ENU: the horizontal block is east/north
                gps.covariance[row] = ((c[0], c[1]), (c[3], c[4]))
        if rows and self._projection is not None:
            gps.has_fix[rows] = True
            gps.x[rows], gps.y[rows] = self._projection.to_local(gps.lat[rows], gps.lon[rows])
        return gps

    def warnings(self, path: str | Path) -> list[str]:
        """This drive's alignment and CAN decoding warnings, one line each."""
        return [*self.stats.warnings(path), *self.can_stats.warnings(path, tuple(self.decoder.signals))]


def _last_time(record: DriveRecord) -> int:
    if isinstance(record, CanBatch | SignalSamples):
        return int(record.t_ns[-1])
    return int(record.t_ns)


class _Pending:
    """What the aligner holds between ticks of one segment: undistributed records and samples."""

    def __init__(self, t0_ns: int, first_index: int, gap: Gap | None) -> None:
        self.t0_ns = t0_ns
        self.first_index = first_index
        self.gap = gap
        self.next_tick = 0
        self.samples: dict[str, list[tuple[np.ndarray, np.ndarray]]] = {n: [] for n in SIGNAL_NAMES}
        self.latest: dict[str, tuple[int, float]] = {n: (_NEVER, float("nan")) for n in SIGNAL_NAMES}
        self.others: list[tuple[int, DriveRecord]] = []  # (time it counts at, record)
        self.horizon = t0_ns  # the latest record time seen in this segment

    @property
    def next_index(self) -> int:
        return self.first_index + self.next_tick
