"""A reference for CanDecoder built on cantools alone (no replay.can code), for equivalence tests.

For every signal of a message, :func:`reference_decode` says in which payloads cantools finds it
and what value it decodes, payload by payload:

* the value: cantools' ``Message.decode(decode_choices=False)`` of a one-signal copy of the message
  (so that every signal can be read from every payload, multiplexed or not);
* presence: a multiplexed signal is present where the ``int()`` of its multiplexer's decoded value
  is one of its ``multiplexer_ids``, and the multiplexer is present in turn (cantools' signal tree);
* and, where cantools' own whole-message decode succeeds (it raises on a multiplexer value it has
  no branch for), the same values and the same set of signals must come out of it.

:func:`payloads` makes random payloads whose multiplexers mostly hold one of their valid values,
written by cantools' encoder, so that every branch is exercised.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass
from typing import Any

import cantools
import numpy as np


@dataclass
class Expected:
    """Per signal name: (N,) presence and (N,) float64 value (NaN where absent)."""

    present: dict[str, np.ndarray]
    value: dict[str, np.ndarray]
    whole_decodes: int  # payloads cantools' whole-message decode accepted (and agreed on)


def single(message: Any, signal: Any) -> Any:
    """A copy of ``message`` holding only a non-multiplexed copy of ``signal``."""
    alone = copy.copy(signal)
    alone.multiplexer_ids = None
    alone.multiplexer_signal = None
    alone.is_multiplexer = False
    return cantools.database.can.Message(
        frame_id=1, name="ONE", length=message.length, signals=[alone], strict=False
    )


def payloads(message: Any, rng: np.random.Generator, n: int, valid_mux: float = 0.8) -> list[bytes]:
    """n random payloads of the message's length; each multiplexer holds one of its children's
    multiplexer ids with probability ``valid_mux`` (else whatever the random bytes say)."""
    out = [bytearray(rng.bytes(message.length)) for _ in range(n)]
    for mux in [s for s in message.signals if s.is_multiplexer]:
        ids = sorted({i for s in message.signals if s.multiplexer_signal == mux.name
                      for i in (s.multiplexer_ids or ())})
        if not ids or mux.conversion.scale != 1 or mux.conversion.offset != 0:
            continue  # no branches, or a scaled multiplexer: leave the random bits
        one = single(message, mux)
        ones = -1 if mux.is_signed else (1 << mux.length) - 1
        mask = int.from_bytes(one.encode({mux.name: ones}, scaling=False, padding=False, strict=False), "big")
        for payload in out:
            if rng.random() >= valid_mux:
                continue
            raw = int(rng.choice(ids))
            try:
                bits = one.encode({mux.name: raw}, scaling=False, padding=False, strict=False)
            except (cantools.database.EncodeError, ValueError, OverflowError):
                continue
            merged = (int.from_bytes(payload, "big") & ~mask) | int.from_bytes(bits, "big")
            payload[:] = merged.to_bytes(message.length, "big")
    return [bytes(p) for p in out]


def reference_decode(message: Any, frames: list[bytes], names: list[str]) -> Expected:
    """What cantools decodes from ``frames`` for each signal in ``names`` (module docstring)."""
    singles = {s.name: single(message, s) for s in message.signals}
    raw_value: dict[str, list[float]] = {}
    unreadable: set[str] = set()  # signals past the message's length: cantools reads none
    for name, one in singles.items():
        values = []
        for frame in frames:
            try:
                decoded = one.decode(frame, decode_choices=False)
            except cantools.database.DecodeError:
                unreadable.add(name)
                values.append(math.nan)
                continue
            values.append(float(decoded[name]))  # type: ignore[index,arg-type]
        raw_value[name] = values
    n = len(frames)

    def present(signal: Any, depth: int = 0) -> np.ndarray:
        if signal.name in unreadable:
            return np.zeros(n, bool)
        if signal.multiplexer_signal is None:
            return np.ones(n, bool)
        assert depth < 16
        parent = message.get_signal_by_name(signal.multiplexer_signal)
        if not parent.is_multiplexer:  # e.g. marked 'm' instead of 'M': no branch in cantools' tree
            return np.zeros(n, bool)
        ids = set(signal.multiplexer_ids or ())
        selected = np.array([_mux_int(v) in ids for v in raw_value[parent.name]], bool)
        return present(parent, depth + 1) & selected

    expected = Expected(
        present={name: present(message.get_signal_by_name(name)) for name in names},
        value={name: np.array(raw_value[name], np.float64) for name in names},
        whole_decodes=0,
    )
    for i, frame in enumerate(frames):
        try:
            whole = message.decode(frame, decode_choices=False)
        except cantools.database.DecodeError:
            continue
        assert isinstance(whole, dict)
        expected.whole_decodes += 1
        for name in names:
            if name in whole:
                assert expected.present[name][i], f"{message.name}.{name}: cantools decodes it in frame {i}"
                assert same_bits(float(whole[name]), expected.value[name][i])  # type: ignore[arg-type]
            else:
                assert not expected.present[name][i], f"{message.name}.{name}: cantools omits it in frame {i}"
    return expected


def _mux_int(value: float) -> int | None:
    return int(value) if math.isfinite(value) else None


def same_bits(a: float, b: float) -> bool:
    """Equal to the bit (NaN equals NaN, +0.0 differs from -0.0)."""
    if math.isnan(a) and math.isnan(b):
        return True
    return bool(np.float64(a).view(np.uint64) == np.float64(b).view(np.uint64))


def in_dbc_range(signal: Any, value: np.ndarray, tolerance: float = 1e-9) -> np.ndarray:
    """The decoder's documented range rule: ``[0|0]`` in any spelling (both bounds zero) or a
    missing bound is no range; values must also be finite."""
    ok = np.isfinite(value)
    low, high = signal.minimum, signal.maximum
    if low is not None and high is not None and float(low) == 0 == float(high):
        return ok
    if low is not None and high is not None and float(low) > float(high):
        return ok
    if low is not None:
        ok &= value >= float(low) - tolerance * max(1.0, abs(float(low)))
    if high is not None:
        ok &= value <= float(high) + tolerance * max(1.0, abs(float(high)))
    return ok


# --- test builders --------------------------------------------------------------------------------


def can_batch(
    ids: list[int] | np.ndarray,
    frames: list[bytes],
    extended: list[bool] | np.ndarray | None = None,
    width: int | None = None,
    rtr: list[bool] | np.ndarray | None = None,
    error: list[bool] | np.ndarray | None = None,
    dlc: list[int] | np.ndarray | None = None,
) -> Any:
    """A CanBatch of ``frames`` (payload bytes; ``dlc`` = their lengths unless given), 10 ms apart;
    ``width`` 8 (classic) or 64 (CAN FD), by default the smallest that holds every frame."""
    from replay.records import CanBatch

    n = len(frames)
    if width is None:
        width = 8 if all(len(f) <= 8 for f in frames) else 64
    data = np.zeros((n, width), np.uint8)
    for i, frame in enumerate(frames):
        data[i, : len(frame)] = np.frombuffer(frame, np.uint8)
    flags = lambda values: np.zeros(n, bool) if values is None else np.asarray(values, bool)  # noqa: E731
    return CanBatch(
        topic="/can/rx",
        t_ns=np.arange(n, dtype=np.int64) * 10_000_000,
        can_id=np.asarray(ids, np.uint32),
        is_extended=flags(extended),
        dlc=np.asarray([len(f) for f in frames] if dlc is None else dlc, np.uint8),
        data=data,
        is_rtr=flags(rtr),
        is_error=flags(error),
    )
