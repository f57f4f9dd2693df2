"""The attribution: each feature's part of a metastate's scored log-likelihood, and of a margin.

Tolerance: the parts of a scored log-likelihood (the features' and the hidden-state term) sum to
it within 1e-9 nats per frame of the sequence (we see ~1e-12); hand-computed references agree to
1e-9.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from scipy.stats import norm

from estimator.attribution import HIDDEN_STATE, AttributionBank, runner_up, summarise
from estimator.forward import ForwardBank
from estimator.models import MetastateModels, MetastateParams

TOL = 1e-9


def _models(params: dict[str, MetastateParams], n_features: int) -> MetastateModels:
    names = tuple(f"f{i}" for i in range(n_features))
    return MetastateModels(
        params=params,
        feature_names=names,
        feature_units=("1",) * n_features,
        feature_mean=np.zeros(n_features),
        feature_std=np.ones(n_features),
    )


def _single_gaussian(mean: list[float], var: list[float]) -> MetastateParams:
    """A one-state, one-component HMM: every frame is N(mean, diag var), nothing else."""
    f = len(mean)
    return MetastateParams(
        np.ones(1),
        np.ones((1, 1)),
        np.ones((1, 1)),
        np.array(mean, float).reshape(1, 1, f),
        np.array(var, float).reshape(1, 1, f),
    )


def test_two_single_gaussian_metastates_give_the_hand_computed_parts() -> None:
    # Straight: speed ~ N(0, 1), blinker ~ N(0, 0.25), yaw ~ N(0, 4); LeftLaneChange: blinker on
    models = _models(
        {
            "Straight": _single_gaussian([0.0, 0.0, 0.0], [1.0, 0.25, 4.0]),
            "LeftLaneChange": _single_gaussian([0.5, 1.0, 1.0], [1.0, 0.25, 1.0]),
        },
        3,
    )
    x = np.array([[0.1, 0.9, 0.5], [0.2, 1.1, 1.5], [-0.3, 1.0, 0.0], [0.0, 0.0, 0.2]])
    for window in (None, 4, 2):
        bank = AttributionBank(models, window)
        out = bank.run(x, np.zeros((4, 2), bool))
        for t in range(4):
            lo = 0 if window is None else max(0, t - window + 1)
            for k, params in enumerate(models.params[m] for m in models.maneuvers):
                mu, sd = params.means[0, 0], np.sqrt(params.covars[0, 0])
                expected = norm.logpdf(x[lo : t + 1], mu, sd).sum(axis=0)  # per feature, by hand
                np.testing.assert_allclose(out.parts[t, k, :3], expected, atol=TOL)
                assert out.parts[t, k, 3] == pytest.approx(0.0, abs=TOL)  # one state: no hidden term
        # the margin of LeftLaneChange over Straight, split per feature, sums to the margin
        margin_parts = out.margin_parts(np.full(4, 1), np.full(4, 0))
        ref = ForwardBank(models, window_frames=window)
        ll = np.array([ref.step(row).copy() for row in x])
        np.testing.assert_allclose(margin_parts.sum(axis=1), ll[:, 1] - ll[:, 0], atol=TOL)
    # with a 3-frame window, the blinker's (feature 1) part at frame 2 is its log-density ratio
    # summed over frames 0..2, as computed by hand
    parts = AttributionBank(models, 3).run(x[:3], np.zeros((3, 2), bool))
    blinker = parts.margin_parts(np.full(3, 1), np.full(3, 0))[2, 1]
    by_hand = sum(norm.logpdf(x[t, 1], 1.0, 0.5) - norm.logpdf(x[t, 1], 0.0, 0.5) for t in range(3))
    assert blinker == pytest.approx(by_hand, abs=TOL) and blinker > 0


def _random_params(rng: np.random.Generator, n: int, m: int, f: int, left_to_right: bool) -> MetastateParams:
    trans = rng.uniform(0.1, 1.0, (n, n))
    if left_to_right:
        trans = np.triu(trans)
    trans /= trans.sum(axis=1, keepdims=True)
    weights = rng.uniform(0.2, 1.0, (n, m))
    weights /= weights.sum(axis=1, keepdims=True)
    start = rng.uniform(0.1, 1.0, n)
    return MetastateParams(
        start / start.sum(), trans, weights, rng.normal(0, 1.5, (n, m, f)), rng.uniform(0.3, 2.0, (n, m, f))
    )


def _brute_force_parts(p: MetastateParams, x: np.ndarray) -> np.ndarray:
    """The filtered decomposition by enumerating every hidden-state path (the definition, no recursion).

    Returns (T, F + 1): per frame, each feature's part ``sum_jm rho(j, m) log N_f`` and the
    hidden-state term ``log c_t - sum_f e_t(f)``, where ``rho_t(j, m) = P(s_t = j, k_t = m | o_1..t)``.
    """
    n, m = p.weights.shape
    t_len, f = x.shape
    log_n = norm.logpdf(x[:, None, None, :], p.means[None], np.sqrt(p.covars)[None])  # (T, N, M, F)
    comp = p.weights[None] * np.exp(log_n.sum(axis=-1))  # w_jm N_jm(o_t), (T, N, M)
    b = comp.sum(axis=-1)  # (T, N)
    out = np.zeros((t_len, f + 1))
    prev_total = 1.0
    for t in range(t_len):
        rho = np.zeros((n, m))
        for path in itertools.product(range(n), repeat=t + 1):  # s_1 .. s_t
            weight = p.startprob[path[0]]
            for s in range(1, t + 1):
                weight *= p.transmat[path[s - 1], path[s]]
            for s in range(t):
                weight *= b[s, path[s]]
            rho[path[t]] += weight * comp[t, path[t]]
        total = rho.sum()  # P(o_1..o_t)
        rho /= total
        out[t, :f] = np.einsum("jm,jmf->f", rho, log_n[t])
        out[t, f] = np.log(total / prev_total) - out[t, :f].sum()
        prev_total = total
    return out


@pytest.mark.parametrize("left_to_right", [False, True])
def test_mixture_hmm_parts_equal_the_brute_force_definition(
    rng: np.random.Generator, left_to_right: bool
) -> None:
    f = 2
    params = {
        "Straight": _random_params(rng, 2, 2, f, left_to_right),
        "Stop": _random_params(rng, 3, 2, f, left_to_right),
    }
    models = _models(params, f)
    x = rng.normal(0, 1.5, (5, f))
    out = AttributionBank(models, None).run(x, np.zeros((5, 2), bool))
    for k, maneuver in enumerate(models.maneuvers):
        expected = np.cumsum(_brute_force_parts(params[maneuver], x), axis=0)
        np.testing.assert_allclose(out.parts[:, k], expected, atol=TOL)
        assert np.all(np.diff(out.parts[:, k, -1]) <= TOL)  # each frame's hidden term is -KL <= 0
    # a window of 3: frame t's parts are the brute force of its last three frames alone
    out = AttributionBank(models, 3).run(x, np.zeros((5, 2), bool))
    for k, maneuver in enumerate(models.maneuvers):
        for t in range(2, 5):
            expected = _brute_force_parts(params[maneuver], x[t - 2 : t + 1]).sum(axis=0)
            np.testing.assert_allclose(out.parts[t, k], expected, atol=TOL)


def test_restarts_and_held_frames_follow_the_scored_sequence(rng: np.random.Generator) -> None:
    params = {"Straight": _random_params(rng, 3, 2, 2, False), "Stop": _random_params(rng, 3, 2, 2, True)}
    models = _models(params, 2)
    x = rng.normal(0, 1, (8, 2))
    restart = np.zeros((8, 2), bool)
    restart[4, 1] = True  # Stop starts afresh at frame 4 (a graft, a reset)
    scored = np.ones(8, bool)
    scored[6] = False  # frame 6 held unscored (a non-finite feature)
    out = AttributionBank(models, 3).run(x, restart, scored)
    hmm = {m: models.to_hmm(m) for m in models.maneuvers}
    rows = [0, 1, 2, 3, 4, 5, 7]  # the scored frames
    for t in range(8):
        if t == 6:
            np.testing.assert_array_equal(out.parts[6], out.parts[5])
            continue
        i = rows.index(t)
        for k, m in enumerate(models.maneuvers):
            first = max(0, i - 2) if m == "Straight" else max(rows.index(4) if t >= 4 else 0, i - 2)
            assert out.loglik[t, k] == pytest.approx(hmm[m].score(x[rows[first : i + 1]]), abs=1e-9)


def test_far_off_frames_stay_exact_in_log_space(rng: np.random.Generator) -> None:
    """A state whose probability underflows float64 still explains a later frame (hmmlearn agrees)."""
    p = MetastateParams(
        np.array([1.0, 0.0]),
        np.array([[0.5, 0.5], [0.0, 1.0]]),
        np.ones((2, 1)),
        np.array([[[0.0]], [[40.0]]]),
        np.ones((2, 1, 1)),
    )
    models = _models({"Straight": p}, 1)
    x = np.array([[40.0], [40.0], [40.0], [0.0], [0.0]])  # far from state 0, then back to it
    out = AttributionBank(models, 5).run(x, np.zeros((5, 1), bool))
    assert out.loglik[-1, 0] == pytest.approx(models.to_hmm("Straight").score(x), rel=1e-12)


def test_runner_up_and_summary() -> None:
    loglik = np.array([[-1.0, -3.0, np.nan], [-5.0, -2.0, -4.0], [-1.0, np.nan, np.nan]])
    np.testing.assert_array_equal(runner_up(loglik, np.array([0, 1, 0])), [1, 2, -1])
    names = ("blinker", "speed", HIDDEN_STATE)
    summary = summarise("LeftLaneChange", "Straight", np.array([[11.0, -1.0, 4.0], [11.0, -0.8, 4.2]]), names)
    assert summary.margin == pytest.approx(14.2)
    assert [n for n, _ in summary.parts] == ["blinker", HIDDEN_STATE, "speed"]
    assert summary.describe().startswith("LeftLaneChange beat Straight by 14.2 nats: blinker +11.0")
    trailing = summarise("Straight", "Stop", np.array([[-2.0, 0.5, 0.0]]), names)
    assert trailing.describe().startswith("Straight trailed Stop by 1.5 nats")
