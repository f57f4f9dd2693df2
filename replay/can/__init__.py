"""CAN: decoding raw frames into the canonical signals with a DBC file and a signal map.

* :mod:`replay.can.dbc` loads the DBC (strictly, else leniently with repairs, each one a warning);
* :mod:`replay.can.signal_map` loads and validates the signal map (TOML);
* :mod:`replay.can.layout` reads a signal's bits from many payloads at once (numpy);
* :mod:`replay.can.decoder` puts them together: :class:`CanDecoder`, :class:`CanStats`.

The ROS wire format of ``can_msgs/msg/Frame`` (:func:`parse_can_buffer`, ...) is re-exported from
:mod:`replay.can._wire_compat` until it moves to :mod:`replay.sources`.
"""

from replay.can._wire_compat import (
    CAN_CDR_EMPTY_ID,
    CAN_TYPE,
    parse_can_buffer,
    parse_can_frames,
    serialize_can_cdr,
    serialize_can_ros1,
)
from replay.can.dbc import DbcProblem, LoadedDbc, load_dbc
from replay.can.decoder import (
    DATA_DIR,
    DEFAULT_DBC,
    DEFAULT_SIGNALS,
    CanDecoder,
    CanStats,
    SignalSeries,
    SignalSpec,
    frame_key,
)
from replay.can.layout import RANGE_TOLERANCE, SignalLayout
from replay.can.signal_map import MapEntry, load_signal_map
from replay.errors import CanConfigError, DbcError, SignalMapError

__all__ = [
    "CAN_CDR_EMPTY_ID",
    "CAN_TYPE",
    "DATA_DIR",
    "DEFAULT_DBC",
    "DEFAULT_SIGNALS",
    "RANGE_TOLERANCE",
    "CanConfigError",
    "CanDecoder",
    "CanStats",
    "DbcError",
    "DbcProblem",
    "LoadedDbc",
    "MapEntry",
    "SignalLayout",
    "SignalMapError",
    "SignalSeries",
    "SignalSpec",
    "frame_key",
    "load_dbc",
    "load_signal_map",
    "parse_can_buffer",
    "parse_can_frames",
    "serialize_can_cdr",
    "serialize_can_ros1",
]
