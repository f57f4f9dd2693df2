"""The DSS: the set of metastates in play, grafting and pruning, and the estimate at each frame.

Two modes (docs/ESTIMATOR.md):

* ``"reset"`` — the paper (section V-A). Any change of the DSS composition resets the forward
  recursions (history thrown away; the scored sequence restarts at the reset, optionally re-scoring
  the last ``rescore_frames`` observations). A pruned current estimate goes to Straight; after a
  graft the ongoing observations are re-tested against all members at the next frame. The estimate
  is eq. 1: the member with the largest forward log-likelihood of the scored sequence.
* ``"carry"`` — beyond the paper: the DSS is the top level of a hierarchical HMM over its members.
  A log posterior over members is updated every frame with the learned FSM's per-frame transition
  matrix (restricted to the members) and each member's windowed one-frame evidence
  ``log P(o_t | last W-1 frames, lambda_m)``. A prune renormalises over the survivors, a graft starts
  the new member from its FSM entry probability; surviving forward recursions are not reset.
  The evidence is tempered (``evidence_scale``) and the estimate held until another member leads
  by ``switch_margin`` nats (hysteresis, causal); both tuned on a validation corpus. When the model
  file has an arbiter (:mod:`estimator.arbiter`), the estimate is the arbiter's choice among the
  members instead, from the same posterior, the members' evidence and the frame's features.

Configuration changes are series of single operations (prunes first, then grafts, each in
vocabulary order: the order of the paper's Example 1); every operation is recorded as a
:class:`DssEvent`.
"""

from __future__ import annotations

import itertools
import logging
import math
from collections import deque
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Literal, NamedTuple

import numpy as np

from estimator import accel
from estimator.arbiter import arbiter_inputs
from estimator.errors import EstimatorError
from estimator.forward import ForwardBank
from estimator.fsm import MetastateFsm
from estimator.models import MetastateModels
from estimator.vocabulary import MANEUVERS, STRAIGHT

_log = logging.getLogger(__name__)

Mode = Literal["reset", "carry"]
#: Smallest starting probability of a grafted metastate in carry mode (keeps its log finite).
_MIN_ENTRY = 1e-12
#: Floor of the top-level prior in carry mode: log(0) would make a member unreachable for ever.
_TINY = 1e-300
#: Carry mode: weight of each frame's windowed evidence against the FSM prior (< 1 tempers the
#: evidence: consecutive frames of one window are far from independent). Tuned on the validation
#: corpus (docs/ESTIMATOR.md, tuning log): 0.6.
CARRY_EVIDENCE_SCALE = 0.6
#: Carry mode: the estimate moves to another member only when its log posterior exceeds the current
#: estimate's by this many nats (hysteresis against one-frame flickers; causal). Tuned: 6.
CARRY_SWITCH_MARGIN = 6.0
#: Carry mode: the margins per maneuver *entered* that differ from ``CARRY_SWITCH_MARGIN``. Straight
#: takes over as soon as it leads: the hysteresis is there against flickers between maneuvers, and
#: holding a turn, stop or lane change after Straight is better again only drew its tail out
#: (validation, sixth round: +0.003 frame accuracy, +0.007 macro F1; docs/ESTIMATOR.md).
CARRY_ENTRY_MARGINS: Mapping[str, float] = MappingProxyType({STRAIGHT: 0.0})


@dataclass(frozen=True)
class DssEvent:
    """One graft, prune or reset. ``external_*`` hold the rc/ecs/tcs states around the change."""

    t_ns: int
    frame: int
    kind: Literal["graft", "prune", "reset"]
    maneuver: str
    external_before: Mapping[str, str]
    external_after: Mapping[str, str]
    size_before: int
    size_after: int
    detail: str = ""


class DssStep(NamedTuple):
    """The DSS's output at one frame (dicts keyed by member, in vocabulary order).

    A NamedTuple rather than a frozen dataclass: one is built per frame, and its construction is
    several times cheaper (the step budget is ~20 microseconds).
    """

    members: tuple[str, ...]
    loglik: dict[str, float]  #: forward log-likelihood of each member's scored sequence
    estimate: str
    predicted_next: str | None  #: most likely next metastate from the FSM (not staying)
    posterior: dict[str, float]  #: P(member | observations): carry's posterior, reset's softmax


@dataclass(frozen=True, slots=True, eq=False)
class DssBlock:
    """The DSS's output for consecutive frames with one membership (columns in ``members`` order).

    ``scored[t]`` is False for a frame held unscored (a non-finite feature): its row repeats the
    previous values.
    """

    members: tuple[str, ...]
    loglik: np.ndarray  #: (n, M) forward log-likelihood of each member's scored sequence
    posterior: np.ndarray  #: (n, M) P(member | observations): carry's posterior, reset's softmax
    estimate: list[str]  #: (n,)
    predicted_next: list[str | None]  #: (n,) most likely next metastate from the FSM
    scored: np.ndarray  #: (n,) bool
    #: (n, K) length of each trained metastate's scored sequence after the row (``models.maneuvers``
    #: order, members or not): 1 where it starts afresh (what :mod:`estimator.attribution` follows)
    frames_scored: np.ndarray | None = None
    #: (n, K) each trained metastate's windowed one-frame evidence (``models.maneuvers`` order; NaN
    #: on a held frame): what the arbiter reads beside the posterior
    evidence: np.ndarray | None = None
    #: (n, M) the arbiter's probability of each member, normalised over the members (None without
    #: an arbiter; a held frame repeats the previous row)
    arbiter: np.ndarray | None = None
    #: (n, D) the arbiter's inputs (estimator.arbiter.arbiter_inputs; NaN on a held frame): what
    #: an explanation decomposes its choice over
    arbiter_inputs: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.estimate)

    def step(self, t: int) -> DssStep:
        """Row *t* as the per-frame :class:`DssStep`."""
        return DssStep(
            self.members,
            dict(zip(self.members, self.loglik[t].tolist(), strict=True)),
            self.estimate[t],
            self.predicted_next[t],
            dict(zip(self.members, self.posterior[t].tolist(), strict=True)),
        )


def _log_normalise(log_p: np.ndarray) -> np.ndarray:
    peak = np.max(log_p)
    return log_p - (peak + np.log(np.sum(np.exp(log_p - peak))))


class Dss:
    """The discrete-state system over trained metastates.

    Parameters
    ----------
    models : MetastateModels
    fsm : MetastateFsm, optional
        Learned metastate FSM (default: ``models.fsm``, else a uniform one).
    mode : "reset" or "carry"
    window_frames : int or None
        Scored-sequence limit of the forward recursions (None: since the last reset).
    initial_members : iterable of str, optional
        Starting DSS (default: every trained metastate — the paper's original HSS+HMM).
    rescore_frames : int
        ``reset`` mode: how many of the latest observations are re-scored after a reset (0, the
        default, restarts the scored sequence at the reset as the paper does).
    duration_scale, evidence_scale, switch_margin : float
        ``carry`` mode only (``reset`` stays the paper's eq. 1): mean metastate durations of the
        FSM's per-frame matrix multiplied by ``duration_scale``; each frame's evidence weighted by
        ``evidence_scale``; the estimate changes only when another member's log posterior exceeds
        the current estimate's by ``switch_margin`` nats (a pruned estimate moves at once).
    entry_margins : mapping of maneuver to nats, optional
        ``carry`` mode: the margin a member must lead by to become the estimate, per maneuver, over
        ``CARRY_ENTRY_MARGINS`` (Straight 0); ``switch_margin`` for every maneuver named in neither.
    use_arbiter : bool
        ``carry`` mode: the estimate from ``models.arbiter`` when the model file has one (default);
        False keeps the posterior's argmax with the margins above.
    """

    def __init__(
        self,
        models: MetastateModels,
        fsm: MetastateFsm | None = None,
        mode: Mode = "reset",
        window_frames: int | None = None,
        initial_members: Iterable[str] | None = None,
        *,
        rescore_frames: int = 0,
        duration_scale: float = 1.0,
        evidence_scale: float = CARRY_EVIDENCE_SCALE,
        switch_margin: float = CARRY_SWITCH_MARGIN,
        entry_margins: Mapping[str, float] | None = None,
        use_arbiter: bool = True,
    ) -> None:
        if mode not in ("reset", "carry"):
            raise EstimatorError(f"DSS mode must be 'reset' or 'carry', got {mode!r}")
        if not (duration_scale > 0 and evidence_scale > 0 and switch_margin >= 0):
            raise EstimatorError(
                f"carry-mode parameters out of range: duration_scale={duration_scale!r} (> 0), "
                f"evidence_scale={evidence_scale!r} (> 0), switch_margin={switch_margin!r} (>= 0)"
            )
        self.duration_scale = duration_scale
        self.evidence_scale = evidence_scale
        self.switch_margin = switch_margin
        self.entry_margins: dict[str, float] = {**CARRY_ENTRY_MARGINS, **(entry_margins or {})}
        bad = {m: v for m, v in self.entry_margins.items() if m not in MANEUVERS or not v >= 0}
        if bad:
            raise EstimatorError(f"entry_margins must map maneuvers to margins >= 0, got {bad!r}")
        self.mode: Mode = mode
        self.models = models
        self.fsm = fsm or models.fsm or MetastateFsm.uniform(models.maneuvers)
        missing = [m for m in models.maneuvers if m not in self.fsm.maneuvers]
        if missing:
            raise EstimatorError(f"the FSM lacks trained metastate(s) {missing}")
        self._bank = ForwardBank(models, window_frames=window_frames)
        self._all = self._bank.maneuvers
        self.arbiter = models.arbiter if mode == "carry" and use_arbiter else None
        self._vocab_of_bank = np.array([MANEUVERS.index(m) for m in self._all], dtype=np.intp)
        self._k = {m: i for i, m in enumerate(self._all)}
        self._buffer: deque[np.ndarray] = deque(maxlen=max(rescore_frames, 0) or None)
        self._rescore_frames = max(rescore_frames, 0)
        self._warned: set[str] = set()
        self._warned_non_finite = False
        start = tuple(initial_members) if initial_members is not None else self._all
        unknown = [m for m in start if m not in self._k]
        if unknown:
            raise EstimatorError(f"initial DSS member(s) {unknown} have no trained model")
        self._members = self._ordered(set(start) | {STRAIGHT})
        self._estimate = STRAIGHT
        self._member_log_post = self._uniform_log_post()  # carry mode: log P(member | o_1..t)
        self._on_members_changed()

    # -- read-only state ----------------------------------------------------------------------
    @property
    def members(self) -> tuple[str, ...]:
        return self._members

    @property
    def estimate(self) -> str:
        return self._estimate

    @property
    def window_frames(self) -> int | None:
        return self._bank.window_frames

    def log_posterior(self) -> dict[str, float]:
        """Log probability of each member being the current metastate (sums to 1 in probability)."""
        if self.mode == "carry":
            return dict(zip(self._members, self._member_log_post.tolist(), strict=True))
        scores = self._bank.loglik[self._idx()]
        return dict(zip(self._members, _log_normalise(scores).tolist(), strict=True))

    def loglik(self) -> dict[str, float]:
        """Each member's forward log-likelihood of its scored sequence."""
        return dict(zip(self._members, self._bank.loglik[self._idx()].tolist(), strict=True))

    # -- single operations --------------------------------------------------------------------
    def graft(self, maneuver: str, *, t_ns: int = 0, frame: int = 0,
              external_before: Mapping[str, str] | None = None,
              external_after: Mapping[str, str] | None = None) -> list[DssEvent]:
        """Add one metastate (|S'| = |S| + 1, S' ⊃ S); in ``reset`` mode also reset."""
        event = self._graft(maneuver, t_ns, frame, external_before or {}, external_after or {})
        return [event, *self._maybe_reset(t_ns, frame, external_before or {}, external_after or {}, [event])]

    def prune(self, maneuver: str, *, t_ns: int = 0, frame: int = 0,
              external_before: Mapping[str, str] | None = None,
              external_after: Mapping[str, str] | None = None) -> list[DssEvent]:
        """Remove one metastate (|S''| = |S| - 1, S'' ⊂ S); in ``reset`` mode also reset."""
        event = self._prune(maneuver, t_ns, frame, external_before or {}, external_after or {})
        return [event, *self._maybe_reset(t_ns, frame, external_before or {}, external_after or {}, [event])]

    def configure(self, target_members: Iterable[str], t_ns: int, frame: int,
                  external_before: Mapping[str, str], external_after: Mapping[str, str]) -> list[DssEvent]:
        """Go to *target_members* by single operations: prunes, then grafts, in vocabulary order.

        Targets without a trained model are skipped (warned once each); Straight is always kept.
        In ``reset`` mode one reset follows the operations (resetting twice in a row without an
        observation in between is the same as resetting once, so this equals the series of single
        operations of :meth:`graft`/:meth:`prune`).
        """
        target = set()
        for m in target_members:
            if m in self._k:
                target.add(m)
            elif m not in self._warned:
                self._warned.add(m)
                _log.warning("DSS configuration names %s, which has no trained model; skipped", m)
        target.add(STRAIGHT)
        ops: list[DssEvent] = []
        for m in self._ordered(set(self._members) - target):
            ops.append(self._prune(m, t_ns, frame, external_before, external_after))
        for m in self._ordered(target - set(self._members)):
            ops.append(self._graft(m, t_ns, frame, external_before, external_after))
        return ops + self._maybe_reset(t_ns, frame, external_before, external_after, ops)

    def reset(self) -> None:
        """Throw away all history (e.g. at the start of a drive or after a gap in the data)."""
        self._bank.reset()
        self._buffer.clear()
        self._member_log_post = self._uniform_log_post()

    # -- the frame ----------------------------------------------------------------------------
    def step(self, features: np.ndarray) -> DssStep:
        """Score one raw feature vector (F,) and return the estimate."""
        x = np.asarray(features, dtype=np.float64)
        if not math.isfinite(np.add.reduce(x)):  # x.sum() without its Python wrapper
            return self._hold(x)
        if self._rescore_frames:
            self._buffer.append(x.copy())
        loglik = self._bank.step(x)
        members = self._members
        # every trained metastate is a member most of the time: skip the gather then
        member_ll = loglik.tolist() if self._members_are_all else loglik[self._member_idx].tolist()
        if self.mode == "reset":
            scores = member_ll  # eq. 1: the member with the largest forward log-likelihood
        else:
            # log P(m_t | o_1..t) = log sum_m' P(m' | o_1..t-1) T[m', m] + log P(o_t | window, m)
            log_post = self._carry_prior()
            evidence = self._bank.increment
            if not self._members_are_all:
                evidence = evidence[self._member_idx]
            log_post += self.evidence_scale * evidence
            scores = log_post.tolist()
        # Softmax in plain Python: for <= 8 members it is cheaper than a chain of numpy calls.
        peak = max(scores)
        weights = [math.exp(v - peak) for v in scores]
        total = sum(weights)
        if self.mode == "carry":
            log_total = peak + math.log(total)
            self._member_log_post = log_post - log_total  # finite even where P underflows
        best = scores.index(peak)
        if self.arbiter is not None:
            posterior_row = np.array([weights], dtype=np.float64) / total
            chosen, _, _ = self._arbitrate(x[None, :], posterior_row, self._bank.increment[None, :],
                                           self._estimate)
            self._estimate = chosen[0]
        elif self.mode == "reset" or self._estimate not in members:
            self._estimate = members[best]
        elif peak - scores[members.index(self._estimate)] > self.entry_margins.get(
            members[best], self.switch_margin
        ):
            # hysteresis: leave the current estimate only when another member is clearly better
            self._estimate = members[best]
        return DssStep(
            members=members,
            loglik=dict(zip(members, member_ll, strict=True)),
            estimate=self._estimate,
            predicted_next=self._next_of[self._estimate],
            posterior={m: w / total for m, w in zip(members, weights, strict=True)},
        )

    def step_block(self, features: np.ndarray, *, compiled: bool = True) -> DssBlock:
        """:meth:`step` for each row of *features* (n, F), the DSS membership fixed meanwhile.

        The emissions of the whole block are one matrix product (:meth:`ForwardBank.step_block`);
        the recursions and the estimate stay frame by frame (causal, exactly :meth:`step`).
        """
        x = np.asarray(features, dtype=np.float64).reshape(-1, self.models.n_features)
        n = len(x)
        members = self._members
        m = len(members)
        loglik = np.empty((n, m))
        posterior = np.empty((n, m))
        estimate: list[str] = [self._estimate] * n
        scored = np.isfinite(np.add.reduce(x, axis=1))
        frames_scored = np.empty((n, len(self._all)), dtype=np.int64)
        evidence = np.full((n, len(self._all)), np.nan)
        arbiter = np.full((n, m), np.nan) if self.arbiter is not None else None
        inputs = np.full((n, self.arbiter.n_inputs), np.nan) if self.arbiter is not None else None
        # runs of frames that are all scored or all held (usually the whole block is one run)
        bounds = [0, *(np.flatnonzero(scored[1:] != scored[:-1]) + 1).tolist(), n] if n else [0]
        for t, end in itertools.pairwise(bounds):
            if not scored[t]:
                self._hold(x[t])  # warns once
                held_ll = self._bank.loglik[self._member_idx] if m else np.empty(0)
                held_post = np.exp(np.array(list(self.log_posterior().values())))
                loglik[t:end] = held_ll
                posterior[t:end] = held_post
                estimate[t:end] = [self._estimate] * (end - t)
                frames_scored[t:end] = self._bank.frames_scored
                if arbiter is not None and t > 0:  # the arbiter's row before the held frames
                    arbiter[t:end] = arbiter[t - 1]
            else:
                before = self._bank.frames_scored
                self._score_run(x[t:end], loglik[t:end], posterior[t:end], estimate, t, compiled,
                                evidence[t:end], arbiter[t:end] if arbiter is not None else None,
                                inputs[t:end] if inputs is not None else None)
                grown = before[None, :] + np.arange(1, end - t + 1)[:, None]
                window = self._bank.window_frames
                frames_scored[t:end] = np.minimum(grown, window) if window else grown
        predicted = [self._next_of[e] for e in estimate]
        return DssBlock(members, loglik, posterior, estimate, predicted, scored, frames_scored, evidence,
                        arbiter, inputs)

    def _score_run(self, x: np.ndarray, loglik: np.ndarray, posterior: np.ndarray,
                   estimate: list[str], offset: int, compiled: bool,
                   evidence_out: np.ndarray | None = None, arbiter_out: np.ndarray | None = None,
                   inputs_out: np.ndarray | None = None) -> None:
        """Score consecutive finite rows *x*; fill *loglik*, *posterior*, *estimate* (from *offset*),
        *evidence_out* (every trained metastate's one-frame evidence), *arbiter_out* (the
        arbiter's member probabilities) and *inputs_out* (its inputs)."""
        if self._rescore_frames:
            for row in x:
                self._buffer.append(row.copy())
        all_ll, all_inc = self._bank.step_block(x, compiled=compiled)
        if evidence_out is not None:
            evidence_out[:] = all_inc
        members = self._members
        if self._members_are_all:
            member_ll, evidence = all_ll, all_inc
        else:
            member_ll, evidence = all_ll[:, self._member_idx], all_inc[:, self._member_idx]
        loglik[:] = member_ll
        if self.mode == "reset":
            # eq. 1: the member with the largest forward log-likelihood (the first of equals)
            best = np.argmax(member_ll, axis=1)
            peak = member_ll[np.arange(len(x)), best]
            weights = np.exp(member_ll - peak[:, None])
            posterior[:] = weights / weights.sum(axis=1, keepdims=True)
            chosen = [members[i] for i in best.tolist()]
            estimate[offset:offset + len(x)] = chosen
            self._estimate = chosen[-1]
            return
        before = self._estimate
        self._carry_run(evidence, posterior, estimate, offset, compiled)
        if self.arbiter is not None:
            chosen, proba, inputs = self._arbitrate(x, posterior, all_inc, before, compiled)
            estimate[offset:offset + len(x)] = chosen
            self._estimate = chosen[-1]
            if arbiter_out is not None:
                arbiter_out[:] = proba
            if inputs_out is not None:
                inputs_out[:] = inputs

    def _carry_run(self, evidence: np.ndarray, posterior: np.ndarray, estimate: list[str], offset: int,
                   compiled: bool) -> None:
        """Carry mode over a run: the posterior recursion, and the estimate by the margins."""
        members = self._members
        margins = [self.entry_margins.get(mm, self.switch_margin) for mm in members]
        index_of = {mm: i for i, mm in enumerate(members)}
        current = self._estimate
        if compiled and accel.kernels is not None:
            chosen_index = np.empty(len(evidence), dtype=np.int64)
            log_post = np.ascontiguousarray(self._member_log_post, dtype=np.float64)
            last = accel.kernels.carry_block(
                np.ascontiguousarray(evidence), log_post, np.ascontiguousarray(self._member_trans),
                self.evidence_scale, _TINY, np.asarray(margins, dtype=np.float64),
                index_of.get(current, -1), posterior, chosen_index,
            )
            self._member_log_post = log_post
            estimate[offset:offset + len(evidence)] = [members[i] for i in chosen_index.tolist()]
            self._estimate = members[last]
            return
        for t in range(len(evidence)):
            # log P(m_t | o_1..t) = log sum_m' P(m' | o_1..t-1) T[m', m] + log P(o_t | window, m)
            log_post = self._carry_prior()
            log_post += self.evidence_scale * evidence[t]
            scores = log_post.tolist()
            peak = max(scores)
            weights = [math.exp(v - peak) for v in scores]
            total = sum(weights)
            self._member_log_post = log_post - (peak + math.log(total))
            best = scores.index(peak)
            if current not in index_of:
                current = members[best]
            elif peak - scores[index_of[current]] > margins[best]:
                current = members[best]  # hysteresis: only when another member is clearly better
            estimate[offset + t] = current
            posterior[t] = weights
            posterior[t] /= total
        self._estimate = current

    def _arbitrate(self, x: np.ndarray, posterior: np.ndarray, evidence: np.ndarray,
                   current: str, compiled: bool = True) -> tuple[list[str], np.ndarray, np.ndarray]:
        """The arbiter's estimate of each frame of a run, from the raw features (n, F), the
        members' posterior (n, members) and every trained metastate's evidence (n, K); its
        probability of each member, normalised over the members (n, members); its inputs (n, D)."""
        arbiter = self.arbiter
        assert arbiter is not None
        inputs = self.arbiter_inputs(x, posterior, evidence)
        log_proba = arbiter.log_proba(inputs)
        members = log_proba[:, self._member_vocab]
        with np.errstate(invalid="ignore"):  # a member the arbiter never saw trained: probability 0
            proba = np.exp(members - members.max(axis=1, keepdims=True))
        proba = np.nan_to_num(proba, nan=0.0)
        proba /= np.maximum(proba.sum(axis=1, keepdims=True), 1e-300)
        return arbiter.decide(log_proba, self._members, current, compiled=compiled), proba, inputs

    def arbiter_inputs(self, x: np.ndarray, posterior: np.ndarray, evidence: np.ndarray) -> np.ndarray:
        """The arbiter's (n, D) inputs (:func:`estimator.arbiter.arbiter_inputs`) of a run of
        frames scored with the current members: their raw features (n, F), the members' posterior
        (n, members) and every trained metastate's one-frame evidence (n, K)."""
        n = len(x)
        log_post = np.full((n, len(MANEUVERS)), -np.inf)
        with np.errstate(divide="ignore"):  # a posterior that underflowed to 0 takes the floor
            log_post[:, self._member_vocab] = np.log(posterior)
        all_evidence = np.full((n, len(MANEUVERS)), -np.inf)
        all_evidence[:, self._vocab_of_bank] = evidence
        return arbiter_inputs(log_post, all_evidence, self.models.normalise(x))

    def _hold(self, x: np.ndarray) -> DssStep:
        """A frame with a non-finite feature is not scored (it would poison every recursion)."""
        if not self._warned_non_finite:
            self._warned_non_finite = True
            bad = [i for i, v in enumerate(x.tolist()) if not math.isfinite(v)]
            names = [self.models.feature_names[i] for i in bad if i < len(self.models.feature_names)]
            _log.warning("non-finite feature(s) %s: such frames are skipped (warned once)", names or bad)
        members = self._members
        return DssStep(members, self.loglik(), self._estimate, self._next_of[self._estimate],
                       {m: math.exp(v) for m, v in self.log_posterior().items()})

    # -- internals ----------------------------------------------------------------------------
    @staticmethod
    def _ordered(names: Iterable[str]) -> tuple[str, ...]:
        chosen = set(names)
        return tuple(m for m in MANEUVERS if m in chosen)

    def _uniform_log_post(self) -> np.ndarray:
        return np.full(len(self._members), -np.log(len(self._members)))

    def _idx(self) -> np.ndarray:
        return np.array([self._k[m] for m in self._members], dtype=np.intp)

    def _carry_prior(self) -> np.ndarray:
        """``log sum_m' P(m' | o_1..t-1) T[m', m]`` (floored at _TINY) in a new array."""
        prob = np.exp(self._member_log_post)
        prior = np.matmul(prob, self._member_trans)
        np.maximum(prior, _TINY, out=prior)
        return np.log(prior, out=prior)

    def _on_members_changed(self) -> None:
        self._member_idx = self._idx()
        self._member_vocab = np.array([MANEUVERS.index(m) for m in self._members], dtype=np.intp)
        self._members_are_all = self._members == self._all
        # T restricted to the members, rows renormalised over them (the DSS configuration's FSM)
        self._member_trans = self.fsm.frame_transition_matrix(self._members, self.duration_scale)
        self._next_of = {m: self.fsm.predict_next(m, self._members) for m in self._members}

    def _event(self, kind: Literal["graft", "prune", "reset"], maneuver: str, t_ns: int, frame: int,
               before: Mapping[str, str], after: Mapping[str, str], size_before: int,
               detail: str) -> DssEvent:
        return DssEvent(int(t_ns), int(frame), kind, maneuver, dict(before), dict(after),
                        size_before, len(self._members), detail)

    def _graft(self, maneuver: str, t_ns: int, frame: int,
               before: Mapping[str, str], after: Mapping[str, str]) -> DssEvent:
        if maneuver not in self._k:
            raise EstimatorError(f"cannot graft {maneuver!r}: no trained model (have {self._all})")
        if maneuver in self._members:
            raise EstimatorError(f"cannot graft {maneuver!r}: already in the DSS {self._members}")
        size = len(self._members)
        detail = ""
        if self.mode == "carry":
            log_post = self.log_posterior()
            posterior = {m: float(np.exp(v)) for m, v in log_post.items()}
            q = float(np.clip(self.fsm.entry_probability(maneuver, posterior), _MIN_ENTRY, 0.5))
            log_post = {m: v + float(np.log1p(-q)) for m, v in log_post.items()}  # the others keep 1 - q
            log_post[maneuver] = float(np.log(q))
            self._bank.reset([maneuver])  # a grafted metastate starts scoring now
            detail = f"starts with P={q:.3g} from the FSM"
        self._members = self._ordered((*self._members, maneuver))
        if self.mode == "carry":
            self._member_log_post = _log_normalise(np.array([log_post[m] for m in self._members]))
        else:
            self._member_log_post = self._uniform_log_post()
        self._on_members_changed()
        return self._event("graft", maneuver, t_ns, frame, before, after, size, detail)

    def _prune(self, maneuver: str, t_ns: int, frame: int,
               before: Mapping[str, str], after: Mapping[str, str]) -> DssEvent:
        if maneuver == STRAIGHT:
            raise EstimatorError(f"cannot prune {STRAIGHT}: it is in every DSS configuration")
        if maneuver not in self._members:
            raise EstimatorError(f"cannot prune {maneuver!r}: not in the DSS {self._members}")
        size = len(self._members)
        was_estimate = self._estimate == maneuver
        keep = np.array([m != maneuver for m in self._members])
        self._members = tuple(m for m in self._members if m != maneuver)
        # renormalised over the survivors (in reset mode the reset that follows makes it uniform)
        self._member_log_post = _log_normalise(self._member_log_post[keep])
        self._on_members_changed()
        detail = ""
        if self.mode == "carry":
            if was_estimate:
                self._estimate = self._members[int(np.argmax(self._member_log_post))]
                detail = f"was the estimate; now {self._estimate}"
        elif was_estimate:
            self._estimate = STRAIGHT  # the paper: a pruned current metastate goes to the default
            detail = f"was the estimate; now {STRAIGHT}"
        return self._event("prune", maneuver, t_ns, frame, before, after, size, detail)

    def _maybe_reset(self, t_ns: int, frame: int, before: Mapping[str, str], after: Mapping[str, str],
                     ops: list[DssEvent]) -> list[DssEvent]:
        """``reset`` mode: after any change of the composition, restart every forward recursion."""
        if self.mode != "reset" or not ops:
            return []
        self._bank.reset()
        replayed = list(self._buffer)
        for x in replayed:  # re-test the ongoing observations against the new DSS
            self._bank.step(x)
        self._member_log_post = self._uniform_log_post()
        detail = f"history reset; estimate {self._estimate}"
        if replayed:
            detail += f"; re-scored the last {len(replayed)} frames"
        return [self._event("reset", self._estimate, t_ns, frame, before, after, len(self._members), detail)]
