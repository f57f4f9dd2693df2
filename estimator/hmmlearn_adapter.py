"""The one place this project touches hmmlearn's private API: the Baum-Welch model it trains.

Training subclasses hmmlearn's ``GMMHMM`` and overrides hooks that hmmlearn does not document as
public (``_init``, ``_do_estep``, ``_do_mstep``) and calls its compiled forward/backward passes
(``hmmlearn._hmmc``). Those can change in any release, so they are used here only, and the
version is checked when this module is imported: an hmmlearn outside the tested range fails
loudly, naming the range, instead of training subtly different models. The range is also
pyproject.toml's pin; widen both together after ``tests/test_training.py`` passes on the new one
(it pins this E-step to hmmlearn's own on the same parameters).

Why the overrides (reasons in docs/ESTIMATOR.md):

* variances are floored inside every M-step (hmmlearn's GMMHMM applies ``min_covar`` only at
  initialisation): binary features such as a blinker are constant within a state and would
  otherwise collapse to a zero variance and an infinite density;
* the initial parameters are ours (``estimator.training``), so GMMHMM's own k-means init is skipped;
* the E-step is vectorised over all frames of all segments (hmmlearn's loops in Python per
  segment and calls scipy's logsumexp per state: with hundreds of short segments that dominated).
"""

from __future__ import annotations

import itertools
from typing import Any

import hmmlearn
import numpy as np

#: hmmlearn releases whose private API this module was tested against: [low, high).
SUPPORTED = ((0, 3, 2), (0, 4, 0))


def _version_tuple(text: str) -> tuple[int, ...]:
    parts = []
    for piece in text.split(".")[:3]:
        digits = "".join(itertools.takewhile(str.isdigit, piece))
        parts.append(int(digits) if digits else 0)
    return tuple(parts)


def check_version(version: str) -> None:
    """Raise ImportError when *version* of hmmlearn is outside :data:`SUPPORTED`."""
    low, high = SUPPORTED
    if not low <= _version_tuple(version) < high:
        raise ImportError(
            f"hmmlearn {version} is not supported: estimator/hmmlearn_adapter.py uses its private "
            f"E-step API, tested with >={'.'.join(map(str, low))},<{'.'.join(map(str, high))}; "
            f"install 'hmmlearn>={'.'.join(map(str, low))},<{'.'.join(map(str, high))}'"
        )


check_version(hmmlearn.__version__)

from hmmlearn import _hmmc  # noqa: E402  (only after the version check)
from hmmlearn.base import BaseHMM  # noqa: E402
from hmmlearn.hmm import GMMHMM  # noqa: E402


class FlooredGMMHMM(GMMHMM):
    """GMMHMM whose M-step keeps every variance >= ``variance_floor`` and whose init is ours.

    Flooring a diagonal variance is the exact constrained maximiser of the M-step (the objective
    is unimodal in each variance), so EM stays monotone.
    """

    variance_floor = 1e-3
    means_: np.ndarray
    covars_: np.ndarray
    weights_: np.ndarray

    def _init(self, X: np.ndarray, lengths: Any = None) -> None:
        # Parameters are set by the caller; skip GMMHMM's k-means init (it runs even when
        # init_params is empty) and only set n_features and the (flat) priors.
        BaseHMM._init(self, X, lengths)
        self._init_covar_priors()
        self._fix_priors_shape()

    def _do_mstep(self, stats: dict[str, Any]) -> None:
        previous_means, previous_covars = self.means_.copy(), self.covars_.copy()
        with np.errstate(divide="ignore", invalid="ignore"):
            super()._do_mstep(stats)
        # A component no frame belongs to any more (weight 0) gets 0/0: keep its old values.
        means: np.ndarray = np.where(np.isfinite(self.means_), self.means_, previous_means)
        covars: np.ndarray = np.where(np.isfinite(self.covars_), self.covars_, previous_covars)
        self.means_, self.covars_ = means, covars
        np.maximum(self.covars_, self.variance_floor, out=self.covars_)

    def _log_weighted_densities(self, x: np.ndarray) -> np.ndarray:
        """log w_jm N(x_t; mu_jm, diag v_jm) for all t, j, m at once: shape (T, N, M)."""
        n, m, f = self.means_.shape
        prec = (1.0 / self.covars_).reshape(n * m, f)
        mu = self.means_.reshape(n * m, f)
        # sum_f (x - mu)^2 / v = x^2 . prec - 2 x . (mu prec) + mu^2 . prec
        quad = (x * x) @ prec.T - 2.0 * x @ (mu * prec).T + np.sum(mu * mu * prec, axis=1)
        log_norm = -0.5 * (f * np.log(2 * np.pi) + np.sum(np.log(self.covars_), axis=-1)).reshape(n * m)
        with np.errstate(divide="ignore"):
            log_w = np.log(self.weights_).reshape(n * m)
        return (log_norm + log_w - 0.5 * quad).reshape(len(x), n, m)

    def _do_estep(self, X: np.ndarray, lengths: Any) -> tuple[dict[str, Any], float]:
        """hmmlearn's E-step, vectorised: emissions and mixture statistics for all frames at once.

        The forward and backward passes are still hmmlearn's compiled ones, per sequence.
        """
        stats = self._initialize_sufficient_statistics()
        log_comp = self._log_weighted_densities(X)
        log_frame = logsumexp(log_comp, axis=2)  # (T, N)
        posteriors = np.empty_like(log_frame)
        total = 0.0
        bounds = np.concatenate([[0], np.cumsum(lengths)])
        for lo, hi in itertools.pairwise(bounds):
            frames = log_frame[lo:hi]
            logprob, fwd = _hmmc.forward_log(self.startprob_, self.transmat_, frames)
            bwd = _hmmc.backward_log(self.startprob_, self.transmat_, frames)
            gamma = fwd + bwd
            posteriors[lo:hi] = np.exp(gamma - logsumexp(gamma, axis=1)[:, None])
            stats["nobs"] += 1
            if "s" in self.params:
                stats["start"] += posteriors[lo]
            if "t" in self.params and hi - lo > 1:
                with np.errstate(under="ignore"):
                    stats["trans"] += np.exp(_hmmc.compute_log_xi_sum(fwd, self.transmat_, bwd, frames))
            total += logprob
        with np.errstate(under="ignore"):
            post_comp_mix = posteriors[:, :, None] * np.exp(log_comp - log_frame[:, :, None])
        stats["post_mix_sum"] += post_comp_mix.sum(axis=0)
        stats["post_sum"] += posteriors.sum(axis=0)
        if "m" in self.params:
            stats["m_n"] += np.einsum("ijk,il->jkl", post_comp_mix, X)
        if "c" in self.params:
            centered2 = np.square(X[:, None, None, :] - self.means_)
            stats["c_n"] += np.einsum("ijk,ijkl->jkl", post_comp_mix, centered2)
        return stats, total


def logsumexp(a: np.ndarray, axis: int) -> np.ndarray:
    """log(sum(exp(a))) along *axis*; rows of -inf give -inf (numpy only: scipy's is slow here)."""
    peak = np.max(a, axis=axis, keepdims=True)
    peak = np.where(np.isfinite(peak), peak, 0.0)
    with np.errstate(divide="ignore", under="ignore"):
        return np.squeeze(np.log(np.sum(np.exp(a - peak), axis=axis, keepdims=True)) + peak, axis=axis)
