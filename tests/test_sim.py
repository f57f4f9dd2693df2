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
from sim.kinematics import Kinematics, kinematics_from_trace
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
    from replay.can import CanDecoder
    from replay.records import CanBatch

    kin = kinematics_from_trace(simulated.trace)
    t_truth = simulated.t_base_ns + np.round(kin.t_s * 1e9).astype(np.int64)
    decoder = CanDecoder.from_files()
    got: dict[str, list[np.ndarray]] = {"speed": [], "yaw_rate": [], "t_speed": [], "t_yaw_rate": []}
    with open_drive(simulated.summary.drive_path) as drive:
        for record in drive.records():
            if isinstance(record, CanBatch):
                for name, (t, v) in decoder.decode(record).items():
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
    assert written == sorted([drives[0].name, f"{drives[0].stem}.labels.csv"])  # no scratch files left
    with open_drive(drives[0]) as drive:
        assert not drive.streams["camera"]
        fix = next(r for r in drive.records() if isinstance(r, GpsFix))
    assert fix.covariance is not None and fix.covariance[0] == pytest.approx(4.0)
    assert "1 drives" in capsys.readouterr().out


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
