"""The SUMO drive simulator: drives read back, labels match SUMO's record, CAN decodes to the truth.

The ``sumo`` tests run one seeded short simulation (module fixture, a few seconds); the others use
the simulator's pieces on synthetic kinematics and need no SUMO run.
"""

from __future__ import annotations

import itertools
import random
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from replay.labels import load_labels
from replay.records import GpsFix
from replay.sources import open_drive
from sim.can_encoding import DEFAULT_DBC, load_dbc
from sim.drive import DriveOptions, DriveSummary, clock_base_ns, write_drive
from sim.gps_model import GpsErrorModel
from sim.kinematics import Kinematics, kinematics_from_trace, steering_wheel_deg
from sim.labels import STOP_MIN_S, STOP_SPEED, StepInterval, is_intersection, resolve
from sim.network import Network, build_network, resolve_map
from sim.run import EgoTrace, LaneChangeEvent, run_simulation
from sim.traffic import (
    LEFT_DIRECTIONS,
    RIGHT_DIRECTIONS,
    EgoRoute,
    RouteRequirements,
    choose_ego_routes,
    write_background_routes,
    write_ego_routes,
)
from sim.vehicle_signals import SensorNoise, can_frames

RECORDINGS = Path(__file__).resolve().parent.parent / "recordings"


@dataclass(frozen=True)
class SimulatedDrive:
    network: Network
    route: EgoRoute
    trace: EgoTrace
    changes: list[LaneChangeEvent]
    summary: DriveSummary
    t_base_ns: int


@pytest.fixture(scope="module")
def simulated(tmp_path_factory: pytest.TempPathFactory) -> SimulatedDrive:
    """One seeded ego through central Helsinki (about a kilometre, a few turns), with camera."""
    seed = 11
    work = tmp_path_factory.mktemp("sim")
    network = build_network(resolve_map("helsinki"), work / "cache")
    req = RouteRequirements(min_length_m=700.0, max_length_m=1100.0, min_junctions=5)
    (route,) = choose_ego_routes(network, 1, random.Random(seed), req, 30.0, 10.0)
    background = write_background_routes(network, work / "bg.rou.xml", seed, 400.0, 3.0, _types(work))
    egos = write_ego_routes([route], work / "ego.rou.xml")
    record = run_simulation(network, [background, egos], [route.vehicle_id], work, seed, 400.0)
    trace = record.traces[route.vehicle_id]
    changes = record.lane_changes.get(route.vehicle_id, [])
    base = clock_base_ns(seed)
    summary = write_drive(
        network, trace, changes, work / "drive", load_dbc(), np.random.default_rng(seed), base,
        DriveOptions(camera=True),
    )  # fmt: skip
    return SimulatedDrive(network, route, trace, changes, summary, base)


def _types(work: Path) -> Path:
    from sim.simulate import BACKGROUND_TYPES

    path = work / "types.add.xml"
    path.write_text(BACKGROUND_TYPES)
    return path


def _overlaps(labels: list[tuple[int, int, str]], t0: int, t1: int, names: set[str]) -> bool:
    return any(s < t1 and t0 < e and m in names for s, e, m in labels)


@pytest.mark.sumo
def test_simulated_drive_reads_back(simulated: SimulatedDrive) -> None:
    with open_drive(simulated.summary.drive_path) as drive:
        assert drive.streams["gps"] and drive.streams["can"] and drive.streams["camera"]
        kinds: dict[str, int] = {}
        for record in drive.records():
            kinds[type(record).__name__] = kinds.get(type(record).__name__, 0) + 1
        start, end = drive.start_ns, drive.end_ns
    duration_s = (end - start) / 1e9
    assert duration_s == pytest.approx(simulated.summary.duration_s, abs=0.2)
    assert kinds["GpsFix"] == pytest.approx(10 * duration_s, abs=2)  # 10 Hz
    assert kinds["CameraImage"] == pytest.approx(5 * duration_s, abs=2)  # 5 Hz
    labels = load_labels(simulated.summary.labels_path)
    assert labels.intervals, "a kilometre through Helsinki has maneuvers"
    for iv in labels.intervals:
        assert start <= iv.start_ns < iv.end_ns <= end


@pytest.mark.sumo
def test_labels_hold_every_turn_of_the_route(simulated: SimulatedDrive) -> None:
    """Each intersection passage SUMO's connection directions call a turn has a label of that turn."""
    net, trace = simulated.network.net, simulated.trace
    labels = [
        (iv.start_ns, iv.end_ns, iv.maneuver) for iv in load_labels(simulated.summary.labels_path).intervals
    ]
    t_ns = simulated.t_base_ns + np.round(trace.t_s * 1e9).astype(np.int64)
    edges = trace.edge
    checked = 0
    for passage in simulated.route.passages:
        conn = net.getEdge(passage.from_edge).getConnections(net.getEdge(passage.to_edge))[0]
        assert conn.getDirection() == passage.direction
        node = net.getEdge(passage.from_edge).getToNode()
        if not is_intersection(node) or passage.direction not in LEFT_DIRECTIONS | RIGHT_DIRECTIONS:
            continue
        # the steps between leaving from_edge and reaching to_edge are the junction crossing
        last_from = max(i for i, e in enumerate(edges) if e == passage.from_edge)
        first_to = min(i for i, e in enumerate(edges) if e == passage.to_edge)
        name = "LeftTurn" if passage.direction in LEFT_DIRECTIONS else "RightTurn"
        assert _overlaps(labels, int(t_ns[last_from]), int(t_ns[first_to]), {name, "Stop"}), (
            f"{name} at {node.getID()} ({trace.t_s[last_from]:.1f} s) is not labelled"
        )
        checked += 1
    assert checked >= 1, "the test route must contain at least one turn at an intersection"


@pytest.mark.sumo
def test_labels_hold_every_stop_and_lane_change(simulated: SimulatedDrive) -> None:
    trace = simulated.trace
    labels = [
        (iv.start_ns, iv.end_ns, iv.maneuver) for iv in load_labels(simulated.summary.labels_path).intervals
    ]
    t_ns = simulated.t_base_ns + np.round(trace.t_s * 1e9).astype(np.int64)
    stopped = trace.speed < STOP_SPEED
    edges = np.flatnonzero(np.diff(np.concatenate(([0], stopped.astype(int), [0]))))
    for a, b in zip(edges[::2], edges[1::2], strict=True):
        if (b - a) * 0.1 >= STOP_MIN_S:
            assert _overlaps(labels, int(t_ns[a]), int(t_ns[b - 1]), {"Stop"})
    for ch in simulated.changes:
        i = int(np.searchsorted(trace.t_s, ch.t_s))
        # SUMO moved the car sideways for seconds, not in one step
        sideways = np.flatnonzero(np.abs(trace.pos_lat[max(i - 40, 0) : i + 40]) > 1e-3)
        assert len(sideways) * 0.1 >= 2.0
        name = "LeftLaneChange" if ch.direction > 0 else "RightLaneChange"
        assert _overlaps(labels, int(t_ns[i]) - 1, int(t_ns[i]) + 1, {name, "Stop", "LeftTurn", "RightTurn"})


@pytest.mark.sumo
def test_drive_can_decodes_to_the_kinematics_within_sensor_noise(simulated: SimulatedDrive) -> None:
    """Through the writer, the reader and the project's decoder: speed and yaw rate match the truth."""
    from replay.can import CanDecoder, CanStats
    from replay.records import CanBatch

    kin = kinematics_from_trace(simulated.trace)
    t_truth = simulated.t_base_ns + np.round(kin.t_s * 1e9).astype(np.int64)
    decoder = CanDecoder.from_files()
    got: dict[str, list[np.ndarray]] = {"speed": [], "yaw_rate": [], "t_speed": [], "t_yaw_rate": []}
    with open_drive(simulated.summary.drive_path) as drive:
        for record in drive.records():
            if isinstance(record, CanBatch):
                for name, (t, v) in decoder.decode(record, CanStats()).items():
                    if name in ("speed", "yaw_rate"):
                        got[name].append(v)
                        got[f"t_{name}"].append(t)
    noise = SensorNoise()
    for name, truth, bound in (
        ("speed", kin.speed, 5 * noise.speed_kph / 3.6 + 0.01),
        ("yaw_rate", kin.yaw_rate_dps, 5 * noise.yaw_rate_dps + 5 * noise.yaw_rate_bias_dps + 0.01),
    ):
        t, v = np.concatenate(got[f"t_{name}"]), np.concatenate(got[name])
        assert len(v) > 40 * simulated.summary.duration_s  # 50 Hz and 100 Hz messages
        assert np.max(np.abs(v - np.interp(t, t_truth, truth))) < bound, name


@pytest.mark.sumo
def test_can_frames_decode_back_to_the_kinematics(simulated: SimulatedDrive) -> None:
    """Noise-free frames decode (cantools) to the true kinematics within half the DBC resolution."""
    kin = kinematics_from_trace(simulated.trace)
    _check_can_round_trip(kin, simulated.t_base_ns)


def test_can_round_trip_on_synthetic_kinematics() -> None:
    t = np.arange(0.0, 20.0, 0.1)
    speed = np.clip(15.0 + 5.0 * np.sin(t / 3.0), 0.0, None)
    yaw = 12.0 * np.sin(t / 2.0)
    kin = Kinematics(
        t_s=t, x=np.cumsum(speed) * 0.1, y=np.zeros_like(t), heading_rad=np.zeros_like(t), speed=speed,
        yaw_rate_dps=yaw, long_accel=np.gradient(speed, t), lat_accel=speed * np.radians(yaw),
        steering_wheel_deg=100.0 * np.sin(t / 2.0), steering_rate_dps=50.0 * np.cos(t / 2.0),
        left_signal=t % 5 < 2, right_signal=(t % 5 >= 3),
    )  # fmt: skip
    _check_can_round_trip(kin, 1_780_000_000_000_000_000)


def _check_can_round_trip(kin: Kinematics, t_base_ns: int) -> None:
    db = load_dbc(DEFAULT_DBC)
    zero = SensorNoise(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    frames = {f.can_id: f for f in can_frames(kin, t_base_ns, db, np.random.default_rng(0), zero)}
    t_truth = t_base_ns + np.round(kin.t_s * 1e9).astype(np.int64)
    checks = {
        "ENGINE_DATA": {"XMISSION_SPEED": kin.speed * 3.6},
        "YAW_RATE_SENSOR": {"YAW_RATE": kin.yaw_rate_dps},
        "ACCEL_SENSOR": {"LAT_ACCEL": kin.lat_accel, "LONG_ACCEL": kin.long_accel},
        "STEERING_SENSORS": {"STEER_ANGLE": kin.steering_wheel_deg},
        "SCM_FEEDBACK": {"LEFT_BLINKER": kin.left_signal.astype(float)},
    }
    for message_name, signals in checks.items():
        message = db.get_message_by_name(message_name)
        enc = frames[message.frame_id]
        assert len(enc.t_ns) > 0 and np.all(np.diff(enc.t_ns) > 0)
        decoded = [dict(message.decode(bytes(row))) for row in enc.data[::7]]
        for name, truth in signals.items():
            signal = message.get_signal_by_name(name)
            got = np.array([float(d[name]) for d in decoded])  # type: ignore[arg-type]
            t = enc.t_ns[::7]
            if name.endswith("BLINKER"):
                idx = np.searchsorted(t_truth, t, side="right") - 1
                want = truth[np.clip(idx, 0, None)]
            else:
                want = np.clip(np.interp(t, t_truth, truth), signal.minimum, signal.maximum)
            np.testing.assert_allclose(
                got, want, atol=signal.scale / 2 + 1e-9, err_msg=f"{message_name}.{name}"
            )


def test_gps_error_is_slowly_varying_with_the_configured_size() -> None:
    model = GpsErrorModel(sigma_m=1.0)
    t = np.arange(0.0, 3600.0, 0.1)
    east, north, _up = model.errors(t, np.random.default_rng(3))
    assert np.std(east) == pytest.approx(1.0, rel=0.3) and np.std(north) == pytest.approx(1.0, rel=0.3)
    lag = 50  # 5 s apart: the bias (80 % of the variance, tau 60 s) keeps fixes correlated
    corr = np.corrcoef(east[:-lag], east[lag:])[0, 1]
    assert 0.6 < corr < 0.9
    assert model.covariance()[0] == pytest.approx(1.0)


def test_resolve_gives_non_overlapping_labels_by_priority() -> None:
    raw = [
        StepInterval(10, 40, "LeftLaneChange"),
        StepInterval(30, 60, "LeftTurn"),
        StepInterval(50, 70, "Stop"),
        StepInterval(100, 102, "RightTurn"),  # 0.3 s: too short, dropped
    ]
    out = resolve(raw, 200)
    assert [(iv.start, iv.end, iv.maneuver) for iv in out] == [
        (10, 29, "LeftLaneChange"), (30, 49, "LeftTurn"), (50, 70, "Stop"),
    ]  # fmt: skip
    for a, b in itertools.pairwise(out):
        assert a.end < b.start


@pytest.mark.parametrize("stem", ["demo_helsinki", "short_city", "short_highway"])
def test_bundled_recordings_read_back(stem: str) -> None:
    drive_path = RECORDINGS / f"{stem}.mcap"
    if not drive_path.exists():
        pytest.skip(f"{drive_path} not generated yet (replay simulate --recordings)")
    labels = load_labels(RECORDINGS / f"{stem}.labels.csv")
    with open_drive(drive_path) as drive:
        assert drive.streams["gps"] and drive.streams["can"]
        for iv in labels.intervals:
            assert drive.start_ns <= iv.start_ns < iv.end_ns <= drive.end_ns
    names = {iv.maneuver for iv in labels.intervals}
    if stem == "demo_helsinki":
        assert {"LeftTurn", "RightTurn", "Stop"} <= names and names & {"LeftLaneChange", "RightLaneChange"}
    if stem == "short_highway":
        assert {"EnterHighway", "ExitHighway"} <= names


@pytest.mark.sumo
def test_motorway_drive_labels_each_ramp(tmp_path: Path) -> None:
    """On the generated motorway every ramp the ego takes onto / off the motorway is labelled."""
    from sim.highway import GENERATED_MOTORWAY
    from sim.simulate import Scenario, simulate

    req = RouteRequirements(800.0, 5000.0, 2, 0, 0, motorway=True, ramp_to_ramp=True)
    scenario = Scenario(GENERATED_MOTORWAY, 4, 1, req, 3.0)
    (summary,) = simulate(scenario, tmp_path / "drives", DriveOptions(), tmp_path / "cache")
    names = [iv.maneuver for iv in load_labels(summary.labels_path).intervals]
    assert names.count("EnterHighway") == 1 and names.count("ExitHighway") == 1
    assert names.index("EnterHighway") < names.index("ExitHighway")
    with open_drive(summary.drive_path) as drive:
        assert all(drive.start_ns <= iv.start_ns < iv.end_ns <= drive.end_ns for iv in summary.labels)
        first = next(r for r in drive.records() if isinstance(r, GpsFix))
    from replay.setup import map_source

    resolve = map_source(None, summary.drive_path)  # the replay finds the motorway's map beside it
    assert callable(resolve)
    road_map = resolve(first.lat, first.lon)
    assert road_map is not None and road_map.path.name == "e18_motorway.osm"


@pytest.mark.sumo
def test_simulate_command(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    import argparse

    from sim.cli import add_simulate_arguments, run_simulate

    parser = argparse.ArgumentParser()
    add_simulate_arguments(parser)
    args = parser.parse_args(
        ["--map", "helsinki", "--seed", "3", "--min-route-m", "300", "--max-route-m", "500",
         "--no-camera", "--gps-sigma", "2.0", "--out-dir", str(tmp_path)]
    )  # fmt: skip
    assert run_simulate(args) == 0
    drives = sorted(tmp_path.glob("*.mcap"))
    assert len(drives) == 1
    written = sorted(p.name for p in tmp_path.iterdir())
    map_name = resolve_map("helsinki").name  # the map goes beside the drive, for replay's map_source
    other = f"{drives[0].stem}.labels.standing-link.csv"  # the other label convention (sim/README.md)
    assert written == sorted([drives[0].name, f"{drives[0].stem}.labels.csv", other, map_name])  # no scratch
    assert (tmp_path / map_name).read_bytes() == resolve_map("helsinki").read_bytes()
    with open_drive(drives[0]) as drive:
        assert not drive.streams["camera"]
        fix = next(r for r in drive.records() if isinstance(r, GpsFix))
    assert fix.covariance is not None and fix.covariance[0] == pytest.approx(4.0)
    assert "1 drives" in capsys.readouterr().out


def test_map_is_copied_beside_the_drives_once(tmp_path: Path) -> None:
    from sim.errors import SimError
    from sim.highway import GENERATED_MOTORWAY, GENERATED_MOTORWAY_OSM
    from sim.simulate import copy_map_beside

    own_map = tmp_path / "area.osm"
    own_map.write_text(GENERATED_MOTORWAY_OSM.read_text())
    out = tmp_path / "drives"
    copied = copy_map_beside(str(own_map), out)
    assert copied == out / "area.osm" and copied.read_bytes() == own_map.read_bytes()
    assert copy_map_beside(str(own_map), out) == copied  # already there: left alone
    assert copy_map_beside(str(own_map), tmp_path) == own_map  # a drive beside its own map
    assert copy_map_beside(GENERATED_MOTORWAY, out).read_bytes() == GENERATED_MOTORWAY_OSM.read_bytes()
    from sim.corpus import CORPUS_PLANS, copy_maps
    from sim.corpus import RECORDINGS as RECORDING_PLANS

    corpus_maps = copy_maps([s.map_name for s in CORPUS_PLANS["heldout"].scenarios(1)], tmp_path / "c")
    assert sorted(p.name for p in corpus_maps) == [
        "e18_interchange.osm.pbf", "e18_motorway.osm", "helsinki_centre.osm.pbf"
    ]  # fmt: skip
    # recordings/ holds its maps already: nothing is written there
    recording_maps = copy_maps([r.scenario.map_name for r in RECORDING_PLANS], RECORDINGS)
    assert recording_maps == [RECORDINGS / "helsinki_centre.osm.pbf", RECORDINGS / "e18_interchange.osm.pbf"]
    own_map.write_text(own_map.read_text().replace("Generated motorway", "Another road"))
    with pytest.raises(SimError, match=r"area\.osm: exists and is not the map"):
        copy_map_beside(str(own_map), out)  # a different map of that name: the drives would get it


def test_osm_extract_keeps_drivable_ways_only(tmp_path: Path) -> None:
    from sim.osm_extract import extract_drivable

    src = tmp_path / "area.osm"
    src.write_text(
        "<?xml version='1.0' encoding='UTF-8'?>\n<osm version=\"0.6\">\n"
        + "".join(f'<node id="{i}" version="1" lat="60.1{i}" lon="24.9{i}"/>\n' for i in range(1, 6))
        + '<way id="10" version="1"><nd ref="1"/><nd ref="2"/><tag k="highway" v="residential"/></way>\n'
        + '<way id="11" version="1"><nd ref="3"/><nd ref="4"/><tag k="highway" v="footway"/></way>\n'
        + '<way id="12" version="1"><nd ref="2"/><nd ref="5"/><tag k="highway" v="motorway_link"/></way>\n'
        + "</osm>\n"
    )
    assert extract_drivable(src, tmp_path / "out.osm.pbf") == (3, 2)  # nodes 1, 2, 5; ways 10, 12


@pytest.mark.sumo
def test_generated_motorway_is_placed_beside_the_e18(tmp_path: Path) -> None:
    from sim.highway import build_generated_motorway
    from sim.traffic import MOTORWAY, MOTORWAY_LINK

    network = build_generated_motorway(tmp_path)
    (x0, y0), (x1, y1) = network.net.getBBoxXY()
    for x, y in ((x0, y0), (x1, y1)):
        lon, lat = network.net.convertXY2LonLat(x, y)
        assert 60.45 < lat < 60.56 and 26.70 < lon < 26.95  # between Loviisa and Kotka
    edges = network.net.getEdges(withInternal=False)
    ramps = [e for e in edges if e.getType() == MOTORWAY_LINK]
    assert len(ramps) == 16  # four diamond interchanges, four ramps each
    for ramp in ramps:  # every ramp joins or leaves a motorway carriageway
        neighbours = [*ramp.getIncoming(), *ramp.getOutgoing()]
        assert any(e.getType() == MOTORWAY for e in neighbours)


# --- the OpenStreetMap export of the generated motorway (recordings/e18_motorway.osm) -----------


def _osm_nodes_and_links(path: Path) -> tuple[dict[str, tuple[float, float]], dict[tuple[str, str], str]]:
    """The export's nodes by SUMO id (lat, lon) and its drivable node-to-node links -> highway type.

    A bent layout's shape nodes (no ``sumo:id``) only draw the road: a link joins the SUMO
    junctions a way passes through one after another."""
    import xml.etree.ElementTree as ET

    root = ET.parse(path).getroot()
    by_osm_id = {n.get("id", ""): n for n in root.iter("node")}
    sumo_id = {
        i: tags[0].get("v", "") for i, n in by_osm_id.items() if (tags := n.findall("tag[@k='sumo:id']"))
    }
    nodes = {
        sumo_id[i]: (float(n.get("lat", "nan")), float(n.get("lon", "nan")))
        for i, n in by_osm_id.items()
        if i in sumo_id
    }
    links: dict[tuple[str, str], str] = {}
    for way in root.iter("way"):
        tags = {t.get("k"): t.get("v") for t in way.iter("tag")}
        refs = [sumo_id[ref] for nd in way.iter("nd") if (ref := nd.get("ref", "")) in sumo_id]
        for a, b in itertools.pairwise(refs):
            links[(a, b)] = str(tags["highway"])
            if tags["oneway"] == "no":
                links[(b, a)] = str(tags["highway"])
    return nodes, links


@pytest.mark.parametrize("name", ["e18-motorway", "curved-motorway"])
def test_generated_motorway_osm_is_the_committed_file(name: str) -> None:
    """recordings/<layout>.osm is exactly what sim.highway makes now (regenerate if this fails)."""
    from sim.highway import GENERATED_MOTORWAYS, osm_xml

    layout = GENERATED_MOTORWAYS[name]
    text = layout.osm_path.read_text(encoding="utf-8")
    assert text == osm_xml(layout), "python -m sim.highway"
    assert "NOT OpenStreetMap data" in text and 'upload="never"' in text
    assert layout.osm_path.stat().st_size < 1_000_000


def test_generated_motorway_osm_gives_highway_ramp_and_intersection() -> None:
    """RoadMap reads the export; the RCS sees the motorway, its ramps and the ramp terminals."""
    from geo.osm_map import RoadMap
    from geo.projection import LocalProjection
    from geo.rcs import RoadwayClassifier
    from sim.highway import BEARING_DEG, GENERATED_MOTORWAY_OSM, ORIGIN_LAT, ORIGIN_LON, _layout

    road_map = RoadMap.load(GENERATED_MOTORWAY_OSM)
    kinds = [(i.kind, i.degree) for i in road_map.intersections]
    assert kinds.count(("merge", 3)) == 16  # every ramp meets its carriageway at a shared node
    assert sum(k == "urban" for k, _ in kinds) == 16  # 8 ramp terminals (degree 4), 8 T junctions
    layout, _roads = _layout()
    theta = np.radians(90.0 - BEARING_DEG)  # layout x axis, CCW from east
    rotate = np.array([[np.cos(theta), -np.sin(theta)], [np.sin(theta), np.cos(theta)]])

    def at(a: str, b: str, along_m: float, right_m: float = 0.0) -> tuple[float, float, float]:
        """A point *along_m* from node a towards b, *right_m* to the right, heading a -> b."""
        pa, pb = np.array(layout[a]), np.array(layout[b])
        unit = (pb - pa) / np.linalg.norm(pb - pa)
        local = pa + along_m * unit + right_m * np.array([unit[1], -unit[0]])
        east, north = rotate @ local
        heading = np.arctan2(*(rotate @ unit)[::-1])
        return float(east), float(north), float(heading)

    cases = {
        "Highway": [at("E_start", "E_off0", 800.0, 3.0), at("W_off0", "W_on1", 900.0, 3.0),
                    at("E_on1", "E_off2", 650.0, 1.5)],
        # the off-ramp and the motorway 100 m before its diverge; an on-ramp and 120 m past its merge
        "OffRamp": [at("E_off0", "S0", 180.0, 1.0), at("E_start", "E_off0", 1550.0, 3.0)],
        "OnRamp": [at("N2", "W_on2", 100.0, 1.0), at("E_on1", "E_off2", 120.0, 3.0)],
        # on the local roads at the ramp terminals (S0, S1, N3) and at a service-road T junction
        "Intersection": [at("S0", "N0", 12.0, 2.0), at("S1", "SS1", 15.0, 2.0), at("NN3", "N3", 365.0, 2.0),
                         at("SS2", "SS3", 12.0, 2.0)],
        "Road": [at("S0", "N0", 120.0, 2.0), at("SS0", "SS1", 1000.0, 2.0), at("N3", "NN3", 200.0, 2.0)],
    }  # fmt: skip
    projection = LocalProjection(ORIGIN_LAT, ORIGIN_LON)  # the layout's own origin: x east, y north
    classifier = RoadwayClassifier(road_map, projection)
    for expected, points in cases.items():
        x, y, heading = np.array(points).T
        assert list(classifier.classify_many(x, y, heading)["state"]) == [expected] * len(points), expected


def test_curved_motorway_osm_gives_highway_ramps_and_intersections_on_its_bends() -> None:
    """The second generated motorway: its export is bent (the roads follow S-bends), and the RCS
    sees the motorway, the ramps, the zones before a diverge / after a merge and the terminals."""
    from geo.osm_map import RoadMap
    from geo.projection import LocalProjection
    from geo.rcs import RoadwayClassifier
    from sim.highway import CURVED_MOTORWAY, _bent, _layout

    layout = CURVED_MOTORWAY
    road_map = RoadMap.load(layout.osm_path)
    kinds = [(i.kind, i.degree) for i in road_map.intersections]
    assert kinds.count(("merge", 3)) == 16 and sum(k == "urban" for k, _ in kinds) == 16
    nodes, _roads = _layout(layout)
    theta = np.radians(90.0 - layout.bearing_deg)
    rotate = np.array([[np.cos(theta), -np.sin(theta)], [np.sin(theta), np.cos(theta)]])

    def world(local: np.ndarray) -> np.ndarray:
        return (rotate @ _bent(layout, np.atleast_2d(local)).T).T

    # the centre line's heading sways by the amplitude: bends, not a straight road
    xs = np.arange(0.0, layout.length_m, 10.0)
    centre = world(np.column_stack([xs, np.zeros_like(xs)]))
    headings = np.degrees(np.unwrap(np.arctan2(*np.diff(centre, axis=0).T[::-1])))
    assert np.ptp(headings) == pytest.approx(2 * layout.bend_deg, abs=0.5)
    # distances along and beside the centre line are kept (the bend is an isometry of the strip)
    assert np.hypot(*np.diff(centre, axis=0).T) == pytest.approx(10.0, abs=1e-3)

    def at(a: str, b: str, along_m: float, right_m: float = 0.0) -> tuple[float, float, float]:
        pa, pb = np.array(nodes[a]), np.array(nodes[b])
        unit = (pb - pa) / np.linalg.norm(pb - pa)
        local = pa + along_m * unit + right_m * np.array([unit[1], -unit[0]])
        here, ahead = world(np.array([local, local + unit]))
        return float(here[0]), float(here[1]), float(np.arctan2(*(ahead - here)[::-1]))

    cases = {
        "Highway": [at("E_start", "E_off0", 900.0, 4.0), at("W_off1", "W_on2", 1000.0, 4.0),
                    at("E_on2", "E_off3", 800.0, 2.0)],
        "OffRamp": [at("E_off1", "S1", 180.0, 1.0), at("E_on0", "E_off1", 1650.0, 4.0)],
        "OnRamp": [at("N2", "W_on2", 120.0, 1.0), at("E_on1", "E_off2", 120.0, 4.0)],
        "Intersection": [at("S0", "N0", 12.0, 2.0), at("S2", "SS2", 15.0, 2.0)],
        "Road": [at("S1", "N1", 120.0, 2.0), at("SS1", "SS2", 1300.0, 2.0)],
    }  # fmt: skip
    classifier = RoadwayClassifier(road_map, LocalProjection(layout.origin_lat, layout.origin_lon))
    for expected, points in cases.items():
        x, y, heading = np.array(points).T
        assert list(classifier.classify_many(x, y, heading)["state"]) == [expected] * len(points), expected


@pytest.mark.sumo
def test_sumo_area_exports_are_the_committed_files(tmp_path: Path) -> None:
    """recordings/ holds exactly the OSM export of each SUMO-shipped area (regenerate with
    ``python -m sim.sumo_areas`` if this fails), so the replay's map and SUMO's network agree."""
    from sim.sumo_areas import SUMO_AREAS, build_sumo_area, export_note, osm_xml

    assert set(SUMO_AREAS) == {"braunschweig", "a10-kw", "berlin-adlershof"}
    for name, area in SUMO_AREAS.items():
        network = build_sumo_area(name, tmp_path)
        assert area.osm_path.read_text(encoding="utf-8") == osm_xml(network.net, export_note(area)), name


def test_bundled_map_areas_do_not_overlap() -> None:
    """replay's map_source takes the first map beside a drive whose area holds its first fix:
    the maps of the corpora's seven areas (all put beside a corpus's drives) never overlap."""
    from geo.osm_map import RoadMap
    from sim.corpus import AREAS
    from sim.simulate import map_file_for

    bounds = [RoadMap.load(map_file_for(area)).bounds for area in AREAS]
    assert len(bounds) == 7
    margin = 0.002  # replay.setup.map_source's
    for a, b in itertools.combinations(bounds, 2):
        apart_lat = a.max_lat + margin < b.min_lat - margin or b.max_lat + margin < a.min_lat - margin
        apart_lon = a.max_lon + margin < b.min_lon - margin or b.max_lon + margin < a.min_lon - margin
        assert apart_lat or apart_lon


@pytest.mark.sumo
@pytest.mark.parametrize("name", ["e18-motorway", "curved-motorway"])
def test_generated_motorway_osm_matches_the_sumo_network(tmp_path: Path, name: str) -> None:
    """Same nodes at the same places, same directed links with the same road types."""
    from sim.highway import GENERATED_MOTORWAYS, build_generated_motorway

    layout = GENERATED_MOTORWAYS[name]
    net = build_generated_motorway(tmp_path, layout).net
    osm_nodes, osm_links = _osm_nodes_and_links(layout.osm_path)
    added = "-Added"  # netconvert's acceleration / deceleration lane starts (--ramps.guess)
    sumo_nodes = [n for n in net.getNodes() if added not in n.getID()]
    assert {n.getID() for n in sumo_nodes} == set(osm_nodes)
    for node in sumo_nodes:
        lon, lat = net.convertXY2LonLat(*node.getCoord())
        assert (lat, lon) == pytest.approx(osm_nodes[node.getID()], abs=2e-7)  # ~2 cm
    sumo_links: dict[tuple[str, str], str] = {}
    for edge in net.getEdges(withInternal=False):
        if added in edge.getFromNode().getID():
            continue
        last = edge
        while added in last.getToNode().getID():  # follow the split carriageway to the next real node
            (last,) = [e for e in last.getToNode().getOutgoing() if not e.getID().startswith(":")]
        sumo_links[(edge.getFromNode().getID(), last.getToNode().getID())] = edge.getType()
    assert sumo_links == {link: f"highway.{kind}" for link, kind in osm_links.items()}


def test_vehicle_b_decodes_with_its_own_signal_map_to_the_contracts_units_and_signs() -> None:
    """The second car's CAN (other IDs, mph, rad/s, g, rad, signs positive right) decoded by the
    replay's own decoder with vehicle B's DBC + signal map gives the canonical signals."""
    from replay.can import CanDecoder, CanStats
    from replay.records import CanBatch
    from sim.vehicle_signals import VEHICLE_B_STEERING_RATIO, VEHICLE_B_WHEELBASE_M, VEHICLES

    t = np.arange(0.0, 20.0, 0.1)
    speed = np.clip(15.0 + 5.0 * np.sin(t / 3.0), 0.0, None)
    yaw = 12.0 * np.sin(t / 2.0)  # deg/s, positive left
    kin = Kinematics(
        t_s=t, x=np.cumsum(speed) * 0.1, y=np.zeros_like(t), heading_rad=np.zeros_like(t), speed=speed,
        yaw_rate_dps=yaw, long_accel=np.gradient(speed, t), lat_accel=speed * np.radians(yaw),
        steering_wheel_deg=np.zeros_like(t), steering_rate_dps=np.zeros_like(t),
        left_signal=t % 5 < 2, right_signal=(t % 5 >= 3),
    )  # fmt: skip
    profile = VEHICLES["vehicle_b"]
    base = 1_780_000_000_000_000_000
    zero = SensorNoise(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    frames = can_frames(kin, base, load_dbc(profile.dbc_path), np.random.default_rng(0), zero, "vehicle_b")
    reference_ids = {f.can_id for f in can_frames(kin, base, load_dbc(), np.random.default_rng(0), zero)}
    assert not {f.can_id for f in frames} & reference_ids  # other IDs than the reference vehicle
    t_all = np.concatenate([f.t_ns for f in frames])
    order = np.argsort(t_all, kind="stable")
    n = len(t_all)
    ids = np.concatenate([np.full(len(f.t_ns), f.can_id, np.uint32) for f in frames])
    batch = CanBatch(
        "/can", t_all[order], ids[order],
        np.zeros(n, bool), np.full(n, 8, np.uint8), np.concatenate([f.data for f in frames])[order],
        np.zeros(n, bool), np.zeros(n, bool),
    )  # fmt: skip
    decoded = CanDecoder.from_files(profile.dbc_path, profile.signals_path).decode(batch, CanStats())
    t_truth = base + np.round(t * 1e9).astype(np.int64)
    steering = steering_wheel_deg(speed, np.radians(yaw), VEHICLE_B_WHEELBASE_M, VEHICLE_B_STEERING_RATIO)
    for name, truth, tol in (
        ("speed", speed, 0.01 * 0.44704),  # 0.01 mph resolution
        ("yaw_rate", yaw, np.degrees(0.0002)),  # positive LEFT after the signal map's -57.3
        ("lat_accel", speed * np.radians(yaw), 0.0001 * 9.80665),  # positive left
        ("long_accel", np.gradient(speed, t), 0.0001 * 9.80665),
        ("steering_wheel_angle", steering, np.degrees(0.001)),
    ):
        ts, values = decoded[name]
        np.testing.assert_allclose(values, np.interp(ts, t_truth, truth), atol=tol / 2 + 1e-6, err_msg=name)
    ts, left = decoded["turn_left"]
    idx = np.clip(np.searchsorted(t_truth, ts, side="right") - 1, 0, None)
    assert np.array_equal(left, kin.left_signal[idx].astype(float))


def test_the_other_label_convention_starts_stop_at_the_standstill_and_keeps_ramps_on_the_link() -> None:
    from sim.labels import stop_intervals

    t = np.arange(0.0, 30.0, 0.1)
    speed = np.concatenate([np.full(100, 10.0), np.linspace(10.0, 0.0, 50), np.zeros(100), np.full(50, 5.0)])
    accel = np.gradient(speed, t)
    kin = Kinematics(
        t_s=t, x=np.cumsum(speed) * 0.1, y=np.zeros_like(t), heading_rad=np.zeros_like(t), speed=speed,
        yaw_rate_dps=np.zeros_like(t), long_accel=accel, lat_accel=np.zeros_like(t),
        steering_wheel_deg=np.zeros_like(t), steering_rate_dps=np.zeros_like(t),
        left_signal=np.zeros_like(t, bool), right_signal=np.zeros_like(t, bool),
    )  # fmt: skip
    (braking,) = stop_intervals(kin, include_braking=True)
    (standing,) = stop_intervals(kin, include_braking=False)
    assert braking.end == standing.end
    assert speed[standing.start] < 0.5 and speed[standing.start - 1] >= 0.5  # from the standstill
    assert (standing.start - braking.start) * 0.1 == pytest.approx(4.5, abs=0.3)  # the braking before it
