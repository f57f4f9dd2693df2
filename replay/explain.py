"""Why the estimate won: the attribution (:mod:`estimator.attribution`) for recordings and evaluations.

Per frame (:func:`explain_block`): the parts of the estimate's log-likelihood margin over the
runner-up (the best other DSS member of the frame, as ``/dss/margin``) and over the true maneuver
(where the drive has labels, the truth is a member and differs from the estimate). Per mismatch
stretch (:class:`StretchExplainer`): the mean of those parts over the stretch's frames, against
the truth when it is in the DSS, else against the stretch's most frequent runner-up, as one line
(``LeftLaneChange beat Straight by 14.2 nats: blinker_left_time +11.0, ...``) for the event log,
the mismatch CSV and the report.
"""

from __future__ import annotations

import dataclasses
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from estimator.arbiter import Arbiter, input_names
from estimator.attribution import MarginSummary, runner_up, summarise

if TYPE_CHECKING:
    from replay.evaluation import DriveEvaluation, MismatchSegment
    from replay.pipeline import ResultBlock


@dataclass(frozen=True, slots=True, eq=False)
class BlockExplanation:
    """The margins of one block's estimates and their parts; columns of ``part_names``.

    ``*_col`` are metastate columns (``DssFrames.maneuvers`` order), -1 where there is none.
    """

    part_names: tuple[str, ...]
    estimate_col: np.ndarray  #: (n,)
    runner_col: np.ndarray  #: (n,) the best other member
    truth_col: np.ndarray  #: (n,) the true maneuver where it is a member other than the estimate
    vs_runner: np.ndarray  #: (n, P) parts of the margin over the runner-up (NaN: none)
    vs_truth: np.ndarray  #: (n, P) parts of the margin over the truth (NaN: none)

    @property
    def margin_runner(self) -> np.ndarray:
        return self.vs_runner.sum(axis=1)

    @property
    def margin_truth(self) -> np.ndarray:
        return self.vs_truth.sum(axis=1)


def explain_block(block: ResultBlock) -> BlockExplanation | None:
    """The per-frame explanation of *block* (None when the pipeline did not explain)."""
    attribution = block.explain
    if attribution is None:
        return None
    dss = block.dss
    column = {m: k for k, m in enumerate(dss.maneuvers)}
    estimate = np.array([column.get(e, -1) for e in dss.estimate], dtype=np.intp)
    member_ll = np.where(np.isnan(dss.loglik), np.nan, attribution.loglik)
    runner = runner_up(member_ll, estimate)
    truth = np.full(len(block), -1, dtype=np.intp)
    if block.truth is not None:
        rows = np.arange(len(block))
        wanted = np.array([column.get(t, -1) for t in block.truth], dtype=np.intp)
        ok = (wanted >= 0) & (wanted != estimate)
        ok[ok] = ~np.isnan(dss.loglik[rows[ok], wanted[ok]])
        truth[ok] = wanted[ok]
    return BlockExplanation(attribution.part_names, estimate, runner, truth,
                            attribution.margin_parts(estimate, runner),
                            attribution.margin_parts(estimate, truth))


class StretchExplainer:
    """Collect the attribution of the frames where the estimate differs from the truth; then
    summarise each mismatch stretch of the drive's evaluation (:meth:`attach`).

    Memory: the parts of every metastate at mismatch frames only.

    With the model file's *arbiter* (and its models' *feature_names*), a stretch whose estimates
    the arbiter chose also gets the arbiter's reasons: each input's part of its log-odds of the
    estimate over the compared maneuver (:meth:`estimator.arbiter.Arbiter.contributions`).
    """

    def __init__(self, arbiter: Arbiter | None = None, feature_names: Sequence[str] = ()) -> None:
        self.arbiter = arbiter
        self.input_names = input_names(feature_names) if arbiter is not None else ()
        self._inputs: list[np.ndarray] = []  # (m, D) the arbiter's inputs at mismatch frames
        self._frames: list[np.ndarray] = []
        self._parts: list[np.ndarray] = []  # (m, K, P)
        self._loglik: list[np.ndarray] = []  # (m, K) DSS log-likelihood, NaN for non-members
        self._posterior: list[np.ndarray] = []  # (m, K)
        self.maneuvers: tuple[str, ...] = ()
        self.part_names: tuple[str, ...] = ()
        self.arbitrated = False  # the estimates are the arbiter's (estimator/arbiter.py)

    def add(self, block: ResultBlock) -> None:
        if block.explain is None or block.truth is None:
            return
        wrong = np.array([t != e for t, e in zip(block.truth, block.dss.estimate, strict=True)], dtype=bool)
        if not wrong.any():
            return
        self.maneuvers, self.part_names = block.dss.maneuvers, block.explain.part_names
        self.arbitrated = block.dss.arbitrated
        self._frames.append(block.observations.index[wrong])
        self._parts.append(block.explain.parts[wrong])
        self._loglik.append(block.dss.loglik[wrong])
        self._posterior.append(block.dss.posterior[wrong])
        if self.arbiter is not None and block.dss.arbiter_inputs is not None:
            self._inputs.append(block.dss.arbiter_inputs[wrong])

    def summary(self, segment: MismatchSegment) -> tuple[MarginSummary | None, str]:
        """The stretch's :class:`MarginSummary` (None when nothing can be compared) and its line."""
        if not self._frames:
            return None, "no attribution (the replay did not explain)"
        frames = np.concatenate(self._frames)
        inside = (frames >= segment.start_frame) & (frames < segment.end_frame)
        if not inside.any():
            return None, "no attribution for these frames"
        parts = np.concatenate(self._parts)[inside]
        loglik = np.concatenate(self._loglik)[inside]
        posterior = np.concatenate(self._posterior)[inside]
        column = {m: k for k, m in enumerate(self.maneuvers)}
        winner = column[segment.estimate]
        if segment.truth_in_dss and segment.truth in column:
            loser, prefix = column[segment.truth], ""
        else:
            runners = runner_up(loglik, np.full(len(loglik), winner))
            counts = Counter(r for r in runners.tolist() if r >= 0)
            if not counts:
                return None, f"{segment.estimate} was the only member of the DSS"
            loser = counts.most_common(1)[0][0]
            prefix = f"{segment.truth} not in the DSS; against the runner-up: "
        compared = ~np.isnan(loglik[:, winner]) & ~np.isnan(loglik[:, loser])
        if not compared.any():
            return None, f"{self.maneuvers[loser]} was not scored on these frames"
        margin = parts[compared, winner] - parts[compared, loser]
        summary = summarise(self.maneuvers[winner], self.maneuvers[loser], margin, self.part_names,
                            float(np.nanmean(posterior[compared, winner])),
                            float(np.nanmean(posterior[compared, loser])), arbitrated=self.arbitrated)
        return summary, prefix + summary.describe() + self._arbiter_reasons(inside, summary)

    def _arbiter_reasons(self, inside: np.ndarray, summary: MarginSummary, top: int = 4) -> str:
        """``; the arbiter's log-odds of A over B +2.3: feature/... +1.9, ...`` (mean over the
        stretch's frames), or "" when the arbiter did not choose these estimates."""
        if self.arbiter is None or not self.arbitrated or not self._inputs:
            return ""
        inputs = np.concatenate(self._inputs)
        if len(inputs) != len(inside):
            return ""
        rows = inputs[inside]
        rows = rows[np.all(np.isfinite(rows), axis=1)]
        parts = self.arbiter.contributions(rows, summary.winner, summary.loser) if len(rows) else None
        if parts is None:
            return ""
        per_input, intercept = parts[0].mean(axis=0), parts[1]
        order = np.argsort(-np.abs(per_input), kind="stable")[:top]
        items = [f"{self.input_names[i]} {per_input[i]:+.1f}" for i in order.tolist()]
        rest = float(per_input.sum() - per_input[order].sum())
        total = float(per_input.sum()) + intercept
        return (f"; the arbiter's log-odds of {summary.winner} over {summary.loser} {total:+.1f}: "
                f"{', '.join(items)}, {len(per_input) - len(order)} other inputs {rest:+.1f}, "
                f"base rate {intercept:+.1f}")

    def attach(self, evaluation: DriveEvaluation) -> DriveEvaluation:
        """*evaluation* with each mismatch stretch's attribution and explanation filled in."""
        segments = []
        for segment in evaluation.segments:
            summary, text = self.summary(segment)
            segments.append(dataclasses.replace(segment, attribution=summary, explanation=text))
        return dataclasses.replace(evaluation, segments=tuple(segments))


def describe_parts(names: Sequence[str], values: np.ndarray, top: int = 4) -> str:
    """``blinker_left_time +11.0, lateral_offset +4.1, ...`` of one frame's parts, largest first."""
    order = np.argsort(-np.abs(values), kind="stable")[:top]
    return ", ".join(f"{names[i]} {values[i]:+.1f}" for i in order.tolist())
