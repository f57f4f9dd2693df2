"""The command line's contract, exercised as a user meets it.

Every command answers ``--help``; bad input exits 2 with one line on stderr that names the file and
no traceback; a run that fails part-way leaves nothing under the output name. The commands run
in-process through :func:`replay.cli.main` (fast), plus real subprocesses for the module entry point.
Models come from ``replay train`` on a small generated drive (a session fixture), so these tests
do not depend on the shipped model file.
"""

from __future__ import annotations

import json
import logging
import os
import shutil
import subprocess
import sys
import textwrap
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from kinematics import lane_change, left_turn, right_turn, stop, straight
from rrd_helpers import (
    T0_NS,
    assert_contract_report,
    labels_path,
    read_recording,
    short_route,
    small_jpeg,
    trained_models,
    training_drives,
    write_labelled_drive,
)

from estimator.models import MetastateModels
from replay import entities as ep
from replay.cli import main
from replay.drive_writer import DriveWriter
from replay.outputs import verify_rrd
from replay.records import CameraImage

REPO = Path(__file__).resolve().parents[1]
os.environ.setdefault("RERUN_ANALYTICS", "0")

Run = tuple[int, str, str]  # exit code, stdout, stderr


@pytest.fixture(autouse=True)
def _fresh_logging() -> Iterator[None]:
    """main() configures the root logger with the stderr of the moment; undo it between tests so
    each test's captured stderr receives its own warnings (and no handler writes to a closed one)."""
    root = logging.getLogger()
    saved = (root.handlers[:], root.level)
    yield
    root.handlers[:], root.level = saved[0], saved[1]


def run_cli(capsys: pytest.CaptureFixture[str], *argv: str | Path) -> Run:
    """``replay ARGV...`` in-process: (exit code, stdout, stderr)."""
    logging.getLogger().handlers.clear()  # let basicConfig bind this test's stderr
    try:
        code = main([str(a) for a in argv])
    except SystemExit as exit_:  # argparse: --help and usage errors
        code = int(exit_.code or 0)
    out, err = capsys.readouterr()
    return code, out, err


def assert_bad_input(run: Run, names: Path | str) -> None:
    """Exit 2, exactly one error line naming *names*, and no traceback."""
    code, _, err = run
    errors = [line for line in err.splitlines() if line.startswith("replay: error:")]
    assert code == 2, err
    assert len(errors) == 1, err
    assert str(names) in errors[0], errors[0]
    assert "Traceback" not in err


@pytest.fixture(scope="session")
def corpus(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A folder with a labelled training drive and a short labelled test drive."""
    return training_drives(tmp_path_factory)


@pytest.fixture(scope="session")
def models(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A model file trained by ``replay train`` on the training drive (every metastate)."""
    return trained_models(tmp_path_factory)


@pytest.fixture
def drive(corpus: Path, tmp_path: Path) -> Path:
    """A private copy of the short labelled drive (tests add files beside it)."""
    path = tmp_path / "drive.mcap"
    path.write_bytes((corpus / "short.mcap").read_bytes())
    labels_path(path).write_bytes(labels_path(corpus / "short.mcap").read_bytes())
    return path


# --- help ------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("argv", "mentions"),
    [
        (["--help"], "--output"),
        (["train", "--help"], "--output"),
        (["eval", "--help"], "--json"),
        (["simulate", "--help"], "simulate"),
    ],
)
def test_every_command_has_help(capsys: pytest.CaptureFixture[str], argv: list[str], mentions: str) -> None:
    code, out, err = run_cli(capsys, *argv)
    assert code == 0, err
    assert out.startswith("usage: replay")
    assert mentions in out


def test_usage_error_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = run_cli(capsys, "--dss-mode", "sometimes", "x.mcap")
    assert code == 2
    assert "Traceback" not in err and "--dss-mode" in err


# --- bad input: exit 2, one line naming the file ------------------------------------------------


def test_missing_drive(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    missing = tmp_path / "nowhere.mcap"
    assert_bad_input(run_cli(capsys, missing), missing)
    assert not list(tmp_path.iterdir())


def test_text_file_is_no_bag(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    fake = tmp_path / "x.mcap"
    fake.write_text("this is not an MCAP file\n")
    assert_bad_input(run_cli(capsys, fake), fake)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x.mcap"]


def test_drive_without_gps_or_can(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    camera_only = tmp_path / "camera_only.mcap"
    jpeg = small_jpeg()
    with DriveWriter(camera_only, "mcap") as writer:
        for i in range(20):
            writer.write_image(CameraImage(T0_NS + i * 100_000_000, "", "front", jpeg, "jpeg"))
    run = run_cli(capsys, camera_only)
    assert_bad_input(run, camera_only)
    assert "neither GPS" in run[2]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["camera_only.mcap"]


def test_garbage_model_file(capsys: pytest.CaptureFixture[str], drive: Path, tmp_path: Path) -> None:
    garbage = tmp_path / "models.npz"
    garbage.write_bytes(os.urandom(4096))
    assert_bad_input(run_cli(capsys, drive, "--models", garbage), garbage)
    assert not drive.with_suffix(".rrd").exists()


def test_missing_model_file(capsys: pytest.CaptureFixture[str], drive: Path, tmp_path: Path) -> None:
    missing = tmp_path / "none.npz"
    assert_bad_input(run_cli(capsys, drive, "--models", missing), missing)


@pytest.mark.parametrize("spelling", ["same", "dotted"])
def test_output_equal_to_input_is_refused(
    capsys: pytest.CaptureFixture[str], drive: Path, models: Path, spelling: str
) -> None:
    before = drive.read_bytes()
    out = drive if spelling == "same" else drive.parent / "." / ".." / drive.parent.name / drive.name
    run = run_cli(capsys, drive, "-o", out, "--models", models)
    assert_bad_input(run, out)
    assert drive.read_bytes() == before


def test_labels_with_a_bad_row(capsys: pytest.CaptureFixture[str], drive: Path, models: Path) -> None:
    bad = drive.with_name("bad.labels.csv")
    bad.write_text(f"start_ns,end_ns,maneuver\n{T0_NS},{T0_NS + 10**9},Stop\nsoon,later,LeftTurn\n")
    run = run_cli(capsys, drive, "--labels", bad, "--models", models)
    assert_bad_input(run, bad)
    assert ":3:" in run[2]  # the line of the bad row
    assert not drive.with_suffix(".rrd").exists()


def test_eval_needs_labels(capsys: pytest.CaptureFixture[str], drive: Path, models: Path) -> None:
    labels_path(drive).unlink()
    assert_bad_input(run_cli(capsys, "eval", drive, "--models", models, "--json"), drive)


# --- a failed run leaves nothing under the output name -----------------------------------------


def _no_output(folder: Path, out: Path) -> None:
    assert not out.exists()
    leftovers = [p.name for p in folder.iterdir() if out.name in p.name]
    assert not leftovers, f"partial output left behind: {leftovers}"


def test_unknown_maneuver_in_labels_leaves_no_output(
    capsys: pytest.CaptureFixture[str], drive: Path, models: Path
) -> None:
    labels = labels_path(drive)
    start = T0_NS + 10**12 + 30 * 10**9  # after the drive's last labelled maneuver
    labels.write_text(labels.read_text() + f"{start},{start + 10**9},Wheelie\n")
    out = drive.with_name("result.rrd")
    run = run_cli(capsys, drive, "-o", out, "--models", models)
    assert_bad_input(run, labels)
    assert "Wheelie" in run[2]
    _no_output(drive.parent, out)


def test_failure_part_way_leaves_no_output(
    capsys: pytest.CaptureFixture[str], corpus: Path, models: Path, tmp_path: Path
) -> None:
    """The map beside a drive is read when the first GPS fix chooses it; a corrupt one fails the run
    after frames were already written to the (temporary) recording."""
    late_fix = tmp_path / "late_fix.mcap"
    write_labelled_drive(late_fix, short_route(), seed=5, gps_from_s=12.0)
    broken_map = tmp_path / "area.osm.pbf"
    broken_map.write_bytes(b"\x00\x00\x00\x0eOSMHeader" + os.urandom(64))
    out = tmp_path / "late_fix.rrd"
    assert_bad_input(run_cli(capsys, late_fix, "--models", models, "-q"), broken_map)
    _no_output(tmp_path, out)


def test_a_broken_map_beside_a_drive_another_map_covers_is_only_a_warning(
    capsys: pytest.CaptureFixture[str], models: Path, tmp_path: Path
) -> None:
    """One corrupt map in a folder of drives and maps must not fail the drives another map covers:
    the drive is replayed with the good map, and the broken file is named in a warning."""
    drive = tmp_path / "drive.mcap"
    write_labelled_drive(drive, short_route(), seed=5)
    broken_map = tmp_path / "a_broken.osm.pbf"  # sorts before the good one, declares no area
    broken_map.write_bytes(b"\x00\x00\x00\x0eOSMHeader" + os.urandom(64))
    shutil.copy(Path(__file__).resolve().parents[1] / "recordings" / "helsinki_centre.osm.pbf", tmp_path)
    code, _out, err = run_cli(capsys, drive, "--models", models)
    assert code == 0, err
    assert drive.with_suffix(".rrd").is_file()
    assert str(broken_map) in err and "skipped" in err
    assert "without a map" not in err


def test_train_without_map_features_writes_models_of_feature_set_1(
    capsys: pytest.CaptureFixture[str], corpus: Path, models: Path, tmp_path: Path
) -> None:
    """``replay train --without-map-features``: models for drives without a map, on the CAN and
    Kalman-state features only (the training drive has a map; its map features are left out)."""
    from estimator.features import FEATURE_SET_1

    out = tmp_path / "no_map.npz"
    code, _out, err = run_cli(capsys, "train", corpus / "train.mcap", "-o", out, "-q",
                              "--without-map-features")
    assert code == 0, err
    no_map = MetastateModels.load(out)
    assert no_map.feature_names == FEATURE_SET_1 and len(no_map.feature_units) == len(FEATURE_SET_1)
    with_map = MetastateModels.load(models)  # the same drive, every feature
    assert no_map.maneuvers == with_map.maneuvers and len(with_map.feature_names) > len(FEATURE_SET_1)
    # the twin's arbiter reads the twin's features (set 1) and was fitted with every metastate
    assert no_map.arbiter is not None and not no_map.arbiter.problems(len(FEATURE_SET_1))


def test_train_fits_the_arbiter_unless_told_not_to(
    capsys: pytest.CaptureFixture[str], corpus: Path, models: Path, drive: Path, tmp_path: Path
) -> None:
    """``replay train`` fits the carry DSS's arbiter after the HMMs (estimator/arbiter.py);
    ``--no-arbiter`` writes the same HMMs without one, and a replay then takes the posterior's
    argmax; ``--set dss.arbiter=false`` does the same with a model file that has one."""
    trained = MetastateModels.load(models)
    assert trained.arbiter is not None
    fitted = trained.provenance["arbiter"]  # how it was fitted, in the model file
    assert fitted["classes"] == list(trained.arbiter.classes) and fitted["window_frames"] == 30
    assert fitted["frames"] > 0 and fitted["dss_config"][0].endswith("dss.toml")
    assert set(trained.arbiter.classes) <= set(trained.maneuvers) and "Straight" in trained.arbiter.classes
    out = tmp_path / "plain.npz"
    code, _out, err = run_cli(capsys, "train", corpus / "train.mcap", "-o", out, "-q", "--no-arbiter")
    assert code == 0, err
    plain = MetastateModels.load(out)
    assert plain.arbiter is None
    for m in trained.maneuvers:
        np.testing.assert_array_equal(plain.params[m].means, trained.params[m].means)
    scores = {}
    for name, options in (("arbiter", ["--models", models]), ("plain", ["--models", out]),
                          ("ignored", ["--models", models, "--set", "dss.arbiter=false"])):
        code, printed, err = run_cli(capsys, drive, *options, "-o", tmp_path / f"{name}.rrd")
        assert code == 0, err
        scores[name] = [line for line in printed.splitlines() if line.startswith("frame accuracy")]
        assert len(scores[name]) == 1, printed
    assert scores["plain"] == scores["ignored"]


def test_train_fits_the_arbiter_under_the_dss_configuration_given(
    capsys: pytest.CaptureFixture[str], corpus: Path, models: Path, tmp_path: Path
) -> None:
    """``replay train --dss-config``: the arbiter is fitted under the members the replay will
    run with (here no lane changes anywhere), not the shipped configuration's; a bad file is a
    one-line error naming it before any drive is read."""
    config = tmp_path / "no_lane_changes.toml"
    config.write_text("".join(f'[[override]]\nrc = "{rc}"\nremove = ["LeftLaneChange", "RightLaneChange"]\n'
                              for rc in ("Intersection", "Road", "Highway", "OnRamp", "OffRamp", "Unknown")))
    out = tmp_path / "custom.npz"
    code, _out, err = run_cli(capsys, "train", corpus / "train.mcap", "-o", out, "-q", "--dss-config", config)
    assert code == 0, err
    custom, default = MetastateModels.load(out).arbiter, MetastateModels.load(models).arbiter
    assert custom is not None and default is not None
    assert not np.allclose(custom.coef, default.coef)
    bad = tmp_path / "bad.toml"
    bad.write_text("[rc.Road\n")
    code, _out, err = run_cli(capsys, "train", corpus / "train.mcap", "-o", tmp_path / "never.npz",
                              "--dss-config", bad)
    assert code == 2 and str(bad) in err and len(err.strip().splitlines()) == 1, err
    assert not (tmp_path / "never.npz").exists()


# --- success ------------------------------------------------------------------------------------


def test_replay_writes_the_recording_beside_the_drive(
    capsys: pytest.CaptureFixture[str], drive: Path, models: Path
) -> None:
    code, out, err = run_cli(capsys, drive, "--models", models)
    assert code == 0, err
    rrd = drive.with_suffix(".rrd")
    assert rrd.is_file() and rrd.stat().st_size > 0
    assert str(rrd) in out and "frames" in out
    assert sorted(p.name for p in drive.parent.iterdir()) == sorted(
        [drive.name, labels_path(drive).name, rrd.name]
    )


def test_truncated_drive_is_replayed_as_far_as_it_can_be_read(
    capsys: pytest.CaptureFixture[str], drive: Path, models: Path
) -> None:
    """Bad input never loses the good data around it: a cut-off drive is a warning, not a failure."""
    whole = drive.read_bytes()
    cut = drive.with_name("cut.mcap")
    cut.write_bytes(whole[: len(whole) * 2 // 3])
    code, _, err = run_cli(capsys, cut, "--models", models)
    assert code == 0, err
    warnings = [line for line in err.splitlines() if "WARNING" in line and str(cut) in line]
    assert warnings and "truncated" in warnings[0], err
    entities = read_recording(cut.with_suffix(".rrd"))
    frames = {row["frame"] for row in entities[ep.loglik_path("Straight")].rows}
    assert 100 < len(frames) < 330  # about two thirds of the drive's 343 frames
    events = entities[ep.DSS_EVENTS].rows
    logged = [row["TextLog:text"][0] for row in events if row["TextLog:level"] == ["WARN"]]
    assert any("truncated" in text for text in logged), "the warning is logged into the recording too"


def test_models_without_some_maneuvers_still_replay(
    capsys: pytest.CaptureFixture[str], drive: Path, tmp_path: Path
) -> None:
    """A user's own city drives have no highway ramps: `replay train` then leaves EnterHighway and
    ExitHighway out, and `replay` must run on such models (the DSS skips what has no model)."""
    route = []
    for lap in range(5):  # no hard acceleration or braking on straights: no highway stand-ins
        route += [straight(5.0), left_turn(85 + 4 * lap), straight(3.0), lane_change(+1), straight(3.0),
                  right_turn(95 - 3 * lap), stop(2.0 + lap / 2), lane_change(-1), straight(3.0)]
    city = write_labelled_drive(tmp_path / "city.mcap", route, seed=31)
    city_models = tmp_path / "city.npz"
    code, _, err = run_cli(capsys, "train", city, "-o", city_models, "-q")
    assert code == 0, err
    trained = MetastateModels.load(city_models).maneuvers
    assert "EnterHighway" not in trained and "LeftTurn" in trained
    out = tmp_path / "city_models_replay.rrd"
    code, _, err = run_cli(capsys, drive, "--models", city_models, "-o", out, "-q")
    assert code == 0, err
    logged = {p for p in read_recording(out) if p.startswith(ep.DSS_LOGLIK_ROOT + "/")}
    assert logged == {ep.loglik_path(m) for m in trained}


def test_quiet_prints_nothing(
    capsys: pytest.CaptureFixture[str], drive: Path, models: Path, tmp_path: Path
) -> None:
    out_path = tmp_path / "sub" / "quiet.rrd"
    code, out, err = run_cli(capsys, drive, "-o", out_path, "--models", models, "-q", "--dss-mode", "reset")
    assert code == 0, err
    assert out == "" and err == ""
    assert out_path.is_file()


def test_eval_json_shape(capsys: pytest.CaptureFixture[str], drive: Path, models: Path) -> None:
    code, out, err = run_cli(capsys, "eval", drive, "--models", models, "--json", "--window", "0")
    assert code == 0, err
    report = json.loads(out)
    assert_contract_report(report, drives=1)


def test_eval_table_agrees_with_json(capsys: pytest.CaptureFixture[str], drive: Path, models: Path) -> None:
    mismatches = drive.with_name("mismatches.csv")
    code, table, err = run_cli(capsys, "eval", drive, "--models", models, "--mismatches", mismatches)
    assert code == 0, err
    _, out, _ = run_cli(capsys, "eval", drive, "--models", models, "--json")
    report = json.loads(out)
    assert f"frame accuracy {report['frame_accuracy']:.3f}" in table
    assert f"macro F1 {report['macro_f1']:.3f}" in table
    rows = mismatches.read_text().splitlines()
    assert rows[0].startswith("drive,start_ns,end_ns,") and "truth_in_dss" in rows[0]
    assert len(rows) > 1 or report["frame_accuracy"] == 1.0


# --- real processes -----------------------------------------------------------------------------


def console_script() -> str | None:
    """The installed ``replay`` console script of this interpreter's environment, if any."""
    return shutil.which("replay", path=str(Path(sys.executable).parent))


ENTRY_POINTS = {
    "module": lambda: [sys.executable, "-m", "replay.cli"],
    "console script": lambda: [script] if (script := console_script()) else None,
}


@pytest.mark.parametrize("entry", sorted(ENTRY_POINTS))
def test_real_process_help_and_bad_input(tmp_path: Path, entry: str) -> None:
    command = ENTRY_POINTS[entry]()
    if command is None:
        pytest.skip("the `replay` console script is not installed here (pip install -e .)")
    env = {**os.environ, "RERUN_ANALYTICS": "0", "PYTHONPATH": str(REPO)}

    def run(*argv: str | Path) -> subprocess.CompletedProcess[str]:
        return subprocess.run([*command, *map(str, argv)], capture_output=True, text=True, timeout=60,
                              env=env, cwd=tmp_path)

    helped = run("--help")
    assert helped.returncode == 0 and helped.stdout.startswith("usage: replay")
    missing = tmp_path / "gone.mcap"
    failed = run(missing)
    assert failed.returncode == 2
    assert failed.stderr.strip().splitlines() == [failed.stderr.strip()], failed.stderr
    assert str(missing) in failed.stderr and "Traceback" not in failed.stderr


# --- the held-out table script (benchmarks/eval_table.py) ------------------------------------------


def test_eval_table_script(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch, drive: Path, models: Path
) -> None:
    """The held-out table script (run on the corpus by the lead): one markdown row per mode and window."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("eval_table", REPO / "benchmarks" / "eval_table.py")
    assert spec is not None and spec.loader is not None
    eval_table = importlib.util.module_from_spec(spec)
    monkeypatch.setitem(sys.modules, "eval_table", eval_table)  # its dataclasses look themselves up there
    spec.loader.exec_module(eval_table)
    raw = drive.with_name("raw.json")
    code = eval_table.main([str(drive.parent), "--modes", "reset,carry", "--windows", "0,3", "--workers", "1",
                            "--models", str(models), "--json-out", str(raw)])
    out = capsys.readouterr().out
    assert code == 0
    rows = [line for line in out.splitlines() if line.startswith("| ")]
    assert rows[0].startswith("| mode | window | frame acc. | macro F1 | min recall |")
    assert [r.split(" | ")[:2] for r in rows[1:]] == [["| reset", "since reset"], ["| reset", "3 s"],
                                                       ["| carry", "since reset"], ["| carry", "3 s"]]
    reports = json.loads(raw.read_text())
    configs = [(r["mode"], r["window_s"]) for r in reports]
    assert configs == [("reset", 0), ("reset", 3), ("carry", 0), ("carry", 3)]
    for report in reports:
        assert_contract_report({k: v for k, v in report.items() if k not in ("mode", "window_s")}, drives=1)


def _port_is_listening(port: int) -> bool:
    import socket

    with socket.socket() as probe:
        probe.settimeout(0.5)
        return probe.connect_ex(("127.0.0.1", port)) == 0


def test_serve_keeps_a_grpc_server_up_then_writes_the_recording(
    drive: Path, models: Path, tmp_path: Path
) -> None:
    """`--serve`: the recording is served over gRPC (port 9876) until SIGTERM, then written whole."""
    import signal

    if _port_is_listening(9876):
        pytest.skip("port 9876 is taken (a Rerun viewer or server is running here)")
    out = tmp_path / "served.rrd"
    env = {**os.environ, "RERUN_ANALYTICS": "0"}
    process = subprocess.Popen(
        [sys.executable, "-m", "replay.cli", drive, "-o", out, "--models", models, "--serve", "-q"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, text=True,
    )
    try:
        assert process.stderr is not None
        announced = process.stderr.readline()  # printed once the whole drive has been replayed
        assert "rerun+http://127.0.0.1:9876/proxy" in announced, announced
        assert _port_is_listening(9876)
        assert not out.exists()  # served first, the file is finished when serving stops
        process.send_signal(signal.SIGTERM)
        _, stderr = process.communicate(timeout=30)
    finally:
        if process.poll() is None:
            process.kill()
    assert process.returncode == 0, stderr
    rerun_cli = shutil.which("rerun", path=str(Path(sys.executable).parent)) or "rerun"
    verify = subprocess.run([rerun_cli, "rrd", "verify", out], capture_output=True, text=True, env=env)
    assert verify.returncode == 0, verify.stderr


def test_only_the_console_script_skips_the_collection_at_exit(capsys: pytest.CaptureFixture[str]) -> None:
    """main(argv) from a caller that goes on (a test, a script) leaves the collector alone; the
    console script (argv None, about to exit) freezes what is alive, sparing the exit's collection."""
    import gc

    before = gc.get_freeze_count()
    code, _, _ = run_cli(capsys, "train", "--help")
    assert code == 0 and gc.get_freeze_count() == before
    script = ("import gc, sys\nfrom replay.cli import main\nsys.argv = ['replay', 'train', '--help']\n"
              "try:\n    main()\nexcept SystemExit:\n    pass\nprint(gc.get_freeze_count() > 0)\n")
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60,
                         env={**os.environ, "RERUN_ANALYTICS": "0"})
    assert run.stdout.strip().splitlines()[-1] == "True", run.stderr[-500:]


def test_only_the_console_scripts_first_drive_freezes_its_start_up(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    """The console script freezes what start-up built (before the fork, and once Rerun is imported)
    so full collections skip it; a caller that goes on (here: main(argv)) must not have its
    garbage frozen. The console script's recording is complete either way."""
    import gc

    from replay.run import StartUpHeap

    drive = tmp_path / "short_city.mcap"
    shutil.copy(REPO / "recordings" / "short_city.mcap", drive)
    before = gc.get_freeze_count()
    code, _, err = run_cli(capsys, drive, "-o", tmp_path / "here.rrd", "-q")
    assert code == 0, err
    assert gc.get_freeze_count() == before and not StartUpHeap.enabled
    script = textwrap.dedent(f"""
        import gc, sys
        from replay import run
        from replay.cli import main
        frozen = []
        _freeze = run.StartUpHeap.freeze.__func__
        def freeze(cls, last=False):
            _freeze(cls, last)
            frozen.append(gc.get_freeze_count())
        run.StartUpHeap.freeze = classmethod(freeze)
        sys.argv = ["replay", {str(drive)!r}, "-o", {str(tmp_path / "script.rrd")!r}, "-q"]
        code = main()
        print(code, len(frozen), frozen[0] > 0, frozen[1] > frozen[0], run.StartUpHeap.enabled)
    """)
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120,
                         env={**os.environ, "RERUN_ANALYTICS": "0"}, cwd=REPO)
    assert run.stdout.split() == ["0", "2", "True", "True", "False"], run.stderr[-800:]
    verify_rrd(tmp_path / "script.rrd")
