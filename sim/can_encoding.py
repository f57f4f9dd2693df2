"""Encode signal time series into raw CAN frames of a DBC, vectorised with numpy.

cantools would encode one frame per call (tens of microseconds each; a five-minute drive has some
120 000 frames); here each signal is scaled, rounded, clipped to its DBC range and OR-ed into a
64-bit little-endian payload for all frames at once. Only little-endian (Intel) signals are
supported, which is what the reference DBC uses; anything else raises.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import cantools
import numpy as np

from sim.errors import SimError

DEFAULT_DBC = Path(__file__).resolve().parent.parent / "replay" / "data" / "reference_vehicle.dbc"
COUNTER_SIGNAL = "COUNTER"


@dataclass(frozen=True)
class EncodedFrames:
    """Frames of one message id: times (N,) int64 ns and payloads (N, 8) uint8."""

    can_id: int
    t_ns: np.ndarray
    data: np.ndarray


def load_dbc(path: Path = DEFAULT_DBC) -> cantools.database.can.Database:
    """The CAN database of a DBC file (the reference vehicle by default)."""
    try:
        db = cantools.database.load_file(str(path))
    except (OSError, cantools.database.UnsupportedDatabaseFormatError) as err:
        raise SimError(f"{path}: cannot load DBC ({err})") from err
    if not isinstance(db, cantools.database.can.Database):
        raise SimError(f"{path}: not a CAN database")
    return db


def encode_message(
    db: cantools.database.can.Database,
    message_name: str,
    t_ns: np.ndarray,
    values: Mapping[str, np.ndarray],
    counter_signal: str = COUNTER_SIGNAL,
) -> EncodedFrames:
    """Encode physical *values* (signal name -> (N,) array) of one message at times *t_ns*.

    A ``COUNTER`` signal (*counter_signal*), if the message has one and no value is given, counts
    frames modulo its range.
    Signals of the message that are not in *values* are sent as raw 0.
    """
    message = db.get_message_by_name(message_name)
    n = len(t_ns)
    word = np.zeros(n, dtype=np.uint64)
    for signal in message.signals:
        if signal.byte_order != "little_endian":
            raise SimError(f"{message_name}.{signal.name}: only little-endian signals are supported")
        if signal.name in values:
            physical = np.asarray(values[signal.name], dtype=float)
            lo = signal.minimum if signal.minimum is not None else -np.inf
            hi = signal.maximum if signal.maximum is not None else np.inf
            raw = np.round((np.clip(physical, lo, hi) - signal.offset) / signal.scale).astype(np.int64)
        elif signal.name == counter_signal:
            raw = np.arange(n, dtype=np.int64) % (1 << signal.length)
        else:
            continue
        mask = (1 << signal.length) - 1
        bits = (raw & mask).astype(np.uint64)  # two's complement for signed signals
        word |= bits << np.uint64(signal.start)
    data = word.astype("<u8").view(np.uint8).reshape(n, 8)[:, : message.length]
    if message.length < 8:
        data = np.pad(data, ((0, 0), (0, 8 - message.length)))
    return EncodedFrames(can_id=message.frame_id, t_ns=np.asarray(t_ns, dtype=np.int64), data=data)
