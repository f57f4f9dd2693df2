"""The `replay` command line: `replay DRIVE`, `replay simulate`, `replay train`, `replay eval`.

The CLI alone turns known errors into a one-line message and an exit code (contract: 0 success,
2 bad input or usage, 3 some drives of a multi-drive command failed, 1 internal error with its
traceback, 128 + N stopped by signal N: SIGTERM and SIGHUP end a run as Ctrl-C does, see
:func:`replay.outputs.interrupt_on_signals`). Heavy imports (rerun, hmmlearn, SUMO)
happen lazily inside the commands so `replay --help` is instant.
"""

from __future__ import annotations

import argparse
import contextlib
import logging
import os
import signal
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from replay.errors import UsageError

if TYPE_CHECKING:
    from replay.settings import Settings

log = logging.getLogger(__name__)

EPILOG = """\
other commands:
  replay simulate ...   make drives with the SUMO traffic simulator (needs the `sim` extra)
  replay train ...      train metastate HMMs on labelled drives
  replay eval ...       score the estimator on labelled drives
  replay batch ...      a fleet of drives into recordings and Parquet tables, on Ray
  replay compare ...    one drive through two estimators into one recording (which one is right)
run `replay COMMAND --help` for each.

exit codes: 0 success, 2 bad input or usage, 3 some drives of a multi-drive command failed (each
named, the others reported), 1 internal error, 128+N stopped by signal N (130 Ctrl-C, 143 SIGTERM,
129 SIGHUP; no partial output is left).
"""


class DefaultsFormatter(argparse.RawDescriptionHelpFormatter):
    """Every option's help ends with its default: the text's own ``default: ...`` when it has one
    (a default described in words), else the value argparse holds (none / off / the value)."""

    def _get_help_string(self, action: argparse.Action) -> str | None:
        text = action.help or ""
        if (not action.option_strings or action.required or "default" in text.lower()
                or action.default is argparse.SUPPRESS or (action.nargs == 0 and action.const is None)):
            return text
        default = action.default
        shown = "off" if default is False else "none" if default is None or default == [] else "%(default)s"
        return f"{text} (default: {shown})"


def _topic_override(text: str) -> tuple[str, str]:
    role, sep, name = text.partition("=")
    if not sep or not role or not name:
        raise argparse.ArgumentTypeError(f"expected ROLE=/topic/name, got {text!r}")
    return role.strip(), name.strip()


def _setting(dotted: str) -> Callable[[str], float]:
    """An argparse type for a number that sets the field *dotted* of the settings tree: finite and
    in the field's range, checked by the tree itself (ranges are defined once, in replay/settings.py)."""

    def parse(text: str) -> float:
        from replay.settings import Settings, SettingsError

        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
        try:
            Settings().with_overrides({dotted: value})
        except SettingsError as err:  # "... [align] rate_hz = 1e7 is out of range [0.1, 1000]"
            reason = str(err).partition(f"{dotted.partition('.')[2]} = {value!r}")[2] or f": {err}"
            raise argparse.ArgumentTypeError(f"{text!r}{reason} ({dotted})") from None
        return value

    parse.__name__ = dotted  # argparse names the type in its messages
    return parse


def _int_in(lo: int, hi: int) -> Callable[[str], int]:
    """An argparse type for an integer in ``[lo, hi]``."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
        if not lo <= value <= hi:
            raise argparse.ArgumentTypeError(f"{text!r} is out of range [{lo}, {hi}]")
        return value

    parse.__name__ = "integer"
    return parse


def _ip_address(text: str) -> str:
    """``--bind``: an IPv4 or IPv6 address (what the gRPC server can listen on), not a host name."""
    import ipaddress

    try:
        return str(ipaddress.ip_address(text))
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an IP address: {text!r} (e.g. 127.0.0.1, 0.0.0.0, ::1)") \
            from None


def _assignment(text: str) -> tuple[str, object]:
    from replay.settings import parse_assignment

    try:
        return parse_assignment(text)
    except ValueError as err:
        raise argparse.ArgumentTypeError(str(err)) from None


def _defaults() -> Settings:
    from replay.settings import Settings

    return Settings()


def settings_options() -> argparse.ArgumentParser:
    """The estimator's settings: ``--config`` and the options that override single fields."""
    defaults = _defaults()
    parser = argparse.ArgumentParser(add_help=False)
    est = parser.add_argument_group("estimator settings (defaults defined once in replay/settings.py)")
    # action="append": `replay compare` and `replay eval` take each of these twice (one per side);
    # every other command takes one (replay.compare.split_sides turns the lists into values)
    est.add_argument("--config", type=Path, metavar="TOML", action="append",
                     help="settings file with [align], [css], [rcs], [dss] tables (replay/settings.py); "
                     "options below override it (default: none, every setting at its default)")
    est.add_argument("--set", action="append", type=_assignment, default=[], metavar="SECTION.KEY=VALUE",
                     help="override one setting, e.g. --set dss.switch_margin=4 (repeatable; comparing two "
                     "estimators, --set b:dss.switch_margin=4 sets side b only; default: none)")
    est.add_argument("--dss-mode", choices=("reset", "carry"), default=None, action="append",
                     help="reset: the paper's reset at every graft/prune; carry: keep the evidence across "
                     f"them (default: {defaults.dss.mode})")
    est.add_argument("--window", type=_setting("dss.window_s"), default=None, metavar="SECONDS",
                     action="append",
                     help="score each metastate on a sliding window of this many seconds; 0 = since the "
                     f"last reset, as in the paper (default: {defaults.dss.window_s:g})")
    est.add_argument("--rate", type=_setting("align.rate_hz"), default=None, metavar="HZ", action="append",
                     help="observation frame rate (default: "
                     f"{defaults.align.rate_hz:g}, as in the paper)")
    return parser


def input_options(*, models: bool = True) -> argparse.ArgumentParser:
    """The vehicle and map inputs shared by every command that reads drives."""
    parser = argparse.ArgumentParser(add_help=False)
    inputs = parser.add_argument_group("inputs")
    inputs.add_argument("--map", type=Path, help="OpenStreetMap extract (.osm.pbf / .osm); default: "
                        "a map beside the drive whose area contains the drive's first GPS fix")
    if models:
        inputs.add_argument("--models", type=Path, action="append", help="metastate model file from "
                            "`replay train` (default: the shipped estimator/data/models.npz; twice with "
                            "`replay compare` / `replay eval`: compare two)")
        inputs.add_argument("--dss-config", type=Path, action="append",
                            help="DSS configuration TOML (default: the shipped estimator/data/dss.toml)")
    inputs.add_argument("--dbc", type=Path, help="DBC file of the vehicle (default: the reference vehicle)")
    inputs.add_argument("--signals", type=Path,
                        help="signal map TOML for the DBC (default: the reference vehicle's)")
    inputs.add_argument("--topic", action="append", type=_topic_override, default=[], metavar="ROLE=NAME",
                        help="use topic NAME for ROLE (gps, can, camera, imu, ecs, tcs); repeatable")
    inputs.add_argument("--ecs", default=None, help="environment condition for the whole drive (default: "
                        "Dry, or the drive's ECS topic)")
    inputs.add_argument("--tcs", default=None, help="traffic condition for the whole drive (default: "
                        "FreeFlow, or the drive's TCS topic)")
    return parser


def common_options() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(add_help=False)
    parser.add_argument("-q", "--quiet", action="store_true", help="no progress bar or summary")
    parser.add_argument("-v", "--verbose", action="store_true", help="debug logging")
    return parser


def build_replay_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="replay",
        description="Replay a drive log (MCAP, rosbag2 directory or ROS 1 bag) through the extended "
        "HSS+HMM driver-behaviour estimator and write a Rerun recording (.rrd).",
        epilog=EPILOG,
        formatter_class=DefaultsFormatter,
        parents=[input_options(), settings_options(), common_options()],
    )
    parser.add_argument("--version", action="version", version=f"replay {_version()}")
    parser.add_argument("drives", nargs="+", metavar="DRIVE", help="the drive: .mcap file, rosbag2 directory "
                        "or .bag file; or several (folders, quoted globs, @list.txt, s3:// URLs), each "
                        "written beside its drive")
    parser.add_argument("-o", "--output", type=Path, help="output .rrd (default: DRIVE with suffix .rrd)")
    parser.add_argument("--strict", action="store_true",
                        help="with several drives: exit 2 when any fails (default: the others run, exit 3)")
    parser.add_argument("--storage-options", default=None, metavar="JSON",
                        help="fsspec options for object-store URLs")
    parser.add_argument("--labels", type=Path, help="ground-truth CSV (default: <drive stem>.labels.csv "
                        "beside the drive, when present)")
    view = parser.add_argument_group("viewing")
    view.add_argument("--spawn", action="store_true", help="also stream to a Rerun viewer spawned now")
    view.add_argument("--serve", action="store_true", help="also serve the recording over gRPC for a "
                      "viewer to connect to (kept open until Ctrl-C)")
    view.add_argument("--no-tiles", action="store_true",
                      help="for offline viewing: show the map and track in local metres instead of on "
                      "online map tiles (Rerun's map view always fetches OpenStreetMap tiles)")
    view.add_argument("--bind", default="127.0.0.1", metavar="ADDR", type=_ip_address,
                      help="address --serve listens on (default: 127.0.0.1, this machine only). The "
                      "recording holds the GPS track and camera images, personal data, and the server has "
                      "no authentication: 0.0.0.0 exposes it to everyone who can reach this machine")
    return parser


def _version() -> str:
    from replay.provenance import tool_version

    return tool_version()


def build_train_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="replay train",
        description="Train one Gaussian-mixture HMM per maneuver (Baum-Welch) and the metastate FSM on "
        "labelled drives; write a model file (.npz arrays + JSON metadata, never a pickle).",
        parents=[input_options(models=False), settings_options(), fleet_options(), common_options()],
        formatter_class=DefaultsFormatter,
    )
    parser.add_argument("drives", nargs="+",
                        help="labelled " + DRIVES_HELP + " (<stem>.labels.csv beside each)")
    parser.add_argument("-o", "--output", type=Path, required=True, help="model file to write (.npz)")
    parser.add_argument("--seed", type=_int_in(0, 2**32 - 1), default=0,
                        help="random seed of Baum-Welch initialisation")
    parser.add_argument("--strict", action="store_true",
                        help="stop with exit 2 at the first drive that cannot be read, writing no model "
                        "(default: train on the others, exit 3)")
    parser.add_argument("--without-map-features", action="store_true",
                        help="train on the features of the CAN and the Kalman state only (feature set 1): "
                        "models for drives without a map (models trained with map features lose most "
                        "of their accuracy without one)")
    parser.add_argument("--no-arbiter", action="store_true",
                        help="train no arbiter: the carry DSS's estimate is then its posterior's argmax "
                        "(estimator/arbiter.py; by default it is fitted on the same drives after the HMMs)")
    parser.add_argument("--dss-config", type=Path, action="append",
                        help="DSS configuration TOML the arbiter is fitted under, as the replay will run "
                        "(default: the shipped estimator/data/dss.toml)")
    from estimator.training import TrainingConfig

    config = TrainingConfig()
    by_maneuver = ", ".join(f"{m} {n}" for m, n in config.n_states_by_maneuver.items())
    parser.add_argument("--states", type=_int_in(1, 50), default=None, help="hidden states per metastate HMM "
                        f"(default: {config.n_states}" + (f"; {by_maneuver}" if by_maneuver else "")
                        + ", estimator/training.py TrainingConfig)")
    parser.add_argument("--mix", type=_int_in(1, 50), default=None,
                        help=f"Gaussian mixture components per state (default: {config.n_mix})")
    parser.add_argument("--min-examples", type=_int_in(1, 1_000_000), default=None,
                        help="fewest labelled examples (segments) a maneuver needs; every maneuver with "
                        f"fewer is named at once (default: {config.min_examples})")
    return parser


def fleet_options() -> argparse.ArgumentParser:
    """Where a fleet's drives run (Ray; see replay/fleet/engine.py)."""
    parser = argparse.ArgumentParser(add_help=False)
    fleet = parser.add_argument_group("fleet (Ray, the `fleet` extra)")
    fleet.add_argument("--workers", type=int, default=None, metavar="N",
                       help="worker processes of a local Ray cluster (default: all cores; 1 = in this "
                       "process)")
    fleet.add_argument("--address", default=None, metavar="auto|ray://HOST:PORT",
                       help="run on an existing Ray cluster instead (every node needs this package)")
    fleet.add_argument("--storage-options", default=None, metavar="JSON",
                       help="fsspec options for object-store URLs, e.g. "
                       '\'{"client_kwargs": {"endpoint_url": "http://127.0.0.1:9000"}}\'')
    return parser


DRIVES_HELP = ("drives: .mcap files, rosbag2 directories, .bag files, folders (searched recursively), "
               "quoted glob patterns, @list.txt files, or object-store URLs (s3://bucket/prefix/)")


def build_batch_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="replay batch",
        description="Replay a fleet of drives into recordings and tables (Parquet) under one folder, "
        "in parallel on Ray; resumable (unchanged drives are skipped).",
        parents=[input_options(), settings_options(), fleet_options(), common_options()],
        formatter_class=DefaultsFormatter,
    )
    parser.add_argument("drives", nargs="+", help=DRIVES_HELP)
    parser.add_argument("--out-dir", required=True, help="output folder or object-store URL (layout: "
                        "replay/fleet/batch.py and the README)")
    parser.add_argument("--force", action="store_true", help="redo drives whose outputs are up to date")
    parser.add_argument("--no-recordings", action="store_true", help="tables only, no .rrd files")
    parser.add_argument("--mcap-out", action="store_true", help="also write the estimate, log-likelihoods, "
                        "RC and events as MCAP topics (recordings/<drive>.replay.mcap)")
    parser.add_argument("--strict", action="store_true",
                        help="exit 2 when any drive fails (default: the others are kept, exit 3)")
    return parser


def build_eval_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="replay eval",
        description="Run the estimator over labelled drives and report frame accuracy, per-maneuver "
        "precision/recall/F1, event detection and latency, and the confusion matrix.",
        parents=[input_options(), settings_options(), fleet_options(), common_options()],
        formatter_class=DefaultsFormatter,
    )
    parser.add_argument("drives", nargs="+", help="labelled " + DRIVES_HELP)
    parser.add_argument("--json", action="store_true", help="print one JSON object (the contract's shape)")
    parser.add_argument("--mismatches", type=Path, help="write every misclassified stretch to this CSV, "
                        "with why the estimate won (comparing two estimators: one CSV per side)")
    parser.add_argument("--report", type=Path, metavar="DIR", help="also write an HTML report with "
                        "figures to DIR (viewable offline; DIR/index.html)")
    parser.add_argument("--name", action="append", metavar="NAME", help="comparing two estimators (an option "
                        "above given twice): their names, twice (default: from what differs, else a and b)")
    parser.add_argument("--strict", action="store_true",
                        help="exit 2 when any drive fails, and write no --mismatches file (default: report "
                        "the others, exit 3)")
    return parser


def build_compare_parser() -> argparse.ArgumentParser:
    from replay.compare import build_compare_parser as build

    parser = build([input_options(), settings_options(), common_options()], DefaultsFormatter)
    parser.add_argument("--name", action="append", metavar="NAME",
                        help="the two sides' names, twice (default: from what differs, else a and b)")
    return parser


def parse_one_side(parser: argparse.ArgumentParser, argv: Sequence[str]) -> argparse.Namespace:
    """Parse a single-estimator command line (an option given twice is an error naming compare)."""
    from replay.compare import split_sides

    sides, _ = split_sides(parser.parse_args(argv), max_sides=1)
    return sides[0]


def _setup_logging(verbose: bool, quiet: bool) -> None:
    from replay.terminal import configure

    configure(verbose=verbose, quiet=quiet)  # each warning once on the terminal; -q: errors only


def _run_replay(argv: Sequence[str]) -> int:
    args = parse_one_side(build_replay_parser(), argv)
    _setup_logging(args.verbose, args.quiet)
    from replay.run import replay_command

    return replay_command(args)


def _run_train(argv: Sequence[str]) -> int:
    args = parse_one_side(build_train_parser(), argv)
    _setup_logging(args.verbose, args.quiet)
    from replay.train_command import train_command

    return train_command(args)


def _run_eval(argv: Sequence[str]) -> int:
    args = build_eval_parser().parse_args(argv)
    _setup_logging(args.verbose, args.quiet)
    from replay.compare import compare_eval_command, split_sides
    from replay.eval_command import eval_command

    if args.report is not None:
        from replay.report import check_dependencies

        check_dependencies()
    sides, names = split_sides(args)
    if len(sides) == 2:  # two estimators: both figure sets and their differences
        return compare_eval_command(sides, names, args)
    return eval_command(sides[0])


def _run_compare(argv: Sequence[str]) -> int:
    args = build_compare_parser().parse_args(argv)
    _setup_logging(args.verbose, args.quiet)
    from replay.compare import compare_command

    return compare_command(args)


def _run_batch(argv: Sequence[str]) -> int:
    args = parse_one_side(build_batch_parser(), argv)
    _setup_logging(args.verbose, args.quiet)
    from replay.fleet.batch import batch_command

    return batch_command(args)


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
    "batch": _run_batch,
    "compare": _run_compare,
}


def single_threaded_blas() -> None:
    """One BLAS thread: the estimator's matrices are tiny (8 metastates x 4 states), and a
    multi-threaded BLAS only adds thread hand-offs to every small product (measured: emissions 10x
    slower on two busy cores). Must run before numpy is imported; a user's own setting wins."""
    for variable in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(variable, "1")


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the `replay` console script."""
    single_threaded_blas()
    from estimator.errors import EstimatorError
    from geo.errors import GeoError
    from replay.errors import ReplayError
    from replay.outputs import interrupt_exit_code, interrupt_on_signals

    args = list(sys.argv[1:] if argv is None else argv)
    command = COMMANDS.get(args[0], _run_replay) if args else _run_replay
    if argv is None and command is _run_replay:  # the console script: the process ends after it
        from replay.run import StartUpHeap

        StartUpHeap.enabled = True
    if args and args[0] in COMMANDS:
        args = args[1:]
    try:
        with interrupt_on_signals():  # SIGTERM, SIGHUP: as Ctrl-C (no partial output is left)
            return command(args)
    except (ReplayError, EstimatorError, GeoError) as err:
        print(f"replay: error: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as err:
        print(f"replay: interrupted ({err or 'SIGINT'})", file=sys.stderr)
        return interrupt_exit_code(err)  # 128 + signal: 130 SIGINT, 143 SIGTERM, 129 SIGHUP
    except BrokenPipeError:  # stdout closed early (`replay eval ... | head`): quiet, as on SIGPIPE
        with contextlib.suppress(OSError):
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 128 + signal.SIGPIPE
    finally:
        if argv is None:  # the console script, about to exit (not a caller going on, such as a test)
            skip_exit_collection()


def skip_exit_collection() -> None:
    """Spare the interpreter's garbage collection at exit: the command is done, its files closed.

    At exit CPython collects every object still alive (the models, the sink's buffers, the
    modules' own objects): 0.13 s of a 10-minute drive's 1.3 s (benchmarks/bench_replay.py).
    ``gc.freeze`` moves them to the permanent generation, which no collection visits; modules are
    still torn down and ``atexit`` handlers (Rerun's flush, Ray's shutdown, temporary folders) still
    run.
    """
    import gc

    gc.freeze()


if __name__ == "__main__":
    sys.exit(main())
