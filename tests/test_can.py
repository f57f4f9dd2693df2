"""replay.can: the numpy decoder agrees with cantools and counts what it drops."""

from __future__ import annotations

from pathlib import Path

import cantools
import numpy as np
import pytest

from replay.can import DEFAULT_DBC, DEFAULT_SIGNALS, CanDecoder
from replay.errors import CanConfigError
from replay.records import CanBatch

#: Intel and Motorola signals, signed and unsigned, at awkward bit positions, one extended frame.
MIXED_DBC = """\
VERSION ""

NS_ :

BS_:

BU_: ECU

BO_ 256 MIXED: 8 ECU
 SG_ YAW_BE : 7|16@0- (0.01,0) [-300|300] "deg/s" ECU
 SG_ SPEED_BE : 23|12@0+ (0.1,-10) [-10|399.5] "km/h" ECU
 SG_ STEER_LE : 35|13@1- (0.2,0) [-819.2|819] "deg" ECU
 SG_ FLAG_LE : 63|1@1+ (1,0) [0|1] "" ECU

BO_ 2566834709 EXT_FRAME: 8 ECU
 SG_ ACCEL_BE : 39|10@0- (0.05,1) [-24.6|26.55] "m/s2" ECU
"""

MIXED_SIGNALS = """\
[signals.yaw_rate]
message = "MIXED"
signal = "YAW_BE"
scale = 1.0
offset = 0.0

[signals.speed]
message = "MIXED"
signal = "SPEED_BE"
scale = 0.2777778
offset = 0.0

[signals.steering_wheel_angle]
message = "MIXED"
signal = "STEER_LE"
scale = -1.0
offset = 2.5

[signals.turn_left]
message = "MIXED"
signal = "FLAG_LE"

[signals.long_accel]
message = "EXT_FRAME"
signal = "ACCEL_BE"
scale = 1.0
offset = 0.0
"""


def load_dbc(path: Path) -> cantools.database.can.Database:
    db = cantools.database.load_file(str(path))
    assert isinstance(db, cantools.database.can.Database)
    return db


def encode_frames(
    db: cantools.database.can.Database, message: str, rng: np.random.Generator, n: int
) -> tuple[list[bytes], list[dict[str, float]]]:
    """n frames of random in-range raw values encoded with cantools, and cantools' own decoding."""
    msg = db.get_message_by_name(message)
    frames: list[bytes] = []
    decoded: list[dict[str, float]] = []
    for _ in range(n):
        values = {}
        for sig in msg.signals:
            assert sig.minimum is not None and sig.maximum is not None
            lo_raw = -(1 << (sig.length - 1)) if sig.is_signed else 0
            hi_raw = (1 << (sig.length - 1)) - 1 if sig.is_signed else (1 << sig.length) - 1
            lo = max(lo_raw, int(np.ceil((sig.minimum - sig.offset) / sig.scale)))
            hi = min(hi_raw, int(np.floor((sig.maximum - sig.offset) / sig.scale)))
            values[sig.name] = int(rng.integers(lo, hi + 1)) * sig.scale + sig.offset
        data = msg.encode(values, strict=False)
        frames.append(data)
        result = msg.decode(data, decode_choices=False)
        assert isinstance(result, dict)
        decoded.append({name: float(value) for name, value in result.items()})  # type: ignore[arg-type]
    return frames, decoded


def make_batch(ids: list[int], frames: list[bytes], extended: list[bool] | None = None) -> CanBatch:
    n = len(frames)
    return CanBatch(
        topic="/can/rx",
        t_ns=np.arange(n, dtype=np.int64) * 10_000_000,
        can_id=np.asarray(ids, np.uint32),
        is_extended=np.asarray(extended if extended is not None else [False] * n),
        dlc=np.array([len(f) for f in frames], np.uint8),
        data=np.frombuffer(b"".join(f.ljust(8, b"\0") for f in frames), np.uint8).reshape(n, 8).copy(),
        is_rtr=np.zeros(n, bool),
        is_error=np.zeros(n, bool),
    )


@pytest.fixture
def mixed(tmp_path: Path) -> tuple[Path, Path]:
    dbc = tmp_path / "mixed.dbc"
    dbc.write_text(MIXED_DBC)
    signals = tmp_path / "mixed.toml"
    signals.write_text(MIXED_SIGNALS)
    return dbc, signals


def test_reference_vehicle_matches_cantools(rng: np.random.Generator) -> None:
    db = load_dbc(DEFAULT_DBC)
    decoder = CanDecoder.from_files()
    import tomllib

    table = tomllib.loads(DEFAULT_SIGNALS.read_text())["signals"]
    ids, frames, expected = [], [], []
    for message in {entry["message"] for entry in table.values()}:
        encoded, decoded = encode_frames(db, message, rng, 50)
        frame_id = db.get_message_by_name(message).frame_id
        ids += [frame_id] * len(encoded)
        frames += encoded
        expected += [(message, d) for d in decoded]
    out = decoder.decode(make_batch(ids, frames))
    assert set(out) == set(table)
    for name, entry in table.items():
        want = [
            d[entry["signal"]] * entry["scale"] + entry["offset"]
            for message, d in expected
            if message == entry["message"]
        ]
        t_ns, values = out[name]
        assert t_ns.dtype == np.int64
        assert values.dtype == np.float64
        np.testing.assert_allclose(values, want, rtol=1e-12, atol=1e-9)
    assert decoder.stats.unknown_frames == 0
    assert sum(decoder.stats.out_of_range.values()) == 0


def test_intel_and_motorola_match_cantools(mixed: tuple[Path, Path], rng: np.random.Generator) -> None:
    db = load_dbc(mixed[0])
    decoder = CanDecoder.from_files(*mixed)
    frames_a, decoded_a = encode_frames(db, "MIXED", rng, 200)
    frames_b, decoded_b = encode_frames(db, "EXT_FRAME", rng, 200)
    ext_id = db.get_message_by_name("EXT_FRAME").frame_id
    batch = make_batch([256] * 200 + [ext_id] * 200, frames_a + frames_b, [False] * 200 + [True] * 200)
    out = decoder.decode(batch)
    np.testing.assert_allclose(out["yaw_rate"][1], [d["YAW_BE"] for d in decoded_a], atol=1e-9)
    np.testing.assert_allclose(out["speed"][1], [d["SPEED_BE"] * 0.2777778 for d in decoded_a], atol=1e-9)
    np.testing.assert_allclose(
        out["steering_wheel_angle"][1], [2.5 - d["STEER_LE"] for d in decoded_a], atol=1e-9
    )
    np.testing.assert_allclose(out["turn_left"][1], [d["FLAG_LE"] for d in decoded_a])
    np.testing.assert_allclose(out["long_accel"][1], [d["ACCEL_BE"] for d in decoded_b], atol=1e-9)
    np.testing.assert_array_equal(out["long_accel"][0], batch.t_ns[200:])
    # both signs occurred, so sign extension was exercised
    assert (out["yaw_rate"][1] < 0).any() and (out["yaw_rate"][1] > 0).any()


def test_unknown_ids_are_counted_and_skipped(rng: np.random.Generator) -> None:
    decoder = CanDecoder.from_files()
    frames = [rng.bytes(8) for _ in range(9)] + [bytes(8)]
    out = decoder.decode(make_batch([0x7FF] * 6 + [0x123] * 3 + [344], frames))
    assert decoder.stats.unknown_frames == 9
    assert dict(decoder.stats.unknown_ids) == {0x7FF: 6, 0x123: 3}
    assert set(out) == {"speed"}
    assert len(out["speed"][0]) == 1


def test_extended_frame_with_a_standard_id_is_unknown() -> None:
    decoder = CanDecoder.from_files()
    out = decoder.decode(make_batch([344], [bytes(8)], [True]))
    assert out == {}
    assert decoder.stats.unknown_frames == 1


def test_out_of_range_values_are_flagged_and_dropped() -> None:
    decoder = CanDecoder.from_files()
    # XMISSION_SPEED: 16 bit unsigned * 0.01 km/h, DBC range [0|300]: raw 40000 = 400 km/h.
    good = (10000).to_bytes(2, "little") + bytes(6)
    bad = (40000).to_bytes(2, "little") + bytes(6)
    out = decoder.decode(make_batch([344, 344, 344], [good, bad, good]))
    t_ns, values = out["speed"]
    np.testing.assert_allclose(values, [100 * 0.2777778] * 2)
    np.testing.assert_array_equal(t_ns, [0, 20_000_000])
    assert decoder.stats.out_of_range["speed"] == 1


def test_short_frames_are_dropped_per_signal() -> None:
    decoder = CanDecoder.from_files()
    # PEDALS: brake in bytes 0-1, throttle in byte 2; a 2-byte frame carries only the brake.
    out = decoder.decode(make_batch([380], [(5000).to_bytes(2, "little")]))
    assert "throttle" not in out
    np.testing.assert_allclose(out["brake"][1], [0.5])
    assert decoder.stats.short["throttle"] == 1


def test_map_naming_a_missing_signal_is_config_error(tmp_path: Path) -> None:
    signals = tmp_path / "bad.toml"
    signals.write_text('[signals.speed]\nmessage = "ENGINE_DATA"\nsignal = "NO_SUCH_SIGNAL"\n')
    with pytest.raises(CanConfigError, match=r"bad\.toml.*NO_SUCH_SIGNAL"):
        CanDecoder.from_files(signals_path=signals)


def test_map_naming_a_missing_message_is_config_error(tmp_path: Path) -> None:
    signals = tmp_path / "bad.toml"
    signals.write_text('[signals.speed]\nmessage = "NO_SUCH_MESSAGE"\nsignal = "XMISSION_SPEED"\n')
    with pytest.raises(CanConfigError, match=r"bad\.toml.*NO_SUCH_MESSAGE"):
        CanDecoder.from_files(signals_path=signals)


def test_unknown_canonical_name_and_missing_files(tmp_path: Path) -> None:
    signals = tmp_path / "odd.toml"
    signals.write_text('[signals.warp_factor]\nmessage = "ENGINE_DATA"\nsignal = "XMISSION_SPEED"\n')
    with pytest.raises(CanConfigError, match="warp_factor"):
        CanDecoder.from_files(signals_path=signals)
    with pytest.raises(CanConfigError, match=r"nope\.dbc"):
        CanDecoder.from_files(dbc_path=tmp_path / "nope.dbc")
    garbage = tmp_path / "garbage.dbc"
    garbage.write_text("this is not a DBC at all {{{")
    with pytest.raises(CanConfigError, match=r"garbage\.dbc"):
        CanDecoder.from_files(dbc_path=garbage)
