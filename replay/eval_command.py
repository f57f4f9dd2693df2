"""`replay eval DRIVES... [--json]`: the estimator scored on labelled drives.

Each drive runs through exactly the replay pipeline (headless: a null sink) into an online
evaluator; the counts of all drives are summed and the figures computed once on the totals (the
contract's JSON shape, or a readable table). A drive that cannot be read or scored is listed with
its one-line reason and the others are still reported (exit 3, or 2 with ``--strict``, which then
writes no ``--mismatches`` file).
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from geo.osm_map import RoadMap
from replay.errors import DRIVE_ERRORS, EXIT_SOME_FAILED, DriveError
from replay.evaluation import (
    DriveCounts,
    DriveEvaluation,
    MismatchSegment,
    combine,
    format_table,
    report,
    write_mismatch_csv,
)
from replay.fleet.engine import TaskFailure, make_engine
from replay.fleet.inputs import DriveRef, expand_drives, materialise
from replay.labels import require_overlap
from replay.outputs import atomic_write, check_drive, guard_run, scratch_folder
from replay.pipeline import DrivePipeline
from replay.provenance import warn_training_drives
from replay.run import require_gps_or_can, run_drive
from replay.setup import EstimatorSetup, MapResolver, decoder_for, load_setup, map_source, truth_for
from replay.sink import NullSink
from replay.sources import open_drive

log = logging.getLogger(__name__)



@dataclass(frozen=True)
class DriveOutcome:
    """One drive of a multi-drive command: its evaluation and warnings, or why it failed."""

    path: str
    evaluation: DriveEvaluation | None = None
    warnings: tuple[str, ...] = ()
    error: str | None = None
    #: the drive could be read only in part (a cut or corrupt file): its figures cover what was read
    partial: bool = False
    #: the failure was not a known bad-input error but a bug (its traceback was logged): exit 1
    internal: bool = False


def internal_failure(path: Path, err: Exception) -> DriveOutcome:
    """A drive that failed with an unexpected error: its traceback is logged, the other drives go on,
    and the command ends with exit 1 (an internal error) after reporting them."""
    log.error("%s: internal error while reading the drive (the other drives go on)", path, exc_info=err)
    return DriveOutcome(str(path), error=f"{path}: internal error: {type(err).__name__}: {err} "
                        "(traceback above)", internal=True)


@dataclass(frozen=True)
class EvalShared:
    """What every drive of an eval run shares (shipped once to each worker)."""

    setup: EstimatorSetup
    topics: Mapping[str, str] = field(default_factory=dict)
    map: Path | None = None
    ecs: str | None = None
    tcs: str | None = None
    storage_options: Mapping[str, Any] = field(default_factory=dict)
    #: with each mismatch stretch's attribution (replay.explain: --mismatches, --report)
    explain: bool = False


def eval_task(ref: DriveRef, shared: EvalShared) -> DriveOutcome:
    """One drive of ``replay eval`` (on a worker): fetched if remote, run, evaluated."""
    with scratch_folder("replay-eval-") as scratch:  # a killed worker's is removed by the next
        try:
            local = materialise(ref, scratch, shared.storage_options)
            road_map = map_source(shared.map, local)
        except DRIVE_ERRORS as err:
            return DriveOutcome(ref.uri, error=str(err))
        outcome = evaluate_one(local, shared.setup, topics=dict(shared.topics), road_map=road_map,
                               ecs=shared.ecs, tcs=shared.tcs, explain=shared.explain)
    return DriveOutcome(ref.uri, outcome.evaluation, outcome.warnings, outcome.error, outcome.partial,
                        outcome.internal)


def evaluate_one(path: Path, setup: EstimatorSetup, *, topics: dict[str, str] | None = None,
                 road_map: RoadMap | MapResolver | None = None, ecs: str | None = None,
                 tcs: str | None = None, explain: bool = False) -> DriveOutcome:
    """Run one labelled drive through the pipeline into its evaluation (errors become the outcome);
    *explain*: with each mismatch stretch's attribution (replay.explain)."""
    try:
        truth = truth_for(None, path, required=True)
        check_drive(path)
        with open_drive(path, topics, timeline=setup.settings.timeline) as drive:
            require_gps_or_can(drive)
            require_overlap(truth, drive)
            pipeline = DrivePipeline(drive, setup, road_map=road_map or map_source(None, path), truth=truth,
                                     ecs=ecs, tcs=tcs, decoder=decoder_for(path, setup), explain=explain)
            run = run_drive(pipeline, NullSink(), quiet=True)
            partial = bool(getattr(drive, "partial", False))
    except DRIVE_ERRORS as err:
        return DriveOutcome(str(path), error=str(err))
    except Exception as err:  # a bug met on one drive must not lose the figures of the others
        return internal_failure(path, err)
    if run.evaluation is None:
        return DriveOutcome(str(path), error=f"{path}: no ground truth")
    return DriveOutcome(str(path), run.evaluation, run.warnings, partial=partial)


def eval_command(args: argparse.Namespace) -> int:
    storage_options = json.loads(args.storage_options) if args.storage_options else {}
    refs = expand_drives(args.drives, storage_options)
    # replay.outputs: before any drive is read
    guard = guard_run(args, [Path(r.uri) for r in refs if not r.remote])
    if args.mismatches is not None:
        guard.check(args.mismatches, "mismatch CSV")
    setup = load_setup(args)
    warn_training_drives(setup.models, [ref.uri for ref in refs])
    if args.map is not None:
        map_source(args.map, Path("."))  # a bad --map fails now, before any drive runs
    explain = args.mismatches is not None or getattr(args, "report", None) is not None
    shared = EvalShared(setup, dict(args.topic), args.map, args.ecs, args.tcs, storage_options, explain)
    outcomes = run_fleet(eval_task, refs, shared, args)
    if getattr(args, "report", None) is not None:  # the HTML report (replay/report.py)
        from replay.compare import SideResult
        from replay.report import write_report

        write_report(args.report, [SideResult("estimate", setup, outcomes)], command=sys.argv)
    return report_outcomes(args, outcomes)


def run_fleet(task: Callable[[DriveRef, Any], DriveOutcome], refs: Sequence[DriveRef], shared: Any,
              args: argparse.Namespace) -> list[DriveOutcome]:
    """*task* over every drive on the engine the options ask for; outcomes in the drives' order."""
    engine = make_engine(getattr(args, "workers", None), getattr(args, "address", None), len(refs))
    outcomes: dict[int, DriveOutcome] = {}
    try:
        for index, result in engine.map(task, refs, shared):
            if isinstance(result, TaskFailure):
                result = DriveOutcome(refs[index].uri, error=f"{refs[index].uri}: {result.reason}")
            outcomes[index] = result
    finally:
        engine.close()
    return [outcomes[i] for i in sorted(outcomes)]


def per_drive_figures(outcome: DriveOutcome) -> dict[str, Any]:
    """One drive's figures for the JSON report (``per_drive``)."""
    assert outcome.evaluation is not None
    rep = report(outcome.evaluation.counts)
    return {
        "drive": outcome.path, "partial": outcome.partial, "frames": rep["frames"],
        "frame_accuracy": rep["frame_accuracy"], "macro_f1": rep["macro_f1"], "events": rep["events"],
        "recall": {m: row["recall"] for m, row in rep["per_maneuver"].items() if row["support"]},
    }


def report_outcomes(args: argparse.Namespace, outcomes: list[DriveOutcome]) -> int:
    """Print the pooled figures of the drives that ran, list the failed ones; the exit code."""
    good = [o for o in outcomes if o.evaluation is not None]
    failed = [o for o in outcomes if o.evaluation is None]
    for outcome in good:
        for warning in outcome.warnings:
            log.warning("%s", warning)
    if not good and len(outcomes) == 1 and not failed[0].internal:
        raise DriveError(str(failed[0].error))  # one drive: its own one-line error
    for outcome in failed:
        print(f"replay: error: {outcome.error}", file=sys.stderr)
    if not good:
        if any(o.internal for o in failed):
            return 1
        raise DriveError(f"none of the {len(outcomes)} drives could be evaluated (each listed above)")
    counts: list[DriveCounts] = [o.evaluation.counts for o in good if o.evaluation is not None]
    segments: list[MismatchSegment] = []
    segment_drives: list[str] = []
    for o in good:
        assert o.evaluation is not None
        segments.extend(o.evaluation.segments)
        segment_drives.extend([o.path] * len(o.evaluation.segments))
    rep = report(combine(counts))
    rep["per_drive"] = [per_drive_figures(o) for o in good]
    if failed:
        rep["failed"] = [{"drive": o.path, "error": o.error} for o in failed]
    strict_failure = bool(failed) and getattr(args, "strict", False)
    if args.mismatches is not None and strict_failure:
        print(f"replay: {args.mismatches} not written (--strict and a drive failed)", file=sys.stderr)
    elif args.mismatches is not None:
        with atomic_write(args.mismatches, what="mismatch CSV") as partial:
            write_mismatch_csv(partial, segments, segment_drives)
    if args.json:
        json.dump(rep, sys.stdout)
        sys.stdout.write("\n")
    else:
        print(format_table(rep))
        if failed:
            print(f"\n{len(failed)} of {len(outcomes)} drives failed (listed above); figures of the other "
                  f"{len(good)}")
    if any(o.internal for o in failed):
        return 1
    if failed:
        return 2 if getattr(args, "strict", False) else EXIT_SOME_FAILED
    return 0
