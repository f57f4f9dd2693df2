"""Ground-truth labels: the contract's CSV ``start_ns,end_ns,maneuver``, one labelled interval a row.

Time that no row covers is ``Straight`` (the paper's "Continue"). Intervals are half-open,
``[start_ns, end_ns)``, on the drive's clock. Rows may come in any order but must not overlap: the
truth has one value at each instant, so an overlap is a labelling mistake worth reporting.
"""

from __future__ import annotations

import csv
import itertools
import logging
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np

from estimator.vocabulary import MANEUVERS, STRAIGHT
from replay.errors import LabelsError

logger = logging.getLogger(__name__)

HEADER = ("start_ns", "end_ns", "maneuver")


@dataclass(frozen=True, slots=True)
class LabelInterval:
    """One labelled row: the driver performed ``maneuver`` during ``[start_ns, end_ns)``."""

    start_ns: int
    end_ns: int
    maneuver: str
    #: 1-based line in the CSV (for messages); 0 when built in code.
    line: int = 0


@dataclass(frozen=True, slots=True)
class Labels:
    """The labelled intervals of one drive, sorted by start and non-overlapping."""

    path: Path | None
    intervals: tuple[LabelInterval, ...]

    def truth_at(self, t_ns: Sequence[int] | np.ndarray) -> list[str]:
        """The labelled maneuver at each time of *t_ns*; uncovered time is ``Straight``.

        Parameters
        ----------
        t_ns : array-like of int, shape (N,)
            Times on the drive's clock, in any order.
        """
        times = np.asarray(t_ns, dtype=np.int64)
        truth = [STRAIGHT] * len(times)
        if not self.intervals or len(times) == 0:
            return truth
        starts = np.array([iv.start_ns for iv in self.intervals], dtype=np.int64)
        ends = np.array([iv.end_ns for iv in self.intervals], dtype=np.int64)
        # The candidate interval is the last one starting at or before t; sorted, non-overlapping.
        index = np.searchsorted(starts, times, side="right") - 1
        covered = (index >= 0) & (times < ends[np.clip(index, 0, None)])
        for i in np.flatnonzero(covered):
            truth[i] = self.intervals[index[i]].maneuver
        return truth


def load_labels(path: str | Path) -> Labels:
    """Read and validate a labels CSV; raise :class:`LabelsError` naming the file and line."""
    path = Path(path)
    try:
        # utf-8-sig: a byte-order mark (spreadsheets write one) is not part of the header
        with path.open(newline="", encoding="utf-8-sig") as handle:
            rows = list(csv.reader(handle))
    except OSError as err:
        raise LabelsError(f"{path}: cannot read labels ({err.strerror or err})") from err
    except UnicodeDecodeError as err:
        raise LabelsError(f"{path}: labels file is not UTF-8 text") from err
    if not rows or tuple(cell.strip() for cell in rows[0]) != HEADER:
        raise LabelsError(f"{path}:1: expected the header {','.join(HEADER)}")
    intervals = []
    for line_number, row in enumerate(rows[1:], start=2):
        if not row or all(not cell.strip() for cell in row):
            continue  # blank lines are harmless
        intervals.append(_parse_row(path, line_number, row))
    return Labels(path=path, intervals=_sorted_checked(path, intervals))


def require_overlap(labels: Labels | None, drive: _Span) -> None:
    """Refuse labels none of whose intervals overlaps the drive's time span (another clock, another
    drive): scored, they would make every frame ``Straight`` and report "0/0 events". Labels partly
    outside the drive are fine; labels without intervals (all ``Straight``) too."""
    if labels is None or not labels.intervals:
        return
    start, end = drive.start_ns, drive.end_ns
    if any(iv.start_ns <= end and iv.end_ns > start for iv in labels.intervals):
        return
    first, last = labels.intervals[0].start_ns, max(iv.end_ns for iv in labels.intervals)
    why = (
        "the drive is damaged and could be read only in part: the labels may be of the part lost"
        if getattr(drive, "partial", False)
        else "labels of another drive or on another clock?"
    )
    raise LabelsError(
        f"{labels.path or '<labels>'}: no labelled interval overlaps the drive {drive.path} "
        f"(labels {first}..{last} ns, drive {start}..{end} ns): {why}"
    )


class _Span(Protocol):
    """What :func:`require_overlap` needs of a drive (:class:`replay.sources.Drive`)."""

    path: Path
    start_ns: int
    end_ns: int


def labels_from_intervals(intervals: Sequence[LabelInterval]) -> Labels:
    """Build validated :class:`Labels` from intervals made in code (the simulator, tests)."""
    for interval in intervals:
        _check_interval(None, interval)
    return Labels(path=None, intervals=_sorted_checked(None, list(intervals)))


def write_labels(path: str | Path, intervals: Sequence[LabelInterval]) -> None:
    """Write *intervals* as a contract labels CSV (sorted by start)."""
    with Path(path).open("w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(HEADER)
        for iv in sorted(intervals, key=lambda iv: iv.start_ns):
            writer.writerow((iv.start_ns, iv.end_ns, iv.maneuver))


def _parse_row(path: Path, line: int, row: list[str]) -> LabelInterval:
    if len(row) != 3:
        raise LabelsError(f"{path}:{line}: expected 3 fields start_ns,end_ns,maneuver, got {len(row)}")
    start_text, end_text, maneuver = (cell.strip() for cell in row)
    try:
        start_ns, end_ns = int(start_text), int(end_text)
    except ValueError as err:
        raise LabelsError(
            f"{path}:{line}: times must be integer nanoseconds, got {start_text!r}, {end_text!r}"
        ) from err
    interval = LabelInterval(start_ns, end_ns, maneuver, line)
    _check_interval(path, interval)
    return interval


def _where(path: Path | None, interval: LabelInterval) -> str:
    return f"{path or '<labels>'}:{interval.line}" if interval.line else f"{path or '<labels>'}"


def _check_interval(path: Path | None, interval: LabelInterval) -> None:
    if interval.maneuver not in MANEUVERS:
        raise LabelsError(
            f"{_where(path, interval)}: unknown maneuver {interval.maneuver!r}; "
            f"expected one of {', '.join(MANEUVERS)}"
        )
    if interval.end_ns <= interval.start_ns:
        raise LabelsError(
            f"{_where(path, interval)}: end_ns {interval.end_ns} is not after start_ns {interval.start_ns}"
        )


def _sorted_checked(path: Path | None, intervals: list[LabelInterval]) -> tuple[LabelInterval, ...]:
    ordered = sorted(intervals, key=lambda iv: (iv.start_ns, iv.end_ns))
    for before, after in itertools.pairwise(ordered):
        if after.start_ns < before.end_ns:
            raise LabelsError(
                f"{_where(path, after)}: interval {after.start_ns}..{after.end_ns} ({after.maneuver}) "
                f"overlaps {before.start_ns}..{before.end_ns} ({before.maneuver})"
                + (f" on line {before.line}" if before.line else "")
            )
    return tuple(ordered)
