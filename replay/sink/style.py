"""Colours and image encodings of the recording: one colour per maneuver and RC state, everywhere."""

from __future__ import annotations

import functools
from collections.abc import Sequence
from typing import Literal

import numpy as np

from estimator.vocabulary import MANEUVER_COLORS, RC_COLORS

Rgb = tuple[int, int, int]

#: Road colours on the map by OSM ``highway`` type. The map is a muted background (dark, thin) so
#: the track, coloured by the estimate, stands out.
ROAD_COLORS: dict[str, Rgb] = {
    "motorway": (40, 80, 150),
    "motorway_link": (40, 120, 60),
    "trunk": (60, 100, 150),
    "trunk_link": (40, 120, 60),
    "primary": (150, 105, 45),
    "secondary": (130, 120, 70),
    "tertiary": (105, 105, 90),
}
OTHER_ROAD_COLOR: Rgb = (80, 80, 80)
#: Map junctions in colours no maneuver uses (white and pale tones), so they never read as a
#: maneuver on the track.
INTERSECTION_COLORS: dict[str, Rgb] = {
    "urban": (245, 245, 245),
    "interchange": (150, 230, 230),
    "merge": (230, 230, 150),
}
UNKNOWN_COLOR: Rgb = (200, 200, 200)

ColorModel = Literal["RGB", "BGR", "RGBA", "BGRA", "L"]
#: Raw ``sensor_msgs/Image`` encodings -> (rerun color model, channel datatype, channels).
RAW_ENCODINGS: dict[str, tuple[ColorModel, str, int]] = {
    "rgb8": ("RGB", "u8", 3),
    "bgr8": ("BGR", "u8", 3),
    "rgba8": ("RGBA", "u8", 4),
    "bgra8": ("BGRA", "u8", 4),
    "mono8": ("L", "u8", 1),
    "8uc1": ("L", "u8", 1),
    "mono16": ("L", "u16", 1),
    "16uc1": ("L", "u16", 1),
}
COMPRESSED_MEDIA_TYPES: dict[str, str] = {"jpeg": "image/jpeg", "jpg": "image/jpeg", "png": "image/png"}


#: Colours of the attribution's parts (``/explain/<feature>``), one per feature in model order
#: (matplotlib's tab20, whose pairs keep neighbours apart); the hidden-state term is white.
FEATURE_PALETTE: tuple[Rgb, ...] = (
    (31, 119, 180), (255, 127, 14), (44, 160, 44), (214, 39, 40), (148, 103, 189), (140, 86, 75),
    (227, 119, 194), (188, 189, 34), (23, 190, 207), (174, 199, 232), (255, 187, 120), (152, 223, 138),
    (255, 152, 150), (197, 176, 213), (196, 156, 148), (247, 182, 210), (219, 219, 141), (158, 218, 229),
)
HIDDEN_STATE_COLOR: Rgb = (250, 250, 250)


def part_color(index: int, name: str) -> Rgb:
    """The colour of attribution part *name*, the *index*-th of its list."""
    from estimator.attribution import HIDDEN_STATE

    return HIDDEN_STATE_COLOR if name == HIDDEN_STATE else FEATURE_PALETTE[index % len(FEATURE_PALETTE)]


def rgb_array(colors: Sequence[Rgb]) -> np.ndarray:
    return np.asarray(colors, dtype=np.uint8).reshape(-1, 3)


def maneuver_color(name: str) -> Rgb:
    return MANEUVER_COLORS.get(name, UNKNOWN_COLOR)


def rc_color(name: str) -> Rgb:
    return RC_COLORS.get(name, UNKNOWN_COLOR)


@functools.lru_cache(maxsize=256)  # called per image, with the one or two formats a drive has
def compressed_media_type(encoding: str) -> str | None:
    """The media type of a ``CompressedImage.format`` such as ``jpeg`` or ``rgb8; jpeg compressed``."""
    encoding = encoding.strip().lower()
    return next((mt for key, mt in COMPRESSED_MEDIA_TYPES.items() if key in encoding), None)
