"""`replay DRIVE`: one drive through the estimator into a Rerun recording.

The steps, in order: resolve the inputs, open the drive, write the recording to a temporary file
while the pipeline streams frames into the sink, evaluate against the truth when there is one,
and rename the temporary file to its final name only when everything succeeded.
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import logging
import math
import os
import signal
import sys
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from replay.errors import DriveError
from replay.evaluation import DriveEvaluation, DriveEvaluator, report, summary_markdown
from replay.pipeline import DrivePipeline, EstimatorSettings, FrameResult
from replay.setup import load_settings, map_source, output_path, truth_for
from replay.sink import FrameLog, NamedValues, NullSink, RcBasis, RerunSink
from replay.sources import Drive, camera_name, open_drive

log = logging.getLogger(__name__)

Sink = RerunSink | NullSink


@dataclass(frozen=True)
class DriveRun:
    """What a finished run of one drive produced (besides the recording)."""

    frames: int
    duration_s: float
    wall_s: float
    evaluation: DriveEvaluation | None
    warnings: tuple[str, ...]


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


#: The filtered CSS signals logged per frame, before the raw CAN signals (``can/<name>``).
CSS_LOGGED: tuple[str, ...] = ("x", "y", "heading_deg", "speed", "accel", "yaw_rate_deg_s")


@functools.lru_cache(maxsize=8)
def css_logged_names(can_signals: tuple[str, ...]) -> tuple[str, ...]:
    """The names of :func:`frame_log`'s CSS values for a drive's CAN signals (built once per drive)."""
    return (*CSS_LOGGED, *(f"can/{name}" for name in can_signals))


def frame_log(result: FrameResult) -> FrameLog:
    """The sink's view of one frame."""
    css = result.css
    signals = result.observation.signals
    values = [css.x, css.y, math.degrees(css.heading), css.speed, css.accel, math.degrees(css.yaw_rate),
              *signals.values()]
    return FrameLog(
        frame=result.frame,
        t_ns=result.t_ns,
        estimate=result.dss.estimate,
        members=tuple(result.dss.members),
        loglik=dict(result.dss.loglik),
        predicted_next=result.dss.predicted_next,
        css=NamedValues(css_logged_names(tuple(signals)), values),
        features=NamedValues(result.feature_names, result.features),
        gps_fixes=tuple((fix.lat, fix.lon) for fix in result.bundle.fixes if fix.status >= 0),
        track_lat=css.lat if css.initialised and math.isfinite(css.lat) else None,
        track_lon=css.lon if css.initialised and math.isfinite(css.lon) else None,
        rc=result.external["rc"],
        rc_basis=RcBasis.from_decision(result.rc) if result.rc is not None else None,
        ecs=result.external["ecs"],
        tcs=result.external["tcs"],
        truth=result.truth,
    )


def run_drive(pipeline: DrivePipeline, sink: Sink, *, quiet: bool = True) -> DriveRun:
    """Stream every frame of the pipeline into the sink; evaluate when the drive has labels."""
    drive = pipeline.drive
    total_s = max((drive.end_ns - drive.start_ns) / 1e9, 0.0)
    progress = Progress(total_s, enabled=not quiet)
    evaluator = DriveEvaluator(pipeline.truth.intervals) if pipeline.truth is not None else None
    opening_warnings = len(drive.warnings)
    for warning in drive.warnings:
        sink.log_warning(drive.start_ns, 0, warning)
    frames = 0
    map_logged = False
    for result in pipeline.frames():
        if not map_logged and pipeline.road_map is not None:
            # The map is known once the first fix has chosen it (or at once with --map).
            sink.log_map(pipeline.road_map.ways, pipeline.road_map.intersections)
            map_logged = True
        for event in result.events:
            sink.log_dss_event(event)
        for image in result.bundle.images:
            sink.log_camera_image(image, result.frame)
        sink.log_frame(frame_log(result))
        if evaluator is not None and result.truth is not None:
            evaluator.add(result.t_ns, result.frame, result.truth, result.dss.estimate,
                          result.external["rc"], result.dss.members)
        frames += 1
        progress.update((result.t_ns - drive.start_ns) / 1e9, frames)
    progress.close()
    if frames == 0:
        raise DriveError(f"{drive.path}: no observation frame could be formed (no GPS fix or CAN frame)")
    # Warnings found while reading (a truncated file, bad CAN data) are logged at the end.
    warnings = (*drive.warnings, *pipeline.data_warnings(), *pipeline.externals.warnings)
    for warning in warnings[opening_warnings:]:
        sink.log_warning(drive.end_ns, frames - 1, warning)
    evaluation = evaluator.finish() if evaluator is not None else None
    if evaluation is not None:
        sink.log_mismatch_segments(evaluation.segments)
        sink.log_summary(summary_markdown(report(evaluation.counts), evaluation.segments))
    sink.close()
    return DriveRun(frames=frames, duration_s=total_s, wall_s=time.perf_counter() - progress.start,
                    evaluation=evaluation, warnings=tuple(warnings))


@contextlib.contextmanager
def atomic_output(final: Path) -> Iterator[Path]:
    """Yield a temporary path beside *final*; rename it to *final* only if the block succeeds."""
    final.parent.mkdir(parents=True, exist_ok=True)
    partial = final.with_name(f".{final.name}.partial-{os.getpid()}")
    try:
        yield partial
    except BaseException:
        partial.unlink(missing_ok=True)
        raise
    os.replace(partial, final)


def open_recording(path: Path, drive: Drive, settings: EstimatorSettings, *, have_truth: bool,
                   spawn: bool, serve: bool) -> Any:
    """A RecordingStream saving to *path* (and a viewer / gRPC server on request), blueprint sent."""
    import rerun as rr

    from replay.blueprint import default_blueprint

    stream = rr.RecordingStream("replay", recording_id=f"replay-{drive.path.name}")
    cameras = [camera_name(topic) for topic in drive.streams.get("camera", [])]
    blueprint = default_blueprint(settings.models.maneuvers, cameras, have_truth)
    sinks: list[rr.FileSink | rr.GrpcSink | rr.GrpcServerSink] = [rr.FileSink(str(path))]
    if spawn:
        rr.spawn(connect=False)
        sinks.append(rr.GrpcSink())
    if serve:
        sinks.append(rr.GrpcServerSink())
    stream.set_sinks(*sinks, default_blueprint=blueprint)
    stream.send_recording_name(drive.path.stem)
    stream.send_recording_start_time_nanos(drive.start_ns)
    return stream


def replay_command(args: argparse.Namespace) -> int:
    """`replay DRIVE [-o OUT.rrd] ...`"""
    drive_path: Path = args.drive
    out = output_path(drive_path, args.output)
    with open_drive(drive_path, dict(args.topic)) as drive:
        require_gps_or_can(drive)
        settings = load_settings(args)
        truth = truth_for(args.labels, drive_path)
        road_map = map_source(args.map, drive_path)
        pipeline = DrivePipeline(drive, settings, road_map=road_map, truth=truth, ecs=args.ecs, tcs=args.tcs)
        with atomic_output(out) as partial:
            stream = open_recording(partial, drive, settings, have_truth=truth is not None,
                                    spawn=args.spawn, serve=args.serve)
            sink = RerunSink(stream, maneuvers=settings.models.maneuvers)
            run = run_drive(pipeline, sink, quiet=args.quiet)
            stream.flush()
            for warning in run.warnings:
                log.warning("%s", warning)
            if args.serve:
                # The gRPC server lives as long as the stream: serve first, finish the file after.
                _serve_until_interrupted(partial, out)
            stream.disconnect()
    if not args.quiet:
        print_summary(out, run, pipeline)
    return 0


def require_gps_or_can(drive: Drive) -> None:
    if not drive.streams.get("gps") and not drive.streams.get("can"):
        found = ", ".join(f"{role}: {topics}" for role, topics in drive.streams.items() if topics) or "none"
        raise DriveError(f"{drive.path}: the drive has neither GPS (sensor_msgs/msg/NavSatFix) nor CAN "
                         f"(can_msgs/msg/Frame) messages (streams found: {found})")
    for role in ("gps", "can"):
        if not drive.streams.get(role):
            log.warning("%s: no %s stream; the estimator runs on what it has", drive.path, role.upper())


def print_summary(out: Path, run: DriveRun, pipeline: DrivePipeline) -> None:
    speed = run.duration_s / run.wall_s if run.wall_s > 0 else float("inf")
    print(f"wrote {out}: {run.frames} frames, {run.duration_s:.1f} s of drive in {run.wall_s:.1f} s "
          f"({speed:.0f}x real time); map: {'yes' if pipeline.road_map is not None else 'none'}")
    if run.evaluation is not None:
        rep = report(run.evaluation.counts)
        print(f"frame accuracy {rep['frame_accuracy']:.3f}, macro F1 {rep['macro_f1']:.3f}, "
              f"events detected {rep['events']['detected']}/{rep['events']['total']}")
    print(f"open it with: rerun {out}")


def _serve_until_interrupted(partial: Path, out: Path) -> None:
    """Keep the gRPC server up until Ctrl-C or SIGTERM; the recording is then finished as usual."""
    stop = threading.Event()
    previous = signal.signal(signal.SIGTERM, lambda *_: stop.set())
    print("serving the recording over gRPC; open it with `rerun rerun+http://127.0.0.1:9876/proxy`; "
          f"Ctrl-C to stop and write {out}", file=sys.stderr, flush=True)
    try:
        with contextlib.suppress(KeyboardInterrupt):
            while not stop.wait(0.5):
                pass
    finally:
        signal.signal(signal.SIGTERM, previous)
