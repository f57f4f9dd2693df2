"""The `replay` command line: `replay DRIVE`, `replay simulate`, `replay train`, `replay eval`.

The CLI alone turns known errors into a one-line message and an exit code (contract: 0 success,
2 bad input or usage, 1 internal error with its traceback). Heavy imports (rerun, hmmlearn, SUMO)
happen lazily inside the commands so `replay --help` is instant.
"""

from __future__ import annotations

import argparse
import logging
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

from replay.errors import UsageError

log = logging.getLogger(__name__)

EPILOG = """\
other commands:
  replay simulate ...   make drives with the SUMO traffic simulator (needs the `sim` extra)
  replay train ...      train metastate HMMs on labelled drives
  replay eval ...       score the estimator on labelled drives
run `replay COMMAND --help` for each.

exit codes: 0 success, 2 bad input or usage, 1 internal error.
"""


def _topic_override(text: str) -> tuple[str, str]:
    role, sep, name = text.partition("=")
    if not sep or not role or not name:
        raise argparse.ArgumentTypeError(f"expected ROLE=/topic/name, got {text!r}")
    return role.strip(), name.strip()


def _positive_float(text: str) -> float:
    value = float(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {text!r}")
    return value


def add_estimator_options(parser: argparse.ArgumentParser) -> None:
    """Options shared by `replay`, `replay eval` (and the inputs of `replay train`)."""
    inputs = parser.add_argument_group("inputs")
    inputs.add_argument("--map", type=Path, help="OpenStreetMap extract (.osm.pbf / .osm); default: "
                        "a map beside the drive whose area contains the drive's first GPS fix")
    inputs.add_argument("--models", type=Path, help="metastate model file from `replay train` "
                        "(default: the shipped models)")
    inputs.add_argument("--dbc", type=Path, help="DBC file of the vehicle (default: the reference vehicle)")
    inputs.add_argument("--signals", type=Path,
                        help="signal map TOML for the DBC (default: the reference vehicle's)")
    inputs.add_argument("--dss-config", type=Path, help="DSS configuration TOML (default: the shipped one)")
    inputs.add_argument("--topic", action="append", type=_topic_override, default=[], metavar="ROLE=NAME",
                        help="use topic NAME for ROLE (gps, can, camera, ecs, tcs); repeatable")
    est = parser.add_argument_group("estimator")
    est.add_argument("--dss-mode", choices=("reset", "carry"), default=None,
                     help="reset: the paper's reset at every graft/prune; carry: keep the evidence "
                     "across grafts and prunes (default: carry)")
    est.add_argument("--window", type=float, default=None, metavar="SECONDS",
                     help="score each metastate on a sliding window of this many seconds; 0 = since the "
                     "last reset, as in the paper (default: the tuned window)")
    est.add_argument("--rate", type=_positive_float, default=10.0, metavar="HZ",
                     help="observation frame rate (default: 10, as in the paper)")
    est.add_argument("--ecs", default=None, help="environment condition for the whole drive (default: Dry, "
                     "or the drive's ECS topic)")
    est.add_argument("--tcs", default=None, help="traffic condition for the whole drive (default: FreeFlow, "
                     "or the drive's TCS topic)")


def build_replay_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="replay",
        description="Replay a drive log (MCAP, rosbag2 directory or ROS 1 bag) through the extended "
        "HSS+HMM driver-behaviour estimator and write a Rerun recording (.rrd).",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("drive", type=Path, help="the drive: .mcap file, rosbag2 directory or .bag file")
    parser.add_argument("-o", "--output", type=Path, help="output .rrd (default: DRIVE with suffix .rrd)")
    parser.add_argument("--labels", type=Path, help="ground-truth CSV (default: <drive stem>.labels.csv "
                        "beside the drive, when present)")
    add_estimator_options(parser)
    view = parser.add_argument_group("viewing")
    view.add_argument("--spawn", action="store_true", help="also stream to a Rerun viewer spawned now")
    view.add_argument("--serve", action="store_true", help="also serve the recording over gRPC for a "
                      "viewer to connect to (kept open until Ctrl-C)")
    parser.add_argument("-q", "--quiet", action="store_true", help="no progress bar or summary")
    parser.add_argument("-v", "--verbose", action="store_true", help="debug logging")
    return parser


def build_train_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="replay train",
        description="Train one Gaussian-mixture HMM per maneuver (Baum-Welch) and the metastate FSM on "
        "labelled drives; write a model file (.npz arrays + JSON metadata, never a pickle).",
    )
    parser.add_argument("drives", nargs="+", type=Path,
                        help="labelled drives (<stem>.labels.csv beside each)")
    parser.add_argument("-o", "--output", type=Path, required=True, help="model file to write (.npz)")
    parser.add_argument("--dbc", type=Path, help="DBC file (default: the reference vehicle)")
    parser.add_argument("--signals", type=Path, help="signal map TOML (default: the reference vehicle's)")
    parser.add_argument("--topic", action="append", type=_topic_override, default=[], metavar="ROLE=NAME")
    parser.add_argument("--rate", type=_positive_float, default=10.0, metavar="HZ")
    parser.add_argument("--seed", type=int, default=0, help="random seed of Baum-Welch initialisation")
    parser.add_argument("--states", type=int, default=None, help="hidden states per metastate HMM")
    parser.add_argument("--mix", type=int, default=None, help="Gaussian mixture components per state")
    parser.add_argument("--min-examples", type=int, default=None,
                        help="fewest labelled examples a maneuver needs")
    parser.add_argument("-q", "--quiet", action="store_true")
    parser.add_argument("-v", "--verbose", action="store_true")
    return parser


def build_eval_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="replay eval",
        description="Run the estimator over labelled drives and report frame accuracy, per-maneuver "
        "precision/recall/F1, event detection and latency, and the confusion matrix.",
    )
    parser.add_argument("drives", nargs="+", type=Path, help="labelled drives")
    parser.add_argument("--json", action="store_true", help="print one JSON object (the contract's shape)")
    parser.add_argument("--mismatches", type=Path, help="write every misclassified stretch to this CSV")
    add_estimator_options(parser)
    parser.add_argument("-q", "--quiet", action="store_true")
    parser.add_argument("-v", "--verbose", action="store_true")
    return parser


def _setup_logging(verbose: bool, quiet: bool) -> None:
    level = logging.DEBUG if verbose else (logging.ERROR if quiet else logging.WARNING)
    logging.basicConfig(level=level, format="replay: %(levelname)s: %(message)s")


def _run_replay(argv: Sequence[str]) -> int:
    args = build_replay_parser().parse_args(argv)
    _setup_logging(args.verbose, args.quiet)
    from replay.run import replay_command

    return replay_command(args)


def _run_train(argv: Sequence[str]) -> int:
    args = build_train_parser().parse_args(argv)
    _setup_logging(args.verbose, args.quiet)
    from replay.train_command import train_command

    return train_command(args)


def _run_eval(argv: Sequence[str]) -> int:
    args = build_eval_parser().parse_args(argv)
    _setup_logging(args.verbose, args.quiet)
    from replay.eval_command import eval_command

    return eval_command(args)


def _run_simulate(argv: Sequence[str]) -> int:
    try:
        from sim.cli import add_simulate_arguments, run_simulate
    except ImportError as err:
        raise UsageError(f"`replay simulate` needs the sim extra (pip install '.[sim]'): {err}") from err
    parser = argparse.ArgumentParser(
        prog="replay simulate",
        description="Simulate drives with SUMO on a real OpenStreetMap extract and write them in the "
        "contract's format (NavSatFix, raw CAN of the reference vehicle, camera, labels CSV).",
    )
    add_simulate_arguments(parser)
    args = parser.parse_args(argv)
    _setup_logging(getattr(args, "verbose", False), getattr(args, "quiet", False))
    return run_simulate(args)


COMMANDS: dict[str, Callable[[Sequence[str]], int]] = {
    "simulate": _run_simulate,
    "train": _run_train,
    "eval": _run_eval,
}


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the `replay` console script."""
    from estimator.errors import EstimatorError
    from geo.errors import GeoError
    from replay.errors import ReplayError

    args = list(sys.argv[1:] if argv is None else argv)
    command = COMMANDS.get(args[0], _run_replay) if args else _run_replay
    if args and args[0] in COMMANDS:
        args = args[1:]
    try:
        return command(args)
    except (ReplayError, EstimatorError, GeoError) as err:
        print(f"replay: error: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("replay: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
