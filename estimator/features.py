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
------------------------  -------  --------------------------------------------------------------
*map-relative* (from the frame's RC decision, ``road``; feature set 2)
------------------------  -------  --------------------------------------------------------------
road_heading_rel          deg      heading relative to the matched way in the direction of travel
                                   (wrapped): a few degrees while changing lanes, tens at a turn,
                                   ~0 on a curve, which the CSS heading change cannot tell apart.
road_lateral_shift        m        sideways motion relative to the road over ``lateral_window_s``:
                                   the sum of speed * sin(road_heading_rel) * dt. About +-3.5 m
                                   after a lane change and ~0 on a curve, whatever the GPS bias.
road_curvature            1/km     curvature of the road ahead (heading change over the next
                                   RcsConfig.curvature_lookahead_m, positive left): a bend ahead.
junction_ahead            m        along the road to the next urban junction node ahead, at most
                                   ``JUNCTION_CAP_M``: a blinker near a junction announces a turn,
                                   one far from it a lane change; braking towards it a stop.
diverge_ahead             m        along the road to the next diverge (off-ramp start), at most
                                   ``RAMP_CAP_M``: ExitHighway begins before it.
merge_ahead               m        along the road to the next merge (on-ramp end), at most
                                   ``RAMP_CAP_M``: an on-ramp ends there.
merge_behind              m        along the road back to the last merge passed, at most
                                   ``RAMP_CAP_M``: EnterHighway ends after it.
stop_vs_junction          1        log((v^2 / 2b + 5 m) / (junction_ahead + 5 m)), clipped to +-3,
                                   b = max(-long_accel, 0.1 m/s^2): 0 when the braking would end
                                   at the junction ahead, negative when it ends well before
                                   (a queue), positive when it would not stop there.
on_ramp_link              1        1 on the link of an on- or off-ramp (RC OnRamp / OffRamp and the
                                   matched way a ``*_link``), else 0 (feature set 3). The RC's ramp
                                   states also hold the motorway around the link (before its
                                   diverge, after its merge), where Straight and lane changes are
                                   common; on the link itself the car is entering or leaving.
========================  =======  ==============================================================

Without a map, or where RC is Unknown (no road matched), the map-relative features take the
values of "no information": relative heading, shift and curvature 0, distances at their caps.
Models trained on feature set 1 (the first fourteen) still load and run: they select their
features by name (:meth:`FeatureExtractor.select`); a model naming a feature this version does not
compute is a :class:`~estimator.errors.ModelFileError`.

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
from typing import Any

import numpy as np

from estimator.errors import ModelFileError
from estimator.observation import SIGNAL_NAMES, CssBlock, CssState, Observation, ObservationBlock
from estimator.vocabulary import RC_OFF_RAMP, RC_ON_RAMP

#: Bump when the meaning, order or scaling of any component changes (model files record it).
#: Version 2 adds the map-relative features after the fourteen of version 1 (unchanged); version 3
#: adds ``on_ramp_link`` after them (the others unchanged).
FEATURE_SET_VERSION = "css-features/3"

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
    ("road_heading_rel", "deg"),
    ("road_lateral_shift", "m"),
    ("road_curvature", "1/km"),
    ("junction_ahead", "m"),
    ("diverge_ahead", "m"),
    ("merge_ahead", "m"),
    ("merge_behind", "m"),
    ("stop_vs_junction", "1"),
    ("on_ramp_link", "1"),
)
#: The feature set of the first release (models trained on it select these).
FEATURE_SET_1: tuple[str, ...] = tuple(name for name, _ in _COMPONENTS[:14])
#: The map-relative features (feature sets 2 and 3).
MAP_FEATURES: tuple[str, ...] = tuple(name for name, _ in _COMPONENTS[14:])

#: Caps of the along-road distances (m): "nothing near" beyond them, and without a map.
JUNCTION_CAP_M = 150.0
RAMP_CAP_M = 400.0
#: stop_vs_junction: the braking deceleration floor (m/s^2), the distance offset (m), the clip
STOP_MIN_DECEL = 0.1
STOP_OFFSET_M = 5.0
STOP_CLIP = 3.0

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


#: The RC states of a ramp (``geo.rcs``): on their link, on_ramp_link is 1.
_RAMP_STATES = (RC_ON_RAMP, RC_OFF_RAMP)


def _road_values(road: Any) -> tuple[float, float, float, float, float, float, float, float]:
    """(heading_rel rad, curvature 1/m, junction, diverge, merge ahead, merge behind m, matched,
    on a ramp's link) of an RC decision (None, or no road matched: the values of "no information")."""
    if road is None or getattr(road, "way_id", None) is None:
        return 0.0, 0.0, math.inf, math.inf, math.inf, math.inf, 0.0, 0.0
    rel = road.heading_rel_rad if math.isfinite(road.heading_rel_rad) else 0.0
    curv = road.curvature_ahead if math.isfinite(road.curvature_ahead) else 0.0
    on_link = float(road.state in _RAMP_STATES and road.way_type.endswith("_link"))
    return (rel, curv, road.junction_ahead_m, road.diverge_ahead_m, road.merge_ahead_m,
            road.merge_behind_m, 1.0, on_link)


class FeatureExtractor:
    """Per-frame HMM features; one instance per drive (or :meth:`reset` between drives).

    ``names`` selects (and orders) the features to return, e.g. a model file's: every feature is
    computed, the selection is returned; None = all of this version (``ALL_NAMES``).
    """

    def __init__(
        self,
        rate_hz: float = 10.0,
        *,
        heading_window_s: float = 2.5,
        lateral_window_s: float = 3.0,
        blinker_hold_s: float = 1.0,
        blinker_tau_s: float = 2.0,
        names: Sequence[str] | None = None,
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
        self._columns = self.select(names if names is not None else ALL_NAMES)
        self.names: tuple[str, ...] = tuple(ALL_NAMES[i] for i in self._columns)
        self.units: tuple[str, ...] = tuple(ALL_UNITS[i] for i in self._columns)
        self._heading_frames = max(1, round(heading_window_s * rate_hz))
        self._lateral_frames = max(1, round(lateral_window_s * rate_hz))
        self.reset()

    @staticmethod
    def select(names: Sequence[str]) -> np.ndarray:
        """Column indices of *names* among all features; an unknown name is a ModelFileError."""
        unknown = [n for n in names if n not in ALL_NAMES]
        if unknown:
            raise ModelFileError(
                f"the models use feature(s) {unknown} that this version ({FEATURE_SET_VERSION}) cannot "
                f"compute (it knows {list(ALL_NAMES)}); retrain with `replay train`")
        return np.array([ALL_NAMES.index(n) for n in names], dtype=np.intp)

    @property
    def uses_map(self) -> bool:
        """Whether any selected feature is map-relative."""
        return any(n in MAP_FEATURES for n in self.names)

    def reset(self) -> None:
        """Forget all history (start of a new drive)."""
        dt = 1.0 / self.rate_hz
        hold = round(self.blinker_hold_s * self.rate_hz)
        self._history = _History(max(self._heading_frames, self._lateral_frames) + 1)
        self._left = _Blinker(hold, dt)
        self._right = _Blinker(hold, dt)
        self._shift = np.zeros(self._lateral_frames)  # per-frame sideways motion relative to the road
        self._shift_count = 0

    def step(self, obs: Observation, css: CssState, road: Any = None) -> np.ndarray:
        """The feature vector (F,) float64 for this frame; always finite.

        *road*: the frame's :class:`geo.rcs.RcDecision` (None without a map or a position).
        """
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
        rel, curv, junction, diverge, merge, behind, matched, on_link = _road_values(road)
        dt = 1.0 / self.rate_hz
        # (no fall back to CAN speed here: speed is finite by construction above)
        self._shift[self._shift_count % len(self._shift)] = speed * math.sin(rel) * dt * matched
        self._shift_count += 1
        junction_m = min(junction, JUNCTION_CAP_M)
        decel = max(-long_accel, STOP_MIN_DECEL)
        stop_ratio = math.log((speed * speed / (2.0 * decel) + STOP_OFFSET_M) / (junction_m + STOP_OFFSET_M))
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
                math.degrees(rel),
                float(np.sum(self._shift)),
                curv * 1000.0,
                junction_m,
                min(diverge, RAMP_CAP_M),
                min(merge, RAMP_CAP_M),
                min(behind, RAMP_CAP_M),
                min(max(stop_ratio, -STOP_CLIP), STOP_CLIP),
                on_link,
            ]
        )
        # a CAN value of +-inf would survive the fills above; the contract is a finite vector
        return np.where(np.isfinite(vector), vector, 0.0)[self._columns]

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

    # ---- blocks of frames ----------------------------------------------------------------------

    def extract_block(self, obs: ObservationBlock, css: CssBlock, road: Any = None) -> np.ndarray:
        """Features (B, F) of B consecutive frames, equal to :meth:`step` frame by frame (to
        rounding, 1e-12), carrying the history across blocks. *road*: the frames'
        :class:`geo.rcs.RoadBlock` (None without a map; its rows without an update count as None).
        """
        n = len(obs)
        if len(css) != n or (road is not None and len(road) != n):
            raise ValueError(f"extract_block needs blocks of one length: {n} observations, {len(css)} "
                             f"CSS states, {len(road) if road is not None else '-'} road rows")
        sig = {name: obs.signals[:, j] for j, name in enumerate(SIGNAL_NAMES)}
        init = np.asarray(css.initialised, dtype=bool)
        nan = np.full(n, math.nan)

        def first_finite(*cols: np.ndarray) -> np.ndarray:
            out = np.zeros(n)
            for col in reversed(cols):
                out = np.where(np.isfinite(col), col, out)
            return out

        speed = first_finite(np.where(init, css.speed, nan), sig["speed"])
        yaw_rate = first_finite(sig["yaw_rate"], np.where(init, np.degrees(css.yaw_rate), nan))
        steering = first_finite(sig["steering_wheel_angle"])
        long_accel = first_finite(sig["long_accel"], np.where(init, css.accel, nan))
        lat_accel = first_finite(sig["lat_accel"], speed * np.radians(yaw_rate))
        turn_left = first_finite(sig["turn_left"])
        turn_right = first_finite(sig["turn_right"])
        heading_change, lateral_offset = self._context_block(css, init)
        left_s = self._blinker_block(self._left, turn_left)
        right_s = self._blinker_block(self._right, turn_right)
        rel, curv, junction, diverge, merge, behind, matched, on_link = self._road_block(road, n)
        shift = self._shift_block(speed * np.sin(rel) * (1.0 / self.rate_hz) * matched)
        junction_m = np.minimum(junction, JUNCTION_CAP_M)
        decel = np.maximum(-long_accel, STOP_MIN_DECEL)
        with np.errstate(invalid="ignore", over="ignore"):
            stopping_m = speed * speed / (2.0 * decel) + STOP_OFFSET_M
            stop_ratio = np.log(stopping_m / (junction_m + STOP_OFFSET_M))
        columns = [
            speed, long_accel, lat_accel, yaw_rate, steering, first_finite(sig["brake"]), turn_left,
            turn_right, heading_change, lateral_offset, np.tanh(left_s / self.blinker_tau_s),
            np.tanh(right_s / self.blinker_tau_s),
            np.sign(yaw_rate) * np.log1p(np.abs(yaw_rate) / YAW_RATE_LOG_SCALE_DEG_S),
            np.sign(steering) * np.log1p(np.abs(steering) / STEERING_LOG_SCALE_DEG),
            np.degrees(rel), shift, curv * 1000.0, junction_m, np.minimum(diverge, RAMP_CAP_M),
            np.minimum(merge, RAMP_CAP_M), np.minimum(behind, RAMP_CAP_M),
            np.clip(stop_ratio, -STOP_CLIP, STOP_CLIP), on_link,
        ]  # fmt: skip
        if not n:
            return np.empty((0, len(self._columns)))
        matrix = np.column_stack([columns[i] for i in self._columns])
        return np.where(np.isfinite(matrix), matrix, 0.0)

    def _context_block(self, css: CssBlock, init: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """heading_change (deg) and lateral_offset (m) of a block, carrying the history."""
        hist = self._history
        size = len(hist.data)
        kept = min(hist.count, size)
        old = hist.data[[(hist.count - kept + j) % size for j in range(kept)]] if kept else np.empty((0, 3))
        known = init & np.isfinite(css.heading)
        new = np.column_stack([np.where(known, css.heading, np.nan), np.where(known, css.x, np.nan),
                               np.where(known, css.y, np.nan)])
        rows = np.vstack([old, new])
        g = np.arange(kept, len(rows))
        known_all = np.concatenate([np.zeros(kept, bool), known])
        jump = np.zeros(len(rows), bool)
        if len(rows) > 1:
            with np.errstate(invalid="ignore"):
                step = np.hypot(np.diff(rows[:, 1]), np.diff(rows[:, 2]))
                jump[1:] = known_all[1:] & (step > _POSE_JUMP_M)
        start = np.maximum.accumulate(np.where(jump, np.arange(len(rows)), 0))
        then = rows[np.maximum(g - self._heading_frames, start[g])]
        base = rows[np.maximum(g - self._lateral_frames, start[g])]
        h, x, y = new[:, 0], new[:, 1], new[:, 2]
        with np.errstate(invalid="ignore"):
            dh = np.degrees(math.pi - np.remainder(math.pi - (h - then[:, 0]), 2.0 * math.pi))
            lat = -np.sin(base[:, 0]) * (x - base[:, 1]) + np.cos(base[:, 0]) * (y - base[:, 2])
        heading_change = np.where(known & np.isfinite(then[:, 0]), dh, 0.0)
        lateral_offset = np.where(known & np.isfinite(base[:, 0]), lat, 0.0)
        # carry: the rows since the last restart, at most the ring's length
        last_start = int(start[-1]) if len(rows) else 0
        tail = rows[max(last_start, len(rows) - size):]
        fresh = _History(size)  # count <= size: back() clamps to the rows kept, as before
        for row in tail:
            fresh.push(float(row[0]), float(row[1]), float(row[2]))
        self._history = fresh
        return heading_change, lateral_offset

    @staticmethod
    def _blinker_block(blinker: _Blinker, lamp: np.ndarray) -> np.ndarray:
        """Active time of an indicator per frame (plain floats: exactly the per-frame recursion)."""
        out = np.empty(len(lamp))
        hold, dt = blinker.hold_frames, blinker.dt
        off, active = blinker.off_frames, blinker.active_s
        for i, value in enumerate(lamp.tolist()):
            off = 0 if value > 0.5 else off + 1
            active = active + dt if off <= hold else 0.0
            out[i] = active
        blinker.off_frames, blinker.active_s = off, active
        return out

    def _shift_block(self, increments: np.ndarray) -> np.ndarray:
        """road_lateral_shift: the sum of the last ``lateral_window_s`` increments, carried."""
        size = len(self._shift)
        count = self._shift_count
        kept = min(count, size)
        old = self._shift[[(count - kept + j) % size for j in range(kept)]]
        seq = np.concatenate([np.zeros(size - kept), old, increments])
        windows = np.lib.stride_tricks.sliding_window_view(seq, size)[len(seq) - size + 1 - len(increments):]
        total = count + len(increments)
        last = seq[len(seq) - min(size, total):]
        for j, value in enumerate(last.tolist()):  # the ring as the per-frame path leaves it
            self._shift[(total - len(last) + j) % size] = value
        self._shift_count = total
        return windows.sum(axis=1)

    @staticmethod
    def _road_block(road: Any, n: int) -> tuple[np.ndarray, ...]:
        if road is None:
            zeros, inf = np.zeros(n), np.full(n, math.inf)
            return zeros, zeros, inf, inf, inf, inf, zeros, zeros
        matched = np.asarray(road.updated, bool) & (np.asarray(road.way_id) >= 0)
        rel = np.where(matched & np.isfinite(road.heading_rel_rad), road.heading_rel_rad, 0.0)
        curv = np.where(matched & np.isfinite(road.curvature_ahead), road.curvature_ahead, 0.0)

        def dist(values: np.ndarray) -> np.ndarray:
            return np.where(matched, values, math.inf)

        link = np.char.endswith(np.asarray(road.way_type, dtype=str), "_link")
        on_link = matched & np.isin(np.asarray(road.state, dtype=str), _RAMP_STATES) & link
        return (rel, curv, dist(road.junction_ahead_m), dist(road.diverge_ahead_m), dist(road.merge_ahead_m),
                dist(road.merge_behind_m), matched.astype(float), on_link.astype(float))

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


ALL_NAMES: tuple[str, ...] = tuple(name for name, _ in _COMPONENTS)
ALL_UNITS: tuple[str, ...] = tuple(unit for _, unit in _COMPONENTS)

__all__ = ["ALL_NAMES", "FEATURE_SET_1", "FEATURE_SET_VERSION", "MAP_FEATURES", "FeatureExtractor",
           "signed_log"]
