"""`replay DRIVE`: one drive through the estimator into a Rerun recording.

The steps, in order: resolve the inputs, open the drive, write the recording to a temporary file
while the pipeline streams frames into the sink, evaluate against the truth when there is one,
and rename the temporary file to its final name only when everything succeeded.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import logging
import os
import signal
import sys
import tempfile
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from replay.ahead import worth_running_ahead
from replay.errors import DRIVE_ERRORS, EXIT_SOME_FAILED, DriveError, LabelsError, UsageError
from replay.evaluation import DriveEvaluation, DriveEvaluator, report, summary_markdown
from replay.explain import StretchExplainer
from replay.labels import require_overlap
from replay.outputs import atomic_write, check_drive, check_interrupted, guard_run, verify_rrd
from replay.pipeline import DrivePipeline, ResultBlock
from replay.setup import EstimatorSetup, decoder_for, load_setup, map_source, output_path, truth_for
from replay.sources import Drive, camera_name, open_drive
from replay.terminal import collect_warnings

if TYPE_CHECKING:  # rerun (0.3 s) is imported once the drive's first steps are forked off (replay_one)
    from replay.sink import Sink

log = logging.getLogger(__name__)


def seconds_since_process_start() -> float:
    """Wall time since this process started (Linux: /proc; elsewhere since this module loaded)."""
    try:
        fields = Path("/proc/self/stat").read_text().rsplit(")", 1)[1].split()
        ticks = os.sysconf("SC_CLK_TCK")
        started = int(fields[19]) / ticks  # starttime, clock ticks after boot (field 22)
        uptime = float(Path("/proc/uptime").read_text().split()[0])
        return uptime - started
    except (OSError, ValueError, IndexError):
        return time.perf_counter() - _LOADED


_LOADED = time.perf_counter()


@dataclass(frozen=True)
class DriveRun:
    """What a finished run of one drive produced (besides the recording)."""

    frames: int
    duration_s: float
    wall_s: float
    evaluation: DriveEvaluation | None
    warnings: tuple[str, ...]
    map_used: bool = False


class Progress:
    """A one-line progress bar on stderr: drive time done, total, frames per second."""

    def __init__(self, total_s: float, enabled: bool) -> None:
        self.total_s = total_s
        self.enabled = enabled and sys.stderr.isatty()
        self.start = time.perf_counter()
        self._last = 0.0

    def update(self, done_s: float, frames: int) -> None:
        now = time.perf_counter()
        if not self.enabled or now - self._last < 0.25:
            return
        self._last = now
        fps = frames / max(now - self.start, 1e-9)
        share = min(done_s / self.total_s, 1.0) if self.total_s > 0 else 0.0
        bar = "#" * int(share * 30)
        print(f"\r[{bar:<30}] {done_s:7.1f}/{self.total_s:.1f} s of drive  {fps:7.0f} frames/s",
              end="", file=sys.stderr, flush=True)

    def close(self) -> None:
        if self.enabled:
            print(file=sys.stderr)


def evaluate_block(evaluator: DriveEvaluator, block: ResultBlock) -> None:
    """Account every frame of *block* (which has truth) in the drive's online evaluator."""
    assert block.truth is not None
    obs = block.observations
    dss = block.dss
    for i, (t_ns, frame) in enumerate(zip(obs.t_ns.tolist(), obs.index.tolist(), strict=True)):
        evaluator.add(t_ns, frame, block.truth[i], dss.estimate[i], block.external.rc[i], dss.members[i])


def run_drive(pipeline: DrivePipeline, sink: Sink, *, quiet: bool = True) -> DriveRun:
    """Stream every block of the pipeline into the sink; evaluate when the drive has labels."""
    drive = pipeline.drive
    total_s = max((drive.end_ns - drive.start_ns) / 1e9, 0.0)
    progress = Progress(total_s, enabled=not quiet)
    evaluator = DriveEvaluator(pipeline.truth.intervals) if pipeline.truth is not None else None
    models = pipeline.setup.models
    explainer = (StretchExplainer(models.arbiter, models.feature_names)
                 if evaluator is not None and pipeline.explain is not None else None)
    frames = 0
    last_t, last_frame = drive.start_ns, 0
    first_t = drive.start_ns
    with collect_warnings() as logged:  # what modules log as it happens (replay.terminal)
        for block in pipeline.blocks():
            check_interrupted()  # a signal whose first raise a finalizer swallowed
            if frames == 0:
                started = seconds_since_process_start()
                log.debug("first frame after %.3f s (since the process started)", started)
                first_t = int(block.observations.t_ns[0])
            sink.add(block)
            if evaluator is not None:
                evaluate_block(evaluator, block)
            if explainer is not None:
                explainer.add(block)
            frames += len(block)
            last_t, last_frame = int(block.observations.t_ns[-1]), int(block.observations.index[-1])
            progress.update((last_t - drive.start_ns) / 1e9, frames)
    progress.close()
    if frames == 0:
        # Say why when the reader lost parts: "no frame" alone would hide the damage.
        lost = f"; {drive.read_report}" if drive.partial and drive.read_report else ""
        raise DriveError(
            f"{drive.path}: no observation frame could be formed (no GPS fix or CAN frame{lost})"
        )
    # What the reader, the stages, the views and the modules found, each line once, at the end.
    from replay.sink import RerunSink

    sink_warnings = sink.warnings(drive.path) if isinstance(sink, RerunSink) else []
    warnings = tuple(dict.fromkeys([*drive.warnings, *pipeline.warnings(), *sink_warnings, *logged]))
    for warning in warnings:
        sink.warn(last_t, last_frame, warning)
    evaluation = evaluator.finish() if evaluator is not None else None
    if evaluation is not None and explainer is not None:
        evaluation = explainer.attach(evaluation)  # why the estimate won on each mismatch stretch
    summary = None
    if evaluation is not None:
        summary = summary_markdown(report(evaluation.counts), evaluation.segments)
    sink.finish(evaluation, summary)
    sink.close()
    # the span of the frames, not the container's declared times (which a rogue log time widens)
    duration_s = (last_t - first_t) / 1e9 + 1.0 / pipeline.setup.rate_hz
    return DriveRun(frames=frames, duration_s=duration_s, wall_s=time.perf_counter() - progress.start,
                    evaluation=evaluation, warnings=warnings, map_used=pipeline.road_map is not None)


def open_recording(path: Path, drive: Drive, setup: EstimatorSetup, *, have_truth: bool,
                   spawn: bool, serve: bool, bind: str = "127.0.0.1", tiles: bool = True) -> Any:
    """A RecordingStream saving to *path* (and a viewer / gRPC server on request), blueprint sent.

    The recording id is the drive's name and a hash of the settings and input files: two runs
    with other models or settings never merge in the viewer.
    """
    import rerun as rr

    from replay.blueprint import default_blueprint
    from replay.sink.columns import spare_pandas_import

    spare_pandas_import()

    recording_id = (setup.provenance.recording_id(drive.path) if setup.provenance is not None
                    else f"replay-{drive.path.name}")
    stream = rr.RecordingStream("replay", recording_id=recording_id)
    cameras = [camera_name(topic) for topic in drive.streams.get("camera", [])]
    blueprint = default_blueprint(setup.models.maneuvers, cameras, have_truth, tiles=tiles,
                                  span_ns=(drive.start_ns, drive.end_ns), arbiter=setup.arbitrated)
    sinks: list[rr.FileSink | rr.GrpcSink | rr.GrpcServerSink] = [rr.FileSink(str(path))]
    if spawn:
        rr.spawn(connect=False)
        sinks.append(rr.GrpcSink())
    if serve:
        sinks.append(rr.GrpcServerSink(bind_ip=bind, port=SERVE_PORT))
    stream.set_sinks(*sinks, default_blueprint=blueprint)
    stream.send_recording_name(drive.path.stem)  # the start time is the first frame's (RerunSink)
    return stream


#: The gRPC port of ``--serve`` (Rerun's default).
SERVE_PORT = 9876
#: Frames the recording's views buffer before they send: 20 minutes at 10 Hz into a file (each send
#: costs ~0.5 ms of Rerun's Python per entity: 5 minutes cost 0.3 s more an hour; the buffers hold
#: ~15 MB); 1 minute when a viewer watches it live (--spawn, --serve).
FLUSH_FRAMES = 12000
LIVE_FLUSH_FRAMES = 600


def replay_command(args: argparse.Namespace) -> int:
    """`replay DRIVE... [-o OUT.rrd] ...`: each drive into its recording (beside it by default)."""
    from replay.fleet.inputs import expand_drives, materialise

    storage_options = json.loads(args.storage_options) if args.storage_options else {}
    refs = expand_drives(args.drives, storage_options)
    if len(refs) > 1 and (args.output is not None or args.serve or args.spawn or args.labels is not None):
        raise UsageError(f"{len(refs)} drives: -o, --labels, --serve and --spawn take one drive "
                         "(each recording is written beside its drive)")
    # replay.outputs: side files must be regular files (a FIFO as --dbc would hang) before any is read
    guard_run(args, [Path(r.uri) for r in refs if not r.remote])
    setup = load_setup(args)
    failed = 0
    for ref in refs:
        with tempfile.TemporaryDirectory(prefix="replay-") as scratch:
            try:
                local = materialise(ref, Path(scratch), storage_options)
                # a drive fetched from an object store is written to the current folder
                default_out = Path(f"{ref.stem}.rrd") if ref.remote else None
                replay_one(local, args, setup, args.output or default_out)
            except DRIVE_ERRORS as err:
                if len(refs) == 1:
                    raise
                failed += 1
                print(f"replay: error: {err}", file=sys.stderr)
    if failed:
        print(f"{failed} of {len(refs)} drives failed (listed above)", file=sys.stderr)
        return 2 if getattr(args, "strict", False) else EXIT_SOME_FAILED
    return 0


class StartUpHeap:
    """Keeps the collector off what start-up built, in the console script's first drive.

    A full collection walks every object alive: the modules, the settings and models, Rerun's
    thousands of classes. In ``replay DRIVE`` such collections cost 25-40 ms each, one during
    Rerun's import and one or more during the run (measured with ``gc.callbacks``). What exists once
    start-up is done lives as long as the process, so it is frozen (``gc.freeze``: the permanent
    generation, which no collection walks) before the fork, then again once Rerun is imported.
    Only in the console script (``replay.cli.main`` sets :attr:`enabled`) and only for its first
    drive: a caller that goes on (a test, a notebook) or a later drive would freeze the garbage
    left by what ran before.
    """

    enabled = False

    @classmethod
    def freeze(cls, last: bool = False) -> None:
        if cls.enabled:
            import gc

            gc.freeze()
            cls.enabled = not last


def replay_one(
    drive_path: Path, args: argparse.Namespace, setup: EstimatorSetup, output: Path | None
) -> None:
    """One drive into its recording."""
    # replay.outputs: never onto an input or a special file; a FIFO as the drive is refused unread.
    guard = guard_run(args, [drive_path])
    check_drive(drive_path)
    out = guard.check(output_path(drive_path, output), "recording")
    with open_drive(drive_path, dict(args.topic), timeline=setup.settings.timeline) as drive:
        require_gps_or_can(drive)
        truth = truth_for(args.labels, drive_path)
        try:
            require_overlap(truth, drive)
        except LabelsError:
            if not drive.partial or truth is None:
                raise
            # A damaged drive is still replayed as far as it can be read, without ground truth.
            drive.add_warning(
                f"{truth.path or '<labels>'}: no labelled interval falls in the part of the drive that could "
                "be read (it could be read only in part); the recording has no ground truth"
            )
            truth = None
        road_map = map_source(args.map, drive_path)
        StartUpHeap.freeze()
        # steps 1-7 are forked off here, before the recording's threads start (replay.ahead)
        pipeline = DrivePipeline(drive, setup, road_map=road_map, truth=truth, ecs=args.ecs, tcs=args.tcs,
                                 decoder=decoder_for(drive_path, setup), explain=True,
                                 ahead=worth_running_ahead())
        with contextlib.closing(pipeline), \
                atomic_write(out, verify=verify_rrd, what="recording", pipe=True) as partial:
            from replay.sink import RerunSink, default_views

            tiles = not getattr(args, "no_tiles", False)
            stream = open_recording(partial, drive, setup, have_truth=truth is not None,
                                    spawn=args.spawn, serve=args.serve, bind=args.bind, tiles=tiles)
            provenance = setup.provenance.markdown(drive_path) if setup.provenance is not None else None
            views = default_views(setup.models.maneuvers, pipeline.features.names, tiles=tiles)
            flush_every = LIVE_FLUSH_FRAMES if args.spawn or args.serve else FLUSH_FRAMES
            sink = RerunSink(stream, maneuvers=setup.models.maneuvers, feature_names=pipeline.features.names,
                             provenance_markdown=provenance, views=views, flush_every_frames=flush_every)
            StartUpHeap.freeze(last=True)  # Rerun's classes too
            run = run_drive(pipeline, sink, quiet=args.quiet)
            stream.flush()
            for warning in run.warnings:
                log.warning("%s", warning)
            if args.serve:
                # The gRPC server lives as long as the stream: serve first, finish the file after.
                _serve_until_interrupted(partial, out, args.bind)
            stream.disconnect()
    if not args.quiet:
        print_summary(out, run)


def require_gps_or_can(drive: Drive) -> None:
    if not drive.streams.get("gps") and not drive.streams.get("can"):
        found = ", ".join(f"{role}: {topics}" for role, topics in drive.streams.items() if topics) or "none"
        raise DriveError(f"{drive.path}: the drive has neither GPS (sensor_msgs/msg/NavSatFix) nor CAN "
                         f"(can_msgs/msg/Frame) messages (streams found: {found})")
    for role in ("gps", "can"):
        if not drive.streams.get(role):  # a drive warning: printed once and logged into the recording
            drive.warnings.append(f"{drive.path}: no {role.upper()} stream; the estimator runs on what "
                                  "it has")


def print_summary(out: Path, run: DriveRun) -> None:
    speed = run.duration_s / run.wall_s if run.wall_s > 0 else float("inf")
    print(f"wrote {out}: {run.frames} frames, {run.duration_s:.1f} s of drive in {run.wall_s:.1f} s "
          f"({speed:.0f}x real time); map: {'yes' if run.map_used else 'none'}")
    if run.evaluation is not None:
        rep = report(run.evaluation.counts)
        print(f"frame accuracy {rep['frame_accuracy']:.3f}, macro F1 {rep['macro_f1']:.3f}, "
              f"events detected {rep['events']['detected']}/{rep['events']['total']}")
    print(f"open it with: rerun {out}")


def _serve_until_interrupted(partial: Path, out: Path, bind: str) -> None:
    """Keep the gRPC server up until Ctrl-C or SIGTERM; the recording is then finished as usual."""
    stop = threading.Event()
    previous = signal.signal(signal.SIGTERM, lambda *_: stop.set())
    print(f"serving the recording over gRPC on {bind}:{SERVE_PORT}; open it with "
          f"`rerun rerun+http://{'127.0.0.1' if bind in ('0.0.0.0', '::') else bind}:{SERVE_PORT}/proxy`; "
          f"Ctrl-C to stop and write {out}", file=sys.stderr, flush=True)
    try:
        with contextlib.suppress(KeyboardInterrupt):
            while not stop.wait(0.5):
                pass
    finally:
        signal.signal(signal.SIGTERM, previous)
