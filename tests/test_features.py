"""The HMM feature vector on simulated drives: finite, named with units, causal, and meaningful."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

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


# ---- feature set 2: map-relative features, selection by name, blocks -----------------------------

RECORDINGS = Path(__file__).resolve().parents[1] / "recordings"


def test_models_of_feature_set_1_select_their_features_and_unknown_names_fail() -> None:
    from estimator.errors import ModelFileError
    from estimator.features import FEATURE_SET_1, MAP_FEATURES

    assert FEATURE_SET_VERSION == "css-features/3"
    full = FeatureExtractor()
    first = len(FEATURE_SET_1)
    assert full.names[:first] == FEATURE_SET_1 and full.names[first:] == MAP_FEATURES
    old = FeatureExtractor(names=FEATURE_SET_1)
    assert old.names == FEATURE_SET_1 and not old.uses_map
    reordered = FeatureExtractor(names=("brake", "junction_ahead"))
    assert reordered.units == ("1", "m")
    with pytest.raises(ModelFileError, match="tyre_pressure"):
        FeatureExtractor(names=("speed", "tyre_pressure"))


@pytest.fixture(scope="module")
def highway_frames() -> tuple[list, list, list]:
    """The bundled short highway drive through the replay's aligner and CSS filter, with the RC
    of the map beside it: (observations, CSS states, per-frame RC decisions)."""
    from estimator.css import CssFilter
    from geo.osm_map import RoadMap
    from geo.rcs import RoadwayClassifier
    from replay.align import Aligner
    from replay.can import CanDecoder
    from replay.sources import open_drive

    observations, states, decisions = [], [], []
    with open_drive(RECORDINGS / "short_highway.mcap") as drive:
        aligner = Aligner(CanDecoder.from_files())
        css_filter = CssFilter()
        classifier = None
        for bundle in aligner.frames(drive.records()):
            obs = bundle.observation
            css = css_filter.step(obs, aligner.projection)
            if classifier is None and aligner.projection is not None:
                classifier = RoadwayClassifier(RoadMap.load(RECORDINGS / "e18_interchange.osm.pbf"),
                                               aligner.projection)
            ok = classifier is not None and css.initialised and math.isfinite(css.x)
            decisions.append(classifier.update(css.t_ns, css.x, css.y, css.heading) if ok else None)
            observations.append(obs)
            states.append(css)
    return observations, states, decisions


def _observation_block(observations: list) -> object:
    from estimator.observation import SIGNAL_NAMES, GpsBlock, ObservationBlock

    s = len(SIGNAL_NAMES)
    return ObservationBlock(
        np.array([o.index for o in observations]), np.array([o.t_ns for o in observations]),
        np.array([[o.signals.get(n, math.nan) for n in SIGNAL_NAMES] for o in observations]).reshape(-1, s),
        np.array([[o.ages_s.get(n, math.inf) for n in SIGNAL_NAMES] for o in observations]).reshape(-1, s),
        GpsBlock.empty(len(observations)),
    )


@pytest.mark.parametrize("size", [1, 7, 600])
def test_extract_block_equals_step_frame_by_frame(highway_frames: tuple[list, list, list], size: int) -> None:
    from estimator.observation import CssBlock
    from geo.rcs import RoadBlock

    observations, states, decisions = highway_frames
    assert sum(d is None for d in decisions) >= 1 and sum(d is not None for d in decisions) > 500
    reference = FeatureExtractor()
    frames = zip(observations, states, decisions, strict=True)
    expected = np.array([reference.step(o, s, d) for o, s, d in frames])
    blocked = FeatureExtractor()
    parts = []
    for start in range(0, len(observations), size):
        sl = slice(start, start + size)
        held = [d.state if d is not None else "Unknown" for d in decisions[sl]]
        road = RoadBlock.from_decisions(decisions[sl], held)
        obs = _observation_block(observations[sl])
        parts.append(blocked.extract_block(obs, CssBlock.from_states(states[sl]), road))
    got = np.vstack(parts)
    assert got.shape == expected.shape
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-12)
    # the map features moved: the drive has an on-ramp, a motorway and an off-ramp
    assert np.ptp(column(expected, "merge_ahead")) > 100 and np.ptp(column(expected, "junction_ahead")) > 100
    assert set(column(expected, "on_ramp_link")) == {0.0, 1.0}  # on a link and off it
    # without a road (no map) the block path equals the per-frame path as well
    plain = FeatureExtractor()
    no_map = np.array([plain.step(o, s) for o, s in zip(observations, states, strict=True)])
    all_obs = _observation_block(observations)
    again = FeatureExtractor().extract_block(all_obs, CssBlock.from_states(states), None)
    np.testing.assert_allclose(again, no_map, rtol=1e-12, atol=1e-12)


def test_map_features_are_the_road_decisions_values(highway_frames: tuple[list, list, list]) -> None:
    from estimator.features import JUNCTION_CAP_M, RAMP_CAP_M

    observations, states, decisions = highway_frames
    extractor = FeatureExtractor()
    for o, s, d in zip(observations, states, decisions, strict=True):
        v = dict(zip(extractor.names, extractor.step(o, s, d), strict=True))
        if d is None or d.way_id is None:
            assert v["junction_ahead"] == JUNCTION_CAP_M and v["road_heading_rel"] == 0.0
            continue
        assert v["road_heading_rel"] == pytest.approx(math.degrees(d.heading_rel_rad))
        assert v["road_curvature"] == pytest.approx(1000.0 * d.curvature_ahead)
        assert v["junction_ahead"] == pytest.approx(min(d.junction_ahead_m, JUNCTION_CAP_M))
        assert v["merge_ahead"] == pytest.approx(min(d.merge_ahead_m, RAMP_CAP_M))
        on_link = d.state in ("OnRamp", "OffRamp") and d.way_type in ("motorway_link", "trunk_link")
        assert v["on_ramp_link"] == float(on_link)
    # both ramps' links, and the motorway around them in a ramp state (before the diverge, after
    # the merge) where the car is not on a link
    ramp_states = [(d.state, d.way_type) for d in decisions if d is not None and d.way_id is not None]
    assert {("OnRamp", "motorway_link"), ("OffRamp", "motorway_link")} <= set(ramp_states)
    assert any(state in ("OnRamp", "OffRamp") and way == "motorway" for state, way in ramp_states)


def test_a_model_file_of_feature_set_1_still_loads_and_runs_the_replay(tmp_path: Path) -> None:
    """A first-release model (14 features, no map-relative ones) drives the real pipeline."""
    from estimator.dss_config import DssConfiguration
    from estimator.features import FEATURE_SET_1
    from estimator.models import MetastateModels
    from estimator.training import TrainingConfig, train_metastates
    from replay.can import CanDecoder
    from replay.pipeline import DrivePipeline
    from replay.setup import EstimatorSetup, map_source
    from replay.sources import open_drive

    rng = np.random.default_rng(SEED)
    units = tuple(FeatureExtractor().units[: len(FEATURE_SET_1)])
    f = len(FEATURE_SET_1)
    segments = {m: [rng.normal(size=(20, f)) for _ in range(6)] for m in ("Straight", "Stop")}
    path = tmp_path / "set1.npz"
    train_metastates(segments, FEATURE_SET_1, units, TrainingConfig(n_mix=1, n_iter=3, restarts=1)).save(path)
    models = MetastateModels.load(path)
    settings = EstimatorSetup(CanDecoder.from_files(), models, DssConfiguration.load())  # window 3 s
    drive_path = RECORDINGS / "short_city.mcap"
    with open_drive(drive_path) as drive:
        results = list(DrivePipeline(drive, settings, road_map=map_source(None, drive_path)).frames())
    assert len(results) > 100 and all(r.features.shape == (14,) for r in results)
    assert results[0].feature_names == FEATURE_SET_1
    assert {r.dss.estimate for r in results} <= {"Straight", "Stop"}
    assert any(r.rc is not None and r.rc.state == "Intersection" for r in results)
