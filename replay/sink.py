"""Where the replay loop's results go: a Rerun recording (:class:`RerunSink`) or nowhere (:class:`NullSink`).

The pipeline calls the same methods on either sink, so the whole loop runs headless in tests (as
KISS-ICP's ``StubVisualizer`` lets its pipeline do). The Rerun sink streams: per-frame values are
buffered in columns for ``flush_every_frames`` frames and sent with ``send_columns`` in one block
per entity, so memory stays flat in the drive's length and the per-row logging cost is paid once
per block. The scalar series (CSS signals, features, log-likelihoods) go into preallocated numpy
blocks, one row per frame, so a frame costs one array assignment per group, not one Python call
per value. Encoded (JPEG/PNG) images are buffered the same way, as one ``EncodedImage`` column
per camera and block (sent early past ``IMAGE_BLOCK_BYTES``); raw images and events, which are
rare, are logged as they come.

Everything is logged on the contract's two timelines (``time``: the drive's clock, ``frame``: the
estimator's observation index); the stream's automatic ``log_time``/``log_tick`` timelines are
switched off so a user sees only those two. Entity paths come from :mod:`replay.entities`.

Colours: one per maneuver (``MANEUVER_COLORS``) and per RC state (``RC_COLORS``), the same in the
state timelines, the likelihood plot and the map track.
"""

from __future__ import annotations

import functools
import logging
import math
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Literal, Protocol

import numpy as np
import pyarrow as pa
import rerun as rr

from estimator.vocabulary import DEFAULT_ECS, DEFAULT_TCS, MANEUVER_COLORS, MANEUVERS, RC_COLORS, RC_UNKNOWN
from replay import entities as ep
from replay.records import CameraImage

logger = logging.getLogger(__name__)

Rgb = tuple[int, int, int]

#: Road colours on the map by OSM ``highway`` type; motorways stand out in the RC ``Highway`` blue.
# The map is a muted background (dark, thin) so the track, coloured by the estimate, stands out.
ROAD_COLORS: dict[str, Rgb] = {
    "motorway": (40, 80, 150),
    "motorway_link": (40, 120, 60),
    "trunk": (60, 100, 150),
    "trunk_link": (40, 120, 60),
    "primary": (150, 105, 45),
    "secondary": (130, 120, 70),
    "tertiary": (105, 105, 90),
}
OTHER_ROAD_COLOR: Rgb = (80, 80, 80)
INTERSECTION_COLORS: dict[str, Rgb] = {
    "urban": RC_COLORS["Intersection"],
    "interchange": RC_COLORS["Highway"],
    "merge": RC_COLORS["Ramp"],
}
UNKNOWN_COLOR: Rgb = (200, 200, 200)

ColorModel = Literal["RGB", "BGR", "RGBA", "BGRA", "L"]
#: Raw ``sensor_msgs/Image`` encodings -> (rerun color model, channel datatype, channels).
RAW_ENCODINGS: dict[str, tuple[ColorModel, str, int]] = {
    "rgb8": ("RGB", "u8", 3),
    "bgr8": ("BGR", "u8", 3),
    "rgba8": ("RGBA", "u8", 4),
    "bgra8": ("BGRA", "u8", 4),
    "mono8": ("L", "u8", 1),
    "8uc1": ("L", "u8", 1),
    "mono16": ("L", "u16", 1),
    "16uc1": ("L", "u16", 1),
}
COMPRESSED_MEDIA_TYPES: dict[str, str] = {"jpeg": "image/jpeg", "jpg": "image/jpeg", "png": "image/png"}
#: Encoded images buffered per camera before they are sent early (bounds memory for big images).
IMAGE_BLOCK_BYTES = 16 * 1024 * 1024
#: Arrow type of rerun's ``Blob`` component (a column of this type is taken as is).
_BLOB_TYPE = pa.list_(pa.field("item", pa.uint8(), nullable=False))


@dataclass(frozen=True, slots=True)
class RcBasis:
    """Why the roadway classifier chose its state: the intersection and way it was based on."""

    intersection_id: int | str | None = None
    intersection_distance_m: float | None = None
    way_id: int | str | None = None
    way_type: str | None = None
    way_name: str | None = None

    @classmethod
    def from_decision(cls, decision: Any) -> RcBasis:
        """Copy the basis fields of a ``geo.rcs.RcDecision`` (or anything with those attributes)."""
        return cls(
            intersection_id=getattr(decision, "intersection_id", None),
            intersection_distance_m=getattr(decision, "intersection_distance_m", None),
            way_id=getattr(decision, "way_id", None),
            way_type=getattr(decision, "way_type", None),
            way_name=getattr(decision, "way_name", None),
        )

    def describe(self) -> str:
        """One line for the event log, e.g. ``intersection 42 at 31.0 m; way 7 (residential, Elm St)``."""
        parts = []
        if self.intersection_id is not None:
            distance = self.intersection_distance_m
            at = f" at {distance:.1f} m" if distance is not None and math.isfinite(distance) else ""
            parts.append(f"intersection {self.intersection_id}{at}")
        else:
            parts.append("no intersection near")
        if self.way_id is not None:
            details = ", ".join(str(x) for x in (self.way_type, self.way_name) if x)
            parts.append(f"way {self.way_id}" + (f" ({details})" if details else ""))
        else:
            parts.append("no way matched")
        return "; ".join(parts)


@dataclass(frozen=True, slots=True)
class FrameLog:
    """Everything the recording shows for one estimator frame (built by the pipeline, one per frame).

    ``loglik`` holds the log-likelihoods of the DSS *members* only; a maneuver absent from it (or
    from ``members``) is not plotted at this frame, so grafts and prunes show in the plot (the frame
    after a prune gets an empty row, which the viewer draws as a break in the line).
    ``gps_fixes`` are the raw ``(lat, lon)`` fixes that fell in this frame (often one, maybe none);
    ``track_lat``/``track_lon`` the Kalman-filtered position (None before the filter has a fix).
    """

    frame: int
    t_ns: int
    estimate: str
    members: tuple[str, ...]
    loglik: Mapping[str, float] = field(default_factory=dict)
    predicted_next: str | None = None
    css: Mapping[str, float] = field(default_factory=dict)
    features: Mapping[str, float] = field(default_factory=dict)
    gps_fixes: tuple[tuple[float, float], ...] = ()
    track_lat: float | None = None
    track_lon: float | None = None
    rc: str = RC_UNKNOWN
    rc_basis: RcBasis | None = None
    ecs: str = DEFAULT_ECS
    tcs: str = DEFAULT_TCS
    truth: str | None = None


class WayLike(Protocol):
    """What :meth:`RerunSink.log_map` reads of a ``geo.osm_map.Way`` (read-only)."""

    @property
    def id(self) -> Any: ...

    @property
    def highway(self) -> str: ...

    @property
    def lat(self) -> Any: ...

    @property
    def lon(self) -> Any: ...


class IntersectionLike(Protocol):
    """What :meth:`RerunSink.log_map` reads of a ``geo.osm_map.Intersection``."""

    @property
    def id(self) -> Any: ...

    @property
    def lat(self) -> float: ...

    @property
    def lon(self) -> float: ...

    @property
    def kind(self) -> str: ...


class DssEventLike(Protocol):
    """What :meth:`RerunSink.log_dss_event` reads of an ``estimator.dss.DssEvent``."""

    @property
    def t_ns(self) -> int: ...

    @property
    def frame(self) -> int: ...

    @property
    def kind(self) -> str: ...

    @property
    def maneuver(self) -> str | None: ...

    @property
    def external_before(self) -> Mapping[str, str]: ...

    @property
    def external_after(self) -> Mapping[str, str]: ...

    @property
    def size_before(self) -> int: ...

    @property
    def size_after(self) -> int: ...

    @property
    def detail(self) -> str: ...


class MismatchLike(Protocol):
    """What :meth:`RerunSink.log_mismatch_segments` reads of a ``replay.evaluation.MismatchSegment``."""

    @property
    def start_ns(self) -> int: ...

    @property
    def end_ns(self) -> int: ...

    @property
    def start_frame(self) -> int: ...

    @property
    def end_frame(self) -> int: ...

    @property
    def truth(self) -> str: ...

    @property
    def estimate(self) -> str: ...

    @property
    def truth_in_dss(self) -> bool: ...

    def describe(self) -> str: ...


def describe_dss_event(event: DssEventLike) -> str:
    """The event-log line of a graft, prune or reset: metastate, RC before/after, DSS size before/after."""
    before = "/".join(str(v) for v in event.external_before.values()) or "-"
    after = "/".join(str(v) for v in event.external_after.values()) or "-"
    what = f"{event.kind} {event.maneuver}" if event.maneuver else event.kind
    text = f"{what}: {before} → {after}, DSS {event.size_before} → {event.size_after}"
    return f"{text} ({event.detail})" if event.detail else text


class _Columns:
    """Rows of one entity buffered until the next flush: frame index, time, and a payload per row."""

    __slots__ = ("frames", "payloads", "times")

    def __init__(self) -> None:
        self.frames: list[int] = []
        self.times: list[int] = []
        self.payloads: list[Any] = []

    def add(self, frame: int, t_ns: int, payload: Any) -> None:
        self.frames.append(frame)
        self.times.append(t_ns)
        self.payloads.append(payload)

    def indexes(self) -> list[rr.TimeColumn]:
        # Timestamps go in as datetime64[ns]: plain numbers would be read as seconds.
        return [
            rr.TimeColumn(ep.TIMELINE_FRAME, sequence=np.asarray(self.frames, dtype=np.int64)),
            rr.TimeColumn(
                ep.TIMELINE_TIME, timestamp=np.asarray(self.times, dtype=np.int64).astype("datetime64[ns]")
            ),
        ]

    def clear(self) -> None:
        self.frames.clear()
        self.times.clear()
        self.payloads.clear()


def _time_columns(frames: np.ndarray, times: np.ndarray) -> list[rr.TimeColumn]:
    """The index columns of one block, copied: Arrow keeps numpy's memory (zero-copy) until the
    stream has written the chunk, and the sink's buffers are reused for the next block."""
    # Timestamps go in as datetime64[ns]: plain numbers would be read as seconds.
    return [
        rr.TimeColumn(ep.TIMELINE_FRAME, sequence=frames.copy()),
        rr.TimeColumn(ep.TIMELINE_TIME, timestamp=times.astype("datetime64[ns]")),
    ]


@dataclass(frozen=True, slots=True, eq=False)  # eq=False: compares as a Mapping (equal to a dict)
class NamedValues(Mapping[str, float]):
    """A read-only ``{name: value}`` view of one vector and its names (names shared by every frame).

    Lets the pipeline hand the sink a frame's CSS signals or features without building a dict per
    frame; :class:`RerunSink` copies ``vector`` into its column buffer in one numpy assignment.
    """

    names: tuple[str, ...]
    vector: Sequence[float] | np.ndarray

    def __getitem__(self, name: str) -> float:
        try:
            return float(self.vector[self.names.index(name)])
        except ValueError:
            raise KeyError(name) from None

    def __iter__(self) -> Iterator[str]:
        return iter(self.names)

    def __len__(self) -> int:
        return len(self.names)


class _ScalarBlock:
    """One row per frame of a fixed group of scalar series (one entity each), in preallocated arrays.

    A non-finite value is no row on its entity (as if never logged); :meth:`send` sends each
    entity's finite values as one ``send_columns`` block.
    """

    __slots__ = ("count", "frames", "paths", "times", "values")

    def __init__(self, paths: tuple[str, ...], capacity: int) -> None:
        self.paths = paths
        self.frames = np.empty(capacity, np.int64)
        self.times = np.empty(capacity, np.int64)
        self.values = np.empty((capacity, len(paths)), np.float64)
        self.count = 0

    @property
    def full(self) -> bool:
        return self.count == len(self.frames)

    def add(self, frame: int, t_ns: int, values: Sequence[float] | np.ndarray) -> None:
        i = self.count
        self.frames[i] = frame
        self.times[i] = t_ns
        self.values[i] = values
        self.count = i + 1

    def buffered_rows(self) -> int:
        return int(np.count_nonzero(np.isfinite(self.values[: self.count])))

    def send(self, stream: rr.RecordingStream) -> None:
        n = self.count
        frames, times = self.frames[:n], self.times[:n]
        for column, path in enumerate(self.paths):
            values = self.values[:n, column]
            finite = np.isfinite(values)
            if finite.all():
                indexes = _time_columns(frames, times)
            elif finite.any():
                indexes, values = _time_columns(frames[finite], times[finite]), values[finite]
            else:
                continue
            # copied, as the indexes are: the buffer is reused for the next block
            columns = rr.Scalars.columns(scalars=values.copy())
            stream.send_columns(path, indexes=indexes, columns=columns)
        self.count = 0


#: Cells of :class:`_LoglikBlock`: no row, a row with a value, an empty row (a gap in the plot).
_NO_ROW, _VALUE, _GAP = 0, 1, 2


class _LoglikBlock:
    """The log-likelihood series of every metastate, one row slot per frame and metastate."""

    __slots__ = ("count", "frames", "kinds", "paths", "times", "values")

    def __init__(self, paths: tuple[str, ...], capacity: int) -> None:
        self.paths = paths
        self.frames = np.empty(capacity, np.int64)
        self.times = np.empty(capacity, np.int64)
        self.values = np.zeros((capacity, len(paths)), np.float64)
        self.kinds = np.zeros((capacity, len(paths)), np.int8)
        self.count = 0

    @property
    def full(self) -> bool:
        return self.count == len(self.frames)

    def start_row(self, frame: int, t_ns: int) -> int:
        i = self.count
        self.frames[i] = frame
        self.times[i] = t_ns
        self.kinds[i] = _NO_ROW
        self.count = i + 1
        return i

    def buffered_rows(self) -> int:
        return int(np.count_nonzero(self.kinds[: self.count]))

    def send(self, stream: rr.RecordingStream) -> None:
        n = self.count
        for column, path in enumerate(self.paths):
            kinds = self.kinds[:n, column]
            rows = kinds != _NO_ROW
            if not rows.any():
                continue
            has_value = kinds[rows] == _VALUE
            columns = rr.Scalars.columns(scalars=self.values[:n, column][kinds == _VALUE])
            if not has_value.all():
                columns = columns.partition(has_value.astype(np.int64))
            stream.send_columns(
                path, indexes=_time_columns(self.frames[:n][rows], self.times[:n][rows]), columns=columns
            )
        self.count = 0


class _ImageBlock:
    """Encoded images of one camera, sent as one ``EncodedImage`` column block."""

    __slots__ = ("blobs", "frames", "media_types", "nbytes", "times")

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
            indexes=_time_columns(np.asarray(self.frames, np.int64), np.asarray(self.times, np.int64)),
            columns=rr.EncodedImage.columns(blob=blob, media_type=self.media_types),
        )
        self.frames.clear()
        self.times.clear()
        self.blobs.clear()
        self.media_types.clear()
        self.nbytes = 0


def _rgb_array(colors: Sequence[Rgb]) -> np.ndarray:
    return np.asarray(colors, dtype=np.uint8).reshape(-1, 3)


class RerunSink:
    """Log a replayed drive into an explicit :class:`rerun.RecordingStream`.

    Parameters
    ----------
    stream : rr.RecordingStream
        Already connected to its sink (``stream.save(tmp_path)``, a viewer, ...). The sink owns the
        stream's time state while it runs and switches its ``log_time``/``log_tick`` timelines off.
    maneuvers : tuple of str
        The metastates of the models, in the order of their lanes in ``/dss/members``.
    flush_every_frames : int
        Frames buffered per ``send_columns`` block (600 = one minute at 10 Hz).
    """

    def __init__(
        self,
        stream: rr.RecordingStream,
        *,
        maneuvers: Sequence[str] = MANEUVERS,
        flush_every_frames: int = 600,
    ) -> None:
        if flush_every_frames < 1:
            raise ValueError(f"flush_every_frames must be >= 1, got {flush_every_frames}")
        self._stream = stream
        self._maneuvers = tuple(maneuvers)
        self._flush_every = flush_every_frames
        self._columns: dict[str, _Columns] = {}
        # Per-frame scalars in preallocated blocks: CSS signals and features, keyed by their names.
        self._scalar_blocks: dict[tuple[str, tuple[str, ...]], _ScalarBlock] = {}
        self._loglik = _LoglikBlock(tuple(ep.loglik_path(m) for m in self._maneuvers), flush_every_frames)
        self._images: dict[str, _ImageBlock] = {}
        self._last_members: tuple[str, ...] | None = None
        self._last_state: dict[str, Any] = {}  # state lanes are logged only when they change
        self._was_member: dict[str, bool] = dict.fromkeys(self._maneuvers, False)
        self._last_rc: str | None = None
        self._trail_tail: tuple[float, float, str] | None = None  # joins one block's trail to the next
        self._trail_blocks = 0
        self._frames_logged = 0
        self._frames_since_flush = 0
        self._warned_encodings: set[str] = set()
        #: Set by :meth:`log_map`, so a caller that learns the map late logs it once.
        self.map_logged = False
        stream.set_log_time_enabled(False)
        stream.set_log_tick_enabled(False)
        self._log_styles()

    @property
    def frames_logged(self) -> int:
        """How many frames :meth:`log_frame` has received."""
        return self._frames_logged

    @property
    def buffered_rows(self) -> int:
        """Rows waiting for the next flush (bounded by ``flush_every_frames`` per entity)."""
        return (
            sum(len(rows.frames) for rows in self._columns.values())
            + sum(block.buffered_rows() for block in self._scalar_blocks.values())
            + self._loglik.buffered_rows()
            + sum(len(images.frames) for images in self._images.values())
        )

    # ---- static content -------------------------------------------------------------------------

    def _log_styles(self) -> None:
        """Static colours and names: state lanes, likelihood series (the same colour everywhere)."""
        maneuver_style = rr.StateConfiguration(
            values=list(self._maneuvers),
            colors=_rgb_array([MANEUVER_COLORS.get(m, UNKNOWN_COLOR) for m in self._maneuvers]),
        )
        for path in (ep.DSS_ESTIMATE, ep.DSS_PREDICTED, ep.DSS_MEMBERS, ep.TRUTH_MANEUVER):
            self._stream.log(path, maneuver_style, static=True)
        self._stream.log(
            ep.RCS_STATE,
            rr.StateConfiguration(values=list(RC_COLORS), colors=_rgb_array(list(RC_COLORS.values()))),
            static=True,
        )
        for maneuver in self._maneuvers:
            self._stream.log(
                ep.loglik_path(maneuver),
                rr.SeriesLines(colors=[MANEUVER_COLORS.get(maneuver, UNKNOWN_COLOR)], names=[maneuver]),
                static=True,
            )

    def log_map(self, ways: Iterable[WayLike], intersections: Iterable[IntersectionLike]) -> None:
        """Log the mapped area as static GeoLineStrings (coloured by road type) and GeoPoints."""
        strips, colors, radii = [], [], []
        for way in ways:
            lat_lon = np.column_stack([np.asarray(way.lat, float), np.asarray(way.lon, float)])
            if len(lat_lon) < 2:
                continue
            strips.append(lat_lon)
            colors.append(ROAD_COLORS.get(way.highway, OTHER_ROAD_COLOR))
            radii.append(-2.5 if way.highway.startswith("motorway") else -1.5)  # negative: UI points
        if strips:
            self._stream.log(
                ep.MAP_ROADS,
                rr.GeoLineStrings(
                    lat_lon=strips, colors=_rgb_array(colors), radii=np.asarray(radii, dtype=np.float32)
                ),
                static=True,
            )
        points = list(intersections)
        if points:
            self._stream.log(
                ep.MAP_INTERSECTIONS,
                rr.GeoPoints(
                    lat_lon=[(p.lat, p.lon) for p in points],
                    colors=_rgb_array([INTERSECTION_COLORS.get(p.kind, UNKNOWN_COLOR) for p in points]),
                    radii=rr.Radius.ui_points(2.5),
                ),
                static=True,
            )
        self.map_logged = True
        logger.debug("map logged: %d roads, %d intersections", len(strips), len(points))

    # ---- per-frame content ----------------------------------------------------------------------

    def _rows(self, path: str) -> _Columns:
        rows = self._columns.get(path)
        if rows is None:
            rows = self._columns[path] = _Columns()
        return rows

    def _state(self, path: str, frame: FrameLog, state: Any) -> None:
        """Buffer a state-lane row when the state differs from the last one logged on *path*."""
        if self._last_state.get(path) != state:
            self._last_state[path] = state
            self._rows(path).add(frame.frame, frame.t_ns, state)

    def log_frame(self, frame: FrameLog) -> None:
        """Buffer one frame's values; every ``flush_every_frames`` frames the block is sent."""
        f, t = frame.frame, frame.t_ns
        self._log_scalars("css", frame.css, f, t)
        self._log_scalars("features", frame.features, f, t)
        self._log_loglik(frame)
        self._state(ep.DSS_ESTIMATE, frame, frame.estimate)
        if frame.predicted_next is not None:
            self._state(ep.DSS_PREDICTED, frame, frame.predicted_next)
        if frame.members != self._last_members:  # the same members give the same lanes
            self._last_members = frame.members
            member_set = set(frame.members)
            # One lane per maneuver: its name while it is a member, "" (a gap) while it is not.
            self._state(ep.DSS_MEMBERS, frame, tuple(m if m in member_set else "" for m in self._maneuvers))
        self._state(ep.RCS_STATE, frame, frame.rc)
        self._state(ep.ECS_STATE, frame, frame.ecs)
        self._state(ep.TCS_STATE, frame, frame.tcs)
        if frame.truth is not None:
            self._state(ep.TRUTH_MANEUVER, frame, frame.truth)
        self._log_rc_basis(frame)
        for lat, lon in frame.gps_fixes:
            self._rows(ep.VEHICLE_GPS).add(f, t, (lat, lon))
        if frame.track_lat is not None and frame.track_lon is not None:
            self._rows(ep.VEHICLE_TRACK).add(f, t, (frame.track_lat, frame.track_lon, frame.estimate))
        self._frames_logged += 1
        self._frames_since_flush += 1
        if self._frames_since_flush >= self._flush_every:
            self.flush()

    def _log_scalars(self, group: str, values: Mapping[str, float], f: int, t: int) -> None:
        """Buffer one frame of a group of scalar series (``css`` or ``features``), one entity each."""
        if isinstance(values, NamedValues):
            names, vector = values.names, values.vector
        else:
            names, vector = tuple(values), list(values.values())
        block = self._scalar_blocks.get((group, names))
        if block is None:
            path = ep.css_path if group == "css" else ep.feature_path
            block = _ScalarBlock(tuple(path(name) for name in names), self._flush_every)
            self._scalar_blocks[(group, names)] = block
        elif block.full:
            block.send(self._stream)
        block.add(f, t, vector)

    def _log_loglik(self, frame: FrameLog) -> None:
        block = self._loglik
        if block.full:
            block.send(self._stream)
        row = block.start_row(frame.frame, frame.t_ns)
        members, loglik, was_member = frame.members, frame.loglik, self._was_member
        for column, maneuver in enumerate(self._maneuvers):
            value = loglik.get(maneuver) if maneuver in members else None
            if value is not None:
                # -inf (an impossible sequence) cannot be drawn: an empty row leaves a gap instead.
                if math.isfinite(value):
                    block.values[row, column] = value
                    block.kinds[row, column] = _VALUE
                else:
                    block.kinds[row, column] = _GAP
            elif was_member[maneuver]:
                # One empty row at the prune frame: the viewer's time series treats an empty scalar
                # batch as a clear and splits the line there, instead of joining it across the gap.
                block.kinds[row, column] = _GAP
            was_member[maneuver] = value is not None

    def _log_rc_basis(self, frame: FrameLog) -> None:
        basis = frame.rc_basis
        if basis is None:
            return
        distance = basis.intersection_distance_m
        if distance is not None and math.isfinite(distance):
            self._rows(ep.RCS_INTERSECTION_DISTANCE).add(frame.frame, frame.t_ns, distance)
        if frame.rc != self._last_rc:
            before = self._last_rc or "start"
            self._rows(ep.RCS_BASIS).add(
                frame.frame, frame.t_ns, (f"RC {before} → {frame.rc}: {basis.describe()}", "INFO")
            )
        self._last_rc = frame.rc

    # ---- images, events, evaluation -------------------------------------------------------------

    def _at(self, t_ns: int, frame: int) -> None:
        self._stream.set_time(ep.TIMELINE_FRAME, sequence=frame)
        self._stream.set_time(ep.TIMELINE_TIME, timestamp=np.datetime64(t_ns, "ns"))

    def log_image(
        self,
        t_ns: int,
        frame: int,
        camera: str,
        data: bytes,
        format: str,
        width: int = 0,
        height: int = 0,
        step: int = 0,
    ) -> None:
        """Log one camera image: JPEG/PNG bytes pass through untouched, raw images by encoding."""
        path = ep.camera_path(camera)
        encoding = format.strip().lower()
        compressed = _compressed_media_type(encoding)
        if compressed is not None:
            # Buffered and sent with the frame block (or when IMAGE_BLOCK_BYTES are waiting).
            images = self._images.get(path)
            if images is None:
                images = self._images[path] = _ImageBlock()
            images.add(frame, t_ns, data, compressed)
            if images.nbytes >= IMAGE_BLOCK_BYTES:
                images.send(self._stream, path)
            return
        if encoding in RAW_ENCODINGS and width > 0 and height > 0:
            archetype = _raw_image(data, encoding, width, height, step)
        else:
            if encoding not in self._warned_encodings:
                self._warned_encodings.add(encoding)
                self.log_event(t_ns, frame, "WARN", f"camera {camera}: image encoding {format!r} not shown")
            return
        self._at(t_ns, frame)
        self._stream.log(path, archetype)

    def log_camera_image(self, image: CameraImage, frame: int) -> None:
        """Log a :class:`replay.records.CameraImage` from the drive reader at estimator frame *frame*."""
        self.log_image(
            image.t_ns, frame, image.camera, image.data, image.format, image.width, image.height, image.step
        )

    def log_event(self, t_ns: int, frame: int, level: str, text: str) -> None:
        """Log one line on ``/dss/events`` (level ``INFO``, ``WARN``, ``ERROR``, ...)."""
        self._at(t_ns, frame)
        self._stream.log(ep.DSS_EVENTS, rr.TextLog(text, level=level))

    def log_dss_event(self, event: DssEventLike) -> None:
        """Log a graft, prune or reset (an ``estimator.dss.DssEvent``) with its details."""
        self.log_event(event.t_ns, event.frame, "INFO", describe_dss_event(event))

    def log_warning(self, t_ns: int, frame: int, text: str) -> None:
        """Log a warning (missing stream, dropped data, ...) into the event log."""
        self.log_event(t_ns, frame, "WARN", text)

    def log_mismatch_segments(self, segments: Sequence[MismatchLike]) -> None:
        """Log each mismatch stretch as a TextLog entry at its start (click it to jump there) and as
        a ``truth→estimate`` lane on ``/eval/mismatch`` that ends where the stretch ends."""
        if not segments:
            return
        text = _Columns()
        lane = _Columns()
        for seg in segments:
            level = "WARN" if seg.truth_in_dss else "ERROR"
            text.add(seg.start_frame, seg.start_ns, (seg.describe(), level))
            lane.add(seg.start_frame, seg.start_ns, f"{seg.truth}→{seg.estimate}")
            lane.add(seg.end_frame, seg.end_ns, "")
        self._stream.send_columns(
            ep.EVAL_MISMATCH,
            indexes=text.indexes(),
            columns=rr.TextLog.columns(
                text=[p[0] for p in text.payloads], level=[p[1] for p in text.payloads]
            ),
        )
        self._stream.send_columns(
            ep.EVAL_MISMATCH, indexes=lane.indexes(), columns=rr.StateChange.columns(state=lane.payloads)
        )

    def log_summary(self, markdown: str) -> None:
        """Log the per-drive evaluation summary as a static Markdown document on ``/eval/summary``."""
        self._stream.log(ep.EVAL_SUMMARY, rr.TextDocument(markdown, media_type="text/markdown"), static=True)

    # ---- flushing -------------------------------------------------------------------------------

    def flush(self) -> None:
        """Send every buffered column block (called automatically every ``flush_every_frames``)."""
        for path, rows in self._columns.items():
            if rows.frames:
                self._send(path, rows)
                if path == ep.VEHICLE_TRACK:
                    self._log_trail(rows)
                rows.clear()
        for block in self._scalar_blocks.values():
            block.send(self._stream)
        self._loglik.send(self._stream)
        for path, images in self._images.items():
            images.send(self._stream, path)
        self._frames_since_flush = 0

    def close(self) -> None:
        """Flush what is buffered and wait until the stream has written it."""
        self.flush()
        self._stream.flush()

    def _send(self, path: str, rows: _Columns) -> None:
        payloads = rows.payloads
        if path in (ep.VEHICLE_GPS, ep.VEHICLE_TRACK):
            positions = np.array([p[:2] for p in payloads], dtype=np.float64)
            if path == ep.VEHICLE_GPS:
                columns = rr.GeoPoints.columns(positions=positions)
            else:
                colors = _rgb_array([MANEUVER_COLORS.get(p[2], UNKNOWN_COLOR) for p in payloads])
                columns = rr.GeoPoints.columns(positions=positions, colors=colors)
        elif path == ep.RCS_BASIS:
            columns = rr.TextLog.columns(text=[p[0] for p in payloads], level=[p[1] for p in payloads])
        elif path == ep.DSS_MEMBERS:
            flat = [lane for row in payloads for lane in row]
            columns = rr.StateChange.columns(state=flat).partition([len(self._maneuvers)] * len(payloads))
        elif payloads and isinstance(payloads[0], str):
            columns = rr.StateChange.columns(state=payloads)
        else:
            # Scalar series; a None payload is an empty row (a gap in the plot).
            values = np.asarray([v for v in payloads if v is not None], dtype=np.float64)
            columns = rr.Scalars.columns(scalars=values)
            if len(values) != len(payloads):
                columns = columns.partition([0 if v is None else 1 for v in payloads])
        self._stream.send_columns(path, indexes=rows.indexes(), columns=columns)

    def _log_trail(self, rows: _Columns) -> None:
        """Log this block's track as static polylines, one per run of one estimate, in its colour."""
        points = list(rows.payloads)
        if self._trail_tail is not None:
            points.insert(0, self._trail_tail)
        strips: list[np.ndarray] = []
        colors: list[Rgb] = []
        start = 0
        for i in range(1, len(points) + 1):
            if i == len(points) or points[i][2] != points[start][2]:
                # Each strip runs into the next run's first point so the trail has no holes.
                end = min(i + 1, len(points))
                if end - start >= 2:
                    strips.append(np.array([p[:2] for p in points[start:end]], dtype=np.float64))
                    colors.append(MANEUVER_COLORS.get(points[start][2], UNKNOWN_COLOR))
                start = i
        self._trail_tail = points[-1]
        if strips:
            self._stream.log(
                f"{ep.VEHICLE_TRAIL}/{self._trail_blocks:05d}",
                rr.GeoLineStrings(lat_lon=strips, colors=_rgb_array(colors), radii=rr.Radius.ui_points(4.0)),
                static=True,
            )
            self._trail_blocks += 1


@functools.lru_cache(maxsize=64)
def _compressed_media_type(encoding: str) -> str | None:
    """The media type of a ``CompressedImage.format`` such as ``jpeg`` or ``rgb8; jpeg compressed``."""
    return next((mt for key, mt in COMPRESSED_MEDIA_TYPES.items() if key in encoding), None)


def _raw_image(data: bytes, encoding: str, width: int, height: int, step: int) -> rr.Image:
    """A raw ``sensor_msgs/Image`` as :class:`rr.Image`, dropping any row padding (``step``)."""
    color_model, datatype, channels = RAW_ENCODINGS[encoding]
    dtype = np.uint16 if datatype == "u16" else np.uint8
    row_bytes = width * channels * np.dtype(dtype).itemsize
    step = step or row_bytes
    rows = np.frombuffer(data, dtype=np.uint8)[: step * height].reshape(height, step)[:, :row_bytes]
    pixels = np.ascontiguousarray(rows).view(dtype).reshape(height, width, channels)
    return rr.Image(pixels, color_model=color_model)


class NullSink:
    """The sink that logs nothing, with :class:`RerunSink`'s methods (headless runs and tests)."""

    def __init__(self, *, maneuvers: Sequence[str] = MANEUVERS, flush_every_frames: int = 600) -> None:
        self._frames_logged = 0
        self.map_logged = False

    @property
    def frames_logged(self) -> int:
        return self._frames_logged

    @property
    def buffered_rows(self) -> int:
        return 0

    def log_map(self, ways: Iterable[WayLike], intersections: Iterable[IntersectionLike]) -> None:
        self.map_logged = True

    def log_frame(self, frame: FrameLog) -> None:
        self._frames_logged += 1

    def log_image(
        self,
        t_ns: int,
        frame: int,
        camera: str,
        data: bytes,
        format: str,
        width: int = 0,
        height: int = 0,
        step: int = 0,
    ) -> None:
        pass

    def log_camera_image(self, image: CameraImage, frame: int) -> None:
        pass

    def log_event(self, t_ns: int, frame: int, level: str, text: str) -> None:
        pass

    def log_dss_event(self, event: DssEventLike) -> None:
        pass

    def log_warning(self, t_ns: int, frame: int, text: str) -> None:
        pass

    def log_mismatch_segments(self, segments: Sequence[MismatchLike]) -> None:
        pass

    def log_summary(self, markdown: str) -> None:
        pass

    def flush(self) -> None:
        pass

    def close(self) -> None:
        pass


Sink = RerunSink | NullSink
