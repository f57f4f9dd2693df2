"""CanDecoder equals cantools, bit for bit, for every signal of DBC files covering every layout.

The DBC files (tests/data/can/) hold Intel and Motorola signals, signed and unsigned, of every
length 1..64 at unaligned start bits, factors and offsets (integer factors on 64-bit signals),
CAN FD messages with signals past byte 8 and across nine bytes, simple and nested (extended)
multiplexing, IEEE single and double floats, and ``[0|0]`` ranges in several spellings. For each
message, a decoder that maps every signal decodes a batch of payloads, and tests/can_reference.py
(cantools alone) says what each signal's value must be and in which payloads it is present.
Values outside the DBC range and non-finite ones must be dropped (and only those).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from can_reference import can_batch, in_dbc_range, payloads, reference_decode, same_bits
from hypothesis import given, settings
from hypothesis import strategies as st

from replay.can import CanDecoder, CanStats, MapEntry, load_dbc
from replay.can.layout import layout_of

DATA = Path(__file__).parent / "data" / "can"
LAYOUT_FILES = sorted(DATA.glob("*.dbc"))
#: payloads that random bytes rarely give: zeros, ones, sign bits, alternating bits
EDGE_BYTES = (0x00, 0xFF, 0x80, 0x7F, 0x55, 0xAA, 0x01)


def _messages() -> list[tuple[str, Any]]:
    out = []
    for path in LAYOUT_FILES:
        loaded = load_dbc(path)
        assert not loaded.lenient, f"{path.name} must load strictly: {loaded.warnings()}"
        out += [(path.name, (loaded, message)) for message in loaded.database.messages]
    return out


MESSAGES = _messages()


def decoder_for(loaded: Any, message: Any) -> CanDecoder:
    """A decoder that maps every signal of ``message`` (canonical name = the signal's name)."""
    entries = [MapEntry(s.name, message.name, s.name, 1.0, 0.0, "test") for s in message.signals]
    return CanDecoder.from_entries(loaded, entries)


def check(loaded: Any, message: Any, frames: list[bytes]) -> int:
    """Decode ``frames`` with both and compare every signal; returns the values compared."""
    decoder = decoder_for(loaded, message)
    batch = can_batch([message.frame_id] * len(frames), frames, [message.is_extended_frame] * len(frames),
                      width=8 if message.length <= 8 else 64)
    stats = CanStats()
    out = decoder.decode(batch, stats)
    names = [s.name for s in message.signals]
    expected = reference_decode(message, frames, names)
    compared = 0
    for signal in message.signals:
        name = signal.name
        value = expected.value[name]
        want = expected.present[name] & in_dbc_range(signal, value)
        t_ns, got = out.get(name, (np.zeros(0, np.int64), np.zeros(0)))
        rows = t_ns // 10_000_000
        got_present = np.zeros(len(frames), bool)
        got_present[rows] = True
        where = f"{message.name}.{name}"
        np.testing.assert_array_equal(got_present, want, err_msg=f"{where}: frames that carry it")
        for row, v in zip(rows, got, strict=True):
            assert same_bits(float(v), float(value[row])), (
                f"{where}: frame {frames[row].hex()}: decoded {v!r}, cantools {value[row]!r}"
            )
        assert stats.decoded[name] == int(want.sum())
        dropped = expected.present[name] & ~want
        assert stats.out_of_range[name] + stats.non_finite[name] == int(dropped.sum()), where
        compared += len(got)
    assert stats.frames == len(frames) and stats.unknown_frames == 0
    return compared


@pytest.mark.parametrize(("file", "case"), MESSAGES, ids=[f"{f}:{c[1].name}" for f, c in MESSAGES])
def test_every_signal_equals_cantools(file: str, case: Any, rng: np.random.Generator) -> None:
    loaded, message = case
    frames = payloads(message, rng, 48) + [bytes([b]) * message.length for b in EDGE_BYTES]
    check(loaded, message, frames)


@settings(max_examples=200, deadline=None, derandomize=True, database=None)  # seeded: reproducible
@given(data=st.data())
def test_random_payloads_equal_cantools(data: st.DataObject) -> None:
    _, (loaded, message) = data.draw(st.sampled_from(MESSAGES))
    frames = data.draw(st.lists(st.binary(min_size=message.length, max_size=message.length),
                                min_size=1, max_size=12))
    check(loaded, message, frames)


def test_the_files_cover_every_layout() -> None:
    """The DBC set itself: every kind of layout the decoder handles is in it."""
    layouts = []
    for _, (_, message) in MESSAGES:
        layouts += [(layout_of(message, s), s) for s in message.signals]
    kinds = {(lay.big_endian, lay.signed, lay.length) for lay, s in layouts if not s.is_float}
    for big_endian in (False, True):
        for signed in (False, True):
            missing = [n for n in range(1, 65) if (big_endian, signed, n) not in kinds]
            assert not missing, f"big_endian={big_endian} signed={signed}: no signal of length {missing}"
        assert any(lay.ninth and lay.big_endian == big_endian for lay, _ in layouts), "nine-byte spans"
        assert any(lay.float_bits == 32 and lay.big_endian == big_endian for lay, _ in layouts) or big_endian
        assert any(lay.float_bits == 64 and lay.big_endian == big_endian for lay, _ in layouts)
    assert sum(lay.bytes_needed > 8 for lay, _ in layouts) >= 100, "CAN FD signals past byte 8"
    assert any(lay.bytes_needed == 64 for lay, _ in layouts), "a signal in a 64-byte payload's last byte"
    assert sum(lay.window % 8 != 0 for lay, _ in layouts) >= 50, "windows at odd bytes"
    assert sum((s.start % 8) not in (0, 7) for _, s in layouts) >= 200, "unaligned start bits"
    exact = [lay for lay, _ in layouts
             if lay.integer_conversion and lay.raw_bound * abs(int(lay.scale)) >= 2**53]
    assert any(lay.scale != 1 for lay in exact), "integer factors on values past 2**53 (exact arithmetic)"
    assert any(lay.scale not in (1, 1.0) and not lay.integer_conversion for lay, _ in layouts)
    muxed = [s for _, s in layouts if s.multiplexer_signal]
    nested = [s for _, s in layouts if s.is_multiplexer and s.multiplexer_signal]
    assert len(muxed) >= 15 and nested, "simple and nested multiplexing"
    spellings = {(str(s.minimum), str(s.maximum)) for _, s in layouts if s.minimum is not None and
                 float(s.minimum) == 0 == float(s.maximum)}
    assert len(spellings) >= 3, f"[0|0] in several spellings: {spellings}"
