"""The ``replay simulate`` subcommand: arguments and entry point (wired in by replay.cli).

replay simulate --map helsinki --seed 1 --egos 2 --out-dir drives/     # ad-hoc drives
replay simulate --corpus train --seed 1 --out-dir corpus/train         # the training corpus
replay simulate --corpus heldout --seed 1 --out-dir corpus/heldout     # the held-out set
replay simulate --recordings --out-dir recordings/                     # the bundled drives
"""

from __future__ import annotations

import argparse
import logging
import sys
import tempfile
from dataclasses import replace
from pathlib import Path

from sim.drive import DriveOptions
from sim.gps_model import GpsErrorModel

logger = logging.getLogger(__name__)


def _positive_int(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {value}")
    return value


def add_simulate_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the options of ``replay simulate`` to *parser*."""
    parser.add_argument(
        "--map",
        default="helsinki",
        help="bundled map (helsinki, e18), a generated motorway (e18-motorway, curved-motorway), a "
        "SUMO-shipped area (braunschweig, a10-kw, berlin-adlershof) or an OSM file (.osm.pbf / .osm); "
        "default helsinki",
    )
    parser.add_argument(
        "--seed", type=int, default=1, help="seed of routes, traffic and sensor noise (default 1)"
    )
    parser.add_argument(
        "--duration",
        type=float,
        default=1200.0,
        help="longest simulated time in seconds; egos still driving then are cut (default 1200)",
    )
    parser.add_argument(
        "--egos", type=_positive_int, default=1, help="ego vehicles, one drive each (default 1)"
    )
    parser.add_argument(
        "--out-dir",
        type=Path,
        default=Path("."),
        help="where drives, labels and the map file they use (for replay's roadway condition) are written",
    )
    parser.add_argument(
        "--camera",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="render a front camera (default: on for single drives, off for corpora)",
    )
    parser.add_argument(
        "--gps-sigma",
        type=float,
        default=GpsErrorModel().sigma_m,
        help="GPS error standard deviation per horizontal axis in metres (default %(default)s)",
    )
    parser.add_argument(
        "--format",
        choices=("mcap", "rosbag2", "ros1"),
        default="mcap",
        dest="drive_format",
        help="drive container (default mcap)",
    )
    group = parser.add_mutually_exclusive_group()
    group.add_argument(
        "--corpus",
        choices=("train", "heldout", "fleet-train", "fleet-heldout"),
        help="generate a whole seeded corpus instead of --egos drives on --map (fleet-*: seven map "
        "areas, varied drivers, two vehicles; vehicle B's drives go to OUT_DIR/vehicle_b)",
    )
    group.add_argument(
        "--recordings", action="store_true", help="regenerate the bundled demo and test drives (recordings/)"
    )
    parser.add_argument("--vehicle", choices=("reference", "vehicle_b"), default="reference",
                        help="the simulated car whose CAN bus is written (default: the reference vehicle)")
    parser.add_argument("--label-convention", choices=("braking-merge", "standing-link"),
                        default="braking-merge",
                        help="convention of <stem>.labels.csv; the other goes to <stem>.labels.<name>.csv")
    parser.add_argument("--min-route-m", type=float, default=None, help="shortest ego route in metres")
    parser.add_argument("--max-route-m", type=float, default=None, help="longest ego route in metres")
    parser.add_argument("-v", "--verbose", action="store_true", help="log each simulation and drive")
    parser.add_argument("-q", "--quiet", action="store_true", help="log warnings only")


def run_simulate(args: argparse.Namespace) -> int:
    """Run ``replay simulate``; library errors propagate (the CLI maps SimError to exit code 2)."""
    from sim.corpus import CITY_ROUTE, CORPUS_PLANS, DEFAULT_ROUTES, generate_corpus, make_recordings
    from sim.simulate import Scenario, maneuver_totals, simulate

    camera = args.camera if args.camera is not None else args.corpus is None
    options = DriveOptions(fmt=args.drive_format, camera=camera, gps=GpsErrorModel(sigma_m=args.gps_sigma),
                           vehicle=args.vehicle, convention=args.label_convention)
    if args.corpus:
        summaries = generate_corpus(CORPUS_PLANS[args.corpus], args.seed, args.out_dir, options)
    elif args.recordings:
        summaries = make_recordings(args.out_dir, options)
    else:
        route = DEFAULT_ROUTES.get(args.map, CITY_ROUTE)
        if args.min_route_m is not None:
            route = replace(route, min_length_m=args.min_route_m)
        if args.max_route_m is not None:
            route = replace(route, max_length_m=args.max_route_m)
        scenario = Scenario(args.map, args.seed, args.egos, route, max_duration_s=args.duration)
        with tempfile.TemporaryDirectory(prefix="replay-sumo-") as cache:
            summaries = simulate(scenario, args.out_dir, options, Path(cache))
        if args.vehicle != "reference":
            from sim.corpus import copy_vehicle_files

            copy_vehicle_files(args.vehicle, args.out_dir)
    out = sys.stdout
    for s in summaries:
        labels = ", ".join(f"{k} {v}" for k, v in sorted(s.maneuvers.items()))
        out.write(f"{s.drive_path}  {s.duration_s:.0f} s  {s.intersections} intersections  {labels}\n")
    minutes = sum(s.duration_s for s in summaries) / 60.0
    totals = ", ".join(f"{k} {v}" for k, v in sorted(maneuver_totals(summaries).items()))
    out.write(f"{len(summaries)} drives, {minutes:.1f} min: {totals}\n")
    return 0


def main(argv: list[str] | None = None) -> int:
    """Standalone entry: ``python -m sim.cli ...`` (the same as ``replay simulate``)."""
    parser = argparse.ArgumentParser(prog="replay simulate", description="Simulate drives with SUMO.")
    add_simulate_arguments(parser)
    args = parser.parse_args(argv)
    logging.basicConfig(
        level=logging.INFO if args.verbose else logging.WARNING, format="%(levelname)s %(message)s"
    )
    from sim.errors import SimError

    try:
        return run_simulate(args)
    except SimError as err:
        sys.stderr.write(f"replay simulate: {err}\n")
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
