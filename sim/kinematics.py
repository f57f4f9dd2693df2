"""The ego's true motion, from SUMO's trace: a smooth heading, yaw rate, accelerations, steering.

SUMO moves a vehicle along lane polylines, so its heading jumps at every polyline corner and at the
start and end of a lane change. A real car's heading is continuous: we smooth it with a Gaussian of
``HEADING_SMOOTHING_S`` before differentiating. Steering follows from the kinematic bicycle model
(front-wheel angle delta = atan(wheelbase * curvature), steering-wheel angle = ratio * delta).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.ndimage import gaussian_filter1d

from sim.run import STEP_S, EgoTrace

WHEELBASE_M = 2.8
STEERING_RATIO = 15.0
MAX_ROAD_WHEEL_DEG = 35.0
HEADING_SMOOTHING_S = 0.5
ACCEL_SMOOTHING_S = 0.3
#: Below this speed the curvature yaw_rate / speed is meaningless; steering holds its last value.
STEERING_MIN_SPEED = 1.0


@dataclass(frozen=True)
class Kinematics:
    """True ego state at the simulation steps (arrays of length T), in the contract's units/signs."""

    t_s: np.ndarray  # simulation time
    x: np.ndarray  # net x of the vehicle's centre (m)
    y: np.ndarray  # net y
    heading_rad: np.ndarray  # counter-clockwise from east (x axis), unwrapped
    speed: np.ndarray  # m/s >= 0
    yaw_rate_dps: np.ndarray  # deg/s, positive left
    long_accel: np.ndarray  # m/s^2, positive forward
    lat_accel: np.ndarray  # m/s^2, positive left (v * yaw rate)
    steering_wheel_deg: np.ndarray  # deg, positive left
    steering_rate_dps: np.ndarray
    left_signal: np.ndarray  # bool, SUMO signal bit 1
    right_signal: np.ndarray  # bool, SUMO signal bit 0


def kinematics_from_trace(trace: EgoTrace, vehicle_length_m: float = 4.9) -> Kinematics:
    """Derive the continuous vehicle state from one ego's FCD."""
    # SUMO angle is clockwise from north in degrees; the contract's heading is CCW from east.
    raw_heading = np.unwrap(np.radians(90.0 - trace.angle_deg))
    heading = gaussian_filter1d(raw_heading, HEADING_SMOOTHING_S / STEP_S, mode="nearest")
    yaw_rate = np.gradient(heading, trace.t_s)
    speed = np.maximum(trace.speed, 0.0)
    long_accel = gaussian_filter1d(trace.accel, ACCEL_SMOOTHING_S / STEP_S, mode="nearest")
    # SUMO's x, y is the front bumper; the reference point (GPS antenna, IMU) is mid-vehicle.
    x = trace.x - 0.5 * vehicle_length_m * np.cos(heading)
    y = trace.y - 0.5 * vehicle_length_m * np.sin(heading)
    steering = steering_wheel_deg(speed, yaw_rate)
    return Kinematics(
        t_s=trace.t_s,
        x=x,
        y=y,
        heading_rad=heading,
        speed=speed,
        yaw_rate_dps=np.degrees(yaw_rate),
        long_accel=long_accel,
        lat_accel=speed * yaw_rate,  # a_y = v * psi_dot (steady-state, no side slip)
        steering_wheel_deg=steering,
        steering_rate_dps=np.gradient(steering, trace.t_s),
        left_signal=(trace.signals & 0b10) != 0,
        right_signal=(trace.signals & 0b01) != 0,
    )


def steering_wheel_deg(
    speed: np.ndarray, yaw_rate: np.ndarray, wheelbase_m: float = WHEELBASE_M, ratio: float = STEERING_RATIO
) -> np.ndarray:
    """Bicycle model: kappa = psi_dot / v, delta = atan(L kappa), wheel = ratio * delta (yaw rate rad/s)."""
    moving = speed >= STEERING_MIN_SPEED
    curvature = np.zeros_like(speed)
    curvature[moving] = yaw_rate[moving] / speed[moving]  # kappa = psi_dot / v
    # At standstill the wheel stays where it was: carry the last moving value forward.
    idx = np.where(moving, np.arange(len(speed)), 0)
    np.maximum.accumulate(idx, out=idx)
    curvature = curvature[idx]
    road_wheel = np.clip(
        np.degrees(np.arctan(wheelbase_m * curvature)), -MAX_ROAD_WHEEL_DEG, MAX_ROAD_WHEEL_DEG
    )
    return ratio * road_wheel
