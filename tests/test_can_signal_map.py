"""replay.can.signal_map: every key and value of the signal map is checked, and every error names
the file and the line (an unknown key used to be ignored, so km/h could be read as m/s)."""

from __future__ import annotations

from pathlib import Path

import pytest

from replay.can import DEFAULT_DBC, DEFAULT_SIGNALS, CanDecoder, load_signal_map
from replay.errors import CanConfigError, SignalMapError

DATA = Path(__file__).parent / "data" / "can"
SPEED = '[signals.speed]\nmessage = "ENGINE_DATA"\nsignal = "XMISSION_SPEED"\n'


def write(tmp_path: Path, text: str, name: str = "map.toml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def test_the_reference_map_loads() -> None:
    entries = load_signal_map(DEFAULT_SIGNALS)
    assert {e.canonical for e in entries} >= {"speed", "yaw_rate", "turn_left"}
    speed = next(e for e in entries if e.canonical == "speed")
    assert (speed.message, speed.signal, speed.scale, speed.offset) == ("ENGINE_DATA", "XMISSION_SPEED",
                                                                       0.2777778, 0.0)
    assert speed.where.startswith(f"{DEFAULT_SIGNALS}:")


@pytest.mark.parametrize(
    ("text", "line", "pattern"),
    [
        (SPEED + "scael = 0.27\n", 4, r"unknown key 'scael' \(did you mean 'scale'\?\)"),
        (SPEED + "scale = nan\n", 4, r"scale must be finite, not nan"),
        (SPEED + "offset = -inf\n", 4, r"offset must be finite, not -inf"),
        (SPEED + "scale = inf\n", 4, r"scale must be finite"),
        (SPEED + 'scale = "0.27"\n', 4, r"scale must be a number, not '0.27'"),
        (SPEED + "offset = true\n", 4, r"offset must be a number, not True"),
        (SPEED + "scale = [1]\n", 4, r"scale must be a number"),
        (SPEED + "scale = 0\n", 4, r"scale must not be 0"),
        (SPEED.replace('"XMISSION_SPEED"', "3"), 3, r"signal must be a non-empty string, not 3"),
        (SPEED.replace('"ENGINE_DATA"', '""'), 2, r"message must be a non-empty string"),
        ('[signals.speed]\nsignal = "XMISSION_SPEED"\n', 1, r"lacks 'message'"),
        (SPEED + '\n[signals.sped]\nmessage = "A"\nsignal = "B"\n', 5,
         r"unknown canonical signal 'sped' \(did you mean 'speed'\?\)"),
        ("[signal.speed]\nmessage = 'ENGINE_DATA'\n", 1, r"unknown top-level key 'signal'"),
        (SPEED + "[extra]\nx = 1\n", 4, r"unknown top-level key 'extra'"),
        ("[signals]\nspeed = 3\n", 2, r"signals.speed must be a table"),
        ("[signals]\n", 1, r"no \[signals.<name>\] tables"),
        ("# nothing\n", 1, r"no \[signals.<name>\] tables"),
        (SPEED + "scale = = 1\n", 4, r"TOML syntax error"),
        ('[signals]\nspeed = { message = "ENGINE_DATA", signal = "XMISSION_SPEED", scael = 1 }\n', 2,
         r"unknown key 'scael'"),
        ('signals.speed.message = "ENGINE_DATA"\nsignals.speed.signal = "X"\nsignals.speed.scale = nan\n', 3,
         r"scale must be finite"),
    ],
    ids=["typo", "nan", "-inf offset", "inf", "string", "bool", "array", "zero", "int name", "empty name",
         "missing", "canonical typo", "top-level typo", "top-level extra", "not a table", "empty", "nothing",
         "syntax", "inline table", "dotted keys"],
)
def test_bad_map_names_file_line_and_key(tmp_path: Path, text: str, line: int, pattern: str) -> None:
    path = write(tmp_path, text)
    with pytest.raises(SignalMapError, match=pattern) as err:
        load_signal_map(path)
    assert str(err.value).startswith(f"{path}:{line}: "), str(err.value)
    assert "\n" not in str(err.value)
    assert isinstance(err.value, CanConfigError)


def test_a_bom_and_integers_are_fine(tmp_path: Path) -> None:
    path = tmp_path / "bom.toml"
    path.write_bytes(b"\xef\xbb\xbf" + (SPEED + "scale = 2\noffset = -1\n").encode())
    (entry,) = load_signal_map(path)
    assert (entry.scale, entry.offset) == (2.0, -1.0)


def test_unreadable_map_files(tmp_path: Path) -> None:
    with pytest.raises(SignalMapError, match=r"nope\.toml: no such signal map"):
        load_signal_map(tmp_path / "nope.toml")
    with pytest.raises(SignalMapError, match="is a directory"):
        load_signal_map(tmp_path)
    latin = tmp_path / "latin.toml"
    latin.write_bytes(b'[signals.speed]\nmessage = "\xe9"\n')
    with pytest.raises(SignalMapError, match=r"latin\.toml:2: not UTF-8"):
        load_signal_map(latin)


def test_map_naming_a_missing_message_or_signal_names_the_line_and_suggests(tmp_path: Path) -> None:
    path = write(tmp_path, "# speed\n\n" + SPEED.replace("XMISSION_SPEED", "XMISSION_SPED"))
    with pytest.raises(SignalMapError, match=rf"map\.toml:3: \[signals.speed\] names signal 'XMISSION_SPED', "
                                             rf"which message ENGINE_DATA in {DEFAULT_DBC} does not have "
                                             r"\(did you mean 'XMISSION_SPEED'\?\)"):
        CanDecoder.from_files(signals_path=path)
    path = write(tmp_path, SPEED.replace("ENGINE_DATA", "ENGINE_DAT"))
    with pytest.raises(SignalMapError, match=r"map\.toml:1: .* names message 'ENGINE_DAT', .*does not define "
                                             r"\(did you mean 'ENGINE_DATA'\?\)"):
        CanDecoder.from_files(signals_path=path)


def test_a_map_naming_a_multiplexed_signal_works(tmp_path: Path) -> None:
    path = write(tmp_path, '[signals.speed]\nmessage = "MUX_SIMPLE"\nsignal = "SPEED_1"\nscale = 0.2777778\n'
                           '[signals.yaw_rate]\nmessage = "MUX_NESTED"\nsignal = "LEAF_C"\n')
    decoder = CanDecoder.from_files(DATA / "mux_ranges_floats.dbc", path)
    assert decoder.signals == ("speed", "yaw_rate")
    assert [c.multiplexer.name for c in decoder.specs[1].layout.mux] == ["MUX_C", "MUX_A"]
    assert decoder.warnings == ()


def test_a_signal_under_an_unmarked_multiplexer_is_refused(tmp_path: Path) -> None:
    """``m`` where ``M`` was meant (a VW file has it): cantools never decodes such a signal, so a map
    naming it would silently get nothing."""
    dbc = tmp_path / "vw.dbc"
    dbc.write_text('VERSION ""\n\nNS_ :\n\nBS_:\n\nBU_: ECU\n\nBO_ 648 Motor_2: 8 ECU\n'
                   ' SG_ CODE m : 6|2@1+ (1,0) [0|3] "" ECU\n'
                   ' SG_ TORQUE m3 : 0|6@1+ (10,0) [0|630] "" ECU\n\n'
                   "SG_MUL_VAL_ 648 TORQUE CODE 3-3;\n")
    path = write(tmp_path, '[signals.long_accel]\nmessage = "Motor_2"\nsignal = "TORQUE"\n')
    with pytest.raises(SignalMapError, match=r"map\.toml:1: .*multiplexed by CODE, which the DBC does "
                                             r"not mark as a multiplexer \('M'\)"):
        CanDecoder.from_files(dbc, path)


def test_an_inverted_range_is_a_warning(tmp_path: Path) -> None:
    path = write(tmp_path, '[signals.speed]\nmessage = "RANGES"\nsignal = "INVERTED"\n')
    decoder = CanDecoder.from_files(DATA / "mux_ranges_floats.dbc", path)
    (warning,) = decoder.warnings
    assert "RANGES.INVERTED" in warning and "[10|-10]" in warning and "no range" in warning
