"""The estimator's input and the continuous-state (CSS) output, as plain value types.

``replay.align`` produces one :class:`Observation` per frame (fixed rate, default 10 Hz) from the
drive's messages; the Kalman filter (:mod:`estimator.css`) turns it into a :class:`CssState`; the
feature extractor (:mod:`estimator.features`) turns both into the HMM observation vector.
Timestamps are ``int`` nanoseconds on the drive's clock until they are logged.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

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
