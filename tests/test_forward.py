"""The online forward bank equals hmmlearn's batch score: of the prefix, of the window, after a reset."""

from __future__ import annotations

import numpy as np
import pytest

from estimator.errors import EstimatorError
from estimator.forward import ForwardBank
from estimator.models import MetastateModels, MetastateParams

N_FEATURES = 4


def random_params(rng: np.random.Generator, n_states: int, n_mix: int, n_features: int) -> MetastateParams:
    """A left-to-right GMM-HMM (upper-triangular transitions: zeros below the diagonal)."""
    trans = np.triu(rng.dirichlet(np.ones(n_states), size=n_states))
    trans /= trans.sum(axis=1, keepdims=True)
    start = np.zeros(n_states)
    start[: max(1, n_states // 2)] = 1.0
    return MetastateParams(
        start / start.sum(), trans, rng.dirichlet(np.ones(n_mix), size=n_states),
        rng.normal(size=(n_states, n_mix, n_features)),
        rng.uniform(0.3, 2.0, size=(n_states, n_mix, n_features)),
    )


def random_models(seed: int) -> MetastateModels:
    """Three metastates of different sizes, so the bank must pad states and mixtures."""
    rng = np.random.default_rng(seed)
    shapes = {"Straight": (3, 2), "Stop": (5, 2), "LeftTurn": (4, 1)}
    params = {m: random_params(rng, n, k, N_FEATURES) for m, (n, k) in shapes.items()}
    return MetastateModels(params, tuple("abcd"), ("m", "m/s", "deg", "1"),
                           rng.normal(size=N_FEATURES), rng.uniform(0.5, 2.0, size=N_FEATURES))


def observations(models: MetastateModels, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed + 1)
    return models.feature_mean + models.feature_std * rng.normal(scale=1.5, size=(n, N_FEATURES))


def hmmlearn_score(models: MetastateModels, maneuver: str, raw: np.ndarray) -> float:
    return float(models.to_hmm(maneuver).score(models.normalise(raw)))


def test_prefix_loglik_equals_hmmlearn_score(seed: int) -> None:
    models = random_models(seed)
    x = observations(models, 120, seed)
    bank = ForwardBank(models)
    for t in range(len(x)):
        ll = bank.step(x[t])
        if t % 7 == 0 or t == len(x) - 1:
            for maneuver in bank.maneuvers:
                expected = hmmlearn_score(models, maneuver, x[: t + 1])
                assert ll[bank.index(maneuver)] == pytest.approx(expected, abs=1e-6, rel=0)


@pytest.mark.parametrize("window", [1, 5, 23])
def test_window_loglik_equals_hmmlearn_score_of_last_w(window: int, seed: int) -> None:
    models = random_models(seed)
    x = observations(models, 80, seed)
    bank = ForwardBank(models, window_frames=window)
    for t in range(len(x)):
        ll = bank.step(x[t]).copy()
        lo = max(0, t - window + 1)
        for maneuver in bank.maneuvers:
            assert ll[bank.index(maneuver)] == pytest.approx(
                hmmlearn_score(models, maneuver, x[lo : t + 1]), abs=1e-6, rel=0)
        assert np.all(bank.frames_scored == t + 1 - lo)


@pytest.mark.parametrize("window", [None, 9])
def test_reset_of_one_metastate_restarts_only_its_sequence(window: int | None, seed: int) -> None:
    models = random_models(seed)
    x = observations(models, 60, seed)
    bank = ForwardBank(models, window_frames=window)
    reset_at = 31
    for t in range(len(x)):
        if t == reset_at:
            bank.reset(["Stop"])
        ll = bank.step(x[t]).copy()
        for maneuver in bank.maneuvers:
            start = reset_at if (maneuver == "Stop" and t >= reset_at) else 0
            if window is not None:
                start = max(start, t - window + 1)
            assert ll[bank.index(maneuver)] == pytest.approx(
                hmmlearn_score(models, maneuver, x[start : t + 1]), abs=1e-6, rel=0)


def test_increment_is_the_one_frame_predictive_of_the_window(seed: int) -> None:
    models = random_models(seed)
    x = observations(models, 40, seed)
    window = 6
    bank = ForwardBank(models, window_frames=window)
    for t in range(len(x)):
        bank.step(x[t])
        lo = max(0, t - window + 1)
        for maneuver in bank.maneuvers:
            # log P(o_t | o_lo..o_{t-1}) = score(o_lo..o_t) - score(o_lo..o_{t-1})
            before = hmmlearn_score(models, maneuver, x[lo:t]) if t > lo else 0.0
            expected = hmmlearn_score(models, maneuver, x[lo : t + 1]) - before
            assert bank.increment[bank.index(maneuver)] == pytest.approx(expected, abs=1e-6, rel=0)


def test_outlier_frames_stay_finite_and_raise_no_floating_point_errors(seed: int) -> None:
    models = random_models(seed)
    x = observations(models, 50, seed)
    x[10] += 1e4 * models.feature_std  # a frame no state explains: ~1e8 nats below everything
    bank = ForwardBank(models, window_frames=8)
    with np.errstate(divide="raise", invalid="raise", over="raise"):
        for row in x:
            ll = bank.step(row)
            assert np.all(np.isfinite(ll))
    assert ll[bank.index("Straight")] == pytest.approx(
        hmmlearn_score(models, "Straight", x[-8:]), abs=1e-6, rel=0)


def test_bad_arguments_are_refused(seed: int) -> None:
    models = random_models(seed)
    with pytest.raises(EstimatorError, match="window_frames"):
        ForwardBank(models, window_frames=0)
    with pytest.raises(EstimatorError, match="RightTurn"):
        ForwardBank(models, maneuvers=["Straight", "RightTurn"])


def test_exact_log_space_path_when_only_an_unreachable_state_explains_the_frame() -> None:
    """Left-to-right, start in state 0; the first frame sits on state 2 and ~5000 nats from state 0.

    The fast (scaled) normalisation would underflow to zero here; the bank must fall back to the
    log-space step and still equal hmmlearn.
    """
    n = 3
    trans = np.array([[0.9, 0.1, 0.0], [0.0, 0.9, 0.1], [0.0, 0.0, 1.0]])
    means = np.array([[[-50.0] * N_FEATURES], [[0.0] * N_FEATURES], [[50.0] * N_FEATURES]])
    params = MetastateParams(np.eye(n)[0], trans, np.ones((n, 1)), means, np.full((n, 1, N_FEATURES), 1.0))
    models = MetastateModels({"Straight": params}, tuple("abcd"), ("1",) * 4, np.zeros(4), np.ones(4))
    x = np.vstack([np.full(N_FEATURES, 50.0), np.full(N_FEATURES, 49.0), np.zeros(N_FEATURES)])
    bank = ForwardBank(models)
    with np.errstate(divide="raise", invalid="raise", over="raise"):
        for t in range(len(x)):
            ll = bank.step(x[t])
            assert np.isfinite(ll[0])
            assert ll[0] == pytest.approx(hmmlearn_score(models, "Straight", x[: t + 1]), abs=1e-6, rel=1e-12)


@pytest.mark.xfail(strict=True, reason=(
    "known limitation: the linear forward variable lets a state whose normalised probability falls "
    "below ~1e-308 underflow to 0; a left-to-right model cannot refill it, so later frames that fit "
    "it are scored too low (docs/ESTIMATOR.md, 'A state lost to underflow')"))
@pytest.mark.parametrize("compiled", [False, True])
def test_a_state_explained_800_nats_worse_than_the_others_is_not_lost(compiled: bool) -> None:
    """Left-to-right, two states both occupied; frames 1-3 sit on state 1 and ~800 nats from
    state 0 (its probability falls below what a double holds), then the frames go back to state 0.

    A forward variable that lets state 0 underflow to 0 can never refill it (no transition leads
    back), and the likelihood comes out thousands of nats too low. Scored since reset (a window
    restarts its slots and hides it here).
    """
    window = None
    from estimator import accel

    if compiled and accel.kernels is None:
        pytest.skip("the compiled kernels are not built")
    trans = np.array([[0.95, 0.05], [0.0, 1.0]])
    means = np.array([[[0.0] * N_FEATURES], [[10.0] * N_FEATURES]])
    params = MetastateParams(np.array([0.5, 0.5]), trans, np.ones((2, 1)), means,
                             np.full((2, 1, N_FEATURES), 1.0))
    models = MetastateModels({"Straight": params}, tuple("abcd"), ("1",) * 4, np.zeros(4), np.ones(4))
    # ~ (10^2 / 2) * 4 features = 200 nats a frame against state 0, four frames: ~800 nats
    x = np.vstack([np.full(N_FEATURES, 10.0)] * 4 + [np.zeros(N_FEATURES)] * 6)
    bank = ForwardBank(models, window_frames=window)
    with np.errstate(divide="raise", invalid="raise", over="raise"):
        if compiled:
            lls = bank.step_block(x, compiled=True)[0][:, 0]
        else:
            lls = np.array([bank.step(row)[0] for row in x])
    for t, ll in enumerate(lls):
        lo = 0 if window is None else max(0, t - window + 1)
        assert ll == pytest.approx(hmmlearn_score(models, "Straight", x[lo : t + 1]), abs=1e-6, rel=1e-12), t
