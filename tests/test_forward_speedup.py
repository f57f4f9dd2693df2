"""The optimised online step gives bit-identical results to the implementation it replaced.

``_ReferenceBank`` and ``_ReferenceDss`` keep the previous (slower, simpler) ``ForwardBank.step``
and ``Dss.step`` verbatim; every output of the optimised code must equal theirs exactly (``==``,
not approximately) on random models, drives, windows, modes, grafts, prunes, resets and
non-finite frames.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Any

import numpy as np
import pytest

from estimator.dss import _TINY, Dss, DssStep
from estimator.forward import _UNDERFLOW_GUARD, ForwardBank
from estimator.fsm import MetastateFsm
from estimator.models import MetastateModels, MetastateParams
from estimator.vocabulary import MANEUVERS, STRAIGHT

N_FEATURES = 5


class _ReferenceBank(ForwardBank):
    """The previous ForwardBank step: fresh arrays, numpy reductions over the state axis."""

    def __init__(self, models: MetastateModels, window_frames: int | None = None) -> None:
        super().__init__(models, window_frames=window_frames)
        n_slots = window_frames or 1
        self._p = np.zeros((n_slots, self._k * self._n))
        self._cum = np.zeros((n_slots, self._k))
        self._loglik = np.zeros(self._k)
        self._increment = np.zeros(self._k)
        self._frames = np.zeros(self._k, dtype=np.int64)

    @property
    def loglik(self) -> np.ndarray:
        return self._loglik

    @property
    def increment(self) -> np.ndarray:
        return self._increment

    @property
    def frames_scored(self) -> np.ndarray:
        frames = np.minimum(self._frames, self.window_frames) if self.window_frames else self._frames
        return np.asarray(frames)

    def reset(self, maneuvers: Iterable[str] | None = None) -> None:
        ks = list(range(self._k)) if maneuvers is None else [self._position[m] for m in maneuvers]
        self._fresh[ks] = True
        self._any_fresh = True
        self._loglik[ks] = 0.0
        self._increment[ks] = 0.0
        self._frames[ks] = 0

    def step(self, features: np.ndarray) -> np.ndarray:
        n = self._n
        centred, squared = self._u_lin, self._u_sq
        np.subtract(features, self._mean, out=centred)
        np.multiply(centred, centred, out=squared)
        comp = self._comp
        np.matmul(self._u, self._w, out=comp)
        comp += self._const
        logb = self._logb
        np.logaddexp.reduce(self._comp_by_mix, axis=0, out=logb)
        pred = self._pred
        np.matmul(self._p, self._trans, out=pred)
        n_slots = pred.shape[0]
        if self.window_frames:
            restart_slot = self._t % n_slots
            pred[restart_slot] = self._startprob
            self._cum[restart_slot] = 0.0
        if self._any_fresh:
            cols = np.repeat(self._fresh, n)
            pred[:, cols] = self._startprob[cols]
            self._cum[:, self._fresh] = 0.0
            self._fresh[:] = False
            self._any_fresh = False
        step_log_norm = self._reference_normalise_fast(pred, logb)
        if step_log_norm is None:
            step_log_norm = self._normalise_in_log_space(pred, logb)
        self._cum += step_log_norm
        oldest = (self._t + 1) % n_slots
        self._loglik[:] = self._cum[oldest]
        self._increment[:] = step_log_norm[oldest]
        self._frames += 1
        self._t += 1
        return self._loglik

    def _reference_normalise_fast(self, pred: np.ndarray, logb: np.ndarray) -> np.ndarray | None:
        k, n = self._k, self._n
        logb2 = logb.reshape(k, n)
        shift = logb2.max(axis=1)
        scaled_b = np.exp(logb2 - shift[:, None])
        p3 = self._p.reshape(-1, k, n)
        np.multiply(pred.reshape(-1, k, n), scaled_b, out=p3)
        total = p3.sum(axis=2)
        if total.min() < _UNDERFLOW_GUARD:
            return None
        p3 /= total[:, :, None]
        log_norm = np.log(total)
        log_norm += shift
        return log_norm


class _ReferenceDss(Dss):
    """The previous Dss.step over the previous bank."""

    def __init__(self, models: MetastateModels, **kwargs: Any) -> None:
        super().__init__(models, **kwargs)
        self._bank = _ReferenceBank(models, window_frames=kwargs.get("window_frames"))

    def step(self, features: np.ndarray) -> DssStep:
        x = np.asarray(features, dtype=np.float64)
        if not math.isfinite(x.sum()):
            return self._hold(x)
        if self._rescore_frames:
            self._buffer.append(x.copy())
        loglik = self._bank.step(x)
        members = self._members
        member_ll = loglik[self._member_idx].tolist()
        if self.mode == "reset":
            scores = member_ll
        else:
            prob = np.exp(self._member_log_post)
            log_post = np.log(np.maximum(prob @ self._member_trans, _TINY))
            log_post += self.evidence_scale * self._bank.increment[self._member_idx]
            scores = log_post.tolist()
        peak = max(scores)
        weights = [math.exp(v - peak) for v in scores]
        total = sum(weights)
        if self.mode == "carry":
            log_total = peak + math.log(total)
            self._member_log_post = log_post - log_total
        best = scores.index(peak)
        if (self.mode == "reset" or self._estimate not in members
                or peak - scores[members.index(self._estimate)]
                > self.entry_margins.get(members[best], self.switch_margin)):
            self._estimate = members[best]
        return DssStep(members, dict(zip(members, member_ll, strict=True)), self._estimate,
                       self._next_of[self._estimate],
                       {m: w / total for m, w in zip(members, weights, strict=True)})


def random_models(seed: int, max_states: int) -> MetastateModels:
    """A model per maneuver with 1..max_states states (padding exercised) and 1..3 mixtures."""
    rng = np.random.default_rng(seed)
    params = {}
    for maneuver in MANEUVERS:
        n, m = int(rng.integers(1, max_states + 1)), int(rng.integers(1, 4))
        trans = np.triu(rng.dirichlet(np.ones(n), size=n))
        trans /= trans.sum(axis=1, keepdims=True)
        params[maneuver] = MetastateParams(
            rng.dirichlet(np.ones(n)), trans, rng.dirichlet(np.ones(m), size=n),
            2.0 * rng.normal(size=(n, m, N_FEATURES)), rng.uniform(0.2, 2.0, size=(n, m, N_FEATURES)))
    names = tuple(f"f{i}" for i in range(N_FEATURES))
    return MetastateModels(params, names, ("1",) * N_FEATURES, rng.normal(size=N_FEATURES),
                           rng.uniform(0.5, 2.0, size=N_FEATURES),
                           fsm=MetastateFsm.uniform(MANEUVERS, mean_duration_frames=30.0))


def random_drive(seed: int, frames: int) -> np.ndarray:
    """Mostly plausible frames, some far outliers (the log-space fallback), a few NaN frames."""
    rng = np.random.default_rng(seed + 1)
    x = rng.normal(scale=2.0, size=(frames, N_FEATURES))
    outliers = rng.random(frames) < 0.03
    x[outliers] *= 400.0
    x[rng.random(frames) < 0.01, int(rng.integers(N_FEATURES))] = np.nan
    return x


@pytest.mark.parametrize("window", [None, 1, 4, 30])
@pytest.mark.parametrize("max_states", [1, 4, 9])
def test_bank_step_is_bit_identical_to_the_previous_step(window: int | None, max_states: int) -> None:
    seed = 1000 * max_states + (window or 0)
    models = random_models(seed, max_states)
    fast, reference = ForwardBank(models, window_frames=window), _ReferenceBank(models, window)
    rng = np.random.default_rng(seed + 2)
    for t, x in enumerate(random_drive(seed, 300)):
        if not np.isfinite(x).all():
            continue
        if rng.random() < 0.03:  # resets of a random subset of metastates
            chosen = [m for m in models.maneuvers if rng.random() < 0.5]
            fast.reset(chosen)
            reference.reset(chosen)
        assert np.array_equal(fast.step(x), reference.step(x)), t
        assert np.array_equal(fast.loglik, reference.loglik), t
        assert np.array_equal(fast.increment, reference.increment), t
        assert np.array_equal(fast.frames_scored, reference.frames_scored), t


@pytest.mark.parametrize("mode", ["reset", "carry"])
@pytest.mark.parametrize("window", [None, 7, 30])
def test_dss_step_is_bit_identical_to_the_previous_step(mode: str, window: int | None) -> None:
    seed = 77 + (window or 0) + (mode == "carry")
    models = random_models(seed, 5)
    kwargs = {"mode": mode, "window_frames": window, "rescore_frames": 3 if mode == "reset" else 0}
    fast, reference = Dss(models, **kwargs), _ReferenceDss(models, **kwargs)  # type: ignore[arg-type]
    rng = np.random.default_rng(seed + 3)
    for t, x in enumerate(random_drive(seed, 400)):
        if rng.random() < 0.05:  # a new DSS configuration (prunes and grafts)
            target = {m for m in MANEUVERS if rng.random() < 0.6} | {STRAIGHT}
            assert fast.configure(target, t, t, {}, {}) == reference.configure(target, t, t, {}, {})
        assert fast.step(x) == reference.step(x), t
        assert fast.log_posterior() == reference.log_posterior(), t
