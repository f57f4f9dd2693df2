"""`replay batch DRIVES... --out-dir DIR`: a fleet of drives into recordings and tables, on Ray.

The output folder (local or an object store such as ``s3://bucket/prefix``)::

    recordings/<drive>.rrd          each drive's recording
    frames/<drive>.parquet          each drive's per-frame table; the folder is one Parquet dataset:
                                    pandas.read_parquet("DIR/frames") reads the fleet's frames
    events/<drive>.parquet          its labelled events (detected, latency)    } datasets too
    mismatches/<drive>.parquet      its mismatch stretches                       }
    manifests/<drive>.json          what made the drive's outputs (written last: the drive is done)
    drives.parquet                  one row per drive of this run: duration, frames, streams,
                                    warnings, whether it was read only in part, its figures
    failures.parquet                the drives that failed, each with its one-line reason
    evaluation.json                 the pooled evaluation of the drives that have labels

Resumable: a drive whose manifest records the same input fingerprint (size and modification time
or ETag of the drive, its labels and the maps beside it) and the same run digest (models, DSS
file, vehicle files, settings, output options) is skipped; ``--force`` redoes it. Each output file
is written whole or not at all, and a drive's manifest only after its other outputs, so a run
stopped at any moment (Ctrl-C, a killed worker) loses at most the drives in flight.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import logging
import sys
import tempfile
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq

from replay.errors import DRIVE_ERRORS, EXIT_SOME_FAILED
from replay.evaluation import DriveCounts, combine, report
from replay.fleet.engine import TaskFailure, make_engine
from replay.fleet.inputs import DriveRef, expand_drives, materialise
from replay.fleet.store import OutputStore
from replay.mcap_out import McapSink
from replay.outputs import guard_run, scratch_folder, verify_rrd
from replay.pipeline import DrivePipeline
from replay.run import open_recording, require_gps_or_can, run_drive
from replay.setup import EstimatorSetup, decoder_for, load_setup, map_source, truth_for
from replay.sink import RerunSink, Sink
from replay.sources import open_drive
from replay.tables import DriveSummary, TableSink, TeeSink, drives_table

log = logging.getLogger(__name__)

MANIFEST_VERSION = 1


@dataclass(frozen=True)
class BatchOptions:
    """What every drive of the run shares besides the estimator (shipped to the workers)."""

    out_dir: str
    storage_options: Mapping[str, Any] = field(default_factory=dict)
    recordings: bool = True
    mcap_out: bool = False
    topics: Mapping[str, str] = field(default_factory=dict)
    ecs: str | None = None
    tcs: str | None = None
    map: Path | None = None


@dataclass(frozen=True)
class BatchShared:
    setup: EstimatorSetup
    options: BatchOptions
    #: the run digest: estimator inputs, settings and the options that change the outputs
    digest: str


@dataclass(frozen=True)
class DriveResult:
    """One drive of the run: its manifest when it succeeded, else why not."""

    name: str
    uri: str
    manifest: Mapping[str, Any] | None = None
    error: str | None = None
    skipped: bool = False


def run_digest(setup: EstimatorSetup, options: BatchOptions) -> str:
    parts = {
        "estimator": setup.provenance.run_digest if setup.provenance is not None else "",
        "recordings": options.recordings, "mcap_out": options.mcap_out, "topics": dict(options.topics),
        "ecs": options.ecs, "tcs": options.tcs, "map": str(options.map) if options.map else None,
    }
    return hashlib.sha256(json.dumps(parts, sort_keys=True).encode()).hexdigest()


def outputs_of(name: str, options: BatchOptions) -> list[str]:
    rels = [f"frames/{name}.parquet", f"events/{name}.parquet", f"mismatches/{name}.parquet"]
    if options.recordings:
        rels.append(f"recordings/{name}.rrd")
    if options.mcap_out:
        rels.append(f"recordings/{name}.replay.mcap")
    return rels


# ---- one drive (runs on a worker) -----------------------------------------------------------------


def batch_drive(ref: DriveRef, shared: BatchShared) -> DriveResult:
    """Replay one drive into its outputs in the store; a bad drive becomes its error, not a raise."""
    store = OutputStore(shared.options.out_dir, shared.options.storage_options)
    # a worker killed mid-drive (Ctrl-C, Ray's shutdown) cannot remove its folder: the next one does
    with scratch_folder("replay-batch-") as scratch:
        try:
            local = materialise(ref, scratch, shared.options.storage_options)
            manifest = _replay_into(ref, local, shared, store, scratch)
        except DRIVE_ERRORS as err:
            return DriveResult(ref.name, ref.uri, error=str(err))
    return DriveResult(ref.name, ref.uri, manifest=manifest)


def _replay_into(ref: DriveRef, local: Path, shared: BatchShared, store: OutputStore,
                 scratch: Path) -> dict[str, Any]:
    setup, options = shared.setup, shared.options
    name = ref.name
    truth = truth_for(None, local)
    with open_drive(local, dict(options.topics), timeline=setup.settings.timeline) as drive:
        require_gps_or_can(drive)
        # explained as `replay DRIVE` is (the recording's /explain and the mismatches' why) when it
        # has a recording or labels; tables-only runs without labels skip the cost
        explain = options.recordings or truth is not None
        pipeline = DrivePipeline(drive, setup, road_map=map_source(options.map, local), truth=truth,
                                 ecs=options.ecs, tcs=options.tcs, decoder=decoder_for(local, setup),
                                 explain=explain)
        provenance = setup.provenance.to_json() if setup.provenance is not None else None
        tables = TableSink(name, setup.models.maneuvers, pipeline.features.names, provenance)
        sinks: list[Sink] = [tables]
        with _optional_output(store, f"recordings/{name}.rrd", scratch, options.recordings,
                              verify=verify_rrd, pipe=True, what="recording") as rrd, \
                _optional_output(store, f"recordings/{name}.replay.mcap", scratch, options.mcap_out,
                                 what="MCAP topics") as mcap:
            stream = None
            if rrd is not None:
                stream = open_recording(rrd, drive, setup, have_truth=truth is not None, spawn=False,
                                        serve=False)
                markdown = setup.provenance.markdown(ref.uri) if setup.provenance is not None else None
                sinks.append(RerunSink(stream, maneuvers=setup.models.maneuvers,
                                       feature_names=pipeline.features.names, provenance_markdown=markdown))
            if mcap is not None:
                sinks.append(McapSink(mcap, setup.models.maneuvers))
            run = run_drive(pipeline, TeeSink(*sinks), quiet=True)
            if stream is not None:
                stream.flush()
                stream.disconnect()
        summary = DriveSummary(
            drive=name, path=ref.uri, duration_s=run.duration_s, frames=run.frames,
            segments=pipeline.front.aligner.stats.segments, streams=drive.streams, warnings=run.warnings,
            partial=bool(getattr(drive, "partial", False)),
            map=str(pipeline.road_map.path) if pipeline.road_map is not None else None,
            wall_s=run.wall_s, evaluation=run.evaluation,
        )
    for rel, table in ((f"frames/{name}.parquet", tables.frames_table()),
                       (f"events/{name}.parquet", tables.events_table()),
                       (f"mismatches/{name}.parquet", tables.mismatches_table())):
        with store.writing(rel, scratch) as temp:
            pq.write_table(table, temp, compression="zstd")
    manifest = {
        "version": MANIFEST_VERSION, "drive": name, "uri": ref.uri, "fingerprint": ref.fingerprint(),
        "digest": shared.digest, "outputs": outputs_of(name, options), "summary": summary.row(),
        "counts": counts_json(run.evaluation.counts) if run.evaluation is not None else None,
    }
    store.write_text(f"manifests/{name}.json", json.dumps(manifest, sort_keys=True), scratch)
    return manifest


class _optional_output:
    """``store.writing(rel, **options)`` when *wanted*, else a context that yields None."""

    def __init__(self, store: OutputStore, rel: str, scratch: Path, wanted: bool, **options: Any) -> None:
        self._cm = store.writing(rel, scratch, **options) if wanted else None

    def __enter__(self) -> Path | None:
        return self._cm.__enter__() if self._cm is not None else None

    def __exit__(self, *exc: Any) -> bool | None:
        return self._cm.__exit__(*exc) if self._cm is not None else None


def counts_json(counts: DriveCounts) -> dict[str, Any]:
    return {
        "drives": counts.drives, "frames": counts.frames,
        "confusion": [[t, e, n] for (t, e), n in sorted(counts.confusion.items())],
        "events_total": counts.events_total, "events_detected": counts.events_detected,
        "events_false": counts.events_false, "latency_sum_ns": counts.latency_sum_ns,
    }


def counts_from_json(data: Mapping[str, Any]) -> DriveCounts:
    return DriveCounts(
        drives=int(data["drives"]), frames=int(data["frames"]),
        confusion={(str(t), str(e)): int(n) for t, e, n in data["confusion"]},
        events_total=int(data["events_total"]), events_detected=int(data["events_detected"]),
        events_false=int(data["events_false"]), latency_sum_ns=int(data["latency_sum_ns"]),
    )


# ---- the fleet (runs here) ------------------------------------------------------------------------


class FleetProgress:
    """One line on stderr: drives done / failed / skipped of the total, and drive-hours per hour."""

    def __init__(self, total: int, skipped: int, enabled: bool) -> None:
        self.total, self.skipped = total, skipped
        self.done = self.failed = 0
        self.drive_s = 0.0
        self.start = time.perf_counter()
        self.tty = enabled and sys.stderr.isatty()
        self.enabled = enabled

    def update(self, result: DriveResult) -> None:
        if result.error is not None:
            self.failed += 1
        else:
            self.done += 1
            assert result.manifest is not None
            self.drive_s += float(result.manifest["summary"]["duration_s"])
        if not self.enabled:
            return
        line = self.line()
        if self.tty:
            print(f"\r{line}", end="", file=sys.stderr, flush=True)
        else:
            what = f"failed: {result.error}" if result.error else "done"
            print(f"{line}  {result.name} {what}", file=sys.stderr, flush=True)

    def rate(self) -> float:
        """Drive-hours processed per wall-clock hour."""
        elapsed = time.perf_counter() - self.start
        return self.drive_s / elapsed if elapsed > 0 else 0.0

    def line(self) -> str:
        finished = self.done + self.failed + self.skipped
        return (f"[{finished}/{self.total}] {self.done} done, {self.failed} failed, {self.skipped} skipped; "
                f"{self.drive_s / 3600:.2f} drive-hours at {self.rate():.0f} drive-hours/hour")

    def close(self) -> None:
        if self.tty:
            print(file=sys.stderr)


def batch_command(args: argparse.Namespace) -> int:
    storage_options = json.loads(args.storage_options) if args.storage_options else {}
    refs = expand_drives(args.drives, storage_options)
    # replay.outputs: side files must be regular files (a FIFO as --dbc would hang) before any is read
    guard_run(args, [Path(r.uri) for r in refs if not r.remote])
    setup = load_setup(args)
    options = BatchOptions(
        out_dir=args.out_dir, storage_options=storage_options, recordings=not args.no_recordings,
        mcap_out=args.mcap_out, topics=dict(args.topic), ecs=args.ecs, tcs=args.tcs, map=args.map,
    )
    store = OutputStore(args.out_dir, storage_options)
    _refuse_outputs_on_inputs(store, refs)
    store.sweep_partials()
    shared = BatchShared(setup, options, run_digest(setup, options))
    results: dict[str, DriveResult] = {}
    todo: list[DriveRef] = []
    for ref in refs:
        manifest = _manifest(store, ref.name)
        if (not args.force and manifest is not None and manifest.get("fingerprint") == ref.fingerprint()
                and manifest.get("digest") == shared.digest
                and all(store.exists(rel) for rel in manifest.get("outputs", []))):
            results[ref.name] = DriveResult(ref.name, ref.uri, manifest=manifest, skipped=True)
        else:
            todo.append(ref)
    progress = FleetProgress(len(refs), len(refs) - len(todo), enabled=not args.quiet)
    interrupted = False
    engine = make_engine(args.workers, args.address, len(todo)) if todo else None
    try:
        if engine is not None:
            for index, outcome in engine.map(batch_drive, todo, shared):
                ref = todo[index]
                result = (DriveResult(ref.name, ref.uri, error=f"{ref.uri}: {outcome.reason}")
                          if isinstance(outcome, TaskFailure) else outcome)
                results[ref.name] = result
                progress.update(result)
    except KeyboardInterrupt:
        interrupted = True
    finally:
        if engine is not None:
            engine.close()
        progress.close()
    ordered = [results[r.name] for r in refs if r.name in results]
    _write_fleet_tables(store, ordered, Path(tempfile.gettempdir()))
    store.sweep_partials()  # what a killed worker could not remove itself
    failed = [r for r in ordered if r.error is not None]
    for r in failed:
        print(f"replay: error: {r.error}", file=sys.stderr)
    if not args.quiet:
        print(f"{args.out_dir}: {len(ordered) - len(failed)} drives ({sum(r.skipped for r in ordered)} "
              f"unchanged, skipped), {len(failed)} failed; {progress.line()}; engine: "
              f"{engine.name if engine is not None else 'none'} ({engine.workers if engine else 0} workers)")
    if interrupted:
        print("replay: interrupted; the finished drives are kept, run again to do the rest", file=sys.stderr)
        return 130
    if failed:
        return 2 if args.strict else EXIT_SOME_FAILED
    return 0


def _manifest(store: OutputStore, name: str) -> dict[str, Any] | None:
    text = store.read_text(f"manifests/{name}.json")
    if text is None:
        return None
    try:
        data = json.loads(text)
    except json.JSONDecodeError:
        return None
    return data if isinstance(data, dict) and data.get("version") == MANIFEST_VERSION else None


def _refuse_outputs_on_inputs(store: OutputStore, refs: list[DriveRef]) -> None:
    """The output folder must not be, or lie inside, an input drive (a rosbag2 directory)."""
    if store.remote:
        roots = [r.uri.rstrip("/") for r in refs if r.remote and r.kind == "rosbag2"]
        if any(store.root == root or store.root.startswith(root + "/") for root in roots):
            from replay.errors import UsageError

            raise UsageError(f"{store.root}: --out-dir lies inside an input drive")
        return
    out = Path(store.root).resolve()
    for ref in refs:
        if ref.remote:
            continue
        drive = Path(ref.uri).resolve()
        if out == drive or (ref.kind == "rosbag2" and drive in out.parents):
            from replay.errors import UsageError

            raise UsageError(f"{out}: --out-dir would write into the input drive {drive}")


def _write_fleet_tables(store: OutputStore, results: list[DriveResult], scratch: Path) -> None:
    """drives.parquet, failures.parquet and evaluation.json of this run's drives."""
    rows = [dict(r.manifest["summary"]) for r in results if r.manifest is not None]
    with store.writing("drives.parquet", scratch) as temp:
        pq.write_table(drives_table(rows), temp)
    failures = pa.table({
        "drive": pa.array([r.name for r in results if r.error], pa.string()),
        "path": pa.array([r.uri for r in results if r.error], pa.string()),
        "reason": pa.array([r.error for r in results if r.error], pa.string()),
    })
    with store.writing("failures.parquet", scratch) as temp:
        pq.write_table(failures, temp)
    counts = [counts_from_json(r.manifest["counts"]) for r in results
              if r.manifest is not None and r.manifest.get("counts")]
    evaluation: dict[str, Any] = report(combine(counts)) if counts else {"drives": 0}
    evaluation["failed"] = [{"drive": r.name, "path": r.uri, "error": r.error} for r in results if r.error]
    store.write_text("evaluation.json", json.dumps(evaluation, indent=1), scratch)
