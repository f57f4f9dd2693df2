"""RC(t) on the bundled real OSM extracts (© OpenStreetMap contributors, ODbL)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from geo.osm_map import RoadMap
from geo.projection import LocalProjection
from geo.rcs import RcsConfig, RoadwayClassifier

RECORDINGS = Path(__file__).resolve().parents[1] / "recordings"


@pytest.fixture(scope="module")
def helsinki() -> RoadwayClassifier:
    return RoadwayClassifier(
        RoadMap.load(RECORDINGS / "helsinki_centre.osm.pbf"), LocalProjection(60.17, 24.944)
    )


@pytest.fixture(scope="module")
def e18() -> RoadwayClassifier:
    return RoadwayClassifier(
        RoadMap.load(RECORDINGS / "e18_interchange.osm.pbf"), LocalProjection(60.53, 26.95)
    )


def local(rc: RoadwayClassifier, lat: float, lon: float) -> tuple[float, float]:
    return rc.projection.point_to_local(lat, lon)


def walk_from_node(
    rc: RoadwayClassifier, node_id: int, way_name: str, distance_m: float
) -> tuple[float, float, float]:
    """(x, y, heading) *distance_m* along the named way from *node_id*, heading towards the node."""
    for way in rc.road_map.ways:
        ids = way.node_ids.tolist()
        if way.name != way_name or node_id not in ids:
            continue
        x, y = rc.projection.to_local(way.lat, way.lon)
        i = ids.index(node_id)
        if i + 1 == len(ids):  # walk the way backwards from its last node
            x, y, i = x[::-1], y[::-1], 0
        px, py = x[i:], y[i:]
        run = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(px), np.diff(py)))])
        assert run[-1] >= distance_m, "the way must be long enough for this test"
        k = int(np.searchsorted(run, distance_m)) - 1
        k = max(0, min(k, len(px) - 2))
        f = (distance_m - run[k]) / (run[k + 1] - run[k])
        ux, uy = px[k + 1] - px[k], py[k + 1] - py[k]
        return px[k] + f * ux, py[k] + f * uy, math.atan2(-uy, -ux)
    raise AssertionError(f"no way {way_name!r} through node {node_id}")


def test_ten_metres_from_an_intersection_is_intersection(helsinki: RoadwayClassifier) -> None:
    # Annankatu x Bulevardi (node 25291565), 10 m out along Bulevardi.
    x, y, heading = walk_from_node(helsinki, 25291565, "Bulevardi", 10.0)
    decision = helsinki.update(0, x, y, heading)
    helsinki.reset()
    assert decision.state == "Intersection"
    assert decision.intersection_id == 25291565
    assert decision.intersection_distance_m == pytest.approx(10.0, abs=0.5)
    assert decision.way_name == "Bulevardi" and decision.way_type == "tertiary"


def test_far_down_a_straight_road_is_road(e18: RoadwayClassifier, helsinki: RoadwayClassifier) -> None:
    # Hurukselantie (secondary), a straight 197 m segment; the nearest intersection is 98 m away.
    x, y = local(e18, 60.5272169, 26.9419670)
    decision = e18.update(0, x, y, math.radians(111))
    e18.reset()
    assert (decision.state, decision.way_name, decision.intersection_id) == ("Road", "Hurukselantie", None)
    # Aleksanterinkatu in Helsinki, 120 m from the nearest junction node.
    out = helsinki.classify_many(*local(helsinki, 60.1690737, 24.9532246), np.radians(3.0))
    assert out["state"][0] == "Road"


def test_motorway_is_highway_and_heading_picks_the_carriageway(e18: RoadwayClassifier) -> None:
    # Mid-segment on the NE-bound E18 carriageway (way 37952515), heading 55 deg CCW from east.
    x, y = local(e18, 60.5328086, 26.9620940)
    decision = e18.update(0, x, y, math.radians(55))
    e18.reset()
    assert (decision.state, decision.way_id, decision.way_type) == ("Highway", 37952515, "motorway")
    # Halfway between the two carriageways (15.5 m apart here): the heading decides.
    ax, ay = local(e18, 60.5267209, 26.9544062)  # node on 37952515
    way_sw = next(w for w in e18.road_map.ways if w.id == 33042885)
    bx, by = e18.projection.to_local(way_sw.lat, way_sw.lon)
    nearest = int(np.argmin(np.hypot(bx - ax, by - ay)))
    mx, my = (ax + bx[nearest]) / 2, (ay + by[nearest]) / 2
    out = e18.classify_many([mx, mx], [my, my], np.radians([51.0, 231.0]))
    assert out["way_id"].tolist() == [37952515, 33042885]


def test_link_and_diverge_zone_are_off_ramp_and_the_merge_zone_on_ramp(e18: RoadwayClassifier) -> None:
    # Mid-link of motorway_link 39699618, which leaves motorway 37952515 at node 372554172.
    out = e18.classify_many(*local(e18, 60.5311174, 26.9610794), math.radians(52))
    assert (out["state"][0], out["way_id"][0]) == ("OffRamp", 39699618)
    decision = e18.update(0, *local(e18, 60.5311174, 26.9610794), math.radians(52))
    e18.reset()
    assert (decision.ramp_node_id, decision.ramp_way_id) == (372554172, 39699618)
    assert "39699618" in decision.basis and "leaves the highway" in decision.basis
    # On motorway 37952515, 40 m and 170 m (along the road) before that diverge: OffRamp.
    diverge = e18.road_map.intersection_by_id(372554172)
    mx, my = local(e18, diverge.lat, diverge.lon)
    way = next(w for w in e18.road_map.ways if w.id == 37952515)
    wx, wy = e18.projection.to_local(way.lat, way.lon)
    i = int(np.argmin(np.hypot(wx - mx, wy - my)))
    ux, uy = wx[i] - wx[i - 1], wy[i] - wy[i - 1]
    norm = math.hypot(ux, uy)
    heading = math.atan2(uy, ux)
    for before in (40.0, 170.0):
        near = e18.update(0, mx - ux / norm * before, my - uy / norm * before, heading)
        e18.reset()
        assert (near.state, near.way_id, near.ramp_node_id, near.ramp_way_id) == (
            "OffRamp", 37952515, 372554172, 39699618)
        assert near.diverge_ahead_m == pytest.approx(before, abs=0.5)
        assert "before diverge node 372554172" in near.basis
    # 290 m before it the car is 135 m past merge node 372554142 (link 33042891 joins): OnRamp
    # wins, the nearer node; with a 100 m merge zone it is OffRamp again (diverge zone 300 m).
    weave = e18.update(0, mx - ux / norm * 290, my - uy / norm * 290, heading)
    e18.reset()
    assert (weave.state, weave.ramp_node_id, weave.ramp_way_id) == ("OnRamp", 372554142, 33042891)
    assert weave.merge_behind_m == pytest.approx(134.8, abs=1.0)
    short = RoadwayClassifier(e18.road_map, e18.projection, RcsConfig(merge_zone_m=100.0))
    assert short.update(0, mx - ux / norm * 290, my - uy / norm * 290, heading).state == "OffRamp"
    # Past the diverge, far from any merge behind: Highway.
    past = e18.update(0, mx + ux / norm * 30, my + uy / norm * 30, heading)
    e18.reset()
    assert (past.state, past.ramp_node_id) == ("Highway", None)


def test_motorway_past_a_ramp_terminal_is_not_intersection(e18: RoadwayClassifier) -> None:
    # On the SW-bound carriageway 28.9 m from node 477826225 (a link meeting Hiidenkirnuntie):
    # within the radius, but the motorway is not one of that junction's ways.
    x, y = local(e18, 60.5318270, 26.9604414)
    decision = e18.update(0, x, y, math.radians(-122))
    e18.reset()
    assert (decision.state, decision.way_id) == ("Highway", 33042885)
    plain = RoadwayClassifier(e18.road_map, e18.projection, RcsConfig(highway_types=()))
    assert plain.update(0, x, y, math.radians(-122)).state == "Intersection"  # the rule is what decides


def test_far_from_every_road_or_no_position_is_unknown(helsinki: RoadwayClassifier) -> None:
    out = helsinki.classify_many([50_000.0, math.nan], [50_000.0, 0.0], [0.0, math.nan])
    assert out["state"].tolist() == ["Unknown", "Unknown"] and out["way_id"].tolist() == [-1, -1]


def _wobbling_approach(
    rc: RoadwayClassifier, rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray, float, np.ndarray]:
    """Along Bulevardi towards node 25291565: distance 40 m -> wobbling 28..33 m -> 0 -> back out."""
    x0, y0, heading = walk_from_node(rc, 25291565, "Bulevardi", 1.0)
    node_x, node_y = local(rc, *next((i.lat, i.lon) for i in rc.road_map.intersections if i.id == 25291565))
    ux, uy = x0 - node_x, y0 - node_y
    # In and out on every frame (2.1..2.9 m either side), so the raw RC flickers for certain.
    wobble = 30.5 + np.tile([2.5, -2.5], 20) + rng.uniform(-0.4, 0.4, size=40)
    distance = np.concatenate([np.linspace(40, 33, 8), wobble, np.linspace(28, 0, 20)])
    return node_x + ux * distance, node_y + uy * distance, heading, distance


def test_hysteresis_wobble_changes_rc_once(helsinki: RoadwayClassifier, rng: np.random.Generator) -> None:
    xs, ys, heading, distance = _wobbling_approach(helsinki, rng)
    raw = helsinki.classify_many(xs, ys, np.full(len(xs), heading))["state"]
    raw_changes = int(np.sum(raw[1:] != raw[:-1]))
    assert raw_changes >= 39  # without hysteresis the boundary flickers on every wobble
    helsinki.reset()
    decisions = [
        helsinki.update(k * 100_000_000, x, y, heading) for k, (x, y) in enumerate(zip(xs, ys, strict=True))
    ]
    helsinki.reset()
    assert sum(d.changed for d in decisions) == 1
    assert decisions[0].state == "Road" and decisions[-1].state == "Intersection"
    first = next(k for k, d in enumerate(decisions) if d.changed)
    assert distance[first] <= 30.5 < distance[first - 1]  # entered at the radius, not later
    # Leaving: beyond radius + band (35.5 m) it becomes Road again, and only then.
    out = [
        helsinki.update(0, node_x, node_y, heading) for node_x, node_y in zip(xs[::-1], ys[::-1], strict=True)
    ]
    helsinki.reset()
    leave = [k for k, d in enumerate(out) if d.changed]
    assert len(leave) == 1 and distance[::-1][leave[0]] > 35.5


def test_dwell_time_suppresses_short_excursions(
    helsinki: RoadwayClassifier, rng: np.random.Generator
) -> None:
    xs, ys, heading, distance = _wobbling_approach(helsinki, rng)
    rc = RoadwayClassifier(
        helsinki.road_map, helsinki.projection, RcsConfig(hysteresis_band_m=0.0, min_dwell_s=1.0)
    )
    states = [
        rc.update(k * 100_000_000, x, y, heading).state for k, (x, y) in enumerate(zip(xs, ys, strict=True))
    ]
    changes = [k for k in range(1, len(states)) if states[k] != states[k - 1]]
    assert len(changes) == 1
    inside = distance <= 30.5
    k = changes[0]
    assert inside[k - 10 : k + 1].all()  # the state changed after 1 s (10 frames) of being inside


def test_update_without_hysteresis_equals_classify_many(
    helsinki: RoadwayClassifier, rng: np.random.Generator
) -> None:
    starts, _, _ = helsinki.indexed_segments()
    seg = rng.integers(0, len(starts), 300)
    xy = starts[seg] + rng.normal(0, 6, (300, 2))
    heading = rng.uniform(-math.pi, math.pi, 300)
    batch = helsinki.classify_many(xy[:, 0], xy[:, 1], heading)
    rc = RoadwayClassifier(
        helsinki.road_map, helsinki.projection, RcsConfig(hysteresis_band_m=0.0, match_stickiness_m=0.0)
    )
    for k in range(300):
        decision = rc.update(k, xy[k, 0], xy[k, 1], heading[k])
        assert decision.state == batch["state"][k]
        assert (decision.way_id or -1) == batch["way_id"][k]
        assert (decision.intersection_id or -1) == batch["intersection_id"][k]
    assert {"Intersection", "Road"} <= set(batch["state"])


def test_tunnel_does_not_see_junctions_above(helsinki: RoadwayClassifier) -> None:
    road_map = helsinki.road_map
    ways_of_junction: dict[int, set[int]] = {}
    for inter in road_map.intersections:
        ways_of_junction.setdefault(inter.junction_id, set()).update(inter.way_ids)
    nx, ny = helsinki.projection.to_local(
        [i.lat for i in road_map.intersections], [i.lon for i in road_map.intersections]
    )
    checked = 0
    for way in (w for w in road_map.ways if w.tunnel and w.highway != "service"):
        x, y = helsinki.projection.to_local(way.lat, way.lon)
        mx, my = (x[:-1] + x[1:]) / 2, (y[:-1] + y[1:]) / 2
        out = helsinki.classify_many(mx, my, np.arctan2(np.diff(y), np.diff(x)))
        for k in range(len(mx)):
            if out["way_id"][k] != way.id:
                continue
            near = np.hypot(nx - mx[k], ny - my[k]) <= 30.5
            above = [
                i
                for i, hit in zip(road_map.intersections, near, strict=True)
                if hit and way.id not in ways_of_junction[i.junction_id]
            ]
            if above:
                checked += 1
                assert out["intersection_id"][k] not in {i.id for i in above}
    assert checked > 0  # the extract does have junctions above its tunnels


def test_config_validation() -> None:
    with pytest.raises(ValueError, match="intersection_radius_m"):
        RcsConfig(intersection_radius_m=0)
    with pytest.raises(ValueError, match="hysteresis_band_m"):
        RcsConfig(hysteresis_band_m=-1)


def test_a_link_at_its_terminal_junction_is_a_ramp_state(e18: RoadwayClassifier) -> None:
    """EnterHighway starts / ExitHighway ends on the link at its terminal: the ramp state wins there."""
    node = e18.road_map.intersection_by_id(477826225)  # a link meeting Hiidenkirnuntie
    link = next(w for w in e18.road_map.ways if w.id in node.way_ids and w.highway == "motorway_link")
    wx, wy = e18.projection.to_local(link.lat, link.lon)
    nx, ny = local(e18, node.lat, node.lon)
    i = int(np.argmin(np.hypot(wx - nx, wy - ny)))
    j = i + 1 if i + 1 < len(wx) else i - 1  # the neighbouring vertex along the link
    ux, uy = (wx[j] - wx[i], wy[j] - wy[i]) / np.hypot(wx[j] - wx[i], wy[j] - wy[i])
    x, y = nx + 12.0 * ux, ny + 12.0 * uy  # on the link, 12 m from the terminal node
    heading = math.atan2(uy, ux) if j > i else math.atan2(-uy, -ux)  # direction of travel
    decision = e18.update(0, x, y, heading)
    e18.reset()
    assert RcsConfig().link_beats_intersection
    assert decision.state in ("OnRamp", "OffRamp") and decision.way_id == link.id
    kind = e18.graph.ramp_kind(e18.road_map.ways.index(link), 1)
    assert kind is not None and decision.state == ("OnRamp" if kind[0] == "on" else "OffRamp")
    assert decision.intersection_distance_m < 30.5  # within the radius: the rule is what decides
    plain = RoadwayClassifier(e18.road_map, e18.projection, RcsConfig(link_beats_intersection=False))
    assert plain.update(0, x, y, heading).state == "Intersection"
