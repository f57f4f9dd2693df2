"""The estimator's input and the continuous-state (CSS) output, as plain value types.

``replay.align`` produces one :class:`Observation` per frame (fixed rate, default 10 Hz) from the
drive's messages; the Kalman filter (:mod:`estimator.css`) turns it into a :class:`CssState`; the
feature extractor (:mod:`estimator.features`) turns both into the HMM observation vector.
Timestamps are ``int`` nanoseconds on the drive's clock until they are logged.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

#: Canonical CAN signals of the contract, with their units.
CANONICAL_SIGNALS: dict[str, str] = {
    "speed": "m/s",
    "yaw_rate": "deg/s",
    "steering_wheel_angle": "deg",
    "lat_accel": "m/s^2",
    "long_accel": "m/s^2",
    "brake": "1",
    "throttle": "1",
    "turn_left": "1",
    "turn_right": "1",
}


@dataclass(frozen=True, slots=True)
class GpsMeasurement:
    """One GPS fix, already projected to the drive's local metric frame (x east, y north)."""

    t_ns: int
    lat: float
    lon: float
    alt: float
    x: float
    y: float
    #: 2x2 horizontal covariance in m^2 as ((xx, xy), (xy, yy)); None when the fix gave none.
    covariance: tuple[tuple[float, float], tuple[float, float]] | None = None


@dataclass(frozen=True, slots=True)
class Observation:
    """Everything known at one frame tick.

    ``signals`` holds the latest value of each canonical CAN signal received at or before
    ``t_ns`` (NaN if never received), ``ages_s`` how old that value is in seconds (inf if never).
    ``gps`` is the newest valid fix received since the previous tick, or None.
    ``external`` holds ECS/TCS values set from a topic at this time (e.g. {"ecs": "Wet"}).
    """

    index: int
    t_ns: int
    signals: Mapping[str, float]
    ages_s: Mapping[str, float]
    gps: GpsMeasurement | None = None
    external: Mapping[str, str] = field(default_factory=dict)


@dataclass(frozen=True, slots=True)
class CssState:
    """The Kalman-filtered continuous state at one frame.

    Heading is in radians, counter-clockwise from east (ENU), wrapped to (-pi, pi].
    Yaw rate is in rad/s, positive to the left. ``variances`` holds the filter's marginal
    variance for each of x, y, heading, speed, accel, yaw_rate (SI units squared).
    """

    t_ns: int
    x: float
    y: float
    lat: float
    lon: float
    heading: float
    speed: float
    accel: float
    yaw_rate: float
    variances: Mapping[str, float]
    gps_used: bool = False
    gps_rejected: bool = False
    initialised: bool = True


# ---- blocks: many consecutive frames as arrays ----------------------------------------------------
# The pipeline runs in blocks of frames (1-10 s): each stage takes the previous stage's block and
# returns its own. The per-frame types above stay the reference (and the oracle in the tests);
# ``ObservationBlock.frame(i)`` / ``CssBlock.frame(i)`` give frame i in that form.

#: Column order of ``ObservationBlock.signals`` / ``ages_s``.
SIGNAL_NAMES: tuple[str, ...] = tuple(CANONICAL_SIGNALS)
#: Column order of ``CssBlock.variances`` (the CSS state vector's order).
CSS_STATE_NAMES: tuple[str, ...] = ("x", "y", "heading", "speed", "accel", "yaw_rate")


@dataclass(frozen=True, slots=True, eq=False)
class GpsBlock:
    """The newest valid fix of each frame's interval, as arrays; rows without one hold NaN / 0.

    ``covariance`` is (B, 2, 2) m^2 (east/north), NaN where the fix gave none.
    """

    has_fix: np.ndarray  # (B,) bool
    t_ns: np.ndarray  # (B,) int64, 0 where no fix
    lat: np.ndarray  # (B,) float64 degrees
    lon: np.ndarray
    alt: np.ndarray
    x: np.ndarray  # (B,) local metres east (geo.projection), NaN where no fix
    y: np.ndarray
    covariance: np.ndarray  # (B, 2, 2)

    @classmethod
    def empty(cls, n: int) -> GpsBlock:
        nan = np.full(n, np.nan)
        return cls(np.zeros(n, bool), np.zeros(n, np.int64), nan, nan.copy(), nan.copy(), nan.copy(),
                   nan.copy(), np.full((n, 2, 2), np.nan))

    def measurement(self, i: int) -> GpsMeasurement | None:
        if not self.has_fix[i]:
            return None
        c = self.covariance[i]
        cov = None
        if not np.isnan(c).any():
            cov = ((float(c[0, 0]), float(c[0, 1])), (float(c[1, 0]), float(c[1, 1])))
        return GpsMeasurement(int(self.t_ns[i]), float(self.lat[i]), float(self.lon[i]), float(self.alt[i]),
                              float(self.x[i]), float(self.y[i]), cov)


@dataclass(frozen=True, slots=True, eq=False)
class ObservationBlock:
    """B consecutive observation frames of one segment of a drive (see :class:`Observation`).

    ``signals[:, j]`` is signal ``SIGNAL_NAMES[j]`` (NaN never seen), ``ages_s`` its age (inf never).
    ``segment`` counts the drive's segments (a gap in every stream starts a new one, and the
    estimator restarts there); ``segment_start`` is True for the block that opens a segment.
    """

    index: np.ndarray  # (B,) int64 frame index (continues across segments)
    t_ns: np.ndarray  # (B,) int64
    signals: np.ndarray  # (B, S) float64
    ages_s: np.ndarray  # (B, S) float64
    gps: GpsBlock
    segment: int = 0
    segment_start: bool = False

    def __len__(self) -> int:
        return len(self.t_ns)

    def signal(self, name: str) -> np.ndarray:
        return self.signals[:, SIGNAL_NAMES.index(name)]

    def frame(self, i: int) -> Observation:
        """Frame *i* as the per-frame :class:`Observation` (for the per-frame reference path)."""
        return Observation(
            index=int(self.index[i]),
            t_ns=int(self.t_ns[i]),
            signals=dict(zip(SIGNAL_NAMES, self.signals[i].tolist(), strict=True)),
            ages_s=dict(zip(SIGNAL_NAMES, self.ages_s[i].tolist(), strict=True)),
            gps=self.gps.measurement(i),
        )


@dataclass(frozen=True, slots=True, eq=False)
class CssBlock:
    """The Kalman-filtered continuous state of B frames (see :class:`CssState`), as arrays."""

    t_ns: np.ndarray  # (B,) int64
    x: np.ndarray  # (B,) float64 m
    y: np.ndarray
    lat: np.ndarray  # degrees, NaN without a projection or in a relative frame
    lon: np.ndarray
    heading: np.ndarray  # rad CCW from east, (-pi, pi]
    speed: np.ndarray  # m/s
    accel: np.ndarray  # m/s^2
    yaw_rate: np.ndarray  # rad/s
    variances: np.ndarray  # (B, 6) in CSS_STATE_NAMES order
    gps_used: np.ndarray  # (B,) bool
    gps_rejected: np.ndarray  # (B,) bool
    initialised: np.ndarray  # (B,) bool

    def __len__(self) -> int:
        return len(self.t_ns)

    def frame(self, i: int) -> CssState:
        return CssState(
            t_ns=int(self.t_ns[i]), x=float(self.x[i]), y=float(self.y[i]), lat=float(self.lat[i]),
            lon=float(self.lon[i]), heading=float(self.heading[i]), speed=float(self.speed[i]),
            accel=float(self.accel[i]), yaw_rate=float(self.yaw_rate[i]),
            variances=dict(zip(CSS_STATE_NAMES, self.variances[i].tolist(), strict=True)),
            gps_used=bool(self.gps_used[i]), gps_rejected=bool(self.gps_rejected[i]),
            initialised=bool(self.initialised[i]),
        )

    @classmethod
    def from_states(cls, states: list[CssState]) -> CssBlock:
        """A block of per-frame states (the reference path's output)."""
        def col(name: str) -> np.ndarray:
            return np.array([getattr(s, name) for s in states], dtype=np.float64)

        return cls(
            t_ns=np.array([s.t_ns for s in states], dtype=np.int64),
            x=col("x"), y=col("y"), lat=col("lat"), lon=col("lon"), heading=col("heading"),
            speed=col("speed"), accel=col("accel"), yaw_rate=col("yaw_rate"),
            variances=np.array([[s.variances[n] for n in CSS_STATE_NAMES] for s in states],
                               dtype=np.float64).reshape(len(states), len(CSS_STATE_NAMES)),
            gps_used=np.array([s.gps_used for s in states], dtype=bool),
            gps_rejected=np.array([s.gps_rejected for s in states], dtype=bool),
            initialised=np.array([s.initialised for s in states], dtype=bool),
        )
