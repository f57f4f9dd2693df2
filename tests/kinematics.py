"""A small kinematic drive generator for tests: ground truth plus noisy GPS / CAN observations.

The vehicle follows a CTRV-style point model (speed along the heading, yaw rate = heading change)
integrated at 100 Hz from a list of segments (turns with 1 s yaw-rate ramps in and out); it is
sampled at ``rate_hz`` (default 10 Hz) into :class:`estimator.observation.Observation` s, as
``replay.align`` would produce them::

    drive = simulate_drive([straight(5), left_turn(), stop(2), lane_change(+1)], seed=7)
    drive.observations  # list[Observation]; drive.truth.x / .y / .heading ... (arrays per frame)

Signals (contract units): ``speed`` m/s, ``yaw_rate`` deg/s (positive left), ``steering_wheel_angle``
deg (bicycle model: wheel angle = atan(L w / v), times the steering ratio), ``lat_accel`` = v w,
``long_accel``, ``brake`` (decel / 8 m/s^2, 0..1), ``throttle``, ``turn_left`` / ``turn_right``
(the lamp, flashing at 1.5 Hz from ``blinker_lead_s`` before a turn or lane change to its end).
GPS: the truth plus white Gaussian noise (``gps_sigma_m`` per axis), projected with a
:class:`geo.projection.LocalProjection` around ``ORIGIN`` (the first fix's true position), with
optional dropouts (time intervals without fixes), outliers (frame index -> offset in metres) and
latency (``gps_lag_s``: each frame carries a fix taken, and stamped, that long before the frame).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from estimator.observation import GpsMeasurement, Observation
from geo.projection import LocalProjection

ORIGIN = (60.1699, 24.9384)  # Helsinki; the projection origin of every simulated drive
WHEELBASE_M = 2.7
STEERING_RATIO = 15.0
_SIM_DT = 0.01
_TURN_RAMP_S = 1.0


@dataclass(frozen=True)
class Segment:
    """One piece of a drive: ``duration_s`` of constant ``accel`` and a yaw-rate profile.

    ``turn_angle`` (rad, positive left) and ``radius_m`` make a turn (duration follows from the
    speed); ``lateral_m`` makes a lane-change-like S manoeuvre over ``duration_s``; ``blinker`` is
    +1 (left), -1 (right) or 0. ``stop_s`` > 0: brake at ``accel`` (< 0) to rest, then wait.
    """

    kind: str
    duration_s: float = 0.0
    accel: float = 0.0
    turn_angle: float = 0.0
    radius_m: float = 0.0
    lateral_m: float = 0.0
    stop_s: float = 0.0
    blinker: int = 0


def straight(duration_s: float, accel: float = 0.0) -> Segment:
    return Segment("straight", duration_s=duration_s, accel=accel)


def left_turn(angle_deg: float = 90.0, radius_m: float = 15.0) -> Segment:
    return Segment("turn", turn_angle=math.radians(angle_deg), radius_m=radius_m, blinker=1)


def right_turn(angle_deg: float = 90.0, radius_m: float = 15.0) -> Segment:
    return Segment("turn", turn_angle=-math.radians(angle_deg), radius_m=radius_m, blinker=-1)


def stop(wait_s: float, decel: float = 2.5) -> Segment:
    return Segment("stop", accel=-abs(decel), stop_s=wait_s)


def lane_change(direction: int, width_m: float = 3.5, duration_s: float = 3.5) -> Segment:
    """A lane change to the left (+1) or right (-1): heading (1 - cos) bump, net lateral ``width_m``."""
    return Segment("lane_change", duration_s=duration_s, lateral_m=direction * width_m, blinker=direction)


@dataclass(frozen=True)
class Truth:
    """Ground truth per frame (arrays of length T), SI units, heading wrapped to (-pi, pi]."""

    t_ns: np.ndarray
    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    speed: np.ndarray
    accel: np.ndarray
    yaw_rate: np.ndarray
    #: The segment kind each frame belongs to (e.g. "turn", "lane_change").
    kind: tuple[str, ...]


@dataclass(frozen=True)
class SimulatedDrive:
    truth: Truth
    observations: list[Observation]
    projection: LocalProjection
    #: Raw fix positions (x, y) per frame, NaN where no fix was delivered.
    gps_xy: np.ndarray = field(repr=False)


def _controls(segments: Sequence[Segment], v0: float) -> Iterable[tuple[float, float, str, int]]:
    """Yield (accel, yaw_rate, kind, blinker) per 10 ms sub-step; the speed is tracked here too."""
    v = v0
    for seg in segments:
        if seg.kind == "straight":
            for _ in range(round(seg.duration_s / _SIM_DT)):
                a = seg.accel if v + seg.accel * _SIM_DT >= 0.0 else -v / _SIM_DT
                v += a * _SIM_DT
                yield a, 0.0, seg.kind, 0
        elif seg.kind == "turn":
            # trapezoidal yaw rate: ramps of _TURN_RAMP_S in and out (a real driver winds the wheel)
            w_max = math.copysign(max(v, 1.0) / seg.radius_m, seg.turn_angle)
            total = abs(seg.turn_angle / w_max) + _TURN_RAMP_S
            n = round(total / _SIM_DT)
            for i in range(n):
                t = i * _SIM_DT
                ramp = min(1.0, t / _TURN_RAMP_S, (total - t) / _TURN_RAMP_S)
                yield 0.0, w_max * ramp, seg.kind, seg.blinker
        elif seg.kind == "lane_change":
            n = round(seg.duration_s / _SIM_DT)
            amp = 2.0 * seg.lateral_m / (max(v, 1.0) * seg.duration_s)  # heading bump A (1 - cos)/2
            for i in range(n):
                w = amp * math.pi / seg.duration_s * math.sin(2.0 * math.pi * i / n)
                yield 0.0, w, seg.kind, seg.blinker
        elif seg.kind == "stop":
            while v > 0.0:
                a = max(seg.accel, -v / _SIM_DT)
                v += a * _SIM_DT
                yield a, 0.0, seg.kind, 0
            for _ in range(round(seg.stop_s / _SIM_DT)):
                yield 0.0, 0.0, seg.kind, 0
        else:
            raise ValueError(f"unknown segment kind {seg.kind!r}")


def simulate_drive(
    segments: Sequence[Segment],
    *,
    seed: int,
    initial_speed: float = 10.0,
    initial_heading_deg: float = 0.0,
    rate_hz: float = 10.0,
    gps_sigma_m: float = 2.0,
    gps: bool = True,
    can: bool = True,
    gps_dropouts: Sequence[tuple[float, float]] = (),
    gps_outliers: Mapping[int, tuple[float, float]] | None = None,
    gps_covariance: bool = False,
    gps_lag_s: float = 0.0,
    blinker_lead_s: float = 2.0,
    t0_ns: int = 1_700_000_000_000_000_000,
) -> SimulatedDrive:
    """Integrate ``segments`` and sample them into observations; all noise from ``seed``."""
    rng = np.random.default_rng(seed)
    controls = list(_controls(segments, initial_speed))
    n = len(controls)
    a_arr = np.array([c[0] for c in controls])
    w_arr = np.array([c[1] for c in controls])
    v = initial_speed + np.concatenate(([0.0], np.cumsum(a_arr * _SIM_DT)[:-1]))
    h = math.radians(initial_heading_deg) + np.concatenate(([0.0], np.cumsum(w_arr * _SIM_DT)[:-1]))
    xs = np.concatenate(([0.0], np.cumsum(v * np.cos(h) * _SIM_DT)[:-1]))
    ys = np.concatenate(([0.0], np.cumsum(v * np.sin(h) * _SIM_DT)[:-1]))
    blink = np.array([c[3] for c in controls])
    # the lamp comes on blinker_lead_s before each signalled segment
    lead = round(blinker_lead_s / _SIM_DT)
    signalled = blink.copy()
    for i in np.flatnonzero((blink != 0) & (np.roll(blink, 1) != blink)):
        signalled[max(0, i - lead) : i] = blink[i]
    step = round(1.0 / (rate_hz * _SIM_DT))
    idx = np.arange(0, n, step)
    t_s = idx * _SIM_DT
    projection = LocalProjection(*ORIGIN)
    outliers = dict(gps_outliers or {})
    observations: list[Observation] = []
    gps_xy = np.full((len(idx), 2), np.nan)
    for k, i in enumerate(idx):
        t_ns = t0_ns + round(t_s[k] * 1e9)
        fix = None
        in_dropout = any(lo <= t_s[k] < hi for lo, hi in gps_dropouts)
        if gps and not in_dropout:
            j = max(0, int(i) - round(gps_lag_s / _SIM_DT))  # the fix describes where the car was then
            fx, fy = xs[j] + rng.normal(0.0, gps_sigma_m), ys[j] + rng.normal(0.0, gps_sigma_m)
            ox, oy = outliers.get(k, (0.0, 0.0))
            fx, fy = fx + ox, fy + oy
            lat, lon = projection.point_to_geodetic(fx, fy)
            cov = ((gps_sigma_m**2, 0.0), (0.0, gps_sigma_m**2)) if gps_covariance else None
            fix = GpsMeasurement(t_ns - round(gps_lag_s * 1e9), lat, lon, 10.0, fx, fy, cov)
            gps_xy[k] = fx, fy
        signals, ages = _can_signals(v[i], a_arr[i], w_arr[i], signalled[i], t_s[k], rng, can)
        observations.append(Observation(k, t_ns, signals, ages, fix))
    truth = Truth(
        t_ns=t0_ns + np.round(t_s * 1e9).astype(np.int64),
        x=xs[idx],
        y=ys[idx],
        heading=np.angle(np.exp(1j * h[idx])),
        speed=v[idx],
        accel=a_arr[idx],
        yaw_rate=w_arr[idx],
        kind=tuple(controls[i][2] for i in idx),
    )
    return SimulatedDrive(truth, observations, projection, gps_xy)


def _can_signals(
    v: float, a: float, w: float, blinker: int, t_s: float, rng: np.random.Generator, can: bool
) -> tuple[dict[str, float], dict[str, float]]:
    """CAN-like signals in contract units, noisy, fresh (age 5 ms, i.e. 100 Hz); NaN/inf without CAN."""
    names = ("speed", "yaw_rate", "steering_wheel_angle", "lat_accel", "long_accel", "brake",
             "throttle", "turn_left", "turn_right")  # fmt: skip
    if not can:
        return dict.fromkeys(names, math.nan), dict.fromkeys(names, math.inf)
    lamp = 1.0 if (t_s * 1.5) % 1.0 < 0.5 else 0.0  # 1.5 Hz flashing, 50 % duty
    wheel = math.degrees(math.atan2(WHEELBASE_M * w, max(v, 0.5))) * STEERING_RATIO
    signals = {
        "speed": max(0.0, v + rng.normal(0.0, 0.1)),
        "yaw_rate": math.degrees(w) + rng.normal(0.0, 0.3),
        "steering_wheel_angle": wheel + rng.normal(0.0, 1.0),
        "lat_accel": v * w + rng.normal(0.0, 0.1),
        "long_accel": a + rng.normal(0.0, 0.1),
        "brake": min(1.0, max(0.0, -a / 8.0)),
        "throttle": min(1.0, max(0.0, a / 3.0)) + 0.1 * (v > 0.1),
        "turn_left": lamp if blinker > 0 else 0.0,
        "turn_right": lamp if blinker < 0 else 0.0,
    }
    return signals, dict.fromkeys(names, 0.005)


def city_drive() -> list[Segment]:
    """A standard test route (~85 s): straights, both turns, a stop, both lane changes."""
    return [
        straight(8.0),
        left_turn(),
        straight(6.0, accel=0.8),
        lane_change(+1),
        straight(4.0),
        lane_change(-1),
        straight(3.0, accel=-1.0),
        right_turn(),
        straight(4.0),
        stop(3.0),
        straight(6.0, accel=1.5),
        right_turn(),
        straight(8.0),
    ]
