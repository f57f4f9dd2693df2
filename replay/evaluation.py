"""Evaluation of the estimate against ground truth: the contract's figures and the mismatch stretches.

Pure Python on per-frame sequences (no rerun, no I/O but the CSV writer). One drive is evaluated
online by :class:`DriveEvaluator` (one call per frame, memory in the number of events and mismatch
stretches, not frames); several drives are combined by adding their counts (:func:`combine`), never
by averaging their figures, and :func:`report` turns counts into the contract's JSON object.

Definitions (the contract's "Evaluation output"):

- ``frames``: estimator observations; ``frame_accuracy`` = frames where estimate == truth / frames.
- per maneuver *m*: ``support`` = frames whose truth is *m*; ``precision`` = TP / frames estimated
  *m*; ``recall`` = TP / support; ``f1`` their harmonic mean. An undefined ratio (0/0) is 0.0, as
  scikit-learn's ``zero_division=0``. ``per_maneuver`` lists the maneuvers that occur in the truth or
  the estimate; ``macro_f1`` is the mean F1 over maneuvers with support > 0 (a maneuver the drive
  never contains says nothing about how well it is recognised).
- an **event** is one labelled interval of a maneuver other than ``Straight``. With the labels
  (``DriveEvaluator(intervals=...)``) these are exactly the CSV's intervals that overlap the replayed
  span; without them, the maximal runs of one non-``Straight`` maneuver in the per-frame truth. It is
  **detected** when the estimate names its maneuver at some frame inside it; its **latency** is the
  time from the interval's start to that first frame; ``mean_latency_s`` is the mean over detected
  events (``None`` when none was detected).
- ``false``: estimated events (maximal runs of one non-``Straight`` maneuver in the estimate) that
  overlap no labelled interval of that maneuver (in time with the labels, in frames without).
"""

from __future__ import annotations

import bisect
import csv
from collections import Counter
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from estimator.attribution import MarginSummary
from estimator.vocabulary import MANEUVERS, RC_UNKNOWN, STRAIGHT
from replay.labels import LabelInterval

NS_PER_S = 1e9


@dataclass(frozen=True, slots=True)
class MismatchSegment:
    """A contiguous stretch of frames where the estimate differs from the truth.

    A stretch is split where the truth, the estimate or ``truth_in_dss`` changes, so each record
    has one explanation. ``rc`` and ``members`` are those of its first frame. ``end_ns`` and
    ``end_frame`` are exclusive: the first frame after the stretch (for a stretch that runs to the
    end of the drive, one frame period after its last frame).
    """

    start_ns: int
    end_ns: int
    start_frame: int
    end_frame: int
    truth: str
    estimate: str
    rc: str
    members: tuple[str, ...]
    truth_in_dss: bool
    #: why the estimate won (replay.explain.StretchExplainer): the mean margin's parts, and as a line
    attribution: MarginSummary | None = None
    explanation: str = ""

    @property
    def frames(self) -> int:
        return self.end_frame - self.start_frame

    @property
    def duration_s(self) -> float:
        return (self.end_ns - self.start_ns) / NS_PER_S

    def describe(self) -> str:
        """One line, e.g. ``RightTurn shown as Straight for 2.3 s; RC Road; RightTurn not in the DSS``."""
        why = "in the DSS" if self.truth_in_dss else "not in the DSS"
        return (
            f"{self.truth} shown as {self.estimate} for {self.duration_s:.1f} s "
            f"(frames {self.start_frame}–{self.end_frame - 1}); RC {self.rc}; "
            f"{self.truth} {why} {{{', '.join(self.members)}}}"
        )


@dataclass(frozen=True, slots=True)
class DriveCounts:
    """Additive counts behind the figures; :func:`combine` sums them over drives."""

    drives: int = 0
    frames: int = 0
    #: (truth, estimate) -> frames
    confusion: Mapping[tuple[str, str], int] = field(default_factory=dict)
    events_total: int = 0
    events_detected: int = 0
    events_false: int = 0
    latency_sum_ns: int = 0


@dataclass(frozen=True, slots=True)
class EventRecord:
    """One labelled event (an interval of a maneuver other than Straight) and whether it was found."""

    maneuver: str
    start_ns: int
    end_ns: int
    detected: bool
    #: time from the event's start to the first frame whose estimate names it (None: missed)
    latency_ns: int | None


@dataclass(frozen=True, slots=True)
class DriveEvaluation:
    """One drive's counts, its mismatch stretches and its labelled events."""

    counts: DriveCounts
    segments: tuple[MismatchSegment, ...]
    events: tuple[EventRecord, ...] = ()


class _OpenMismatch:
    __slots__ = ("key", "members", "rc", "start_frame", "start_ns")

    def __init__(self, key: tuple[str, str, bool], t_ns: int, frame: int, rc: str, members: tuple[str, ...]):
        self.key, self.start_ns, self.start_frame, self.rc, self.members = key, t_ns, frame, rc, members

    def close(self, end_ns: int, end_frame: int) -> MismatchSegment:
        truth, estimate, in_dss = self.key
        return MismatchSegment(
            self.start_ns, end_ns, self.start_frame, end_frame, truth, estimate, self.rc, self.members, in_dss
        )


class DriveEvaluator:
    """Evaluate one drive online: call :meth:`add` once per frame in time order, then :meth:`finish`.

    Parameters
    ----------
    intervals : sequence of LabelInterval, optional
        The drive's labelled intervals (``Labels.intervals``). With them, events and false events
        follow the labels exactly; without them they come from runs of the per-frame truth.
    """

    def __init__(self, intervals: Sequence[LabelInterval] | None = None) -> None:
        self._confusion: Counter[tuple[str, str]] = Counter()
        self._frames = 0
        self._first_t: int | None = None
        self._last_t: int | None = None
        self._last_frame: int | None = None
        self._period_ns = 0
        # events: key -> latency (ns) once detected; keys are interval indices or truth-run numbers
        self._latency: dict[int, int] = {}
        self._labelled: list[LabelInterval] | None = None
        self._label_starts: list[int] = []
        self._by_maneuver: dict[str, list[LabelInterval]] = {}
        if intervals is not None:
            self._labelled = sorted(
                (iv for iv in intervals if iv.maneuver != STRAIGHT), key=lambda iv: iv.start_ns
            )
            self._label_starts = [iv.start_ns for iv in self._labelled]
            for iv in self._labelled:
                self._by_maneuver.setdefault(iv.maneuver, []).append(iv)
        self._truth_runs = 0
        self._truth_run: tuple[str, int] = ("", 0)  # (maneuver, start_ns)
        self._run_spans: dict[int, tuple[str, int, int]] = {}  # run number -> (maneuver, start, end)
        # the open estimated run: maneuver, start time, and whether the truth matched it at some frame
        self._est_run: tuple[str, int, bool] | None = None
        self._false = 0
        self._open: _OpenMismatch | None = None
        self._segments: list[MismatchSegment] = []

    def add(
        self,
        t_ns: int,
        frame: int,
        truth: str,
        estimate: str,
        rc: str = RC_UNKNOWN,
        members: Sequence[str] = (),
    ) -> None:
        """Account one frame: its time, index, true and estimated maneuver, RC state and DSS members."""
        if self._last_t is not None and self._last_frame is not None:
            if t_ns < self._last_t or frame <= self._last_frame:
                raise ValueError(
                    f"frames must come in order: frame {frame} at {t_ns} ns after frame "
                    f"{self._last_frame} at {self._last_t} ns"
                )
            self._period_ns = t_ns - self._last_t
        else:
            self._first_t = t_ns
        self._frames += 1
        self._confusion[(truth, estimate)] += 1
        self._close_estimated_run_if_changed(t_ns, estimate)
        self._detect(t_ns, truth, estimate)
        self._track_mismatch(t_ns, frame, truth, estimate, rc, tuple(members))
        self._last_t, self._last_frame = t_ns, frame

    def _detect(self, t_ns: int, truth: str, estimate: str) -> None:
        """Mark the event containing this frame detected when the estimate names its maneuver."""
        event: tuple[int, str, int] | None = None  # (key, maneuver, start_ns)
        if self._labelled is None:
            if truth != self._truth_run[0]:
                self._truth_run = (truth, t_ns)
                if truth != STRAIGHT:
                    self._truth_runs += 1
            if truth != STRAIGHT:
                event = (self._truth_runs, truth, self._truth_run[1])
                self._run_spans[self._truth_runs] = (truth, self._truth_run[1], t_ns)
        else:
            i = bisect.bisect_right(self._label_starts, t_ns) - 1
            if i >= 0 and t_ns < self._labelled[i].end_ns:
                event = (i, self._labelled[i].maneuver, self._labelled[i].start_ns)
        if event is not None:
            key, maneuver, start_ns = event
            if estimate == maneuver and key not in self._latency:
                self._latency[key] = t_ns - start_ns
        if self._est_run is not None and truth == self._est_run[0]:
            self._est_run = (self._est_run[0], self._est_run[1], True)

    def _close_estimated_run_if_changed(self, t_ns: int, estimate: str) -> None:
        if self._est_run is not None and self._est_run[0] != estimate:
            self._close_estimated_run(t_ns)
        if self._est_run is None and estimate != STRAIGHT:
            self._est_run = (estimate, t_ns, False)

    def _close_estimated_run(self, end_ns: int) -> None:
        assert self._est_run is not None
        maneuver, start_ns, matched_in_frames = self._est_run
        self._est_run = None
        if self._labelled is None:
            overlaps = matched_in_frames
        else:
            # Labelled intervals of one maneuver are sorted and disjoint, so only the last one
            # starting before the run ends can reach into it.
            same = self._by_maneuver.get(maneuver, [])
            j = bisect.bisect_left([iv.start_ns for iv in same], end_ns) - 1
            overlaps = matched_in_frames or (j >= 0 and same[j].end_ns > start_ns)
        if not overlaps:
            self._false += 1

    def _track_mismatch(
        self, t_ns: int, frame: int, truth: str, estimate: str, rc: str, members: tuple[str, ...]
    ) -> None:
        key = (truth, estimate, truth in members) if truth != estimate else None
        if self._open is not None and self._open.key != key:
            self._segments.append(self._open.close(t_ns, frame))
            self._open = None
        if key is not None and self._open is None:
            self._open = _OpenMismatch(key, t_ns, frame, rc, members)

    def finish(self) -> DriveEvaluation:
        """Close the open runs and return the drive's counts and mismatch stretches."""
        end_ns = (self._last_t or 0) + self._period_ns
        end_frame = (self._last_frame if self._last_frame is not None else -1) + 1
        if self._est_run is not None:
            self._close_estimated_run(end_ns)
        if self._open is not None:
            self._segments.append(self._open.close(end_ns, end_frame))
            self._open = None
        records: list[EventRecord] = []
        if self._labelled is None:
            total = self._truth_runs
            for key, (maneuver, start, last) in sorted(self._run_spans.items()):
                latency = self._latency.get(key)
                end = last + self._period_ns
                records.append(EventRecord(maneuver, start, end, latency is not None, latency))
        elif self._first_t is None:
            total = 0
        else:
            first_t = self._first_t
            total = 0
            for key, iv in enumerate(self._labelled):
                if iv.start_ns < end_ns and iv.end_ns > first_t:
                    total += 1
                    latency = self._latency.get(key)
                    detected = latency is not None
                    records.append(EventRecord(iv.maneuver, iv.start_ns, iv.end_ns, detected, latency))
        counts = DriveCounts(
            drives=1,
            frames=self._frames,
            confusion=dict(self._confusion),
            events_total=total,
            events_detected=len(self._latency),
            events_false=self._false,
            latency_sum_ns=sum(self._latency.values()),
        )
        return DriveEvaluation(counts=counts, segments=tuple(self._segments), events=tuple(records))


def evaluate_drive(
    t_ns: Sequence[int],
    truth: Sequence[str],
    estimate: Sequence[str],
    *,
    rc: Sequence[str] | None = None,
    members: Sequence[Sequence[str]] | None = None,
    frames: Sequence[int] | None = None,
    intervals: Sequence[LabelInterval] | None = None,
) -> DriveEvaluation:
    """Evaluate whole per-frame sequences of one drive (see :class:`DriveEvaluator`)."""
    n = len(t_ns)
    for name, seq in (
        ("truth", truth),
        ("estimate", estimate),
        ("rc", rc),
        ("members", members),
        ("frames", frames),
    ):
        if seq is not None and len(seq) != n:
            raise ValueError(f"{name} has {len(seq)} entries for {n} frame times")
    evaluator = DriveEvaluator(intervals)
    for i in range(n):
        evaluator.add(
            int(t_ns[i]),
            int(frames[i]) if frames is not None else i,
            truth[i],
            estimate[i],
            rc[i] if rc is not None else RC_UNKNOWN,
            members[i] if members is not None else (),
        )
    return evaluator.finish()


def mismatch_segments(
    t_ns: Sequence[int],
    truth: Sequence[str],
    estimate: Sequence[str],
    *,
    rc: Sequence[str] | None = None,
    members: Sequence[Sequence[str]] | None = None,
    frames: Sequence[int] | None = None,
) -> list[MismatchSegment]:
    """Every contiguous stretch where the estimate differs from the truth (see :class:`MismatchSegment`)."""
    return list(evaluate_drive(t_ns, truth, estimate, rc=rc, members=members, frames=frames).segments)


def combine(counts: Sequence[DriveCounts]) -> DriveCounts:
    """Sum the counts of several drives (figures are then computed once on the totals)."""
    confusion: Counter[tuple[str, str]] = Counter()
    for c in counts:
        confusion.update(c.confusion)
    return DriveCounts(
        drives=sum(c.drives for c in counts),
        frames=sum(c.frames for c in counts),
        confusion=dict(confusion),
        events_total=sum(c.events_total for c in counts),
        events_detected=sum(c.events_detected for c in counts),
        events_false=sum(c.events_false for c in counts),
        latency_sum_ns=sum(c.latency_sum_ns for c in counts),
    )


def _ratio(numerator: float, denominator: float) -> float:
    return numerator / denominator if denominator else 0.0


def _vocabulary_order(names: set[str]) -> list[str]:
    known = [m for m in MANEUVERS if m in names]
    return known + sorted(names - set(MANEUVERS))


def report(counts: DriveCounts, *, digits: int = 6) -> dict[str, Any]:
    """The contract's JSON object for *counts* (figures rounded to *digits* decimals)."""
    support: Counter[str] = Counter()
    predicted: Counter[str] = Counter()
    correct: Counter[str] = Counter()
    for (truth, estimate), n in counts.confusion.items():
        support[truth] += n
        predicted[estimate] += n
        if truth == estimate:
            correct[truth] += n
    per_maneuver: dict[str, dict[str, float | int]] = {}
    f1_with_support = []
    for m in _vocabulary_order(set(support) | set(predicted)):
        precision = _ratio(correct[m], predicted[m])
        recall = _ratio(correct[m], support[m])
        f1 = _ratio(2 * precision * recall, precision + recall)
        per_maneuver[m] = {
            "precision": round(precision, digits),
            "recall": round(recall, digits),
            "f1": round(f1, digits),
            "support": support[m],
        }
        if support[m] > 0:
            f1_with_support.append(f1)
    confusion: dict[str, dict[str, int]] = {}
    for truth in _vocabulary_order(set(support)):
        row = {e: n for (t, e), n in counts.confusion.items() if t == truth and n}
        confusion[truth] = {e: row[e] for e in _vocabulary_order(set(row))}
    latency = counts.latency_sum_ns / counts.events_detected / NS_PER_S if counts.events_detected else None
    return {
        "drives": counts.drives,
        "frames": counts.frames,
        "frame_accuracy": round(_ratio(sum(correct.values()), counts.frames), digits),
        "macro_f1": round(_ratio(sum(f1_with_support), len(f1_with_support)), digits),
        "per_maneuver": per_maneuver,
        "events": {
            "total": counts.events_total,
            "detected": counts.events_detected,
            "false": counts.events_false,
            "mean_latency_s": None if latency is None else round(latency, digits),
        },
        "confusion": confusion,
    }


MISMATCH_CSV_HEADER = (
    "drive",
    "start_ns",
    "end_ns",
    "start_frame",
    "end_frame",
    "duration_s",
    "truth",
    "estimate",
    "rc",
    "members",
    "truth_in_dss",
    "compared_with",
    "margin_nats",
    "explanation",
)


def write_mismatch_csv(
    path: str | Path,
    segments: Sequence[MismatchSegment],
    drives: Sequence[str] | None = None,
) -> None:
    """Write the mismatch stretches as CSV (members joined by ``;``, truth_in_dss ``true``/``false``).

    ``drives`` names the drive of each segment (the ``drive`` column; empty when not given).
    ``compared_with``, ``margin_nats`` and ``explanation`` hold the stretch's attribution (the
    mean log-likelihood margin of the estimate over the truth, or the runner-up, and its parts).
    """
    if drives is not None and len(drives) != len(segments):
        raise ValueError(f"{len(drives)} drive names for {len(segments)} segments")
    with Path(path).open("w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(MISMATCH_CSV_HEADER)
        for i, s in enumerate(segments):
            writer.writerow(
                (
                    drives[i] if drives is not None else "",
                    s.start_ns,
                    s.end_ns,
                    s.start_frame,
                    s.end_frame,
                    f"{s.duration_s:.3f}",
                    s.truth,
                    s.estimate,
                    s.rc,
                    ";".join(s.members),
                    "true" if s.truth_in_dss else "false",
                    s.attribution.loser if s.attribution is not None else "",
                    f"{s.attribution.margin:.3f}" if s.attribution is not None else "",
                    s.explanation,
                )
            )


def _fmt(value: float | None, digits: int = 3) -> str:
    return "n/a" if value is None else f"{value:.{digits}f}"


def format_table(rep: Mapping[str, Any]) -> str:
    """The report as a readable plain-text table (what ``replay eval`` prints without ``--json``)."""
    ev = rep["events"]
    lines = [
        f"drives {rep['drives']}   frames {rep['frames']}   "
        f"frame accuracy {_fmt(rep['frame_accuracy'])}   macro F1 {_fmt(rep['macro_f1'])}",
        f"events {ev['total']}   detected {ev['detected']}   false {ev['false']}   "
        f"mean detection latency {_fmt(ev['mean_latency_s'], 2)} s",
        "",
        f"{'maneuver':<16}{'precision':>10}{'recall':>10}{'f1':>10}{'support':>10}",
    ]
    for m, row in rep["per_maneuver"].items():
        lines.append(
            f"{m:<16}{row['precision']:>10.3f}{row['recall']:>10.3f}{row['f1']:>10.3f}{row['support']:>10d}"
        )
    columns = _vocabulary_order({e for row in rep["confusion"].values() for e in row})
    if columns:
        lines += ["", "confusion (rows: truth, columns: estimate)"]
        width = max(len(c) for c in columns) + 2
        lines.append(" " * 16 + "".join(f"{c:>{width}}" for c in columns))
        for truth, row in rep["confusion"].items():
            lines.append(f"{truth:<16}" + "".join(f"{row.get(c, 0):>{width}d}" for c in columns))
    return "\n".join(lines)


def summary_markdown(
    rep: Mapping[str, Any], segments: Sequence[MismatchSegment], *, longest: int = 15
) -> str:
    """The per-drive summary shown in the recording (``/eval/summary``): figures and worst stretches."""
    ev = rep["events"]
    out = [
        "# Evaluation",
        "",
        "| frames | frame accuracy | macro F1 | events | detected | false | mean latency |",
        "|---:|---:|---:|---:|---:|---:|---:|",
        f"| {rep['frames']} | {_fmt(rep['frame_accuracy'])} | {_fmt(rep['macro_f1'])} | {ev['total']} "
        f"| {ev['detected']} | {ev['false']} | {_fmt(ev['mean_latency_s'], 2)} s |",
        "",
        "| maneuver | precision | recall | F1 | support |",
        "|---|---:|---:|---:|---:|",
    ]
    for m, row in rep["per_maneuver"].items():
        out.append(
            f"| {m} | {row['precision']:.3f} | {row['recall']:.3f} | {row['f1']:.3f} | {row['support']} |"
        )
    out += ["", f"## Mismatches: {len(segments)} stretches"]
    not_in_dss = sum(1 for s in segments if not s.truth_in_dss)
    if segments:
        out.append(f"{not_in_dss} of them with the true maneuver not in the DSS. Longest first:")
        out += [
            "",
            "| start frame | duration | truth | shown as | RC | truth in DSS | why (attribution) |",
            "|---:|---:|---|---|---|---|---|",
        ]
        for s in sorted(segments, key=lambda s: s.end_ns - s.start_ns, reverse=True)[:longest]:
            out.append(
                f"| {s.start_frame} | {s.duration_s:.1f} s | {s.truth} | {s.estimate} | {s.rc} "
                f"| {'yes' if s.truth_in_dss else '**no**'} | {s.explanation.replace('|', '/')} |"
            )
        out += ["", "Every stretch is in the event log (`/eval/mismatch`): click one to jump to it."]
    return "\n".join(out)
