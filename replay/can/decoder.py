"""Canonical signals from raw CAN frames: :class:`CanDecoder` (one vehicle) and :class:`CanStats`
(what one drive's decoding skipped or dropped).

A decoder is built once per run from a DBC file and a signal map and shared by every drive (and
shipped to worker processes: it is picklable and holds no per-drive state). Each call of
:meth:`CanDecoder.decode` turns a whole :class:`~replay.records.CanBatch` into arrays at once and
counts into the caller's :class:`CanStats`:

* remote (RTR) and error frames carry no signal: skipped and counted (``rtr_frames``,
  ``error_frames``);
* frames whose ID the DBC does not define are skipped (``unknown_frames``, per ID in
  ``unknown_ids``);
* a multiplexed signal is read only from the frames whose multiplexer value selects it (and whose
  own multiplexer, when nested, is selected in turn); other frames simply do not carry it;
* a frame shorter (``dlc``) than the bytes a signal (or its multiplexer) needs is dropped for that
  signal (``short``);
* a value outside the DBC's ``[min|max]`` range of its signal is dropped (``out_of_range``), so
  the aligner keeps the previous good value and its age grows; ``[0|0]`` in any spelling is no
  range;
* a non-finite value (an IEEE float signal holding NaN or inf, or a conversion that overflows) is
  dropped (``non_finite``).
"""

from __future__ import annotations

import logging
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from replay.can import layout as bits
from replay.can.dbc import LoadedDbc, load_dbc
from replay.can.layout import LayoutError, MuxCondition, SignalLayout, layout_of
from replay.can.signal_map import MapEntry, load_signal_map
from replay.errors import SignalMapError
from replay.records import CanBatch

logger = logging.getLogger(__name__)

DATA_DIR = Path(__file__).resolve().parent.parent / "data"
DEFAULT_DBC = DATA_DIR / "reference_vehicle.dbc"
DEFAULT_SIGNALS = DATA_DIR / "reference_signals.toml"

SignalSeries = tuple[np.ndarray, np.ndarray]  # (t_ns int64, value float64)
#: How deep multiplexers may nest before the DBC is taken to be circular.
MAX_MUX_DEPTH = 16


@dataclass(frozen=True, slots=True)
class SignalSpec:
    """One canonical signal: where its DBC signal lies and the map's ``* scale + offset``."""

    canonical: str
    layout: SignalLayout
    scale: float  # signal map: canonical = decoded * scale + offset
    offset: float

    @property
    def message(self) -> str:
        return self.layout.message

    @property
    def signal(self) -> str:
        return self.layout.name


@dataclass
class CanStats:
    """What one drive's CAN decoding counted (see the module docstring); the caller owns one per drive."""

    frames: int = 0
    unknown_frames: int = 0
    unknown_ids: Counter[int] = field(default_factory=Counter)
    rtr_frames: int = 0
    error_frames: int = 0
    out_of_range: Counter[str] = field(default_factory=Counter)
    non_finite: Counter[str] = field(default_factory=Counter)
    short: Counter[str] = field(default_factory=Counter)
    decoded: Counter[str] = field(default_factory=Counter)

    def merge(self, other: CanStats) -> None:
        """Add ``other``'s counts to these (e.g. the stats of a drive's parts decoded apart)."""
        self.frames += other.frames
        self.unknown_frames += other.unknown_frames
        self.unknown_ids.update(other.unknown_ids)
        self.rtr_frames += other.rtr_frames
        self.error_frames += other.error_frames
        self.out_of_range.update(other.out_of_range)
        self.non_finite.update(other.non_finite)
        self.short.update(other.short)
        self.decoded.update(other.decoded)

    def warnings(self, path: str | Path, signals: Iterable[str] = ()) -> list[str]:
        """One line for each thing decoding skipped or dropped, each starting with ``path``.

        ``signals``: the canonical signals the map provides (:attr:`CanDecoder.signals`), passed
        when the drive has a CAN stream, adds a line naming those that got no value at all.
        """
        lines: list[str] = []
        if self.unknown_frames:
            ids = ", ".join(f"0x{i:X}" for i, _ in self.unknown_ids.most_common(8))
            lines.append(f"{path}: {self.unknown_frames} CAN frames with IDs not in the DBC skipped ({ids})")
        if self.rtr_frames:
            lines.append(f"{path}: {self.rtr_frames} CAN remote (RTR) frames skipped (they carry no data)")
        if self.error_frames:
            lines.append(f"{path}: {self.error_frames} CAN error frames skipped")
        for signal, count in sorted(self.out_of_range.items()):
            if count:
                lines.append(f"{path}: CAN signal {signal}: {count} values outside the DBC range dropped")
        for signal, count in sorted(self.non_finite.items()):
            if count:
                lines.append(f"{path}: CAN signal {signal}: {count} non-finite values (NaN, inf) dropped")
        for signal, count in sorted(self.short.items()):
            if count:
                lines.append(f"{path}: CAN signal {signal}: {count} frames too short to carry it dropped")
        missing = [name for name in signals if self.decoded[name] == 0]
        if missing:
            names = ", ".join(missing)
            lines.append(f"{path}: no values of CAN signal(s) {names}; the estimator runs without them")
        return lines


def frame_key(can_id: np.ndarray | int, is_extended: np.ndarray | bool) -> np.ndarray:
    """One uint64 per frame: the ID with bit 32 set for extended frames (11- and 29-bit IDs apart)."""
    return np.asarray(can_id, np.uint64) | (np.asarray(is_extended, np.uint64) << np.uint64(32))


@dataclass(frozen=True, slots=True)
class _MessagePlan:
    """The mapped signals of one message (frame key)."""

    key: np.uint64
    specs: tuple[SignalSpec, ...]


class CanDecoder:
    """Canonical signals from raw frames, for one vehicle (a DBC file and its signal map).

    Immutable once built, picklable, and shared by every drive of a run: the per-drive counts
    live in the :class:`CanStats` each call of :meth:`decode` is given.
    """

    def __init__(
        self, specs: Sequence[SignalSpec], message_keys: Mapping[str, int], warnings: Sequence[str] = ()
    ) -> None:
        """``message_keys``: every DBC message's name -> :func:`frame_key` (all of them are known IDs)."""
        plans: dict[int, list[SignalSpec]] = {}
        for spec in specs:
            plans.setdefault(message_keys[spec.message], []).append(spec)
        self._plans = tuple(_MessagePlan(np.uint64(key), tuple(group)) for key, group in plans.items())
        self._known_keys = np.array(sorted(set(message_keys.values())), dtype=np.uint64)
        self.specs: tuple[SignalSpec, ...] = tuple(specs)
        self.signals: tuple[str, ...] = tuple(spec.canonical for spec in specs)
        #: what loading the DBC and the map warned about (already logged once by from_files)
        self.warnings: tuple[str, ...] = tuple(warnings)

    @classmethod
    def from_files(
        cls, dbc_path: str | Path | None = None, signals_path: str | Path | None = None
    ) -> CanDecoder:
        """Load and cross-check a DBC and a signal map (None = the reference vehicle in replay/data/).

        Raises :class:`~replay.errors.DbcError` or :class:`~replay.errors.SignalMapError` (both
        :class:`~replay.errors.CanConfigError`) naming the file and the line. Warnings (a DBC
        loaded leniently, a mapped signal with an unusable range) are logged once and kept in
        :attr:`warnings`.
        """
        dbc = Path(dbc_path) if dbc_path is not None else DEFAULT_DBC
        signals = Path(signals_path) if signals_path is not None else DEFAULT_SIGNALS
        loaded = load_dbc(dbc)
        decoder = cls.from_entries(loaded, load_signal_map(signals))
        for line in decoder.warnings:
            logger.warning("%s", line)
        logger.info("CAN decoder: %d signals from %s via %s", len(decoder.specs), dbc, signals)
        return decoder

    @classmethod
    def from_entries(cls, loaded: LoadedDbc, entries: Sequence[MapEntry]) -> CanDecoder:
        """A decoder for ``entries`` (any names; :func:`load_signal_map` checks a map's) of a loaded
        DBC; :class:`~replay.errors.SignalMapError` if the DBC cannot satisfy one. Logs nothing."""
        warnings = loaded.warnings()
        specs = []
        for entry in entries:
            spec, spec_warnings = _signal_spec(entry, loaded)
            specs.append(spec)
            warnings += spec_warnings
        database = loaded.database
        message_keys = {m.name: int(frame_key(m.frame_id, m.is_extended_frame)) for m in database.messages}
        return cls(specs, message_keys, warnings)

    def decode(self, batch: CanBatch, stats: CanStats) -> dict[str, SignalSeries]:
        """Canonical signal -> (t_ns int64, value float64) for the frames of ``batch`` that carry it.

        Counts into ``stats``: the caller's, one per drive (the decoder is shared by a run and holds
        no per-drive state). The returned time arrays may be shared between signals: read only.
        """
        keys = frame_key(batch.can_id, batch.is_extended)
        stats.frames += len(keys)
        if not len(keys):
            return {}
        carries = None  # frames that carry data (not RTR, not error); None = all of them
        if _count(batch.is_error) or _count(batch.is_rtr):
            error = np.asarray(batch.is_error, bool)
            rtr = np.asarray(batch.is_rtr, bool) & ~error
            stats.error_frames += _count(error)
            stats.rtr_frames += _count(rtr)
            carries = ~(error | rtr)
        known = self._known_keys
        at = np.minimum(np.searchsorted(known, keys), len(known) - 1)
        unknown = known[at] != keys
        if carries is not None:
            unknown &= carries
        if _count(unknown):
            ids, counts = np.unique(batch.can_id[unknown], return_counts=True)
            stats.unknown_frames += int(counts.sum())
            stats.unknown_ids.update(dict(zip(ids.tolist(), counts.tolist(), strict=True)))
        out: dict[str, SignalSeries] = {}
        for plan in self._plans:
            match = keys == plan.key
            if carries is not None:
                match &= carries
            rows = np.flatnonzero(match)
            if len(rows):
                _decode_message(plan, batch, rows, stats, out)
        return out


def _decode_message(
    plan: _MessagePlan, batch: CanBatch, rows: np.ndarray, stats: CanStats, out: dict[str, SignalSeries]
) -> None:
    data = batch.data[rows]
    n, width = data.shape
    dlc = batch.dlc[rows]
    t_ns = batch.t_ns[rows]
    shortest = int(dlc.min())
    words: dict[tuple[int, bool], np.ndarray] = {}
    for spec in plan.specs:
        layout = spec.layout
        if layout.bytes_needed > width:  # a CAN FD signal in a classic CAN batch: no frame has it
            stats.short[spec.canonical] += n
            continue
        keep: np.ndarray | None  # None: every frame
        if layout.mux:
            keep, short = _selected(layout, data, dlc, words)
            if short_count := _count(short):
                stats.short[spec.canonical] += short_count
        elif layout.bytes_needed <= shortest:
            keep = None
        else:
            keep = dlc >= layout.bytes_needed
            if short_count := n - _count(keep):
                stats.short[spec.canonical] += short_count
        value = bits.to_physical(layout, bits.read_raw(layout, _word(words, data, layout), data))
        if not layout.always_valid:
            ok = bits.in_range(layout, value)
            if _count(ok) < n:
                bad = ~ok if keep is None else keep & ~ok
                non_finite = _count(bad & ~np.isfinite(value))
                if non_finite:
                    stats.non_finite[spec.canonical] += non_finite
                if outside := _count(bad) - non_finite:
                    stats.out_of_range[spec.canonical] += outside
                keep = ok if keep is None else keep & ok
        canonical, times = (value, t_ns) if keep is None else (value[keep], t_ns[keep])
        if spec.scale != 1 or spec.offset != 0:
            canonical = canonical * spec.scale + spec.offset
            if not layout.always_valid and not np.isfinite(canonical).all():  # overflowed
                finite = np.isfinite(canonical)
                stats.non_finite[spec.canonical] += len(canonical) - _count(finite)
                canonical, times = canonical[finite], times[finite]
        if len(canonical):
            stats.decoded[spec.canonical] += len(canonical)
            out[spec.canonical] = times, canonical


def _count(mask: np.ndarray) -> int:
    return int(np.count_nonzero(mask))


def _word(words: dict[tuple[int, bool], np.ndarray], data: np.ndarray, layout: SignalLayout) -> np.ndarray:
    """The window word of ``layout``, computed once per message and batch."""
    key = (layout.window, layout.big_endian)
    word = words.get(key)
    if word is None:
        word = words[key] = bits.window_word(data, layout.window, layout.big_endian)
    return word


def _selected(
    layout: SignalLayout, data: np.ndarray, dlc: np.ndarray, words: dict[tuple[int, bool], np.ndarray]
) -> tuple[np.ndarray, np.ndarray]:
    """(frames that carry the multiplexed signal, frames too short to tell or to hold it)."""
    alive = np.ones(len(dlc), bool)
    short = np.zeros(len(dlc), bool)
    for condition in reversed(layout.mux):  # the root multiplexer first
        mux = condition.multiplexer
        readable = dlc >= mux.bytes_needed
        short |= alive & ~readable
        value = bits.mux_value(mux, bits.read_raw(mux, _word(words, data, mux), data))
        alive &= readable & np.isin(value, _ids_like(condition.ids, value))
    readable = dlc >= layout.bytes_needed
    short |= alive & ~readable
    return alive & readable, short


def _ids_like(ids: tuple[int, ...], value: np.ndarray) -> np.ndarray:
    if value.dtype == np.uint64:
        return np.array([i for i in ids if i >= 0], np.uint64)
    if value.dtype == np.int64:
        return np.array([i for i in ids if -(2**63) <= i < 2**63], np.int64)
    return np.array(ids, np.float64)


# --- building the specs -----------------------------------------------------------------------


def _signal_spec(entry: MapEntry, loaded: LoadedDbc) -> tuple[SignalSpec, list[str]]:
    """The spec of one map entry, checked against the DBC; and warnings about it."""
    database, dbc = loaded.database, loaded.path
    head = f"{entry.where}: [signals.{entry.canonical}]"
    try:
        message = database.get_message_by_name(entry.message)
    except KeyError as err:
        line = loaded.dropped_messages.get(entry.message)
        if line is not None:
            reason = f"which {dbc}:{line} defines in a statement that could not be read (see the warning)"
        else:
            names = [m.name for m in database.messages]
            reason = f"which {dbc} does not define{_close(entry.message, names)}"
        raise SignalMapError(f"{head} names message {entry.message!r}, {reason}") from err
    try:
        signal = message.get_signal_by_name(entry.signal)
    except KeyError as err:
        line = loaded.dropped_signals.get((entry.message, entry.signal))
        if line is not None:
            reason = f"which {dbc}:{line} defines in a statement that could not be read (see the warning)"
        else:
            names = [s.name for s in message.signals]
            reason = f"which message {entry.message} in {dbc} does not have{_close(entry.signal, names)}"
        raise SignalMapError(f"{head} names signal {entry.signal!r}, {reason}") from err
    try:
        layout = layout_of(message, signal, _mux_chain(message, signal))
    except LayoutError as err:
        raise SignalMapError(f"{head} {message.name}.{signal.name} in {dbc}: {err}") from err
    warnings = []
    low, high = signal.minimum, signal.maximum
    if low is not None and high is not None and float(low) > float(high):
        warnings.append(f"{dbc}: signal {message.name}.{signal.name} ({entry.canonical}) has the range "
                        f"[{low}|{high}], minimum above maximum: read as no range")
    return SignalSpec(entry.canonical, layout, entry.scale, entry.offset), warnings


def _mux_chain(message: Any, signal: Any) -> tuple[MuxCondition, ...]:
    """The multiplexers that select ``signal``, nearest first (``()`` if it is not multiplexed)."""
    chain: list[MuxCondition] = []
    current = signal
    while current.multiplexer_signal is not None:
        if len(chain) >= MAX_MUX_DEPTH:
            raise LayoutError(f"multiplexers nest more than {MAX_MUX_DEPTH} deep (circular?)")
        try:
            parent = message.get_signal_by_name(current.multiplexer_signal)
        except KeyError as err:
            missing = current.multiplexer_signal
            raise LayoutError(f"its multiplexer {missing!r} is not in the message") from err
        if not parent.is_multiplexer:
            raise LayoutError(
                f"{current.name} is multiplexed by {parent.name}, which the DBC does not mark as a "
                "multiplexer ('M'), so it is never decoded (cantools neither); mark it 'M' in the DBC"
            )
        if not current.multiplexer_ids:
            raise LayoutError(f"{current.name} is multiplexed by {parent.name} but has no multiplexer value")
        chain.append(MuxCondition(layout_of(message, parent), tuple(int(i) for i in current.multiplexer_ids)))
        current = parent
    return tuple(chain)


def _close(word: str, names: list[str]) -> str:
    import difflib

    close = difflib.get_close_matches(word, names, n=1)
    return f" (did you mean {close[0]!r}?)" if close else ""
