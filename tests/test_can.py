"""replay.can: the decoder agrees with cantools, counts what it skips or drops into the caller's
CanStats, and reads multiplexed, CAN FD, 63/64-bit and float signals."""

from __future__ import annotations

import pickle
from pathlib import Path

import cantools
import numpy as np
import pytest
from can_reference import can_batch

from replay.can import DEFAULT_DBC, DEFAULT_SIGNALS, CanDecoder, CanStats
from replay.errors import CanConfigError
from replay.records import CanBatch

DATA = Path(__file__).parent / "data" / "can"
MUX_DBC = DATA / "mux_ranges_floats.dbc"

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
    return can_batch(ids, frames, extended)  # type: ignore[no-any-return]


def write_map(tmp_path: Path, **signals: tuple[str, str]) -> Path:
    """A signal map: canonical name -> (message, signal), scale 1, offset 0."""
    path = tmp_path / "map.toml"
    path.write_text("".join(f'[signals.{name}]\nmessage = "{m}"\nsignal = "{s}"\n\n'
                            for name, (m, s) in signals.items()))
    return path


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
    stats = CanStats()
    out = decoder.decode(make_batch(ids, frames), stats)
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
    assert stats.unknown_frames == 0
    assert sum(stats.out_of_range.values()) == 0


def test_intel_and_motorola_match_cantools(mixed: tuple[Path, Path], rng: np.random.Generator) -> None:
    db = load_dbc(mixed[0])
    decoder = CanDecoder.from_files(*mixed)
    frames_a, decoded_a = encode_frames(db, "MIXED", rng, 200)
    frames_b, decoded_b = encode_frames(db, "EXT_FRAME", rng, 200)
    ext_id = db.get_message_by_name("EXT_FRAME").frame_id
    batch = make_batch([256] * 200 + [ext_id] * 200, frames_a + frames_b, [False] * 200 + [True] * 200)
    out = decoder.decode(batch, CanStats())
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
    stats = CanStats()
    out = decoder.decode(make_batch([0x7FF] * 6 + [0x123] * 3 + [344], frames), stats)
    assert stats.unknown_frames == 9
    assert dict(stats.unknown_ids) == {0x7FF: 6, 0x123: 3}
    assert set(out) == {"speed"}
    assert len(out["speed"][0]) == 1


def test_extended_frame_with_a_standard_id_is_unknown() -> None:
    decoder = CanDecoder.from_files()
    stats = CanStats()
    out = decoder.decode(make_batch([344], [bytes(8)], [True]), stats)
    assert out == {}
    assert stats.unknown_frames == 1


def test_out_of_range_values_are_flagged_and_dropped() -> None:
    decoder = CanDecoder.from_files()
    # XMISSION_SPEED: 16 bit unsigned * 0.01 km/h, DBC range [0|300]: raw 40000 = 400 km/h.
    good = (10000).to_bytes(2, "little") + bytes(6)
    bad = (40000).to_bytes(2, "little") + bytes(6)
    stats = CanStats()
    out = decoder.decode(make_batch([344, 344, 344], [good, bad, good]), stats)
    t_ns, values = out["speed"]
    np.testing.assert_allclose(values, [100 * 0.2777778] * 2)
    np.testing.assert_array_equal(t_ns, [0, 20_000_000])
    assert stats.out_of_range["speed"] == 1


def test_short_frames_are_dropped_per_signal() -> None:
    decoder = CanDecoder.from_files()
    # PEDALS: brake in bytes 0-1, throttle in byte 2; a 2-byte frame carries only the brake.
    stats = CanStats()
    out = decoder.decode(make_batch([380], [(5000).to_bytes(2, "little")]), stats)
    assert "throttle" not in out
    np.testing.assert_allclose(out["brake"][1], [0.5])
    assert stats.short["throttle"] == 1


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


# --- no per-drive state: the caller's CanStats ----------------------------------------------------


def test_each_drive_counts_into_its_own_stats(rng: np.random.Generator) -> None:
    decoder = CanDecoder.from_files()
    batch = make_batch([0x7FF, 344, 0x123], [rng.bytes(8), bytes(8), rng.bytes(8)])
    first, second = CanStats(), CanStats()
    decoder.decode(batch, first)
    decoder.decode(batch, first)
    decoder.decode(batch, second)
    assert (first.frames, first.unknown_frames, first.decoded["speed"]) == (6, 4, 2)
    assert not first.short and not first.out_of_range and not first.non_finite  # no zero entries
    assert first.warnings("d.mcap") == ["d.mcap: 4 CAN frames with IDs not in the DBC skipped (0x123, 0x7FF)"]
    assert (second.frames, second.unknown_frames, second.decoded["speed"]) == (3, 2, 1)
    assert not hasattr(decoder, "stats")  # the shared decoder keeps no per-drive counts
    merged = CanStats()
    merged.merge(first)
    merged.merge(second)
    assert merged.frames == 9 and merged.unknown_ids == {0x7FF: 3, 0x123: 3}


def test_decoder_pickles_and_decodes_the_same(rng: np.random.Generator, tmp_path: Path) -> None:
    """Ray ships the decoder to its workers."""
    decoder = CanDecoder.from_files(MUX_DBC, write_map(tmp_path, speed=("MUX_SIMPLE", "SPEED_1"),
                                                       yaw_rate=("MUX_NESTED", "LEAF_C")))
    clone = pickle.loads(pickle.dumps(decoder))
    frames = [rng.bytes(8) for _ in range(200)]
    batch = make_batch([512] * 100 + [514] * 100, frames)
    a, b = decoder.decode(batch, CanStats()), clone.decode(batch, CanStats())
    assert a.keys() == b.keys() == {"speed", "yaw_rate"}
    for name in a:
        np.testing.assert_array_equal(a[name][0], b[name][0])
        np.testing.assert_array_equal(a[name][1], b[name][1])
    assert clone.signals == decoder.signals


def test_remote_and_error_frames_are_skipped_and_counted() -> None:
    decoder = CanDecoder.from_files()
    speed = (10000).to_bytes(2, "little") + bytes(6)  # 100 km/h
    batch = can_batch([344, 344, 344, 0x7FF, 344], [speed, bytes(8), b"\xff" * 8, bytes(8), speed],
                      rtr=[False, True, False, True, True], error=[False, False, True, False, True])
    stats = CanStats()
    out = decoder.decode(batch, stats)
    np.testing.assert_array_equal(out["speed"][0], [0])  # the data frame only
    assert (stats.rtr_frames, stats.error_frames, stats.unknown_frames) == (2, 2, 0)
    assert stats.frames == 5 and stats.decoded["speed"] == 1


def test_warning_lines_keep_their_wording() -> None:
    stats = CanStats(unknown_frames=5, rtr_frames=2, error_frames=1)
    stats.unknown_ids.update({0x7FF: 4, 0x12: 1})
    stats.out_of_range["speed"] = 3
    stats.short["throttle"] = 2
    stats.non_finite["yaw_rate"] = 1
    stats.decoded["speed"] = 10
    assert stats.warnings("d.mcap", ["speed", "brake", "turn_left"]) == [
        "d.mcap: 5 CAN frames with IDs not in the DBC skipped (0x7FF, 0x12)",
        "d.mcap: 2 CAN remote (RTR) frames skipped (they carry no data)",
        "d.mcap: 1 CAN error frames skipped",
        "d.mcap: CAN signal speed: 3 values outside the DBC range dropped",
        "d.mcap: CAN signal yaw_rate: 1 non-finite values (NaN, inf) dropped",
        "d.mcap: CAN signal throttle: 2 frames too short to carry it dropped",
        "d.mcap: no values of CAN signal(s) brake, turn_left; the estimator runs without them",
    ]
    assert CanStats().warnings("d.mcap") == []


# --- what used to be refused or wrong -------------------------------------------------------------


def test_signed_63_and_64_bit_signals_decode(tmp_path: Path) -> None:
    """A 63/64-bit signed signal used to crash the whole batch (OverflowError in the sign extension)."""
    decoder = CanDecoder.from_files(MUX_DBC, write_map(
        tmp_path, speed=("SIGNED_EDGES", "S63"), yaw_rate=("SIGNED64_SCALED", "S64_SCALED"),
        lat_accel=("UNSIGNED64", "U64")))
    minus_one = (((1 << 63) - 1) << 1).to_bytes(8, "little")  # S63 = -1 (bits 1..63 all set)
    most_negative = (1 << 63).to_bytes(8, "big")  # S64 (Motorola, from bit 7) = -2**63
    out = decoder.decode(make_batch([521, 524, 523], [minus_one, most_negative, b"\xff" * 8]), CanStats())
    assert out["speed"][1].tolist() == [-1.0]
    assert out["yaw_rate"][1].tolist() == [float(-(2**63) * 5 - 3)]
    assert out["lat_accel"][1].tolist() == [float(2**64 - 1)]


@pytest.mark.parametrize("signal", ["ZERO_INT", "ZERO_FLOAT", "ZERO_NEG", "ZERO_EXP", "INVERTED"])
def test_zero_range_in_any_spelling_is_no_range(tmp_path: Path, signal: str) -> None:
    """[0.0|0.0] used to drop every non-zero value; [10|-10] (minimum above maximum) is no range too."""
    decoder = CanDecoder.from_files(MUX_DBC, write_map(tmp_path, speed=("RANGES", signal)))
    frames = [bytes([v]) * 8 for v in (0, 1, 100, 0x80, 0xFF)]
    stats = CanStats()
    out = decoder.decode(make_batch([516] * 5, frames), stats)
    assert out["speed"][1].tolist() == [0.0, 1.0, 100.0, -128.0, -1.0]
    assert not stats.out_of_range


def test_a_real_range_still_drops(tmp_path: Path) -> None:
    decoder = CanDecoder.from_files(MUX_DBC, write_map(tmp_path, speed=("RANGES", "REAL"),
                                                       yaw_rate=("RANGES", "POINT")))
    stats = CanStats()
    out = decoder.decode(make_batch([516] * 3, [bytes([v]) * 8 for v in (5, 101, 0x9B)]), stats)
    assert out["speed"][1].tolist() == [5.0]
    assert out["yaw_rate"][1].tolist() == [5.0]
    assert stats.out_of_range == {"speed": 2, "yaw_rate": 2}


def test_multiplexed_signals_follow_their_multiplexer(tmp_path: Path) -> None:
    decoder = CanDecoder.from_files(MUX_DBC, write_map(
        tmp_path, speed=("MUX_SIMPLE", "SPEED_1"), brake=("MUX_SIMPLE", "ALWAYS"),
        yaw_rate=("MUX_NESTED", "LEAF_B3"), lat_accel=("MUX_NESTED", "LEAF_C")))
    simple = [bytes([page | 0x10, 0x27, 0, 0, 0, 0, 1, 0]) for page in (0, 1, 2, 1)]  # SPEED_1 raw 0x271
    # MUX_NESTED: MUX_A bits 0-1, MUX_B bits 2-3, MUX_C byte 4, LEAF_B3 bits 8-31, LEAF_C bits 40-59
    nested = [
        bytes([0b1101, 2, 0, 0, 0, 7, 0, 0]),  # A=1, B=3: LEAF_B3 = 2 * 0.5
        bytes([0b0101, 2, 0, 0, 0, 7, 0, 0]),  # A=1, B=1: neither
        bytes([0b0010, 0, 0, 0, 9, 7, 0, 0]),  # A=2, C=9: LEAF_C = 7
        bytes([0b0011, 0, 0, 0, 10, 7, 0, 0]),  # A=3, C=10: no branch
        bytes([0b0011, 0, 0, 0, 200, 0xFF, 0xFF, 0x0F]),  # A=3, C=200: LEAF_C = -1
    ]
    stats = CanStats()
    out = decoder.decode(make_batch([512] * 4 + [514] * 5, simple + nested), stats)
    np.testing.assert_array_equal(out["speed"][0], [10_000_000, 30_000_000])
    np.testing.assert_allclose(out["speed"][1], [0x271 * 0.01] * 2)
    assert out["brake"][1].tolist() == [1.0] * 4  # not multiplexed: in every frame
    assert out["yaw_rate"][1].tolist() == [1.0]
    assert out["lat_accel"][1].tolist() == [7.0, -1.0]
    assert not stats.short and not stats.out_of_range


def test_can_fd_signals_past_byte_8(tmp_path: Path) -> None:
    decoder = CanDecoder.from_files(MUX_DBC, write_map(
        tmp_path, speed=("MUX_FD", "FD_HIGH_1"), yaw_rate=("FLOATS_FD", "DOUBLE_FD")))
    high = bytearray(64)
    high[0] = 1  # FD_PAGE = 1
    value = 12345
    word = int.from_bytes(high, "little") | (value << 403)
    fd_frame = word.to_bytes(64, "little")
    double = bytearray(64)
    double[32:40] = np.float64(-2.5).tobytes()[::-1]  # Motorola double at bytes 32..39
    fd = can_batch([515, 520], [fd_frame, bytes(double)])
    stats = CanStats()
    out = decoder.decode(fd, stats)
    assert out["speed"][1].tolist() == [2.0 * value]
    assert out["yaw_rate"][1].tolist() == [-2.5]
    # the same frames cut to classic CAN (8 bytes): too short, counted, nothing decoded
    classic = can_batch([515, 520], [fd_frame[:8], bytes(double[:8])])
    stats = CanStats()
    assert decoder.decode(classic, stats) == {}
    assert stats.short == {"speed": 1, "yaw_rate": 1}
    # a CAN FD batch whose frame says it carries 8 bytes only: too short as well
    stats = CanStats()
    assert decoder.decode(can_batch([515], [fd_frame], width=64, dlc=[8]), stats) == {}
    assert stats.short == {"speed": 1}


def test_float_signals_and_non_finite_values(tmp_path: Path) -> None:
    decoder = CanDecoder.from_files(MUX_DBC, write_map(
        tmp_path, speed=("FLOATS_LE", "SINGLE_A"), yaw_rate=("FLOATS_LE", "SINGLE_B")))
    frames = [np.array([1.5, 8.0], "<f4").tobytes(), np.array([np.nan, np.inf], "<f4").tobytes()]
    stats = CanStats()
    out = decoder.decode(make_batch([517, 517], frames), stats)
    assert out["speed"][1].tolist() == [1.5]
    assert out["yaw_rate"][1].tolist() == [8.0 * 0.5 - 3]
    assert stats.non_finite == {"speed": 1, "yaw_rate": 1}


def test_empty_batch() -> None:
    decoder = CanDecoder.from_files()
    stats = CanStats()
    assert decoder.decode(can_batch([], []), stats) == {}
    assert stats.frames == 0
