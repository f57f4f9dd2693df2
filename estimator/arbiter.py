"""The arbiter: the carry DSS's estimate chosen by a learned linear rule over the metastates' outputs.

The paper's estimate is the metastate whose (forward) score is highest. The carry DSS turns the
scores into a posterior over the DSS members, and its estimate is that posterior's argmax with a
hysteresis margin. Each metastate's posterior, however, is judged only by its own HMM: nothing in
it says that, for instance, a lamp with no lateral motion yet is more often Straight than a lane
change. That is what the errors on validation were made of (docs/ESTIMATOR.md, eighth round).

The arbiter is a multinomial logistic regression trained on the labelled training drives. Its
inputs, at each frame, are:

* the carry log posterior of each of the eight maneuvers, in vocabulary order, floored at
  :data:`LOG_POSTERIOR_FLOOR` (a maneuver outside the DSS takes the floor);
* each trained metastate's windowed one-frame evidence relative to the best one, floored at
  :data:`EVIDENCE_FLOOR` (an untrained maneuver takes the floor);
* the frame's features, normalised as the metastate models normalise them.

Its output is a log-probability per maneuver. The estimate is the DSS member with the highest one,
held until another member leads by ``margin`` (Straight is entered without a margin, as in the
carry DSS). So the decision stays causal, and every frame's estimate is still a DSS member: the map
and the RC keep deciding which maneuvers are possible.

Training (:func:`fit_arbiter`) uses the DSS outputs on the same drives the metastates were
trained on. Cross-fitting (models trained on one half, outputs taken on the other) was measured on
validation and gave less (0.876 against 0.884 macro F1), so the cheaper in-sample fit is used.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from estimator import accel
from estimator.errors import EstimatorError
from estimator.vocabulary import MANEUVERS, STRAIGHT

#: Floor of the log posterior inputs (nats): below it a member is as good as absent.
LOG_POSTERIOR_FLOOR = -40.0
#: Floor of the relative one-frame evidence inputs (nats).
EVIDENCE_FLOOR = -30.0
#: The decision's hysteresis: another member must lead the estimate by this much log-probability.
#: Tuned on validation (eighth round, docs/ESTIMATOR.md): 1.0; 0.5 gave the same macro F1 with 40 %
#: more false detections, 1.5 lost recall.
ARBITER_MARGIN = 1.0
#: Class weights of the fit: (largest class share / class share) ** this. 0 weighs every frame alike
#: (the rare maneuvers are then under-called: recall 0.76 for RightLaneChange); 0.5 over-calls them
#: (precision 0.55); tuned: 0.35.
CLASS_WEIGHT_POWER = 0.35
#: Inverse regularisation strength of the fit (scikit-learn's C). 1.0 and 0.05 gave the same
#: figures on validation; 0.05 converges in a fifth of the time.
REGULARISATION_C = 0.05

_INDEX = {m: i for i, m in enumerate(MANEUVERS)}


def input_names(feature_names: Sequence[str]) -> tuple[str, ...]:
    """The names of the arbiter's inputs, in order (what the model file records)."""
    return (*(f"log_posterior/{m}" for m in MANEUVERS), *(f"evidence/{m}" for m in MANEUVERS),
            *(f"feature/{n}" for n in feature_names))


def arbiter_inputs(log_posterior: np.ndarray, evidence: np.ndarray, z: np.ndarray) -> np.ndarray:
    """The (n, 16 + F) inputs of *n* frames from their (n, 8) log posteriors and evidence over the
    vocabulary (NaN or -inf where a maneuver is not a member or not trained) and (n, F) normalised
    features."""
    lp = np.nan_to_num(np.asarray(log_posterior, dtype=np.float64), nan=-np.inf)
    ev = np.nan_to_num(np.asarray(evidence, dtype=np.float64), nan=-np.inf)
    top = ev.max(axis=1, keepdims=True)
    relative = ev - np.where(np.isfinite(top), top, 0.0)
    return np.hstack([np.maximum(lp, LOG_POSTERIOR_FLOOR), np.maximum(relative, EVIDENCE_FLOOR),
                      np.asarray(z, dtype=np.float64)])


@dataclass(frozen=True, eq=False)
class Arbiter:
    """A trained arbiter: ``log_proba = log_softmax(((inputs - mean) / std) @ coef.T + intercept)``
    over ``classes`` (the maneuvers seen in training, vocabulary order)."""

    classes: tuple[str, ...]
    coef: np.ndarray  #: (C, D)
    intercept: np.ndarray  #: (C,)
    input_mean: np.ndarray  #: (D,)
    input_std: np.ndarray  #: (D,)
    margin: float = ARBITER_MARGIN

    def __post_init__(self) -> None:
        problems = self.problems()
        if problems:
            raise EstimatorError(f"inconsistent arbiter: {problems[0]}")

    def problems(self, n_features: int | None = None) -> list[str]:
        """Every inconsistency, as short phrases (empty when usable)."""
        found: list[str] = []
        c, d = len(self.classes), self.input_mean.shape[0] if self.input_mean.ndim == 1 else -1
        if any(m not in _INDEX for m in self.classes) or list(self.classes) != sorted(
                self.classes, key=lambda m: _INDEX.get(m, 99)) or len(set(self.classes)) != c:
            found.append(f"classes {self.classes} are not distinct maneuvers in vocabulary order")
        if STRAIGHT not in self.classes:
            found.append("no Straight class")
        if n_features is not None and d != 2 * len(MANEUVERS) + n_features:
            found.append(f"{d} inputs, expected {2 * len(MANEUVERS) + n_features} for {n_features} features")
        shapes = {"coef": (self.coef, (c, d)), "intercept": (self.intercept, (c,)),
                  "input_mean": (self.input_mean, (d,)), "input_std": (self.input_std, (d,))}
        for name, (arr, shape) in shapes.items():
            if arr.shape != shape or not np.all(np.isfinite(arr)):
                found.append(f"{name} has shape {arr.shape} or non-finite values, expected {shape}")
        if not found and np.any(self.input_std <= 0):
            found.append("input_std has a value <= 0")
        if not (np.isfinite(self.margin) and self.margin >= 0):
            found.append(f"margin {self.margin!r} is not >= 0")
        return found

    @property
    def n_inputs(self) -> int:
        return int(self.input_mean.shape[0])

    # -- scoring ------------------------------------------------------------------------------
    def _standardised(self, inputs: np.ndarray) -> np.ndarray:
        return (np.asarray(inputs, dtype=np.float64) - self.input_mean) / self.input_std

    def log_proba(self, inputs: np.ndarray) -> np.ndarray:
        """(n, 8) log-probability of every maneuver (vocabulary order; -inf for a class never
        seen in training)."""
        scores = self._standardised(inputs) @ self.coef.T
        scores += self.intercept
        top = scores.max(axis=1, keepdims=True)
        scores -= top + np.log(np.exp(scores - top).sum(axis=1, keepdims=True))
        out = np.full((len(scores), len(MANEUVERS)), -np.inf)
        out[:, [_INDEX[m] for m in self.classes]] = scores
        return out

    def contributions(self, inputs: np.ndarray, winner: str, loser: str) -> tuple[np.ndarray, float] | None:
        """Each input's part of the log-odds of *winner* over *loser* at each frame, (n, D), and the
        intercepts' part: they sum to ``log_proba[winner] - log_proba[loser]`` exactly (a linear
        rule decomposes without approximation). None when either was never trained."""
        if winner not in self.classes or loser not in self.classes:
            return None
        a, b = self.classes.index(winner), self.classes.index(loser)
        return (self._standardised(inputs) * (self.coef[a] - self.coef[b]),
                float(self.intercept[a] - self.intercept[b]))

    def decide(self, log_proba: np.ndarray, members: Sequence[str], current: str, *,
               compiled: bool = True) -> list[str]:
        """The estimate of each frame: the member with the highest log-probability, held until
        another member leads it by ``margin`` (Straight is entered at once); *current* is the
        estimate before the first frame. In the compiled kernel when it is built (``compiled``),
        else here in Python: the same choices."""
        cols = [_INDEX[m] for m in members]
        index = {m: i for i, m in enumerate(members)}
        at = index.get(current, -1)
        straight = index.get(STRAIGHT, -1)
        margin = self.margin
        if compiled and accel.kernels is not None:
            chosen_index = np.empty(len(log_proba), dtype=np.int64)
            accel.kernels.arbiter_decide(np.ascontiguousarray(log_proba[:, cols]), at, straight, margin,
                                         chosen_index)
            return [members[i] for i in chosen_index.tolist()]
        scores = log_proba[:, cols].tolist()
        chosen: list[str] = []
        for row in scores:
            peak = max(row)
            best = row.index(peak)
            if at < 0 or (best != at and peak - row[at] > (0.0 if best == straight else margin)):
                at = best
            chosen.append(members[at])
        return chosen

    # -- the model file -----------------------------------------------------------------------
    def to_arrays(self) -> dict[str, np.ndarray]:
        return {"arbiter/coef": self.coef, "arbiter/intercept": self.intercept,
                "arbiter/input_mean": self.input_mean, "arbiter/input_std": self.input_std}

    def metadata(self, feature_names: Sequence[str]) -> dict[str, Any]:
        return {"classes": list(self.classes), "margin": self.margin,
                "inputs": list(input_names(feature_names))}

    @classmethod
    def from_file(cls, arrays: dict[str, np.ndarray], meta: dict[str, Any]) -> Arbiter:
        """The arbiter of a model file's arrays and metadata (raises KeyError, ValueError, TypeError
        or EstimatorError on a malformed one: the loader names the file)."""
        def array(name: str) -> np.ndarray:
            return np.asarray(arrays[f"arbiter/{name}"], np.float64)

        return cls(tuple(str(m) for m in meta["classes"]), array("coef"), array("intercept"),
                   array("input_mean"), array("input_std"), float(meta["margin"]))


def fit_arbiter(inputs: np.ndarray, truth: Sequence[str], *, c: float = REGULARISATION_C,
                class_weight_power: float = CLASS_WEIGHT_POWER, margin: float = ARBITER_MARGIN) -> Arbiter:
    """Fit the arbiter on the (n, D) inputs of the training frames and their labels."""
    from sklearn.linear_model import LogisticRegression

    x = np.asarray(inputs, dtype=np.float64)
    labels = np.array([_INDEX[str(t)] for t in truth])
    if len(x) != len(labels) or x.ndim != 2 or not len(x):
        raise EstimatorError(f"arbiter inputs of shape {x.shape} for {len(labels)} labels")
    present = np.unique(labels)
    if _INDEX[STRAIGHT] not in present or len(present) < 2:
        raise EstimatorError("the arbiter needs Straight and at least one other maneuver in training")
    mean, std = x.mean(axis=0), x.std(axis=0)
    std = np.where(std < 1e-9, 1.0, std)
    share = np.bincount(labels, minlength=len(MANEUVERS)) / len(labels)
    weights = {int(k): float((share.max() / share[k]) ** class_weight_power) for k in present}
    fit = LogisticRegression(C=c, max_iter=1000, class_weight=weights).fit((x - mean) / std, labels)
    classes = tuple(MANEUVERS[int(k)] for k in fit.classes_)
    coef, intercept = np.asarray(fit.coef_, np.float64), np.asarray(fit.intercept_, np.float64)
    if len(classes) == 2:  # scikit-learn's binary form: one row for the second class
        coef = np.vstack([-coef[0] / 2, coef[0] / 2])
        intercept = np.array([-intercept[0] / 2, intercept[0] / 2])
    return Arbiter(classes, coef, intercept, mean, std, margin)


def training_inputs(models: Any, features: np.ndarray, members: Sequence[tuple[str, ...]], *,
                    window_frames: int | None, **dss_options: Any) -> np.ndarray:
    """The arbiter's (T, D) inputs at every frame of one training drive.

    The carry DSS (without an arbiter) runs over the drive's (T, F) raw features in the models'
    feature order, as the replay runs it: its members at each frame are ``members[t]`` (the DSS
    configuration of the frame's roadway condition, trained maneuvers only), grafted and pruned
    where they change. *dss_options* are the carry DSS's settings (evidence scale, margins, ...).
    """
    from estimator.dss import Dss  # the DSS imports this module

    x = np.asarray(features, dtype=np.float64)
    if len(x) != len(members) or not len(x):
        raise EstimatorError(f"{len(x)} frames of features but {len(members)} frames of DSS members")
    dss = Dss(models, models.fsm, mode="carry", window_frames=window_frames, initial_members=members[0],
              use_arbiter=False, **dss_options)
    parts: list[np.ndarray] = []
    start = 0
    while start < len(x):
        target = members[start]
        if set(target) | {STRAIGHT} != set(dss.members):
            dss.configure(target, 0, start, {}, {})
        end = start + 1
        while end < len(x) and members[end] == target:
            end += 1
        block = dss.step_block(x[start:end])
        assert block.evidence is not None
        parts.append(dss.arbiter_inputs(x[start:end], block.posterior, block.evidence))
        start = end
    return np.vstack(parts)


def train_arbiter(models: Any, drives: Sequence[tuple[np.ndarray, Sequence[str], Sequence[tuple[str, ...]]]],
                  *, window_frames: int | None, **dss_options: Any) -> Arbiter:
    """The arbiter of *models*, fitted on training drives given as ``(features, labels, members)``
    per drive (see :func:`training_inputs`)."""
    inputs = [training_inputs(models, f, m, window_frames=window_frames, **dss_options) for f, _, m in drives]
    labels = [str(label) for _, frame_labels, _ in drives for label in frame_labels]
    return fit_arbiter(np.vstack(inputs), labels)
