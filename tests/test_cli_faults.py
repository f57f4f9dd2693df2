"""The CLI-level fault-injection suite (issue 10): bad side files and bad command-line values.

Each case builds its bad input from a real file with the seeded generator (``REPLAY_TEST_SEED``),
runs the real command in-process and asserts the contract: exit 0 with exactly one warning about
the fault (printed once, and logged once into the recording when there is one), or exit 2 with
one line naming the file (or the option); never a traceback, within a time bound, with the test
process's peak memory under a bound. The drive-reading faults (cut and corrupt containers, rogue
timestamps) are the reader's suite; here the drive is the bundled ``short_city`` drive with the
Helsinki map beside it.
"""

from __future__ import annotations

import dataclasses
import json
import os
import resource
import shutil
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest
from cli_helpers import (
    RECORDINGS,
    Stopwatch,
    Workspace,
    assert_bad_input,
    error_lines,
    run_cli,
    warning_lines,
)
from rrd_helpers import read_recording

from replay import entities as ep
from replay.drive_writer import DriveWriter
from replay.records import CameraImage, CanBatch, GpsFix, TextMessage
from replay.sources import open_drive

#: Every case ends within this (seconds; the machine is shared, a case takes 0.1-2 s alone).
TIME_BOUND_S = 60.0
#: The test process's peak resident memory stays under this (the issue's bound: < 1 GB per run;
#: this process also holds pytest, rerun and every module imported by the other tests).
PEAK_RSS_BOUND = 2 << 30


@dataclass(frozen=True)
class Bad:
    """Exit 2; the one error line names each of *names* (files or options)."""

    names: tuple[str, ...]


@dataclass(frozen=True)
class Warn:
    """Exit 0; exactly one warning line, containing *text* and naming each of *names*."""

    text: str
    names: tuple[str, ...] = ()
    stdout: str = ""


@dataclass(frozen=True)
class Ok:
    """Exit 0 and no warning."""

    stdout: str = ""


Expected = Bad | Warn | Ok
Build = Callable[[Workspace, np.random.Generator], tuple[list[str | Path], Expected]]


@dataclass(frozen=True)
class Case:
    name: str
    build: Build
    owner: str = ""  # a part of issue 10 another engineer is fixing: xfail until it lands
    marks: tuple[pytest.MarkDecorator, ...] = field(default=())


CASES: list[Case] = []


def case(name: str, owner: str = "") -> Callable[[Build], Build]:
    def register(build: Build) -> Build:
        CASES.append(Case(name, build, owner))
        return build

    return register


def _bytes(rng: np.random.Generator, n: int) -> bytes:
    return rng.integers(0, 256, n, dtype=np.uint8).tobytes()


def _side(ws: Workspace, name: str) -> Path:
    return ws.root / "side" / name


# ---- the vehicle: DBC and signal map ---------------------------------------------------------------


@case("dbc: random bytes")
def _(ws, rng):
    ws.dbc.write_bytes(_bytes(rng, 400))
    return [ws.drive, "--dbc", ws.dbc], Bad((str(ws.dbc),))


@case("dbc: cut part-way")
def _(ws, rng):
    text = ws.dbc.read_bytes()
    ws.dbc.write_bytes(text[: int(len(text) * rng.uniform(0.1, 0.6))])
    return [ws.drive, "--dbc", ws.dbc], Bad((str(ws.dbc),))


@case("dbc: empty")
def _(ws, rng):
    ws.dbc.write_bytes(b"")
    return [ws.drive, "--dbc", ws.dbc], Bad((str(ws.dbc),))


@case("dbc: a FIFO (would hang the loader)")
def _(ws, rng):
    fifo = _side(ws, "vehicle.dbc")
    os.mkfifo(fifo)
    return [ws.drive, "--dbc", fifo], Bad((str(fifo), "FIFO"))


@case("signal map: empty")
def _(ws, rng):
    ws.signals.write_text("")
    return [ws.drive, "--signals", ws.signals], Bad((str(ws.signals),))


@case("signal map: not UTF-8")
def _(ws, rng):
    ws.signals.write_bytes(b"\xff\xfe" + _bytes(rng, 200))
    return [ws.drive, "--signals", ws.signals], Bad((str(ws.signals),))


@case("signal map: misspelt key (scael)")
def _(ws, rng):
    ws.signals.write_text(ws.signals.read_text().replace("scale =", "scael =", 1))
    return [ws.drive, "--signals", ws.signals], Bad((str(ws.signals), "scael"))


@case("signal map: scale = nan")
def _(ws, rng):
    text = ws.signals.read_text()
    start = text.index("scale =")
    end = text.index("\n", start)
    ws.signals.write_text(text[:start] + "scale = nan" + text[end:])
    return [ws.drive, "--signals", ws.signals], Bad((str(ws.signals),))


# ---- labels ----------------------------------------------------------------------------------------


@case("labels: UTF-8 byte-order mark (a spreadsheet's export)")
def _(ws, rng):
    ws.labels.write_bytes(b"\xef\xbb\xbf" + ws.labels.read_bytes())
    return [ws.drive], Ok(stdout="events detected 4/4")


def _rows(ws: Workspace) -> list[list[str]]:
    return [line.split(",") for line in ws.labels.read_text().splitlines()[1:]]


def _write_rows(ws: Workspace, rows: list[list[str]]) -> None:
    ws.labels.write_text("start_ns,end_ns,maneuver\n" + "".join(",".join(r) + "\n" for r in rows))


BAD_ROWS: dict[str, Callable[[list[str], list[str]], list[str]]] = {
    "a time that is not an integer": lambda row, prev: [row[0] + ".5", row[1], row[2]],
    "two fields": lambda row, prev: row[:2],
    "an unknown maneuver": lambda row, prev: [row[0], row[1], "Wheelie"],
    "an end before its start": lambda row, prev: [row[1], row[0], row[2]],
    "an overlap with the row before": lambda row, prev: [str(int(prev[1]) - 1), row[1], row[2]],
}


@case("labels: one bad row (seeded: which row, which fault)")
def _(ws, rng):
    rows = _rows(ws)
    i = int(rng.integers(1, len(rows)))
    fault = sorted(BAD_ROWS)[int(rng.integers(len(BAD_ROWS)))]
    rows[i] = BAD_ROWS[fault](rows[i], rows[i - 1])
    _write_rows(ws, rows)
    return [ws.drive], Bad((f"{ws.labels}:{i + 2}",))


@case("labels: on another clock (no overlap with the drive)")
def _(ws, rng):
    shift = int(rng.integers(1, 100)) * 86_400 * 10**9  # whole days off, as a wrong epoch would be
    _write_rows(ws, [[str(int(a) - shift), str(int(b) - shift), m] for a, b, m in _rows(ws)])
    return [ws.drive], Bad((str(ws.labels), str(ws.drive), "no labelled interval overlaps"))


@case("labels: partly outside the drive")
def _(ws, rng):
    rows = _rows(ws)
    first = int(rows[0][0])
    rows.insert(0, [str(first - 10**12), str(first - 10**12 + 10**9), "Stop"])  # before the drive
    _write_rows(ws, rows)
    return [ws.drive], Ok(stdout="events detected 4/4")  # an interval no frame falls in is not scored


@case("labels: not UTF-8")
def _(ws, rng):
    ws.labels.write_bytes(ws.labels.read_bytes() + b"\xe9t\xe9\n")
    return [ws.drive], Bad((str(ws.labels), "UTF-8"))


@case("labels: a FIFO given with --labels")
def _(ws, rng):
    fifo = _side(ws, "truth.csv")
    os.mkfifo(fifo)
    return [ws.drive, "--labels", fifo], Bad((str(fifo), "FIFO"))


# ---- models ----------------------------------------------------------------------------------------


@case("models: cut at a seeded offset")
def _(ws, rng):
    data = ws.models.read_bytes()
    ws.models.write_bytes(data[: int(rng.integers(1, len(data) - 1))])
    return [ws.drive, "--models", ws.models], Bad((str(ws.models),))


@case("models: 16 bytes flipped at seeded places")
def _(ws, rng):
    data = bytearray(ws.models.read_bytes())
    for i in rng.integers(len(data) // 10, len(data) * 9 // 10, 16):
        data[i] ^= 0xFF
    ws.models.write_bytes(bytes(data))
    return [ws.drive, "--models", ws.models], Bad((str(ws.models),))


@case("models: random bytes")
def _(ws, rng):
    ws.models.write_bytes(_bytes(rng, 5000))
    return [ws.drive, "--models", ws.models], Bad((str(ws.models),))


@case("models: a directory")
def _(ws, rng):
    folder = _side(ws, "models_dir.npz")
    folder.mkdir()
    return [ws.drive, "--models", folder], Bad((str(folder), "directory"))


# ---- maps ------------------------------------------------------------------------------------------


@case("map: --map of another city")
def _(ws, rng):
    return [ws.drive, "--map", ws.other_map], Warn("does not cover the drive", (str(ws.other_map),),
                                                   stdout="map: none")


@case("map: only a map of another city beside the drive")
def _(ws, rng):
    ws.map_beside.unlink()
    shutil.copyfile(ws.other_map, ws.root / ws.other_map.name)
    # the models use map features: the warning says that they lose their accuracy without a map
    return [ws.drive], Warn("no map beside the drive contains its first fix",
                            (str(ws.drive), "the models use map features"), stdout="map: none")


@case("map: --map of random bytes")
def _(ws, rng):
    bad = _side(ws, "area.osm.pbf")
    bad.write_bytes(_bytes(rng, 3000))
    return [ws.drive, "--map", bad], Bad((str(bad),))


@case("map: the map beside the drive cut part-way")
def _(ws, rng):
    data = ws.map_beside.read_bytes()
    ws.map_beside.write_bytes(data[: int(len(data) * rng.uniform(0.2, 0.8))])
    return [ws.drive], Bad((str(ws.map_beside),))


# ---- settings and the DSS configuration ------------------------------------------------------------


@case("--config: unknown key")
def _(ws, rng):
    ws.config.write_text("[dss]\nwindow_s = 3.0\nwindow_seconds = 2.0\n")
    return [ws.drive, "--config", ws.config], Bad((f"{ws.config}:3", "window_seconds"))


@case("--config: nan")
def _(ws, rng):
    ws.config.write_text("[align]\nrate_hz = nan\n")
    return [ws.drive, "--config", ws.config], Bad((f"{ws.config}:2", "finite"))


@case("--config: unknown section")
def _(ws, rng):
    ws.config.write_text("[dsss]\nmode = 'reset'\n")
    return [ws.drive, "--config", ws.config], Bad((f"{ws.config}:1", "[dsss]"))


@case("--config: a value of the wrong type")
def _(ws, rng):
    ws.config.write_text("[dss]\nmode = 3\n")
    return [ws.drive, "--config", ws.config], Bad((f"{ws.config}:2",))


@case("--config: a value out of its range (css, a foreign section)")
def _(ws, rng):
    ws.config.write_text("[css]\nmax_predict_step_s = 0.0\n")
    return [ws.drive, "--config", ws.config], Bad((f"{ws.config}:2", "out of range"))


@case("--config: not UTF-8")
def _(ws, rng):
    ws.config.write_bytes(_bytes(rng, 100) + b"\xff")
    return [ws.drive, "--config", ws.config], Bad((str(ws.config),))


@case("--config: a byte-order mark")
def _(ws, rng):
    ws.config.write_bytes(b"\xef\xbb\xbf[dss]\nwindow_s = 2.0\n")
    return [ws.drive, "--config", ws.config], Ok()


@case("--config: a device that never ends (/dev/zero)")
def _(ws, rng):
    return [ws.drive, "--config", "/dev/zero"], Bad(("/dev/zero", "character device"))


@case("--dss-config: random bytes")
def _(ws, rng):
    ws.dss_config.write_bytes(_bytes(rng, 300))
    return [ws.drive, "--dss-config", ws.dss_config], Bad((str(ws.dss_config),))


# ---- the drive argument ----------------------------------------------------------------------------


@case("drive: a FIFO (would hang the reader)")
def _(ws, rng):
    fifo = ws.root / "live.mcap"
    os.mkfifo(fifo)
    return [fifo], Bad((str(fifo), "FIFO"))


@case("drive: a character device")
def _(ws, rng):
    return ["/dev/zero", "-o", ws.root / "zero.rrd"], Bad(("/dev/zero", "character device"))


@case("drive: cut at a seeded offset (the reader warns as it reads and lists it at the end)")
def _(ws, rng):
    data = ws.drive.read_bytes()
    ws.drive.write_bytes(data[: int(len(data) * rng.uniform(0.4, 0.9))])
    return [ws.drive], Warn("truncated", (str(ws.drive),))


# ---- command-line values ---------------------------------------------------------------------------


def _cli(name: str, *argv: str, names: tuple[str, ...]) -> None:
    @case(f"option: {name}")
    def _(ws, rng):
        args: list[str | Path] = [a if a != "DRIVE" else ws.drive for a in argv]
        if "train" not in argv and "eval" not in argv:
            args = [ws.drive, *args]
        return args, Bad(names)


for _value in ("inf", "1e7", "0", "nan", "-1", "ten"):
    _cli(f"--rate {_value}", "--rate", _value, names=("--rate", _value))
for _value in ("1e12", "inf", "nan", "-1"):
    _cli(f"--window {_value}", "--window", _value, names=("--window", _value))
_cli("eval --rate 1e7", "eval", "DRIVE", "--rate", "1e7", names=("--rate",))
_cli("--set align.rate_hz=inf", "--set", "align.rate_hz=inf", names=("align.rate_hz",))
_cli("--set css.gps_sigma_m=-1", "--set", "css.gps_sigma_m=-1", names=("css.gps_sigma_m", "out of range"))
_cli("--set nope.key=1", "--set", "nope.key=1", names=("nope.key",))
_cli("--ecs Foo (not a state of the DSS configuration)", "--ecs", "Foo", names=("--ecs", "Foo"))
_cli("--tcs Bar", "--tcs", "Bar", names=("--tcs", "Bar"))
_cli("--bind a host name", "--serve", "--bind", "example.org", names=("--bind", "example.org"))
_cli("--topic gps=/none", "--topic", "gps=/none", names=("/none",))
_cli("train --seed -1", "train", "DRIVE", "-o", "m.npz", "--seed", "-1", names=("--seed",))
_cli("train --seed 2**32", "train", "DRIVE", "-o", "m.npz", "--seed", str(2**32), names=("--seed",))
_cli("train --states 0", "train", "DRIVE", "-o", "m.npz", "--states", "0", names=("--states",))
_cli("train --mix 0", "train", "DRIVE", "-o", "m.npz", "--mix", "0", names=("--mix",))
_cli("train --min-examples 0", "train", "DRIVE", "-o", "m.npz", "--min-examples", "0",
     names=("--min-examples",))


# ---- GPS ------------------------------------------------------------------------------------------


def rewrite_gps(source: Path, target: Path, fix: Callable[[int, GpsFix], GpsFix]) -> Path:
    """*source* rewritten with the real writer, every GPS fix passed through ``fix(index, fix)``."""
    with open_drive(source) as drive, DriveWriter(target, "mcap") as writer:
        n = 0
        for record in drive.records():
            if isinstance(record, GpsFix):
                writer.write_gps(fix(n, record))
                n += 1
            elif isinstance(record, CanBatch):
                writer.write_can_batch(record.t_ns, record.can_id, record.data[:, :8], record.is_extended,
                                       record.dlc)
            elif isinstance(record, CameraImage):
                writer.write_image(record)
            elif isinstance(record, TextMessage):
                writer.write_text(record)
    return target


@case("gps: no valid fix at all (status -1 throughout)")
def _(ws, rng):
    drive = rewrite_gps(ws.drive, ws.root / "nofix.mcap", lambda i, f: dataclasses.replace(f, status=-1))
    ws.drive.unlink()
    return [drive, "--labels", ws.labels], Warn("no valid GPS fix", (str(drive),), stdout="map: none")


@case("gps: the first fixes at (0, 0) (a receiver before its first lock)")
def _(ws, rng):
    zeros = int(rng.integers(5, 40))
    drive = rewrite_gps(ws.drive, ws.root / "zero_first.mcap",
                        lambda i, f: dataclasses.replace(f, lat=0.0, lon=0.0) if i < zeros else f)
    ws.drive.unlink()
    return [drive, "--labels", ws.labels], Warn(f"{zeros} of", (str(drive), "(0, 0)"), stdout="map: yes")


@case("gps: the first fixes NaN or out of range (a projection origin that cannot be)")
def _(ws, rng):
    bad = [dict(lat=float("nan")), dict(lon=float("inf")), dict(lat=95.0), dict(lon=-200.0)]
    count = int(rng.integers(4, 30))
    drive = rewrite_gps(ws.drive, ws.root / "bad_first.mcap",
                        lambda i, f: dataclasses.replace(f, **bad[i % 4]) if i < count else f)
    ws.drive.unlink()
    return [drive, "--labels", ws.labels], Warn(f"{count} of", (str(drive), "non-finite"), stdout="map: yes")


# ---- running the cases -----------------------------------------------------------------------------


def _params() -> list[object]:
    params: list[object] = []
    for c in CASES:
        marks = [pytest.mark.xfail(reason=f"issue 10, {c.owner}", strict=False)] if c.owner else []
        params.append(pytest.param(c, id=c.name, marks=marks))
    return params


@pytest.mark.parametrize("fault", _params())
def test_fault(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, rng: np.random.Generator, fault: Case
) -> None:
    ws = Workspace.make(tmp_path / "ws")
    argv, expected = fault.build(ws, rng)
    if argv and argv[0] not in ("train", "eval") and "-o" not in argv:
        argv = [*argv, "-o", ws.root / "out.rrd"]
    with Stopwatch() as watch:
        run = run_cli(capsys, *argv)
    code, out, err = run
    assert "Traceback" not in err, err
    assert watch.seconds < TIME_BOUND_S, f"{fault.name}: {watch.seconds:.1f} s"
    assert resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024 < PEAK_RSS_BOUND
    if isinstance(expected, Bad):
        assert_bad_input(run, *expected.names)
        assert not (ws.root / "out.rrd").exists()
        return
    assert code == 0, err
    assert error_lines(err) == [], err
    warnings = warning_lines(err)
    if isinstance(expected, Ok):
        assert warnings == [], err
    else:
        assert len(warnings) == 1, err
        assert expected.text in warnings[0] and all(n in warnings[0] for n in expected.names), warnings[0]
        logged = _logged_warnings(ws.root / "out.rrd")
        assert [w for w in logged if expected.text in w] == [warnings[0].removeprefix("replay: WARNING: ")]
    assert expected.stdout in out, out


def _logged_warnings(recording: Path) -> list[str]:
    rows = read_recording(recording)[ep.DSS_EVENTS].rows
    return [row["TextLog:text"][0] for row in rows if row["TextLog:level"] == ["WARN"]]


def test_a_bom_changes_no_figure(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    """Labels with a byte-order mark score exactly as the same labels without one."""
    ws = Workspace.make(tmp_path / "ws")
    code, plain, err = run_cli(capsys, "eval", ws.drive, "--json")
    assert code == 0, err
    ws.labels.write_bytes(b"\xef\xbb\xbf" + ws.labels.read_bytes())
    code, bom, err = run_cli(capsys, "eval", ws.drive, "--json")
    assert code == 0, err
    assert json.loads(bom) == json.loads(plain)


def test_every_fault_class_is_covered() -> None:
    """The suite keeps a case for each class of side file and value the issue lists."""
    names = " ".join(c.name for c in CASES)
    for needed in ("dbc:", "signal map:", "labels: UTF-8 byte-order", "labels: one bad row",
                   "another clock", "models: cut", "models: 16 bytes flipped", "--map of another city",
                   "--config: unknown key", "--config: nan", "--rate inf", "--rate 1e7", "--window 1e12",
                   "FIFO", "no valid fix", "(0, 0)", "NaN or out of range"):
        assert needed in names, needed
    assert (RECORDINGS / "short_city.mcap").is_file()


def test_a_damaged_drive_whose_labels_are_all_in_the_lost_part_is_replayed_without_truth(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    """Cut after its first chunk, the drive's labels (all near its end) overlap nothing that could be
    read. ``replay`` still writes the recording of what was read, without ground truth, and says
    why (was: exit 2, nothing written); ``eval`` refuses the drive and says the drive is damaged."""
    ws = Workspace.make(tmp_path / "ws")
    with open_drive(ws.drive) as drive:
        end_ns = drive.end_ns
    ws.labels.write_text(f"start_ns,end_ns,maneuver\n{end_ns - 3 * 10**9},{end_ns - 10**9},LeftTurn\n")
    blob = ws.drive.read_bytes()
    ws.drive.write_bytes(blob[: len(blob) * 2 // 5])  # the first of its two chunks
    out = ws.root / "out.rrd"
    code, _, err = run_cli(capsys, ws.drive, "-o", out)
    assert code == 0, err
    warnings = warning_lines(err)
    assert any("read only in part" in w for w in warnings), err
    assert any(str(ws.labels) in w and "could be read only in part" in w and "no ground truth" in w
               for w in warnings), err
    assert out.is_file()
    assert not read_recording(out)[ep.TRUTH_MANEUVER].rows  # no ground truth logged
    code, _, err = run_cli(capsys, "eval", ws.drive)
    assert code == 2
    assert any("could be read only in part" in line for line in error_lines(err)), err
