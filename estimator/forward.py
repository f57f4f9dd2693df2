"""The online, causal forward recursion for every metastate at once.

hmmlearn's forward pass is batch-only; eq. 1 of the paper needs ``log P(o_1..o_t | lambda_i)`` at
every frame, which we get from one forward step per frame:

    alpha_t(j) = log sum_i exp(alpha_{t-1}(i) + log A_ij) + log b_j(o_t)

computed for all K metastates in one chain of numpy calls (no Python loop over metastates):

* emissions: every Gaussian component of every state of every metastate is one column of a single
  (2F, K*N*M) matrix, ``log N(z; mu, diag v) = z^2 . (-1/(2v)) + z . (mu/v) + const``, so all
  component log-densities are one matrix product on ``[z^2, z]``; a log-sum-exp over the M
  mixtures gives ``log b`` (K*N,);
* transitions: the forward variable is kept normalised per metastate, ``p = exp(alpha - log c_t)``
  (a probability vector; ``log c_t`` is the per-step normaliser), so the log-sum-exp over i is
  exactly ``log(p @ A)``. All metastates' A are one block-diagonal (K*N, K*N) matrix: one product;
* the new forward variable ``p_t ∝ (p_{t-1} A) * b`` is formed with ``b`` scaled by each
  metastate's largest emission, ``exp(log b - max_j log b)`` in (0, 1] — exact, and it cannot
  overflow. It could underflow only when every occupiable state explains the frame ~460+ nats
  worse than an unoccupiable one; that is detected (normaliser below 1e-200) and the step is then
  redone fully in log space (``alpha = log(p A) + log b``, normalised by log-sum-exp). Either way
  the log-likelihood itself is only ever accumulated in log space;
* metastates with fewer states are padded to the common N with states that are never entered
  (zero start and transition probability, i.e. ``-inf`` in log space).

The per-step normaliser ``d_t = log P(o_t | o_1..o_{t-1}, lambda)`` sums to the prefix
log-likelihood, equal to ``hmmlearn``'s ``score`` of the prefix (tests check 1e-6).

Scored-sequence limits (paper section III, "diminishing likelihoods"):

* ``window_frames=None``: scored since the last reset (the paper: the DSS restarts at each reset);
* ``window_frames=W``: exactly the last W frames. We keep a ring of W forward variables ("slots");
  slot ``t mod W`` is restarted from ``startprob`` at frame t, so at every frame some slot started
  exactly W-1 frames ago and its accumulated log-likelihood is ``log P(o_{t-W+1}..o_t | lambda)`` —
  identical to hmmlearn's ``score`` of the last W observations (not an approximation). Cost: W times
  the transition work, still one matrix product (W, K*N) @ (K*N, K*N).

``increment`` is the oldest slot's normaliser at this frame: ``log P(o_t | o_{t-W+1}..o_{t-1})``,
the windowed one-frame evidence the DSS's ``carry`` mode feeds to its top-level HMM.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import numpy as np

from estimator import accel
from estimator.errors import EstimatorError
from estimator.models import MetastateModels

#: Stands in for log(0) in emission constants (a finite value keeps max-subtraction free of NaN).
_LOG_ZERO = -1e300
#: Below this a per-metastate normaliser of the fast path may have lost precision to underflow.
_UNDERFLOW_GUARD = 1e-200


class ForwardBank:
    """Causal log-space forward recursion for K metastates, windowed or since the last reset.

    Parameters
    ----------
    models : MetastateModels
    maneuvers : sequence of str, optional
        Which metastates to run (default: all of ``models``); the order of ``loglik``.
    window_frames : int or None
        Score the last W frames (W >= 1), or since the last reset when None.
    """

    def __init__(
        self,
        models: MetastateModels,
        maneuvers: Sequence[str] | None = None,
        window_frames: int | None = None,
    ) -> None:
        self.maneuvers: tuple[str, ...] = tuple(maneuvers) if maneuvers is not None else models.maneuvers
        missing = [m for m in self.maneuvers if m not in models.params]
        if missing or not self.maneuvers:
            raise EstimatorError(
                f"no model for metastate(s) {missing or 'any'}; models hold {models.maneuvers}")
        if window_frames is not None and window_frames < 1:
            raise EstimatorError(f"window_frames must be >= 1 or None, got {window_frames}")
        self.window_frames = window_frames
        self._position = {m: k for k, m in enumerate(self.maneuvers)}
        self._mean = models.feature_mean.astype(np.float64)
        self._build(models)
        n_slots = window_frames or 1
        kn = self._k * self._n
        self._p = np.zeros((n_slots, kn))  # normalised forward variable per slot and metastate
        self._cum = np.zeros((n_slots, self._k))  # log-likelihood accumulated since each slot's start
        self._mant = np.ones((n_slots, self._k))  # scratch of the compiled kernel
        self._fresh = np.ones(self._k, dtype=bool)  # metastates whose next frame is a first frame
        self._any_fresh = True
        self._t = 0
        # Work buffers reused every step (the step allocates almost nothing).
        self._u = np.empty(2 * self._f)
        self._u_sq, self._u_lin = self._u[: self._f], self._u[self._f :]  # views: [(x-mean)^2, x-mean]
        self._comp = np.empty(self._w.shape[1])
        self._comp_by_mix = self._comp.reshape(self._m, kn)
        self._logb = np.empty(kn)
        self._pred = np.empty((n_slots, kn))
        self._alpha = np.empty((n_slots, kn))
        self._loglik = np.zeros(self._k)
        self._increment = np.zeros(self._k)
        self._started_at = np.zeros(self._k, dtype=np.int64)  # step count at each metastate's reset
        # Read-only views handed out by the properties, made once (a view + flag change per call
        # costs ~1 µs, a noticeable share of the step budget).
        self._loglik_view = _read_only(self._loglik)
        self._increment_view = _read_only(self._increment)
        # Buffers and fixed views of the fast normalisation (metastate-major views of the above).
        k, n = self._k, self._n
        self._logb2 = self._logb.reshape(k, n)
        self._pred3 = self._pred.reshape(n_slots, k, n)
        self._p3 = self._p.reshape(n_slots, k, n)
        self._shift = np.empty(k)
        self._shift_col = self._shift[:, None]
        self._scaled_b = np.empty((k, n))
        self._total = np.empty((n_slots, k))
        self._total_col = self._total[:, :, None]
        self._log_norm = np.empty((n_slots, k))
        if n_slots == 1:
            # One slot: the accumulated log-likelihood and the step normaliser are loglik and
            # increment themselves (shared memory), which saves two copies per step.
            self._cum = self._loglik.reshape(1, k)
            self._log_norm = self._increment.reshape(1, k)
        # With many slots numpy's reduction over the short state axis is slow (~4 µs for 30 slots);
        # adding the N state columns one after another is ~2x faster and gives the same bits: for
        # fewer than 8 terms numpy's sum is exactly this left-to-right order (pairwise summation
        # only starts at 8), and 0 + p = p for the first term. tests/test_forward_speedup.py pins it.
        self._state_columns = ([self._p3[:, :, j] for j in range(n)]
                               if n_slots > 1 and 2 <= n < 8 else None)

    # -- precomputation -----------------------------------------------------------------------
    def _build(self, models: MetastateModels) -> None:
        params = [models.params[m] for m in self.maneuvers]
        k, f = len(params), models.n_features
        n = max(p.n_states for p in params)
        m = max(p.n_mix for p in params)
        self._k, self._n, self._m, self._f = k, n, m, f
        # Component columns are ordered (mixture, metastate, state): the M mixtures of one state
        # are then M contiguous rows of length K*N, combined by one logaddexp reduction.
        w = np.zeros((2 * f, m, k, n))  # rows 0..F-1 multiply z^2, rows F..2F-1 multiply z
        const = np.full((m, k, n), _LOG_ZERO)
        startprob = np.zeros((k, n))
        trans = np.zeros((k * n, k * n))
        for i, p in enumerate(params):
            ni, mi = p.n_states, p.n_mix
            prec = 1.0 / p.covars  # (ni, mi, F)
            w[:f, :mi, i, :ni] = np.transpose(-0.5 * prec, (2, 1, 0))  # z^2 * (-1 / 2v)
            w[f:, :mi, i, :ni] = np.transpose(p.means * prec, (2, 1, 0))  # z * (mu / v)
            with np.errstate(divide="ignore"):
                log_w = np.where(p.weights > 0, np.log(p.weights), _LOG_ZERO)
            # const = log w - 1/2 sum(log 2 pi v) - 1/2 sum(mu^2 / v)
            const[:mi, i, :ni] = (log_w - 0.5 * np.sum(np.log(2 * np.pi * p.covars), axis=-1)
                                  - 0.5 * np.sum(p.means**2 * prec, axis=-1)).T
            startprob[i, :ni] = p.startprob
            trans[i * n:i * n + ni, i * n:i * n + ni] = p.transmat
        # z = (x - mean) / std: fold 1/std into the rows so the step only centres x
        inv_std = 1.0 / models.feature_std
        w[:f] *= (inv_std**2)[:, None, None, None]
        w[f:] *= inv_std[:, None, None, None]
        self._w = w.reshape(2 * f, m * k * n)
        self._const = const.reshape(m * k * n)
        self._startprob = startprob.reshape(k * n)
        self._trans = trans
        # each metastate's own state count: the compiled kernel runs no padded state
        self._sizes = np.array([p.n_states for p in params], dtype=np.intc)
        # the same transitions per metastate (K, N, N), as the compiled kernel reads them
        self._trans3 = np.ascontiguousarray(
            np.stack([trans[i * n:(i + 1) * n, i * n:(i + 1) * n] for i in range(k)])
        )

    # -- state --------------------------------------------------------------------------------
    @property
    def loglik(self) -> np.ndarray:
        """Per-metastate log-likelihood of the scored sequence, shape (K,), bank order (read-only)."""
        return self._loglik_view

    @property
    def increment(self) -> np.ndarray:
        """Per-metastate ``log P(o_t | scored past)`` at the last step, shape (K,) (read-only)."""
        return self._increment_view

    @property
    def frames_scored(self) -> np.ndarray:
        """Length of each metastate's scored sequence, shape (K,)."""
        frames = self._t - self._started_at
        return np.minimum(frames, self.window_frames) if self.window_frames else frames

    def index(self, maneuver: str) -> int:
        return self._position[maneuver]

    def reset(self, maneuvers: Iterable[str] | None = None) -> None:
        """Throw away the history of *maneuvers* (default all): their next frame is a first frame."""
        ks = list(range(self._k)) if maneuvers is None else [self._position[m] for m in maneuvers]
        self._fresh[ks] = True
        self._any_fresh = True
        self._loglik[ks] = 0.0
        self._increment[ks] = 0.0
        self._started_at[ks] = self._t

    # -- the step -----------------------------------------------------------------------------
    def step(self, features: np.ndarray) -> np.ndarray:
        """Advance every metastate by one raw feature vector (F,); return ``loglik`` (K,)."""
        centred, squared = self._u_lin, self._u_sq
        np.subtract(features, self._mean, out=centred)  # x - mean (1/std is folded into _w)
        np.multiply(centred, centred, out=squared)
        comp = self._comp
        np.matmul(self._u, self._w, out=comp)
        comp += self._const  # log w_m N(z; mu_m, v_m) for every component, (M*K*N,)
        np.logaddexp.reduce(self._comp_by_mix, axis=0, out=self._logb)  # log b_j(o_t), (K*N,)
        return self._advance()

    def emission_block(self, features: np.ndarray) -> np.ndarray:
        """``log b_j(o_t)`` of every state of every metastate for a block of frames, (B, K*N).

        The whole block in one matrix product (the emissions do not depend on the past).
        """
        x = np.asarray(features, dtype=np.float64).reshape(-1, self._f)
        centred = x - self._mean
        u = np.concatenate([centred * centred, centred], axis=1)  # [(x-mean)^2, x-mean], (B, 2F)
        comp = u @ self._w
        comp += self._const
        comp = comp.reshape(len(x), self._m, -1)  # (B, M, K*N): the M mixtures of each state
        # log sum_m exp(comp_m) = top + log sum_m exp(comp_m - top): one exp per component
        top = comp.max(axis=1)
        np.subtract(comp, top[:, None, :], out=comp)
        np.exp(comp, out=comp)
        return top + np.log(comp.sum(axis=1))

    def step_block(self, features: np.ndarray, *, compiled: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`step` for each row of *features* (B, F): ``(loglik (B, K), increment (B, K))``.

        The emissions of the whole block are one matrix product; the recursion then runs frame by
        frame in the compiled kernel (:func:`estimator._kernels.forward_block`), or in numpy
        (``compiled=False``, the reference) when the kernel is not built.
        """
        logb_block = self.emission_block(features)
        loglik = np.empty((len(logb_block), self._k))
        increment = np.empty_like(loglik)
        if compiled and accel.kernels is not None and len(logb_block):
            self._t = accel.kernels.forward_block(
                logb_block, self._p, self._cum, self._trans3, self._startprob, self._sizes,
                self._fresh.view(np.uint8), self._t, bool(self.window_frames), self._mant, loglik, increment,
            )
            self._any_fresh = False
            self._loglik[:] = loglik[-1]
            self._increment[:] = increment[-1]
            return loglik, increment
        logb = self._logb
        for t, row in enumerate(logb_block):
            logb[:] = row
            loglik[t] = self._advance()
            increment[t] = self._increment
        return loglik, increment

    def _advance(self) -> np.ndarray:
        """The transition half of a step, on this frame's emissions in ``self._logb``."""
        n = self._n
        logb = self._logb
        pred = self._pred
        np.matmul(self._p, self._trans, out=pred)  # sum_i p(i) A_ij per slot, = exp(logsumexp)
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
        step_log_norm = self._normalise_fast(pred, logb)
        if step_log_norm is None:
            step_log_norm = self._normalise_in_log_space(pred, logb)
        self._cum += step_log_norm

        self._t += 1
        if n_slots > 1 or step_log_norm is not self._log_norm:  # else already in place (aliases)
            oldest = self._t % n_slots
            self._loglik[:] = self._cum[oldest]
            self._increment[:] = step_log_norm[oldest]
        return self._loglik

    def _normalise_fast(self, pred: np.ndarray, logb: np.ndarray) -> np.ndarray | None:
        """p_t = pred * b / c_t with b scaled by each metastate's largest emission; None on underflow.

        ``exp(log b - max_j log b)`` is in (0, 1], so nothing overflows; the product only underflows
        when every state that can be occupied explains the frame ~700 nats worse than the best
        state of that metastate (which cannot be occupied) — then the exact log-space path runs.
        *pred* and *logb* are the bank's own buffers, read here through views fixed at __init__
        (building them per step costs ~1 µs); the result is the reused ``_log_norm`` buffer.
        """
        shift, scaled_b, total, p3 = self._shift, self._scaled_b, self._total, self._p3
        np.maximum.reduce(self._logb2, axis=1, out=shift)  # (K,)
        np.subtract(self._logb2, self._shift_col, out=scaled_b)
        np.exp(scaled_b, out=scaled_b)
        np.multiply(self._pred3, scaled_b, out=p3)
        columns = self._state_columns
        if columns is None:
            np.add.reduce(p3, axis=2, out=total)  # (slots, K) = c_t * exp(-shift)
        else:
            np.add(columns[0], columns[1], out=total)
            for column in columns[2:]:
                np.add(total, column, out=total)
        if np.minimum.reduce(total, axis=None) < _UNDERFLOW_GUARD:
            return None
        np.divide(p3, self._total_col, out=p3)  # normalised per metastate
        log_norm = self._log_norm
        np.log(total, out=log_norm)
        log_norm += shift  # log c_t = log P(o_t | slot's past)
        return log_norm

    def _normalise_in_log_space(self, pred: np.ndarray, logb: np.ndarray) -> np.ndarray:
        """The same step fully in log space: alpha = log(pred) + log b, normalised by logsumexp."""
        alpha = self._alpha
        alpha.fill(-np.inf)
        np.log(pred, out=alpha, where=pred > 0)  # never-entered states stay -inf without a warning
        alpha += logb  # alpha_t = log(p_{t-1} A) + log b(o_t), per slot
        alpha3 = alpha.reshape(pred.shape[0], self._k, self._n)
        amax = alpha3.max(axis=2)
        alpha3 -= amax[:, :, None]
        p3 = self._p.reshape(alpha3.shape)
        np.exp(alpha3, out=p3)
        total = p3.sum(axis=2)
        p3 /= total[:, :, None]  # p_t = exp(alpha_t - log c_t), normalised per metastate
        log_norm = np.log(total)
        log_norm += amax  # log c_t
        return log_norm


def _read_only(array: np.ndarray) -> np.ndarray:
    """A view of *array* that callers cannot write through (it follows the array's updates)."""
    view = array.view()
    view.flags.writeable = False
    return view
