"""Names: the message types a drive's streams are read from, and camera names from topics."""

from __future__ import annotations

from replay.sources.can_wire import CAN_FD_TYPE, CAN_TYPE

GPS_TYPE = "sensor_msgs/msg/NavSatFix"
COMPRESSED_IMAGE_TYPE = "sensor_msgs/msg/CompressedImage"
IMAGE_TYPE = "sensor_msgs/msg/Image"
IMU_TYPE = "sensor_msgs/msg/Imu"
STRING_TYPE = "std_msgs/msg/String"

__all__ = [
    "CAN_FD_TYPE",
    "CAN_TYPE",
    "COMPRESSED_IMAGE_TYPE",
    "GPS_TYPE",
    "IMAGE_TYPE",
    "IMU_TYPE",
    "STRING_TYPE",
    "camera_name",
    "normalize_msgtype",
]

#: Topic segments that name a camera's folder, and suffixes that name the image, not the camera.
_CAMERA_FOLDERS = ("camera", "cameras", "cam")
_IMAGE_SUFFIXES = frozenset({"image", "image_raw", "image_color", "image_rect", "compressed", "raw"})


def camera_name(topic: str) -> str:
    """The camera's name from its topic: /camera/front/image/compressed -> "front".

    The segment after a segment called ``camera``/``cameras``/``cam`` when there is one, else the topic's
    segments without the usual image suffixes, joined with "_" (/front_cam/image_raw -> "front_cam").
    """
    parts = [p for p in topic.split("/") if p]
    for i, part in enumerate(parts[:-1]):
        if part in _CAMERA_FOLDERS:
            return parts[i + 1]
    kept = [p for p in parts if p not in _IMAGE_SUFFIXES]
    return "_".join(kept) if kept else "camera"


def normalize_msgtype(name: str) -> str:
    """A message type in ROS 2 spelling (ROS 1's ``pkg/Name`` -> ``pkg/msg/Name``)."""
    parts = name.split("/")
    if len(parts) == 2:
        return f"{parts[0]}/msg/{parts[1]}"
    return name
