"""rosbags, the one way in: its version checked at import, typestores, the generic deserializer.

The containers are read by this package's own modules (:mod:`~replay.sources.mcap`,
:mod:`~replay.sources.ros1`, :mod:`~replay.sources.rosbag2`); rosbags serves the message types
(``rosbags.typesys``), the generic (de)serializer for messages the fast paths leave, and the
writers used by :class:`replay.drive_writer.DriveWriter`: public APIs only. They are the ones of
the versions in :data:`ROSBAGS_VERSIONS`; any other version is refused here, at import, with a
message saying which versions work, rather than failing somewhere in the middle of a drive.
"""

from __future__ import annotations

import struct
from functools import cache
from importlib.metadata import PackageNotFoundError, version
from typing import Any

from replay.sources.can_wire import (
    CAN_FD_FRAME_MSG,
    CAN_FD_FRAME_MSG_ROS1,
    CAN_FD_TYPE,
    CAN_FRAME_MSG,
    CAN_TYPE,
)

#: rosbags versions whose public API this package uses: [lowest, first refused).
ROSBAGS_VERSIONS = ((0, 10), (0, 12))


def _check_rosbags_version() -> str:
    try:
        found = version("rosbags")
    except PackageNotFoundError as err:  # pragma: no cover - a declared dependency
        raise ImportError("replay needs rosbags: pip install 'rosbags>=0.10,<0.12'") from err
    parts = tuple(int(p) for p in found.split(".")[:2] if p.isdigit())
    low, high = ROSBAGS_VERSIONS
    if not low <= parts < high:
        raise ImportError(
            f"replay needs rosbags >= {low[0]}.{low[1]} and < {high[0]}.{high[1]}, found {found}: "
            f"pip install 'rosbags>={low[0]}.{low[1]},<{high[0]}.{high[1]}'"
        )
    return found


ROSBAGS_VERSION = _check_rosbags_version()

from rosbags.serde import SerdeError  # noqa: E402  (after the version check, on purpose)
from rosbags.typesys import Stores, get_types_from_msg, get_typestore  # noqa: E402

#: What rosbags' deserializer raises on bytes that are not the message they claim to be.
DESERIALIZE_ERRORS: tuple[type[BaseException], ...] = (
    SerdeError,
    ValueError,
    IndexError,
    KeyError,
    struct.error,
    AssertionError,
)


@cache
def typestore_for(ros_version: int) -> Any:
    """A rosbags typestore for ROS 1 (Noetic) or ROS 2 (Humble) with the CAN frame types registered.

    Cached: the stores are read-only after registration and building one costs milliseconds.
    """
    store = get_typestore(Stores.ROS1_NOETIC if ros_version == 1 else Stores.ROS2_HUMBLE)
    fd_definition = CAN_FD_FRAME_MSG_ROS1 if ros_version == 1 else CAN_FD_FRAME_MSG
    store.register(get_types_from_msg(CAN_FRAME_MSG, CAN_TYPE))
    store.register(get_types_from_msg(fd_definition, CAN_FD_TYPE))
    return store


def deserialize(raw: bytes, msgtype: str, ros_version: int) -> Any:
    """rosbags' generic deserializer; any failure is a ValueError naming the cause."""
    store = typestore_for(ros_version)
    try:
        if ros_version == 1:
            return store.deserialize_ros1(raw, msgtype)
        return store.deserialize_cdr(raw, msgtype)
    except DESERIALIZE_ERRORS as err:
        raise ValueError(str(err) or type(err).__name__) from err
