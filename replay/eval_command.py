"""`replay eval DRIVES... [--json]`: the estimator scored on labelled drives.

Each drive runs through exactly the replay pipeline (headless: a null sink), frame by frame into
an online evaluator; the counts of all drives are summed and the figures computed once on the
totals (the contract's JSON shape, or a readable table).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import logging
import sys

from replay.evaluation import (
    DriveCounts,
    MismatchSegment,
    combine,
    format_table,
    report,
    write_mismatch_csv,
)
from replay.pipeline import DrivePipeline
from replay.run import require_gps_or_can, run_drive
from replay.setup import decoder_for, load_settings, map_source, truth_for
from replay.sink import NullSink
from replay.sources import open_drive

log = logging.getLogger(__name__)


def eval_command(args: argparse.Namespace) -> int:
    settings = load_settings(args)
    counts: list[DriveCounts] = []
    segments: list[MismatchSegment] = []
    segment_drives: list[str] = []
    shared_map = map_source(args.map, args.drives[0]) if args.map is not None else None
    for path in args.drives:
        truth = truth_for(None, path, required=True)
        with open_drive(path, dict(args.topic)) as drive:
            require_gps_or_can(drive)
            road_map = shared_map or map_source(None, path)
            drive_settings = dataclasses.replace(settings, decoder=decoder_for(args, path, settings.decoder))
            pipeline = DrivePipeline(drive, drive_settings, road_map=road_map, truth=truth,
                                     ecs=args.ecs, tcs=args.tcs)
            run = run_drive(pipeline, NullSink(maneuvers=settings.models.maneuvers), quiet=True)
        assert run.evaluation is not None
        counts.append(run.evaluation.counts)
        segments.extend(run.evaluation.segments)
        segment_drives.extend([str(path)] * len(run.evaluation.segments))
        for warning in run.warnings:
            log.warning("%s", warning)
    rep = report(combine(counts))
    if args.mismatches is not None:
        write_mismatch_csv(args.mismatches, segments, segment_drives)
    if args.json:
        json.dump(rep, sys.stdout)
        sys.stdout.write("\n")
    else:
        print(format_table(rep))
    return 0
