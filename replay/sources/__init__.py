"""Reading drives: a bare MCAP file, a rosbag2 directory (MCAP or sqlite3 storage) or a ROS 1 bag.

:func:`open_drive` finds the topics of each role by message type (the registry,
:mod:`replay.sources.registry`) and :meth:`Drive.records` yields :mod:`replay.records` values in
time order, on the drive's clock (:mod:`replay.sources.timeline`). The package, one module per
step:

==================  ================================================================================
``drive``           :class:`Drive`: container -> decoders -> time rules, warnings and read report
``registry``        message type -> (roles, decoder, record type); the rule for choosing topics
``decode``          the decoders (CAN and IMU in numpy batches, fixes and images per message)
``cdr``             fast paths for CDR and ROS 1 bytes; ``can_wire``: the CAN frame wire formats
``timeline``        :class:`TimelineConfig` and the time rules (stamps, gaps, islands, late records)
``blocks``          what containers yield (windows of messages) and the merge of their blocks
``mcap``            bare MCAP: indexed chunk reader and linear scan (``mcap_records``: the layouts)
``rosbag2``         rosbag2 directories: metadata, MCAP and sqlite3 storage, per-message/file zstd
``ros1``            ROS 1 bags (format 2.0): chunks and index data, bz2/lz4 (``ros1_records``)
``compression``     zstd / lz4 / bz2 with their real errors, bounded
``typestore``       rosbags (version-checked): typestores and the generic deserializer
==================  ================================================================================
"""

from replay.records import CameraImage, GpsFix
from replay.sources.decode import fix_from_bytes, image_from_bytes
from replay.sources.drive import CAN_BATCH_FRAMES, Drive, open_drive
from replay.sources.names import (
    CAN_FD_TYPE,
    CAN_TYPE,
    COMPRESSED_IMAGE_TYPE,
    GPS_TYPE,
    IMAGE_TYPE,
    IMU_TYPE,
    STRING_TYPE,
    camera_name,
)
from replay.sources.registry import MESSAGE_KINDS, ROLES, role_types
from replay.sources.timeline import TimelineConfig
from replay.sources.typestore import typestore_for

__all__ = [
    "CAN_BATCH_FRAMES",
    "CAN_FD_TYPE",
    "CAN_TYPE",
    "COMPRESSED_IMAGE_TYPE",
    "GPS_TYPE",
    "IMAGE_TYPE",
    "IMU_TYPE",
    "MESSAGE_KINDS",
    "ROLES",
    "STRING_TYPE",
    "Drive",
    "TimelineConfig",
    "camera_name",
    "open_drive",
    "role_types",
    "typestore_for",
]


def _fast_navsatfix(raw: bytes, topic: str, log_time: int) -> GpsFix | None:
    """The NavSatFix fast path on one ROS 2 message (for the equivalence tests, under its old name)."""
    return fix_from_bytes(raw, topic, log_time, 2)


def _fast_compressed_image(raw: bytes, topic: str, log_time: int) -> CameraImage | None:
    """The CompressedImage fast path on one ROS 2 message (as :func:`_fast_navsatfix`)."""
    return image_from_bytes(raw, topic, log_time, 2)
