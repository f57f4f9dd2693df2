"""The DSS: graft/prune properties (hypothesis), both modes, and recognition of generated maneuvers."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from estimator.dss import CARRY_ENTRY_MARGINS, Dss, DssEvent
from estimator.errors import EstimatorError
from estimator.fsm import MetastateFsm
from estimator.models import MetastateModels, MetastateParams
from estimator.vocabulary import MANEUVERS, STRAIGHT

SEED = 99
F = 3


def eight_models(seed: int = SEED) -> MetastateModels:
    """A model per maneuver, left-to-right, with means far enough apart to be told apart."""
    rng = np.random.default_rng(seed)
    params = {}
    for i, maneuver in enumerate(MANEUVERS):
        n = 2 + i % 2
        trans = np.zeros((n, n))
        for j in range(n - 1):
            trans[j, j], trans[j, j + 1] = 0.9, 0.1
        trans[-1, -1] = 1.0
        centre = 3.0 * rng.normal(size=F)
        params[maneuver] = MetastateParams(
            np.eye(n)[0], trans, np.full((n, 2), 0.5),
            centre + rng.normal(scale=0.7, size=(n, 2, F)), rng.uniform(0.3, 1.0, size=(n, 2, F)))
    fsm = MetastateFsm.uniform(MANEUVERS, mean_duration_frames=40.0)
    return MetastateModels(params, ("a", "b", "c"), ("1", "1", "1"), np.zeros(F), np.ones(F), fsm=fsm)


MODELS = eight_models()
member_sets = st.sets(st.sampled_from(MANEUVERS)).map(lambda s: tuple(sorted(s | {STRAIGHT})))
modes = st.sampled_from(["reset", "carry"])
windows = st.sampled_from([None, 1, 7])


def assert_normalised(dss: Dss) -> None:
    log_post = dss.log_posterior()
    assert set(log_post) == set(dss.members)
    values = np.array(list(log_post.values()))
    assert np.all(np.isfinite(values))
    assert math.isclose(float(np.logaddexp.reduce(values)), 0.0, abs_tol=1e-9)
    assert np.all(np.isfinite(list(dss.loglik().values())))
    assert STRAIGHT in dss.members


@settings(max_examples=40, deadline=None)
@given(mode=modes, window=windows, start=member_sets,
       plan=st.lists(st.tuples(member_sets, st.integers(0, 4)), min_size=1, max_size=5),
       seed=st.integers(0, 2**16))
def test_graft_and_prune_properties(mode, window, start, plan, seed) -> None:
    rng = np.random.default_rng(seed)
    dss = Dss(MODELS, mode=mode, window_frames=window, initial_members=start)
    assert_normalised(dss)
    for target, n_frames in plan:
        for _ in range(n_frames):
            step = dss.step(rng.normal(scale=3.0, size=F))
            assert step.members == dss.members and step.estimate in dss.members
            assert math.isclose(sum(step.posterior.values()), 1.0, abs_tol=1e-9)
        for m in sorted(set(target) - set(dss.members)):
            before = set(dss.members)
            events = dss.graft(m)
            after = set(dss.members)
            assert len(after) == len(before) + 1 and after > before and m in after
            assert events[0].kind == "graft" and (events[0].size_before, events[0].size_after) == (
                len(before), len(after))
            assert [e.kind for e in events[1:]] == (["reset"] if mode == "reset" else [])
            assert_normalised(dss)
        for m in sorted(set(dss.members) - set(target)):
            before = set(dss.members)
            events = dss.prune(m)
            after = set(dss.members)
            assert len(after) == len(before) - 1 and after < before and m not in after
            assert events[0].kind == "prune"
            assert_normalised(dss)
        assert set(dss.members) == set(target)


def single_operations(dss: Dss, target: tuple[str, ...]) -> list[DssEvent]:
    """The documented series: prunes, then grafts, each in vocabulary order."""
    events: list[DssEvent] = []
    for m in [m for m in MANEUVERS if m in dss.members and m not in target]:
        events += dss.prune(m)
    for m in [m for m in MANEUVERS if m in target and m not in dss.members]:
        events += dss.graft(m)
    return events


@settings(max_examples=30, deadline=None)
@given(mode=modes, window=windows, start=member_sets,
       targets=st.lists(member_sets, min_size=1, max_size=4), seed=st.integers(0, 2**16))
def test_configure_equals_the_series_of_single_operations(mode, window, start, targets, seed) -> None:
    rng = np.random.default_rng(seed)
    simultaneous = Dss(MODELS, mode=mode, window_frames=window, initial_members=start)
    serial = Dss(MODELS, mode=mode, window_frames=window, initial_members=start)
    for target in targets:
        for _ in range(3):
            x = rng.normal(scale=3.0, size=F)
            assert simultaneous.step(x) == serial.step(x)
        before = simultaneous.members
        events = simultaneous.configure(target, 123, 4, {"rc": "Road"}, {"rc": "Intersection"})
        series = single_operations(serial, target)
        assert simultaneous.members == serial.members == tuple(m for m in MANEUVERS if m in target)
        assert simultaneous.estimate == serial.estimate
        assert simultaneous.log_posterior() == pytest.approx(serial.log_posterior(), abs=1e-12)
        ops = [e for e in events if e.kind != "reset"]
        expected = [(e.kind, e.maneuver) for e in series if e.kind != "reset"]
        assert [(e.kind, e.maneuver) for e in ops] == expected
        assert all(e.t_ns == 123 and e.frame == 4 for e in events)
        assert all(e.external_after == {"rc": "Intersection"} for e in events)
        resets = [e for e in events if e.kind == "reset"]
        assert len(resets) == (1 if mode == "reset" and before != simultaneous.members else 0)
        sizes = [len(before)] + [e.size_after for e in ops]
        assert [e.size_before for e in ops] == sizes[:-1]
        x = rng.normal(scale=3.0, size=F)
        assert simultaneous.step(x) == serial.step(x)


def test_straight_cannot_be_pruned_and_bad_operations_are_refused() -> None:
    dss = Dss(MODELS, initial_members=("Straight", "Stop"))
    with pytest.raises(EstimatorError, match="cannot prune Straight"):
        dss.prune(STRAIGHT)
    with pytest.raises(EstimatorError, match="already in the DSS"):
        dss.graft("Stop")
    with pytest.raises(EstimatorError, match="not in the DSS"):
        dss.prune("LeftTurn")
    with pytest.raises(EstimatorError, match="mode"):
        Dss(MODELS, mode="hold")  # type: ignore[arg-type]
    # a target without Straight keeps it: nothing to do here
    assert dss.configure(["Stop"], 0, 0, {}, {}) == [] and dss.members == ("Straight", "Stop")


def test_reset_mode_sends_a_pruned_estimate_to_straight() -> None:
    rng = np.random.default_rng(SEED)
    dss = Dss(MODELS, mode="reset", initial_members=("Straight", "Stop", "LeftTurn"))
    z = MODELS.to_hmm("LeftTurn").sample(30, random_state=SEED)[0]
    for x in z:
        step = dss.step(x)
    assert step.estimate == "LeftTurn"
    events = dss.configure(("Straight", "Stop"), 10, 30, {"rc": "Intersection"}, {"rc": "Road"})
    assert [e.kind for e in events] == ["prune", "reset"]
    assert dss.estimate == STRAIGHT and "was the estimate" in events[0].detail
    assert dss.loglik() == {"Straight": 0.0, "Stop": 0.0}  # history thrown away
    dss.step(rng.normal(size=F))


def test_carry_mode_keeps_evidence_and_starts_a_graft_from_its_entry_probability() -> None:
    dss = Dss(MODELS, mode="carry", window_frames=10, initial_members=("Straight", "Stop"))
    for x in MODELS.to_hmm("Stop").sample(25, random_state=SEED)[0]:
        dss.step(x)
    before = dss.log_posterior()
    assert max(before, key=before.get) == "Stop"  # type: ignore[arg-type]
    ll_before = dss.loglik()
    (event,) = dss.graft("LeftTurn")
    after = dss.log_posterior()
    q = math.exp(after["LeftTurn"])
    assert q < 0.05 and event.detail.startswith("starts with P=")
    assert after["Stop"] == pytest.approx(before["Stop"] + math.log1p(-q))
    assert dss.loglik()["Stop"] == ll_before["Stop"]  # survivors' forward recursions are not reset
    assert dss.loglik()["LeftTurn"] == 0.0


@pytest.mark.parametrize("mode", ["reset", "carry"])
def test_the_dss_names_the_maneuver_that_generated_the_data(mode: str) -> None:
    """Segments sampled from each model in turn; the estimate should follow them."""
    print(f"seed {SEED}")
    order = ["Straight", "Stop", "Straight", "LeftTurn", "Straight", "RightTurn", "Straight",
             "LeftLaneChange", "Straight", "RightLaneChange", "Straight", "EnterHighway", "ExitHighway"]
    dss = Dss(MODELS, mode=mode, window_frames=15)  # type: ignore[arg-type]
    hits: dict[str, list[bool]] = {}
    for i, maneuver in enumerate(order):
        z = MODELS.to_hmm(maneuver).sample(60, random_state=SEED + i)[0]
        for t, x in enumerate(z):
            step = dss.step(x)
            if t >= 15:  # the window has filled with this maneuver
                hits.setdefault(maneuver, []).append(step.estimate == maneuver)
    accuracy = {m: float(np.mean(v)) for m, v in hits.items()}
    print(mode, {m: round(a, 2) for m, a in accuracy.items()})
    assert min(accuracy.values()) > 0.8


def test_reset_mode_rescores_the_last_k_frames_after_a_graft() -> None:
    """rescore_frames=k: after the reset the scored sequence is the last k frames (hmmlearn check)."""
    k = 6
    dss = Dss(MODELS, mode="reset", initial_members=("Straight", "Stop"), rescore_frames=k)
    z = MODELS.to_hmm("Stop").sample(20, random_state=SEED)[0]
    for x in z:
        dss.step(x)
    events = dss.configure(("Straight", "Stop", "LeftTurn"), 5, 20, {"rc": "Road"}, {"rc": "Intersection"})
    assert [e.kind for e in events] == ["graft", "reset"] and f"last {k} frames" in events[-1].detail
    for maneuver, ll in dss.loglik().items():
        assert ll == pytest.approx(float(MODELS.to_hmm(maneuver).score(z[-k:])), abs=1e-6)


@pytest.mark.parametrize("mode", ["reset", "carry"])
def test_a_non_finite_frame_is_skipped_without_poisoning_the_recursions(mode: str) -> None:
    z = MODELS.to_hmm("Stop").sample(12, random_state=SEED)[0]
    clean = Dss(MODELS, mode=mode, window_frames=5)  # type: ignore[arg-type]
    dirty = Dss(MODELS, mode=mode, window_frames=5)  # type: ignore[arg-type]
    for t, x in enumerate(z):
        expected = clean.step(x)
        if t == 6:
            bad = x.copy()
            bad[1] = np.nan
            held = dirty.step(bad)
            assert all(math.isfinite(v) for v in held.loglik.values())
        assert dirty.step(x) == expected


def _maneuver_sequence(frames_each: int = 40) -> np.ndarray:
    order = ["Straight", "Stop", "Straight", "LeftTurn", "Straight", "LeftLaneChange", "Straight"]
    return np.vstack([MODELS.to_hmm(m).sample(frames_each, random_state=SEED + i)[0]
                      for i, m in enumerate(order)])


@pytest.mark.parametrize("margin", [0.0, 2.0, 6.0])
def test_carry_estimate_switches_only_past_the_margin(margin: float) -> None:
    dss = Dss(MODELS, mode="carry", window_frames=10, switch_margin=margin)
    estimate = dss.estimate
    switches = 0
    for x in _maneuver_sequence():
        step = dss.step(x)
        log_post = dss.log_posterior()
        best = max(log_post, key=log_post.get)  # type: ignore[arg-type]
        needed = CARRY_ENTRY_MARGINS.get(best, margin)  # Straight takes over at once
        if step.estimate != estimate:
            switches += 1
            assert step.estimate == best
            assert log_post[best] - log_post[estimate] > needed
        else:
            assert log_post[best] - log_post[estimate] <= needed + 1e-9
        estimate = step.estimate
    assert switches >= 6  # it still follows the maneuvers


def test_margin_zero_and_unit_evidence_give_the_posterior_argmax_and_fewer_switches_with_margin() -> None:
    z = _maneuver_sequence()
    plain = Dss(MODELS, mode="carry", window_frames=10, evidence_scale=1.0, switch_margin=0.0)
    damped = Dss(MODELS, mode="carry", window_frames=10, evidence_scale=1.0, switch_margin=4.0)
    changes = {"plain": 0, "damped": 0}
    last = {"plain": STRAIGHT, "damped": STRAIGHT}
    for x in z:
        for name, dss in (("plain", plain), ("damped", damped)):
            step = dss.step(x)
            changes[name] += step.estimate != last[name]
            last[name] = step.estimate
        log_post = plain.log_posterior()
        assert last["plain"] == max(log_post, key=log_post.get)  # type: ignore[arg-type]
    assert changes["damped"] <= changes["plain"]


def test_evidence_scale_weights_the_one_frame_evidence() -> None:
    """One carry step by hand: log P(m_t) = log(P(m_t-1) T) + scale * increment - norm."""
    scale = 0.37
    dss = Dss(MODELS, mode="carry", window_frames=5, evidence_scale=scale, switch_margin=0.0)
    z = MODELS.to_hmm("LeftTurn").sample(12, random_state=SEED)[0]
    for x in z[:-1]:
        dss.step(x)
    prior = np.exp(np.array(list(dss.log_posterior().values())))
    dss.step(z[-1])
    members = dss.members
    trans = MODELS.fsm.frame_transition_matrix(members)  # type: ignore[union-attr]
    increment = dss._bank.increment[[dss._bank.maneuvers.index(m) for m in members]]
    expected = np.log(prior @ trans) + scale * increment
    expected -= np.logaddexp.reduce(expected)
    assert np.allclose(list(dss.log_posterior().values()), expected, atol=1e-9)


def test_carry_parameters_are_validated() -> None:
    for kwargs in ({"duration_scale": 0.0}, {"evidence_scale": -1.0}, {"switch_margin": -0.5}):
        with pytest.raises(EstimatorError, match="carry-mode parameters"):
            Dss(MODELS, mode="carry", **kwargs)  # type: ignore[arg-type]


def test_entry_margins_set_the_margin_per_maneuver_entered() -> None:
    margins = {"Stop": 9.0, "LeftLaneChange": 1.0}
    dss = Dss(MODELS, mode="carry", window_frames=10, switch_margin=4.0, entry_margins=margins)
    estimate = dss.estimate
    entered = set()
    for x in _maneuver_sequence():
        step = dss.step(x)
        log_post = dss.log_posterior()
        best = max(log_post, key=log_post.get)  # type: ignore[arg-type]
        needed = {**CARRY_ENTRY_MARGINS, **margins}.get(best, 4.0)
        if step.estimate != estimate:
            entered.add(step.estimate)
            assert step.estimate == best
            assert log_post[best] - log_post[estimate] > needed
        else:
            assert log_post[best] - log_post[estimate] <= needed + 1e-9
        estimate = step.estimate
    assert {"Stop", "LeftLaneChange"} <= entered  # both still entered, each past its own margin


def test_straight_is_entered_without_a_margin_unless_one_is_named() -> None:
    """The shipped default (CARRY_ENTRY_MARGINS): leaving a maneuver for Straight needs no lead,
    so a turn's or a stop's estimate does not outlast the evidence; naming Straight restores it."""
    assert Dss(MODELS, mode="carry").entry_margins == {STRAIGHT: 0.0}
    named = Dss(MODELS, mode="carry", entry_margins={"Stop": 9.0})
    assert named.entry_margins == {STRAIGHT: 0.0, "Stop": 9.0}
    held = Dss(MODELS, mode="carry", window_frames=10, switch_margin=6.0, entry_margins={STRAIGHT: 6.0})
    free = Dss(MODELS, mode="carry", window_frames=10, switch_margin=6.0)
    back_to_straight = {"held": [], "free": []}
    for t, x in enumerate(_maneuver_sequence()):
        for name, dss in (("held", held), ("free", free)):
            before = dss.estimate
            if dss.step(x).estimate == STRAIGHT != before:
                back_to_straight[name].append(t)
    # the same maneuvers are left, each at the same frame or earlier without the margin
    assert len(back_to_straight["free"]) >= 3
    assert len(back_to_straight["free"]) >= len(back_to_straight["held"])
    pairs = list(zip(back_to_straight["free"], back_to_straight["held"], strict=False))
    assert all(f <= h for f, h in pairs) and any(f < h for f, h in pairs)


def test_entry_margins_are_validated() -> None:
    for margins in ({"Stop": -1.0}, {"Walking": 2.0}):
        with pytest.raises(EstimatorError, match="entry_margins"):
            Dss(MODELS, mode="carry", entry_margins=margins)
