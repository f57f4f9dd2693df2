"""The results as tables: per frame, per drive, per event and per mismatch stretch (Arrow / pandas).

:class:`TableSink` is a :class:`~replay.sink.Sink`: fed the same blocks as the recording, it keeps
each block's columns as an Arrow record batch, so a drive's per-frame table costs a few numpy calls
per block. The column names follow the recording's entity paths in snake case (the README has the
schema)::

    drive, frame, t_ns, segment,                      identity and the drive's clock (ns)
    lat, lon, css_x, css_y, css_heading_deg,          the Kalman-filtered state
      css_speed, css_accel, css_yaw_rate_deg_s,
    css_can_<signal>                                  the decoded canonical signals (NaN: none yet)
    gps_fix, gps_lat, gps_lon                         the raw fix of the frame, when there was one
    rc, ecs, tcs, rc_way_id, rc_intersection_id,      the external states and the RC's basis
      rc_intersection_distance_m,
    members, estimate, predicted, truth,              the DSS: members (list), eq. 1's estimate, ...
    loglik_<Maneuver>, posterior_<Maneuver>,          NaN where the maneuver is not a member
      arbiter_<Maneuver>, margin                      (arbiter_*: the arbiter's probabilities,
                                                      NaN for models without one)
    scored, feature_<name>                            False: a non-finite feature held the frame

:class:`TeeSink` sends the blocks to several sinks (a recording and the tables in one pass).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
import pyarrow as pa

from estimator.observation import SIGNAL_NAMES
from replay.evaluation import DriveEvaluation, report
from replay.sink.views import CSS_LOGGED, winner_margin

if TYPE_CHECKING:
    import pandas as pd

    from replay.pipeline import ResultBlock
    from replay.sink import Sink

#: Arrow schema metadata key holding the run's provenance JSON.
PROVENANCE_KEY = b"replay.provenance"


def snake(name: str) -> str:
    """A column-name part: ``can/yaw_rate`` -> ``can_yaw_rate``."""
    return "".join(c if c.isalnum() or c == "_" else "_" for c in name.strip("/"))


class TableSink:
    """Collects a drive's per-frame table (and, at the end, its events and mismatch stretches)."""

    def __init__(self, drive: str, maneuvers: Sequence[str], feature_names: Sequence[str],
                 provenance_json: str | None = None) -> None:
        self.drive = drive
        self.maneuvers = tuple(maneuvers)
        self.feature_names = tuple(feature_names)
        self.provenance_json = provenance_json
        self._batches: list[pa.RecordBatch] = []
        self.evaluation: DriveEvaluation | None = None
        self.warnings_seen: list[str] = []

    # -- the Sink protocol ---------------------------------------------------------------------
    def add(self, block: ResultBlock) -> None:
        self._batches.append(self._frames_batch(block))

    def warn(self, t_ns: int, frame: int, text: str) -> None:
        self.warnings_seen.append(text)

    def finish(self, evaluation: DriveEvaluation | None, summary: str | None) -> None:
        self.evaluation = evaluation

    def close(self) -> None:
        pass

    # -- the tables ----------------------------------------------------------------------------
    def frames_table(self) -> pa.Table:
        """Every frame of the drive (the schema in the module docstring)."""
        schema = self._schema()
        if not self._batches:
            return schema.empty_table()
        return pa.Table.from_batches(self._batches).replace_schema_metadata(schema.metadata)

    def events_table(self) -> pa.Table:
        events = self.evaluation.events if self.evaluation is not None else ()
        return pa.table(
            {
                "drive": pa.array([self.drive] * len(events), pa.string()),
                "maneuver": pa.array([e.maneuver for e in events], pa.string()),
                "start_ns": pa.array([e.start_ns for e in events], pa.int64()),
                "end_ns": pa.array([e.end_ns for e in events], pa.int64()),
                "detected": pa.array([e.detected for e in events], pa.bool_()),
                "latency_s": pa.array(
                    [None if e.latency_ns is None else e.latency_ns / 1e9 for e in events], pa.float64()
                ),
            }
        )

    def mismatches_table(self) -> pa.Table:
        segments = self.evaluation.segments if self.evaluation is not None else ()
        return pa.table(
            {
                "drive": pa.array([self.drive] * len(segments), pa.string()),
                "start_ns": pa.array([s.start_ns for s in segments], pa.int64()),
                "end_ns": pa.array([s.end_ns for s in segments], pa.int64()),
                "start_frame": pa.array([s.start_frame for s in segments], pa.int64()),
                "end_frame": pa.array([s.end_frame for s in segments], pa.int64()),
                "duration_s": pa.array([s.duration_s for s in segments], pa.float64()),
                "truth": pa.array([s.truth for s in segments], pa.string()),
                "estimate": pa.array([s.estimate for s in segments], pa.string()),
                "rc": pa.array([s.rc for s in segments], pa.string()),
                "members": pa.array([list(s.members) for s in segments], pa.list_(pa.string())),
                "truth_in_dss": pa.array([s.truth_in_dss for s in segments], pa.bool_()),
                # why the estimate won (replay.explain): the metastate it beat, the mean margin, the line
                "compared_with": pa.array(
                    [s.attribution.loser if s.attribution else None for s in segments], pa.string()),
                "margin_nats": pa.array(
                    [s.attribution.margin if s.attribution else None for s in segments], pa.float64()),
                "explanation": pa.array([s.explanation or None for s in segments], pa.string()),
            }
        )

    # -- one block ------------------------------------------------------------------------------
    def _schema(self) -> pa.Schema:
        fields = [
            pa.field("drive", pa.string()), pa.field("frame", pa.int64()), pa.field("t_ns", pa.int64()),
            pa.field("segment", pa.int32()), pa.field("lat", pa.float64()), pa.field("lon", pa.float64()),
            *(pa.field(f"css_{snake(n)}", pa.float64()) for n in CSS_LOGGED),
            *(pa.field(f"css_can_{snake(s)}", pa.float64()) for s in SIGNAL_NAMES),
            pa.field("gps_fix", pa.bool_()), pa.field("gps_lat", pa.float64()),
            pa.field("gps_lon", pa.float64()),
            pa.field("rc", pa.string()), pa.field("ecs", pa.string()), pa.field("tcs", pa.string()),
            pa.field("rc_way_id", pa.int64()), pa.field("rc_intersection_id", pa.int64()),
            pa.field("rc_intersection_distance_m", pa.float64()),
            pa.field("members", pa.list_(pa.string())), pa.field("estimate", pa.string()),
            pa.field("predicted", pa.string()), pa.field("truth", pa.string()),
            *(pa.field(f"loglik_{m}", pa.float64()) for m in self.maneuvers),
            *(pa.field(f"posterior_{m}", pa.float64()) for m in self.maneuvers),
            *(pa.field(f"arbiter_{m}", pa.float64()) for m in self.maneuvers),
            pa.field("margin", pa.float64()), pa.field("scored", pa.bool_()),
            *(pa.field(f"feature_{snake(f)}", pa.float64()) for f in self.feature_names),
        ]
        metadata = {PROVENANCE_KEY: self.provenance_json.encode()} if self.provenance_json else None
        return pa.schema(fields, metadata=metadata)

    def _frames_batch(self, block: ResultBlock) -> pa.RecordBatch:
        n = len(block)
        obs, css, dss = block.observations, block.css, block.dss
        road = block.road
        if road is not None:
            updated = road.updated
            way = np.where(updated, road.way_id, -1).astype(np.int64)
            inter = np.where(updated, road.intersection_id, -1).astype(np.int64)
            distance = np.where(updated & np.isfinite(road.intersection_distance_m),
                                road.intersection_distance_m, np.nan)
        else:
            way = np.full(n, -1, np.int64)
            inter = np.full(n, -1, np.int64)
            distance = np.full(n, np.nan)
        columns: dict[str, Any] = {
            "drive": pa.array([self.drive] * n, pa.string()),
            "frame": obs.index,
            "t_ns": obs.t_ns,
            "segment": np.full(n, obs.segment, np.int32),
            "lat": css.lat,
            "lon": css.lon,
        }
        css_values = (css.x, css.y, np.degrees(css.heading), css.speed, css.accel, np.degrees(css.yaw_rate))
        for name, values in zip(CSS_LOGGED, css_values, strict=True):
            columns[f"css_{snake(name)}"] = values
        for j, signal in enumerate(SIGNAL_NAMES):
            columns[f"css_can_{snake(signal)}"] = obs.signals[:, j]
        columns["gps_fix"] = obs.gps.has_fix
        columns["gps_lat"] = obs.gps.lat
        columns["gps_lon"] = obs.gps.lon
        columns["rc"] = pa.array(block.external.rc, pa.string())
        columns["ecs"] = pa.array(block.external.ecs, pa.string())
        columns["tcs"] = pa.array(block.external.tcs, pa.string())
        columns["rc_way_id"] = pa.array(way, mask=way < 0)
        columns["rc_intersection_id"] = pa.array(inter, mask=inter < 0)
        columns["rc_intersection_distance_m"] = distance
        columns["members"] = pa.array([list(m) for m in dss.members], pa.list_(pa.string()))
        columns["estimate"] = pa.array(dss.estimate, pa.string())
        columns["predicted"] = pa.array(dss.predicted_next, pa.string())
        columns["truth"] = pa.array(block.truth if block.truth is not None else [None] * n, pa.string())
        for k, m in enumerate(self.maneuvers):
            columns[f"loglik_{m}"] = dss.loglik[:, k]
        for k, m in enumerate(self.maneuvers):
            columns[f"posterior_{m}"] = dss.posterior[:, k]
        arbiter = dss.arbiter if dss.arbiter is not None else np.full_like(dss.posterior, np.nan)
        for k, m in enumerate(self.maneuvers):
            columns[f"arbiter_{m}"] = arbiter[:, k]
        columns["margin"] = winner_margin(dss.loglik, dss.estimate, self.maneuvers)
        columns["scored"] = dss.scored
        for j, f in enumerate(self.feature_names):
            columns[f"feature_{snake(f)}"] = block.features[:, j]
        schema = self._schema()
        arrays = [pa.array(columns[f.name], f.type) if not isinstance(columns[f.name], pa.Array)
                  else columns[f.name] for f in schema]
        return pa.RecordBatch.from_arrays(arrays, schema=schema)


class TeeSink:
    """Several sinks fed the same blocks (e.g. a recording and the tables in one pass)."""

    def __init__(self, *sinks: Sink) -> None:
        self.sinks = sinks

    def add(self, block: ResultBlock) -> None:
        for sink in self.sinks:
            sink.add(block)

    def warn(self, t_ns: int, frame: int, text: str) -> None:
        for sink in self.sinks:
            sink.warn(t_ns, frame, text)

    def finish(self, evaluation: DriveEvaluation | None, summary: str | None) -> None:
        for sink in self.sinks:
            sink.finish(evaluation, summary)

    def close(self) -> None:
        for sink in self.sinks:
            sink.close()

    def warnings(self, path: object) -> list[str]:
        lines: list[str] = []
        for sink in self.sinks:
            more = getattr(sink, "warnings", None)
            if callable(more):
                lines += more(path)
        return lines


# ---- per drive ------------------------------------------------------------------------------------


@dataclass(frozen=True)
class DriveSummary:
    """One row of the per-drive table."""

    drive: str
    path: str
    duration_s: float
    frames: int
    segments: int
    streams: Mapping[str, Sequence[str]]
    warnings: Sequence[str]
    partial: bool
    map: str | None
    wall_s: float
    evaluation: DriveEvaluation | None = None

    def row(self) -> dict[str, Any]:
        figures: dict[str, Any] = {"frame_accuracy": None, "macro_f1": None, "events_total": None,
                                   "events_detected": None, "events_false": None, "mean_latency_s": None}
        if self.evaluation is not None:
            rep = report(self.evaluation.counts)
            events = rep["events"]
            figures = {"frame_accuracy": rep["frame_accuracy"], "macro_f1": rep["macro_f1"],
                       "events_total": events["total"], "events_detected": events["detected"],
                       "events_false": events["false"], "mean_latency_s": events["mean_latency_s"]}
        return {
            "drive": self.drive, "path": self.path, "duration_s": self.duration_s, "frames": self.frames,
            "segments": self.segments,
            "streams": ";".join(f"{role}={','.join(t)}" for role, t in sorted(self.streams.items()) if t),
            "warnings": list(self.warnings), "partial": self.partial, "map": self.map, "wall_s": self.wall_s,
            **figures,
        }


DRIVES_SCHEMA = pa.schema([
    pa.field("drive", pa.string()), pa.field("path", pa.string()), pa.field("duration_s", pa.float64()),
    pa.field("frames", pa.int64()), pa.field("segments", pa.int64()), pa.field("streams", pa.string()),
    pa.field("warnings", pa.list_(pa.string())), pa.field("partial", pa.bool_()),
    pa.field("map", pa.string()),
    pa.field("wall_s", pa.float64()), pa.field("frame_accuracy", pa.float64()),
    pa.field("macro_f1", pa.float64()), pa.field("events_total", pa.int64()),
    pa.field("events_detected", pa.int64()), pa.field("events_false", pa.int64()),
    pa.field("mean_latency_s", pa.float64()),
])


def drives_table(rows: Sequence[Mapping[str, Any]]) -> pa.Table:
    return pa.Table.from_pylist([dict(r) for r in rows], schema=DRIVES_SCHEMA)


@dataclass(frozen=True)
class DriveTables:
    """Every table of one drive, as pandas DataFrames (what :func:`replay.analyse` returns)."""

    frames: pd.DataFrame
    drive: pd.DataFrame
    events: pd.DataFrame
    mismatches: pd.DataFrame
