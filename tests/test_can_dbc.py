"""replay.can.dbc: strict loading, lenient retries that name each repair's line, and errors that name
the file, the line and the cause; the CLI turns them into exit 2 with one line."""

from __future__ import annotations

import logging
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from can_reference import can_batch
from conftest import random_small_drive

from replay.can import DEFAULT_DBC, CanDecoder, CanStats, load_dbc
from replay.cli import main
from replay.errors import CanConfigError, DbcError, ReplayError

HEADER = 'VERSION ""\n\nNS_ :\n\nBS_:\n\nBU_: ECU\n\n'
MESSAGE = (
    "BO_ 344 ENGINE_DATA: 8 ECU\n"
    ' SG_ XMISSION_SPEED : 0|16@1+ (0.01,0) [0|300] "km/h" ECU\n'
    ' SG_ OTHER : 16|8@1+ (1,0) [0|0] "" ECU\n\n'
)


def dbc(tmp_path: Path, body: str, name: str = "car.dbc") -> Path:
    path = tmp_path / name
    path.write_text(HEADER + body)
    return path


def line_of(path: Path, needle: str) -> int:
    return next(i for i, line in enumerate(path.read_text().splitlines(), 1) if needle in line)


def test_a_clean_file_loads_strictly() -> None:
    loaded = load_dbc(DEFAULT_DBC)
    assert not loaded.lenient and loaded.problems == () and loaded.warnings() == []


# --- lenient: each kind of problem real DBC files have (the opendbc collection) -------------------

LENIENT_CASES = {
    # Honda: a signal comment without the signal's name
    "comment without signal": (MESSAGE + 'CM_ SG_ 344 "Seems to be platform-agnostic";\n',
                               'CM_ SG_ 344', "invalid DBC syntax", "comment ignored"),
    # Hyundai: a comment on a bare number
    "comment on a number": (MESSAGE + 'CM_ 145 "Used by fuel cell cars";\n',
                            "CM_ 145", "invalid DBC syntax", "comment ignored"),
    # Chrysler: a factor written without its leading zero
    "bare fraction": (MESSAGE.replace("(0.01,0)", "(.01,-.5)"), "XMISSION_SPEED",
                      "without its leading digit", "read with a leading zero"),
    # Toyota: a comment without its closing semicolon, before a message
    "missing semicolon": ('CM_ "Front target"\n' + MESSAGE, 'CM_ "Front target"',
                          "lacks its closing ';'", "';' added"),
    # Chrysler/GM/VW: a 29-bit frame ID written without the extended flag (bit 31)
    "29-bit id not extended": (MESSAGE + "BO_ 103596083 BSM_LEFT: 8 ECU\n"
                               ' SG_ SIDE : 0|1@1+ (1,0) [0|1] "" ECU\n'
                               'CM_ SG_ 103596083 SIDE "a comment on it";\n',
                               "BO_ 103596083", "more than 11 bits", "read as a 29-bit extended ID"),
    # Toyota: a frame ID over 29 bits
    "id over 29 bits": (MESSAGE + "BO_ 1075054137 HUGE: 8 ECU\n SG_ X : 0|8@1+ (1,0) [0|0] \"\" ECU\n\n",
                        "BO_ 1075054137", "more than 29 bits", "message HUGE and its 1 signals ignored"),
    # GM/Tesla/Rivian: value descriptions for a signal the message does not have
    "unused VAL_": (MESSAGE + 'VAL_ 344 NO_SUCH_SIGNAL 1 "on" 0 "off" ;\n', "VAL_ 344 NO_SUCH",
                    "which no message defines", "ignored"),
    # Mazda: a message name starting with a digit
    "message name with a digit first": (MESSAGE + "BO_ 1275 2017_5: 8 ECU\n"
                                        ' SG_ Y : 0|8@1+ (1,0) [0|0] "" ECU\n\n', "BO_ 1275",
                                        "invalid DBC syntax", "message 2017_5 and its 1 signals ignored"),
    # PSA: a signal name starting with a digit
    "signal name with a digit first": (MESSAGE.replace(" SG_ OTHER", " SG_ 0_COUNTER"), "0_COUNTER",
                                       "invalid DBC syntax",
                                       "signal 0_COUNTER of message ENGINE_DATA ignored"),
    # VW/Hyundai/Toyota: overlapping signals (strict only)
    "overlapping signals": (MESSAGE.replace("16|8@1+", "8|8@1+"), "BO_ 344", "overlapping",
                            "loaded without the strict checks"),
    # Mazda/Ford: a signal past the message's length (strict only)
    "signal past the length": (MESSAGE.replace("16|8@1+", "60|8@1+"), "BO_ 344", "does not fit",
                               "loaded without the strict checks"),
    # a string left open: the parser errs lines later, where the string ends
    "unbalanced quote": (MESSAGE.replace('(1,0) [0|0] ""', '(1,0) [0|0] "') + "BO_ 400 NEXT: 8 ECU\n"
                         ' SG_ N : 0|8@1+ (1,0) [0|0] "" ECU\n\n', 'SG_ OTHER',
                         "does not end", "signal OTHER of message ENGINE_DATA ignored"),
    # a signal line cut short: the parser errs at the next statement
    "incomplete signal": (MESSAGE.replace(' (1,0) [0|0] "" ECU', " (1,0) [0|") + "BO_ 400 NEXT: 8 ECU\n"
                          ' SG_ N : 0|8@1+ (1,0) [0|0] "" ECU\n\n', "SG_ OTHER", "incomplete",
                          "signal OTHER of message ENGINE_DATA ignored"),
    # a stray line between statements
    "stray text": (MESSAGE + "this line is not DBC\n", "this line", "invalid DBC syntax",
                   "text outside any statement ignored"),
}


@pytest.mark.parametrize("case", LENIENT_CASES, ids=list(LENIENT_CASES))
def test_lenient_retry_names_the_line_and_the_reason(tmp_path: Path, case: str) -> None:
    body, needle, reason, action = LENIENT_CASES[case]
    path = dbc(tmp_path, body)
    loaded = load_dbc(path)
    assert loaded.lenient
    warnings = loaded.warnings()
    assert len(warnings) == 1, warnings
    assert warnings[0].startswith(f"{path}:{line_of(path, needle)}: "), warnings[0]
    assert reason in warnings[0] and action in warnings[0], warnings[0]
    # the rest of the file is intact: the reference signal still decodes
    message = loaded.database.get_message_by_name("ENGINE_DATA")
    assert message.get_signal_by_name("XMISSION_SPEED").length == 16


def test_duplicate_messages_are_said_once_with_their_line(tmp_path: Path,
                                                          caplog: pytest.LogCaptureFixture) -> None:
    twin = MESSAGE.replace("ENGINE_DATA", "ENGINE_TWIN")
    path = dbc(tmp_path, MESSAGE + MESSAGE.replace("344", "345") + twin)
    with caplog.at_level(logging.WARNING):
        loaded = load_dbc(path)
    assert not loaded.lenient and not caplog.records  # cantools' own warnings are not printed
    name, frame = loaded.warnings()
    assert name == f"{path}:{line_of(path, 'BO_ 345')}: DBC message name ENGINE_DATA is defined twice: " \
                   "the last definition is used"
    assert frame.startswith(f"{path}:{line_of(path, 'ENGINE_TWIN')}: DBC frame ID 0x158 is defined by "
                            "messages ENGINE_DATA and ENGINE_TWIN")


def test_repairs_keep_their_meaning(tmp_path: Path) -> None:
    body = (MESSAGE.replace("(0.01,0)", "(.25,-.5)") + 'CM_ "no semicolon"\n'
            + "BO_ 103596083 BSM_LEFT: 8 ECU\n SG_ SIDE : 0|1@1+ (1,0) [0|1] \"\" ECU\n\n"
            + 'CM_ SG_ 344 "no name";\n' + 'VAL_ 103596083 SIDE 1 "on" 0 "off" ;\n')
    loaded = load_dbc(dbc(tmp_path, body))
    speed = loaded.database.get_message_by_name("ENGINE_DATA").get_signal_by_name("XMISSION_SPEED")
    assert (speed.scale, speed.offset) == (0.25, -0.5)
    bsm = loaded.database.get_message_by_name("BSM_LEFT")
    assert bsm.is_extended_frame and bsm.frame_id == 103596083
    assert bsm.get_signal_by_name("SIDE").conversion.choices == {1: "on", 0: "off"}  # the VAL_ followed it
    assert len(loaded.warnings()) == 4


def test_many_problems_of_one_kind_make_one_line(tmp_path: Path) -> None:
    body = MESSAGE + "".join(f'CM_ SG_ 344 "comment {i}";\n' for i in range(6))
    path = dbc(tmp_path, body)
    (line,) = load_dbc(path).warnings()
    first = line_of(path, "comment 0")
    assert line.startswith(f"{path}:{first}: ")
    assert f"(and 5 more like it, lines {first + 1}, {first + 2}, {first + 3}, ...)" in line


def test_a_map_naming_what_lenient_loading_dropped_says_so(tmp_path: Path) -> None:
    path = dbc(tmp_path, MESSAGE.replace(" SG_ OTHER", " SG_ 0_OTHER"))
    signals = tmp_path / "map.toml"
    signals.write_text('[signals.speed]\nmessage = "ENGINE_DATA"\nsignal = "0_OTHER"\n')
    with pytest.raises(CanConfigError, match=rf"map\.toml:1: .*'0_OTHER', which {path}:\d+ defines in a "
                                             r"statement that could not be read"):
        CanDecoder.from_files(path, signals)


def test_lenient_decoder_decodes_and_logs_its_warnings_once(tmp_path: Path,
                                                          caplog: pytest.LogCaptureFixture) -> None:
    path = tmp_path / "reference_with_a_bad_comment.dbc"
    path.write_text(DEFAULT_DBC.read_text() + 'CM_ SG_ 344 "Seems to be platform-agnostic";\n')
    with caplog.at_level(logging.WARNING, logger="replay.can"):
        decoder = CanDecoder.from_files(path)
    assert [r.getMessage() for r in caplog.records] == list(decoder.warnings)
    assert len(decoder.warnings) == 1 and "comment ignored" in decoder.warnings[0]
    speed = (10000).to_bytes(2, "little") + bytes(6)
    out = decoder.decode(can_batch([344], [speed]), CanStats())
    np.testing.assert_allclose(out["speed"][1], [100 * 0.2777778])


# --- failures: file, line, cause ------------------------------------------------------------------


@pytest.mark.parametrize(
    ("content", "line", "cause"),
    [
        ("this is not a DBC at all {{{", 1, "invalid syntax"),
        ("\x00\x01\x02 binary junk", 1, "invalid syntax"),
        (HEADER.replace("BU_: ECU", "BU_: ECU ,,, !!"), 7, "invalid syntax"),
        (HEADER, None, "defines no CAN messages"),
        ("", None, "empty file"),
        ("\n  \n", None, "empty file"),
    ],
    ids=["text", "binary", "broken header", "no messages", "empty", "blank"],
)
def test_unreadable_dbc_names_file_line_and_cause(tmp_path: Path, content: str, line: int | None,
                                                 cause: str) -> None:
    path = tmp_path / "bad.dbc"
    path.write_text(content)
    with pytest.raises(DbcError) as err:
        load_dbc(path)
    message = str(err.value)
    assert message.startswith(f"{path}:{line}: " if line else f"{path}: "), message
    assert cause in message.lower() or cause in message, message
    assert "\n" not in message
    assert isinstance(err.value, CanConfigError) and isinstance(err.value, ReplayError)


def test_damaged_dbc_files_load_or_fail_with_one_line(tmp_path: Path, rng: np.random.Generator) -> None:
    """Seeded mutations of the reference DBC (cut, insert, duplicate lines): each loads (strictly or
    leniently) or is a DbcError of one line naming the file, quickly; never another exception."""
    import time

    source = DEFAULT_DBC.read_text()
    tokens = ['"', ";", ":", "|", "@", "(", ")", "[", " ", "\n", "BO_ ", "SG_ ", "CM_ ", "\x00", "9" * 12,
              ".", "m1"]
    outcomes: dict[str, int] = {}
    path = tmp_path / "damaged.dbc"
    for _ in range(80):
        text = source
        for _ in range(int(rng.integers(1, 4))):
            at = int(rng.integers(0, len(text)))
            kind = rng.integers(0, 3)
            if kind == 0:
                text = text[:at] + text[at + int(rng.integers(1, 20)):]
            elif kind == 1:
                text = text[:at] + str(rng.choice(tokens)) + text[at:]
            else:
                lines = text.split("\n")
                lines.insert(int(rng.integers(0, len(lines))), lines[int(rng.integers(0, len(lines)))])
                text = "\n".join(lines)
        path.write_text(text)
        started = time.perf_counter()
        try:
            loaded = load_dbc(path)
            outcome = "lenient" if loaded.lenient else "strict"
            assert all(line.startswith(str(path)) and "\n" not in line for line in loaded.warnings())
        except DbcError as err:
            outcome = "error"
            assert str(err).startswith(str(path)) and "\n" not in str(err), str(err)
        assert time.perf_counter() - started < 5.0
        outcomes[outcome] = outcomes.get(outcome, 0) + 1
    assert outcomes.get("lenient", 0) > 20, outcomes


def test_missing_and_directory(tmp_path: Path) -> None:
    with pytest.raises(DbcError, match=r"nope\.dbc: no such DBC file"):
        load_dbc(tmp_path / "nope.dbc")
    with pytest.raises(DbcError, match="is a directory"):
        load_dbc(tmp_path)


# --- through the CLI ------------------------------------------------------------------------------


@pytest.fixture
def _fresh_logging() -> Iterator[None]:
    """main() configures the root logger with the stderr of the moment: let it (see run_cli in
    test_cli.py), and undo it afterwards."""
    root = logging.getLogger()
    saved = (root.handlers[:], root.level)
    yield
    root.handlers[:], root.level = saved[0], saved[1]


def run_main(argv: list[str]) -> int:
    logging.getLogger().handlers.clear()  # let basicConfig bind this test's stderr
    return main(argv)


@pytest.mark.usefixtures("_fresh_logging")
def test_cli_bad_dbc_exits_2_with_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                           rng: np.random.Generator) -> None:
    drive = random_small_drive(rng, seconds=1.0).write(tmp_path / "drive.mcap")
    bad = dbc(tmp_path, MESSAGE + "BU_: ,,,\n")  # a second, broken node list
    code = run_main([str(drive), "--dbc", str(bad), "-o", str(tmp_path / "out.rrd")])
    err = capsys.readouterr().err
    errors = [line for line in err.splitlines() if line.startswith("replay: error:")]
    assert code == 2, err
    assert len(errors) == 1 and f"{bad}:{line_of(bad, 'BU_: ,,,')}:" in errors[0], err
    assert "Traceback" not in err
    assert not (tmp_path / "out.rrd").exists()


@pytest.mark.usefixtures("_fresh_logging")
def test_cli_lenient_dbc_runs_and_warns_once(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                            rng: np.random.Generator) -> None:
    drive = random_small_drive(rng, seconds=2.0).write(tmp_path / "drive.mcap")
    lenient = tmp_path / "lenient.dbc"
    lenient.write_text(DEFAULT_DBC.read_text() + 'CM_ SG_ 344 "Seems to be platform-agnostic";\n')
    code = run_main([str(drive), "--dbc", str(lenient), "-o", str(tmp_path / "out.rrd")])
    err = capsys.readouterr().err
    assert code == 0, err
    mentions = [line for line in err.splitlines() if str(lenient) in line]
    assert len(mentions) == 1 and "comment ignored" in mentions[0], err
    assert (tmp_path / "out.rrd").exists()
