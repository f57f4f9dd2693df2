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
#: Below this a probability is also kept as its logarithm (attribution_block).
cdef double EXACT_BELOW = 1e-200


cdef inline void matvec_small(const double* p, const double* a, double* out, const int n,
                              const Py_ssize_t lda) noexcept nogil:
    """out[j] = sum_i p[i] a[i, j] over the leading n x n block of a row-major *a* whose rows are
    *lda* apart (the same order of additions). Called with a literal n (4, 5: the usual sizes), it
    is inlined and unrolled by the compiler. A metastate with fewer states than the largest is
    stored padded to *lda* states that are never entered (zero start and transition probability):
    only its own n states are computed, the padded ones stay 0."""
    cdef int i, j
    cdef double value
    for j in range(n):
        value = 0.0
        for i in range(n):
            value = value + p[i] * a[i * lda + j]
        out[j] = value


def forward_block(
    const double[:, ::1] logb,        # (B, K*N) log emission of every state of every metastate
    double[:, ::1] p,                 # (S, K*N) normalised forward variable per slot (updated)
    double[:, ::1] cum,               # (S, K) log-likelihood accumulated since each slot's start
    const double[:, :, ::1] trans,    # (K, N, N) each metastate's transition matrix
    const double[::1] startprob,      # (K*N,)
    const int[::1] sizes,             # (K,) each metastate's own number of states (<= N)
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
    end of the block. Each metastate runs over its own ``sizes[k]`` states only: the padded ones
    (never entered) keep probability 0 and are not computed.
    """
    cdef Py_ssize_t n_frames = logb.shape[0]
    cdef Py_ssize_t n_slots = p.shape[0]
    cdef Py_ssize_t k_count = trans.shape[0]
    cdef Py_ssize_t n = trans.shape[1]
    cdef Py_ssize_t nk
    cdef Py_ssize_t f, s, k, i, j, base, restart, oldest, newest
    cdef double shift, total, value, amax, newest_norm
    cdef double pred[64]
    cdef double scaled[64]
    cdef double joint[64]
    if n > 64:
        raise ValueError(f"at most 64 hidden states per metastate, got {n}")
    if sizes.shape[0] != k_count:
        raise ValueError(f"{sizes.shape[0]} state counts for {k_count} metastates")
    for k in range(k_count):
        if not 1 <= sizes[k] <= n:
            raise ValueError(f"metastate {k}: {sizes[k]} states, the blocks hold {n}")
    for s in range(n_slots):
        for k in range(k_count):
            mant[s, k] = 1.0
    for f in range(n_frames):
        restart = t % n_slots if windowed else -1
        newest = (t + 1) % n_slots
        for k in range(k_count):
            base = k * n
            nk = sizes[k]
            shift = -INFINITY
            for j in range(nk):
                if logb[f, base + j] > shift:
                    shift = logb[f, base + j]
            for j in range(nk):
                scaled[j] = exp(logb[f, base + j] - shift)
            newest_norm = 0.0
            for s in range(n_slots):
                if s == restart or fresh[k]:
                    for j in range(nk):
                        pred[j] = startprob[base + j]
                    cum[s, k] = 0.0
                    mant[s, k] = 1.0
                elif nk == 4:  # the usual sizes, unrolled by the compiler
                    matvec_small(&p[s, base], &trans[k, 0, 0], pred, 4, n)
                elif nk == 5:
                    matvec_small(&p[s, base], &trans[k, 0, 0], pred, 5, n)
                else:
                    for j in range(nk):
                        value = 0.0
                        for i in range(nk):
                            value = value + p[s, base + i] * trans[k, i, j]
                        pred[j] = value
                total = 0.0
                for j in range(nk):
                    joint[j] = pred[j] * scaled[j]  # once: the same products feed the total and p
                    total = total + joint[j]
                if total >= UNDERFLOW_GUARD:
                    value = 1.0 / total
                    for j in range(nk):
                        p[s, base + j] = joint[j] * value
                    cum[s, k] = cum[s, k] + shift
                    mant[s, k] = mant[s, k] * total
                    if mant[s, k] < 1e-100:
                        cum[s, k] = cum[s, k] + log(mant[s, k])
                        mant[s, k] = 1.0
                    if s == newest:
                        newest_norm = log(total) + shift
                else:  # the same step in log space: alpha = log(pred) + log b, normalised
                    amax = -INFINITY
                    for j in range(nk):
                        pred[j] = log(pred[j]) + logb[f, base + j] if pred[j] > 0.0 else -INFINITY
                        if pred[j] > amax:
                            amax = pred[j]
                    total = 0.0
                    for j in range(nk):
                        p[s, base + j] = exp(pred[j] - amax)
                        total = total + p[s, base + j]
                    for j in range(nk):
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


def arbiter_decide(
    const double[:, ::1] scores,      # (n, M) the arbiter's log-probability of each member
    long current,                     # the estimate's member index before the first frame, -1: none
    long straight,                    # Straight's member index (entered without a margin), -1: none
    double margin,                    # the lead any other member needs to become the estimate
    long[::1] estimate,               # (n,) out: the estimate's member index per frame
):
    """The arbiter's hysteresis decision frame after frame (estimator.arbiter.Arbiter.decide);
    returns the last estimate."""
    cdef Py_ssize_t n_frames = scores.shape[0]
    cdef Py_ssize_t m = scores.shape[1]
    cdef Py_ssize_t f, b, best
    cdef double peak, need
    for f in range(n_frames):
        best = 0
        peak = scores[f, 0]
        for b in range(1, m):
            if scores[f, b] > peak:
                peak = scores[f, b]
                best = b
        if current < 0:
            current = best
        elif best != current:
            need = 0.0 if best == straight else margin
            if peak - scores[f, current] > need:
                current = best
        estimate[f] = current
    return current


def attribution_block(
    const double[:, :, ::1] log_b,        # (R, K, N) each scored row's log b_j(o)
    const double[:, :, :, ::1] expected,  # (R, K, N, F) E_j(f) = sum_m r_j(m) log N_f
    const double[:, :, ::1] h,            # (R, K, N) -KL(r_j || w_j)
    const unsigned char[:, ::1] restart,  # (R, K) the scored sequence starts afresh at this row
    double[:, :, ::1] log_post,           # (K, S, N) log filtered state posterior (updated)
    double[:, :, ::1] cum,                # (K, S, F + 1) parts accumulated since each slot's start
    const double[:, :, ::1] trans,        # (K, N, N)
    const double[:, :, ::1] log_trans,    # (K, N, N)
    const double[:, ::1] log_start,       # (K, N)
    long t,                               # scored frames so far
    bint windowed,
    double tiny,
    double[:, :, ::1] parts,              # (R, K, F + 1) out: the oldest slot's parts per row
    double[:, :, ::1] g,                  # (K, S, N) scratch: the posterior, linear
    unsigned char[:, ::1] exact,          # (K, S) scratch: the posterior has entries only logs hold
):
    """``AttributionBank._advance`` (estimator/attribution.py) over R scored rows; returns t.

    The same quantities, with fewer logarithms: the filtered posterior is kept linear (``g``), so
    ``pred = g A`` and ``joint = pred * exp(log b - max log b)`` need no exp or log, and the
    hidden-state term is ``-KL = sum_j g(j) (log c - log b_j + h_j)``: one logarithm per slot and
    metastate. Where a probability is too small for a double (below ``EXACT_BELOW``) the posterior is
    also kept in log space, and that slot's next step runs exactly in log space, as the reference
    does everywhere.
    """
    cdef Py_ssize_t n_rows = log_b.shape[0], k_count = log_b.shape[1], n = log_b.shape[2]
    cdef Py_ssize_t n_feat = expected.shape[3], slots = log_post.shape[1]
    cdef Py_ssize_t r, k, s, i, j, f, restart_slot, oldest
    cdef double bshift, value, peak, total, log_c, kl, acc
    cdef double pred[64]
    cdef double log_pred[64]
    cdef double scaled[64]
    cdef double joint[64]
    cdef double frame_parts[512]
    cdef bint fresh, slow, reachable
    if n > 64:
        raise ValueError(f"at most 64 hidden states per metastate, got {n}")
    if n_feat > 512:
        raise ValueError(f"at most 512 features, got {n_feat}")
    # the posterior, linear, from the log posterior (exact where a double holds it)
    for k in range(k_count):
        for s in range(slots):
            exact[k, s] = 0
            for i in range(n):
                g[k, s, i] = exp(log_post[k, s, i])
                if log_post[k, s, i] > -INFINITY and g[k, s, i] < EXACT_BELOW:
                    exact[k, s] = 1
    for r in range(n_rows):
        restart_slot = t % slots if windowed else -1
        for k in range(k_count):
            bshift = -INFINITY
            for j in range(n):
                if log_b[r, k, j] > bshift:
                    bshift = log_b[r, k, j]
            if bshift == -INFINITY or bshift == INFINITY or bshift != bshift:
                bshift = 0.0
            for j in range(n):
                scaled[j] = exp(log_b[r, k, j] - bshift)
            for s in range(slots):
                fresh = s == restart_slot or restart[r, k]
                slow = False
                if fresh:
                    for j in range(n):
                        log_pred[j] = log_start[k, j]
                        pred[j] = exp(log_start[k, j])
                    for f in range(n_feat + 1):
                        cum[k, s, f] = 0.0
                elif exact[k, s]:
                    slow = True
                else:
                    if n == 4:  # the usual sizes, unrolled by the compiler
                        matvec_small(&g[k, s, 0], &trans[k, 0, 0], pred, 4, 4)
                    elif n == 5:
                        matvec_small(&g[k, s, 0], &trans[k, 0, 0], pred, 5, 5)
                    else:
                        for j in range(n):
                            value = 0.0
                            for i in range(n):
                                value = value + g[k, s, i] * trans[k, i, j]
                            pred[j] = value
                    for j in range(n):
                        value = pred[j]
                        if value < tiny:
                            reachable = False
                            for i in range(n):
                                if g[k, s, i] > 0.0 and trans[k, i, j] > 0.0:
                                    reachable = True
                            if reachable:  # a double cannot hold it: this slot runs in log space
                                slow = True
                    if slow:
                        for i in range(n):
                            log_post[k, s, i] = log(g[k, s, i]) if g[k, s, i] > 0.0 else -INFINITY
                if not slow:
                    total = 0.0
                    for j in range(n):
                        joint[j] = pred[j] * scaled[j]
                        total = total + joint[j]
                    if total < EXACT_BELOW:
                        slow = True
                        if not fresh:
                            for i in range(n):
                                log_post[k, s, i] = log(g[k, s, i]) if g[k, s, i] > 0.0 else -INFINITY
                if not slow:
                    log_c = log(total) + bshift  # log P(o_t | scored past)
                    kl = 0.0
                    exact[k, s] = 0
                    for j in range(n):
                        value = joint[j] / total
                        g[k, s, j] = value
                        if value > 0.0:
                            kl = kl + value * (log_c - log_b[r, k, j] + h[r, k, j])
                        # a posterior a double cannot hold (or that underflowed to 0 in the product)
                        if value < EXACT_BELOW and pred[j] > 0.0 and log_b[r, k, j] > -INFINITY:
                            exact[k, s] = 1
                    if exact[k, s]:  # keep the log posterior too: exact where the linear one fades
                        for j in range(n):
                            if pred[j] > 0.0 and log_b[r, k, j] > -INFINITY:
                                log_post[k, s, j] = log(pred[j]) + log_b[r, k, j] - log_c
                            else:
                                log_post[k, s, j] = -INFINITY
                else:
                    if not fresh:  # log pred(j) = logsumexp_i (log P(i | past) + log A_ij)
                        for j in range(n):
                            peak = -INFINITY
                            for i in range(n):
                                if log_post[k, s, i] + log_trans[k, i, j] > peak:
                                    peak = log_post[k, s, i] + log_trans[k, i, j]
                            if peak > -INFINITY:
                                acc = 0.0
                                for i in range(n):
                                    acc = acc + exp(log_post[k, s, i] + log_trans[k, i, j] - peak)
                                log_pred[j] = log(acc) + peak
                            else:
                                log_pred[j] = -INFINITY
                    peak = -INFINITY
                    for j in range(n):
                        joint[j] = log_pred[j] + log_b[r, k, j]
                        if joint[j] > peak:
                            peak = joint[j]
                    if peak == -INFINITY or peak == INFINITY or peak != peak:
                        peak = 0.0
                    total = 0.0
                    for j in range(n):
                        joint[j] = exp(joint[j] - peak)
                        total = total + joint[j]
                    log_c = log(total) + peak
                    kl = 0.0
                    exact[k, s] = 0
                    for j in range(n):
                        value = log_pred[j] + log_b[r, k, j] - log_c  # log g(j)
                        g[k, s, j] = joint[j] / total
                        if g[k, s, j] > 0.0:
                            kl = kl + g[k, s, j] * (log_pred[j] - value + h[r, k, j])
                        log_post[k, s, j] = value
                        if value > -INFINITY and g[k, s, j] < EXACT_BELOW:
                            exact[k, s] = 1
                # e(f) = sum_j g(j) E_j(f): states outer and features inner (contiguous, so the
                # compiler vectorises it), each e(f) still summed over j in order: the same bits
                for f in range(n_feat):
                    frame_parts[f] = 0.0
                for j in range(n):
                    value = g[k, s, j]
                    for f in range(n_feat):
                        frame_parts[f] = frame_parts[f] + value * expected[r, k, j, f]
                for f in range(n_feat):
                    cum[k, s, f] = cum[k, s, f] + frame_parts[f]
                cum[k, s, n_feat] = cum[k, s, n_feat] + kl
        t += 1
        oldest = t % slots
        for k in range(k_count):
            for f in range(n_feat + 1):
                parts[r, k, f] = cum[k, oldest, f]
    # back to the log posterior the reference keeps (exact entries already are)
    for k in range(k_count):
        for s in range(slots):
            if not exact[k, s]:
                for i in range(n):
                    log_post[k, s, i] = log(g[k, s, i]) if g[k, s, i] > 0.0 else -INFINITY
    return t


def attribution_emissions(
    const double[:, ::1] z,               # (R, F) normalised features
    const double[:, :, :, ::1] mu,        # (K, N, M, F)
    const double[:, :, :, ::1] half_prec, # (K, N, M, F) 1 / (2 v)
    const double[:, :, :, ::1] norm_const,  # (K, N, M, F) -log(2 pi v) / 2
    const double[:, :, ::1] log_w,        # (K, N, M) log mixture weights (-inf: padded)
    double[:, :, ::1] log_b,              # (R, K, N) out: log b_j(o)
    double[:, :, :, ::1] expected,        # (R, K, N, F) out: sum_m r_j(m) log N_f
    double[:, :, ::1] h,                  # (R, K, N) out: -KL(r_j || w_j)
):
    """``AttributionBank._emissions`` (estimator/attribution.py) for R rows."""
    cdef Py_ssize_t n_rows = z.shape[0], n_feat = z.shape[1]
    cdef Py_ssize_t k_count = mu.shape[0], n = mu.shape[1], m_count = mu.shape[2]
    cdef Py_ssize_t r, k, j, c, f
    cdef double diff, total, peak, value, lr
    cdef double comp[64]
    cdef double dens[64 * 64]
    cdef double resp[64]
    if m_count > 64 or n_feat > 64:
        raise ValueError("at most 64 mixture components and 64 features")
    for r in range(n_rows):
        for k in range(k_count):
            for j in range(n):
                peak = -INFINITY
                for c in range(m_count):
                    if log_w[k, j, c] == -INFINITY:
                        comp[c] = -INFINITY
                        for f in range(n_feat):
                            dens[c * n_feat + f] = 0.0
                        continue
                    total = 0.0
                    for f in range(n_feat):
                        diff = z[r, f] - mu[k, j, c, f]
                        value = norm_const[k, j, c, f] - diff * diff * half_prec[k, j, c, f]
                        dens[c * n_feat + f] = value
                        total = total + value
                    comp[c] = log_w[k, j, c] + total  # log w_jm N_jm(o)
                    if comp[c] > peak:
                        peak = comp[c]
                if peak == -INFINITY:  # a padded state: never entered
                    log_b[r, k, j] = -INFINITY
                    h[r, k, j] = 0.0
                    for f in range(n_feat):
                        expected[r, k, j, f] = 0.0
                    continue
                total = 0.0
                for c in range(m_count):
                    resp[c] = exp(comp[c] - peak) if comp[c] > -INFINITY else 0.0
                    total = total + resp[c]
                log_b[r, k, j] = log(total) + peak
                value = 0.0
                for c in range(m_count):
                    resp[c] = resp[c] / total
                    if resp[c] > 0.0:
                        lr = comp[c] - log_b[r, k, j]  # log r_j(m)
                        value = value + resp[c] * (log_w[k, j, c] - lr)
                h[r, k, j] = value
                for f in range(n_feat):
                    value = 0.0
                    for c in range(m_count):
                        value = value + resp[c] * dens[c * n_feat + f]
                    expected[r, k, j, f] = value
