"""Seeded plans of simulations: the training corpus, the held-out set and the bundled recordings.

The corpora are generated, never committed: ``replay simulate --corpus train --out-dir corpus/train``.
Both use the same three maps: city drives from the Helsinki extract, highway drives from the real
E18 interchange and from the generated motorway (ramps, motorway lane changes); each map's OSM file
is put beside the drives. The held-out set uses disjoint seeds, so its routes, traffic, sensor
noise and GPS error differ from training.
"""

from __future__ import annotations

import json
import logging
import shutil
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path

from sim.drive import DriveOptions, DriveSummary
from sim.errors import SimError
from sim.highway import CURVED_MOTORWAY, GENERATED_MOTORWAY
from sim.simulate import Scenario, copy_map_beside, maneuver_totals, simulate
from sim.traffic import RouteRequirements

logger = logging.getLogger(__name__)

CITY_ROUTE = RouteRequirements(min_length_m=1500.0, max_length_m=3000.0, min_junctions=10)
#: The real E18 interchange: local roads, the on-ramp, a short motorway stretch, the off-ramp.
HIGHWAY_ROUTE = RouteRequirements(2500.0, 7000.0, 4, min_left_turns=0, min_right_turns=0, motorway=True)
#: The generated motorway: on at one interchange, off at another, overtaking on the way.
MOTORWAY_ROUTE = RouteRequirements(3000.0, 9000.0, 3, min_left_turns=0, min_right_turns=0, motorway=True)

#: Central Braunschweig (SUMO's OSM-derived network): a smaller city network, fewer junctions.
SMALL_CITY_ROUTE = RouteRequirements(min_length_m=1000.0, max_length_m=3000.0, min_junctions=6)
#: The A10 at Königs Wusterhausen (SUMO's OSM-derived network): on at one ramp, off at another.
#: It has one interchange, so each route uses one ramp, to or from the motorway's end.
A10_ROUTE = RouteRequirements(800.0, 5000.0, 2, min_left_turns=0, min_right_turns=0, motorway=True,
                              one_ramp=True)

#: Berlin-Adlershof (SUMO's OSM-derived network): arterials of two lanes each way, a science park.
BERLIN_ROUTE = RouteRequirements(min_length_m=1200.0, max_length_m=3000.0, min_junctions=8)

#: The route requirements ``replay simulate --map NAME`` uses by default.
DEFAULT_ROUTES: dict[str, RouteRequirements] = {
    "helsinki": CITY_ROUTE,
    "e18": HIGHWAY_ROUTE,
    GENERATED_MOTORWAY: MOTORWAY_ROUTE,
    "braunschweig": SMALL_CITY_ROUTE,
    "a10-kw": A10_ROUTE,
    "berlin-adlershof": BERLIN_ROUTE,
    CURVED_MOTORWAY.name: MOTORWAY_ROUTE,
}

#: The map areas of the corpora (leave-one-area-out evaluates each one unseen).
AREAS: tuple[str, ...] = (
    "helsinki", "e18", GENERATED_MOTORWAY, "braunschweig", "a10-kw", "berlin-adlershof", CURVED_MOTORWAY.name,
)  # fmt: skip
#: Where the drives of the second vehicle go inside a corpus folder (with its DBC and signal map).
VEHICLE_B_DIR = "vehicle_b"


@dataclass(frozen=True)
class CorpusPlan:
    """Simulations to run: seed offsets per map, and egos per simulation."""

    name: str
    city_seeds: tuple[int, ...]  # central Helsinki (real OSM)
    interchange_seeds: tuple[int, ...]  # the real E18 interchange near Kotka (real OSM)
    motorway_seeds: tuple[int, ...]  # the generated motorway beside the E18 (sim.highway)
    city_egos: int = 4
    interchange_egos: int = 4
    motorway_egos: int = 6
    braunschweig_seeds: tuple[int, ...] = ()  # central Braunschweig (SUMO's OSM-derived network)
    a10_seeds: tuple[int, ...] = ()  # the A10 at Königs Wusterhausen (SUMO's OSM-derived network)
    other_egos: int = 4
    berlin_seeds: tuple[int, ...] = ()  # Berlin-Adlershof (SUMO's OSM-derived network)
    curved_seeds: tuple[int, ...] = ()  # the curved generated motorway (sim.highway.CURVED_MOTORWAY)
    drivers: str = "keen"  #: "varied": every ego its own driver (sim.traffic.driver_vtypes)
    #: every this many scenarios (counted in plan order) one is driven by vehicle B; 0 = never
    vehicle_b_every: int = 0

    def scenarios(self, base_seed: int) -> list[Scenario]:
        def plan(
            map_name: str, seeds: tuple[int, ...], egos: int, route: RouteRequirements, period: float
        ) -> list[Scenario]:
            return [
                Scenario(map_name, base_seed + s, egos, route, period, name_prefix=self.name,
                         drivers=self.drivers)
                for s in seeds
            ]

        return [
            *plan("helsinki", self.city_seeds, self.city_egos, CITY_ROUTE, 2.0),
            *plan("e18", self.interchange_seeds, self.interchange_egos, HIGHWAY_ROUTE, 3.0),
            *plan(GENERATED_MOTORWAY, self.motorway_seeds, self.motorway_egos, MOTORWAY_ROUTE, 1.5),
            *plan("braunschweig", self.braunschweig_seeds, self.other_egos, SMALL_CITY_ROUTE, 3.0),
            *plan("a10-kw", self.a10_seeds, self.other_egos, A10_ROUTE, 2.0),
            # the two areas added last, so the scenarios above keep their vehicles (vehicle_of)
            *plan("berlin-adlershof", self.berlin_seeds, self.other_egos, BERLIN_ROUTE, 2.5),
            *plan(CURVED_MOTORWAY.name, self.curved_seeds, self.motorway_egos, MOTORWAY_ROUTE, 1.2),
        ]

    def vehicle_of(self, index: int) -> str:
        """The vehicle that drives scenario *index* of :meth:`scenarios`."""
        every = self.vehicle_b_every
        return "vehicle_b" if every and index % every == every - 1 else "reference"


#: Seed offsets per corpus; ``--seed`` is added, and train/heldout offsets never collide.
#: "train" / "heldout" are the first release's plans (three maps, one car, one driver type);
#: "fleet-train" / "fleet-heldout" add the two SUMO-shipped areas, varied drivers and vehicle B.
CORPUS_PLANS: dict[str, CorpusPlan] = {
    "train": CorpusPlan("train", city_seeds=(100, 101, 102, 103), interchange_seeds=(200, 201),
                        motorway_seeds=(300, 301, 302)),
    "heldout": CorpusPlan("heldout", city_seeds=(500, 501), interchange_seeds=(600,),
                          motorway_seeds=(700, 701, 702, 703), city_egos=3, motorway_egos=5),
    "fleet-train": CorpusPlan("fleet", city_seeds=(100, 101, 102, 103), interchange_seeds=(200, 201),
                              motorway_seeds=(300, 301, 302), braunschweig_seeds=(400, 401),
                              a10_seeds=(450, 451), berlin_seeds=(420, 421), curved_seeds=(350, 351),
                              drivers="varied", vehicle_b_every=2),
    "fleet-heldout": CorpusPlan("fleetheld", city_seeds=(500, 501), interchange_seeds=(600,),
                                motorway_seeds=(700, 701, 702), braunschweig_seeds=(800,),
                                a10_seeds=(850, 851), berlin_seeds=(860, 861), curved_seeds=(750, 751),
                                city_egos=3, motorway_egos=5, other_egos=3, drivers="varied",
                                vehicle_b_every=2),
}  # fmt: skip


def generate_corpus(
    plan: CorpusPlan, base_seed: int, out_dir: Path, options: DriveOptions
) -> list[DriveSummary]:
    """Run every scenario of *plan* and write ``corpus.json`` (drives, durations, label counts).

    The maps of all its scenarios are put into *out_dir* first, so a clash fails before hours of
    simulation and ``replay`` finds each drive's map beside it.
    """
    scenarios = plan.scenarios(base_seed)
    vehicles = [plan.vehicle_of(i) for i in range(len(scenarios))]
    copy_maps([s.map_name for s in scenarios], out_dir)
    if "vehicle_b" in vehicles:
        copy_maps([s.map_name for s in scenarios], out_dir / VEHICLE_B_DIR)
        copy_vehicle_files("vehicle_b", out_dir / VEHICLE_B_DIR)
    summaries: list[DriveSummary] = []
    with tempfile.TemporaryDirectory(prefix="replay-sumo-") as cache:
        for scenario, vehicle in zip(scenarios, vehicles, strict=True):
            where = out_dir / VEHICLE_B_DIR if vehicle == "vehicle_b" else out_dir
            summaries.extend(simulate(scenario, where, replace(options, vehicle=vehicle), Path(cache),
                                      copy_map=False))
    write_manifest(out_dir / "corpus.json", plan.name, base_seed, summaries)
    return summaries


def copy_vehicle_files(vehicle: str, out_dir: Path) -> tuple[Path, Path]:
    """The vehicle's DBC and signal map into *out_dir* as ``vehicle.dbc`` / ``vehicle.signals.toml``,
    where ``replay`` finds them for the drives beside them (``replay.setup.vehicle_beside``)."""
    from sim.vehicle_signals import VEHICLES

    profile = VEHICLES[vehicle]
    out_dir.mkdir(parents=True, exist_ok=True)
    dbc, signals = out_dir / "vehicle.dbc", out_dir / "vehicle.signals.toml"
    shutil.copyfile(profile.dbc_path, dbc)
    shutil.copyfile(profile.signals_path, signals)
    return dbc, signals


def copy_maps(map_names: Sequence[str], out_dir: Path) -> list[Path]:
    """The OSM file of each distinct map in *map_names*, put into *out_dir* (see copy_map_beside)."""
    return [copy_map_beside(name, out_dir) for name in dict.fromkeys(map_names)]


def write_manifest(path: Path, name: str, seed: int, summaries: Sequence[DriveSummary]) -> None:
    manifest = {
        "corpus": name,
        "seed": seed,
        "drives": len(summaries),
        "minutes": round(sum(s.duration_s for s in summaries) / 60.0, 1),
        "maneuvers": maneuver_totals(summaries),
        "files": [
            {"drive": str(s.drive_path.relative_to(path.parent)), "labels": s.labels_path.name,
             "seconds": round(s.duration_s, 1),
             "maneuvers": dict(s.maneuvers)}
            for s in summaries
        ],
    }  # fmt: skip
    path.write_text(json.dumps(manifest, indent=1) + "\n")


# --- the bundled recordings -------------------------------------------------------------------


@dataclass(frozen=True)
class Recording:
    """A bundled drive: the scenario that makes it and what it must show."""

    stem: str
    scenario: Scenario
    camera: bool
    min_s: float
    max_s: float
    must_have: tuple[str, ...]
    min_intersections: int = 0


RECORDINGS: tuple[Recording, ...] = (
    Recording(
        "demo_helsinki",
        Scenario("helsinki", 1, 1, RouteRequirements(1600.0, 2600.0, 14, 2, 2), 2.0),
        camera=True, min_s=180.0, max_s=360.0,
        must_have=("LeftTurn", "RightTurn", "Stop", "LeftLaneChange", "RightLaneChange"),
        min_intersections=8,
    ),
    Recording(
        "short_city",
        Scenario("helsinki", 1, 1, RouteRequirements(250.0, 450.0, 3, 1, 0), 2.0),
        camera=True, min_s=30.0, max_s=60.0, must_have=("LeftTurn",),
    ),
    Recording(
        "short_highway",
        Scenario("e18", 1, 1, RouteRequirements(800.0, 3000.0, 2, 0, 0, True, ramp_to_ramp=True), 1.5),
        camera=True, min_s=30.0, max_s=100.0, must_have=("EnterHighway", "ExitHighway"),
    ),
)  # fmt: skip


def make_recording(
    rec: Recording, out_dir: Path, options: DriveOptions, cache: Path, attempts: int = 40
) -> DriveSummary:
    """Simulate seeds rec.seed, rec.seed+1, ... until one drive shows what *rec* requires.

    Candidates are judged on a camera-less run (fast); the chosen seed is then simulated again
    with the camera, which gives the same drive because everything is seeded.
    """
    for k in range(attempts):
        scenario = replace(rec.scenario, seed=rec.scenario.seed + k)
        with tempfile.TemporaryDirectory(prefix="replay-rec-") as tmp:
            try:
                (summary,) = simulate(scenario, Path(tmp), replace(options, camera=False), cache, False)
            except SimError as err:
                logger.info("%s seed %d: %s", rec.stem, scenario.seed, err)
                continue
        if not _suitable(rec, summary):
            logger.info("%s seed %d: %.0f s, %d intersections, %s: not suitable", rec.stem, scenario.seed,
                        summary.duration_s, summary.intersections, dict(summary.maneuvers))  # fmt: skip
            continue
        with tempfile.TemporaryDirectory(prefix="replay-rec-") as tmp:
            (summary,) = simulate(scenario, Path(tmp), replace(options, camera=rec.camera), cache, False)
            drive = out_dir / (rec.stem + summary.drive_path.name[len(summary.drive_path.stem) :])
            labels = out_dir / f"{rec.stem}.labels.csv"
            for old in (drive, labels):
                if old.is_dir():
                    shutil.rmtree(old)
                old.unlink(missing_ok=True)
            shutil.move(summary.drive_path, drive)
            shutil.move(summary.labels_path, labels)
        logger.info(
            "%s: seed %d, %.0f s, %s", rec.stem, scenario.seed, summary.duration_s, dict(summary.maneuvers)
        )
        return replace(summary, drive_path=drive, labels_path=labels)
    last = rec.scenario.seed + attempts - 1
    raise SimError(f"{rec.stem}: no seed in {rec.scenario.seed}..{last} gives a suitable drive")


def _suitable(rec: Recording, summary: DriveSummary) -> bool:
    return (
        rec.min_s <= summary.duration_s <= rec.max_s
        and all(summary.maneuvers[m] for m in rec.must_have)
        and summary.intersections >= rec.min_intersections
    )


def make_recordings(out_dir: Path, options: DriveOptions) -> list[DriveSummary]:
    """Make every drive of ``RECORDINGS`` in *out_dir*, their maps beside them, and recordings.json."""
    out_dir.mkdir(parents=True, exist_ok=True)
    copy_maps([rec.scenario.map_name for rec in RECORDINGS], out_dir)  # recordings/ has them already
    with tempfile.TemporaryDirectory(prefix="replay-sumo-") as cache:
        summaries = [make_recording(rec, out_dir, options, Path(cache)) for rec in RECORDINGS]
    (out_dir / "recordings.json").write_text(
        json.dumps(
            [
                {
                    "drive": s.drive_path.name,
                    "seconds": round(s.duration_s, 1),
                    "intersections": s.intersections,
                    "maneuvers": dict(s.maneuvers),
                }
                for s in summaries
            ],
            indent=1,
        )
        + "\n"
    )
    return summaries
