"""Where a DBC signal lies in a payload, and reading it from many payloads at once with numpy.

A :class:`SignalLayout` is a plain, picklable description of one signal (no cantools objects):
its bits, byte order, signedness or IEEE float type, the DBC conversion and range, and the
multiplexer conditions that must hold for it to be present. :func:`read_raw` and :func:`to_physical`
turn an (N, W) uint8 payload array into (N,) values; every step is a numpy operation over the
whole array, so a batch costs the same Python work whatever its length.

Bits are read through an 8-byte *window*, the byte-aligned 64-bit word that holds the signal
(little-endian for Intel signals, big-endian for Motorola): the raw value is a shift and a mask of
it. A signal of up to 64 bits that straddles nine bytes (a 57..64-bit signal not on a byte
boundary) takes the ninth byte as well. Windows may start at any byte, so CAN FD payloads (up to
64 bytes) are read the same way as classic ones.

The values equal cantools' ``Message.decode(..., decode_choices=False)`` bit for bit
(tests/test_can_equivalence.py keeps it so): integer conversions whose result could exceed 2**53
are computed in exact integers first, as cantools does, then rounded once to float64.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

#: Largest integer magnitude below which float64 arithmetic on integers is exact.
_EXACT = 2**53
#: A value this close outside the DBC range is within it (the DBC range is in decimal; the scaled
#: raw value is binary floating point).
RANGE_TOLERANCE = 1e-9
#: IEEE types by raw length, for ``SIG_VALTYPE_`` signals.
_FLOAT_VIEWS = {16: (np.uint16, np.float16), 32: (np.uint32, np.float32), 64: (np.uint64, np.float64)}


class LayoutError(ValueError):
    """A signal that cannot be read from a CAN (FD) payload; the message says why."""


@dataclass(frozen=True, slots=True)
class MuxCondition:
    """A multiplexed signal is present only where its multiplexer's value is one of ``ids``."""

    multiplexer: SignalLayout
    ids: tuple[int, ...]


@dataclass(frozen=True, slots=True)
class SignalLayout:
    """One DBC signal: bits, type, conversion, range and multiplexer chain (root last)."""

    message: str
    name: str
    length: int
    big_endian: bool
    signed: bool
    float_bits: int  # 0 for integers, else 16/32/64 (IEEE half/single/double)
    window: int  # first byte of the 8-byte word the signal is read from
    shift: int  # right shift of that word; with ``ninth``: see read_raw
    ninth: bool  # the signal also takes the byte after the window (nine bytes in all)
    bytes_needed: int  # a payload must carry at least this many bytes to hold the signal
    scale: float | int  # DBC factor, as cantools holds it (int when the DBC wrote an integer)
    offset: float | int
    integer_conversion: bool  # cantools' IdentityConversion / LinearIntegerConversion: exact ints
    minimum: float | None  # None: no range (absent, or [0|0] in any spelling)
    maximum: float | None
    mux: tuple[MuxCondition, ...] = ()  # the nearest multiplexer first
    #: the range with its tolerance (:data:`RANGE_TOLERANCE`), -inf/inf where there is none
    lower: float = -math.inf
    upper: float = math.inf
    #: every raw value gives a finite value within the range: no check needed
    always_valid: bool = False

    @property
    def mask(self) -> int:
        return (1 << self.length) - 1

    @property
    def raw_bound(self) -> int:
        """The largest magnitude a raw value can have."""
        return 1 << (self.length - 1) if self.signed else (1 << self.length) - 1


def layout_of(message: Any, signal: Any, mux: tuple[MuxCondition, ...] = ()) -> SignalLayout:
    """The layout of a cantools ``Signal`` of ``message``; :class:`LayoutError` if it cannot be read."""
    length = int(signal.length)
    where = f"signal {message.name}.{signal.name}"
    if not 1 <= length <= 64:
        raise LayoutError(f"{where} is {length} bits long (1..64 supported)")
    big_endian = signal.byte_order == "big_endian"
    start = int(signal.start)
    # DBC Motorola start bit = the MSB in "sawtooth" numbering (byte * 8 + bit, bit 7 = the byte's
    # MSB); in "network" numbering bit 0 is the first byte's MSB and the signal runs on from it.
    # Intel: the start bit is the LSB, bit i of the payload being bit i % 8 of byte i // 8.
    first = (start // 8) * 8 + (7 - start % 8) if big_endian else start
    last = first + length - 1
    if first < 0 or last >= 64 * 8:
        raise LayoutError(f"{where} does not fit in a 64-byte CAN FD payload (start bit {start})")
    if big_endian:
        first_byte, last_byte = first // 8, last // 8
    else:
        first_byte, last_byte = start // 8, last // 8
    ninth = last_byte - first_byte == 8
    window = first_byte if ninth else max(0, last_byte - 7)
    if big_endian:  # bits first..last of the window, counted from its MSB
        shift = first - 8 * window + length - 64 if ninth else 64 - (first - 8 * window) - length
    else:  # bit 0 = the window's LSB
        shift = start - 8 * window
    float_bits = 0
    if signal.is_float:
        if length not in _FLOAT_VIEWS:
            raise LayoutError(f"{where} is an IEEE float of {length} bits (16, 32 or 64 supported)")
        float_bits = length
    conversion = signal.conversion
    scale, offset = conversion.scale, conversion.offset
    minimum, maximum = _range(signal.minimum, signal.maximum)
    lower = -math.inf if minimum is None else minimum - RANGE_TOLERANCE * max(1.0, abs(minimum))
    upper = math.inf if maximum is None else maximum + RANGE_TOLERANCE * max(1.0, abs(maximum))
    bound = (1 << (length - 1)) if signal.is_signed else (1 << length) - 1
    always_valid = (not float_bits and minimum is None and maximum is None
                    and bound * abs(float(scale)) + abs(float(offset)) < 1e300)
    return SignalLayout(
        message=str(message.name),
        name=str(signal.name),
        length=length,
        big_endian=big_endian,
        signed=bool(signal.is_signed),
        float_bits=float_bits,
        window=window,
        shift=shift,
        ninth=ninth,
        bytes_needed=last_byte + 1,
        scale=scale,
        offset=offset,
        integer_conversion=not float_bits and _is_int(scale) and _is_int(offset),
        minimum=minimum,
        maximum=maximum,
        mux=mux,
        lower=lower,
        upper=upper,
        always_valid=always_valid,
    )


def _is_int(value: float | int) -> bool:
    return isinstance(value, int) or float(value).is_integer()


def _range(minimum: float | None, maximum: float | None) -> tuple[float | None, float | None]:
    """The DBC range, or no range: ``[0|0]`` in any spelling (``[0.0|0.0]``, ``[-0|0]``) means none,
    as do absent bounds and a minimum above the maximum. cantools itself recognises only the literal
    ``[0|0]``."""
    if minimum is not None and maximum is not None and (
        float(minimum) == 0 == float(maximum) or float(minimum) > float(maximum)
    ):
        return None, None  # [0|0]; or minimum above maximum, which no value could meet (warned)
    return (None if minimum is None else float(minimum)), (None if maximum is None else float(maximum))


def window_word(data: np.ndarray, window: int, big_endian: bool) -> np.ndarray:
    """The (N,) uint64 words of bytes ``window .. window + 7`` of each payload row."""
    block = np.ascontiguousarray(data[:, window : window + 8])
    return block.view(">u8" if big_endian else "<u8")[:, 0].astype(np.uint64, copy=False)


def read_raw(layout: SignalLayout, word: np.ndarray, data: np.ndarray) -> np.ndarray:
    """The (N,) uint64 raw bits of the signal, from its window ``word`` (and ``data`` for a ninth byte).

    Without ``ninth``, the raw value is ``word >> shift``, masked. With it (a 57..64-bit signal that
    is not byte-aligned): Intel, ``word >> shift`` holds the low bits and the ninth byte the high
    ones; Motorola, ``word << shift`` holds the high bits and the ninth byte's top ``shift`` bits
    the low ones.
    """
    shift = np.uint64(layout.shift)
    if not layout.ninth:
        raw = word >> shift
    else:
        ninth = data[:, layout.window + 8].astype(np.uint64)
        if layout.big_endian:  # the signal's last ``shift`` bits are the ninth byte's high bits
            raw = (word << shift) | (ninth >> np.uint64(8 - layout.shift))
        else:  # the signal's high bits are the ninth byte's low bits
            raw = (word >> shift) | (ninth << np.uint64(64 - layout.shift))
    if layout.length < 64:
        raw = raw & np.uint64(layout.mask)
    return raw


def to_physical(layout: SignalLayout, raw: np.ndarray) -> np.ndarray:
    """``raw * factor + offset`` (the DBC conversion) as float64, exactly as cantools computes it."""
    if layout.float_bits:
        bits, kind = _FLOAT_VIEWS[layout.float_bits]
        value = raw.astype(bits).view(kind).astype(np.float64)
        if layout.scale == 1 and layout.offset == 0:
            return value
        return value * float(layout.scale) + float(layout.offset)
    ints = _as_integers(layout, raw)
    if layout.scale == 1 and layout.offset == 0:
        return ints.astype(np.float64)
    if layout.integer_conversion:
        scale, offset = int(layout.scale), int(layout.offset)
        if layout.raw_bound * abs(scale) + abs(offset) < _EXACT:
            return ints.astype(np.float64) * float(scale) + float(offset)
        # exact integers as cantools (Python ints), rounded once
        return (ints.astype(object) * scale + offset).astype(np.float64)
    if isinstance(layout.scale, int) and layout.raw_bound * abs(layout.scale) >= _EXACT:
        # the DBC wrote an integer factor: cantools multiplies two ints exactly, then adds the offset
        product = (ints.astype(object) * int(layout.scale)).astype(np.float64)
        return product + float(layout.offset)
    return ints.astype(np.float64) * float(layout.scale) + float(layout.offset)


def _as_integers(layout: SignalLayout, raw: np.ndarray) -> np.ndarray:
    """Raw bits as uint64 (unsigned) or int64 (signed, two's complement sign-extended)."""
    if not layout.signed:
        return raw
    spare = np.uint64(64 - layout.length)
    return (raw << spare).view(np.int64) >> np.int64(64 - layout.length)


def mux_value(layout: SignalLayout, raw: np.ndarray) -> np.ndarray:
    """The multiplexer value that selects signals, as cantools takes it: ``int()`` of the decoded
    value (the raw value for the usual multiplexer with factor 1 and offset 0)."""
    if not layout.float_bits and layout.scale == 1 and layout.offset == 0:
        return _as_integers(layout, raw)
    with np.errstate(invalid="ignore"):
        return np.trunc(to_physical(layout, raw))


def in_range(layout: SignalLayout, value: np.ndarray) -> np.ndarray:
    """(N,) bool: finite and within the DBC range (with :data:`RANGE_TOLERANCE`)."""
    if math.isinf(layout.lower) or math.isinf(layout.upper):
        ok = np.isfinite(value)
        if not math.isinf(layout.lower):
            ok &= value >= layout.lower
        if not math.isinf(layout.upper):
            ok &= value <= layout.upper
        return ok
    return (value >= layout.lower) & (value <= layout.upper)  # False for NaN and beyond for +-inf
