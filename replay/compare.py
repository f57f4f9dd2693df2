"""Two estimators on the same drives: `replay compare DRIVE` and `replay eval DRIVES` with two sides.

A *side* is one estimator: its models, DSS file and settings. Each of the options ``--models``,
``--dss-config``, ``--config``, ``--dss-mode``, ``--window`` and ``--rate`` given once applies to
both sides, given twice gives side A and side B their own; ``--set a:SECTION.KEY=V`` (or
``b:``, or a side's name) sets one side only, a plain ``--set`` both. ``--name`` (twice) names
the sides, otherwise the names come from what differs (the models files' stems, the modes, ...).

``replay compare`` writes one recording (:class:`CompareSink`): what both sides share (map, GPS,
CSS, features, camera, truth) once at the usual paths; each side's ``/dss/...`` (and its track,
attribution, events, mismatches, summary and provenance) under ``/compare/<name>/``;
``/compare/differs``, a lane over the frames where the two estimates differ, saying which one
matches the truth; ``/compare/events``, an entry for each labelled event one side detects and the
other misses (fixed or broken by side B); and ``/compare/summary``, both figure sets side by side.
"""

from __future__ import annotations

import argparse
import copy
import hashlib
import json
import logging
import sys
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, cast

import numpy as np

from replay import entities as ep
from replay.errors import UsageError

if TYPE_CHECKING:
    import rerun as rr

    from replay.evaluation import DriveEvaluation, EventRecord
    from replay.pipeline import ResultBlock
    from replay.setup import EstimatorSetup
    from replay.sink import RerunSink

log = logging.getLogger(__name__)

#: Options that may be given once (both sides) or twice (side A, side B): argparse dest -> flag.
SIDE_OPTIONS: dict[str, str] = {
    "models": "--models",
    "dss_config": "--dss-config",
    "config": "--config",
    "dss_mode": "--dss-mode",
    "window": "--window",
    "rate": "--rate",
}
#: The differs lane's states and colours (none a maneuver uses).
BOTH_WRONG = "both wrong"
DIFFER = "differ"
SIDE_COLORS = ((0, 200, 200), (255, 105, 180))
BOTH_WRONG_COLOR = (250, 250, 250)
DIFFER_COLOR = (200, 200, 0)


# ---- sides ------------------------------------------------------------------------------------


def _stem(value: object) -> str:
    name = Path(str(value)).name
    for suffix in (".npz", ".toml"):
        name = name.removesuffix(suffix)
    return name


def _describe(dest: str, value: object) -> str:
    if dest in ("models", "dss_config", "config"):
        return _stem(value)
    if dest == "window":
        return f"window{float(value):g}s"  # type: ignore[arg-type]
    if dest == "rate":
        return f"{float(value):g}Hz"  # type: ignore[arg-type]
    return str(value)


def split_sides(args: argparse.Namespace, *,
                max_sides: int = 2) -> tuple[list[argparse.Namespace], list[str]]:
    """The per-side namespaces (one value per option) and the sides' names.

    An option of :data:`SIDE_OPTIONS` holds a list (argparse ``append``) or None. One side when
    every such option was given at most once and no ``--set`` names a side; two otherwise.
    """
    values = {dest: getattr(args, dest, None) for dest in SIDE_OPTIONS}
    too_many = [SIDE_OPTIONS[d] for d, v in values.items() if v is not None and len(v) > 2]
    if too_many:
        raise UsageError(f"{', '.join(too_many)} given more than twice: a comparison has two sides")
    labelled: list[tuple[str, str, Any]] = []  # (side label, section.key, value)
    plain: list[tuple[str, Any]] = []
    for name, value in getattr(args, "set", None) or []:
        side, sep, dotted = name.partition(":")
        if sep:
            labelled.append((side.strip(), dotted.strip(), value))
        else:
            plain.append((name, value))
    names_given = list(getattr(args, "name", None) or [])
    twice = [d for d, v in values.items() if v is not None and len(v) == 2]
    n = 2 if twice or labelled or len(names_given) == 2 else 1
    if n > max_sides:
        asked = ", ".join([SIDE_OPTIONS[d] for d in twice] + [f"--set {s}:{k}" for s, k, _ in labelled])
        raise UsageError(f"two estimators asked for ({asked} twice or per side): compare them with "
                         "`replay compare DRIVE` or `replay eval DRIVES...`")
    sides = []
    for i in range(n):
        side = copy.copy(args)
        for dest, per_side in values.items():
            setattr(side, dest, None if per_side is None else per_side[min(i, len(per_side) - 1)])
        side.set = list(plain)
        sides.append(side)
    names = _side_names(values, names_given, n)
    if n == 2:
        for label, dotted, value in labelled:
            index = {"a": 0, "b": 1, "1": 0, "2": 1, names[0]: 0, names[1]: 1}.get(label)
            if index is None:
                raise UsageError(f"--set {label}:{dotted}: the side must be a, b or one of the names "
                                 f"{names[0]!r}, {names[1]!r}")
            sides[index].set.append((dotted, value))
    for side in sides:
        side.set = list(side.set)
    return sides, names


def _side_names(values: Mapping[str, Any], given: Sequence[str], n: int) -> list[str]:
    from replay.entities import _part

    if n == 1:
        return [_part(given[0]) if given else "a"]
    if given:
        if len(given) != 2:
            raise UsageError(f"--name given {len(given)} time(s): name both sides (twice) or neither")
        names = [_part(g) for g in given]
        if names[0] == names[1]:
            raise UsageError(f"--name: the two sides need different names, got {given[0]!r} twice")
        return names
    for dest, v in values.items():
        if v is not None and len(v) == 2:
            names = [_part(_describe(dest, x)) for x in v]
            if names[0] != names[1]:
                return names
    return ["a", "b"]


# ---- a stream whose entity paths live under a root ---------------------------------------------


class PrefixedStream:
    """A :class:`rerun.RecordingStream` whose entity paths are all logged under *root* (everything
    else is the stream's own): the views of one side of a compare recording write through it."""

    def __init__(self, stream: rr.RecordingStream, root: str) -> None:
        self._stream = stream
        self.root = root.rstrip("/")

    def log(self, path: str, *args: Any, **kwargs: Any) -> None:
        self._stream.log(self.root + path, *args, **kwargs)

    def send_columns(self, path: str, *args: Any, **kwargs: Any) -> None:
        self._stream.send_columns(self.root + path, *args, **kwargs)

    def __getattr__(self, name: str) -> Any:
        return getattr(self._stream, name)


# ---- the compare recording -----------------------------------------------------------------------


def side_root(name: str) -> str:
    """``/compare/<name>``: where a side's paths live."""
    return f"{ep.COMPARE_ROOT}/{name}"


def differs_state(a: str, b: str, truth: str | None, names: Sequence[str]) -> str:
    """The ``/compare/differs`` state of one frame ("" where the estimates agree)."""
    if a == b:
        return ""
    if truth is None:
        return DIFFER
    if a == truth:
        return f"{names[0]} right"
    if b == truth:
        return f"{names[1]} right"
    return BOTH_WRONG


class CompareSink:
    """One recording of two estimators on the same drive (see the module's docstring)."""

    def __init__(self, stream: rr.RecordingStream, names: Sequence[str], setups: Sequence[EstimatorSetup],
                 feature_names: Sequence[Sequence[str]], *, drive: Path, tiles: bool = True) -> None:
        import rerun as rr

        from replay.sink import RerunSink, part_names_of
        from replay.sink.columns import StateLane
        from replay.sink.style import rgb_array
        from replay.sink.views import (
            CameraView,
            CssView,
            EventView,
            ExplainView,
            FeatureView,
            GpsView,
            LocalMapView,
            LoglikView,
            MapView,
            PosteriorView,
            StateLanesView,
            TrackView,
        )

        self.stream = stream
        self.names = tuple(names)
        maneuvers = setups[0].models.maneuvers
        shared_views: list[Any] = [MapView(), *([] if tiles else [LocalMapView()]), GpsView(), CssView(),
                                   FeatureView(feature_names[0]), CameraView(),
                                   StateLanesView(maneuvers, dss=False)]
        self.shared = RerunSink(stream, maneuvers=maneuvers, views=shared_views,
                                provenance_markdown=compare_provenance(names, setups, drive))
        self.sides: list[RerunSink] = []
        for name, setup, features in zip(names, setups, feature_names, strict=True):
            prefixed = cast("rr.RecordingStream", PrefixedStream(stream, side_root(name)))
            views: list[Any] = [TrackView(), LoglikView(setup.models.maneuvers),
                                PosteriorView(setup.models.maneuvers), ExplainView(part_names_of(features)),
                                StateLanesView(setup.models.maneuvers, truth=False), EventView()]
            markdown = setup.provenance.markdown(drive) if setup.provenance is not None else None
            self.sides.append(RerunSink(prefixed, maneuvers=setup.models.maneuvers, views=views,
                                        provenance_markdown=markdown))
        states = [f"{names[0]} right", f"{names[1]} right", BOTH_WRONG, DIFFER]
        stream.log(ep.COMPARE_DIFFERS, rr.StateConfiguration(
            values=states, colors=rgb_array([*SIDE_COLORS, BOTH_WRONG_COLOR, DIFFER_COLOR])), static=True)
        self.differs = StateLane(ep.COMPARE_DIFFERS, initial="")
        self.differing_frames = 0
        self.frame_index: list[np.ndarray] = []
        self.frame_times: list[np.ndarray] = []

    def add(self, a: ResultBlock, b: ResultBlock) -> None:
        if not np.array_equal(a.observations.index, b.observations.index):
            raise UsageError("the two estimators' frames differ: compare needs the same [align] settings")
        self.shared.add(a)
        self.sides[0].add(a)
        self.sides[1].add(b)
        frames, times = a.observations.index, a.observations.t_ns
        truth = a.truth if a.truth is not None else [None] * len(a)
        states = [differs_state(x, y, t, self.names)
                  for x, y, t in zip(a.dss.estimate, b.dss.estimate, truth, strict=True)]
        self.differing_frames += sum(1 for s in states if s)
        self.differs.add(frames.tolist(), times.tolist(), states)
        self.frame_index.append(frames)
        self.frame_times.append(times)

    def warn(self, t_ns: int, frame: int, text: str) -> None:
        for side in self.sides:
            side.warn(t_ns, frame, text)

    def finish(self, evaluations: Sequence[DriveEvaluation | None], summaries: Sequence[str | None],
               comparison: str | None) -> None:
        import rerun as rr

        for side, evaluation, summary in zip(self.sides, evaluations, summaries, strict=True):
            side.finish(evaluation, summary)
        a, b = evaluations
        if a is not None and b is not None:
            self._log_event_changes(a, b)
        if comparison is not None:
            self.stream.log(ep.COMPARE_SUMMARY, rr.TextDocument(comparison, media_type="text/markdown"),
                            static=True)

    def _log_event_changes(self, a: DriveEvaluation, b: DriveEvaluation) -> None:
        import rerun as rr

        from replay.sink.columns import Rows

        frames = np.concatenate(self.frame_index) if self.frame_index else np.empty(0, np.int64)
        times = np.concatenate(self.frame_times) if self.frame_times else np.empty(0, np.int64)
        rows = Rows()
        for change in event_changes(a.events, b.events):
            i = min(int(np.searchsorted(times, change.event.start_ns)), len(times) - 1)
            if i < 0:
                continue
            level = "INFO" if change.kind == "fixed" else "WARN"
            rows.add(int(frames[i]), int(times[i]), (change.describe(self.names, int(times[0])), level))
        if len(rows):
            self.stream.send_columns(ep.COMPARE_EVENTS, indexes=rows.indexes(), columns=rr.TextLog.columns(
                text=[p[0] for p in rows.payloads], level=[p[1] for p in rows.payloads]))

    def flush(self) -> None:
        self.shared.flush()
        for side in self.sides:
            side.flush()
        self.differs.flush(self.stream)

    def close(self) -> None:
        self.flush()
        self.stream.flush()

    def warnings(self, path: object) -> list[str]:
        return self.shared.warnings(path)


def compare_provenance(names: Sequence[str], setups: Sequence[EstimatorSetup], drive: Path) -> str:
    """The compare recording's ``/provenance``: both sides' (each side's own is under its root too)."""
    lines = ["# Provenance of a comparison", "", f"Drive: `{drive}`", ""]
    for name, setup in zip(names, setups, strict=True):
        lines += [f"## {name}", ""]
        if setup.provenance is not None:
            lines += setup.provenance.markdown().splitlines()[2:]
        lines.append("")
    return "\n".join(lines)


# ---- events fixed and broken -------------------------------------------------------------------


@dataclass(frozen=True)
class EventChange:
    """A labelled event one side detects and the other misses ("fixed" / "broken" by side B)."""

    kind: str
    event: EventRecord  #: side A's record
    other: EventRecord  #: side B's record
    drive: str = ""

    def describe(self, names: Sequence[str], t0_ns: int) -> str:
        e, o = self.event, self.other
        length = (e.end_ns - e.start_ns) / 1e9
        when = f"{e.maneuver} at {(e.start_ns - t0_ns) / 1e9:.1f} s ({length:.1f} s long)"
        if self.kind == "fixed":
            assert o.latency_ns is not None
            return f"{when}: fixed by {names[1]}: {names[0]} missed it, {names[1]} found it after " \
                   f"{o.latency_ns / 1e9:.2f} s"
        assert e.latency_ns is not None
        return f"{when}: broken by {names[1]}: {names[0]} found it after {e.latency_ns / 1e9:.2f} s, " \
               f"{names[1]} missed it"

    def to_dict(self) -> dict[str, Any]:
        latency = (self.other if self.kind == "fixed" else self.event).latency_ns
        return {"drive": self.drive, "maneuver": self.event.maneuver, "start_ns": self.event.start_ns,
                "end_ns": self.event.end_ns, "latency_s": None if latency is None else latency / 1e9}


def event_changes(a: Sequence[EventRecord], b: Sequence[EventRecord], drive: str = "") -> list[EventChange]:
    """The events detected by exactly one side, in time order (the same labels on both sides)."""
    by_key = {(e.maneuver, e.start_ns, e.end_ns): e for e in b}
    changes = []
    for event in a:
        other = by_key.get((event.maneuver, event.start_ns, event.end_ns))
        if other is None or other.detected == event.detected:
            continue
        changes.append(EventChange("fixed" if other.detected else "broken", event, other, drive))
    return changes


# ---- figures of two sides ------------------------------------------------------------------------


def _delta(x: Any, y: Any) -> float | None:
    if x is None or y is None:
        return None
    return round(float(y) - float(x), 6)


def report_difference(a: Mapping[str, Any], b: Mapping[str, Any]) -> dict[str, Any]:
    """``b - a`` of every figure of two ``report()`` objects (per maneuver of either)."""
    per = {}
    for m in dict.fromkeys([*a["per_maneuver"], *b["per_maneuver"]]):
        ra = a["per_maneuver"].get(m, {"precision": 0.0, "recall": 0.0, "f1": 0.0, "support": 0})
        rb = b["per_maneuver"].get(m, {"precision": 0.0, "recall": 0.0, "f1": 0.0, "support": 0})
        per[m] = {k: _delta(ra[k], rb[k]) for k in ("precision", "recall", "f1")}
    return {
        "frame_accuracy": _delta(a["frame_accuracy"], b["frame_accuracy"]),
        "macro_f1": _delta(a["macro_f1"], b["macro_f1"]),
        "per_maneuver": per,
        "events": {k: _delta(a["events"][k], b["events"][k])
                   for k in ("detected", "false", "mean_latency_s")},
    }


@dataclass(frozen=True)
class SideResult:
    """One side of an evaluation: its name, setup and per-drive outcomes (``DriveOutcome``)."""

    name: str
    setup: EstimatorSetup
    outcomes: Sequence[Any]


def comparison_json(sides: Sequence[SideResult]) -> dict[str, Any]:
    """Both figure sets, their differences (b - a), per drive, and the events fixed and broken."""
    from replay.evaluation import combine, report

    a, b = sides
    reports = []
    for side in sides:
        counts = [o.evaluation.counts for o in side.outcomes if o.evaluation is not None]
        reports.append(report(combine(counts)) if counts else None)
    per_drive: list[dict[str, Any]] = []
    fixed: list[dict[str, Any]] = []
    broken: list[dict[str, Any]] = []
    for oa, ob in zip(a.outcomes, b.outcomes, strict=True):
        row: dict[str, Any] = {"drive": oa.path}
        for side, o in ((a, oa), (b, ob)):
            if o.evaluation is None:
                row[side.name] = {"error": o.error}
                continue
            rep = report(o.evaluation.counts)
            row[side.name] = {"frame_accuracy": rep["frame_accuracy"], "macro_f1": rep["macro_f1"],
                              "events_detected": rep["events"]["detected"],
                              "events_total": rep["events"]["total"], "events_false": rep["events"]["false"]}
        if oa.evaluation is not None and ob.evaluation is not None:
            row["difference"] = {k: _delta(row[a.name][k], row[b.name][k])
                                 for k in ("frame_accuracy", "macro_f1", "events_detected", "events_false")}
            for change in event_changes(oa.evaluation.events, ob.evaluation.events, oa.path):
                (fixed if change.kind == "fixed" else broken).append(change.to_dict())
        per_drive.append(row)
    out: dict[str, Any] = {"compare": [a.name, b.name],
                           "estimators": {a.name: reports[0], b.name: reports[1]}}
    if reports[0] is not None and reports[1] is not None:
        out["difference"] = report_difference(reports[0], reports[1])
    out |= {"per_drive": per_drive, "events_fixed": fixed, "events_broken": broken}
    return out


def _f(value: Any, digits: int = 3, signed: bool = False) -> str:
    if value is None:
        return "n/a"
    return f"{value:+.{digits}f}" if signed else f"{value:.{digits}f}"


def format_comparison(data: Mapping[str, Any]) -> str:
    """The comparison as readable text (what ``replay eval`` prints for two sides)."""
    na, nb = data["compare"]
    ra, rb = data["estimators"][na], data["estimators"][nb]
    if ra is None or rb is None:
        return "no drive could be evaluated on both sides"
    d = data["difference"]
    w = max(12, len(na) + 2, len(nb) + 2)
    lines = [f"{'':<24}{na:>{w}}{nb:>{w}}{'difference':>{w}}"]

    def row(label: str, x: Any, y: Any, dd: Any, digits: int = 3) -> None:
        lines.append(f"{label:<24}{_f(x, digits):>{w}}{_f(y, digits):>{w}}{_f(dd, digits, True):>{w}}")

    row("frame accuracy", ra["frame_accuracy"], rb["frame_accuracy"], d["frame_accuracy"])
    row("macro F1", ra["macro_f1"], rb["macro_f1"], d["macro_f1"])
    ea, eb = ra["events"], rb["events"]
    lines.append(f"{'events detected':<24}{ea['detected']:>{w}}{eb['detected']:>{w}}"
                 f"{eb['detected'] - ea['detected']:>+{w}d}   of {ea['total']}")
    more_false = eb["false"] - ea["false"]
    lines.append(f"{'false events':<24}{ea['false']:>{w}}{eb['false']:>{w}}{more_false:>+{w}d}")
    row("mean latency (s)", ea["mean_latency_s"], eb["mean_latency_s"], d["events"]["mean_latency_s"], 2)
    lines += ["", f"per maneuver: precision / recall / F1 of {na} -> {nb} (difference)"]
    for m, dm in d["per_maneuver"].items():
        pa = ra["per_maneuver"].get(m, {"precision": 0.0, "recall": 0.0, "f1": 0.0})
        pb = rb["per_maneuver"].get(m, {"precision": 0.0, "recall": 0.0, "f1": 0.0})
        parts = [f"{k[0].upper()} {pa[k]:.3f}->{pb[k]:.3f} ({dm[k]:+.3f})"
                 for k in ("precision", "recall", "f1")]
        lines.append(f"  {m:<18}" + "   ".join(parts))
    lines += ["", f"per drive: frame accuracy and macro F1 of {na} -> {nb}"]
    for r in data["per_drive"]:
        sa, sb = r[na], r[nb]
        if "error" in sa or "error" in sb:
            where = "both sides" if "error" in sa and "error" in sb else "one side"
            lines.append(f"  {r['drive']}: failed on {where}")
            continue
        dd = r["difference"]
        lines.append(f"  {r['drive']}: accuracy {sa['frame_accuracy']:.3f}->{sb['frame_accuracy']:.3f} "
                     f"({dd['frame_accuracy']:+.3f}), macro F1 {sa['macro_f1']:.3f}->{sb['macro_f1']:.3f} "
                     f"({dd['macro_f1']:+.3f}), events {sa['events_detected']}->{sb['events_detected']}"
                     f"/{sa['events_total']}, false {sa['events_false']}->{sb['events_false']}")
    for kind in ("fixed", "broken"):
        changes = data[f"events_{kind}"]
        lines += ["", f"events {kind} by {nb}: {len(changes)}"]
        for c in changes:
            latency = f", latency {c['latency_s']:.2f} s" if c["latency_s"] is not None else ""
            lines.append(f"  {c['drive']}: {c['maneuver']} at {c['start_ns']} ns "
                         f"({(c['end_ns'] - c['start_ns']) / 1e9:.1f} s{latency})")
    return "\n".join(lines)


def comparison_markdown(data: Mapping[str, Any]) -> str:
    """``/compare/summary``: the comparison as a markdown document."""
    return "# Comparison\n\n```\n" + format_comparison(data) + "\n```\n"


# ---- the commands -------------------------------------------------------------------------------


def _load_sides(sides: Sequence[argparse.Namespace]) -> list[EstimatorSetup]:
    from replay.setup import load_setup

    setups = [load_setup(side) for side in sides]
    aligns = [s.settings.align for s in setups]
    if aligns[0] != aligns[1]:
        raise UsageError(f"the two sides' [align] settings differ ({aligns[0]} vs {aligns[1]}): their frames "
                         "would not line up; compare estimators on the same frames")
    return setups


def compare_recording_id(drive: Path, setups: Sequence[EstimatorSetup]) -> str:
    digests = [s.provenance.run_digest if s.provenance is not None else "" for s in setups]
    joined = hashlib.sha256("|".join(digests).encode()).hexdigest()
    return f"replay-compare-{drive.name}-{joined[:12]}"


def compare_command(args: argparse.Namespace) -> int:
    """`replay compare DRIVE --models a.npz --models b.npz [-o OUT.rrd]`."""
    import rerun as rr

    from replay.blueprint import compare_blueprint
    from replay.evaluation import DriveEvaluator, report, summary_markdown
    from replay.explain import StretchExplainer
    from replay.labels import require_overlap
    from replay.outputs import atomic_write, check_drive, guard_run, run_inputs, verify_rrd
    from replay.pipeline import DrivePipeline
    from replay.run import evaluate_block, require_gps_or_can
    from replay.setup import decoder_for, map_source, output_path, truth_for
    from replay.sources import camera_name, open_drive

    sides, names = split_sides(args)
    if len(sides) != 2:
        raise UsageError("replay compare needs two estimators: give --models (or --config, --dss-config, "
                         "--dss-mode, --window, or --set a:/b:SECTION.KEY=VALUE) twice")
    drive_path: Path = args.drive
    # replay.outputs: never onto an input (either side's models, DSS file, ...) or a special file
    guard = guard_run(sides[0], [drive_path])
    for side in sides[1:]:
        guard_run(side, [drive_path])  # the other side's side files must be regular files too
        for path, role in run_inputs(side, [drive_path]).items():
            guard.add(path, role)
    check_drive(drive_path)
    out = guard.check(output_path(drive_path, args.output or drive_path.with_name(
        f"{drive_path.stem}.compare.rrd")), "recording")
    setups = _load_sides(sides)
    truth = truth_for(args.labels, drive_path)
    road_map = map_source(args.map, drive_path)
    tiles = not args.no_tiles
    topics = dict(args.topic)
    timeline = setups[0].settings.timeline
    with open_drive(drive_path, topics, timeline=timeline) as drive_a, \
            open_drive(drive_path, topics, timeline=timeline) as drive_b:
        require_gps_or_can(drive_a)
        require_overlap(truth, drive_a)
        pipelines = [DrivePipeline(d, s, road_map=road_map, truth=truth, ecs=args.ecs, tcs=args.tcs,
                                   explain=True, decoder=decoder_for(drive_path, s))
                     for d, s in zip((drive_a, drive_b), setups, strict=True)]
        with atomic_write(out, verify=verify_rrd, what="recording", pipe=True) as partial:
            stream = rr.RecordingStream("replay", recording_id=compare_recording_id(drive_path, setups))
            cameras = [camera_name(t) for t in drive_a.streams.get("camera", [])]
            arbiters = [s.arbitrated for s in setups]
            blueprint = compare_blueprint(names, setups[0].models.maneuvers, cameras, truth is not None,
                                          tiles=tiles, span_ns=(drive_a.start_ns, drive_a.end_ns),
                                          arbiters=arbiters)
            stream.set_sinks(rr.FileSink(str(partial)), default_blueprint=blueprint)
            stream.send_recording_name(f"{drive_path.stem}: {names[0]} vs {names[1]}")
            stream.send_recording_start_time_nanos(drive_a.start_ns)
            sink = CompareSink(stream, names, setups, [p.features.names for p in pipelines], drive=drive_path,
                               tiles=tiles)
            evaluators = [DriveEvaluator(truth.intervals) if truth is not None else None for _ in sides]
            explainers = [StretchExplainer(s.models.arbiter, s.models.feature_names) for s in setups]
            frames = 0
            for block_a, block_b in _zip_blocks(pipelines):
                sink.add(block_a, block_b)
                both = (block_a, block_b)
                for evaluator, explainer, block in zip(evaluators, explainers, both, strict=True):
                    if evaluator is not None:
                        evaluate_block(evaluator, block)
                        explainer.add(block)
                frames += len(block_a)
                if frames % 600 < len(block_a):
                    sink.flush()
            evaluations = [explainer.attach(e.finish()) if e is not None else None
                           for e, explainer in zip(evaluators, explainers, strict=True)]
            summaries = [summary_markdown(report(e.counts), e.segments) if e is not None else None
                         for e in evaluations]
            comparison = None
            if evaluations[0] is not None and evaluations[1] is not None:
                outcome = [_Outcome(str(drive_path), e) for e in evaluations]
                data = comparison_json([SideResult(n, s, [o]) for n, s, o in zip(names, setups, outcome,
                                                                                      strict=True)])
                comparison = comparison_markdown(data)
            warnings = list(dict.fromkeys([*drive_a.warnings, *pipelines[0].warnings(),
                                           *sink.warnings(drive_path)]))
            last_t = int(sink.frame_times[-1][-1]) if sink.frame_times else drive_a.start_ns
            for warning in warnings:
                sink.warn(last_t, max(frames - 1, 0), warning)
                log.warning("%s", warning)
            sink.finish(evaluations, summaries, comparison)
            sink.close()
            stream.disconnect()
    if not args.quiet:
        print(f"wrote {out}: {frames} frames, {names[0]} vs {names[1]}; the estimates differ on "
              f"{sink.differing_frames} frame(s)")
        if comparison is not None:
            print(format_comparison(data))
        print(f"open it with: rerun {out}")
    return 0


@dataclass(frozen=True)
class _Outcome:
    path: str
    evaluation: DriveEvaluation | None
    error: str | None = None


def _zip_blocks(pipelines: Sequence[Any]) -> Iterator[tuple[ResultBlock, ResultBlock]]:
    a, b = (p.blocks() for p in pipelines)
    for block_a in a:
        block_b = next(b, None)
        if block_b is None:
            raise UsageError("the two estimators' frames differ: compare needs the same [align] settings")
        yield block_a, block_b


def compare_eval_command(sides: Sequence[argparse.Namespace], names: Sequence[str],
                         args: argparse.Namespace) -> int:
    """`replay eval DRIVES... --models a.npz --models b.npz`: both figure sets and their differences."""
    from replay.eval_command import EXIT_SOME_FAILED, EvalShared, eval_task, run_fleet
    from replay.fleet.inputs import expand_drives
    from replay.provenance import warn_training_drives
    from replay.setup import map_source

    storage_options = json.loads(args.storage_options) if args.storage_options else {}
    refs = expand_drives(args.drives, storage_options)
    setups = _load_sides(sides)
    if args.map is not None:
        map_source(args.map, Path("."))
    explain = args.mismatches is not None or args.report is not None
    results = []
    for name, setup in zip(names, setups, strict=True):
        warn_training_drives(setup.models, [r.uri for r in refs], name)
        shared = EvalShared(setup, dict(args.topic), args.map, args.ecs, args.tcs, storage_options, explain)
        results.append(SideResult(name, setup, run_fleet(eval_task, refs, shared, args)))
    data = comparison_json(results)
    failed = {o.path: o.error for r in results for o in r.outcomes if o.evaluation is None}
    for error in failed.values():
        print(f"replay: error: {error}", file=sys.stderr)
    if all(r is None for r in data["estimators"].values()):
        raise UsageError(f"none of the {len(refs)} drives could be evaluated (each listed above)")
    if failed:
        data["failed"] = [{"drive": p, "error": e} for p, e in failed.items()]
    if args.mismatches is not None:
        _write_side_mismatches(args.mismatches, results)
    if args.report is not None:
        from replay.report import write_report

        write_report(args.report, results, command=sys.argv)
    if args.json:
        json.dump(data, sys.stdout)
        sys.stdout.write("\n")
    else:
        print(format_comparison(data))
    if failed:
        return 2 if args.strict else EXIT_SOME_FAILED
    return 0


def _write_side_mismatches(path: Path, results: Sequence[SideResult]) -> None:
    """One mismatch CSV per side: ``<stem>.<name>.csv`` beside *path*."""
    from replay.evaluation import write_mismatch_csv

    for result in results:
        segments, drives = [], []
        for o in result.outcomes:
            if o.evaluation is not None:
                segments += list(o.evaluation.segments)
                drives += [o.path] * len(o.evaluation.segments)
        target = path.with_name(f"{path.stem}.{result.name}{path.suffix or '.csv'}")
        write_mismatch_csv(target, segments, drives)
        print(f"wrote {target}", file=sys.stderr)


def build_compare_parser(
    parents: Sequence[argparse.ArgumentParser],
    formatter: type[argparse.HelpFormatter] = argparse.HelpFormatter,
) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        formatter_class=formatter,
        prog="replay compare",
        description="Replay one drive through two estimators (other models, DSS file, mode, window or "
        "settings) into one recording: both estimates side by side under /compare/<name>/, the frames "
        "where they differ (/compare/differs: which one matches the truth) and the events one fixes or "
        "breaks (/compare/events).",
        epilog="per side: --models, --dss-config, --config, --dss-mode, --window, --rate given once apply to "
        "both sides, given twice to side A then side B; --set a:SECTION.KEY=VALUE (or b:, or a side's "
        "name) sets one side; --name names the sides (default: from what differs, else a and b)",
        parents=list(parents),
    )
    parser.add_argument("drive", type=Path, help="the drive: .mcap file, rosbag2 directory or .bag file")
    parser.add_argument("-o", "--output", type=Path,
                        help="output .rrd (default: DRIVE with suffix .compare.rrd)")
    parser.add_argument("--labels", type=Path, help="ground-truth CSV (default: <drive stem>.labels.csv "
                        "beside the drive, when present)")
    parser.add_argument("--no-tiles", action="store_true",
                        help="for offline viewing: the map in local metres instead of online map tiles")
    return parser
