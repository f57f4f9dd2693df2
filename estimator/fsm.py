"""The metastate FSM: how drivers move from one maneuver to the next.

The paper (section II) learns the transition probabilities between DSS metastates from labelled
sequences and uses them to predict the most likely next metastate. We keep two learned quantities:

* ``next_prob[i, j]`` = P(next distinct maneuver is j | current maneuver is i), i != j, learned from
  the sequence of runs of the labels with additive (Laplace) smoothing so that an unseen transition
  keeps a small probability instead of zero (a zero would make it unreachable for ever);
* ``mean_duration_frames[i]``: the mean length of a run of maneuver i, which gives a per-frame
  self-transition probability ``stay_i = 1 - 1 / mean_duration`` (geometric durations).

Together they give the per-frame transition matrix of the top-level HMM used by the DSS in ``carry``
mode, restricted to whichever metastates are in the DSS at the moment (a DSS configuration's
"metastate FSM" in the paper's section IV-A).
"""

from __future__ import annotations

import itertools
import logging
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from estimator.errors import EstimatorError
from estimator.vocabulary import MANEUVERS, STRAIGHT, check_maneuver

_log = logging.getLogger(__name__)

#: Mean run length assumed for a maneuver never seen in the labels (frames; 5 s at 10 Hz).
DEFAULT_MEAN_DURATION_FRAMES = 50.0


@dataclass(frozen=True, eq=False)
class MetastateFsm:
    """Learned transitions between metastates.

    Attributes
    ----------
    maneuvers : tuple of str, length K
    next_prob : array, shape (K, K)
        Row i: distribution of the next distinct maneuver after i; zero diagonal, rows sum to 1.
    mean_duration_frames : array, shape (K,)
        Mean run length of each maneuver in frames (>= 1).
    """

    maneuvers: tuple[str, ...]
    next_prob: np.ndarray
    mean_duration_frames: np.ndarray

    def __post_init__(self) -> None:
        k = len(self.maneuvers)
        for name in self.maneuvers:
            check_maneuver(name)
        if len(set(self.maneuvers)) != k:
            raise EstimatorError(f"FSM maneuvers repeat a name: {self.maneuvers}")
        if self.next_prob.shape != (k, k) or self.mean_duration_frames.shape != (k,):
            raise EstimatorError(
                f"FSM arrays have shapes {self.next_prob.shape} and {self.mean_duration_frames.shape},"
                f" expected ({k}, {k}) and ({k},)"
            )
        if not (np.all(np.isfinite(self.next_prob)) and np.all(np.isfinite(self.mean_duration_frames))):
            raise EstimatorError("FSM arrays hold non-finite values")
        if np.any(self.next_prob < 0) or np.any(np.diag(self.next_prob) != 0):
            raise EstimatorError("FSM next_prob must be non-negative with a zero diagonal")
        if k > 1 and not np.allclose(self.next_prob.sum(axis=1), 1.0, atol=1e-9):
            raise EstimatorError(f"FSM next_prob rows must sum to 1, got {self.next_prob.sum(axis=1)}")
        if np.any(self.mean_duration_frames < 1.0):
            raise EstimatorError(f"FSM mean durations must be >= 1 frame: {self.mean_duration_frames}")

    @classmethod
    def uniform(
        cls, maneuvers: Sequence[str], mean_duration_frames: float = DEFAULT_MEAN_DURATION_FRAMES
    ) -> MetastateFsm:
        """An uninformative FSM: every other maneuver equally likely next, one common duration."""
        k = len(maneuvers)
        next_prob = np.zeros((k, k)) if k == 1 else (np.ones((k, k)) - np.eye(k)) / (k - 1)
        return cls(tuple(maneuvers), next_prob, np.full(k, float(mean_duration_frames)))

    def index(self, maneuver: str) -> int:
        try:
            return self.maneuvers.index(maneuver)
        except ValueError:
            raise EstimatorError(f"maneuver {maneuver!r} is not in the FSM {self.maneuvers}") from None

    def stay_probability(self) -> np.ndarray:
        """Per-frame self-transition probability of each maneuver, shape (K,)."""
        return 1.0 - 1.0 / self.mean_duration_frames

    def frame_transition_matrix(self, members: Sequence[str], duration_scale: float = 1.0) -> np.ndarray:
        """Per-frame transition matrix over *members* (rows sum to 1), shape (n, n).

        ``T[i, i] = stay_i``; the leaving mass ``1 - stay_i`` is spread over the other members in
        proportion to ``next_prob`` restricted to them (renormalised). A member with nowhere to go
        among the members (the DSS holds only it) stays with probability 1. ``duration_scale``
        multiplies every mean duration (a stronger prior on staying; 1 = the learned durations).
        """
        if not duration_scale > 0:
            raise EstimatorError(f"duration_scale must be > 0, got {duration_scale!r}")
        idx = np.array([self.index(m) for m in members], dtype=np.intp)
        stay = 1.0 - 1.0 / (self.mean_duration_frames[idx] * duration_scale)
        sub = self.next_prob[np.ix_(idx, idx)]
        leave_mass = sub.sum(axis=1)
        trans = np.zeros((len(idx), len(idx)))
        movable = leave_mass > 0
        trans[movable] = sub[movable] / leave_mass[movable, None] * (1.0 - stay[movable, None])
        np.fill_diagonal(trans, np.where(movable, stay, 1.0))
        return trans

    def entry_probability(self, maneuver: str, posterior: dict[str, float]) -> float:
        """Probability of moving into *maneuver* at the next frame from the given posterior.

        ``q = sum_m P(m) (1 - stay_m) next_prob[m, maneuver]`` over the full FSM: what the grafted
        metastate would have received had it been in the DSS; used as its starting mass.
        """
        j = self.index(maneuver)
        leave = 1.0 - self.stay_probability()
        return float(sum(p * leave[self.index(m)] * self.next_prob[self.index(m), j]
                         for m, p in posterior.items()))

    def predict_next(self, current: str, members: Iterable[str] | None = None) -> str | None:
        """Most likely next metastate after *current*, excluding staying.

        Among *members* (the DSS) when another member exists, else among all maneuvers of the FSM.
        """
        i = self.index(current)
        candidates = [m for m in (members or ()) if m != current and m in self.maneuvers]
        if not candidates:
            candidates = [m for m in self.maneuvers if m != current]
        if not candidates:
            return None
        return max(candidates, key=lambda m: (self.next_prob[i, self.index(m)], -self.index(m)))


def _runs(labels: Sequence[str]) -> list[tuple[str, int]]:
    """Run-length encoding: [(label, length), ...]."""
    runs: list[tuple[str, int]] = []
    for label in labels:
        if runs and runs[-1][0] == label:
            runs[-1] = (label, runs[-1][1] + 1)
        else:
            runs.append((label, 1))
    return runs


def learn_fsm(
    label_sequences: Iterable[Sequence[str]],
    maneuvers: Sequence[str] = MANEUVERS,
    *,
    smoothing: float = 1.0,
    default_duration_frames: float = DEFAULT_MEAN_DURATION_FRAMES,
) -> MetastateFsm:
    """Learn the metastate FSM from per-frame label sequences (one sequence per drive).

    Parameters
    ----------
    label_sequences : iterable of sequences of str
        Per-frame maneuver labels of each drive, in time order.
    maneuvers : sequence of str
        The FSM's maneuvers (those that have a model). A label of the vocabulary outside them (a
        maneuver too rare to train) counts as Straight; a label outside the vocabulary raises
        ``EstimatorError``.
    smoothing : float
        Additive count added to every off-diagonal transition (Laplace smoothing).
    default_duration_frames : float
        Mean duration used for a maneuver that never occurs in the labels.
    """
    if smoothing < 0:
        raise EstimatorError(f"FSM smoothing must be >= 0, got {smoothing}")
    k = len(maneuvers)
    pos = {m: i for i, m in enumerate(maneuvers)}
    counts = np.zeros((k, k))
    run_frames = np.zeros(k)
    run_count = np.zeros(k)
    fallback = STRAIGHT if STRAIGHT in pos else None
    for labels in label_sequences:
        runs = _runs([lab if lab in pos or lab not in MANEUVERS or fallback is None else fallback
                      for lab in labels])
        for label, length in runs:
            if label not in pos:
                raise EstimatorError(f"label {label!r} is not one of the FSM maneuvers {tuple(maneuvers)}")
            run_frames[pos[label]] += length
            run_count[pos[label]] += 1
        for (a, _), (b, _) in itertools.pairwise(runs):
            counts[pos[a], pos[b]] += 1
    counts += smoothing * (np.ones((k, k)) - np.eye(k))
    row = counts.sum(axis=1, keepdims=True)
    next_prob = np.divide(counts, row, out=np.zeros_like(counts), where=row > 0)
    if k > 1:
        # A row with no data and no smoothing: fall back to uniform so that rows stay distributions.
        empty = row[:, 0] == 0
        next_prob[empty] = (1.0 - np.eye(k))[empty] / (k - 1)
    seen = run_count > 0
    durations = np.full(k, float(default_duration_frames))
    durations[seen] = run_frames[seen] / run_count[seen]
    durations = np.maximum(durations, 1.0 + 1e-6)  # stay < 1 for every maneuver: no absorbing state
    unseen = [m for m, s in zip(maneuvers, seen, strict=True) if not s]
    if unseen:
        _log.info("FSM: no labelled runs of %s; using a %.0f-frame default duration", unseen,
                  default_duration_frames)
    return MetastateFsm(tuple(maneuvers), next_prob, durations)
