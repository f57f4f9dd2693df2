"""Records the drive reader yields, one per message, in time order.

Every timestamp is an ``int`` of nanoseconds since the Unix epoch: the message's header stamp when
non-zero, else the container's log time (the contract's clock); a stamp further than
``TimelineConfig.max_stamp_skew_s`` (60 s) from its log time is not trusted and the log time is
used (:mod:`replay.sources.timeline`). Image bytes are passed through untouched (never decoded or
copied into numpy) so a camera stream costs almost nothing to read.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


class _Record:
    """Pickled as its fields, rebuilt by its constructor: for images 13 times cheaper to unpickle
    than a slotted dataclass's own ``__setstate__`` (the child process of :mod:`replay.ahead`
    sends every fix, image and string of the drive)."""

    __slots__ = ()

    def __reduce__(self) -> tuple[type, tuple[object, ...]]:
        fields: tuple[str, ...] = type(self).__slots__  # the dataclass's own: its fields, in order
        return type(self), tuple(getattr(self, name) for name in fields)


@dataclass(frozen=True, slots=True)
class GpsFix(_Record):
    """A ``sensor_msgs/msg/NavSatFix``."""

    t_ns: int
    topic: str
    lat: float
    lon: float
    alt: float
    #: NavSatStatus.status: < 0 means no fix.
    status: int
    #: Row-major 3x3 ENU covariance in m^2, or None when position_covariance_type is 0 (unknown).
    covariance: tuple[float, ...] | None


@dataclass(frozen=True, slots=True)
class CanBatch:
    """Consecutive raw CAN frames of one topic, as arrays (decoded in bulk).

    ``dlc`` is the payload length in bytes (0..8 for classic CAN, 0..64 for CAN FD); ``data`` is
    (N, W) uint8 with W = 8 (classic ``can_msgs/msg/Frame``) or 64 (CAN FD,
    ``ros2_socketcan_msgs/msg/FdFrame``), zero-padded past ``dlc``; one topic gives one width.
    Remote (RTR) and error frames are carried with their flags set, so the decoder can skip and
    count them (CAN FD has no remote frames: ``is_rtr`` is all False). Ordering across batches and
    other records is by ``t_ns[0]``; within a batch the times are non-decreasing, and no two
    consecutive frames are further apart than the reader's gap threshold (a gap cuts the batch).
    """

    topic: str
    t_ns: np.ndarray  # (N,) int64
    can_id: np.ndarray  # (N,) uint32
    is_extended: np.ndarray  # (N,) bool
    dlc: np.ndarray  # (N,) uint8, payload bytes
    data: np.ndarray  # (N, 8) or (N, 64) uint8
    is_rtr: np.ndarray  # (N,) bool: remote request, carries no data
    is_error: np.ndarray  # (N,) bool: bus error frame, carries no signal

    @property
    def is_fd(self) -> bool:
        return self.data.shape[1] > 8


@dataclass(frozen=True, slots=True)
class CameraImage(_Record):
    """A ``sensor_msgs/msg/CompressedImage`` (``format`` e.g. "jpeg") or raw ``sensor_msgs/msg/Image``."""

    t_ns: int
    topic: str
    camera: str  # name derived from the topic, e.g. /camera/front/image/compressed -> "front"
    data: bytes
    format: str  # CompressedImage.format, or the Image encoding (rgb8, bgr8, mono8, ...)
    width: int = 0  # 0 for compressed images
    height: int = 0
    step: int = 0


@dataclass(frozen=True, slots=True)
class TextMessage(_Record):
    """A ``std_msgs/msg/String`` on an ECS or TCS topic."""

    t_ns: int
    topic: str
    role: str  # "ecs" or "tcs"
    text: str


@dataclass(frozen=True, slots=True)
class SignalSamples:
    """Samples of canonical signals that need no DBC (e.g. from a ``sensor_msgs/msg/Imu``).

    ``values`` maps a canonical signal name (:data:`estimator.observation.CANONICAL_SIGNALS`, in its
    canonical unit and sign) to a float64 array aligned with ``t_ns``. The aligner merges these like
    decoded CAN series; a signal the CAN signal map provides is taken from CAN, not from here.
    ``t_ns`` (N,) int64 is non-decreasing; ordering across records is by ``t_ns[0]``. From an IMU
    (``source="imu"``): ``yaw_rate`` (deg/s, positive left: angular_velocity.z), ``long_accel`` and
    ``lat_accel`` (m/s^2: linear_acceleration.x and .y, REP-103 body frame, gravity not removed
    from z, which is not used).
    """

    topic: str
    source: str  # the role that produced it, e.g. "imu"
    t_ns: np.ndarray  # (N,) int64
    values: dict[str, np.ndarray]


@dataclass(frozen=True, slots=True)
class Gap:
    """No record of any stream between ``start_ns`` and ``end_ns``: the drive's data stops here.

    The reader yields one where every stream falls silent for longer than its gap threshold; the
    aligner ends the current segment at ``start_ns`` (no synthetic frames across the gap) and the
    estimator restarts at the first record after it (``end_ns``).
    """

    start_ns: int
    end_ns: int

    @property
    def t_ns(self) -> int:
        return self.start_ns


DriveRecord = GpsFix | CanBatch | CameraImage | TextMessage | SignalSamples | Gap
