"""The observation vector the metastate HMMs see, one per frame, from an Observation and its CssState.

Components (``FeatureExtractor.names`` / ``.units``, in this order), and why each is there:

========================  =======  ==============================================================
name                      unit     what and why
========================  =======  ==============================================================
speed                     m/s      filtered speed (CSS; CAN speed before the filter is up). Stop vs
                                   moving; turns are slow, lane changes fast.
long_accel                m/s^2    CAN longitudinal acceleration (else the CSS accel). Braking into
                                   a turn or a stop.
lat_accel                 m/s^2    CAN lateral acceleration (else speed * yaw rate). Turn strength.
yaw_rate                  deg/s    CAN yaw rate (else the CSS yaw rate). The turn signature itself.
steering_wheel_angle      deg      CAN. Leads the yaw rate by a few hundred ms.
brake                     1        CAN, 0..1. Stops and turn approaches.
turn_left, turn_right     1        CAN lamp state, 0/1 (flashes at ~1.5 Hz).
heading_change            deg      wrap(heading now - heading ``heading_window_s`` ago) from the CSS:
                                   +90 over a left turn, -90 right, a small S for lane changes;
                                   carries the turn's context across several frames.
lateral_offset            m        the displacement over the last ``lateral_window_s`` across the
                                   heading of that time (positive left): a lane change leaves about
                                   +-3.5 m with little net heading change, road curvature does not.
blinker_left_time         1        tanh(time the left indicator has been active / ``blinker_tau_s``);
blinker_right_time        1        "active" bridges the lamp's off phases (``blinker_hold_s``), so
                                   this grows smoothly while signalling and tells a long blocked
                                   signal from a fresh one.
yaw_rate_log              1        sign(w) log1p(|w| / 2 deg/s): the heavy-tailed yaw rate
                                   compressed so that turns (20+ deg/s) do not swamp the small
                                   lane-change signature (1-3 deg/s) in a Gaussian mixture.
steering_log              1        sign(d) log1p(|d| / 10 deg), the same for the steering wheel.
========================  =======  ==============================================================

Missing values (a signal never received, the CSS not yet initialised): the fill is the neutral
value of the component, 0 for everything (no acceleration, straight, pedal and lamps off, no
heading change); speed falls back to CAN speed, then 0. The vector is always finite.

Context features use ring buffers indexed by frame (cleared when the CSS position jumps by more
than 10 m in one frame, i.e. the filter re-acquired its pose): ``step`` is meant to be called once per frame
at ``rate_hz`` (the aligner's fixed rate); the look-back is ``round(window_s * rate_hz)`` frames, and
at the start of a drive the oldest frame available is used.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

from estimator.observation import CssState, Observation

#: Bump when the meaning, order or scaling of any component changes (model files record it).
FEATURE_SET_VERSION = "css-features/1"

_COMPONENTS: tuple[tuple[str, str], ...] = (
    ("speed", "m/s"),
    ("long_accel", "m/s^2"),
    ("lat_accel", "m/s^2"),
    ("yaw_rate", "deg/s"),
    ("steering_wheel_angle", "deg"),
    ("brake", "1"),
    ("turn_left", "1"),
    ("turn_right", "1"),
    ("heading_change", "deg"),
    ("lateral_offset", "m"),
    ("blinker_left_time", "1"),
    ("blinker_right_time", "1"),
    ("yaw_rate_log", "1"),
    ("steering_log", "1"),
)

#: A frame-to-frame jump of the CSS position larger than this (m) is a re-acquisition, not motion.
_POSE_JUMP_M = 10.0

#: Scales of the signed log compression (the value at which it starts to bend).
YAW_RATE_LOG_SCALE_DEG_S = 2.0
STEERING_LOG_SCALE_DEG = 10.0


def signed_log(value: float, scale: float) -> float:
    """sign(x) log1p(|x| / scale): linear near 0, logarithmic in the tails, odd."""
    return math.copysign(math.log1p(abs(value) / scale), value)


def _signal(signals: Mapping[str, float], name: str) -> float:
    value = signals.get(name, math.nan)
    return float(value) if value is not None and math.isfinite(value) else math.nan


def _first_finite(*values: float) -> float:
    for value in values:
        if math.isfinite(value):
            return value
    return 0.0


class _History:
    """A fixed-length ring of (heading, x, y) per frame; NaN marks "unknown"."""

    def __init__(self, length: int):
        self.data = np.full((length, 3), math.nan)
        self.count = 0

    def push(self, heading: float, x: float, y: float) -> None:
        row = self.data[self.count % len(self.data)]
        row[0], row[1], row[2] = heading, x, y
        self.count += 1

    def back(self, frames: int) -> np.ndarray:
        """The row ``frames`` frames before the newest (clamped to the oldest kept)."""
        frames = min(frames, self.count - 1, len(self.data) - 1)
        return self.data[(self.count - 1 - frames) % len(self.data)]


class _Blinker:
    """How long an indicator has been active, bridging the lamp's off phases."""

    def __init__(self, hold_frames: int, dt: float):
        self.hold_frames = hold_frames
        self.dt = dt
        self.off_frames = hold_frames + 1
        self.active_s = 0.0

    def step(self, lamp: float) -> float:
        self.off_frames = 0 if lamp > 0.5 else self.off_frames + 1
        self.active_s = self.active_s + self.dt if self.off_frames <= self.hold_frames else 0.0
        return self.active_s


class FeatureExtractor:
    """Per-frame HMM features; one instance per drive (or :meth:`reset` between drives)."""

    def __init__(
        self,
        rate_hz: float = 10.0,
        *,
        heading_window_s: float = 2.5,
        lateral_window_s: float = 3.0,
        blinker_hold_s: float = 1.0,
        blinker_tau_s: float = 2.0,
    ):
        if rate_hz <= 0.0 or heading_window_s <= 0.0 or lateral_window_s <= 0.0 or blinker_tau_s <= 0.0:
            raise ValueError(
                f"feature windows must be positive: rate_hz={rate_hz}, heading_window_s={heading_window_s}, "
                f"lateral_window_s={lateral_window_s}, blinker_tau_s={blinker_tau_s}"
            )
        self.rate_hz = rate_hz
        self.heading_window_s = heading_window_s
        self.lateral_window_s = lateral_window_s
        self.blinker_hold_s = blinker_hold_s
        self.blinker_tau_s = blinker_tau_s
        self.names: tuple[str, ...] = tuple(name for name, _ in _COMPONENTS)
        self.units: tuple[str, ...] = tuple(unit for _, unit in _COMPONENTS)
        self._heading_frames = max(1, round(heading_window_s * rate_hz))
        self._lateral_frames = max(1, round(lateral_window_s * rate_hz))
        self.reset()

    def reset(self) -> None:
        """Forget all history (start of a new drive)."""
        dt = 1.0 / self.rate_hz
        hold = round(self.blinker_hold_s * self.rate_hz)
        self._history = _History(max(self._heading_frames, self._lateral_frames) + 1)
        self._left = _Blinker(hold, dt)
        self._right = _Blinker(hold, dt)

    def step(self, obs: Observation, css: CssState) -> np.ndarray:
        """The feature vector (F,) float64 for this frame; always finite."""
        sig = obs.signals
        can_speed = _signal(sig, "speed")
        css_speed = css.speed if css.initialised else math.nan
        speed = _first_finite(css_speed, can_speed)
        yaw_rate_css = math.degrees(css.yaw_rate) if css.initialised else math.nan
        yaw_rate = _first_finite(_signal(sig, "yaw_rate"), yaw_rate_css)
        steering = _first_finite(_signal(sig, "steering_wheel_angle"))
        long_accel = _first_finite(_signal(sig, "long_accel"), css.accel if css.initialised else math.nan)
        lat_accel = _first_finite(_signal(sig, "lat_accel"), speed * math.radians(yaw_rate))
        turn_left = _first_finite(_signal(sig, "turn_left"))
        turn_right = _first_finite(_signal(sig, "turn_right"))
        heading_change, lateral_offset = self._context(css)
        left_s = self._left.step(turn_left)
        right_s = self._right.step(turn_right)
        vector = np.array(
            [
                speed,
                long_accel,
                lat_accel,
                yaw_rate,
                steering,
                _first_finite(_signal(sig, "brake")),
                turn_left,
                turn_right,
                heading_change,
                lateral_offset,
                math.tanh(left_s / self.blinker_tau_s),
                math.tanh(right_s / self.blinker_tau_s),
                signed_log(yaw_rate, YAW_RATE_LOG_SCALE_DEG_S),
                signed_log(steering, STEERING_LOG_SCALE_DEG),
            ]
        )
        # a CAN value of +-inf would survive the fills above; the contract is a finite vector
        return np.where(np.isfinite(vector), vector, 0.0)

    def _context(self, css: CssState) -> tuple[float, float]:
        """Heading change (deg) and lateral offset (m) over their windows, 0 while unknown."""
        known = css.initialised and math.isfinite(css.heading)
        nan = math.nan
        if known and self._history.count:
            _, x_prev, y_prev = self._history.back(0)
            # the CSS re-acquired its pose (dead reckoning -> GPS): the old frame no longer applies
            if math.hypot(css.x - x_prev, css.y - y_prev) > _POSE_JUMP_M:
                self._history = _History(len(self._history.data))
        self._history.push(css.heading if known else nan, css.x if known else nan, css.y if known else nan)
        if not known:
            return 0.0, 0.0
        h_then = self._history.back(self._heading_frames)[0]
        heading_change = 0.0
        if math.isfinite(h_then):
            # wrap(h - h_then) to (-pi, pi], in degrees
            heading_change = math.degrees(math.pi - ((math.pi - (css.heading - h_then)) % (2.0 * math.pi)))
        h0, x0, y0 = self._history.back(self._lateral_frames)
        lateral_offset = 0.0
        if math.isfinite(h0):
            # offset = n0 . (p - p0), n0 = (-sin h0, cos h0) the left normal of the heading then
            lateral_offset = -math.sin(h0) * (css.x - x0) + math.cos(h0) * (css.y - y0)
        return heading_change, lateral_offset

    def extract_batch(
        self, observations: Sequence[Observation], css_states: Sequence[CssState]
    ) -> np.ndarray:
        """Features (T, F) of a whole drive, identical to calling :meth:`step` on a fresh extractor.

        Uses a fresh extractor with the same settings, so this instance's history is untouched.
        """
        if len(observations) != len(css_states):
            raise ValueError(
                f"extract_batch needs one CssState per observation: {len(observations)} vs {len(css_states)}"
            )
        fresh = FeatureExtractor(
            self.rate_hz,
            heading_window_s=self.heading_window_s,
            lateral_window_s=self.lateral_window_s,
            blinker_hold_s=self.blinker_hold_s,
            blinker_tau_s=self.blinker_tau_s,
        )
        out = np.empty((len(observations), len(self.names)))
        for i, (obs, css) in enumerate(zip(observations, css_states, strict=True)):
            out[i] = fresh.step(obs, css)
        return out


__all__ = ["FEATURE_SET_VERSION", "FeatureExtractor", "signed_log"]
