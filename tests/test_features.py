"""The HMM feature vector on simulated drives: finite, named with units, causal, and meaningful."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from kinematics import SimulatedDrive, city_drive, simulate_drive

from estimator.css import CssFilter
from estimator.features import FEATURE_SET_VERSION, FeatureExtractor, signed_log
from estimator.observation import CANONICAL_SIGNALS, CssState

SEED = 20261213


def css_states(drive: SimulatedDrive) -> list[CssState]:
    f = CssFilter()
    return [f.step(obs, drive.projection) for obs in drive.observations]


@pytest.fixture(scope="module")
def city() -> tuple[SimulatedDrive, list[CssState], np.ndarray]:
    print(f"seed {SEED}")
    drive = simulate_drive(city_drive(), seed=SEED)
    states = css_states(drive)
    extractor = FeatureExtractor()
    features = np.array([extractor.step(o, s) for o, s in zip(drive.observations, states, strict=True)])
    return drive, states, features


def column(features: np.ndarray, name: str) -> np.ndarray:
    return features[:, FeatureExtractor().names.index(name)]


def segment_ends(drive: SimulatedDrive, kind: str) -> list[int]:
    """The last frame of each run of ``kind`` in the truth."""
    kinds = drive.truth.kind
    return [
        i for i in range(len(kinds)) if kinds[i] == kind and (i + 1 == len(kinds) or kinds[i + 1] != kind)
    ]


def test_names_units_and_version() -> None:
    extractor = FeatureExtractor()
    assert len(extractor.names) == len(extractor.units) == len(set(extractor.names))
    assert all(isinstance(u, str) and u for u in extractor.units)
    for name in ("speed", "yaw_rate", "steering_wheel_angle", "brake", "turn_left", "turn_right"):
        assert extractor.units[extractor.names.index(name)] == CANONICAL_SIGNALS[name]
    assert FEATURE_SET_VERSION


def test_features_are_finite_with_and_without_sensors(
    city: tuple[SimulatedDrive, list[CssState], np.ndarray],
) -> None:
    _, _, features = city
    assert features.shape == (len(city[0].observations), len(FeatureExtractor().names))
    assert features.dtype == np.float64 and np.isfinite(features).all()
    for can, gps in ((False, True), (True, False), (False, False)):
        drive = simulate_drive(city_drive()[:3], seed=SEED, can=can, gps=gps)
        batch = FeatureExtractor().extract_batch(drive.observations, css_states(drive))
        assert np.isfinite(batch).all(), (can, gps)
    # inf from a broken decoder does not leak through
    obs = replace(city[0].observations[50], signals={"speed": math.inf, "yaw_rate": -math.inf})
    assert np.isfinite(FeatureExtractor().step(obs, city[1][50])).all()


def test_stepping_equals_batch(city: tuple[SimulatedDrive, list[CssState], np.ndarray]) -> None:
    drive, states, features = city
    extractor = FeatureExtractor()
    extractor.step(drive.observations[0], states[0])  # history in this instance must not matter
    assert np.array_equal(extractor.extract_batch(drive.observations, states), features)
    extractor.reset()
    again = np.array([extractor.step(o, s) for o, s in zip(drive.observations, states, strict=True)])
    assert np.array_equal(again, features)
    with pytest.raises(ValueError, match="one CssState per observation"):
        extractor.extract_batch(drive.observations, states[:-1])


def test_heading_change_has_the_sign_of_the_turn(
    city: tuple[SimulatedDrive, list[CssState], np.ndarray],
) -> None:
    drive, _, features = city
    change = column(features, "heading_change")
    (left_end,) = segment_ends(drive, "turn")[:1]
    right_ends = segment_ends(drive, "turn")[1:]
    rights = [round(change[i]) for i in right_ends]
    print(f"heading change at turn ends: left {change[left_end]:.0f} deg, right {rights}")
    assert change[left_end] > 45.0
    assert all(change[i] < -45.0 for i in right_ends)
    straights = np.array([k == "straight" for k in drive.truth.kind])
    assert np.median(np.abs(change[straights])) < 5.0


def test_lateral_offset_has_the_sign_of_the_lane_change(
    city: tuple[SimulatedDrive, list[CssState], np.ndarray],
) -> None:
    drive, _, features = city
    offset = column(features, "lateral_offset")
    left_end, right_end = segment_ends(drive, "lane_change")
    print(
        f"lateral offset at lane-change ends: left {offset[left_end]:.1f} m, right {offset[right_end]:.1f} m"
    )
    assert offset[left_end] > 2.0 and offset[right_end] < -2.0


def test_blinker_time_bridges_flashes_and_saturates(
    city: tuple[SimulatedDrive, list[CssState], np.ndarray],
) -> None:
    _, _, features = city
    lamp = column(features, "turn_left")
    blinker = column(features, "blinker_left_time")
    on = np.flatnonzero(lamp > 0.5)
    first, last = on[0], on[0] + 30  # the first 3 s of the first signalled stretch (the lamp flashes)
    assert 0.0 < lamp[first:last].mean() < 1.0, "the lamp should flash"
    assert np.all(np.diff(blinker[first:last]) > 0.0), "time-on must keep growing through off phases"
    assert blinker.max() < 1.0 and blinker[0] == 0.0
    assert np.all(column(features, "blinker_right_time")[: on[0]] == 0.0)
    assert blinker[-1] == 0.0, "the time resets once the indicator has been off for the hold time"


def test_context_restarts_when_the_css_pose_jumps() -> None:
    """GPS arriving after dead reckoning moves the CSS into the drive's frame; no fake lane change."""
    drive = simulate_drive(city_drive()[:4], seed=SEED, gps_dropouts=[(0.0, 6.0)], initial_heading_deg=60.0)
    f = CssFilter()
    states = [f.step(o) for o in drive.observations]
    assert f.stats.resets == 1
    features = FeatureExtractor().extract_batch(drive.observations, states)
    x = np.array([s.x for s in states])
    y = np.array([s.y for s in states])
    step = np.nan_to_num(np.hypot(np.diff(x), np.diff(y)))
    jump = int(np.argmax(step)) + 1
    assert step[jump - 1] > 10.0
    # without the restart the offset would be the ~70 m jump; what remains is the filter settling
    # its freshly acquired heading (a 10 m chord of 2 m fixes) during the first second
    assert np.abs(column(features, "lateral_offset")[jump : jump + 10]).max() < 5.0
    assert np.abs(column(features, "heading_change")[jump : jump + 10]).max() < 30.0


def test_signed_log_is_odd_monotonic_and_linear_near_zero() -> None:
    xs = np.linspace(-200.0, 200.0, 401)
    ys = np.array([signed_log(x, 2.0) for x in xs])
    assert np.all(np.diff(ys) > 0.0)
    assert np.allclose(ys, -ys[::-1])
    assert signed_log(0.01, 2.0) == pytest.approx(0.005, rel=1e-2)


def test_invalid_windows_are_rejected() -> None:
    with pytest.raises(ValueError, match="rate_hz=0"):
        FeatureExtractor(rate_hz=0.0)
