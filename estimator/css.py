"""The continuous-state (CSS) estimate: an extended Kalman filter over a CTRA motion model.

State vector (SI units), the paper's CSS::

    x = [x, y, heading, speed, accel, yaw_rate]
         m  m  rad      m/s    m/s^2  rad/s

x east, y north (the drive's local frame, :mod:`geo.projection`), heading counter-clockwise from
east wrapped to (-pi, pi], yaw rate positive to the left.

The EKF step is the project's own (:class:`CtraEkf`: filterpy's ``ExtendedKalmanFilter`` equations
term for term, tested against filterpy in ``tests/test_block_pipeline.py``): subclassing filterpy's class to
override both ``predict`` and ``update`` kept nothing of it but its attributes, and cost 0.9 s of
imports (filterpy pulls in ``scipy.stats``) in every run.

Why an EKF and not a UKF: the CTRA transition has a closed-form
Jacobian, and every measurement is linear in the state except the small GPS-latency correction, so
the EKF's linearisation costs almost nothing in accuracy while a UKF would push 13 sigma points
through a Python transition function each frame (about 10x the cost; the step budget is 100 us).

Measurements, fused per frame in one stacked update:

* GPS position, with ``R`` from the fix's covariance when it has one, else ``gps_sigma_m``. A fix
  is gated by its innovation: the squared Mahalanobis distance against chi-square(2) (``gps_gate``);
  a rejected fix is counted in :attr:`CssFilter.stats`. A fix stamped ``tau`` seconds before the
  frame is compared with the position the state had then (``p - v tau [cos h, sin h]``).
* CAN ``speed`` (m/s) and ``yaw_rate`` (deg/s, converted to rad/s), only when fresh: received since
  the previous frame and at most ``can_max_age_s`` old, so a held value is never fused twice.

Initialisation (``CssState.initialised`` is False until then; unknown fields are NaN):

* from GPS: the first fix anchors the position; the heading comes from the displacement to a later
  fix at least ``init_displacement_m`` away (the chord's direction, advanced by half the CAN yaw
  integrated meanwhile, which is the heading at the chord's end for a constant-rate turn); speed from
  CAN when fresh, else from that displacement. While CAN says the car stands, the anchor follows the
  fixes, so noise while parked never fakes a displacement.
* without GPS (CAN only, after ``dead_reckoning_after_s``): dead reckoning in a *relative* frame,
  x = y = heading = 0 at the start, lat/lon NaN. When a first fix arrives later the pose is
  re-acquired from GPS as above (speed, accel and yaw rate carry over) and x/y jump into the drive's
  frame; ``stats.resets`` counts such re-acquisitions.

Heading wrap-around: the state's heading is wrapped to (-pi, pi] after every prediction and update,
and every use of it goes through sin/cos, which are continuous across +-pi. No fused measurement is
an angle (GPS gives position, CAN gives rates), so no residual needs wrapping; the one angular
difference the filter forms, the chord heading at initialisation, is wrapped too.

After ``max_consecutive_rejections`` gated fixes in a row the filter concludes that it, not GPS, has
diverged and re-acquires the pose from the fixes (also counted in ``stats.resets``).
"""

from __future__ import annotations

import functools
import logging
import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from estimator import accel
from estimator.errors import EstimatorError
from estimator.observation import (
    SIGNAL_NAMES,
    CssBlock,
    CssState,
    GpsMeasurement,
    Observation,
    ObservationBlock,
)
from geo.projection import LocalProjection

logger = logging.getLogger(__name__)

#: Indices into the state vector.
IX, IY, IHEAD, ISPEED, IACCEL, IYAW = range(6)
STATE_NAMES: tuple[str, ...] = ("x", "y", "heading", "speed", "accel", "yaw_rate")
_DIM_X = 6
_TWO_PI = 2.0 * math.pi
_IDENTITY = np.eye(_DIM_X)
_IDENTITY.flags.writeable = False


def wrap_angle(angle: float) -> float:
    """Wrap an angle in radians to (-pi, pi]."""
    return math.pi - ((math.pi - angle) % _TWO_PI)


@dataclass(frozen=True)
class CssConfig:
    """Hyperparameters of the CSS filter (SI units)."""

    #: GPS position sigma per axis when a fix carries no covariance (m).
    gps_sigma_m: float = 2.0
    #: Chi-square(2) gate on the GPS innovation's squared Mahalanobis distance (13.8 = p 0.001).
    gps_gate: float = 13.8
    #: CAN measurement sigmas: speed (m/s) and yaw rate (deg/s).
    can_speed_sigma: float = 0.2
    can_yaw_rate_sigma_deg: float = 0.5
    #: A CAN value older than this is not fused (s).
    can_max_age_s: float = 0.25
    #: Process noise: jerk (m/s^3) and yaw acceleration (rad/s^2) as white-noise intensities,
    #: plus a small position random walk (m^2/s) for what CTRA cannot model (slip, lane drift).
    jerk_sigma: float = 2.0
    yaw_accel_sigma: float = 0.5
    position_noise: float = 0.05
    #: Initialisation from GPS: displacement that fixes the heading (m) and "standing" speed (m/s).
    init_displacement_m: float = 10.0
    standing_speed: float = 0.5
    #: Dead reckoning from CAN alone starts after this long without any fix (s).
    dead_reckoning_after_s: float = 1.0
    #: Re-acquire the pose after this many consecutive gated fixes.
    max_consecutive_rejections: int = 20
    #: A frame gap longer than this counts as a GPS dropout in the stats (s).
    dropout_s: float = 1.0
    #: Longest single prediction; longer gaps are predicted in sub-steps (s).
    max_predict_step_s: float = 0.5


@dataclass
class CssStats:
    """What the filter did so far; :attr:`CssFilter.stats` returns a copy."""

    frames: int = 0
    fixes_seen: int = 0
    fixes_used: int = 0
    fixes_rejected: int = 0
    can_speed_used: int = 0
    can_yaw_rate_used: int = 0
    #: GPS gaps longer than ``CssConfig.dropout_s`` while initialised, and the longest gap (s).
    dropouts: int = 0
    longest_gps_gap_s: float = 0.0
    #: Pose re-acquisitions (dead reckoning -> GPS, or after a run of rejected fixes).
    resets: int = 0


@dataclass
class _Acquisition:
    """Pose acquisition from GPS before the heading is known."""

    anchor_x: float
    anchor_y: float
    anchor_t_ns: int
    yaw_since_anchor: float = 0.0  # CAN yaw rate integrated since the anchor (rad)


class CtraEkf:
    """An extended Kalman filter over the CTRA state: filterpy's EKF equations, minus its machinery.

    :meth:`predict` and :meth:`update_linearised` are filterpy's ``ExtendedKalmanFilter.predict``
    and ``update`` term for term (the same products in the same order, the Joseph-form covariance
    update), with the nonlinear CTRA transition as the state prediction and the Jacobian ``H`` and
    prediction ``h(x)`` given as arrays. What filterpy adds and the CSS filter never reads (prior and
    posterior copies, the deep copy of ``z``, callbacks, argument checks) is left out: on a 6-state
    filter at 10 Hz it costs more than the algebra. ``tests/test_block_pipeline.py`` runs filterpy's own
    ``ExtendedKalmanFilter`` side by side as the reference.
    """

    __slots__ = ("F", "K", "P", "Q", "S", "SI", "dt", "x", "y", "z")

    def __init__(self) -> None:
        self.x: np.ndarray = np.zeros((_DIM_X, 1))  # state (6, 1)
        self.P: np.ndarray = np.eye(_DIM_X)  # covariance (6, 6)
        self.F: np.ndarray = np.eye(_DIM_X)  # transition Jacobian of the last prediction
        self.Q: np.ndarray = np.eye(_DIM_X)  # process noise of the last prediction
        self.dt = 0.1
        empty: np.ndarray = np.zeros((0, 0))
        self.S, self.SI, self.K, self.y, self.z = empty, empty, empty, empty, empty

    def predict(self) -> None:
        """x = f(x, dt); P = F P F' + Q."""
        self.x = ctra_transition(self.x, self.dt)  # x = f(x, dt)
        self.P = np.dot(self.F, self.P).dot(self.F.T) + self.Q  # P = F P F' + Q

    def update_linearised(self, z: np.ndarray, H: np.ndarray, hx: np.ndarray, R: np.ndarray) -> None:
        """K = P H' S^-1 with S = H P H' + R; x = x + K (z - h(x)); P = (I - K H) P (I - K H)' + K R K'."""
        PHT = np.dot(self.P, H.T)  # P H'
        self.S = np.dot(H, PHT) + R  # S = H P H' + R
        self.SI = np.linalg.inv(self.S)  # S^-1
        self.K = PHT.dot(self.SI)  # K = P H' S^-1
        self.y = z - hx  # y = z - h(x)
        self.x = self.x + np.dot(self.K, self.y)  # x = x + K y
        I_KH = _IDENTITY - np.dot(self.K, H)  # I - K H
        self.P = np.dot(I_KH, self.P).dot(I_KH.T) + np.dot(self.K, R).dot(self.K.T)  # Joseph form
        self.z = z


def ctra_transition(state: np.ndarray, dt: float) -> np.ndarray:
    """Constant turn rate and acceleration over ``dt``; the exact integral, with the straight limit.

    ``state`` has shape (6, 1); returns a new (6, 1) array with the heading wrapped.
    """
    px, py, h, v, a, w = state[:, 0].tolist()
    h1 = h + w * dt  # h' = h + w dt
    v1 = v + a * dt  # v' = v + a dt
    if abs(w) > 1e-4:
        # x' = x + (v' sin h' - v sin h)/w + a (cos h' - cos h)/w^2
        px1 = px + (v1 * math.sin(h1) - v * math.sin(h)) / w + a * (math.cos(h1) - math.cos(h)) / (w * w)
        # y' = y + (-v' cos h' + v cos h)/w + a (sin h' - sin h)/w^2
        py1 = py + (-v1 * math.cos(h1) + v * math.cos(h)) / w + a * (math.sin(h1) - math.sin(h)) / (w * w)
    else:
        # straight limit (second order in the heading change): s = v dt + a dt^2 / 2 along h + w dt/2
        s = v * dt + 0.5 * a * dt * dt
        hm = h + 0.5 * w * dt
        px1 = px + s * math.cos(hm)  # x' = x + s cos(h + w dt / 2)
        py1 = py + s * math.sin(hm)  # y' = y + s sin(h + w dt / 2)
    return np.array([[px1], [py1], [wrap_angle(h1)], [v1], [a], [w]])


def ctra_jacobian(state: np.ndarray, dt: float) -> np.ndarray:
    """F = d f / d x of the CTRA transition, linearised with the straight-line-plus-arc form.

    Uses the small-turn (midpoint heading) form for every w: exact enough at 10 Hz (w dt < 0.1 rad)
    and free of the 1/w^2 cancellation of the exact derivative near w = 0.
    """
    h, v, a, w = state[2:, 0].tolist()
    s = v * dt + 0.5 * a * dt * dt  # s = v dt + a dt^2 / 2
    hm = h + 0.5 * w * dt  # hm = h + w dt / 2
    c, sn = math.cos(hm), math.sin(hm)
    F = _IDENTITY.copy()
    F[IX, IHEAD] = -s * sn  # dx'/dh = -s sin hm
    F[IX, ISPEED] = dt * c  # dx'/dv = dt cos hm
    F[IX, IACCEL] = 0.5 * dt * dt * c  # dx'/da = dt^2/2 cos hm
    F[IX, IYAW] = -0.5 * dt * s * sn  # dx'/dw = -(dt/2) s sin hm
    F[IY, IHEAD] = s * c  # dy'/dh = s cos hm
    F[IY, ISPEED] = dt * sn  # dy'/dv = dt sin hm
    F[IY, IACCEL] = 0.5 * dt * dt * sn  # dy'/da = dt^2/2 sin hm
    F[IY, IYAW] = 0.5 * dt * s * c  # dy'/dw = (dt/2) s cos hm
    F[IHEAD, IYAW] = dt  # dh'/dw = dt
    F[ISPEED, IACCEL] = dt  # dv'/da = dt
    return F


def ctra_process_noise(heading: float, dt: float, config: CssConfig) -> np.ndarray:
    """Q = G diag(q_jerk, q_yawacc) G' + q_pos dt I_xy (discrete white-noise jerk and yaw acceleration)."""
    c, s = math.cos(heading), math.sin(heading)
    d2, d3 = 0.5 * dt * dt, dt * dt * dt / 6.0
    # G maps [jerk, yaw acceleration] into the state: position along the heading, speed, accel, yaw
    G = np.array([[d3 * c, 0.0], [d3 * s, 0.0], [0.0, d2], [d2, 0.0], [dt, 0.0], [0.0, dt]])
    q = np.array([config.jerk_sigma**2, config.yaw_accel_sigma**2])
    Q = (G * q) @ G.T  # Q = G diag(q) G'
    Q[IX, IX] += config.position_noise * dt  # Q_xx += q_pos dt
    Q[IY, IY] += config.position_noise * dt  # Q_yy += q_pos dt
    return Q


@functools.lru_cache(maxsize=64)  # a drive's fixes mostly share one covariance: checked once
def _fix_covariance(
    covariance: tuple[tuple[float, float], tuple[float, float]] | None, sigma_m: float
) -> np.ndarray:
    """R (2x2, read-only) of a fix: its covariance when finite and positive definite, else sigma^2 I."""
    R = None
    if covariance is not None:
        R = np.array(covariance, dtype=float)
        if not (np.all(np.isfinite(R)) and R[0, 0] > 0.0 and np.linalg.det(R) > 0.0):
            R = None
    if R is None:
        R = np.diag([sigma_m * sigma_m, sigma_m * sigma_m])
    R.flags.writeable = False
    return R


#: What a frame's step produced: the filter's state, or one of the two "not yet initialised" forms.
_STATE, _UNKNOWN, _UNKNOWN_AT_FIX = 0, 1, 2


class CssFilter:
    """The CSS estimate, frame by frame (:meth:`step`) or a block at a time (:meth:`run_block`).

    One instance per drive segment. The projection turns the filtered x/y into lat/lon; its origin
    is the drive's first valid fix, so it is usually known only after a few frames: the caller
    passes it with each frame or block once known (None before: lat/lon NaN).
    """

    def __init__(self, config: CssConfig | None = None) -> None:
        self.config = config if config is not None else CssConfig()
        self.projection: LocalProjection | None = None
        self._stats = CssStats()
        self._ekf = CtraEkf()
        self._speed_variance = self.config.can_speed_sigma**2  # R of a CAN speed (m/s)^2
        self._yaw_rate_variance = math.radians(self.config.can_yaw_rate_sigma_deg) ** 2  # (rad/s)^2
        self._initialised = False
        self._relative = False  # dead reckoning without any GPS: x/y relative to the start
        self._acquisition: _Acquisition | None = None
        self._last_t_ns: int | None = None
        self._first_t_ns: int | None = None
        self._last_fix_t_ns: int | None = None
        self._rejections_in_row = 0
        self._core: Any = None  # the compiled filter, once run_block has used it

    @property
    def stats(self) -> CssStats:
        """A snapshot of the counters (fixes used/rejected, dropouts, resets)."""
        core = self._core
        if core is not None:
            return CssStats(core.frames, core.fixes_seen, core.fixes_used, core.fixes_rejected,
                            core.can_speed_used, core.can_yaw_rate_used, core.dropouts,
                            core.longest_gps_gap_s, core.resets)
        return replace(self._stats)

    def step(self, obs: Observation, projection: LocalProjection | None = None) -> CssState:
        """Advance to ``obs.t_ns``, fuse what ``obs`` carries, and return the estimate."""
        if projection is not None:
            self.projection = projection
        signals, ages = obs.signals, obs.ages_s
        kind, used, rejected = self._advance(
            obs.index, obs.t_ns,
            float(signals.get("speed", math.nan)), float(ages.get("speed", math.inf)),
            float(signals.get("yaw_rate", math.nan)), float(ages.get("yaw_rate", math.inf)),
            obs.gps,
        )
        if kind == _STATE:
            return self._state(obs.t_ns, used, rejected)
        return self._unknown_state(obs.t_ns, obs.gps if kind == _UNKNOWN_AT_FIX else None)

    def run_block(self, block: ObservationBlock, projection: LocalProjection | None = None, *,
                  compiled: bool = True) -> CssBlock:
        """:meth:`step` for every frame of *block*, as one :class:`CssBlock` (the same values).

        The frames run in the compiled filter (:class:`estimator._css_kernel.CssCore`, the same
        logic on C doubles) when it is built and this filter has not stepped in Python before;
        else in Python, frame by frame (the reference).
        """
        if projection is not None:
            self.projection = projection
        if compiled and accel.css_kernel is not None and (self._core is not None or self._stats.frames == 0):
            return self._run_compiled(block)
        if self._core is not None:
            raise EstimatorError("this CSS filter runs compiled; it cannot continue frame by frame")
        n = len(block)
        states = np.full((n, _DIM_X), np.nan)
        variances = np.full((n, _DIM_X), np.inf)
        flags = np.zeros((n, 3), dtype=bool)  # gps_used, gps_rejected, initialised
        project = np.zeros(n, dtype=bool)  # rows whose lat/lon come from the projection
        lat, lon = np.full(n, np.nan), np.full(n, np.nan)
        speed_col, yaw_col = SIGNAL_NAMES.index("speed"), SIGNAL_NAMES.index("yaw_rate")
        speed, speed_age = block.signals[:, speed_col].tolist(), block.ages_s[:, speed_col].tolist()
        yaw, yaw_age = block.signals[:, yaw_col].tolist(), block.ages_s[:, yaw_col].tolist()
        index, t_ns = block.index.tolist(), block.t_ns.tolist()
        has_fix = block.gps.has_fix.tolist()
        gps = block.gps
        for i in range(n):
            fix = gps.measurement(i) if has_fix[i] else None
            kind, used, rejected = self._advance(
                index[i], t_ns[i], speed[i], speed_age[i], yaw[i], yaw_age[i], fix
            )
            if kind == _STATE:
                states[i] = self._ekf.x[:, 0]
                variances[i] = self._ekf.P.diagonal()
                flags[i] = used, rejected, True
                project[i] = self.projection is not None and not self._relative
            elif kind == _UNKNOWN_AT_FIX and fix is not None:
                states[i, IX], states[i, IY] = fix.x, fix.y
                variances[i, IX] = variances[i, IY] = self._gps_sigma(fix) ** 2
                lat[i], lon[i] = fix.lat, fix.lon
                flags[i, 0] = True
        if project.any() and self.projection is not None:
            lat[project], lon[project] = self.projection.to_geodetic(states[project, IX], states[project, IY])
        return CssBlock(
            t_ns=block.t_ns.copy(), x=states[:, IX], y=states[:, IY], lat=lat, lon=lon,
            heading=states[:, IHEAD], speed=states[:, ISPEED], accel=states[:, IACCEL],
            yaw_rate=states[:, IYAW], variances=variances, gps_used=flags[:, 0],
            gps_rejected=flags[:, 1], initialised=flags[:, 2],
        )

    def _run_compiled(self, block: ObservationBlock) -> CssBlock:
        core = self._core
        if core is None:
            assert accel.css_kernel is not None
            core = self._core = accel.css_kernel.CssCore(self.config)
        n = len(block)
        states = np.full((n, _DIM_X), np.nan)
        variances = np.full((n, _DIM_X), np.inf)
        flags = np.zeros((n, 3), dtype=np.uint8)  # GPS used, GPS rejected, relative frame
        kind = np.zeros(n, dtype=np.int8)
        speed_col, yaw_col = SIGNAL_NAMES.index("speed"), SIGNAL_NAMES.index("yaw_rate")
        gps = block.gps
        before = (core.older_frames, core.lockouts, core.relative_starts, core.resets)
        column = np.ascontiguousarray
        core.run(
            column(block.t_ns, dtype=np.int64),
            column(block.signals[:, speed_col]), column(block.ages_s[:, speed_col]),
            column(block.signals[:, yaw_col]), column(block.ages_s[:, yaw_col]),
            gps.has_fix.view(np.uint8), np.ascontiguousarray(gps.t_ns, dtype=np.int64), gps.x, gps.y,
            np.ascontiguousarray(gps.covariance), states, variances, flags, kind,
        )
        self._log_core_events(before, core)
        lat, lon = np.full(n, np.nan), np.full(n, np.nan)
        at_fix = kind == _UNKNOWN_AT_FIX
        if at_fix.any():  # before initialisation: the raw fix, with its own variance
            states[at_fix, IX], states[at_fix, IY] = gps.x[at_fix], gps.y[at_fix]
            lat[at_fix], lon[at_fix] = gps.lat[at_fix], gps.lon[at_fix]
            for i in np.flatnonzero(at_fix).tolist():
                fix = gps.measurement(i)
                assert fix is not None
                variances[i, IX] = variances[i, IY] = self._gps_sigma(fix) ** 2
        initialised = kind == _STATE
        project = initialised & (flags[:, 2] == 0)
        if project.any() and self.projection is not None:
            lat[project], lon[project] = self.projection.to_geodetic(states[project, IX], states[project, IY])
        return CssBlock(
            t_ns=block.t_ns.copy(), x=states[:, IX], y=states[:, IY], lat=lat, lon=lon,
            heading=states[:, IHEAD], speed=states[:, ISPEED], accel=states[:, IACCEL],
            yaw_rate=states[:, IYAW], variances=variances, gps_used=flags[:, 0].astype(bool),
            gps_rejected=flags[:, 1].astype(bool), initialised=initialised,
        )

    @staticmethod
    def _log_core_events(before: tuple[int, int, int, int], core: Any) -> None:
        older, lockouts, relative, resets = before
        if core.older_frames > older:
            logger.warning("CSS: %d frame(s) older than the previous one; not fused",
                           core.older_frames - older)
        if core.lockouts > lockouts:
            logger.warning("CSS rejected %d fixes in a row; re-acquiring the pose", core.max_rejections)
        if core.relative_starts > relative:
            logger.info("no GPS fix: CSS dead-reckons from CAN in a relative frame (lat/lon NaN)")
        if core.resets > resets:
            logger.info("CSS pose re-acquired from GPS")

    def _advance(
        self, index: int, t_ns: int, can_speed: float, speed_age: float, can_yaw: float, yaw_age: float,
        fix: GpsMeasurement | None,
    ) -> tuple[int, bool, bool]:
        """One frame: predict to ``t_ns`` and fuse; (what the state is, GPS used, GPS rejected)."""
        dt = 0.0 if self._last_t_ns is None else (t_ns - self._last_t_ns) * 1e-9
        if self._first_t_ns is None:
            self._first_t_ns = t_ns
        self._last_t_ns = t_ns if dt >= 0.0 else self._last_t_ns
        self._stats.frames += 1
        speed, yaw_rate = self._fresh_can(can_speed, speed_age, can_yaw, yaw_age, dt)
        if fix is not None:
            self._stats.fixes_seen += 1
        self._count_gap(fix)
        if not self._initialised:
            return self._acquire(t_ns, fix, dt, speed, yaw_rate)
        if dt < 0.0:  # a frame older than the last one: its measurements would be fused out of order
            logger.warning("CSS frame %d at t=%d ns is older than the previous one; not fused", index, t_ns)
            return _STATE, False, False
        if dt > 0.0:
            self._predict(dt)
            if self._acquisition is not None:  # re-acquiring: the filter's own yaw rate gives the turn
                self._acquisition.yaw_since_anchor += float(self._ekf.x[IYAW, 0]) * dt
        used, rejected = self._update(t_ns, fix, speed, yaw_rate)
        return _STATE, used, rejected

    # -- acquisition -------------------------------------------------------------------------------

    def _acquire(
        self, t_ns: int, fix: GpsMeasurement | None, dt: float, speed: float, yaw_rate: float
    ) -> tuple[int, bool, bool]:
        """Before the heading is known: anchor at a fix, wait for a displacement, or dead-reckon."""
        acq = self._acquisition
        if acq is not None and math.isfinite(yaw_rate) and dt > 0.0:
            acq.yaw_since_anchor += yaw_rate * dt
        if fix is not None:
            standing = math.isfinite(speed) and speed < self.config.standing_speed
            if acq is None or standing:
                self._acquisition = _Acquisition(fix.x, fix.y, fix.t_ns)
            else:
                dist = math.hypot(fix.x - acq.anchor_x, fix.y - acq.anchor_y)
                if dist >= self.config.init_displacement_m:
                    self._start_from_gps(fix, acq, speed, yaw_rate, keep_dynamics=False)
                    return _STATE, True, False
            return _UNKNOWN_AT_FIX, True, False
        waited = (t_ns - (self._first_t_ns or t_ns)) * 1e-9
        if (
            math.isfinite(speed)
            and self._last_fix_t_ns is None
            and waited >= self.config.dead_reckoning_after_s
        ):
            self._start_relative(speed, yaw_rate)
            return _STATE, False, False
        return _UNKNOWN, False, False

    def _start_from_gps(
        self, fix: GpsMeasurement, acq: _Acquisition, speed: float, yaw_rate: float, keep_dynamics: bool
    ) -> None:
        """Initialise (or re-acquire) the pose at ``fix`` from the chord ``acq`` anchor -> fix."""
        sigma = self._gps_sigma(fix)
        dx, dy = fix.x - acq.anchor_x, fix.y - acq.anchor_y
        dist = math.hypot(dx, dy)
        elapsed = max((fix.t_ns - acq.anchor_t_ns) * 1e-9, 1e-3)
        turned = acq.yaw_since_anchor
        heading = wrap_angle(math.atan2(dy, dx) + 0.5 * turned)  # h = atan2(dy, dx) + turned / 2
        heading_var = 2.0 * (sigma / dist) ** 2 + (0.25 * turned) ** 2  # chord noise + turn-model error
        ekf = self._ekf
        if keep_dynamics:  # dead reckoning or a diverged pose -> GPS: keep the dynamics, replace the pose
            ekf.x[IX, 0], ekf.x[IY, 0], ekf.x[IHEAD, 0] = fix.x, fix.y, heading
            dynamics = ekf.P[3:, 3:].copy()
            ekf.P = np.zeros((_DIM_X, _DIM_X))
            ekf.P[:3, :3] = np.diag([sigma**2, sigma**2, heading_var])
            ekf.P[3:, 3:] = dynamics
            self._stats.resets += 1
            logger.info("CSS pose re-acquired from GPS at t=%d ns", fix.t_ns)
        else:
            v = speed if math.isfinite(speed) else dist / elapsed
            w = yaw_rate if math.isfinite(yaw_rate) else turned / elapsed
            ekf.x = np.array([[fix.x], [fix.y], [heading], [v], [0.0], [w]])
            var_v = self.config.can_speed_sigma**2 if math.isfinite(speed) else (2.0 * sigma / elapsed) ** 2
            var_w = math.radians(self.config.can_yaw_rate_sigma_deg) ** 2 if math.isfinite(yaw_rate) else 0.1
            ekf.P = np.diag([sigma**2, sigma**2, heading_var, var_v, 1.0, var_w])
            self._stats.fixes_used += 1
        self._initialised, self._relative = True, False
        self._acquisition = None
        self._rejections_in_row = 0

    def _start_relative(self, speed: float, yaw_rate: float) -> None:
        """Dead reckoning from CAN alone: a relative frame (x = y = heading = 0 at the start)."""
        w = yaw_rate if math.isfinite(yaw_rate) else 0.0
        self._ekf.x = np.array([[0.0], [0.0], [0.0], [speed], [0.0], [w]])
        self._ekf.P = np.diag([0.0, 0.0, 0.0, self.config.can_speed_sigma**2, 1.0, 0.01])
        self._initialised, self._relative = True, True
        logger.info("no GPS fix: CSS dead-reckons from CAN in a relative frame (lat/lon NaN)")

    # -- predict and update ------------------------------------------------------------------------

    def _predict(self, dt: float) -> None:
        """x = f(x, dt); P = F P F' + Q, in sub-steps of at most ``max_predict_step_s``."""
        ekf = self._ekf
        n = max(1, math.ceil(dt / self.config.max_predict_step_s))
        h = dt / n
        ekf.dt = h
        for _ in range(n):
            ekf.F = ctra_jacobian(ekf.x, h)  # F = df/dx at x
            ekf.Q = ctra_process_noise(float(ekf.x[IHEAD, 0]), h, self.config)
            ekf.predict()  # x = f(x); P = F P F' + Q
            if ekf.x[ISPEED, 0] < 0.0:  # the contract's speed is >= 0: a car braking to rest stops there
                ekf.x[ISPEED, 0] = 0.0
                ekf.x[IACCEL, 0] = max(float(ekf.x[IACCEL, 0]), 0.0)

    def _update(
        self, t_ns: int, fix: GpsMeasurement | None, speed: float, yaw_rate: float
    ) -> tuple[bool, bool]:
        """Gate the fix, then fuse the accepted measurements in one stacked EKF update."""
        ekf = self._ekf
        gps_used = gps_rejected = False
        gps: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None  # H, h(x), R of an accepted fix
        z: list[float] = []  # the measurements, in the order of H's rows
        if fix is not None and not self._relative:
            H_g, hx_g, R_g = self._gps_model(fix, t_ns)
            y0, y1 = fix.x - hx_g[0], fix.y - hx_g[1]  # y = z - h(x)
            S_g = H_g @ ekf.P @ H_g.T + R_g  # S = H P H' + R
            a, b, d = float(S_g[0, 0]), float(S_g[0, 1]), float(S_g[1, 1])
            d2 = (d * y0 * y0 - 2.0 * b * y0 * y1 + a * y1 * y1) / (a * d - b * b)  # d^2 = y' S^-1 y
            if d2 <= self.config.gps_gate:
                gps = H_g, hx_g, R_g
                z += (fix.x, fix.y)
                gps_used = True
                self._rejections_in_row = 0
                self._acquisition = None  # a fix agrees with the filter again: no re-acquisition
                self._stats.fixes_used += 1
            else:
                gps_rejected = True
                self._stats.fixes_rejected += 1
                self._rejections_in_row += 1
                logger.debug("GPS fix at t=%d ns gated: d^2=%.1f", fix.t_ns, d2)
        elif fix is not None and self._acquisition is None:  # first fix after dead reckoning: anchor
            self._acquisition = _Acquisition(fix.x, fix.y, fix.t_ns)
        fuse_speed, fuse_yaw = math.isfinite(speed), math.isfinite(yaw_rate)
        self._stats.can_speed_used += fuse_speed
        self._stats.can_yaw_rate_used += fuse_yaw
        rows = (2 if gps is not None else 0) + fuse_speed + fuse_yaw
        if rows:
            # Stacked rows: GPS first (its 2x2 R block), then CAN speed and yaw rate (h(x) = that state).
            H = np.zeros((rows, _DIM_X))
            R = np.zeros((rows, rows))
            hx: list[float] = []
            if gps is not None:
                H[:2], R[:2, :2] = gps[0], gps[2]  # R = diag(R_gps, r_speed, r_yaw)
                hx += gps[1].tolist()
            state = ekf.x[:, 0].tolist()
            for fused, value, column, variance in (
                (fuse_speed, speed, ISPEED, self._speed_variance),
                (fuse_yaw, yaw_rate, IYAW, self._yaw_rate_variance),
            ):
                if fused:
                    row = len(z)
                    H[row, column] = 1.0
                    R[row, row] = variance
                    z.append(value)
                    hx.append(state[column])
            # K = P H' S^-1; x = x + K (z - h(x)); P = (I - K H) P (I - K H)' + K R K'
            ekf.update_linearised(np.array(z).reshape(-1, 1), H, np.array(hx).reshape(-1, 1), R)
            ekf.x[IHEAD, 0] = wrap_angle(float(ekf.x[IHEAD, 0]))  # keep the state's heading in (-pi, pi]
        self._check_lockout(fix)
        return gps_used, gps_rejected

    def _check_lockout(self, fix: GpsMeasurement | None) -> None:
        """Too many rejections in a row, or a pending re-acquisition: restart the pose from GPS."""
        if fix is not None and self._rejections_in_row >= self.config.max_consecutive_rejections:
            logger.warning("CSS rejected %d fixes in a row; re-acquiring the pose", self._rejections_in_row)
            self._acquisition = _Acquisition(fix.x, fix.y, fix.t_ns)
            self._rejections_in_row = 0
        acq = self._acquisition
        if acq is None or fix is None or fix.t_ns == acq.anchor_t_ns:
            return
        if math.hypot(fix.x - acq.anchor_x, fix.y - acq.anchor_y) >= self.config.init_displacement_m:
            self._start_from_gps(fix, acq, math.nan, math.nan, keep_dynamics=True)

    def _gps_model(self, fix: GpsMeasurement, t_ns: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """H, h(x), R of a fix taken ``tau`` s before the frame: h(x) = p - v tau [cos h, sin h]."""
        x = self._ekf.x
        tau = min(max((t_ns - fix.t_ns) * 1e-9, 0.0), 1.0)
        h, v = float(x[IHEAD, 0]), float(x[ISPEED, 0])
        c, s = math.cos(h), math.sin(h)
        H = np.zeros((2, _DIM_X))
        H[0, IX] = H[1, IY] = 1.0
        H[0, IHEAD], H[0, ISPEED] = v * tau * s, -tau * c  # dh0/dh = v tau sin h, dh0/dv = -tau cos h
        H[1, IHEAD], H[1, ISPEED] = -v * tau * c, -tau * s  # dh1/dh = -v tau cos h, dh1/dv = -tau sin h
        hx = np.array([float(x[IX, 0]) - v * tau * c, float(x[IY, 0]) - v * tau * s])
        return H, hx, self._gps_covariance(fix)

    def _gps_covariance(self, fix: GpsMeasurement) -> np.ndarray:
        """R from the fix's covariance when it is finite and positive definite, else sigma^2 I."""
        return _fix_covariance(fix.covariance, self.config.gps_sigma_m)

    def _gps_sigma(self, fix: GpsMeasurement) -> float:
        return math.sqrt(0.5 * float(np.trace(self._gps_covariance(fix))))

    # -- inputs and outputs ------------------------------------------------------------------------

    def _fresh_can(
        self, speed: float, speed_age: float, yaw_rate: float, yaw_age: float, dt: float
    ) -> tuple[float, float]:
        """CAN speed (m/s) and yaw rate (rad/s) when received since the last frame, else NaN."""
        limit = self.config.can_max_age_s if dt <= 0.0 else min(self.config.can_max_age_s, dt)
        fresh_speed = speed if math.isfinite(speed) and speed_age <= limit else math.nan
        fresh_yaw = yaw_rate if math.isfinite(yaw_rate) and yaw_age <= limit else math.nan
        return fresh_speed, math.radians(fresh_yaw)

    def _count_gap(self, fix: GpsMeasurement | None) -> None:
        if fix is None:
            return
        if self._last_fix_t_ns is not None and self._initialised:
            gap = (fix.t_ns - self._last_fix_t_ns) * 1e-9
            self._stats.longest_gps_gap_s = max(self._stats.longest_gps_gap_s, gap)
            if gap > self.config.dropout_s:
                self._stats.dropouts += 1
        self._last_fix_t_ns = fix.t_ns

    def _state(self, t_ns: int, gps_used: bool, gps_rejected: bool) -> CssState:
        x = self._ekf.x[:, 0].tolist()
        variances = dict(zip(STATE_NAMES, self._ekf.P.diagonal().tolist(), strict=True))
        lat = lon = math.nan
        if self.projection is not None and not self._relative:
            lat, lon = self.projection.point_to_geodetic(x[IX], x[IY])
        return CssState(
            t_ns=t_ns,
            x=x[IX],
            y=x[IY],
            lat=lat,
            lon=lon,
            heading=x[IHEAD],
            speed=x[ISPEED],
            accel=x[IACCEL],
            yaw_rate=x[IYAW],
            variances=variances,
            gps_used=gps_used,
            gps_rejected=gps_rejected,
            initialised=True,
        )

    def _unknown_state(self, t_ns: int, fix: GpsMeasurement | None) -> CssState:
        """Before initialisation: the raw fix's position if any, everything else NaN, variances inf."""
        nan = math.nan
        variances = dict.fromkeys(STATE_NAMES, math.inf)
        if fix is None:
            return CssState(t_ns, nan, nan, nan, nan, nan, nan, nan, nan, variances, initialised=False)
        sigma2 = self._gps_sigma(fix) ** 2
        variances["x"] = variances["y"] = sigma2
        return CssState(
            t_ns,
            fix.x,
            fix.y,
            fix.lat,
            fix.lon,
            nan,
            nan,
            nan,
            nan,
            variances,
            gps_used=True,
            initialised=False,
        )


__all__ = ["STATE_NAMES", "CssConfig", "CssFilter", "CssStats", "CtraEkf", "ctra_transition", "wrap_angle"]
