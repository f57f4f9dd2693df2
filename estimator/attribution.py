"""Why one metastate beat another: each feature's part of a scored log-likelihood.

The decomposition (docs/ESTIMATOR.md, "Attribution"). One metastate lambda (N hidden states, M
diagonal-Gaussian mixture components per state, F features, in normalised units) is scored on
``o_a .. o_t`` by the forward recursion as ``log P(o_a..o_t | lambda) = sum_s log c_s`` with
``c_s = P(o_s | o_a..o_{s-1}, lambda)``. At each frame ``s`` of the scored sequence::

    pi_s(j, m)  = P(state j | o_a..o_{s-1}) * w_jm              prior over (state, component)
    rho_s(j, m) = pi_s(j, m) * N(o_s; mu_jm, v_jm) / c_s          responsibility given o_a..o_s

and Gibbs' identity ``log c_s = sum_jm rho_s (log pi_s + log N(o_s; mu_jm, v_jm) - log rho_s)``
holds exactly. A diagonal Gaussian is a product over features,
``log N(o_s; mu_jm, v_jm) = sum_f log N(o_sf; mu_jmf, v_jmf)``, so::

    log c_s = sum_f e_s(f) + r_s
    e_s(f)  = sum_jm rho_s(j, m) * log N(o_sf; mu_jmf, v_jmf)    feature f's part
    r_s     = sum_jm rho_s(j, m) * (log pi_s(j, m) - log rho_s(j, m)) = -KL(rho_s || pi_s) <= 0

``r_s`` ("hidden_state") is what the frame costs the metastate's phase structure: how far the
responsibilities moved from what its transitions and mixture weights expected, never positive.
Summed over the scored sequence, ``sum_f E(f) + R`` is exactly the scored log-likelihood, and the
margin of one metastate over another splits into ``E_A(f) - E_B(f)`` per feature plus
``R_A - R_B``. The responsibilities are the filtered ones (each frame given the frames before it
in the scored sequence): the decomposition follows the evidence the causal estimator itself used.

:class:`AttributionBank` runs this beside the DSS with the same scored sequences as the
:class:`~estimator.forward.ForwardBank` (the last W scored frames, or since the last reset): a ring
of W slots, slot ``t mod W`` restarting at frame t, so the oldest slot holds exactly the window.
Its own log-likelihood (the sum of the parts) equals the forward bank's to rounding; tests pin it.
Pure numpy, no I/O.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from estimator import accel
from estimator.errors import EstimatorError
from estimator.models import MetastateModels

#: The name of the hidden-state term (transitions and mixture weights) beside the features.
HIDDEN_STATE = "hidden_state"
_LOG_2PI = float(np.log(2.0 * np.pi))
#: Below this a scaled predicted probability may have lost its precision (float64 subnormals start
#: at 2.2e-308): such entries are recomputed in log space.
_TINY = 1e-250


@dataclass(frozen=True, slots=True, eq=False)
class AttributionFrames:
    """Each metastate's scored log-likelihood split into parts, for consecutive frames.

    ``parts[t, k]`` holds metastate k's feature parts (F columns, ``part_names`` order) and its
    hidden-state term (the last column); they sum to ``loglik[t, k]`` (normalised feature units,
    as :class:`~estimator.forward.ForwardBank`). Columns of the metastates in ``maneuvers`` order.
    """

    maneuvers: tuple[str, ...]
    part_names: tuple[str, ...]  #: the F feature names, then HIDDEN_STATE
    parts: np.ndarray  #: (n, K, F + 1)
    loglik: np.ndarray  #: (n, K)

    def __len__(self) -> int:
        return int(self.parts.shape[0])

    def margin_parts(self, winner: np.ndarray, loser: np.ndarray) -> np.ndarray:
        """Per frame, the parts of ``loglik[winner] - loglik[loser]`` (n, F + 1).

        *winner*, *loser*: (n,) column indices; a negative index (no such metastate) gives NaN.
        """
        rows = np.arange(len(self))
        ok = (winner >= 0) & (loser >= 0)
        out = np.full((len(self), len(self.part_names)), np.nan)
        out[ok] = self.parts[rows[ok], winner[ok]] - self.parts[rows[ok], loser[ok]]
        return out


class AttributionBank:
    """The forward recursion of every metastate with each frame's log-likelihood split per feature.

    Parameters
    ----------
    models : MetastateModels
    window_frames : int or None
        The scored sequence: the last W scored frames (as the DSS's forward bank), or since the
        last restart of each metastate when None.
    """

    def __init__(self, models: MetastateModels, window_frames: int | None = None) -> None:
        if window_frames is not None and window_frames < 1:
            raise EstimatorError(f"window_frames must be >= 1 or None, got {window_frames}")
        self.maneuvers: tuple[str, ...] = models.maneuvers
        self.part_names: tuple[str, ...] = (*models.feature_names, HIDDEN_STATE)
        if HIDDEN_STATE in models.feature_names:
            raise EstimatorError(f"a feature is named {HIDDEN_STATE!r}, the attribution's own term")
        self.window_frames = window_frames
        params = [models.params[m] for m in self.maneuvers]
        k, f = len(params), models.n_features
        n = max(p.n_states for p in params)
        m = max(p.n_mix for p in params)
        self._k, self._n, self._m, self._f = k, n, m, f
        # Padded parameters: states and components a metastate lacks have prior 0 (log -inf) and a
        # harmless unit Gaussian (their responsibility is exactly 0, so they contribute nothing).
        self._mu = np.zeros((k, n, m, f))
        self._var = np.ones((k, n, m, f))
        self._log_w = np.full((k, n, m), -np.inf)
        self._start = np.zeros((k, n))
        self._trans = np.zeros((k, n, n))
        for i, p in enumerate(params):
            ni, mi = p.n_states, p.n_mix
            self._mu[i, :ni, :mi] = p.means
            self._var[i, :ni, :mi] = p.covars
            with np.errstate(divide="ignore"):
                self._log_w[i, :ni, :mi] = np.log(p.weights)
            self._start[i, :ni] = p.startprob
            self._trans[i, :ni, :ni] = p.transmat
            for j in range(ni, n):
                self._trans[i, j, j] = 1.0  # never entered; keeps the padded rows stochastic
        with np.errstate(divide="ignore"):
            self._log_start = np.log(self._start)
            self._log_trans = np.log(self._trans)
        self._norm_const = -0.5 * (_LOG_2PI + np.log(self._var))  # (K, N, M, F)
        self._half_prec = 0.5 / self._var
        self._mean = models.feature_mean.astype(np.float64)
        self._std = models.feature_std.astype(np.float64)
        slots = window_frames or 1
        self._log_post = np.zeros((k, slots, n))  # log filtered state posterior per metastate, slot
        self._fresh = np.ones(k, dtype=bool)  # the next scored frame starts each sequence afresh
        self._cum = np.zeros((k, slots, f + 1))  # parts accumulated since each slot's start
        self._trans_mask = (self._trans > 0).astype(np.float64)
        self._t = 0
        self._last_parts = np.zeros((k, f + 1))

    # -- the per-feature densities ------------------------------------------------------------
    def feature_log_densities(self, features: np.ndarray) -> np.ndarray:
        """``log N(z_f; mu_jmf, v_jmf)`` of raw feature rows (B, F): (B, K, N, M, F)."""
        z = (np.asarray(features, dtype=np.float64).reshape(-1, self._f) - self._mean) / self._std
        diff = z[:, None, None, None, :] - self._mu[None]
        return self._norm_const[None] - diff * diff * self._half_prec[None]

    def _emissions(self, features: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Per frame and state, what does not depend on the past (the whole block at once).

        Returns ``log b_j(o)`` (B, K, N); ``E_j(f) = sum_m r_j(m) log N_f`` (B, K, N, F), with
        ``r_j(m) = w_jm N_jm(o) / b_j(o)`` the component responsibilities inside state j; and
        ``h_j = sum_m r_j(m) (log w_jm - log r_j(m)) = -KL(r_j || w_j)`` (B, K, N).
        """
        dens = self.feature_log_densities(features)
        with np.errstate(divide="ignore", invalid="ignore"):
            log_wn = self._log_w[None] + dens.sum(axis=-1)  # log w_jm N_jm(o), (B, K, N, M)
            log_b = _logsumexp(log_wn, axis=3)
            log_r = log_wn - log_b[..., None]
            r = np.where(np.isfinite(log_r), np.exp(log_r), 0.0)  # padded states and components: 0
            h = np.where(r > 0, r * (self._log_w[None] - log_r), 0.0).sum(axis=3)
        expected = np.einsum("tknm,tknmf->tknf", r, dens)
        return log_b, expected, h

    def _emissions_compiled(self, features: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """:meth:`_emissions` in the compiled kernel (the same values, to rounding)."""
        assert accel.kernels is not None
        z = (np.asarray(features, dtype=np.float64).reshape(-1, self._f) - self._mean) / self._std
        rows, (k, n, _) = len(z), self._log_w.shape
        log_b, h = np.empty((rows, k, n)), np.empty((rows, k, n))
        expected = np.empty((rows, k, n, self._f))
        accel.kernels.attribution_emissions(
            np.ascontiguousarray(z), self._mu, self._half_prec, self._norm_const, self._log_w,
            log_b, expected, h,
        )
        return log_b, expected, h

    # -- the recursion ------------------------------------------------------------------------
    def run(self, features: np.ndarray, restart: np.ndarray,
            scored: np.ndarray | None = None, *, compiled: bool = True) -> AttributionFrames:
        """Score rows of raw *features* (B, F).

        ``restart[t, k]``: metastate k's scored sequence starts afresh at row t (a reset, a graft,
        the drive's first frame). ``scored[t]`` False: row t is not scored (the DSS held it); its
        output repeats the previous row's. The recursion runs in the compiled kernel
        (:func:`estimator._kernels.attribution_block`) when it is built, else here in numpy (the
        reference, ``compiled=False``).
        """
        x = np.asarray(features, dtype=np.float64).reshape(-1, self._f)
        b = len(x)
        restart = np.asarray(restart, dtype=bool).reshape(b, self._k)
        scored = np.ones(b, dtype=bool) if scored is None else np.asarray(scored, dtype=bool)
        parts = np.empty((b, self._k, self._f + 1))
        rows = np.flatnonzero(scored)
        kernels = accel.kernels if compiled else None
        if len(rows):
            log_b, expected, h = self._emissions_compiled(x[rows]) if kernels else self._emissions(x[rows])
        slots = self._log_post.shape[1]
        if kernels is not None:
            if len(rows):
                restarts = restart[rows].copy()
                restarts[0] |= self._fresh
                self._fresh[:] = False
                scored_parts = np.empty((len(rows), self._k, self._f + 1))
                self._t = kernels.attribution_block(
                    np.ascontiguousarray(log_b), np.ascontiguousarray(expected), np.ascontiguousarray(h),
                    restarts.view(np.uint8), self._log_post, self._cum, self._trans, self._log_trans,
                    self._log_start, self._t, bool(self.window_frames), _TINY, scored_parts,
                    np.empty_like(self._log_post), np.empty(self._log_post.shape[:2], np.uint8),
                )
                # unscored rows repeat the row before them (the held one from the previous block first)
                index = np.cumsum(scored) - 1
                parts[scored] = scored_parts
                parts[~scored & (index >= 0)] = scored_parts[index[~scored & (index >= 0)]]
                parts[index < 0] = self._last_parts
                self._last_parts = scored_parts[-1].copy()
            else:
                parts[:] = self._last_parts
            return AttributionFrames(self.maneuvers, self.part_names, parts, parts.sum(axis=2))
        held = self._last_parts
        r = 0
        for t in range(b):
            if not scored[t]:
                parts[t] = held
                continue
            held = self._advance(log_b[r], expected[r], h[r], restart[t] | self._fresh, slots)
            self._fresh[:] = False
            r += 1
            parts[t] = held
        self._last_parts = held
        return AttributionFrames(self.maneuvers, self.part_names, parts, parts.sum(axis=2))

    def _advance(self, log_b: np.ndarray, expected: np.ndarray, h: np.ndarray, restart: np.ndarray,
                 slots: int) -> np.ndarray:
        """One scored frame (``_emissions`` of it); returns the oldest slot's parts (K, F + 1).

        With the state responsibilities ``g(j) = P(state j | o_a..o_t)`` and the component ones
        ``r_j(m)`` the frame's responsibilities are ``rho(j, m) = g(j) r_j(m)``, so
        ``e(f) = sum_j g(j) E_j(f)`` and ``-KL(rho || pi) = -KL(g || pred) + sum_j g(j) h_j``.
        Arrays are metastate-major, (K, S, N).
        """
        log_post = self._log_post
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            # log pred(j) = log P(state j | scored past) = logsumexp_i (log P(i | past) + log A_ij)
            top = log_post.max(axis=2, keepdims=True)
            top[~np.isfinite(top)] = 0.0
            pred = np.matmul(np.exp(log_post - top), self._trans)  # (K, S, N)
            log_pred = np.log(pred) + top
            lost = (pred < _TINY) & self._reachable(log_post)  # 0 or subnormal: precision lost
            if lost.any():
                # states reachable only from states whose probability underflowed: exact log space
                k, s, j = np.nonzero(lost)
                log_pred[k, s, j] = _logsumexp(log_post[k, s, :] + self._log_trans[k, :, j], axis=1)
            if self.window_frames:
                restart_slot = self._t % slots
                log_pred[:, restart_slot] = self._log_start
                self._cum[:, restart_slot] = 0.0
            if restart.any():
                log_pred[restart] = self._log_start[restart][:, None, :]
                self._cum[restart] = 0.0
            log_joint = log_pred + log_b[:, None, :]  # log pred(j) b_j(o_t), (K, S, N)
            peak = log_joint.max(axis=2, keepdims=True)
            peak[~np.isfinite(peak)] = 0.0
            joint = np.exp(log_joint - peak)
            total = joint.sum(axis=2, keepdims=True)
            log_c = np.log(total) + peak  # log c = log P(o_t | scored past), (K, S, 1)
            log_g = log_joint - log_c
            g = joint / total
            # hidden-state term: -KL(g || pred) + sum_j g(j) h_j
            kl_terms = np.where(g > 0, g * (log_pred - log_g + h[:, None, :]), 0.0)
            self._log_post = log_g
        # e(f) = sum_j g(j) E_j(f) = sum_jm rho(j, m) log N(o_f; mu_jmf, v_jmf)
        self._cum[:, :, : self._f] += np.matmul(g, expected)
        self._cum[:, :, self._f] += kl_terms.sum(axis=2)
        self._t += 1
        return self._cum[:, self._t % slots].copy()

    def _reachable(self, log_post: np.ndarray) -> np.ndarray:
        """Which states (K, S, N) some occupied state leads to (where pred must not be 0)."""
        occupied = np.isfinite(log_post).astype(np.float64)
        return np.matmul(occupied, self._trans_mask) > 0


def _logsumexp(a: np.ndarray, axis: int | tuple[int, ...], keepdims: bool = False) -> np.ndarray:
    """log sum exp over *axis*, -inf where every term is -inf (no NaN, no warning)."""
    peak = np.max(a, axis=axis, keepdims=True)
    peak = np.where(np.isfinite(peak), peak, 0.0)
    with np.errstate(divide="ignore"):
        out = np.log(np.sum(np.exp(a - peak), axis=axis, keepdims=True)) + peak
    return out if keepdims else np.squeeze(out, axis=axis)


def runner_up(loglik: np.ndarray, winner: np.ndarray) -> np.ndarray:
    """Per frame, the column of the largest *loglik* other than *winner*'s; -1 where there is none.

    *loglik* (n, K) holds NaN for metastates that are not DSS members at that frame.
    """
    others = np.where(np.isnan(loglik), -np.inf, loglik).copy()
    rows = np.arange(len(loglik))
    ok = winner >= 0
    others[rows[ok], winner[ok]] = -np.inf
    best = np.argmax(others, axis=1) if loglik.shape[1] else np.zeros(len(loglik), np.intp)
    valid = np.isfinite(others[rows, best]) if loglik.shape[1] else np.zeros(len(loglik), bool)
    return np.where(valid, best, -1)


@dataclass(frozen=True, slots=True)
class MarginSummary:
    """The mean margin of *winner* over *loser* on a stretch of frames, and its parts.

    ``margin`` and ``parts`` are means over the ``frames`` compared (the scored log-likelihood of
    each frame's window, nats); ``parts`` sum to ``margin``. ``posterior_*`` are the mean DSS
    posteriors of the two (carry mode: what the estimate actually followed).
    """

    winner: str
    loser: str
    frames: int
    margin: float
    parts: tuple[tuple[str, float], ...]  #: (name, nats), largest magnitude first
    posterior_winner: float = float("nan")
    posterior_loser: float = float("nan")
    #: the estimate was the arbiter's choice (estimator/arbiter.py), not the posterior's argmax
    arbitrated: bool = False

    def describe(self, top: int = 4) -> str:
        """One line: ``LeftLaneChange beat Straight by 14.2 nats: blinker_left_time +11.0, ...``."""
        verb = "beat" if self.margin >= 0 else "trailed"
        shown = list(self.parts[:top])
        rest = sum(v for _, v in self.parts[top:])
        items = [f"{name} {value:+.1f}" for name, value in shown]
        if len(self.parts) > top:
            items.append(f"{len(self.parts) - top} others {rest:+.1f}")
        text = f"{self.winner} {verb} {self.loser} by {abs(self.margin):.1f} nats: {', '.join(items)}"
        if np.isfinite(self.posterior_winner) and np.isfinite(self.posterior_loser):
            text += f" (posterior {self.posterior_winner:.2f} vs {self.posterior_loser:.2f}"
            if self.posterior_winner < self.posterior_loser and self.arbitrated:
                text += ": the arbiter chose it from the posterior, the evidence and the features"
            elif self.posterior_winner < self.posterior_loser:
                text += ": the estimate is held until another member leads by the switch margin"
            elif self.margin < 0:
                text += ": the DSS posterior favours it against this window's evidence"
            text += ")"
        return text


def summarise(winner: str, loser: str, parts: np.ndarray, names: Sequence[str],
              posterior_winner: float = float("nan"), posterior_loser: float = float("nan"), *,
              arbitrated: bool = False) -> MarginSummary:
    """The mean over the rows of *parts* (frames, P) as a :class:`MarginSummary` (NaN rows skipped)."""
    rows = np.asarray(parts, dtype=np.float64).reshape(-1, len(names))
    rows = rows[np.all(np.isfinite(rows), axis=1)]
    if not len(rows):
        raise EstimatorError(f"no frame compares {winner} with {loser}")
    mean = rows.mean(axis=0)
    order = np.argsort(-np.abs(mean), kind="stable")
    return MarginSummary(winner, loser, len(rows), float(mean.sum()),
                         tuple((names[i], float(mean[i])) for i in order.tolist()),
                         posterior_winner, posterior_loser, arbitrated)
