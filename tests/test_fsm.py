"""The metastate FSM: learned transitions, durations, restriction to the DSS, the next metastate."""

from __future__ import annotations

import numpy as np
import pytest

from estimator.errors import EstimatorError
from estimator.fsm import MetastateFsm, learn_fsm

MANEUVERS = ("Straight", "Stop", "LeftTurn", "RightTurn")


def drive(*runs: tuple[str, int]) -> list[str]:
    return [label for label, n in runs for _ in range(n)]


def test_learn_fsm_counts_distinct_transitions_with_smoothing() -> None:
    labels = [
        drive(("Straight", 40), ("Stop", 20), ("Straight", 10), ("RightTurn", 30), ("Straight", 30)),
        drive(("Straight", 60), ("RightTurn", 50), ("Straight", 20)),
    ]
    fsm = learn_fsm(labels, MANEUVERS, smoothing=1.0)
    s, _stop, left, right = (fsm.index(m) for m in MANEUVERS)
    # Straight -> Stop once, -> RightTurn twice, -> LeftTurn never; +1 each off the diagonal
    np.testing.assert_allclose(fsm.next_prob[s], [0, 2 / 6, 1 / 6, 3 / 6])
    np.testing.assert_allclose(fsm.next_prob.sum(axis=1), 1.0)
    assert np.all(np.diag(fsm.next_prob) == 0)
    assert fsm.mean_duration_frames[s] == pytest.approx((40 + 10 + 30 + 60 + 20) / 5)
    assert fsm.mean_duration_frames[right] == pytest.approx(40.0)
    assert fsm.mean_duration_frames[left] == pytest.approx(50.0)  # never seen: the default
    assert fsm.predict_next("Straight") == "RightTurn"
    assert fsm.predict_next("Straight", members=("Straight", "Stop", "LeftTurn")) == "Stop"
    assert fsm.predict_next("RightTurn") == "Straight"


def test_frame_transition_matrix_restricted_to_members_is_stochastic() -> None:
    fsm = learn_fsm([drive(("Straight", 30), ("LeftTurn", 20), ("Straight", 30), ("Stop", 10))], MANEUVERS)
    for members in (MANEUVERS, ("Straight", "Stop"), ("Straight",), ("Straight", "RightTurn", "LeftTurn")):
        trans = fsm.frame_transition_matrix(members)
        assert trans.shape == (len(members), len(members))
        np.testing.assert_allclose(trans.sum(axis=1), 1.0)
        assert np.all(trans >= 0)
    trans = fsm.frame_transition_matrix(MANEUVERS)
    assert trans[0, 0] == pytest.approx(1 - 1 / 30)  # stay = 1 - 1 / mean duration
    assert fsm.frame_transition_matrix(("Straight",))[0, 0] == 1.0


def test_entry_probability_is_the_one_step_inflow() -> None:
    fsm = MetastateFsm.uniform(MANEUVERS, mean_duration_frames=20.0)
    q = fsm.entry_probability("LeftTurn", {"Straight": 0.5, "Stop": 0.5})
    assert q == pytest.approx((1 / 20) * (1 / 3))


def test_invalid_fsms_are_refused() -> None:
    with pytest.raises(EstimatorError, match="not one of"):
        learn_fsm([["Straight", "Drift"]], MANEUVERS)
    # a vocabulary maneuver without a model counts as Straight
    fsm = learn_fsm([["Straight"] * 3 + ["ExitHighway"] * 2 + ["Stop"] * 4], ("Straight", "Stop"))
    assert fsm.mean_duration_frames.tolist() == [5.0, 4.0]
    with pytest.raises(EstimatorError, match="rows must sum"):
        MetastateFsm(MANEUVERS, np.zeros((4, 4)), np.full(4, 10.0))
    with pytest.raises(EstimatorError, match="not in the FSM"):
        MetastateFsm.uniform(MANEUVERS).index("ExitHighway")


def test_duration_scale_lengthens_every_stay() -> None:
    fsm = learn_fsm([drive(("Straight", 50), ("LeftTurn", 20), ("Straight", 30), ("Stop", 10))],
                    ("Straight", "Stop", "LeftTurn"))
    members = ("Straight", "Stop", "LeftTurn")
    base = fsm.frame_transition_matrix(members)
    scaled = fsm.frame_transition_matrix(members, duration_scale=3.0)
    assert np.allclose(scaled.sum(axis=1), 1.0)
    assert np.allclose(1.0 - np.diag(scaled), (1.0 - np.diag(base)) / 3.0)
    off = ~np.eye(3, dtype=bool)  # leaving mass is spread in the same proportions
    leave_scaled, leave_base = (1 - np.diag(scaled)).repeat(2), (1 - np.diag(base)).repeat(2)
    assert np.allclose(scaled[off] / leave_scaled, base[off] / leave_base)
    with pytest.raises(EstimatorError):
        fsm.frame_transition_matrix(members, duration_scale=0.0)
