"""Traffic for a simulation: seeded background trips (randomTrips + duarouter) and the ego routes.

An ego route is chosen for what it makes the driver do: many junctions, left and right turns, and
on a map with a motorway a ramp onto it and a ramp off it. Routes are concatenations of shortest
paths through random waypoints, scored and filtered; everything is seeded by one ``random.Random``.
"""

from __future__ import annotations

import itertools
import logging
import random
import sys
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

import sumolib

from sim.errors import RouteError
from sim.network import Network, run_tool, sumo_binary, sumo_home

logger = logging.getLogger(__name__)

MOTORWAY = "highway.motorway"
MOTORWAY_LINK = "highway.motorway_link"
LEFT_DIRECTIONS = frozenset("lLt")  # sumolib getDirection(): left, partially left, turnaround
RIGHT_DIRECTIONS = frozenset("rR")

EGO_TYPE_ID = "ego"
#: The ego's driver: a little faster than the limit and keen to overtake, so it changes lanes.
EGO_VTYPE = (
    f'<vType id="{EGO_TYPE_ID}" vClass="passenger" length="4.9" width="1.85" accel="2.6" decel="4.5" '
    'sigma="0.3" speedFactor="1.1" speedDev="0" lcSpeedGain="2.0" lcKeepRight="1.0" lcAssertive="1.2"/>'
)


#: Other drivers (``Scenario.drivers = "varied"``): each ego gets its own vType, drawn from these
#: ranges with the scenario's seed: SUMO's Krauss or IDM car-following model, desired speed,
#: acceleration, braking, imperfection (sigma), headway (tau) and lane-change eagerness.
DRIVER_MODELS = ("Krauss", "IDM")
DRIVER_RANGES: dict[str, tuple[float, float]] = {
    "speedFactor": (0.95, 1.2),
    "accel": (1.8, 3.2),
    "decel": (3.5, 5.5),
    "sigma": (0.1, 0.6),
    "tau": (0.8, 1.6),
    "lcSpeedGain": (0.8, 3.0),
    "lcAssertive": (0.8, 1.6),
    "lcKeepRight": (0.5, 1.5),
}


def driver_vtypes(count: int, rng: random.Random) -> list[str]:
    """*count* ego vType elements (ids ``ego_0``...), each a different driver (see DRIVER_RANGES)."""
    out = []
    for i in range(count):
        model = DRIVER_MODELS[rng.randrange(len(DRIVER_MODELS))]
        attrs = " ".join(f'{k}="{rng.uniform(lo, hi):.3f}"' for k, (lo, hi) in DRIVER_RANGES.items())
        out.append(f'<vType id="{EGO_TYPE_ID}_{i}" vClass="passenger" length="4.9" width="1.85" '
                   f'carFollowModel="{model}" speedDev="0" {attrs}/>')
    return out


@dataclass(frozen=True)
class JunctionPassage:
    """One junction on a route: the connection from one normal edge to the next and its direction."""

    from_edge: str
    to_edge: str
    direction: str  # sumolib Connection.getDirection(): s, l, L, r, R, t


@dataclass(frozen=True)
class EgoRoute:
    """A planned ego route (edge ids in order) and the junction passages SUMO will make it take."""

    vehicle_id: str
    edges: tuple[str, ...]
    depart_s: float
    passages: tuple[JunctionPassage, ...] = field(default=())

    @property
    def left_turns(self) -> int:
        return sum(p.direction in LEFT_DIRECTIONS for p in self.passages)

    @property
    def right_turns(self) -> int:
        return sum(p.direction in RIGHT_DIRECTIONS for p in self.passages)


@dataclass(frozen=True)
class RouteRequirements:
    """What an ego route must contain; a route that misses any is rejected."""

    min_length_m: float = 1500.0
    max_length_m: float = 4000.0
    min_junctions: int = 8
    min_left_turns: int = 1
    min_right_turns: int = 1
    motorway: bool = False  # must enter a motorway by a ramp and leave it by a ramp
    ramp_to_ramp: bool = False  # start just before an on-ramp and end just after an off-ramp
    #: one ramp only, to or from the network's edge on the motorway (a map with one interchange):
    #: local roads -> on-ramp -> motorway to its end, or motorway from its start -> off-ramp -> local
    one_ramp: bool = False


def junction_passages(net: sumolib.net.Net, edges: Sequence[str]) -> tuple[JunctionPassage, ...]:
    """The connection direction at every junction between consecutive *edges*."""
    passages = []
    for a, b in itertools.pairwise(edges):
        conns = net.getEdge(a).getConnections(net.getEdge(b))
        if not conns:
            raise RouteError(f"route edges {a} -> {b} are not connected")
        passages.append(JunctionPassage(a, b, conns[0].getDirection()))
    return tuple(passages)


def _drivable_edges(net: sumolib.net.Net) -> list[sumolib.net.edge.Edge]:
    return [e for e in net.getEdges(withInternal=False) if e.allows("passenger") and e.getLength() > 20.0]


def _shortest(net: sumolib.net.Net, a: sumolib.net.edge.Edge, b: sumolib.net.edge.Edge) -> list[str]:
    path, _cost = net.getShortestPath(a, b, vClass="passenger")
    return [e.getID() for e in path] if path else []


def _motorway_ok(net: sumolib.net.Net, edges: Sequence[str], one_ramp: bool = False) -> bool:
    """True if the route goes non-motorway -> ramp -> motorway -> ramp -> non-motorway
    (*one_ramp*: non-motorway -> ramp -> motorway, or motorway -> ramp -> non-motorway)."""
    kinds = [net.getEdge(e).getType() for e in edges]
    highway = (MOTORWAY, MOTORWAY_LINK)
    if MOTORWAY not in kinds or MOTORWAY_LINK not in kinds:
        return False
    if one_ramp:
        return (kinds[0] not in highway) != (kinds[-1] not in highway)
    if kinds[0] in highway:
        return False
    return kinds[-1] not in highway


def _candidate(net: sumolib.net.Net, rng: random.Random, req: RouteRequirements) -> list[str]:
    """Shortest paths chained through 1-3 random waypoints (a motorway edge when one is required)."""
    pool = _drivable_edges(net)
    local = [e for e in pool if e.getType() not in (MOTORWAY, MOTORWAY_LINK)]
    motorway = [e for e in pool if e.getType() == MOTORWAY]
    if req.motorway and not motorway:
        raise RouteError("the network has no motorway edges")
    if req.ramp_to_ramp:
        return _ramp_to_ramp(net, rng, local)
    if req.one_ramp:
        starts = [e for e in motorway if not any(i.getType() == MOTORWAY for i in e.getIncoming())]
        ends = [e for e in motorway if not e.getOutgoing()]
        if rng.random() < 0.5 and ends:
            pair = (rng.choice(local), rng.choice(ends))
        elif starts:
            pair = (rng.choice(starts), rng.choice(local))
        else:
            return []
        return _shortest(net, *pair)
    stops = [rng.choice(local)]
    for _ in range(rng.randint(1, 3)):
        stops.append(rng.choice(motorway) if req.motorway and len(stops) == 1 else rng.choice(local))
    if len(stops) == 2 and req.motorway:
        stops.append(rng.choice(local))
    route: list[str] = [stops[0].getID()]
    for a, b in itertools.pairwise(stops):
        leg = _shortest(net, a, b)
        if not leg:
            return []
        route.extend(leg[1:])
    return route


def _ramp_to_ramp(net: sumolib.net.Net, rng: random.Random, local: list) -> list[str]:
    """Shortest path from a road feeding an on-ramp to a road fed by an off-ramp (a short highway drive)."""

    def link(e: sumolib.net.edge.Edge) -> bool:
        return e.getType() == MOTORWAY_LINK

    feeders = [e for e in local if any(link(o) for o in e.getOutgoing())]
    fed = [e for e in local if any(link(i) for i in e.getIncoming())]
    if not feeders or not fed:
        return []
    return _shortest(net, rng.choice(feeders), rng.choice(fed))


def choose_ego_routes(
    network: Network,
    count: int,
    rng: random.Random,
    req: RouteRequirements,
    first_depart_s: float,
    depart_spacing_s: float,
    id_prefix: str = "ego",
    tries: int = 4000,
) -> list[EgoRoute]:
    """Pick *count* distinct routes meeting *req*, each with the most turns among a few candidates."""
    net = network.net
    chosen: list[EgoRoute] = []
    used_starts: set[str] = set()
    for attempt in range(tries):
        if len(chosen) == count:
            break
        edges = _candidate(net, rng, req)
        if not edges or len(set(edges)) != len(edges) or edges[0] in used_starts:
            continue  # loops make labels ambiguous and a repeated start edge is a repeated drive
        length = sum(net.getEdge(e).getLength() for e in edges)
        if not req.min_length_m <= length <= req.max_length_m:
            continue
        if req.motorway and not _motorway_ok(net, edges, req.one_ramp):
            continue
        passages = junction_passages(net, edges)
        route = EgoRoute(f"{id_prefix}{len(chosen)}", tuple(edges), first_depart_s, passages)
        if (
            len(passages) >= req.min_junctions
            and route.left_turns >= req.min_left_turns
            and route.right_turns >= req.min_right_turns
        ):
            depart = first_depart_s + len(chosen) * depart_spacing_s
            chosen.append(EgoRoute(route.vehicle_id, route.edges, depart, passages))
            used_starts.add(edges[0])
            logger.debug(
                "attempt %d: %s, %.0f m, %d junctions", attempt, route.vehicle_id, length, len(passages)
            )
    if len(chosen) < count:
        raise RouteError(
            f"{network.net_path.name}: found only {len(chosen)} of {count} ego routes of "
            f"{req.min_length_m:.0f}-{req.max_length_m:.0f} m with >= {req.min_junctions} junctions, "
            f">= {req.min_left_turns} left and >= {req.min_right_turns} right turns"
            + (", on and off a motorway" if req.motorway else "")
        )
    return chosen


def write_ego_routes(routes: Sequence[EgoRoute], path: Path, vtypes: Sequence[str] = ()) -> Path:
    """Write the egos as SUMO vehicles with explicit routes (sorted by departure, as SUMO requires).

    With *vtypes* (one per route, :func:`driver_vtypes`) ego i drives as vType ``ego_i``.
    """
    lines = ["<routes>", f"    {EGO_VTYPE}", *(f"    {v}" for v in vtypes)]
    type_of = {r.vehicle_id: (f"{EGO_TYPE_ID}_{i}" if vtypes else EGO_TYPE_ID) for i, r in enumerate(routes)}
    for r in sorted(routes, key=lambda r: r.depart_s):
        lines.append(
            f'    <vehicle id={quoteattr(r.vehicle_id)} type="{type_of[r.vehicle_id]}" '
            f'depart="{r.depart_s:.1f}" '
            'departLane="best" departSpeed="max" departPos="base">'
        )
        lines.append(f'        <route edges="{" ".join(r.edges)}"/>')
        lines.append("    </vehicle>")
    lines.append("</routes>")
    path.write_text("\n".join(lines) + "\n")
    return path


def write_background_routes(
    network: Network, path: Path, seed: int, end_s: float, period_s: float, types_file: Path
) -> Path:
    """randomTrips (seeded, trips weighted to the fringe) routed by duarouter into *path*."""
    trips = path.with_suffix(".trips.xml")
    random_trips = sumo_home() / "tools" / "randomTrips.py"
    run_tool(
        [
            sys.executable, str(random_trips), "-n", str(network.net_path), "-o", str(trips),
            "--seed", str(seed), "--begin", "0", "--end", f"{end_s:.0f}", "--period", f"{period_s}",
            "--fringe-factor", "5", "--min-distance", "300", "--prefix", "bg", "--vclass", "passenger",
            "--speed-exponent", "2", "--trip-attributes", 'type="bgmix"',
            "--no-validate",  # duarouter below routes (and drops unroutable trips) once
        ],
        "randomTrips",
        path.parent,
    )  # fmt: skip
    run_tool(
        [
            str(sumo_binary("duarouter")), "-n", str(network.net_path), "--route-files", str(trips),
            "--additional-files", str(types_file), "-o", str(path), "--seed", str(seed),
            "--ignore-errors", "--no-warnings", "--no-step-log",
        ],
        "duarouter",
        path.parent,
    )  # fmt: skip
    trips.unlink(missing_ok=True)
    path.with_suffix("").with_suffix(".rou.alt.xml").unlink(missing_ok=True)
    return path
