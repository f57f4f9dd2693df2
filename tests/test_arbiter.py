"""The carry DSS's arbiter (estimator/arbiter.py): its fit, its decision, the model file, the DSS.

Real components throughout: scikit-learn's logistic regression fits it, the shipped metastate models
(real Baum-Welch) produce its inputs, and model files are written and read back.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from estimator.arbiter import (
    EVIDENCE_FLOOR,
    LOG_POSTERIOR_FLOOR,
    Arbiter,
    arbiter_inputs,
    fit_arbiter,
    input_names,
    train_arbiter,
    training_inputs,
)
from estimator.dss import Dss
from estimator.errors import EstimatorError, ModelFileError
from estimator.models import MetastateModels
from estimator.vocabulary import MANEUVERS

REPO = Path(__file__).resolve().parents[1]
SHIPPED_MODELS = REPO / "estimator" / "data" / "models.npz"


@pytest.fixture(scope="module")
def shipped() -> MetastateModels:
    return MetastateModels.load(SHIPPED_MODELS)


def _frames(models: MetastateModels, n: int, seed: int) -> np.ndarray:
    """Raw feature rows drawn around the models' normalisation, smoothed like a drive's."""
    rng = np.random.default_rng(seed)
    z = np.cumsum(rng.normal(0.0, 0.3, (n, models.n_features)), axis=0) / 3.0
    return models.feature_mean + z * models.feature_std


def _random_arbiter(models: MetastateModels, seed: int, margin: float = 1.0) -> Arbiter:
    rng = np.random.default_rng(seed)
    d = len(input_names(models.feature_names))
    return Arbiter(tuple(MANEUVERS), rng.normal(0, 1, (8, d)), rng.normal(0, 1, 8), np.zeros(d), np.ones(d),
                   margin)


def test_inputs_floor_the_log_posterior_and_take_the_evidence_relative_to_the_best() -> None:
    lp = np.array([[-0.1, -3.0, -np.inf, np.nan, -100.0, -2.0, -1.0, -5.0]])
    ev = np.array([[-10.0, -12.0, -np.inf, np.nan, -80.0, -11.0, -10.5, -20.0]])
    x = arbiter_inputs(lp, ev, np.array([[0.5, -0.5]]))
    assert x.shape == (1, 18)
    assert x[0, :8].tolist() == [-0.1, -3.0, LOG_POSTERIOR_FLOOR, LOG_POSTERIOR_FLOOR, LOG_POSTERIOR_FLOOR,
                                 -2.0, -1.0, -5.0]
    floor = EVIDENCE_FLOOR
    assert x[0, 8:16].tolist() == [0.0, -2.0, floor, floor, floor, -1.0, -0.5, -10.0]
    assert x[0, 16:].tolist() == [0.5, -0.5]


def test_fit_learns_what_the_posterior_alone_gets_wrong() -> None:
    """Frames where the posterior favours a lane change but a feature (no lateral motion) says
    Straight: the fitted arbiter follows the feature, and its classes are those trained."""
    rng = np.random.default_rng(3)
    n = 4000
    truth = rng.choice(["Straight", "RightLaneChange"], n, p=[0.8, 0.2])
    lc = truth == "RightLaneChange"
    lp = np.full((n, 8), -40.0)
    lp[:, 0] = np.log(0.4)
    lp[:, MANEUVERS.index("RightLaneChange")] = np.log(0.6)  # the posterior always says lane change
    motion = np.where(lc, 1.0, 0.0) + rng.normal(0, 0.2, n)  # only this tells them apart
    ev = np.zeros((n, 8))
    x = arbiter_inputs(lp, ev, motion[:, None])
    arbiter = fit_arbiter(x, truth.tolist())
    assert arbiter.classes == ("Straight", "RightLaneChange")
    log_proba = arbiter.log_proba(x)
    assert np.all(np.isneginf(log_proba[:, [1, 2, 3, 4, 6, 7]]))  # never-seen maneuvers
    chosen = np.array(MANEUVERS)[np.argmax(log_proba, axis=1)]
    assert np.mean(chosen == truth) > 0.95
    np.testing.assert_allclose(np.exp(log_proba).sum(axis=1), 1.0)


def test_fit_refuses_labels_without_straight_or_a_second_maneuver() -> None:
    with pytest.raises(EstimatorError, match="Straight and at least one other"):
        fit_arbiter(np.zeros((10, 3)), ["Straight"] * 10)
    with pytest.raises(EstimatorError, match="inputs of shape"):
        fit_arbiter(np.zeros((10, 3)), ["Straight"] * 9)


def test_decision_holds_the_estimate_until_another_member_leads_by_the_margin() -> None:
    arbiter = _random_arbiter(MetastateModels.load(SHIPPED_MODELS), 0, margin=1.0)
    members = ("Straight", "Stop", "LeftTurn")
    lp = np.full((6, 8), -np.inf)
    lp[:, :3] = [[-1.0, -2.0, -3.0],   # Straight leads
                 [-1.5, -1.0, -3.0],   # Stop leads by 0.5: held on Straight
                 [-2.5, -1.0, -3.0],   # Stop by 1.5: Stop
                 [-2.0, -1.5, -1.0],   # LeftTurn by 0.5 over Stop: held on Stop
                 [-0.9, -1.5, -1.0],   # Straight leads, by 0.6: Straight is entered at once
                 [-9.0, -9.0, -9.0]]   # a tie: held
    lp[:, MANEUVERS.index("RightTurn")] = 5.0  # not a member: never chosen
    assert arbiter.decide(lp, members, "Straight") == ["Straight", "Straight", "Stop", "Stop", "Straight",
                                                       "Straight"]
    # an estimate that is no member (pruned) moves to the best member at once
    assert arbiter.decide(lp[:1], members, "RightTurn") == ["Straight"]


def test_model_file_keeps_the_arbiter_and_reads_files_without_one(shipped: MetastateModels,
                                                                   tmp_path: Path) -> None:
    bare = dataclasses.replace(shipped, arbiter=None)
    with_arbiter = dataclasses.replace(shipped, arbiter=_random_arbiter(shipped, 1, margin=2.5))
    bare.save(tmp_path / "bare.npz")
    with_arbiter.save(tmp_path / "arb.npz")
    assert MetastateModels.load(tmp_path / "bare.npz").arbiter is None
    loaded = MetastateModels.load(tmp_path / "arb.npz").arbiter
    assert loaded is not None and with_arbiter.arbiter is not None
    assert loaded.classes == with_arbiter.arbiter.classes and loaded.margin == 2.5
    for name in ("coef", "intercept", "input_mean", "input_std"):
        np.testing.assert_array_equal(getattr(loaded, name), getattr(with_arbiter.arbiter, name))


def test_a_model_file_with_a_malformed_arbiter_is_refused_naming_the_file(shipped: MetastateModels,
                                                                          tmp_path: Path) -> None:
    good = dataclasses.replace(shipped, arbiter=_random_arbiter(shipped, 2))
    good.save(tmp_path / "good.npz")
    with np.load(tmp_path / "good.npz") as npz:
        arrays = {k: npz[k] for k in npz.files}
    arrays["arbiter/coef"] = arrays["arbiter/coef"][:, :-1]  # one input short
    bad = tmp_path / "bad.npz"
    np.savez(bad, **arrays)
    with pytest.raises(ModelFileError, match=f"{bad}: .*arbiter.*coef has shape"):
        MetastateModels.load(bad)
    del arrays["arbiter/coef"]
    np.savez(bad, **arrays)
    with pytest.raises(ModelFileError, match=f"{bad}: missing arrays \\['arbiter/coef'\\]"):
        MetastateModels.load(bad)


def test_dss_frame_by_frame_equals_the_block_path_with_an_arbiter(shipped: MetastateModels) -> None:
    """The arbiter decides in ``step`` and in ``step_block`` alike (compiled kernel or numpy), and
    it is what decides: without it the estimates differ."""
    models = dataclasses.replace(shipped, arbiter=_random_arbiter(shipped, 4, margin=0.5))
    x = _frames(models, 400, 5)
    members = ("Straight", "Stop", "LeftTurn", "RightTurn")
    by_frame = Dss(models, mode="carry", window_frames=30, initial_members=members)
    stepped = [by_frame.step(row).estimate for row in x]
    for compiled in (True, False):
        blocked = Dss(models, mode="carry", window_frames=30, initial_members=members)
        estimates = [e for lo in range(0, len(x), 64) for e in blocked.step_block(x[lo:lo + 64],
                                                                                 compiled=compiled).estimate]
        assert estimates == stepped
    assert set(stepped) <= set(members) and len(set(stepped)) > 1
    plain = Dss(models, mode="carry", window_frames=30, initial_members=members, use_arbiter=False)
    assert [plain.step(row).estimate for row in x] != stepped
    assert Dss(models, mode="reset", window_frames=30).arbiter is None  # the paper's eq. 1 stays


def test_training_inputs_are_the_dss_outputs_frame_by_frame(shipped: MetastateModels) -> None:
    """The block-wise collection equals the DSS stepped frame by frame, grafts and prunes included."""
    models = dataclasses.replace(shipped, arbiter=None)
    x = _frames(models, 300, 6)
    members = [("Straight", "Stop", "LeftTurn", "RightTurn")] * 120 + [
        ("Straight", "LeftLaneChange", "RightLaneChange")] * 180
    got = training_inputs(models, x, members, window_frames=30)
    dss = Dss(models, mode="carry", window_frames=30, initial_members=members[0])
    rows = []
    for t, row in enumerate(x):
        if set(members[t]) != set(dss.members):
            dss.configure(members[t], 0, t, {}, {})
        dss.step(row)
        lp = np.full(8, -np.inf)
        for m, v in dss.log_posterior().items():
            lp[MANEUVERS.index(m)] = v
        ev = np.full(8, -np.inf)
        ev[[MANEUVERS.index(m) for m in models.maneuvers]] = dss._bank.increment
        rows.append(arbiter_inputs(lp[None], ev[None], models.normalise(row)[None])[0])
    np.testing.assert_allclose(got, np.array(rows), rtol=1e-9, atol=1e-9)


def test_train_arbiter_on_labelled_frames_gives_a_usable_arbiter(shipped: MetastateModels) -> None:
    models = dataclasses.replace(shipped, arbiter=None)
    x = _frames(models, 600, 7)
    labels = ["Straight"] * 300 + ["Stop"] * 100 + ["Straight"] * 200
    members = [("Straight", "Stop", "LeftTurn", "RightTurn")] * 600
    arbiter = train_arbiter(models, [(x, labels, members)], window_frames=30)
    assert arbiter.classes == ("Straight", "Stop")
    assert not arbiter.problems(models.n_features)
    used = dataclasses.replace(models, arbiter=arbiter)
    estimates = Dss(used, mode="carry", window_frames=30, initial_members=members[0]).step_block(x).estimate
    assert set(estimates) <= {"Straight", "Stop"}


def test_contributions_are_the_exact_parts_of_the_log_odds(shipped: MetastateModels) -> None:
    arbiter = _random_arbiter(shipped, 8)
    rng = np.random.default_rng(9)
    x = rng.normal(0, 1, (50, len(input_names(shipped.feature_names))))
    parts = arbiter.contributions(x, "Straight", "RightLaneChange")
    assert parts is not None
    per_input, intercept = parts
    lp = arbiter.log_proba(x)
    np.testing.assert_allclose(per_input.sum(axis=1) + intercept,
                               lp[:, 0] - lp[:, MANEUVERS.index("RightLaneChange")], atol=1e-9)
    narrow = dataclasses.replace(arbiter, classes=("Straight", "Stop"), coef=arbiter.coef[:2],
                                 intercept=arbiter.intercept[:2])
    assert narrow.contributions(x, "Straight", "RightLaneChange") is None  # never trained


def test_the_compiled_decision_makes_the_same_choices_as_python(shipped: MetastateModels) -> None:
    """estimator/_kernels.pyx ``arbiter_decide`` against ``Arbiter.decide`` in Python: random
    log-probabilities with never-trained members (-inf), ties, every start."""
    from estimator import accel

    if accel.kernels is None:
        pytest.skip("the compiled kernels are not built")
    rng = np.random.default_rng(10)
    arbiter = _random_arbiter(shipped, 11, margin=0.7)
    members = ("Straight", "Stop", "LeftTurn", "RightLaneChange")
    for trial in range(30):
        lp = np.round(rng.normal(0, 1.5, (200, 8)), 1)  # rounded: ties happen
        lp[rng.random((200, 8)) < 0.05] = -np.inf
        lp[:, 0] = np.where(np.isinf(lp[:, 0]), -3.0, lp[:, 0])  # Straight always finite
        for current in (*members, "EnterHighway"):
            assert arbiter.decide(lp, members, current, compiled=True) == arbiter.decide(
                lp, members, current, compiled=False), (trial, current)
