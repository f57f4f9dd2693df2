"""The held-out table (issues 7 and 13): `replay eval` for both DSS modes and several scored-sequence limits.

For every combination of ``--dss-mode`` (reset: the paper's reset at each graft and prune; carry:
keep the evidence) and ``--window`` (0 = the scored sequence runs since the last reset, as in the
paper; W > 0 = a sliding window of W seconds), run ``replay eval --json`` in-process over every
labelled drive of a folder and print one markdown row: frame accuracy, macro F1, the lowest recall
of any maneuver present (and which), events detected / total, false events, mean detection latency,
whether the issue's goals are met, then every maneuver's recall.

    python benchmarks/eval_table.py corpus/heldout
    python benchmarks/eval_table.py recordings --windows 0,3 --modes carry --models my.npz --json-out raw.json
    python benchmarks/eval_table.py corpus/heldout --labels standing-link   # the other label convention

A corpus folder's ``vehicle_b/`` subfolder (drives of the simulator's second car, with its
``vehicle.dbc`` and ``vehicle.signals.toml``) is evaluated too, decoded with that car's files.
``--labels NAME`` scores against ``<stem>.labels.NAME.csv`` (another labeller's convention, written
by the simulator beside the default ``<stem>.labels.csv``) instead of the default labels.

Maps: `replay eval` uses the map beside each drive whose area contains the drive's first fix. A
corpus folder usually holds drives only, so unless the folder has maps of its own (or ``--map`` is
given) the drives are evaluated from a temporary folder of links to them and to the maps of
``--map-dir`` (default: the bundled ``recordings/``, where the simulator's maps are), just as a
user would put a map beside their drives. ``--map-dir none`` runs without maps (every metastate
always in the DSS: the paper's original HSS+HMM).

Configurations run as tasks on the project's fleet engine (``replay.fleet.engine``: Ray with
``--workers`` CPUs, in this process with ``--workers 1`` or without Ray); each runs its drives one
after another (``replay eval --workers 1``).
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import sys
import tempfile
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from estimator.vocabulary import MANEUVERS  # noqa: E402
from replay.beside import maps_in  # noqa: E402

DRIVE_SUFFIXES = (".mcap", ".bag")
BUNDLED_MAPS = REPO / "recordings"
#: The goals of issue 13 on held-out drives with a map.
GOAL_FRAME_ACCURACY = 0.93
GOAL_MACRO_F1 = 0.88
GOAL_MIN_RECALL = 0.85
GOAL_LATENCY_S = 0.8
VEHICLE_FILES = ("vehicle.dbc", "vehicle.signals.toml")


@dataclass(frozen=True)
class Config:
    """One row of the table: a DSS mode and a scored-sequence limit (0 = since the last reset)."""

    mode: str
    window_s: float

    @property
    def window_label(self) -> str:
        return "since reset" if self.window_s == 0 else f"{self.window_s:g} s"


@dataclass(frozen=True)
class Row:
    config: Config
    report: dict[str, Any]
    wall_s: float


def labelled_drives(folder: Path) -> list[Path]:
    """Drives in *folder* (and its ``vehicle_b/``) with ``<stem>.labels.csv`` beside them (files and
    rosbag2 directories)."""
    found = []
    for sub in (folder, folder / "vehicle_b"):
        if not sub.is_dir():
            continue
        for path in sorted(sub.iterdir()):
            is_drive = path.suffix in DRIVE_SUFFIXES or (path.is_dir() and (path / "metadata.yaml").is_file())
            stem = path.name[: -len(path.suffix)] if path.suffix else path.name
            if is_drive and (sub / f"{stem}.labels.csv").is_file():
                found.append(path)
    return found


def stage_with_maps(drives: Sequence[Path], maps: Sequence[Path] | None, staging: Path,
                    labels: str | None = None) -> list[Path]:
    """Links to *drives*, their labels (``<stem>.labels.<labels>.csv`` linked as the default
    ``<stem>.labels.csv`` when *labels* is given) and *maps* in *staging*, one subfolder per source
    folder (so each keeps its own vehicle files and maps; *maps* None: no map at all); the linked
    drives' paths."""
    staged = []
    folders: dict[Path, Path] = {}
    for drive in drives:
        source = drive.parent.resolve()
        if source not in folders:
            folders[source] = staging / f"d{len(folders)}"
            folders[source].mkdir()
            use = [] if maps is None else (maps_in(source) or list(maps))
            for path in [*use, *(source / n for n in VEHICLE_FILES if (source / n).is_file())]:
                (folders[source] / path.name).symlink_to(path.resolve())
        where = folders[source]
        stem = drive.name[: -len(drive.suffix)] if drive.suffix else drive.name
        label = drive.with_name(f"{stem}.labels.csv" if labels is None else f"{stem}.labels.{labels}.csv")
        (where / drive.name).symlink_to(drive.resolve())
        (where / f"{stem}.labels.csv").symlink_to(label.resolve())
        staged.append(where / drive.name)
    return staged


def evaluate(config: Config, drives: Sequence[Path], extra: Sequence[str]) -> Row:
    """``replay eval DRIVES --json`` with this configuration, in this process; the parsed report."""
    from replay.cli import main

    argv = ["eval", *map(str, drives), "--json", "-q", "--dss-mode", config.mode,
            "--window", f"{config.window_s:g}", *extra]
    out = io.StringIO()
    started = time.perf_counter()
    with contextlib.redirect_stdout(out):
        code = main(argv)
    if code != 0:
        raise RuntimeError(f"replay {' '.join(argv)} exited {code}")
    return Row(config, json.loads(out.getvalue()), time.perf_counter() - started)


def _evaluate_task(config: Config, shared: tuple[list[Path], list[str]]) -> Row:
    drives, extra = shared
    return evaluate(config, drives, [*extra, "--workers", "1"])


def present_maneuvers(rows: Sequence[Row]) -> list[str]:
    """Maneuvers with labelled frames in the drives (support > 0), in vocabulary order."""
    present = {m for row in rows for m, f in row.report["per_maneuver"].items() if f["support"] > 0}
    return [m for m in MANEUVERS if m in present]


def min_recall(report: dict[str, Any], maneuvers: Sequence[str]) -> tuple[float, str]:
    return min((report["per_maneuver"][m]["recall"], m) for m in maneuvers)


def goals_met(report: dict[str, Any], maneuvers: Sequence[str]) -> bool:
    latency = report["events"]["mean_latency_s"]
    return (
        report["frame_accuracy"] >= GOAL_FRAME_ACCURACY
        and report["macro_f1"] >= GOAL_MACRO_F1
        and min_recall(report, maneuvers)[0] >= GOAL_MIN_RECALL
        and latency is not None
        and latency <= GOAL_LATENCY_S
    )


def markdown_table(rows: Sequence[Row]) -> str:
    maneuvers = present_maneuvers(rows)
    header = ["mode", "window", "frame acc.", "macro F1", "min recall", "events", "false", "latency s",
              "goals", *(f"{m} recall" for m in maneuvers)]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for row in rows:
        rep, events = row.report, row.report["events"]
        lowest, which = min_recall(rep, maneuvers)
        latency = events["mean_latency_s"]
        cells = [
            row.config.mode,
            row.config.window_label,
            f"{rep['frame_accuracy']:.3f}",
            f"{rep['macro_f1']:.3f}",
            f"{lowest:.3f} ({which})",
            f"{events['detected']}/{events['total']}",
            str(events["false"]),
            "-" if latency is None else f"{latency:.2f}",
            "yes" if goals_met(rep, maneuvers) else "no",
            *(f"{rep['per_maneuver'][m]['recall']:.3f}" for m in maneuvers),
        ]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def best(rows: Sequence[Row]) -> Row:
    """The row to choose defaults from: highest macro F1, then frame accuracy."""
    return max(rows, key=lambda r: (r.report["macro_f1"], r.report["frame_accuracy"]))


def run_configs(
    configs: Sequence[Config], drives: list[Path], extra: list[str], workers: int | None,
) -> list[Row]:
    """Every configuration over all drives, as engine tasks; rows in config order."""
    from replay.fleet.engine import TaskFailure, make_engine

    engine = make_engine(workers, None, len(configs))
    rows: dict[int, Row] = {}
    try:
        for index, row in engine.map(_evaluate_task, configs, (drives, extra)):
            if isinstance(row, TaskFailure):
                raise RuntimeError(f"configuration {configs[index]}: {row.reason}")
            rows[index] = row
    finally:
        engine.close()
    return [rows[i] for i in range(len(configs))]


def _floats(text: str) -> list[float]:
    return [float(part) for part in text.split(",") if part.strip()]


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("folder", type=Path, help="folder of labelled drives (<stem>.labels.csv beside each)")
    parser.add_argument("--modes", default="reset,carry", help="comma-separated DSS modes (default: both)")
    parser.add_argument("--windows", type=_floats, default=[0.0, 2.0, 3.0, 5.0, 8.0],
                        help="comma-separated windows in seconds, 0 = since reset (default: 0,2,3,5,8)")
    parser.add_argument("--models", type=Path, help="model file (default: the shipped models)")
    parser.add_argument("--map", type=Path, help="map for every drive (default: the map beside each drive)")
    parser.add_argument("--map-dir", default=str(BUNDLED_MAPS),
                        help="maps to put beside drives without one (default: recordings/; 'none': no map)")
    parser.add_argument("--dss-config", type=Path, help="DSS configuration (default: the shipped one)")
    parser.add_argument("--workers", type=int, default=None, help="engine workers (default: all cores)")
    parser.add_argument("--json-out", type=Path, help="also write every configuration's full report here")
    parser.add_argument("--labels", help="score against <stem>.labels.LABELS.csv (another label convention)")
    args = parser.parse_args(argv)
    drives = labelled_drives(args.folder)
    if not drives:
        parser.error(f"{args.folder}: no drive with a <stem>.labels.csv beside it")
    extra: list[str] = []
    for flag, value in (("--models", args.models), ("--map", args.map), ("--dss-config", args.dss_config)):
        if value is not None:
            extra += [flag, str(value)]
    configs = [Config(mode, w) for mode in args.modes.split(",") for w in args.windows]
    maps = None if args.map_dir == "none" else maps_in(Path(args.map_dir))
    started = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="eval_table_") as staging:
        if args.labels is not None or maps is None or args.map is None:
            drives = stage_with_maps(drives, maps, Path(staging), args.labels)
        rows = run_configs(configs, drives, extra, args.workers)
    frames = rows[0].report["frames"]
    where = f"maps beside the drives or from {args.map_dir}" if maps is not None and args.map is None \
        else f"map {args.map or 'none'}"
    print(f"{len(drives)} drives from {args.folder} ({where}), {frames} frames ({frames / 600:.1f} min at "
          f"10 Hz); {len(rows)} configurations in {time.perf_counter() - started:.0f} s\n")
    print(markdown_table(rows))
    chosen = best(rows)
    print(f"\nbest macro F1: --dss-mode {chosen.config.mode} --window {chosen.config.window_s:g}")
    if args.json_out is not None:
        dump = [{"mode": r.config.mode, "window_s": r.config.window_s, **r.report} for r in rows]
        args.json_out.write_text(json.dumps(dump, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
