"""Run SUMO at 0.1 s steps and read back what it recorded about the egos.

SUMO writes floating-car data (FCD) for the egos only (``--device.fcd.explicit``) with their
signal lamps, acceleration and lateral offset, and a lane-change log for every vehicle. Lane changes
are continuous (``--lanechange.duration``): the vehicle moves sideways for that many seconds,
visible in the FCD as ``posLat`` and in x, y. Background traffic gets no FCD, which keeps the output
and the parsing small.
"""

from __future__ import annotations

import logging
import xml.etree.ElementTree as ET
from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sim.errors import SumoError
from sim.network import Network, run_tool, sumo_binary

logger = logging.getLogger(__name__)

STEP_S = 0.1
LANE_CHANGE_DURATION_S = 3.0


@dataclass(frozen=True)
class EgoTrace:
    """One ego's FCD at every simulation step it was in the network (arrays of equal length T)."""

    vehicle_id: str
    t_s: np.ndarray  # (T,) simulation time
    x: np.ndarray  # (T,) net x (m), front bumper centre as SUMO reports it
    y: np.ndarray  # (T,) net y (m)
    angle_deg: np.ndarray  # (T,) SUMO heading: degrees clockwise from north
    speed: np.ndarray  # (T,) m/s
    accel: np.ndarray  # (T,) m/s^2 longitudinal, from SUMO
    pos_lat: np.ndarray  # (T,) lateral offset from the lane centre (m), non-zero while changing lanes
    signals: np.ndarray  # (T,) int SUMO signal bits (0 right blinker, 1 left blinker, 3 brake light)
    lane: tuple[str, ...]  # (T,) lane id, ":junction_..." while crossing a junction

    @property
    def edge(self) -> tuple[str, ...]:
        return tuple(lane.rsplit("_", 1)[0] for lane in self.lane)


@dataclass(frozen=True)
class LaneChangeEvent:
    """A ``<change>`` row of SUMO's lane-change output: the moment the vehicle switched lanes."""

    vehicle_id: str
    t_s: float
    from_lane: str
    to_lane: str
    direction: int  # SUMO "dir": +1 to the left (higher lane index), -1 to the right
    reason: str


@dataclass(frozen=True)
class Surroundings:
    """Every vehicle SUMO recorded near an ego (``--device.fcd.radius``), as flat arrays sorted by time.

    Used only to draw other vehicles in the camera view. ``x, y`` is the front bumper centre.
    """

    t_s: np.ndarray  # (N,)
    vehicle_id: np.ndarray  # (N,) str
    x: np.ndarray
    y: np.ndarray
    angle_deg: np.ndarray  # SUMO heading, clockwise from north
    length_m: np.ndarray

    def at(self, t_s: float) -> np.ndarray:
        """Indices of the rows at simulation time *t_s*."""
        lo = np.searchsorted(self.t_s, t_s - 1e-6)
        hi = np.searchsorted(self.t_s, t_s + 1e-6)
        return np.arange(lo, hi)


NO_SURROUNDINGS = Surroundings(*(np.zeros(0) for _ in range(6)))

#: Vehicle lengths by vType id (the background types of sim.simulate and the ego type).
VTYPE_LENGTHS_M = {"bgtruck": 12.0, "ego": 4.9}
DEFAULT_LENGTH_M = 5.0


@dataclass(frozen=True)
class SimulationRecord:
    """Everything read back from one SUMO run: per-ego traces and lane changes, and where it ran."""

    traces: dict[str, EgoTrace]
    lane_changes: dict[str, list[LaneChangeEvent]]
    teleported: frozenset[str]
    surroundings: Surroundings = NO_SURROUNDINGS


def run_simulation(
    network: Network,
    route_files: Sequence[Path],
    ego_ids: Sequence[str],
    work_dir: Path,
    seed: int,
    end_s: float,
    surroundings_radius_m: float = 0.0,
) -> SimulationRecord:
    """Simulate until *end_s* (or until the network is empty) and parse the egos' record.

    With *surroundings_radius_m* > 0 the FCD also holds every vehicle within that radius of an ego
    (for the camera), at the cost of a larger FCD file.
    """
    fcd = work_dir / "fcd.xml"
    lane_changes = work_dir / "lanechanges.xml"
    summary = work_dir / "teleports.xml"
    cmd = [
        str(sumo_binary("sumo")), "-n", str(network.net_path),
        "-r", ",".join(str(p) for p in route_files),
        "--step-length", f"{STEP_S}", "--lanechange.duration", f"{LANE_CHANGE_DURATION_S}",
        "--seed", str(seed), "--end", f"{end_s:.1f}",
        "--fcd-output", str(fcd), "--device.fcd.explicit", ",".join(ego_ids),
        "--fcd-output.attributes", "x,y,angle,type,speed,lane,posLat,acceleration,signals",
        "--lanechange-output", str(lane_changes),
        "--statistic-output", str(summary),
        "--time-to-teleport", "240", "--collision.action", "warn", "--ignore-route-errors",
        "--no-step-log", "--no-warnings",
    ]  # fmt: skip
    if surroundings_radius_m > 0:
        cmd += ["--device.fcd.radius", f"{surroundings_radius_m:.0f}"]
    run_tool(cmd, f"sumo on {network.net_path.name}", work_dir)
    traces, surroundings = read_fcd(fcd, set(ego_ids))
    changes = read_lane_changes(lane_changes, set(ego_ids))
    return SimulationRecord(traces, changes, frozenset(_teleported_egos(traces)), surroundings)


def read_fcd(path: Path, ego_ids: set[str]) -> tuple[dict[str, EgoTrace], Surroundings]:
    """Parse an FCD file into one :class:`EgoTrace` per ego and the other vehicles (streaming)."""
    cols: dict[str, dict[str, list]] = defaultdict(lambda: defaultdict(list))
    others: dict[str, list] = defaultdict(list)
    t = 0.0
    try:
        for event, el in ET.iterparse(path, events=("start", "end")):
            if el.tag == "timestep":
                if event == "start":
                    t = float(el.get("time", "0"))
                else:
                    el.clear()  # keep memory flat: the vehicles of this step are consumed
            elif el.tag == "vehicle" and event == "start":
                vid = el.get("id", "")
                if vid in ego_ids:
                    _append_ego_row(cols[vid], t, el)
                others["t"].append(t)
                others["id"].append(vid)
                for key in ("x", "y", "angle"):
                    others[key].append(float(el.get(key, "0")))
                others["length"].append(VTYPE_LENGTHS_M.get(el.get("type", ""), DEFAULT_LENGTH_M))
    except ET.ParseError as err:
        raise SumoError(f"{path}: unreadable FCD output ({err})") from err
    traces = {
        vid: EgoTrace(
            vehicle_id=vid,
            t_s=np.round(np.asarray(c["t"]), 3),
            x=np.asarray(c["x"]),
            y=np.asarray(c["y"]),
            angle_deg=np.asarray(c["angle"]),
            speed=np.asarray(c["speed"]),
            accel=np.asarray(c["acceleration"]),
            pos_lat=np.asarray(c["posLat"]),
            signals=np.asarray(c["signals"], dtype=np.int64),
            lane=tuple(c["lane"]),
        )
        for vid, c in cols.items()
    }
    surroundings = Surroundings(
        t_s=np.round(np.asarray(others["t"], dtype=float), 3),
        vehicle_id=np.asarray(others["id"], dtype=str),
        x=np.asarray(others["x"], dtype=float),
        y=np.asarray(others["y"], dtype=float),
        angle_deg=np.asarray(others["angle"], dtype=float),
        length_m=np.asarray(others["length"], dtype=float),
    )
    return traces, surroundings


def _append_ego_row(c: dict[str, list], t: float, el: ET.Element) -> None:
    c["t"].append(t)
    for key in ("x", "y", "angle", "speed", "acceleration", "posLat"):
        c[key].append(float(el.get(key, "0")))
    c["signals"].append(int(el.get("signals", "0")))
    c["lane"].append(el.get("lane", ""))


def read_lane_changes(path: Path, ego_ids: set[str]) -> dict[str, list[LaneChangeEvent]]:
    """Parse SUMO's lane-change output, keeping the egos' rows."""
    out: dict[str, list[LaneChangeEvent]] = defaultdict(list)
    try:
        for _event, el in ET.iterparse(path, events=("start",)):
            if el.tag == "change" and el.get("id") in ego_ids:
                vid = el.get("id", "")
                out[vid].append(
                    LaneChangeEvent(
                        vehicle_id=vid,
                        t_s=float(el.get("time", "0")),
                        from_lane=el.get("from", ""),
                        to_lane=el.get("to", ""),
                        direction=int(el.get("dir", "0")),
                        reason=el.get("reason", ""),
                    )
                )
    except ET.ParseError as err:
        raise SumoError(f"{path}: unreadable lane-change output ({err})") from err
    return dict(out)


def _teleported_egos(traces: dict[str, EgoTrace]) -> list[str]:
    """Egos whose trace has a gap in time or a jump in space (SUMO teleports stuck vehicles)."""
    bad = []
    for vid, tr in traces.items():
        gaps = np.diff(tr.t_s) > STEP_S * 1.5
        jumps = np.hypot(np.diff(tr.x), np.diff(tr.y)) > 60.0 * STEP_S  # > 216 km/h between steps
        if gaps.any() or jumps.any():
            bad.append(vid)
            logger.warning("ego %s was teleported by SUMO; its drive is discarded", vid)
    return bad
