"""RoadMap on the bundled real OSM extracts (© OpenStreetMap contributors, ODbL) and small XML files."""

from __future__ import annotations

import math
import time
from collections import defaultdict
from pathlib import Path

import pytest

from geo.errors import MapError
from geo.osm_map import RoadMap

RECORDINGS = Path(__file__).resolve().parents[1] / "recordings"
HELSINKI = RECORDINGS / "helsinki_centre.osm.pbf"
E18 = RECORDINGS / "e18_interchange.osm.pbf"

# Chosen by hand from the extracts (node coordinates printed from the data, names from its tags).
HELSINKI_CROSSINGS = [
    ((60.1651349, 24.9393442), {"Annankatu", "Bulevardi"}),
    ((60.1653511, 24.9355842), {"Fredrikinkatu", "Lönnrotinkatu"}),
    ((60.1678754, 24.9510620), {"Pohjoisesplanadi", "Unioninkatu"}),
    ((60.1669677, 24.9402481), {"Lönnrotinkatu", "Yrjönkatu"}),
    ((60.1698747, 24.9387388), {"Kaivokatu", "Mannerheimintie"}),
]
E18_CROSSINGS = [
    ((60.5201658, 26.9521342), {"Muuralankuja", "Tapiontie"}),
    ((60.5357914, 26.9508297), {"Hiidenkirnuntie", "Lautakatontie"}),
]


def metres(lat1: float, lon1: float, lat2: float, lon2: float) -> float:
    dy = math.radians(lat2 - lat1) * 6_371_000
    dx = math.radians(lon2 - lon1) * 6_371_000 * math.cos(math.radians(lat1))
    return math.hypot(dx, dy)


@pytest.fixture(scope="module")
def helsinki() -> RoadMap:
    return RoadMap.load(HELSINKI)


@pytest.fixture(scope="module")
def e18() -> RoadMap:
    return RoadMap.load(E18)


def test_bundled_extracts_load_fast() -> None:
    for path in (HELSINKI, E18):
        start = time.perf_counter()
        road_map = RoadMap.load(path)
        assert time.perf_counter() - start < 2.0
        assert road_map.ways and road_map.intersections
        for way in road_map.ways:
            assert len(way.lat) == len(way.lon) == len(way.node_ids) >= 2
            assert road_map.bounds.contains(float(way.lat[0]), float(way.lon[0]))


def test_way_attributes(helsinki: RoadMap, e18: RoadMap) -> None:
    types = {w.highway for w in helsinki.ways}
    assert {"primary", "secondary", "residential", "service"} <= types
    assert not types & {"motorway", "motorway_link"}
    assert any(w.lanes == 2 for w in helsinki.ways)
    motorways = [w for w in e18.ways if w.highway == "motorway"]
    assert motorways and all(w.oneway for w in motorways)  # implied by highway=motorway
    assert {w.ref for w in motorways} == {"7;15"}
    # 11 links in the file; one (2 nodes) reaches outside the extract and keeps < 2 nodes.
    assert len({w.id for w in e18.ways if w.highway == "motorway_link"}) == 10


@pytest.mark.parametrize(("path", "crossings"), [(HELSINKI, HELSINKI_CROSSINGS), (E18, E18_CROSSINGS)])
def test_hand_picked_intersections_found(path: Path, crossings: list) -> None:
    road_map = RoadMap.load(path)
    for (lat, lon), names in crossings:
        nearest = min(road_map.intersections, key=lambda i: metres(lat, lon, i.lat, i.lon))
        assert metres(lat, lon, nearest.lat, nearest.lon) < 3.0
        assert names <= set(nearest.names)
        assert nearest.kind == "urban" and nearest.degree >= 3


def test_intersection_definition_holds(helsinki: RoadMap) -> None:
    degree: dict[int, int] = defaultdict(int)
    types: dict[int, set[str]] = defaultdict(set)
    for way in helsinki.ways:
        last = len(way.node_ids) - 1
        for i, node in enumerate(way.node_ids.tolist()):
            degree[node] += (i > 0) + (i < last)
            types[node].add(way.highway)
    expected = {n for n, d in degree.items() if d >= 3 and types[n] != {"service"}}
    assert {i.id for i in helsinki.intersections} == expected
    # Road continuations (degree 2, e.g. a way split where its tags change) are not intersections.
    assert any(d == 2 for d in degree.values())
    assert all(degree[i.id] == i.degree for i in helsinki.intersections)
    assert any(i.minor for i in helsinki.intersections)  # driveway / car-park entrances are marked


def test_dual_carriageway_nodes_form_one_junction(helsinki: RoadMap) -> None:
    # Kaivokatu x Mannerheimintie x Simonkatu: two nodes 5 m apart on the carriageways.
    a = helsinki.intersection_by_id(313959319)
    b = helsinki.intersection_by_id(313959329)
    assert metres(a.lat, a.lon, b.lat, b.lon) < 20
    assert a.junction_id == b.junction_id
    far = helsinki.intersection_by_id(25291565)  # Annankatu x Bulevardi, elsewhere
    assert far.junction_id != a.junction_id


def test_motorway_junctions_are_merges_not_urban(e18: RoadMap) -> None:
    kinds = {i.id: i.kind for i in e18.intersections}
    # Link 33042891 joining motorway 37952515 (E18 / 7;15) at 60.5251961, 26.9525078.
    assert kinds[372554142] == "merge"
    assert sum(k == "merge" for k in kinds.values()) >= 4
    # Link 39699603 branching into link 237396104: within the interchange, no carriageway.
    assert kinds[476002889] == "interchange"
    # A ramp's terminal on the local road (link meets Tapiontie / Tikankatu) is an urban junction.
    assert kinds[372554346] == "urban"
    for inter in e18.intersections:
        if inter.kind != "urban":
            assert set(inter.way_types) <= {"motorway", "motorway_link"}


def _write_osm(
    path: Path, nodes: dict[int, tuple[float, float]], ways: list[tuple[int, list[int], dict]]
) -> Path:
    lines = ["<?xml version='1.0' encoding='UTF-8'?>", '<osm version="0.6" generator="test">']
    lines += [f'<node id="{n}" version="1" lat="{lat}" lon="{lon}"/>' for n, (lat, lon) in nodes.items()]
    for way_id, refs, tags in ways:
        lines.append(f'<way id="{way_id}" version="1">')
        lines += [f'<nd ref="{r}"/>' for r in refs]
        lines += [f'<tag k="{k}" v="{v}"/>' for k, v in tags.items()]
        lines.append("</way>")
    lines.append("</osm>")
    path.write_text("\n".join(lines), encoding="utf-8")
    return path


def test_xml_oneway_reversed_and_cut_ways_split(tmp_path: Path) -> None:
    nodes = {i: (60.0 + i * 1e-4, 25.0) for i in range(1, 6)}
    path = _write_osm(
        tmp_path / "small.osm",
        nodes,
        [
            (10, [1, 2, 3], {"highway": "residential", "oneway": "-1", "name": "A", "lanes": "2"}),
            (11, [3, 4, 99, 5, 1], {"highway": "service"}),  # node 99 is outside the extract
            (12, [1, 5], {"highway": "footway"}),  # not drivable
        ],
    )
    road_map = RoadMap.load(path)
    by_id = defaultdict(list)
    for way in road_map.ways:
        by_id[way.id].append(way)
    assert set(by_id) == {10, 11}
    assert by_id[10][0].node_ids.tolist() == [3, 2, 1] and by_id[10][0].oneway and by_id[10][0].lanes == 2
    assert [w.node_ids.tolist() for w in by_id[11]] == [[3, 4], [5, 1]]
    assert [w.part for w in by_id[11]] == [0, 1]
    assert road_map.intersections == ()  # degrees: node 1 = 2, node 3 = 2


def test_errors_name_the_file(tmp_path: Path) -> None:
    with pytest.raises(MapError, match=r"missing\.osm\.pbf"):
        RoadMap.load(tmp_path / "missing.osm.pbf")
    garbage = tmp_path / "garbage.osm.pbf"
    garbage.write_bytes(b"\x00\x01 not a pbf at all" * 10)
    with pytest.raises(MapError, match=r"garbage\.osm\.pbf"):
        RoadMap.load(garbage)
    paths_only = _write_osm(
        tmp_path / "paths.osm", {1: (60.0, 25.0), 2: (60.001, 25.0)}, [(1, [1, 2], {"highway": "footway"})]
    )
    with pytest.raises(MapError, match=r"paths\.osm: no drivable roads"):
        RoadMap.load(paths_only)
