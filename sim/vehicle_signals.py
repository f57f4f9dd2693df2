"""A simulated vehicle's CAN bus for one drive: sensor samples at realistic rates, with noise.

Two vehicles (:data:`VEHICLES`): the project's reference vehicle (``replay/data/reference_vehicle.dbc``,
the replay's default) and "vehicle B" (``sim/data/vehicle_b.dbc`` with its signal map
``vehicle_b.signals.toml``): other CAN IDs, units (mph, rad/s, g, rad, pedal %) and signs (yaw rate,
lateral acceleration and steering positive to the RIGHT), and another chassis (wheelbase, steering
ratio), so that models are trained and tested on more than one car.

Each DBC message is sent at its own rate with a little timing jitter; the values are the true
kinematics (:mod:`sim.kinematics`) interpolated to the frame times plus sensor noise. Brake pressure
and throttle come from the longitudinal acceleration SUMO applied, after adding back the driving
resistance a real engine has to overcome (rolling + aerodynamic drag).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import cantools
import numpy as np

from sim.can_encoding import EncodedFrames, encode_message
from sim.kinematics import STEERING_RATIO, WHEELBASE_M, Kinematics, steering_wheel_deg

SIM_DATA = Path(__file__).resolve().parent / "data"
REPLAY_DATA = Path(__file__).resolve().parent.parent / "replay" / "data"

#: Message -> send rate (Hz), as on a typical passenger car's chassis CAN.
MESSAGE_RATES_HZ: dict[str, float] = {
    "ENGINE_DATA": 50.0,
    "YAW_RATE_SENSOR": 100.0,
    "ACCEL_SENSOR": 100.0,
    "STEERING_SENSORS": 100.0,
    "PEDALS": 50.0,
    "SCM_FEEDBACK": 10.0,
}

ROLLING_RESISTANCE = 0.12  # m/s^2: c_r * g with c_r ~ 0.012
AERO_DRAG_PER_V2 = 0.0004  # m/s^2 per (m/s)^2: 0.5 rho Cd A / m for a mid-size sedan
FULL_THROTTLE_ACCEL = 3.0  # m/s^2 of net propulsive acceleration at 100 % throttle
FULL_BRAKE_DECEL = 9.0  # m/s^2 at 100 bar
HOLD_BRAKE_BAR = 25.0  # the driver holds the car at standstill
COAST_DEADBAND = 0.15  # m/s^2: neither pedal when the required acceleration is this small


@dataclass(frozen=True)
class SensorNoise:
    """Standard deviations of the white sensor noise (and the yaw-rate sensor's constant bias)."""

    speed_kph: float = 0.15
    yaw_rate_dps: float = 0.15
    yaw_rate_bias_dps: float = 0.1
    accel: float = 0.05
    steering_deg: float = 0.3
    brake_bar: float = 0.3


def pedals(speed: np.ndarray, long_accel: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(brake pressure in bar, throttle in %) that produce *long_accel* at *speed*."""
    required = long_accel + ROLLING_RESISTANCE * (speed > 0.1) + AERO_DRAG_PER_V2 * speed**2
    throttle = np.where(
        required > COAST_DEADBAND, np.clip(100.0 * required / FULL_THROTTLE_ACCEL, 0, 100), 0.0
    )
    brake = np.where(required < -COAST_DEADBAND, np.clip(-100.0 * required / FULL_BRAKE_DECEL, 0, 100), 0.0)
    brake = np.where(speed < 0.1, np.maximum(brake, HOLD_BRAKE_BAR), brake)
    return brake, throttle


def engine_rpm(speed: np.ndarray) -> np.ndarray:
    """A six-speed automatic: shift at fixed speeds, idle at 750 rpm."""
    shift_speeds = np.array([0.0, 5.0, 10.0, 15.0, 21.0, 27.0])  # m/s at which each gear engages
    overall_ratio = np.array([14.0, 8.4, 5.6, 4.3, 3.4, 2.7])  # gearbox * final drive
    gear = np.searchsorted(shift_speeds, speed, side="right") - 1
    wheel_rpm = speed / (2 * np.pi * 0.32) * 60.0
    return np.clip(np.maximum(750.0, wheel_rpm * overall_ratio[gear]), 0, 8000)


def frame_times(t0_ns: int, t1_ns: int, rate_hz: float, rng: np.random.Generator) -> np.ndarray:
    """Nominal periodic send times in [t0, t1] with +-0.3 ms jitter, kept strictly increasing."""
    period_ns = round(1e9 / rate_hz)
    nominal = np.arange(t0_ns + int(rng.integers(0, period_ns)), t1_ns, period_ns, dtype=np.int64)
    jitter = rng.integers(-300_000, 300_001, size=len(nominal))
    return np.clip(nominal + jitter, t0_ns, t1_ns)


@dataclass(frozen=True)
class VehicleProfile:
    """A simulated car: its DBC and signal map, its chassis, and how its CAN bus is encoded."""

    name: str
    dbc_path: Path
    signals_path: Path
    wheelbase_m: float
    steering_ratio: float
    encode: Callable[..., list[EncodedFrames]]


def can_frames(
    kin: Kinematics,
    t_base_ns: int,
    db: cantools.database.can.Database,
    rng: np.random.Generator,
    noise: SensorNoise | None = None,
    vehicle: str = "reference",
) -> list[EncodedFrames]:
    """Encode the whole drive's CAN traffic of *vehicle*, one :class:`EncodedFrames` per message id."""
    return VEHICLES[vehicle].encode(kin, t_base_ns, db, rng, noise or SensorNoise())


def _reference_frames(
    kin: Kinematics,
    t_base_ns: int,
    db: cantools.database.can.Database,
    rng: np.random.Generator,
    noise: SensorNoise,
) -> list[EncodedFrames]:
    """The reference vehicle (its DBC: replay/data/reference_vehicle.dbc)."""
    t_ns_truth = t_base_ns + np.round(kin.t_s * 1e9).astype(np.int64)
    t0, t1 = int(t_ns_truth[0]), int(t_ns_truth[-1])
    brake_true, throttle_true = pedals(kin.speed, kin.long_accel)
    yaw_bias = rng.normal(0.0, noise.yaw_rate_bias_dps)

    def at(t: np.ndarray, series: np.ndarray) -> np.ndarray:
        return np.interp(t, t_ns_truth, series)

    def white(t: np.ndarray, sigma: float) -> np.ndarray:
        return rng.normal(0.0, sigma, size=len(t))

    out = []
    for name, rate in MESSAGE_RATES_HZ.items():
        t = frame_times(t0, t1, rate, rng)
        if name == "ENGINE_DATA":
            speed = at(t, kin.speed)
            values = {
                "XMISSION_SPEED": np.maximum(speed * 3.6 + white(t, noise.speed_kph) * (speed > 0.05), 0),
                "ENGINE_RPM": engine_rpm(speed) + white(t, 15.0),
            }
        elif name == "YAW_RATE_SENSOR":
            values = {"YAW_RATE": at(t, kin.yaw_rate_dps) + yaw_bias + white(t, noise.yaw_rate_dps)}
        elif name == "ACCEL_SENSOR":
            values = {
                "LAT_ACCEL": at(t, kin.lat_accel) + white(t, noise.accel),
                "LONG_ACCEL": at(t, kin.long_accel) + white(t, noise.accel),
            }
        elif name == "STEERING_SENSORS":
            values = {
                "STEER_ANGLE": at(t, kin.steering_wheel_deg) + white(t, noise.steering_deg),
                "STEER_ANGLE_RATE": at(t, kin.steering_rate_dps),
            }
        elif name == "PEDALS":
            brake = at(t, brake_true)
            values = {
                "BRAKE_PRESSURE": np.maximum(brake + white(t, noise.brake_bar) * (brake > 0), 0),
                "THROTTLE_POS": at(t, throttle_true),
            }
        else:  # SCM_FEEDBACK: the lamp state as the body controller reports it (steady while on)
            idx = np.clip(np.searchsorted(t_ns_truth, t, side="right") - 1, 0, len(t_ns_truth) - 1)
            values = {
                "LEFT_BLINKER": kin.left_signal[idx].astype(float),
                "RIGHT_BLINKER": kin.right_signal[idx].astype(float),
            }
        out.append(encode_message(db, name, t, values))
    return out


#: Vehicle B's messages and their send rates.
VEHICLE_B_RATES_HZ: dict[str, float] = {
    "VEH_SPEED": 50.0,
    "IMU_BODY": 100.0,
    "STEER_COLUMN": 100.0,
    "PEDAL_STATE": 50.0,
    "BODY_LIGHTS": 20.0,
}
VEHICLE_B_WHEELBASE_M = 2.65
VEHICLE_B_STEERING_RATIO = 13.0
_G = 9.80665
_MPH = 0.44704


def _vehicle_b_frames(
    kin: Kinematics,
    t_base_ns: int,
    db: cantools.database.can.Database,
    rng: np.random.Generator,
    noise: SensorNoise,
) -> list[EncodedFrames]:
    """Vehicle B: mph, rad/s clockwise, g positive right, steering rad positive right, pedal %."""
    t_ns_truth = t_base_ns + np.round(kin.t_s * 1e9).astype(np.int64)
    t0, t1 = int(t_ns_truth[0]), int(t_ns_truth[-1])
    brake_true, throttle_true = pedals(kin.speed, kin.long_accel)
    yaw_bias = rng.normal(0.0, noise.yaw_rate_bias_dps)
    steering = steering_wheel_deg(kin.speed, np.radians(kin.yaw_rate_dps), VEHICLE_B_WHEELBASE_M,
                                  VEHICLE_B_STEERING_RATIO)

    def at(t: np.ndarray, series: np.ndarray) -> np.ndarray:
        return np.interp(t, t_ns_truth, series)

    def white(t: np.ndarray, sigma: float) -> np.ndarray:
        return rng.normal(0.0, sigma, size=len(t))

    out = []
    for name, rate in VEHICLE_B_RATES_HZ.items():
        t = frame_times(t0, t1, rate, rng)
        if name == "VEH_SPEED":
            speed = at(t, kin.speed)
            mph = speed / _MPH + white(t, noise.speed_kph / 1.609344) * (speed > 0.05)
            values = {"WHEEL_SPEED_MPH": np.maximum(mph, 0.0), "GEAR_POS": np.full(len(t), 4.0)}
        elif name == "IMU_BODY":
            yaw_dps = at(t, kin.yaw_rate_dps) + yaw_bias + white(t, noise.yaw_rate_dps)
            values = {
                "YAW_RATE_CW": -np.radians(yaw_dps),
                "LAT_ACC_RIGHT": -(at(t, kin.lat_accel) + white(t, noise.accel)) / _G,
                "LONG_ACC": (at(t, kin.long_accel) + white(t, noise.accel)) / _G,
            }
        elif name == "STEER_COLUMN":
            values = {"SWA_RIGHT": -np.radians(at(t, steering) + white(t, noise.steering_deg))}
        elif name == "PEDAL_STATE":
            brake = at(t, brake_true)  # bar of a 100 bar full application = percent of pedal
            values = {
                "BRAKE_PEDAL": np.maximum(brake + white(t, noise.brake_bar) * (brake > 0), 0),
                "ACCEL_PEDAL": at(t, throttle_true),
            }
        else:  # BODY_LIGHTS
            idx = np.clip(np.searchsorted(t_ns_truth, t, side="right") - 1, 0, len(t_ns_truth) - 1)
            values = {
                "TURN_IND_LEFT": kin.left_signal[idx].astype(float),
                "TURN_IND_RIGHT": kin.right_signal[idx].astype(float),
            }
        out.append(encode_message(db, name, t, values, counter_signal="ALIVE"))
    return out


VEHICLES: dict[str, VehicleProfile] = {
    "reference": VehicleProfile("reference", REPLAY_DATA / "reference_vehicle.dbc",
                                REPLAY_DATA / "reference_signals.toml", WHEELBASE_M, STEERING_RATIO,
                                _reference_frames),
    "vehicle_b": VehicleProfile("vehicle_b", SIM_DATA / "vehicle_b.dbc", SIM_DATA / "vehicle_b.signals.toml",
                                VEHICLE_B_WHEELBASE_M, VEHICLE_B_STEERING_RATIO, _vehicle_b_frames),
}  # fmt: skip
