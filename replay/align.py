"""Time alignment: a drive's records in, one :class:`FrameBundle` per fixed-rate tick out.

Ticks are ``t0 + k * period`` from the time of the drive's first record (default 10 Hz). Frame
``k`` holds:

* ``observation.signals[s]``: the latest value of canonical signal ``s`` decoded at or before the
  tick (NaN if never seen), and ``ages_s[s]`` its age in seconds (inf if never seen);
* ``observation.gps``: the newest valid fix (``status >= 0``) that fell in ``(T[k-1], T[k]]``,
  projected with :attr:`Aligner.projection` (origin = the drive's first valid fix);
* ``observation.external``: the latest ECS/TCS strings seen so far;
* ``fixes``, ``images``, ``texts``: the raw records that fell in ``(T[k-1], T[k]]`` (frame 0
  takes everything at ``t0``).

Records come in time order (:meth:`replay.sources.Drive.records`), so tick ``T`` is complete as
soon as a record later than ``T`` arrives: later records (and the frames of a later CAN batch)
are all later than that. Ticks are finalised in blocks of :data:`BLOCK_TICKS`, vectorised with
``np.searchsorted``, so frames lag records by at most a block plus one CAN batch and memory stays
bounded. After the last record the final partial interval is closed by one more tick.
"""

from __future__ import annotations

import logging
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field

import numpy as np

from estimator.observation import CANONICAL_SIGNALS, GpsMeasurement, Observation
from geo.projection import LocalProjection
from replay.can import CanDecoder
from replay.records import CameraImage, CanBatch, DriveRecord, GpsFix, TextMessage

logger = logging.getLogger(__name__)

#: Ticks finalised together (1.6 s at 10 Hz): amortises the numpy calls over many frames.
BLOCK_TICKS = 16
_NEVER = np.iinfo(np.int64).min  # "time" of a signal never received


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
    fixes: int = 0
    invalid_fixes: int = 0
    late_records: int = 0  # arrived after their tick was already emitted; given to the next frame


class Aligner:
    """Fixed-rate frames from time-ordered records; one instance per drive."""

    def __init__(self, decoder: CanDecoder, rate_hz: float = 10.0) -> None:
        if not rate_hz > 0:
            raise ValueError(f"frame rate must be positive, not {rate_hz}")
        self.decoder = decoder
        self.rate_hz = rate_hz
        self.period_ns = round(1e9 / rate_hz)
        self.projection: LocalProjection | None = None
        self.stats = AlignStats()
        self._names = tuple(CANONICAL_SIGNALS)

    def frames(self, records: Iterable[DriveRecord]) -> Iterator[FrameBundle]:
        """Frames in order, each as soon as every record up to its tick has been seen."""
        state: _Pending | None = None
        last_time = 0
        for record in records:
            key = int(record.t_ns[0]) if isinstance(record, CanBatch) else record.t_ns
            if state is None:
                state = _Pending(self._names, t0_ns=key)
            self._add(state, record)
            last_time = max(last_time, int(record.t_ns[-1]) if isinstance(record, CanBatch) else key)
            # every tick before `key` is complete
            complete = (key - 1 - state.t0_ns) // self.period_ns
            if complete - state.next_tick + 1 >= BLOCK_TICKS:
                yield from self._finalise(state, complete)
        if state is None:
            return
        # The last tick at or before the last record: a drive of D seconds gives floor(D * rate) + 1
        # frames. Records of the partial interval after it (under one period) join the final frame.
        final = (last_time - state.t0_ns) // self.period_ns
        yield from self._finalise(state, max(final, state.next_tick), closing=True)

    # --- collecting ---

    def _add(self, state: _Pending, record: DriveRecord) -> None:
        if isinstance(record, CanBatch):
            for name, (t_ns, values) in self.decoder.decode(record).items():
                state.samples[name].append((t_ns, values))
        else:
            state.others.append(record)

    # --- emitting ---

    def _finalise(self, state: _Pending, last_tick: int, closing: bool = False) -> Iterator[FrameBundle]:
        """Emit ticks ``state.next_tick .. last_tick`` (``closing``: the drive's last ones)."""
        first = state.next_tick
        if last_tick < first:
            return
        ticks = state.t0_ns + np.arange(first, last_tick + 1, dtype=np.int64) * self.period_ns
        values, ages = self._signal_table(state, ticks)
        per_tick = self._distribute(state, first, last_tick, closing)
        for row, tick_index in enumerate(range(first, last_tick + 1)):
            raw = per_tick[row]
            fixes = [r for r in raw if isinstance(r, GpsFix)]
            texts = [r for r in raw if isinstance(r, TextMessage)]
            for text in texts:
                state.external[text.role] = text.text
            observation = Observation(
                index=tick_index,
                t_ns=int(ticks[row]),
                signals=dict(zip(self._names, values[row], strict=True)),
                ages_s=dict(zip(self._names, ages[row], strict=True)),
                gps=self._measurement(fixes),
                external=dict(state.external),
            )
            self.stats.frames += 1
            yield FrameBundle(observation, fixes, [r for r in raw if isinstance(r, CameraImage)], texts)
        state.next_tick = last_tick + 1

    def _signal_table(
        self, state: _Pending, ticks: np.ndarray
    ) -> tuple[list[list[float]], list[list[float]]]:
        """(ticks x signals) latest values and ages, as nested lists (cheap to zip into dicts)."""
        values = np.full((len(ticks), len(self._names)), np.nan)
        ages = np.full((len(ticks), len(self._names)), np.inf)
        horizon = int(ticks[-1])
        for column, name in enumerate(self._names):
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
        return values.tolist(), ages.tolist()

    def _distribute(
        self, state: _Pending, first: int, last: int, closing: bool = False
    ) -> list[list[DriveRecord]]:
        """Assign pending non-CAN records to the ticks ``first..last`` (the rest stay pending).

        ``closing``: no tick follows, so records after ``last`` go to the final tick, not lost.
        """
        buckets: list[list[DriveRecord]] = [[] for _ in range(last - first + 1)]
        keep: list[DriveRecord] = []
        for record in state.others:
            assert not isinstance(record, CanBatch)
            tick = -(-(record.t_ns - state.t0_ns) // self.period_ns)  # first tick at or after it
            if tick > last and not closing:
                keep.append(record)
                continue
            tick = min(tick, last)
            if tick < first:
                self.stats.late_records += 1
                tick = first
            buckets[tick - first].append(record)
        state.others = keep
        for bucket in buckets:
            bucket.sort(key=lambda r: r.t_ns)
        return buckets

    def _measurement(self, fixes: list[GpsFix]) -> GpsMeasurement | None:
        self.stats.fixes += len(fixes)
        valid = [f for f in fixes if f.status >= 0]
        self.stats.invalid_fixes += len(fixes) - len(valid)
        if not valid:
            return None
        fix = max(valid, key=lambda f: f.t_ns)
        if self.projection is None:
            first = min(valid, key=lambda f: f.t_ns)
            self.projection = LocalProjection(first.lat, first.lon)
            logger.info("local projection origin: lat %.7f lon %.7f", first.lat, first.lon)
        x, y = self.projection.point_to_local(fix.lat, fix.lon)
        covariance = None
        if fix.covariance is not None:
            c = fix.covariance  # row-major 3x3 ENU: the horizontal block is east/north
            covariance = ((c[0], c[1]), (c[3], c[4]))
        return GpsMeasurement(fix.t_ns, fix.lat, fix.lon, fix.alt, x, y, covariance)


class _Pending:
    """What the aligner holds between ticks: undistributed records and undecided samples."""

    def __init__(self, names: tuple[str, ...], t0_ns: int) -> None:
        self.t0_ns = t0_ns
        self.next_tick = 0
        self.samples: dict[str, list[tuple[np.ndarray, np.ndarray]]] = {n: [] for n in names}
        self.latest: dict[str, tuple[int, float]] = {n: (_NEVER, float("nan")) for n in names}
        self.others: list[DriveRecord] = []
        self.external: dict[str, str] = {}
