"""One simulation run as a list of named steps: network, traffic, SUMO, then a drive per ego."""

from __future__ import annotations

import logging
import random
import shutil
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from replay.beside import is_map_name
from sim.can_encoding import load_dbc
from sim.drive import DriveOptions, DriveSummary, clock_base_ns, write_drive
from sim.errors import SimError
from sim.highway import GENERATED_MOTORWAYS, osm_xml
from sim.network import Network, network_for, resolve_map
from sim.run import SimulationRecord, run_simulation
from sim.traffic import (
    EgoRoute,
    RouteRequirements,
    choose_ego_routes,
    driver_vtypes,
    write_background_routes,
    write_ego_routes,
)
from sim.vehicle_signals import VEHICLES

logger = logging.getLogger(__name__)

WARMUP_S = 60.0  # background traffic fills the network before the first ego departs
EGO_SPACING_S = 15.0
CAMERA_RANGE_M = 80.0  # other vehicles within this distance of an ego are recorded for its camera
MIN_SPEED_FOR_BUDGET = 4.0  # m/s: the slowest plausible average, to size the simulation end

#: Background vehicles: cars with the usual spread of desired speeds, and slow trucks to overtake.
BACKGROUND_TYPES = """<additional>
    <vTypeDistribution id="bgmix">
        <vType id="bgcar" vClass="passenger" probability="0.85" speedDev="0.1" lcKeepRight="1"/>
        <vType id="bgtruck" vClass="passenger" probability="0.15" length="12" maxSpeed="22.2" accel="1.0"
               decel="4.0" guiShape="truck"/>
    </vTypeDistribution>
</additional>
"""


@dataclass(frozen=True)
class Scenario:
    """What to simulate: the map, the seed, how many egos, what their routes must contain."""

    map_name: str = "helsinki"
    seed: int = 1
    egos: int = 1
    requirements: RouteRequirements = field(default_factory=RouteRequirements)
    background_period_s: float = 2.0  # one background vehicle departs every this many seconds
    max_duration_s: float = 1200.0
    name_prefix: str = "drive"
    drivers: str = "keen"  #: "keen": every ego the one keen driver type; "varied": sim.traffic.driver_vtypes


def simulate(
    scenario: Scenario, out_dir: Path, options: DriveOptions, cache_dir: Path, copy_map: bool = True
) -> list[DriveSummary]:
    """Run *scenario* and write one drive (+ labels) per ego into *out_dir*.

    *cache_dir* holds the built networks (reused across scenarios) and SUMO's scratch files. With
    *copy_map* the scenario's OpenStreetMap file is put beside the drives first (see
    :func:`copy_map_beside`), so ``replay`` finds the map that gives their roadway condition.
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    if copy_map:
        copy_map_beside(scenario.map_name, out_dir)
    network = network_for(scenario.map_name, cache_dir)
    routes = choose_ego_routes(
        network, scenario.egos, random.Random(scenario.seed), scenario.requirements, WARMUP_S, EGO_SPACING_S
    )
    record = _run_sumo(scenario, network, routes, cache_dir, with_surroundings=options.camera)
    summaries = _write_drives(scenario, network, routes, record, out_dir, options)
    if not summaries:
        raise SimError(f"seed {scenario.seed} on {scenario.map_name}: no ego produced a drive")
    return summaries


def _run_sumo(
    scenario: Scenario, network: Network, routes: Sequence[EgoRoute], cache_dir: Path, with_surroundings: bool
) -> SimulationRecord:
    """Background traffic + the egos through SUMO, in a scratch directory removed afterwards."""
    longest = max(sum(network.net.getEdge(e).getLength() for e in r.edges) for r in routes)
    end_s = min(scenario.max_duration_s, routes[-1].depart_s + longest / MIN_SPEED_FOR_BUDGET + 60.0)
    work = Path(tempfile.mkdtemp(prefix="sumo-", dir=cache_dir))
    try:
        types = work / "types.add.xml"
        types.write_text(BACKGROUND_TYPES)
        background = write_background_routes(
            network, work / "background.rou.xml", scenario.seed, end_s, scenario.background_period_s, types
        )
        varied = scenario.drivers == "varied"
        vtypes = driver_vtypes(len(routes), random.Random(scenario.seed * 7919)) if varied else []
        egos = write_ego_routes(routes, work / "egos.rou.xml", vtypes)
        return run_simulation(
            network, [background, egos], [r.vehicle_id for r in routes], work, scenario.seed, end_s,
            surroundings_radius_m=CAMERA_RANGE_M if with_surroundings else 0.0,
        )  # fmt: skip
    finally:
        shutil.rmtree(work, ignore_errors=True)


def _write_drives(
    scenario: Scenario,
    network: Network,
    routes: Sequence[EgoRoute],
    record: SimulationRecord,
    out_dir: Path,
    options: DriveOptions,
) -> list[DriveSummary]:
    """One drive per ego that SUMO drove without teleporting it."""
    db = load_dbc(VEHICLES[options.vehicle].dbc_path)
    summaries = []
    for i, route in enumerate(routes):
        trace = record.traces.get(route.vehicle_id)
        if trace is None or route.vehicle_id in record.teleported or len(trace.t_s) < 100:
            logger.warning("seed %d: %s gave no usable trace; skipped", scenario.seed, route.vehicle_id)
            continue
        if trace.edge[-1] != route.edges[-1]:
            logger.warning("seed %d: %s did not finish its route in time", scenario.seed, route.vehicle_id)
        stem = out_dir / f"{scenario.name_prefix}_{scenario.map_name}_s{scenario.seed}_{route.vehicle_id}"
        changes = record.lane_changes.get(route.vehicle_id, [])
        drive_rng = np.random.default_rng([scenario.seed, i])  # sensor noise and GPS error of this ego
        base = clock_base_ns(scenario.seed)
        summaries.append(
            write_drive(network, trace, changes, stem, db, drive_rng, base, options, record.surroundings)
        )
    return summaries


def map_file_for(map_name: str) -> Path:
    """The OpenStreetMap file of a ``--map`` value: the extract itself, a SUMO area's export or a
    generated motorway's (``recordings/e18_motorway.osm``, ``recordings/curved_motorway.osm``)."""
    from sim.sumo_areas import SUMO_AREAS

    if map_name in SUMO_AREAS:
        return SUMO_AREAS[map_name].osm_path
    if map_name in GENERATED_MOTORWAYS:
        return GENERATED_MOTORWAYS[map_name].osm_path
    return resolve_map(map_name)


def copy_map_beside(map_name: str, out_dir: Path) -> Path:
    """Put the OSM file of *map_name* into *out_dir* unless it is already there; return its path there.

    A generated motorway's file is written from its definition (:func:`sim.highway.osm_xml`), so
    it is never stale. A different file of the same name in *out_dir* is an error (it would give
    the drives the wrong map), raised before anything is simulated.
    """
    source = map_file_for(map_name)
    generated = GENERATED_MOTORWAYS.get(map_name)
    content = osm_xml(generated).encode() if generated else source.read_bytes()
    target = out_dir / source.name
    if target.exists():
        if target.read_bytes() != content:
            raise SimError(f"{target}: exists and is not the map {source} the drives use; move it away")
        return target
    out_dir.mkdir(parents=True, exist_ok=True)
    partial = target.with_name(f".{target.name}.partial")
    partial.write_bytes(content)
    partial.replace(target)
    if not is_map_name(target.name):  # a name replay.setup.map_source looks for
        logger.warning("%s: replay only finds maps named *.osm.pbf / *.osm beside a drive; pass it "
                       "with --map", target)  # fmt: skip
    logger.info("map %s beside the drives", target)
    return target


def maneuver_totals(summaries: Sequence[DriveSummary]) -> dict[str, int]:
    """Number of labelled intervals of each maneuver over several drives."""
    total: dict[str, int] = {}
    for s in summaries:
        for name, n in s.maneuvers.items():
            total[name] = total.get(name, 0) + n
    return total
