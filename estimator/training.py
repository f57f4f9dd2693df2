"""Training the metastates: cutting labelled drives into segments, Baum-Welch per maneuver.

Choices (the reasons are in docs/ESTIMATOR.md):

* one hmmlearn ``GMMHMM`` per maneuver, diagonal covariances, left-to-right topology with one skip
  (Straight is ergodic: a window of straight driving has no beginning or end);
* the start distribution is fixed, not learned, and leaves room to enter later states, because
  online scoring (a sliding window) starts in the middle of maneuvers;
* variances are floored inside every M-step (:mod:`estimator.hmmlearn_adapter`, the one module
  that uses hmmlearn's private API);
* initialisation by uniform segmentation (the classic left-to-right "flat start") and k-means
  within each state, a few restarts with jittered boundaries, the best training likelihood kept;
* every run's log-likelihood history must increase; a run that stopped only because it reached
  ``n_iter`` (hmmlearn calls that converged too) is flagged and, by default, warned about;
* every (maneuver, restart) run is an independent job with its own seed, derived from the run's
  ``random_state``, the maneuver's name and the restart: the jobs can run in any order or in
  parallel (``replay train`` runs them on the fleet engine) and give the same models.
"""

from __future__ import annotations

import dataclasses
import logging
import time
import zlib
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np
from sklearn.cluster import KMeans

from estimator.errors import TrainingError
from estimator.fsm import MetastateFsm
from estimator.fsm import learn_fsm as _learn_fsm
from estimator.hmmlearn_adapter import FlooredGMMHMM
from estimator.models import COVARIANCE_TYPE, MetastateModels, MetastateParams
from estimator.vocabulary import MANEUVERS, STRAIGHT

_log = logging.getLogger(__name__)


@dataclass(frozen=True)
class SegmentConfig:
    """How labelled frames become training segments (see :func:`cut_segments`)."""

    min_len: int = 5  #: runs shorter than this are dropped (label noise)
    window_frames: int = 50  #: windowed maneuvers are cut into windows of this many frames
    windowed: tuple[str, ...] = (STRAIGHT, "Stop")  #: long, stationary maneuvers
    context_frames: int = 0  #: frames before a maneuver's start prepended (measured: 0 is best)
    max_frames: int = 600  #: any longer run is also cut into windows of ``window_frames``
    #: Stop in two phases (:data:`STOP_BRAKING` whole, :data:`STOP_STANDING` windowed), split where
    #: the speed first drops below ``stop_speed``; needs the speed column (``cut_segments(speed=)``)
    stop_phases: bool = True
    stop_speed: float = 0.5


#: The two phases of a Stop when ``SegmentConfig.stop_phases``: trained apart, composed into one
#: left-to-right Stop metastate (braking states first, then standing states).
STOP = "Stop"
STOP_BRAKING = "Stop/braking"
STOP_STANDING = "Stop/standing"


@dataclass(frozen=True)
class TrainingConfig:
    """Hyperparameters of the metastate HMMs (defaults and reasons in docs/ESTIMATOR.md)."""

    n_states: int = 4
    n_states_by_maneuver: Mapping[str, int] = field(default_factory=lambda: {STRAIGHT: 5})
    n_mix: int = 6
    ergodic: tuple[str, ...] = (STRAIGHT,)
    #: startprob of a left-to-right model: this much on state 0, the rest spread evenly.
    first_state_entry: float = 0.7
    variance_floor: float = 0.1  #: in normalised units (features have unit variance overall)
    n_iter: int = 100
    tol_per_frame: float = 1e-4  #: EM stops when the log-likelihood gain per frame drops below
    restarts: int = 3
    min_examples: int = 5
    on_not_converged: Literal["warn", "error"] = "warn"
    #: a maneuver with fewer than ``min_examples`` segments: TrainingError, or leave it untrained
    #: (with a warning; the DSS then skips it wherever a configuration names it)
    on_too_few: Literal["error", "skip"] = "error"
    #: at most this many segments per maneuver (windows of long Straight runs are subsampled)
    max_segments: int = 2500
    segments: SegmentConfig = field(default_factory=SegmentConfig)

    def states_for(self, maneuver: str) -> int:
        if maneuver in (STOP_BRAKING, STOP_STANDING):  # a phase: half a maneuver's states
            return max(1, int(self.n_states_by_maneuver.get("Stop", self.n_states)) // 2)
        return int(self.n_states_by_maneuver.get(maneuver, self.n_states))

    def to_json(self) -> dict[str, Any]:
        out = dataclasses.asdict(self)
        out["n_states_by_maneuver"] = dict(self.n_states_by_maneuver)
        return out


# -- segments ---------------------------------------------------------------------------------
def _label_runs(labels: Sequence[str]) -> list[tuple[str, int, int]]:
    """[(label, start, stop), ...] of maximal runs of one label."""
    runs: list[tuple[str, int, int]] = []
    start = 0
    for i in range(1, len(labels) + 1):
        if i == len(labels) or labels[i] != labels[start]:
            runs.append((labels[start], start, i))
            start = i
    return runs


def cut_segments(
    features: np.ndarray,
    labels: Sequence[str],
    *,
    config: SegmentConfig = SegmentConfig(),
    speed: np.ndarray | None = None,
) -> dict[str, list[np.ndarray]]:
    """Cut one drive's (T, F) features into training segments per maneuver.

    Each maximal run of one label is a segment. Runs of ``config.windowed`` maneuvers (Straight,
    Stop) and any run longer than ``max_frames`` are cut into consecutive windows of
    ``window_frames`` (a remainder shorter than ``min_len`` is dropped), so one long straight stretch
    gives many examples the length of the online scoring window instead of one huge sequence.
    Other maneuvers get up to ``context_frames`` frames before their start prepended: the model then
    learns the onset (braking before a turn, the blinker before a lane change), which is what an
    online detector sees first. Runs shorter than ``min_len`` are dropped.
    """
    x = np.asarray(features, dtype=float)
    if x.ndim != 2 or x.shape[0] != len(labels):
        raise TrainingError(f"features of shape {x.shape} do not match {len(labels)} labels")
    out: dict[str, list[np.ndarray]] = {}
    for label, start, stop in _label_runs(labels):
        if label not in MANEUVERS and label not in (STOP_BRAKING, STOP_STANDING):
            raise TrainingError(f"label {label!r} is not a maneuver of the vocabulary")
        if stop - start < config.min_len:
            continue
        if label == "Stop" and config.stop_phases:
            if speed is None:
                raise TrainingError("SegmentConfig.stop_phases needs the speed of every frame")
            slow = np.flatnonzero(np.asarray(speed[start:stop]) < config.stop_speed)
            split = start + (int(slow[0]) if len(slow) else stop - start)
            if split - start >= config.min_len:
                out.setdefault(STOP_BRAKING, []).append(x[start:split].copy())
            w = config.window_frames
            for lo in range(split, stop, w):
                if min(lo + w, stop) - lo >= config.min_len:
                    out.setdefault(STOP_STANDING, []).append(x[lo:min(lo + w, stop)].copy())
            continue
        if label in config.windowed or stop - start > config.max_frames:
            w = config.window_frames
            for lo in range(start, stop, w):
                if min(lo + w, stop) - lo >= config.min_len:
                    out.setdefault(label, []).append(x[lo:min(lo + w, stop)].copy())
        else:
            lo = max(0, start - config.context_frames)
            out.setdefault(label, []).append(x[lo:stop].copy())
    return out


def segment_maneuvers(segments: Mapping[str, object]) -> tuple[str, ...]:
    """The maneuvers that segments were cut for (the Stop phases count as Stop), vocabulary order."""
    present = {STOP if key in (STOP_BRAKING, STOP_STANDING) else key for key in segments}
    return tuple(m for m in MANEUVERS if m in present)


def merge_segments(*per_drive: Mapping[str, list[np.ndarray]]) -> dict[str, list[np.ndarray]]:
    """Concatenate the per-maneuver segment lists of several drives."""
    merged: dict[str, list[np.ndarray]] = {}
    for segments in per_drive:
        for maneuver, segs in segments.items():
            merged.setdefault(maneuver, []).extend(segs)
    return merged


def _initial_params(
    segments: list[np.ndarray], n_states: int, n_mix: int, ergodic: bool,
    hyper: TrainingConfig, rng: np.random.Generator, restart: int,
) -> MetastateParams:
    """Initial parameters for one Baum-Welch run; the frames are first split into states.

    Restart 0 clusters all frames into ``n_states`` groups by k-means and, for a left-to-right
    model, numbers the groups by their mean position within the segments (early group = state 0).
    Restart 1 is the classic flat start (each segment split into equal parts, one per state);
    later restarts jitter those boundaries. Within each state, k-means gives the mixture components.
    """
    x = np.concatenate(segments)
    if ergodic or restart == 0:
        km = KMeans(n_clusters=n_states, n_init=3, random_state=int(rng.integers(2**31)))
        state_of = km.fit_predict(x)
        if not ergodic:
            phase = np.concatenate([(np.arange(len(s)) + 0.5) / len(s) for s in segments])
            mean_phase = [phase[state_of == j].mean() if np.any(state_of == j) else j
                          for j in range(n_states)]
            rank = np.argsort(np.argsort(mean_phase))
            state_of = rank[state_of]
    else:
        parts = []
        for seg in segments:
            phase = (np.arange(len(seg)) + 0.5) / len(seg)
            if restart > 1:  # move every boundary: a different starting point for EM
                phase = np.sort(np.clip(phase + rng.normal(0.0, 0.4 / n_states), 0.0, 1 - 1e-9))
            parts.append(np.minimum((phase * n_states).astype(int), n_states - 1))
        state_of = np.concatenate(parts)
    f = x.shape[1]
    means = np.empty((n_states, n_mix, f))
    covars = np.empty((n_states, n_mix, f))
    weights = np.full((n_states, n_mix), 1.0 / n_mix)
    for j in range(n_states):
        xs = x[state_of == j]
        if len(xs) < 2 * n_mix:
            xs = x  # an (almost) empty state starts from the pooled data
        var = np.maximum(xs.var(axis=0), hyper.variance_floor)
        if n_mix == 1:
            means[j, 0] = xs.mean(axis=0)
            covars[j, 0] = var
            continue
        km = KMeans(n_clusters=n_mix, n_init=1, random_state=int(rng.integers(2**31))).fit(xs)
        for c in range(n_mix):
            member = xs[km.labels_ == c]
            means[j, c] = km.cluster_centers_[c]
            covars[j, c] = np.maximum(member.var(axis=0), hyper.variance_floor) if len(member) > 1 else var
            weights[j, c] = max(len(member), 1)
        weights[j] /= weights[j].sum()
    mean_len = float(np.mean([len(s) for s in segments]))
    startprob, transmat = _topology(n_states, ergodic, mean_len, hyper)
    return MetastateParams(startprob, transmat, weights, means, covars)


def _topology(n: int, ergodic: bool, mean_len: float, hyper: TrainingConfig) -> tuple[np.ndarray, np.ndarray]:
    """Start distribution and initial transition matrix; zeros are kept by Baum-Welch."""
    if ergodic or n == 1:
        trans = np.full((n, n), 0.1 / max(n - 1, 1))
        np.fill_diagonal(trans, 0.9 if n > 1 else 1.0)
        return np.full(n, 1.0 / n), trans
    stay = float(np.clip(1.0 - n / max(mean_len, 1.0), 0.5, 0.98))  # mean_len / n frames per state
    trans = np.zeros((n, n))
    for i in range(n - 1):
        trans[i, i] = stay
        if i + 2 < n:  # one skip: a short or partly seen maneuver may jump a state
            trans[i, i + 1], trans[i, i + 2] = 0.9 * (1 - stay), 0.1 * (1 - stay)
        else:
            trans[i, i + 1] = 1 - stay
    trans[n - 1, n - 1] = 1.0
    start = np.full(n, (1.0 - hyper.first_state_entry) / (n - 1))
    start[0] = hyper.first_state_entry
    return start, trans


@dataclass(frozen=True)
class FitReport:
    """The outcome of one Baum-Welch run: history read from hmmlearn's ``monitor_``."""

    history: tuple[float, ...]
    iterations: int
    converged: bool  #: the gain fell below tol (not merely n_iter reached)
    increasing: bool
    hit_n_iter: bool


def check_convergence(history: Sequence[float], iterations: int, n_iter: int, tol: float) -> FitReport:
    """Judge a log-likelihood history: did it go up, and did it converge before ``n_iter``?

    hmmlearn's ``ConvergenceMonitor.converged`` is also true when the run simply ran out of
    iterations; this check is not fooled by that.
    """
    h = np.asarray(history, dtype=float)
    steps = np.diff(h)
    slack = 1e-9 * np.abs(h[:-1]) + 1e-6  # rounding of sums over many frames
    increasing = bool(np.all(np.isfinite(h)) and np.all(steps >= -slack))
    gain_small = len(h) >= 2 and bool(steps[-1] < tol)
    return FitReport(tuple(float(v) for v in h), iterations, gain_small, increasing,
                     hit_n_iter=iterations >= n_iter and not gain_small)


@dataclass(frozen=True)
class FitJob:
    """One Baum-Welch run: a maneuver's normalised segments, the restart number and its seed."""

    maneuver: str
    restart: int
    segments: list[np.ndarray]
    hyper: TrainingConfig
    seed: tuple[int, ...]

    @property
    def frames(self) -> int:
        return int(sum(len(s) for s in self.segments))


@dataclass(frozen=True)
class FitResult:
    """What one :class:`FitJob` gave: parameters and report, or why the run was discarded."""

    maneuver: str
    restart: int
    params: MetastateParams | None
    report: FitReport | None
    seconds: float
    error: str | None = None  # a degenerate fit (the run raised): names the numerical problem


def job_seed(random_state: int, maneuver: str, *key: int) -> tuple[int, ...]:
    """A seed for one maneuver's random draws: independent of the other maneuvers and their order
    (crc32 of the name, not its position, so adding a maneuver changes no other's fit)."""
    return (int(random_state), zlib.crc32(maneuver.encode()), *key)


def fit_restart(job: FitJob) -> FitResult:
    """One Baum-Welch run of :class:`FitJob` (a pure function of the job: safe on any worker)."""
    started = time.perf_counter()
    rng = np.random.default_rng(job.seed)
    hyper, segments = job.hyper, job.segments
    x = np.concatenate(segments)
    lengths = [len(s) for s in segments]
    n_states = min(hyper.states_for(job.maneuver), min(lengths))
    tol = hyper.tol_per_frame * len(x)
    try:
        init = _initial_params(segments, n_states, hyper.n_mix, job.maneuver in hyper.ergodic, hyper, rng,
                               job.restart)
        model = FlooredGMMHMM(n_components=n_states, n_mix=hyper.n_mix, covariance_type=COVARIANCE_TYPE,
                              n_iter=hyper.n_iter, tol=tol, init_params="", params="tmcw",
                              random_state=int(rng.integers(2**31)))
        model.variance_floor = hyper.variance_floor
        model.startprob_, model.transmat_ = init.startprob, init.transmat
        model.weights_, model.means_, model.covars_ = init.weights, init.means, init.covars
        model.fit(x, lengths)
    except (ValueError, FloatingPointError, np.linalg.LinAlgError) as err:
        return FitResult(job.maneuver, job.restart, None, None, time.perf_counter() - started, str(err))
    report = check_convergence(list(model.monitor_.history), model.monitor_.iter, hyper.n_iter, tol)
    return FitResult(job.maneuver, job.restart, _params_of(model), report, time.perf_counter() - started)


#: Runs the fit jobs and returns their results in the jobs' order (default: here, one by one).
FitMap = Callable[[Sequence[FitJob]], Sequence[FitResult]]


def fit_here(jobs: Sequence[FitJob]) -> list[FitResult]:
    return [fit_restart(job) for job in jobs]


def _best_run(
    maneuver: str, results: Sequence[FitResult], n_segments: int,
) -> tuple[MetastateParams, FitReport]:
    """The restart with the highest final log-likelihood among those whose history increased."""
    best: FitResult | None = None
    for result in sorted(results, key=lambda r: r.restart):
        if result.error is not None:
            raise TrainingError(f"{maneuver}: degenerate Baum-Welch fit on {n_segments} segment(s): "
                                f"{result.error}")
        assert result.report is not None and result.params is not None
        if not result.report.increasing:
            _log.warning("%s restart %d: log-likelihood decreased (%s); run discarded", maneuver,
                         result.restart, result.report.history[-3:])
            continue
        if best is None or result.report.history[-1] > best.report.history[-1]:  # type: ignore[union-attr]
            best = result
    if best is None:
        raise TrainingError(f"{maneuver}: no Baum-Welch run increased the training log-likelihood")
    assert best.params is not None and best.report is not None
    return best.params, best.report


def _params_of(model: FlooredGMMHMM) -> MetastateParams:
    trans = np.array(model.transmat_, dtype=float)
    dead = trans.sum(axis=1) == 0  # a state no training frame reached: make it a harmless self-loop
    trans[dead] = np.eye(len(trans))[dead]
    return MetastateParams(np.array(model.startprob_, dtype=float), trans,
                           np.array(model.weights_, dtype=float), np.array(model.means_, dtype=float),
                           np.array(model.covars_, dtype=float))


def train_metastates(
    segments_by_maneuver: Mapping[str, Sequence[np.ndarray]],
    feature_names: Sequence[str],
    feature_units: Sequence[str],
    hyper: TrainingConfig = TrainingConfig(),
    random_state: int = 0,
    *,
    drives: Sequence[str] = (),
    fsm: MetastateFsm | None = None,
    label_sequences: Sequence[Sequence[str]] | None = None,
    feature_set: str | None = None,
    map_fits: FitMap = fit_here,
) -> MetastateModels:
    """Train one GMM-HMM per maneuver on its segments (raw features, normalised here).

    Raises ``TrainingError`` for a maneuver with fewer than ``hyper.min_examples`` segments, for
    features that are not finite or do not match the names, when no Straight segments exist, and
    (``on_not_converged="error"``) when the best run only reached ``n_iter``.

    With *label_sequences* (per-frame labels of each drive) the metastate FSM is learned too
    (:func:`learn_fsm` over the trained maneuvers; a label without a model counts as Straight).

    The Baum-Welch runs (``hyper.restarts`` per maneuver) are handed to *map_fits* all at once,
    largest first; ``replay train`` passes one that runs them on the fleet engine.
    """
    f = len(feature_names)
    if len(feature_units) != f or f == 0:
        raise TrainingError(f"{f} feature names but {len(feature_units)} units")
    if STRAIGHT not in segments_by_maneuver:
        raise TrainingError(f"no {STRAIGHT} segments: it is in every DSS and must be trained")
    # every maneuver with too few examples named at once, not only the first
    too_few = [f"{m}: {len(segments_by_maneuver[m])} training segment(s), need at least {hyper.min_examples}"
               for m in MANEUVERS if m in segments_by_maneuver
               and len(segments_by_maneuver[m]) < hyper.min_examples
               and (hyper.on_too_few == "error" or m == STRAIGHT)]
    if too_few:
        raise TrainingError("; ".join(too_few) + " (label more drives with these maneuvers, or lower "
                            "min_examples: replay train --min-examples N)")
    segments: dict[str, list[np.ndarray]] = {}
    phased = STOP_BRAKING in segments_by_maneuver and STOP_STANDING in segments_by_maneuver
    if phased and min(len(segments_by_maneuver[STOP_BRAKING]), len(segments_by_maneuver[STOP_STANDING])) \
            < hyper.min_examples:
        phased = False  # too few examples of a phase to train it apart: one Stop model of both
        _log.warning("Stop: too few braking or standing examples to train the phases apart; one model")
    if not phased and (STOP_BRAKING in segments_by_maneuver or STOP_STANDING in segments_by_maneuver):
        # one phase only (e.g. no stop was braked into), or too few: the whole Stop model
        merged = dict(segments_by_maneuver)
        merged[STOP] = [*merged.pop(STOP_BRAKING, []), *merged.pop(STOP_STANDING, []), *merged.get(STOP, [])]
        segments_by_maneuver = merged
    order = [*MANEUVERS, STOP_BRAKING, STOP_STANDING] if phased else MANEUVERS
    for maneuver in (m for m in order if m in segments_by_maneuver):
        segs = [np.asarray(s, dtype=float) for s in segments_by_maneuver[maneuver]]
        if len(segs) < hyper.min_examples and hyper.on_too_few == "skip" and maneuver != STRAIGHT:
            _log.warning("%s: %d training segment(s), fewer than %d; not trained", maneuver, len(segs),
                         hyper.min_examples)
            continue
        if len(segs) < hyper.min_examples:
            raise TrainingError(
                f"{maneuver}: {len(segs)} training segment(s), need at least {hyper.min_examples}")
        if any(s.ndim != 2 or s.shape[1] != f or len(s) < 1 for s in segs):
            raise TrainingError(f"{maneuver}: a segment is not a (T, {f}) matrix")
        if not all(np.all(np.isfinite(s)) for s in segs):
            raise TrainingError(f"{maneuver}: segments hold non-finite feature values")
        if len(segs) > hyper.max_segments:  # evenly spread subsample keeps training time bounded
            rng = np.random.default_rng(job_seed(random_state, maneuver))
            keep = np.sort(rng.choice(len(segs), size=hyper.max_segments, replace=False))
            segs = [segs[i] for i in keep]
        segments[maneuver] = segs
    unknown = sorted(set(segments_by_maneuver) - set(MANEUVERS) - {STOP_BRAKING, STOP_STANDING})
    if unknown:
        raise TrainingError(f"unknown maneuver(s) {unknown}")

    pooled = np.concatenate([s for segs in segments.values() for s in segs])
    mean, std = pooled.mean(axis=0), pooled.std(axis=0)
    constant = [n for n, s in zip(feature_names, std, strict=True) if s < 1e-9]
    if constant:
        _log.warning("features %s are constant in the training data; they carry no information", constant)
    std = np.where(std < 1e-9, 1.0, std)

    params: dict[str, MetastateParams] = {}
    provenance: dict[str, Any] = {"drives": list(drives), "random_state": random_state, "segments": {},
                                  "feature_set": feature_set,
                                  "frames": {}, "loglik_history": {}, "converged": {}, "hit_n_iter": {},
                                  "restart_final_loglik": {}, "seconds": {}}
    jobs = [FitJob(maneuver, restart, [(s - mean) / std for s in segs], hyper,
                   job_seed(random_state, maneuver, restart + 1))
            for maneuver, segs in segments.items() for restart in range(max(1, hyper.restarts))]
    by_size = sorted(range(len(jobs)), key=lambda i: -jobs[i].frames)  # the longest start first
    results = dict(zip(by_size, map_fits([jobs[i] for i in by_size]), strict=True))
    for maneuver, segs in segments.items():
        runs = [results[i] for i, job in enumerate(jobs) if job.maneuver == maneuver]
        # -- (debug branch) a degenerate fit names its maneuver --
        p, report = _best_run(maneuver, runs, len(segs))
        degenerate = p.problems(f)
        if degenerate:
            raise TrainingError(f"{maneuver}: degenerate Baum-Welch fit on {len(segs)} segment(s): "
                                f"{'; '.join(degenerate)}")
        # -- end --
        if report.hit_n_iter:
            message = (f"{maneuver}: Baum-Welch stopped at n_iter={hyper.n_iter} without converging "
                       f"(last gain {report.history[-1] - report.history[-2]:.3g} >= tol)")
            if hyper.on_not_converged == "error":
                raise TrainingError(message)
            _log.warning(message)
        params[maneuver] = p
        provenance["segments"][maneuver] = len(segs)
        provenance["frames"][maneuver] = int(sum(len(s) for s in segs))
        provenance["loglik_history"][maneuver] = list(report.history)
        provenance["converged"][maneuver] = report.converged
        provenance["hit_n_iter"][maneuver] = report.hit_n_iter
        runs.sort(key=lambda r: r.restart)
        provenance["restart_final_loglik"][maneuver] = [r.report.history[-1] for r in runs if r.report]
        provenance["seconds"][maneuver] = round(sum(r.seconds for r in runs), 3)  # summed over restarts
        _log.info("%s: %d segments, %d iterations, log-likelihood %.1f", maneuver, len(segs),
                  report.iterations, report.history[-1])
    if STOP_BRAKING in params and STOP_STANDING in params:
        braking_frames = float(np.mean([len(s) for s in segments[STOP_BRAKING]]))
        params["Stop"] = compose_phases(params.pop(STOP_BRAKING), params.pop(STOP_STANDING), braking_frames)
        provenance["stop_phases"] = {"braking_states": int(params["Stop"].n_states // 2),
                                     "mean_braking_frames": round(braking_frames, 1)}
    if label_sequences is not None and fsm is None:
        trained = set(params)
        fsm = _learn_fsm(([m if m in trained else STRAIGHT for m in labels] for labels in label_sequences),
                         tuple(params))
    if fsm is not None and set(fsm.maneuvers) != set(params):
        raise TrainingError(f"FSM maneuvers {fsm.maneuvers} differ from the trained ones {tuple(params)}")
    return MetastateModels(params=params, feature_names=tuple(feature_names),
                           feature_units=tuple(feature_units), feature_mean=mean, feature_std=std,
                           hyperparameters=hyper.to_json(), provenance=provenance, fsm=fsm)


def compose_phases(first: MetastateParams, second: MetastateParams, first_frames: float) -> MetastateParams:
    """One left-to-right HMM: the states of *first* (braking), then those of *second* (standing).

    The last state of *first* leaves for the first state of *second* with the rate that gives its
    share of the mean phase length (*first_frames*); a window may also start in the standing phase
    (a stop already under way): start probability 0.7 on the first phase, 0.3 on the second.
    Both parts keep their own trained emissions (mixtures padded with zero-weight components when
    their numbers differ).
    """
    n1, n2 = first.n_states, second.n_states
    m = max(first.n_mix, second.n_mix)

    def pad(p: MetastateParams) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        extra = m - p.n_mix
        w = np.pad(p.weights, ((0, 0), (0, extra)))
        mu = np.pad(p.means, ((0, 0), (0, extra), (0, 0)))
        cov = np.pad(p.covars, ((0, 0), (0, extra), (0, 0)), constant_values=1.0)
        return w, mu, cov

    w1, mu1, c1 = pad(first)
    w2, mu2, c2 = pad(second)
    trans = np.zeros((n1 + n2, n1 + n2))
    trans[:n1, :n1] = first.transmat
    trans[n1:, n1:] = second.transmat
    leave = float(np.clip(n1 / max(first_frames, 1.0), 0.02, 0.5))
    trans[n1 - 1, n1 - 1] = 1.0 - leave
    trans[n1 - 1, n1] = leave
    start = np.concatenate([0.7 * first.startprob, 0.3 * second.startprob])
    return MetastateParams(start / start.sum(), trans, np.vstack([w1, w2]), np.vstack([mu1, mu2]),
                           np.vstack([c1, c2]))


# The FSM is learned from the same labels; re-exported here so training has one import.
learn_fsm = _learn_fsm
