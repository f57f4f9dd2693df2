"""Training: recovery of known GMM-HMMs, segment cutting, the example count and convergence checks."""

from __future__ import annotations

import itertools
import logging

import numpy as np
import pytest
from hmmlearn.hmm import GMMHMM

from estimator.errors import TrainingError
from estimator.training import (
    SegmentConfig,
    TrainingConfig,
    check_convergence,
    cut_segments,
    train_metastates,
)

SEED = 1234
NAMES, UNITS = ("a", "b", "c"), ("1", "1", "1")


def generating_hmm(n_states: int, seed: int) -> GMMHMM:
    """A left-to-right GMM-HMM with well separated states: the truth training must recover."""
    rng = np.random.default_rng(seed)
    hmm = GMMHMM(n_components=n_states, n_mix=2, covariance_type="diag", init_params="", params="")
    hmm.n_features = len(NAMES)
    hmm.startprob_ = np.eye(n_states)[0]
    trans = np.zeros((n_states, n_states))
    for i in range(n_states - 1):
        trans[i, i], trans[i, i + 1] = 0.85, 0.15
    trans[-1, -1] = 1.0
    hmm.transmat_ = trans
    hmm.weights_ = rng.dirichlet(np.full(2, 3.0), size=n_states)
    hmm.means_ = rng.normal(scale=2.0, size=(n_states, 2, len(NAMES)))
    hmm.covars_ = rng.uniform(0.2, 1.0, size=(n_states, 2, len(NAMES)))
    return hmm


def sample(hmm: GMMHMM, count: int, seed: int, length: int = 40) -> list[np.ndarray]:
    return [hmm.sample(length, random_state=seed + i)[0] for i in range(count)]


LTR_ONLY = TrainingConfig(n_states_by_maneuver={}, ergodic=(), n_states=3)


def test_training_recovers_known_models_on_held_out_data() -> None:
    print(f"seed {SEED}")
    truth = {"Straight": generating_hmm(3, SEED), "LeftTurn": generating_hmm(3, SEED + 1)}
    train = {m: sample(h, 40, SEED + 1000 * i) for i, (m, h) in enumerate(truth.items())}
    held_out = {m: sample(h, 20, SEED + 50_000 + 1000 * i) for i, (m, h) in enumerate(truth.items())}
    models = train_metastates(train, NAMES, UNITS, LTR_ONLY, random_state=SEED)
    for maneuver, hmm in truth.items():
        frames = sum(len(s) for s in held_out[maneuver])
        true_ll = sum(hmm.score(s) for s in held_out[maneuver]) / frames
        fit_ll = sum(models.log_likelihood(maneuver, s) for s in held_out[maneuver]) / frames
        print(f"{maneuver}: held-out log-likelihood per frame: "
              f"generating {true_ll:.3f}, trained {fit_ll:.3f}")
        assert fit_ll == pytest.approx(true_ll, abs=0.1)
        # and the trained model prefers its own maneuver's held-out data
        other = next(m for m in truth if m != maneuver)
        assert fit_ll > sum(models.log_likelihood(other, s) for s in held_out[maneuver]) / frames + 0.5
        history = models.provenance["loglik_history"][maneuver]
        assert all(b >= a - 1e-6 for a, b in itertools.pairwise(history))
        assert models.provenance["converged"][maneuver]
        # Baum-Welch keeps the left-to-right zeros
        assert np.all(np.tril(models.params[maneuver].transmat, k=-1) == 0)


def test_too_few_examples_is_a_training_error_naming_maneuver_and_count() -> None:
    hmm = generating_hmm(3, SEED)
    segments = {"Straight": sample(hmm, 6, SEED), "RightTurn": sample(hmm, 3, SEED + 100)}
    with pytest.raises(TrainingError, match=r"RightTurn: 3 training segment\(s\), need at least 5"):
        train_metastates(segments, NAMES, UNITS, LTR_ONLY)
    models = train_metastates(segments, NAMES, UNITS, TrainingConfig(min_examples=3, n_iter=5, restarts=1))
    assert models.maneuvers == ("Straight", "RightTurn")


def test_missing_straight_and_bad_features_are_training_errors() -> None:
    hmm = generating_hmm(3, SEED)
    with pytest.raises(TrainingError, match="no Straight"):
        train_metastates({"Stop": sample(hmm, 6, SEED)}, NAMES, UNITS)
    bad = sample(hmm, 6, SEED)
    bad[2][5, 1] = np.nan
    with pytest.raises(TrainingError, match="non-finite"):
        train_metastates({"Straight": bad}, NAMES, UNITS)
    with pytest.raises(TrainingError, match=r"\(T, 2\)"):
        train_metastates({"Straight": sample(hmm, 6, SEED)}, NAMES[:2], UNITS[:2])


def test_convergence_check_catches_a_run_that_only_hit_n_iter(caplog: pytest.LogCaptureFixture) -> None:
    hmm = generating_hmm(3, SEED)
    segments = {"Straight": sample(hmm, 10, SEED)}
    short = TrainingConfig(n_iter=2, restarts=1, ergodic=())
    with caplog.at_level(logging.WARNING, logger="estimator.training"):
        models = train_metastates(segments, NAMES, UNITS, short)
    assert models.provenance["hit_n_iter"]["Straight"] is True
    assert models.provenance["converged"]["Straight"] is False
    assert "without converging" in caplog.text
    with pytest.raises(TrainingError, match="n_iter=2"):
        strict = TrainingConfig(n_iter=2, restarts=1, on_not_converged="error")
        train_metastates(segments, NAMES, UNITS, strict)


def test_check_convergence_judges_histories() -> None:
    ok = check_convergence([-100.0, -90.0, -89.999], iterations=3, n_iter=50, tol=0.01)
    assert ok.increasing and ok.converged and not ok.hit_n_iter
    ran_out = check_convergence([-100.0, -90.0, -85.0], iterations=3, n_iter=3, tol=0.01)
    assert ran_out.increasing and ran_out.hit_n_iter and not ran_out.converged
    falling = check_convergence([-100.0, -90.0, -95.0], iterations=3, n_iter=50, tol=0.01)
    assert not falling.increasing


def test_cut_segments_runs_windows_and_context() -> None:
    labels = ["Straight"] * 130 + ["LeftTurn"] * 30 + ["Straight"] * 3 + ["Stop"] * 4 + ["Straight"] * 20
    x = np.arange(len(labels), dtype=float)[:, None] * np.ones((1, 2))
    config = SegmentConfig(min_len=5, window_frames=50, context_frames=10)
    segments = cut_segments(x, labels, config=config)
    assert set(segments) == {"Straight", "LeftTurn"}  # the 4-frame Stop and 3-frame Straight are dropped
    assert [len(s) for s in segments["Straight"]] == [50, 50, 30, 20]
    (turn,) = segments["LeftTurn"]
    assert len(turn) == 40 and turn[0, 0] == 120.0 and turn[-1, 0] == 159.0  # 10 frames of context
    with pytest.raises(TrainingError, match="do not match"):
        cut_segments(x[:-1], labels)
    with pytest.raises(TrainingError, match="Drift"):
        cut_segments(x[:3], ["Straight", "Drift", "Drift"])


def test_rare_maneuvers_can_be_skipped_and_the_fsm_learned_alongside() -> None:
    hmm = generating_hmm(3, SEED)
    segments = {"Straight": sample(hmm, 6, SEED), "Stop": sample(hmm, 6, SEED + 10),
                "RightTurn": sample(hmm, 2, SEED + 100)}
    labels = [["Straight"] * 30 + ["Stop"] * 10 + ["Straight"] * 5 + ["RightTurn"] * 8 + ["Straight"] * 4]
    config = TrainingConfig(on_too_few="skip", n_iter=5, restarts=1)
    models = train_metastates(segments, NAMES, UNITS, config, label_sequences=labels)
    assert models.maneuvers == ("Straight", "Stop")
    assert models.fsm is not None and models.fsm.maneuvers == ("Straight", "Stop")
    # the RightTurn run counts as Straight: runs Straight 30, Stop 10, Straight 17
    assert models.fsm.mean_duration_frames.tolist() == pytest.approx([(30 + 17) / 2, 10.0])


def test_stop_in_two_phases_is_cut_at_the_standstill_and_composed_left_to_right() -> None:
    """SegmentConfig.stop_phases: braking and standing trained apart (real Baum-Welch), one Stop."""
    rng = np.random.default_rng(SEED)
    frames, labels, speed = [], [], []
    for k in range(12):  # straight driving, then braking from 10 m/s into a 4 s standstill
        n_brake, n_stand, n_drive = 25 + k, 40, 60
        v = np.concatenate([np.full(n_drive, 10.0), np.linspace(10.0, 0.6, n_brake), np.zeros(n_stand)])
        a = np.concatenate([np.zeros(n_drive), np.full(n_brake, -2.0), np.zeros(n_stand)])
        frames.append(np.column_stack([v, a, rng.normal(size=len(v))]) + rng.normal(0, 0.1, (len(v), 3)))
        labels += ["Straight"] * n_drive + ["Stop"] * (n_brake + n_stand)
        speed.append(v)
    x, v_all = np.vstack(frames), np.concatenate(speed)
    config = SegmentConfig(stop_phases=True)
    segments = cut_segments(x, labels, config=config, speed=v_all)
    assert "Stop" not in segments and len(segments["Stop/braking"]) == 12
    assert all(np.all(s[:, 0] >= 0.2) for s in segments["Stop/braking"])  # 0.6 m/s and more, + noise
    assert all(np.all(s[:, 0] < 0.5) for s in segments["Stop/standing"])
    with pytest.raises(TrainingError, match="speed"):
        cut_segments(x, labels, config=config)
    hyper = TrainingConfig(n_mix=2, restarts=1, segments=config)
    models = train_metastates(segments, NAMES, UNITS, hyper, random_state=SEED)
    stop = models.params["Stop"]
    assert models.maneuvers == ("Straight", "Stop") and stop.n_states == 4
    half = stop.n_states // 2
    assert np.all(stop.transmat[half:, :half] == 0.0)  # standing never returns to braking
    assert stop.transmat[half - 1, half] > 0.0  # braking's last state leads into standing
    assert np.allclose(stop.transmat.sum(axis=1), 1.0) and stop.startprob.sum() == pytest.approx(1.0)
    # the braking states describe moving frames, the standing states standing ones (in z units)
    moving_z = (5.0 - models.feature_mean[0]) / models.feature_std[0]
    assert np.all(stop.means[:half, :, 0].max(axis=1) > moving_z - 1.0)
    standing_z = (0.5 - models.feature_mean[0]) / models.feature_std[0]
    assert np.all(stop.means[half:, :, 0].min(axis=1) < standing_z)


def test_the_adapters_vectorised_e_step_equals_hmmlearns_own() -> None:
    """estimator/hmmlearn_adapter.py overrides hmmlearn's private E-step: pinned to the stock one."""
    from estimator.hmmlearn_adapter import FlooredGMMHMM

    truth = generating_hmm(3, SEED)
    segments = sample(truth, 6, SEED, length=30)
    x, lengths = np.concatenate(segments), [len(s) for s in segments]
    ours = FlooredGMMHMM(n_components=3, n_mix=2, covariance_type="diag", init_params="", params="stmcw")
    stock = GMMHMM(n_components=3, n_mix=2, covariance_type="diag", init_params="", params="stmcw")
    for model in (ours, stock):
        model.n_features = len(NAMES)
        model.startprob_, model.transmat_ = truth.startprob_, truth.transmat_
        model.weights_, model.means_, model.covars_ = truth.weights_, truth.means_, truth.covars_
        model._init_covar_priors()  # what fit() would set up before the first E-step
        model._fix_priors_shape()
    ours_stats, ours_ll = ours._do_estep(x, lengths)
    stock_stats, stock_ll = stock._do_estep(x, lengths)
    assert ours_ll == pytest.approx(stock_ll, rel=1e-10)
    for key in ("start", "trans", "post_mix_sum", "post_sum", "m_n", "c_n"):
        np.testing.assert_allclose(ours_stats[key], stock_stats[key], rtol=1e-8, atol=1e-10, err_msg=key)
    assert ours_stats["nobs"] == stock_stats["nobs"] == len(segments)


@pytest.mark.parametrize("version", ["0.3.1", "0.4.0", "1.0"])
def test_an_hmmlearn_outside_the_tested_range_fails_loudly(version: str) -> None:
    from estimator.hmmlearn_adapter import check_version

    with pytest.raises(ImportError, match=rf"hmmlearn {version} is not supported.*hmmlearn>=0\.3\.2,<0\.4"):
        check_version(version)
    check_version("0.3.3")  # the tested one


def test_the_fits_are_independent_jobs_any_order_gives_the_same_models() -> None:
    """Every (maneuver, restart) run has its own seed: run backwards (as a parallel engine may
    finish them), the models are identical, and each maneuver got its restarts."""
    from estimator.training import FitJob, FitResult, fit_restart

    train = {"Straight": sample(generating_hmm(3, SEED), 12, SEED),
             "LeftTurn": sample(generating_hmm(3, SEED + 1), 12, SEED + 7)}
    config = TrainingConfig(n_states=3, n_mix=2, n_iter=15, restarts=3)
    seen: list[list[FitJob]] = []

    def backwards(jobs: list[FitJob]) -> list[FitResult]:
        seen.append(list(jobs))
        return [fit_restart(job) for job in reversed(jobs)][::-1]

    here = train_metastates(train, NAMES, UNITS, config, random_state=SEED)
    there = train_metastates(train, NAMES, UNITS, config, random_state=SEED, map_fits=backwards)
    jobs = seen[0]
    assert sorted((j.maneuver, j.restart) for j in jobs) == [(m, r) for m in ("LeftTurn", "Straight")
                                                             for r in range(3)]
    assert len({j.seed for j in jobs}) == len(jobs)  # no two runs share a seed
    assert [j.frames for j in jobs] == sorted((j.frames for j in jobs), reverse=True)  # longest first
    for maneuver in train:
        a, b = here.params[maneuver], there.params[maneuver]
        for field in ("startprob", "transmat", "weights", "means", "covars"):
            np.testing.assert_array_equal(getattr(a, field), getattr(b, field))
    other = train_metastates(train, NAMES, UNITS, config, random_state=SEED + 1)
    assert not np.array_equal(other.params["Straight"].means, here.params["Straight"].means)
