# cython: language_level=3, boundscheck=False, wraparound=False, cdivision=True, initializedcheck=False
"""Compiled loops of the estimator's sequential parts, over a block of frames.

Each function is the exact counterpart of a numpy reference kept in the Python module that calls
it (the reference is the oracle in the tests; results agree to rounding, within 1e-9):

* :func:`forward_block` -- ``ForwardBank._advance`` frame after frame (estimator/forward.py): the
  windowed or since-reset forward recursion of every metastate on precomputed emissions;
* :func:`carry_block` -- the ``carry`` mode's top-level posterior and hysteresis of
  ``Dss._score_run`` (estimator/dss.py).

Compiled because these recursions are causal (frame t needs frame t-1) and their per-frame work is
a few hundred flops: numpy's per-call overhead, not arithmetic, dominates them (measured in
benchmarks/bench_estimator.py).
"""

from libc.math cimport exp, log, INFINITY

cdef double UNDERFLOW_GUARD = 1e-200


cdef inline void matvec4(const double* p, const double* a, double* out) noexcept nogil:
    """out[j] = sum_i p[i] a[i, j] for a row-major 4x4 *a* (the same order of additions)."""
    cdef int i, j
    cdef double value
    for j in range(4):
        value = 0.0
        for i in range(4):
            value = value + p[i] * a[i * 4 + j]
        out[j] = value


def forward_block(
    const double[:, ::1] logb,        # (B, K*N) log emission of every state of every metastate
    double[:, ::1] p,                 # (S, K*N) normalised forward variable per slot (updated)
    double[:, ::1] cum,               # (S, K) log-likelihood accumulated since each slot's start
    const double[:, :, ::1] trans,    # (K, N, N) each metastate's transition matrix
    const double[::1] startprob,      # (K*N,)
    unsigned char[::1] fresh,         # (K,) metastates whose next frame is a first frame (cleared)
    long t,                           # frames stepped so far
    bint windowed,                    # S slots of a sliding window (else one slot since reset)
    double[:, ::1] mant,              # (S, K) scratch
    double[:, ::1] loglik,            # (B, K) out: the scored sequence's log-likelihood
    double[:, ::1] increment,         # (B, K) out: log P(o_t | scored past)
):
    """Advance the recursion over the block; returns the new frame count.

    Each slot's log-likelihood is kept as ``cum + log(mant)``: the per-frame normalisers (in
    (0, 1] after the emissions are scaled by their maximum) are multiplied into ``mant`` and the
    scale shifts added to ``cum``, so a frame costs one logarithm per metastate for its outputs
    instead of one per slot; ``mant`` is folded into ``cum`` before it could underflow and at the
    end of the block.
    """
    cdef Py_ssize_t n_frames = logb.shape[0]
    cdef Py_ssize_t n_slots = p.shape[0]
    cdef Py_ssize_t k_count = trans.shape[0]
    cdef Py_ssize_t n = trans.shape[1]
    cdef Py_ssize_t f, s, k, i, j, base, restart, oldest, newest
    cdef double shift, total, value, amax, newest_norm
    cdef double pred[64]
    cdef double scaled[64]
    if n > 64:
        raise ValueError(f"at most 64 hidden states per metastate, got {n}")
    for s in range(n_slots):
        for k in range(k_count):
            mant[s, k] = 1.0
    for f in range(n_frames):
        restart = t % n_slots if windowed else -1
        newest = (t + 1) % n_slots
        for k in range(k_count):
            base = k * n
            shift = -INFINITY
            for j in range(n):
                if logb[f, base + j] > shift:
                    shift = logb[f, base + j]
            for j in range(n):
                scaled[j] = exp(logb[f, base + j] - shift)
            newest_norm = 0.0
            for s in range(n_slots):
                if s == restart or fresh[k]:
                    for j in range(n):
                        pred[j] = startprob[base + j]
                    cum[s, k] = 0.0
                    mant[s, k] = 1.0
                elif n == 4:  # the usual size, unrolled by the compiler
                    matvec4(&p[s, base], &trans[k, 0, 0], pred)
                else:
                    for j in range(n):
                        value = 0.0
                        for i in range(n):
                            value = value + p[s, base + i] * trans[k, i, j]
                        pred[j] = value
                total = 0.0
                for j in range(n):
                    total = total + pred[j] * scaled[j]
                if total >= UNDERFLOW_GUARD:
                    value = 1.0 / total
                    for j in range(n):
                        p[s, base + j] = pred[j] * scaled[j] * value
                    cum[s, k] = cum[s, k] + shift
                    mant[s, k] = mant[s, k] * total
                    if mant[s, k] < 1e-100:
                        cum[s, k] = cum[s, k] + log(mant[s, k])
                        mant[s, k] = 1.0
                    if s == newest:
                        newest_norm = log(total) + shift
                else:  # the same step in log space: alpha = log(pred) + log b, normalised
                    amax = -INFINITY
                    for j in range(n):
                        pred[j] = log(pred[j]) + logb[f, base + j] if pred[j] > 0.0 else -INFINITY
                        if pred[j] > amax:
                            amax = pred[j]
                    total = 0.0
                    for j in range(n):
                        p[s, base + j] = exp(pred[j] - amax)
                        total = total + p[s, base + j]
                    for j in range(n):
                        p[s, base + j] = p[s, base + j] / total
                    cum[s, k] = cum[s, k] + log(total) + amax
                    if s == newest:
                        newest_norm = log(total) + amax
            increment[f, k] = newest_norm
            fresh[k] = 0
        t += 1
        oldest = t % n_slots
        for k in range(k_count):
            loglik[f, k] = cum[oldest, k] + log(mant[oldest, k])
    for s in range(n_slots):
        for k in range(k_count):
            cum[s, k] = cum[s, k] + log(mant[s, k])
            mant[s, k] = 1.0
    return t


def carry_block(
    const double[:, ::1] evidence,    # (n, M) each member's windowed one-frame evidence
    double[::1] log_post,             # (M,) log P(member | past) (updated)
    const double[:, ::1] trans,       # (M, M) the FSM's per-frame transition matrix over the members
    double evidence_scale,
    double tiny,
    const double[::1] margins,        # (M,) the lead a member needs to become the estimate
    long current,                     # the estimate's member index, -1 if it is not a member
    double[:, ::1] posterior,         # (n, M) out
    long[::1] estimate,               # (n,) out: the estimate's member index per frame
):
    """The carry mode's top-level HMM over the members, frame after frame; returns the estimate."""
    cdef Py_ssize_t n_frames = evidence.shape[0]
    cdef Py_ssize_t m = evidence.shape[1]
    cdef Py_ssize_t f, a, b, best
    cdef double peak, total, value
    cdef double prob[64]
    cdef double score[64]
    if m > 64:
        raise ValueError(f"at most 64 members, got {m}")
    for f in range(n_frames):
        for a in range(m):
            prob[a] = exp(log_post[a])
        for b in range(m):
            value = 0.0
            for a in range(m):
                value = value + prob[a] * trans[a, b]
            if value < tiny:
                value = tiny
            score[b] = log(value) + evidence_scale * evidence[f, b]
        best = 0
        peak = score[0]
        for b in range(1, m):
            if score[b] > peak:
                peak = score[b]
                best = b
        total = 0.0
        for b in range(m):
            posterior[f, b] = exp(score[b] - peak)
            total = total + posterior[f, b]
        value = peak + log(total)
        for b in range(m):
            log_post[b] = score[b] - value
            posterior[f, b] = posterior[f, b] / total
        if current < 0:
            current = best
        elif peak - score[current] > margins[best]:
            current = best
        estimate[f] = current
    return current
