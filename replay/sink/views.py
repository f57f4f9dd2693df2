"""The recording's views: one small class per entity group, each with ``add(block)`` and ``flush``.

A view reads what it shows from the pipeline's :class:`~replay.pipeline.ResultBlock` (the real
domain types), buffers it as columns and sends them when the sink flushes. Adding a view to the
recording is one class here, one entry in :func:`replay.sink.default_views` and one line in the
blueprint (:mod:`replay.blueprint`).
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
import pyarrow as pa
import rerun as rr

from estimator.observation import SIGNAL_NAMES
from replay import entities as ep
from replay.align import valid_fix
from replay.records import CameraImage
from replay.sink.columns import GappedSeries, Rows, ScalarSeries, StateLane, time_columns
from replay.sink.style import (
    INTERSECTION_COLORS,
    OTHER_ROAD_COLOR,
    RAW_ENCODINGS,
    ROAD_COLORS,
    UNKNOWN_COLOR,
    Rgb,
    compressed_media_type,
    maneuver_color,
    part_color,
    rgb_array,
)

if TYPE_CHECKING:
    from estimator.dss import DssEvent
    from geo.osm_map import RoadMap
    from replay.pipeline import ResultBlock

logger = logging.getLogger(__name__)

#: Encoded images buffered per camera before they are sent early (bounds memory for big images).
IMAGE_BLOCK_BYTES = 16 * 1024 * 1024
#: Arrow type of rerun's ``Blob`` component (a column of this type is taken as is).
_BLOB_TYPE = pa.list_(pa.field("item", pa.uint8(), nullable=False))


def _frames_times(block: ResultBlock) -> tuple[np.ndarray, np.ndarray]:
    obs = block.observations
    return obs.index, obs.t_ns


def _at(stream: rr.RecordingStream, t_ns: int, frame: int) -> None:
    stream.set_time(ep.TIMELINE_FRAME, sequence=frame)
    stream.set_time(ep.TIMELINE_TIME, timestamp=np.datetime64(t_ns, "ns"))


class MapView:
    """``/map/roads`` and ``/map/intersections``: the mapped area, static, once the map is known."""

    def __init__(self) -> None:
        self._pending: RoadMap | None = None
        self.logged = False

    def add(self, block: ResultBlock) -> None:
        context = block.context
        if not self.logged and self._pending is None and context is not None and context.road_map is not None:
            self._pending = context.road_map

    def flush(self, stream: rr.RecordingStream) -> None:
        road_map, self._pending = self._pending, None
        if road_map is None:
            return
        strips, colors, radii = [], [], []
        for way in road_map.ways:
            lat_lon = np.column_stack([np.asarray(way.lat, float), np.asarray(way.lon, float)])
            if len(lat_lon) < 2:
                continue
            strips.append(lat_lon)
            colors.append(ROAD_COLORS.get(way.highway, OTHER_ROAD_COLOR))
            radii.append(-2.5 if way.highway.startswith("motorway") else -1.5)  # negative: UI points
        if strips:
            stream.log(
                ep.MAP_ROADS,
                rr.GeoLineStrings(
                    lat_lon=strips, colors=rgb_array(colors), radii=np.asarray(radii, np.float32)
                ),
                static=True,
            )
        points = road_map.intersections
        if points:
            stream.log(
                ep.MAP_INTERSECTIONS,
                rr.GeoPoints(
                    lat_lon=[(p.lat, p.lon) for p in points],
                    colors=rgb_array([INTERSECTION_COLORS.get(p.kind, UNKNOWN_COLOR) for p in points]),
                    radii=rr.Radius.ui_points(2.5),
                ),
                static=True,
            )
        self.logged = True


class GpsView:
    """``/vehicle/gps``: the raw valid fixes at the frames they fell in."""

    def __init__(self) -> None:
        self.rows = Rows()

    def add(self, block: ResultBlock) -> None:
        frames, times = _frames_times(block)
        for frame, t_ns, fixes in zip(frames.tolist(), times.tolist(), block.aligned.fixes, strict=True):
            for fix in fixes:
                if valid_fix(fix):
                    self.rows.add(frame, t_ns, (fix.lat, fix.lon))

    def flush(self, stream: rr.RecordingStream) -> None:
        if len(self.rows):
            positions = np.array(self.rows.payloads, dtype=np.float64)
            stream.send_columns(ep.VEHICLE_GPS, indexes=self.rows.indexes(),
                                columns=rr.GeoPoints.columns(positions=positions))
            self.rows.clear()


class TrackView:
    """``/vehicle/track``: the filtered position coloured by the estimate, and its static trail."""

    def __init__(self) -> None:
        self._frames: list[np.ndarray] = []
        self._times: list[np.ndarray] = []
        self._lat_lon: list[np.ndarray] = []
        self._estimate: list[str] = []
        self._tail: tuple[float, float, str] | None = None  # joins one flush's trail to the next
        self._trail_blocks = 0

    def add(self, block: ResultBlock) -> None:
        css = block.css
        ok = css.initialised & np.isfinite(css.lat) & np.isfinite(css.lon)
        if not ok.any():
            return
        frames, times = _frames_times(block)
        self._frames.append(frames[ok])
        self._times.append(times[ok])
        self._lat_lon.append(np.column_stack([css.lat[ok], css.lon[ok]]))
        estimate = block.dss.estimate
        self._estimate.extend(estimate[i] for i in np.flatnonzero(ok).tolist())

    def flush(self, stream: rr.RecordingStream) -> None:
        if not self._frames:
            return
        frames, times = np.concatenate(self._frames), np.concatenate(self._times)
        lat_lon = np.concatenate(self._lat_lon)
        estimate = self._estimate
        colors = rgb_array([maneuver_color(e) for e in estimate])
        stream.send_columns(ep.VEHICLE_TRACK, indexes=time_columns(frames, times),
                            columns=rr.GeoPoints.columns(positions=lat_lon, colors=colors))
        self._log_trail(stream, lat_lon, estimate)
        self._frames, self._times, self._lat_lon, self._estimate = [], [], [], []

    def _log_trail(self, stream: rr.RecordingStream, lat_lon: np.ndarray, estimate: list[str]) -> None:
        """This flush's track as static polylines, one per run of one estimate, in its colour."""
        points = [(float(a), float(b), e) for (a, b), e in zip(lat_lon.tolist(), estimate, strict=True)]
        if self._tail is not None:
            points.insert(0, self._tail)
        strips: list[np.ndarray] = []
        colors: list[Rgb] = []
        start = 0
        for i in range(1, len(points) + 1):
            if i == len(points) or points[i][2] != points[start][2]:
                # Each strip runs into the next run's first point so the trail has no holes.
                end = min(i + 1, len(points))
                if end - start >= 2:
                    strips.append(np.array([p[:2] for p in points[start:end]], dtype=np.float64))
                    colors.append(maneuver_color(points[start][2]))
                start = i
        self._tail = points[-1]
        if strips:
            stream.log(
                f"{ep.VEHICLE_TRAIL}/{self._trail_blocks:05d}",
                rr.GeoLineStrings(lat_lon=strips, colors=rgb_array(colors), radii=rr.Radius.ui_points(4.0)),
                static=True,
            )
            self._trail_blocks += 1


class LocalMapView:
    """``/local/...``: the map and the filtered track in local metres (x east, y north), for a 2D view
    that needs no online map tiles (``--no-tiles``). y is logged negated: Rerun's 2D views point y down.
    """

    def __init__(self) -> None:
        self._road_map: RoadMap | None = None
        self._projection: object = None
        self.logged = False
        self.rows = Rows()
        self._trail: list[tuple[float, float, str]] = []
        self._trail_blocks = 0

    def add(self, block: ResultBlock) -> None:
        context = block.context
        if context is None:
            return
        if not self.logged and self._road_map is None and context.road_map is not None:
            self._road_map, self._projection = context.road_map, context.projection
        css = block.css
        ok = css.initialised & np.isfinite(css.x) & np.isfinite(css.y)
        frames, times = _frames_times(block)
        estimate = block.dss.estimate
        for i in np.flatnonzero(ok).tolist():
            point = (float(css.x[i]), -float(css.y[i]), estimate[i])
            self.rows.add(int(frames[i]), int(times[i]), point)
            self._trail.append(point)

    def flush(self, stream: rr.RecordingStream) -> None:
        if self._road_map is not None and not self.logged:
            self._log_map(stream, self._road_map, self._projection)
            self.logged = True
        if len(self.rows):
            payloads = self.rows.payloads
            stream.send_columns(
                ep.LOCAL_TRACK, indexes=self.rows.indexes(),
                columns=rr.Points2D.columns(positions=np.array([p[:2] for p in payloads], np.float32),
                                            colors=rgb_array([maneuver_color(p[2]) for p in payloads]),
                                            radii=np.full(len(payloads), -4.0, np.float32)),
            )
            self.rows.clear()
        if len(self._trail) >= 2:
            strips = [np.array([p[:2] for p in self._trail], np.float32)]
            stream.log(f"{ep.LOCAL_TRACK}/trail/{self._trail_blocks:05d}",
                       rr.LineStrips2D(strips, colors=[(200, 200, 200)], radii=rr.Radius.ui_points(1.5)),
                       static=True)
            self._trail_blocks += 1
            self._trail = self._trail[-1:]

    @staticmethod
    def _log_map(stream: rr.RecordingStream, road_map: RoadMap, projection: object) -> None:
        to_local = projection.to_local  # type: ignore[attr-defined]
        strips, colors = [], []
        for way in road_map.ways:
            if len(way.lat) < 2:
                continue
            x, y = to_local(np.asarray(way.lat, float), np.asarray(way.lon, float))
            strips.append(np.column_stack([x, -y]).astype(np.float32))
            colors.append(ROAD_COLORS.get(way.highway, OTHER_ROAD_COLOR))
        if strips:
            stream.log(ep.LOCAL_ROADS, rr.LineStrips2D(strips, colors=rgb_array(colors),
                                                       radii=rr.Radius.ui_points(1.5)), static=True)
        points = road_map.intersections
        if points:
            x, y = to_local(np.array([p.lat for p in points]), np.array([p.lon for p in points]))
            stream.log(ep.LOCAL_INTERSECTIONS,
                       rr.Points2D(np.column_stack([x, -y]),
                                   colors=rgb_array([INTERSECTION_COLORS.get(p.kind, UNKNOWN_COLOR)
                                                     for p in points]),
                                   radii=rr.Radius.ui_points(2.5)), static=True)


#: The filtered CSS signals logged per frame (``/css/<name>``), before the raw CAN signals.
CSS_LOGGED: tuple[str, ...] = ("x", "y", "heading_deg", "speed", "accel", "yaw_rate_deg_s")


class CssView:
    """``/css/<signal>``: the filtered state and the decoded signals (``/css/can/<signal>``)."""

    def __init__(self) -> None:
        self.series = ScalarSeries(
            [ep.css_path(n) for n in (*CSS_LOGGED, *(f"can/{s}" for s in SIGNAL_NAMES))]
        )

    def add(self, block: ResultBlock) -> None:
        css = block.css
        values = np.column_stack(
            [css.x, css.y, np.degrees(css.heading), css.speed, css.accel, np.degrees(css.yaw_rate),
             block.observations.signals]
        )
        self.series.add(*_frames_times(block), values)

    def flush(self, stream: rr.RecordingStream) -> None:
        self.series.flush(stream)


class FeatureView:
    """``/css/features/<feature>``: the features the metastate HMMs score."""

    def __init__(self, names: Sequence[str]) -> None:
        self.series = ScalarSeries([ep.feature_path(n) for n in names])

    def add(self, block: ResultBlock) -> None:
        self.series.add(*_frames_times(block), block.features)

    def flush(self, stream: rr.RecordingStream) -> None:
        self.series.flush(stream)


class LoglikView:
    """``/dss/loglik/<Maneuver>``: each metastate's log-likelihood while it is in the DSS."""

    def __init__(self, maneuvers: Sequence[str]) -> None:
        self.series = GappedSeries([ep.loglik_path(m) for m in maneuvers])

    def add(self, block: ResultBlock) -> None:
        self.series.add(*_frames_times(block), block.dss.loglik)

    def flush(self, stream: rr.RecordingStream) -> None:
        self.series.flush(stream)


def winner_margin(loglik: np.ndarray, estimate: Sequence[str], maneuvers: Sequence[str]) -> np.ndarray:
    """Per frame: the estimate's log-likelihood minus the best other member's (NaN with one member).

    *loglik* (n, K) holds NaN for non-members (columns in *maneuvers* order).
    """
    column = {m: k for k, m in enumerate(maneuvers)}
    rows = np.arange(len(estimate))
    est = np.array([column.get(e, 0) for e in estimate], dtype=np.intp)
    own = loglik[rows, est] if len(est) else np.empty(0)
    others = loglik.copy()
    others[rows, est] = np.nan
    with np.errstate(invalid="ignore"):
        valid = ~np.isnan(others).all(axis=1)
        best_other = np.full(len(estimate), np.nan)
        if valid.any():
            best_other[valid] = np.nanmax(others[valid], axis=1)
        margin = own - best_other
    margin[~np.isfinite(margin)] = np.nan
    return margin


class PosteriorView:
    """``/dss/posterior/<Maneuver>`` (each member's posterior, normalised over the members) and
    ``/dss/margin`` (the estimate's log-likelihood margin over the runner-up): the readable form
    of the likelihood traces, which span thousands of nats."""

    def __init__(self, maneuvers: Sequence[str]) -> None:
        self.maneuvers = tuple(maneuvers)
        self.posterior = GappedSeries([ep.posterior_path(m) for m in maneuvers])
        self.arbiter = GappedSeries([ep.arbiter_path(m) for m in maneuvers])
        self.margin = ScalarSeries([ep.DSS_MARGIN])

    def add(self, block: ResultBlock) -> None:
        frames, times = _frames_times(block)
        self.posterior.add(frames, times, block.dss.posterior)
        if block.dss.arbiter is not None:
            self.arbiter.add(frames, times, block.dss.arbiter)
        margin = winner_margin(block.dss.loglik, block.dss.estimate, self.maneuvers)
        self.margin.add(frames, times, margin[:, None])

    def flush(self, stream: rr.RecordingStream) -> None:
        self.posterior.flush(stream)
        self.arbiter.flush(stream)
        self.margin.flush(stream)


class ExplainView:
    """``/explain/<feature>``: each feature's part of ``/dss/margin`` (the estimate over the runner-up),
    and with labels ``/truth/margin`` and ``/truth/explain/<feature>``, the same against the true
    maneuver where it is another DSS member (:mod:`estimator.attribution`; the parts of a frame sum to
    its margin). Needs a pipeline that explains (``DrivePipeline(..., explain=True)``); else empty.
    """

    def __init__(self, part_names: Sequence[str]) -> None:
        self.part_names = tuple(part_names)
        self.vs_runner = GappedSeries([ep.explain_path(n) for n in self.part_names])
        self.vs_truth = GappedSeries([ep.truth_explain_path(n) for n in self.part_names])
        self.truth_margin = GappedSeries([ep.TRUTH_MARGIN])
        self._styled = False

    def add(self, block: ResultBlock) -> None:
        from replay.explain import explain_block

        explained = explain_block(block)
        if explained is None:
            return
        frames, times = _frames_times(block)
        self.vs_runner.add(frames, times, explained.vs_runner)
        if block.truth is not None:
            self.vs_truth.add(frames, times, explained.vs_truth)
            self.truth_margin.add(frames, times, explained.margin_truth[:, None])

    def flush(self, stream: rr.RecordingStream) -> None:
        if not self._styled:
            self._styled = True
            for i, name in enumerate(self.part_names):
                style = rr.SeriesLines(colors=[part_color(i, name)], names=[name])
                stream.log(ep.explain_path(name), style, static=True)
                stream.log(ep.truth_explain_path(name), style, static=True)
            style = rr.SeriesLines(colors=[(230, 230, 230)], names=["margin over the truth"], widths=[2.0])
            stream.log(ep.TRUTH_MARGIN, style, static=True)
        self.vs_runner.flush(stream)
        self.vs_truth.flush(stream)
        self.truth_margin.flush(stream)


class StateLanesView:
    """The state timelines: estimate, predicted next, truth, DSS members, RC / ECS / TCS.

    A lane gets a row only where its value changes; ``/dss/members`` has one lane per maneuver
    (its name while it is a member, "" while it is not). ``dss=False`` keeps the truth lane only,
    ``truth=False`` everything else (a compare recording logs one truth and two estimators).
    """

    def __init__(self, maneuvers: Sequence[str], *, dss: bool = True, truth: bool = True) -> None:
        self.maneuvers = tuple(maneuvers)
        self.with_dss, self.with_truth = dss, truth
        self.estimate = StateLane(ep.DSS_ESTIMATE)
        self.predicted = StateLane(ep.DSS_PREDICTED)
        self.truth = StateLane(ep.TRUTH_MANEUVER)
        self.members = StateLane(ep.DSS_MEMBERS)
        self.rc = StateLane(ep.RCS_STATE)
        self.ecs = StateLane(ep.ECS_STATE)
        self.tcs = StateLane(ep.TCS_STATE)

    def add(self, block: ResultBlock) -> None:
        frames, times = _frames_times(block)
        f, t = frames.tolist(), times.tolist()
        dss = block.dss
        if block.truth is not None and self.with_truth:
            self.truth.add(f, t, block.truth)
        if not self.with_dss:
            return
        self.estimate.add(f, t, dss.estimate)
        known = [i for i, p in enumerate(dss.predicted_next) if p is not None]
        self.predicted.add(
            [f[i] for i in known], [t[i] for i in known], [dss.predicted_next[i] for i in known]
        )
        lanes = {}
        for members in dict.fromkeys(dss.members):
            chosen = set(members)
            lanes[members] = tuple(m if m in chosen else "" for m in self.maneuvers)
        self.members.add(f, t, [lanes[m] for m in dss.members])
        self.rc.add(f, t, block.external.rc)
        self.ecs.add(f, t, block.external.ecs)
        self.tcs.add(f, t, block.external.tcs)

    def flush(self, stream: rr.RecordingStream) -> None:
        for lane in (self.estimate, self.predicted, self.truth, self.rc, self.ecs, self.tcs):
            lane.flush(stream)
        self.members.flush(stream, lanes=len(self.maneuvers))


class RcBasisView:
    """``/rcs/basis``: why the RC changed (intersection, distance, way), and the distance series."""

    def __init__(self) -> None:
        self.rows = Rows()
        self.distance = ScalarSeries([ep.RCS_INTERSECTION_DISTANCE])
        self._last: str | None = None

    def add(self, block: ResultBlock) -> None:
        frames, times = _frames_times(block)
        road = block.road
        if road is None:
            return
        distance = np.where(road.updated & np.isfinite(road.intersection_distance_m),
                            road.intersection_distance_m, np.nan)
        self.distance.add(frames, times, distance[:, None])
        rc = block.external.rc
        for i in np.flatnonzero(road.updated).tolist():
            if rc[i] != self._last:
                text = f"RC {self._last or 'start'} → {rc[i]}: {describe_basis(road.decision(i))}"
                self.rows.add(int(frames[i]), int(times[i]), text)
                self._last = rc[i]

    def flush(self, stream: rr.RecordingStream) -> None:
        self.distance.flush(stream)
        if len(self.rows):
            stream.send_columns(ep.RCS_BASIS, indexes=self.rows.indexes(),
                                columns=rr.TextLog.columns(text=list(self.rows.payloads),
                                                           level=["INFO"] * len(self.rows)))
            self.rows.clear()


def describe_basis(decision: object) -> str:
    """One line, e.g. ``intersection 42 at 31.0 m; way 7 (residential, Elm St)`` for an RcDecision."""
    inter = getattr(decision, "intersection_id", None)
    parts = []
    if inter is not None:
        distance = getattr(decision, "intersection_distance_m", math.inf)
        at = f" at {distance:.1f} m" if distance is not None and math.isfinite(distance) else ""
        parts.append(f"intersection {inter}{at}")
    else:
        parts.append("no intersection near")
    way = getattr(decision, "way_id", None)
    if way is not None:
        kind, name = getattr(decision, "way_type", ""), getattr(decision, "way_name", "")
        details = ", ".join(str(x) for x in (kind, name) if x)
        parts.append(f"way {way}" + (f" ({details})" if details else ""))
    else:
        parts.append("no way matched")
    ramp = getattr(decision, "ramp_node_id", None)
    if ramp is not None:
        parts.append(f"ramp node {ramp}")
    basis = getattr(decision, "basis", "")
    if basis:
        parts.append(str(basis))
    return "; ".join(parts)


class _ImageColumn:
    """Encoded images of one camera, sent as one ``EncodedImage`` column."""

    def __init__(self) -> None:
        self.frames: list[int] = []
        self.times: list[int] = []
        self.blobs: list[bytes] = []
        self.media_types: list[str] = []
        self.nbytes = 0

    def add(self, frame: int, t_ns: int, data: bytes, media_type: str) -> None:
        self.frames.append(frame)
        self.times.append(t_ns)
        self.blobs.append(data)
        self.media_types.append(media_type)
        self.nbytes += len(data)

    def send(self, stream: rr.RecordingStream, path: str) -> None:
        if not self.blobs:
            return
        # The blob column straight as an Arrow list<uint8> array: one copy of the bytes, no
        # per-image conversion (rerun's own path makes one numpy and one Arrow array per image).
        lengths = np.fromiter((len(b) for b in self.blobs), np.int32, len(self.blobs))
        offsets = np.concatenate([np.zeros(1, np.int32), np.cumsum(lengths, dtype=np.int32)])
        content = pa.array(np.frombuffer(b"".join(self.blobs), np.uint8))
        blob = pa.ListArray.from_arrays(pa.array(offsets), content, type=_BLOB_TYPE)
        stream.send_columns(
            path,
            indexes=time_columns(np.asarray(self.frames, np.int64), np.asarray(self.times, np.int64)),
            columns=rr.EncodedImage.columns(blob=blob, media_type=self.media_types),
        )
        self.frames, self.times, self.blobs, self.media_types, self.nbytes = [], [], [], [], 0


class CameraView:
    """``/camera/<name>``: JPEG/PNG bytes pass through untouched; raw images by their encoding.

    An image that cannot be shown (unknown encoding, fewer bytes than ``step * height``) is
    skipped and counted; :meth:`warnings` says so once per camera and kind.
    """

    def __init__(self) -> None:
        self._encoded: dict[str, _ImageColumn] = {}
        self._stream: rr.RecordingStream | None = None
        self._raw: list[tuple[int, int, str, rr.Image]] = []
        self.skipped: dict[tuple[str, str], int] = {}

    def add(self, block: ResultBlock) -> None:
        for frame, images in zip(block.observations.index.tolist(), block.aligned.images, strict=True):
            for image in images:
                self._add(frame, image)

    def _add(self, frame: int, image: CameraImage) -> None:
        path = ep.camera_path(image.camera)
        media = compressed_media_type(image.format)
        if media is not None:
            column = self._encoded.get(path)
            if column is None:
                column = self._encoded[path] = _ImageColumn()
            column.add(frame, image.t_ns, image.data, media)
            if column.nbytes >= IMAGE_BLOCK_BYTES and self._stream is not None:
                column.send(self._stream, path)
            return
        archetype, problem = raw_image(image)
        if archetype is None:
            key = (image.camera, problem)
            self.skipped[key] = self.skipped.get(key, 0) + 1
            return
        self._raw.append((frame, image.t_ns, path, archetype))

    def flush(self, stream: rr.RecordingStream) -> None:
        self._stream = stream
        for path, column in self._encoded.items():
            column.send(stream, path)
        for frame, t_ns, path, archetype in self._raw:
            _at(stream, t_ns, frame)
            stream.log(path, archetype)
        self._raw = []

    def warnings(self, path: object) -> list[str]:
        return [f"{path}: camera {camera}: {count} image(s) not shown: {problem}"
                for (camera, problem), count in sorted(self.skipped.items())]


def raw_image(image: CameraImage) -> tuple[rr.Image | None, str]:
    """A raw ``sensor_msgs/Image`` as :class:`rr.Image` (row padding dropped), or why it cannot be."""
    encoding = image.format.strip().lower()
    if encoding not in RAW_ENCODINGS:
        return None, f"encoding {image.format!r} not supported"
    width, height = image.width, image.height
    if width <= 0 or height <= 0:
        return None, f"bad size {width}x{height}"
    color_model, datatype, channels = RAW_ENCODINGS[encoding]
    dtype = np.uint16 if datatype == "u16" else np.uint8
    row_bytes = width * channels * np.dtype(dtype).itemsize
    step = image.step or row_bytes
    if step < row_bytes or len(image.data) < step * (height - 1) + row_bytes:
        return None, f"data shorter than step x height ({len(image.data)} < {step} x {height} bytes)"
    buffer = np.frombuffer(image.data, dtype=np.uint8)
    padded = np.zeros(step * height, np.uint8)
    padded[: min(len(buffer), len(padded))] = buffer[: len(padded)]
    rows = padded.reshape(height, step)[:, :row_bytes]
    pixels = np.ascontiguousarray(rows).view(dtype).reshape(height, width, channels)
    return rr.Image(pixels, color_model=color_model), ""


class EventView:
    """``/dss/events``: every graft, prune and reset with its details, and the drive's warnings."""

    def __init__(self) -> None:
        self.rows = Rows()

    def add(self, block: ResultBlock) -> None:
        for event in block.events:
            self.rows.add(event.frame, event.t_ns, (describe_dss_event(event), "INFO"))
        gap = block.gap
        if gap is not None:
            obs = block.observations
            text = (f"gap in the data: nothing in any stream for {(gap.end_ns - gap.start_ns) / 1e9:.1f} s; "
                    "the estimator restarts here")
            self.rows.add(int(obs.index[0]), int(obs.t_ns[0]), (text, "WARN"))

    def warn(self, t_ns: int, frame: int, text: str) -> None:
        self.rows.add(frame, t_ns, (text, "WARN"))

    def flush(self, stream: rr.RecordingStream) -> None:
        if len(self.rows):
            stream.send_columns(
                ep.DSS_EVENTS, indexes=self.rows.indexes(),
                columns=rr.TextLog.columns(text=[p[0] for p in self.rows.payloads],
                                           level=[p[1] for p in self.rows.payloads]),
            )
            self.rows.clear()


def describe_dss_event(event: DssEvent) -> str:
    """The event-log line of a graft, prune or reset: metastate, RC before/after, DSS size before/after."""
    before = "/".join(str(v) for v in event.external_before.values()) or "-"
    after = "/".join(str(v) for v in event.external_after.values()) or "-"
    what = f"{event.kind} {event.maneuver}" if event.maneuver else event.kind
    text = f"{what}: {before} → {after}, DSS {event.size_before} → {event.size_after}"
    return f"{text} ({event.detail})" if event.detail else text
