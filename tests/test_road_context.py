"""Ramp direction, the motorway zones and the map-relative quantities on hand-made maps.

The maps are real OSM XML files (``conftest.write_hand_map``) read by the real reader; positions
are in the local metres the map was drawn in, so every expected value is computed by hand.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import HAND_MAP_ORIGIN, write_hand_map

from estimator.dss_config import DssConfiguration
from geo.osm_map import RoadMap
from geo.projection import LocalProjection
from geo.rcs import RcsConfig, RoadBlock, RoadwayClassifier

MOTORWAY = {"highway": "motorway", "oneway": "yes", "name": "Test motorway"}
LINK = {"highway": "motorway_link", "oneway": "yes"}
LOCAL = {"highway": "secondary", "name": "Local road"}


@pytest.fixture(scope="module")
def interchange(tmp_path_factory: pytest.TempPathFactory) -> RoadwayClassifier:
    """One eastbound motorway (y = 0, x 0..3000 m) with an off-ramp leaving at x = 1000 and an
    on-ramp joining at x = 2000; the ramps end at a local road 150 m south (terminal junctions)."""
    nodes = {
        1: (0.0, 0.0), 2: (1000.0, 0.0), 3: (2000.0, 0.0), 4: (3000.0, 0.0),  # motorway
        10: (1150.0, -80.0), 11: (1300.0, -150.0),  # off-ramp to the terminal 11
        12: (1850.0, -80.0), 13: (1700.0, -150.0),  # on-ramp from the terminal 13
        20: (1000.0, -150.0), 21: (2000.0, -150.0), 22: (1300.0, -400.0), 23: (1700.0, -400.0),
    }  # fmt: skip
    ways = [
        (100, [1, 2], MOTORWAY), (101, [2, 3], MOTORWAY), (102, [3, 4], MOTORWAY),
        (200, [2, 10, 11], LINK),  # off-ramp (its direction of travel: from the motorway)
        (201, [13, 12, 3], LINK),  # on-ramp (towards the motorway)
        (300, [20, 11, 13, 21], LOCAL), (301, [11, 22], LOCAL), (302, [13, 23], LOCAL),
    ]  # fmt: skip
    path = write_hand_map(tmp_path_factory.mktemp("maps") / "interchange.osm", nodes, ways)
    return RoadwayClassifier(RoadMap.load(path), LocalProjection(*HAND_MAP_ORIGIN))


def _at(rc: RoadwayClassifier, x: float, y: float, heading_deg: float):
    decision = rc.update(0, x, y, math.radians(heading_deg))
    rc.reset()
    return decision


def _feature(decision: object, name: str) -> float:
    """The feature *name* of a stationary frame with this RC decision (the real extractor)."""
    from estimator.css import CssState
    from estimator.features import FeatureExtractor
    from estimator.observation import Observation

    extractor = FeatureExtractor(names=(name,))
    obs = Observation(index=0, t_ns=0, signals={}, ages_s={})
    css = CssState(0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, {})
    return float(extractor.step(obs, css, decision)[0])


def test_one_interchange_gives_the_right_rc_dss_sets_and_basis(interchange: RoadwayClassifier) -> None:
    dss = DssConfiguration.load()
    off_heading = math.degrees(math.atan2(-80.0, 150.0))  # along the off-ramp's first segment
    on_heading = math.degrees(math.atan2(80.0, 150.0))  # along the on-ramp's last segment
    cases = [
        # (x, y, heading, state, way id, ramp way id, words the basis must hold)
        (1075.0, -40.0, off_heading, "OffRamp", 200, 200, ("motorway_link 200", "leaves the highway")),
        (1925.0, -40.0, on_heading, "OnRamp", 201, 201, ("motorway_link 201", "leads onto the highway")),
        (800.0, 1.0, 0.0, "OffRamp", 100, 200, ("motorway 100", "200 m before diverge node 2")),
        (2100.0, 1.0, 0.0, "OnRamp", 102, 201, ("motorway 102", "100 m after merge node 3")),
        (300.0, 1.0, 0.0, "Highway", 100, None, ("motorway 100",)),  # 700 m before the diverge
        (2600.0, 1.0, 0.0, "Highway", 102, None, ("motorway 102",)),  # 600 m after the merge
        (1500.0, -151.0, 0.0, "Road", 300, None, ("secondary 300",)),  # between the terminals
    ]
    for x, y, heading, state, way, ramp_way, words in cases:
        d = _at(interchange, x, y, heading)
        assert (d.state, d.way_id, d.ramp_way_id) == (state, way, ramp_way), (x, y, d)
        for word in words:
            assert word in d.basis, (d.basis, word)
        # on_ramp_link: 1 on the two links only, 0 on the motorway in a ramp state and elsewhere
        assert _feature(d, "on_ramp_link") == (1.0 if way in (200, 201) else 0.0), (x, y, d)
        members = dss.members_for(d.state)
        if state == "OnRamp":
            assert "EnterHighway" in members and "ExitHighway" not in members
        elif state == "OffRamp":
            assert "ExitHighway" in members and "EnterHighway" not in members
        else:
            assert not {"EnterHighway", "ExitHighway"} & set(members)
    # The diverge zone is configurable: 150 m leaves 200 m before the diverge on the Highway.
    short = RoadwayClassifier(interchange.road_map, interchange.projection, RcsConfig(diverge_zone_m=150.0))
    assert short.update(0, 800.0, 1.0, 0.0).state == "Highway"
    # The off-ramp's terminal junction (node 11): still OffRamp on the link 10 m before it.
    ux, uy = 150.0 / math.hypot(150.0, 70.0), -70.0 / math.hypot(150.0, 70.0)
    end = _at(interchange, 1300.0 - 10 * ux, -150.0 - 10 * uy, math.degrees(math.atan2(uy, ux)))
    assert end.state == "OffRamp" and end.intersection_id == 11


@pytest.fixture(scope="module")
def bend(tmp_path_factory: pytest.TempPathFactory) -> RoadwayClassifier:
    """A two-way road: 300 m straight east, then a left arc of radius 100 m (90 deg, 5 deg
    chords), ending at a T junction (node 99) with two side roads."""
    nodes = {1: (0.0, 0.0), 2: (300.0, 0.0)}
    arc = list(range(3, 3 + 18))
    for k, nid in enumerate(arc, start=1):
        theta = math.radians(5.0 * k)
        nodes[nid] = (300.0 + 100.0 * math.sin(theta), 100.0 - 100.0 * math.cos(theta))
    nodes[99] = nodes.pop(arc[-1])  # the arc's end (400, 100) is the junction
    nodes[50], nodes[51] = (300.0, 100.0), (500.0, 100.0)
    road = [1, 2, *arc[:-1], 99]
    side = {"highway": "residential"}
    ways = [(1, road, LOCAL), (2, [50, 99], side), (3, [99, 51], side)]
    path = write_hand_map(tmp_path_factory.mktemp("maps") / "bend.osm", nodes, ways)
    return RoadwayClassifier(RoadMap.load(path), LocalProjection(*HAND_MAP_ORIGIN))


def test_map_relative_quantities_match_hand_computed_values(bend: RoadwayClassifier) -> None:
    arc_length = 100.0 * math.pi / 2  # the chords are 0.03 % shorter: 17 x 2 x 100 sin(2.5 deg)
    chords = 18 * 2 * 100.0 * math.sin(math.radians(2.5))
    # 100 m along the straight, 2 m to the left of it, heading 5 deg left of the road
    d = _at(bend, 100.0, 2.0, 5.0)
    assert d.state == "Road" and d.way_id == 1
    assert d.junction_ahead_m == pytest.approx(200.0 + chords, abs=0.01)
    assert chords == pytest.approx(arc_length, rel=1e-3)
    assert math.degrees(d.heading_rel_rad) == pytest.approx(5.0, abs=1e-3)  # map drawn via lat/lon
    assert d.lateral_offset_m == pytest.approx(2.0, abs=1e-3)
    assert d.curvature_ahead == pytest.approx(0.0, abs=1e-6)  # 30 m ahead is still straight
    # Driving the other way (west, two-way road), 1 m to the north is 1 m to the right; nothing ahead.
    back = _at(bend, 100.0, 1.0, 180.0)
    assert back.lateral_offset_m == pytest.approx(-1.0, abs=1e-3)
    assert back.heading_rel_rad == pytest.approx(0.0, abs=1e-4)
    assert back.junction_ahead_m == math.inf
    # On the arc (45 deg into it): curvature 1/100 m to the left ahead, the right driving back.
    theta = math.radians(45.0)
    x, y = 300.0 + 100.0 * math.sin(theta), 100.0 - 100.0 * math.cos(theta)
    on_arc = _at(bend, x, y, 45.0)
    assert on_arc.curvature_ahead == pytest.approx(0.01, rel=0.15)  # 5 deg chords: steps of 0.087 rad
    assert on_arc.junction_ahead_m == pytest.approx(chords / 2, abs=1.0)
    assert _at(bend, x, y, 45.0 + 180.0).curvature_ahead == pytest.approx(-0.01, rel=0.15)
    # Before the bend the curvature ahead sees part of it (judged per <= 10 m map piece): between
    # the straight's 0 and the arc's 1/100 m.
    before = _at(bend, 280.0, 0.0, 0.0)
    assert 0.0 < before.curvature_ahead < 0.01


def test_update_many_equals_update_frame_by_frame(
    interchange: RoadwayClassifier, rng: np.random.Generator
) -> None:
    """Hysteresis, stickiness, dwell and frames without a position: blocks of 1, 7 and 600."""
    seg_a, seg_b, _ = interchange.indexed_segments()
    pieces = rng.integers(0, len(seg_a), size=60)
    points = np.vstack([seg_a[i] + (seg_b[i] - seg_a[i]) * f for i in pieces for f in np.linspace(0, 1, 25)])
    points += rng.normal(0.0, 3.0, points.shape)
    heading = rng.uniform(-math.pi, math.pi, len(points))
    points[rng.random(len(points)) < 0.05] = np.nan
    t_ns = np.arange(len(points), dtype=np.int64) * 100_000_000
    for config in (RcsConfig(), RcsConfig(min_dwell_s=0.4, hysteresis_band_m=20.0)):
        reference = RoadwayClassifier(interchange.road_map, interchange.projection, config)
        expected = [reference.update(int(t), x, y, h) if np.isfinite(x) and np.isfinite(y) else None
                    for t, (x, y), h in zip(t_ns, points, heading, strict=True)]
        assert len({d.state for d in expected if d is not None}) >= 4
        for size in (1, 7, 600):
            blocked = RoadwayClassifier(interchange.road_map, interchange.projection, config)
            got: list = []
            for start in range(0, len(points), size):
                sl = slice(start, start + size)
                block = blocked.update_many(t_ns[sl], points[sl, 0], points[sl, 1], heading[sl])
                assert isinstance(block, RoadBlock) and len(block) == len(t_ns[sl])
                got += [block.decision(i) for i in range(len(block))]
                held = [d.state if d is not None else None for d in got]
                assert all(s == (h or s) for s, h in zip(block.state, held[-len(block):], strict=True))
            assert got == expected, f"block size {size}"


def test_road_block_round_trips_decisions(interchange: RoadwayClassifier) -> None:
    d = _at(interchange, 800.0, 1.0, 0.0)
    block = RoadBlock.from_decisions([d, None], [d.state, d.state])
    assert block.decision(0) == d and block.decision(1) is None
    assert block.state.tolist() == ["OffRamp", "OffRamp"] and block.updated.tolist() == [True, False]
