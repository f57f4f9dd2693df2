"""Seeded plans of simulations: the training corpus, the held-out set and the bundled recordings.

The corpora are generated, never committed: ``replay simulate --corpus train --out-dir corpus/train``.
Both use the two bundled maps; city drives come from the Helsinki extract, highway drives (ramps,
motorway lane changes) from the E18 interchange. The held-out set uses disjoint seeds, so its
routes, traffic, sensor noise and GPS error differ from training.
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
from sim.simulate import Scenario, maneuver_totals, simulate
from sim.traffic import RouteRequirements

logger = logging.getLogger(__name__)

CITY_ROUTE = RouteRequirements(min_length_m=1500.0, max_length_m=3000.0, min_junctions=10)
HIGHWAY_ROUTE = RouteRequirements(
    min_length_m=2500.0, max_length_m=7000.0, min_junctions=4, min_left_turns=0, min_right_turns=0, motorway=True
)


@dataclass(frozen=True)
class CorpusPlan:
    """Simulations to run: (map, seed) pairs with a number of egos each."""

    name: str
    city_seeds: tuple[int, ...]
    highway_seeds: tuple[int, ...]
    city_egos: int = 4
    highway_egos: int = 6

    def scenarios(self, base_seed: int) -> list[Scenario]:
        city = [
            Scenario("helsinki", base_seed + s, self.city_egos, CITY_ROUTE, 2.0, name_prefix=self.name)
            for s in self.city_seeds
        ]
        highway = [
            Scenario("e18", base_seed + s, self.highway_egos, HIGHWAY_ROUTE, 1.5, name_prefix=self.name)
            for s in self.highway_seeds
        ]
        return city + highway


#: Seed offsets per corpus; ``--seed`` is added, and train/heldout offsets never collide.
CORPUS_PLANS: dict[str, CorpusPlan] = {
    "train": CorpusPlan("train", city_seeds=(100, 101, 102, 103), highway_seeds=(200, 201, 202, 203)),
    "heldout": CorpusPlan("heldout", city_seeds=(500, 501), highway_seeds=(600, 601)),
}


def generate_corpus(plan: CorpusPlan, base_seed: int, out_dir: Path, options: DriveOptions) -> list[DriveSummary]:
    """Run every scenario of *plan* and write ``corpus.json`` (drives, durations, label counts)."""
    summaries: list[DriveSummary] = []
    cache = out_dir / ".sumo-cache"
    for scenario in plan.scenarios(base_seed):
        summaries.extend(simulate(scenario, out_dir, options, cache))
    shutil.rmtree(cache, ignore_errors=True)
    write_manifest(out_dir / "corpus.json", plan.name, base_seed, summaries)
    return summaries


def write_manifest(path: Path, name: str, seed: int, summaries: Sequence[DriveSummary]) -> None:
    manifest = {
        "corpus": name,
        "seed": seed,
        "drives": len(summaries),
        "minutes": round(sum(s.duration_s for s in summaries) / 60.0, 1),
        "maneuvers": maneuver_totals(summaries),
        "files": [
            {"drive": s.drive_path.name, "labels": s.labels_path.name, "seconds": round(s.duration_s, 1),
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
        Scenario("helsinki", 7, 1, RouteRequirements(1600.0, 2600.0, 14, 2, 2), 2.0),
        camera=True, min_s=180.0, max_s=360.0,
        must_have=("LeftTurn", "RightTurn", "Stop", "LeftLaneChange", "RightLaneChange"),
        min_intersections=8,
    ),
    Recording(
        "short_city",
        Scenario("helsinki", 3, 1, RouteRequirements(250.0, 450.0, 3, 1, 0), 2.0),
        camera=True, min_s=30.0, max_s=60.0, must_have=("LeftTurn",),
    ),
    Recording(
        "short_highway",
        Scenario("e18", 5, 1, RouteRequirements(1500.0, 2600.0, 2, 0, 0, motorway=True), 1.5),
        camera=False, min_s=30.0, max_s=100.0, must_have=("EnterHighway", "ExitHighway"),
    ),
)  # fmt: skip


def make_recording(rec: Recording, out_dir: Path, options: DriveOptions, attempts: int = 40) -> DriveSummary:
    """Simulate seeds rec.seed, rec.seed+1, ... until one drive shows what *rec* requires."""
    options = replace(options, camera=rec.camera)
    for k in range(attempts):
        scenario = replace(rec.scenario, seed=rec.scenario.seed + k)
        with tempfile.TemporaryDirectory(prefix="replay-rec-") as tmp:
            try:
                (summary,) = simulate(scenario, Path(tmp), options, out_dir / ".sumo-cache")
            except SimError as err:
                logger.info("%s seed %d: %s", rec.stem, scenario.seed, err)
                continue
            ok = (
                rec.min_s <= summary.duration_s <= rec.max_s
                and all(summary.maneuvers[m] for m in rec.must_have)
                and summary.intersections >= rec.min_intersections
            )
            if not ok:
                logger.info("%s seed %d: %.0f s, %s: not suitable", rec.stem, scenario.seed,
                            summary.duration_s, dict(summary.maneuvers))  # fmt: skip
                continue
            drive = out_dir / (rec.stem + summary.drive_path.name[len(summary.drive_path.stem):])
            labels = out_dir / f"{rec.stem}.labels.csv"
            for old in (drive, labels):
                if old.is_dir():
                    shutil.rmtree(old)
                old.unlink(missing_ok=True)
            shutil.move(summary.drive_path, drive)
            shutil.move(summary.labels_path, labels)
            logger.info("%s: seed %d, %.0f s, %s", rec.stem, scenario.seed, summary.duration_s, dict(summary.maneuvers))
            return replace(summary, drive_path=drive, labels_path=labels)
    raise SimError(f"{rec.stem}: no seed in {rec.scenario.seed}..{rec.scenario.seed + attempts - 1} gives a suitable drive")


def make_recordings(out_dir: Path, options: DriveOptions) -> list[DriveSummary]:
    out_dir.mkdir(parents=True, exist_ok=True)
    summaries = [make_recording(rec, out_dir, options) for rec in RECORDINGS]
    shutil.rmtree(out_dir / ".sumo-cache", ignore_errors=True)
    (out_dir / "recordings.json").write_text(
        json.dumps([{"drive": s.drive_path.name, "seconds": round(s.duration_s, 1), "intersections": s.intersections,
                     "maneuvers": dict(s.maneuvers)} for s in summaries], indent=1) + "\n"  # fmt: skip
    )
    return summaries
