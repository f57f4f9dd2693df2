"""Output safety (issue 10): no output onto an input or a special file, nothing partial left behind.

Every input kind a command reads is aimed at as its output (`replay -o`, `replay eval --mismatches`,
`replay train -o`): refused with exit 2 and one line naming it, and every file of the workspace stays
byte-identical. Device nodes, FIFOs, sockets and directories are refused; so are folders that cannot
be written. A real full disk (a tiny tmpfs, mounted when the tests run as root) gives exit 2 and no
file; SIGTERM, SIGHUP and SIGINT at about 30 % of a replay leave no file and exit 128 + the signal.
The commands run for real (in-process through ``replay.cli.main``, or as processes where signals,
mounts and hangs are involved); nothing is mocked.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import socket
import stat
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from cli_helpers import (
    REPO,
    SHIPPED_MODELS,
    Stopwatch,
    Workspace,
    assert_bad_input,
    error_lines,
    leftovers,
    run_cli,
    run_process,
    sha256,
)
from conftest import SmallDrive

from estimator.models import MetastateModels
from replay.errors import OutputError, UsageError
from replay.outputs import (
    PARTIAL_PREFIX,
    Interrupted,
    OutputGuard,
    atomic_write,
    check_interrupted,
    drive_files,
    interrupt_exit_code,
    interrupt_on_signals,
    sweep_abandoned,
    verify_rrd,
)

IS_ROOT = os.geteuid() == 0
needs_root = pytest.mark.skipif(not IS_ROOT, reason="mounting a tmpfs needs root")


@pytest.fixture
def ws(tmp_path: Path) -> Workspace:
    return Workspace.make(tmp_path / "ws")


def assert_untouched(ws: Workspace, before: dict[Path, str]) -> None:
    assert ws.digests() == before
    assert leftovers(ws.root) == []


# ---- every input kind as the output --------------------------------------------------------------

INPUT_KINDS = ["drive", "labels", "map beside", "models", "DSS configuration", "DBC", "signal map",
               "settings"]


@pytest.mark.parametrize("kind", INPUT_KINDS)
def test_recording_onto_an_input_is_refused(
    capsys: pytest.CaptureFixture[str], ws: Workspace, kind: str
) -> None:
    target = ws.inputs()[kind]
    before = ws.digests()
    line = assert_bad_input(run_cli(capsys, ws.drive, "-o", target, *ws.side_options()), target)
    assert "input of this run" in line
    assert_untouched(ws, before)


@pytest.mark.parametrize("kind", INPUT_KINDS)
def test_mismatch_csv_onto_an_input_is_refused(
    capsys: pytest.CaptureFixture[str], ws: Workspace, kind: str
) -> None:
    target = ws.inputs()[kind]
    before = ws.digests()
    run = run_cli(capsys, "eval", ws.drive, "--mismatches", target, *ws.side_options())
    assert "input of this run" in assert_bad_input(run, target)
    assert_untouched(ws, before)


@pytest.mark.parametrize("kind", ["drive", "labels", "map beside", "DBC", "signal map", "settings"])
def test_model_file_onto_an_input_is_refused(
    capsys: pytest.CaptureFixture[str], ws: Workspace, kind: str
) -> None:
    target = ws.inputs()[kind]
    before = ws.digests()
    run = run_cli(capsys, "train", ws.drive, "-o", target, "--dbc", ws.dbc, "--signals", ws.signals,
                  "--config", ws.config)
    assert "input of this run" in assert_bad_input(run, target)
    assert_untouched(ws, before)


def test_given_labels_and_map_elsewhere_are_inputs(capsys: pytest.CaptureFixture[str], ws: Workspace) -> None:
    labels = ws.root / "side" / "truth.csv"
    shutil.copyfile(ws.labels, labels)
    before = ws.digests()
    for target, option in ((labels, "--labels"), (ws.other_map, "--map")):
        value = labels if option == "--labels" else ws.other_map
        assert_bad_input(run_cli(capsys, ws.drive, "-o", target, option, value), target)
    assert_untouched(ws, before)


def test_a_vehicle_description_beside_the_drive_is_an_input(
    capsys: pytest.CaptureFixture[str], ws: Workspace
) -> None:
    """A fleet keeps each car's ``vehicle.dbc`` and ``vehicle.signals.toml`` beside its drives."""
    dbc = ws.root / "vehicle.dbc"
    signals = ws.root / "vehicle.signals.toml"
    shutil.copyfile(ws.dbc, dbc)
    shutil.copyfile(ws.signals, signals)
    before = ws.digests()
    for target in (dbc, signals):
        assert "vehicle description" in assert_bad_input(run_cli(capsys, ws.drive, "-o", target), target)
    assert_untouched(ws, before)


def test_the_same_file_by_another_name_is_refused(capsys: pytest.CaptureFixture[str], ws: Workspace) -> None:
    """A hard link, a symbolic link and a roundabout spelling of an input are that input."""
    hard = ws.root / "hard.csv"
    os.link(ws.labels, hard)
    soft = ws.root / "soft.rrd"
    soft.symlink_to(ws.models)
    dotted = ws.root / "." / "side" / ".." / ws.drive.name
    before = ws.digests()
    for target in (hard, soft, dotted):
        line = assert_bad_input(run_cli(capsys, ws.drive, "-o", target, "--models", ws.models), target)
        assert "input of this run" in line
    assert_untouched(ws, before)
    assert soft.is_symlink()


@pytest.fixture
def rosbag2(tmp_path: Path, small_drive: SmallDrive) -> Path:
    bag = small_drive.write(tmp_path / "bag2", "rosbag2")
    assert bag.is_dir() and len(drive_files(bag)) >= 2
    return bag


def test_nothing_is_written_into_a_rosbag2_input(capsys: pytest.CaptureFixture[str], rosbag2: Path) -> None:
    """Each file inside a rosbag2 directory, the directory itself and a new name inside it."""
    before = {p: sha256(p) for p in drive_files(rosbag2)}
    targets = [*drive_files(rosbag2), rosbag2, rosbag2 / "new.rrd"]
    for target in targets:
        assert_bad_input(run_cli(capsys, rosbag2, "-o", target), target)
        assert_bad_input(run_cli(capsys, "eval", rosbag2, "--mismatches", target), target)
        assert_bad_input(run_cli(capsys, "train", rosbag2, "-o", target), target)
    assert {p: sha256(p) for p in drive_files(rosbag2)} == before


def test_a_rosbag2_drive_is_replayed_beside_its_directory(
    capsys: pytest.CaptureFixture[str], rosbag2: Path
) -> None:
    code, _, err = run_cli(capsys, rosbag2, "-q")
    assert code == 0, err
    assert rosbag2.with_name("bag2.rrd").is_file()
    assert leftovers(rosbag2.parent) == []


# ---- special files and folders that cannot be written ----------------------------------------------


@contextlib.contextmanager
def unix_socket(path: Path) -> Iterator[Path]:
    with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as server:
        server.bind(str(path))
        yield path


def _commands(ws: Workspace, target: Path) -> list[list[str | Path]]:
    return [[ws.drive, "-o", target], ["eval", ws.drive, "--mismatches", target],
            ["train", ws.drive, "-o", target]]


def test_special_files_are_refused(capsys: pytest.CaptureFixture[str], ws: Workspace) -> None:
    fifo = ws.root / "pipe.rrd"
    os.mkfifo(fifo)
    folder = ws.root / "folder.rrd"
    folder.mkdir()
    with unix_socket(ws.root / "sock.rrd") as sock:
        for target, kind in ((Path("/dev/null"), "character device"), (fifo, "FIFO"), (sock, "socket"),
                             (folder, "directory")):
            for argv in _commands(ws, target):
                line = assert_bad_input(run_cli(capsys, *argv), target)
                assert kind in line, line
        assert stat.S_ISSOCK(sock.stat().st_mode)
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)
    assert stat.S_ISFIFO(fifo.stat().st_mode) and folder.is_dir() and not any(folder.iterdir())


def test_unwritable_folders_are_refused(capsys: pytest.CaptureFixture[str], ws: Workspace) -> None:
    targets = [ws.drive / "under_a_file.rrd"]
    if Path("/sys/kernel").is_dir():
        targets.append(Path("/sys/kernel/replay-test/out.rrd"))  # sysfs: no new files, even for root
    if not IS_ROOT:
        locked = ws.root / "locked"
        locked.mkdir(mode=0o500)
        targets.append(locked / "out.rrd")
    for target in targets:
        for argv in _commands(ws, target):
            assert_bad_input(run_cli(capsys, *argv), target)


@contextlib.contextmanager
def tmpfs(path: Path, size: str, *options: str) -> Iterator[Path]:
    path.mkdir()
    mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", ",".join([f"size={size}", *options]), "tmpfs",
                              str(path)], capture_output=True, text=True)
    if mounted.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {mounted.stderr.strip()}")
    try:
        yield path
    finally:
        subprocess.run(["umount", "-l", str(path)], check=False)


@needs_root
def test_a_read_only_file_system_is_refused(capsys: pytest.CaptureFixture[str], ws: Workspace) -> None:
    with tmpfs(ws.root / "ro", "64k", "ro") as ro:
        for argv in _commands(ws, ro / "sub" / "out.rrd"):
            line = assert_bad_input(run_cli(capsys, *argv), ro / "sub" / "out.rrd")
            assert "Read-only file system" in line


@needs_root
@pytest.mark.parametrize("size", ["64k", "600k"])
def test_a_full_disk_gives_exit_2_and_no_file(ws: Workspace, size: str) -> None:
    """The recording (~1 MB) on a disk that fills at once, or part-way through: exit 2, one line,
    nothing left. (As a process, with a time limit: a full disk once hung Rerun's file writer.)"""
    with tmpfs(ws.root / "small", size) as small:
        out = small / "out.rrd"
        with Stopwatch() as watch:
            done = run_process(ws.drive, "-o", out, timeout=120)
        assert done.returncode == 2, done.stderr
        assert error_lines(done.stderr) == [f"replay: error: {out}: cannot write the recording: "
                                            "No space left on device"], done.stderr
        assert "Traceback" not in done.stderr
        assert list(small.iterdir()) == []
        assert watch.seconds < 60


@needs_root
def test_a_full_disk_under_the_mismatch_csv_and_the_model_file(capsys: pytest.CaptureFixture[str],
                                                               ws: Workspace) -> None:
    with tmpfs(ws.root / "small", "64k") as small:
        filler = small / "filler"
        with contextlib.suppress(OSError), filler.open("wb") as handle:
            handle.write(b"\0" * 80_000)  # fills the 64 KiB
        out = small / "mismatches.csv"
        line = assert_bad_input(run_cli(capsys, "eval", ws.drive, "--mismatches", out), out)
        assert "No space left on device" in line
        models = MetastateModels.load(SHIPPED_MODELS)
        with pytest.raises(OutputError, match="No space left on device"), \
                atomic_write(small / "models.npz", verify=MetastateModels.load, what="model file") as part:
            models.save(part)  # MetastateModels.save writes its own .tmp beside the file
        assert sorted(p.name for p in small.iterdir()) == ["filler"]


# ---- atomic_write and OutputGuard as the fleet commands call them ----------------------------------


def test_atomic_write_replaces_only_on_success(tmp_path: Path) -> None:
    out = tmp_path / "table.csv"
    out.write_text("old\n")
    with pytest.raises(ValueError), atomic_write(out, what="table") as part:
        part.write_text("half")
        raise ValueError("the writer failed")
    assert out.read_text() == "old\n"

    def reject(path: Path) -> None:
        raise OutputError(f"{path}: not what was wanted")

    with pytest.raises(OutputError, match=str(out)), atomic_write(out, verify=reject) as part:
        part.write_text("new\n")
    assert out.read_text() == "old\n"
    with atomic_write(out, what="table") as part:
        assert part.parent.parent == tmp_path and part.name == out.name
        part.write_text("new\n")
        (part.parent / "writer-side-file.tmp").write_text("x")  # whatever a writer makes goes too
    assert out.read_text() == "new\n"
    assert stat.S_IMODE(out.stat().st_mode) == 0o666 & ~_umask()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["table.csv"]


def test_atomic_write_through_a_pipe_keeps_the_writer_going_and_reports_its_error(tmp_path: Path) -> None:
    """pipe=True: a writer that writes by path from its own thread (as Rerun's FileSink does)."""
    import threading

    out = tmp_path / "piped.bin"
    payload = os.urandom(3 << 20)

    def writer(path: Path) -> None:
        with open(path, "wb") as handle:
            for i in range(0, len(payload), 65536):
                handle.write(payload[i:i + 65536])

    with atomic_write(out, pipe=True) as fifo:
        assert stat.S_ISFIFO(fifo.stat().st_mode)
        thread = threading.Thread(target=writer, args=(fifo,))
        thread.start()
        thread.join()
    assert out.read_bytes() == payload
    assert sorted(p.name for p in tmp_path.iterdir()) == [out.name]
    with pytest.raises(KeyError), atomic_write(tmp_path / "never.bin", pipe=True):
        raise KeyError("failed before the writer opened the pipe")  # the drain thread must not hang
    assert sorted(p.name for p in tmp_path.iterdir()) == [out.name]


def test_output_guard_api(tmp_path: Path) -> None:
    drive = tmp_path / "drive.mcap"
    drive.write_bytes(b"x")
    guard = OutputGuard({drive: "drive"})
    out = guard.check(tmp_path / "new" / "deeper" / "out.rrd", "recording")
    assert out == tmp_path / "new" / "deeper" / "out.rrd" and not out.parent.exists()  # made on write
    with pytest.raises(UsageError, match="already the recording"):
        guard.check(tmp_path / "new" / "deeper" / ".." / "deeper" / "out.rrd", "table")
    with pytest.raises(UsageError, match=r"drive\.mcap: refusing to write the report there: it is an input"):
        guard.check(drive, "report")
    assert OutputGuard([drive]).check(tmp_path / "other.rrd", "recording") == tmp_path / "other.rrd"


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


# ---- the .rrd footer check -------------------------------------------------------------------------


def test_verify_rrd_rejects_every_cut_that_rerun_rejects(
    capsys: pytest.CaptureFixture[str], ws: Workspace, rng: object
) -> None:
    """The cheap footer check against `rerun rrd verify` (the reference) on a real recording cut at
    seeded offsets: both accept the whole file; every cut the reference rejects is rejected, and so
    are the cuts it lets through (a file shorter than its first message: "0 files verified"; a
    cut inside the 32-byte stream footer, after the end-of-stream message)."""
    import numpy as np

    assert isinstance(rng, np.random.Generator)
    out = ws.root / "whole.rrd"
    code, _, err = run_cli(capsys, ws.drive, "-o", out, "-q")
    assert code == 0, err
    verify_rrd(out)
    data = out.read_bytes()
    rerun_cli = shutil.which("rerun", path=str(Path(sys.executable).parent)) or "rerun"
    cuts = sorted({1, 11, 100, len(data) - 1, len(data) - 28, len(data) - 33,
                   *(int(c) for c in rng.integers(5000, len(data) - 100, 8))})
    for cut in cuts:
        piece = ws.root / f"cut_{cut}.rrd"
        piece.write_bytes(data[:cut])
        with pytest.raises(OutputError, match="incomplete"):
            verify_rrd(piece)
        reference = subprocess.run([rerun_cli, "rrd", "verify", piece], capture_output=True, text=True)
        lenient = cut < 200 or cut >= len(data) - 32
        assert (reference.returncode == 0) == lenient, (cut, reference.stderr)
    with Stopwatch() as watch:
        for _ in range(100):
            verify_rrd(out)
    assert watch.seconds < 1.0  # 60 bytes read per check, whatever the size


# ---- signals ---------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def long_drive(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, int]:
    """A 10-minute synthetic drive (a few seconds to replay) and the size of its whole recording."""
    folder = tmp_path_factory.mktemp("long")
    drive = folder / "ten.mcap"
    subprocess.run([sys.executable, str(REPO / "benchmarks" / "make_hour_drive.py"), str(drive), "--minutes",
                    "10"], check=True, capture_output=True, timeout=300)
    whole = folder / "whole.rrd"
    done = run_process(drive, "-o", whole, "-q", timeout=300)
    assert done.returncode == 0, done.stderr
    return drive, whole.stat().st_size


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGHUP, signal.SIGINT], ids=lambda s: s.name)
def test_a_signal_at_30_percent_leaves_no_file(
    tmp_path: Path, long_drive: tuple[Path, int], signum: int
) -> None:
    drive, whole_size = long_drive
    out = tmp_path / "out" / "ten.rrd"
    env = {**os.environ, "RERUN_ANALYTICS": "0", "PYTHONPATH": str(REPO)}
    process = subprocess.Popen([sys.executable, "-m", "replay.cli", drive, "-o", out, "-q"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    try:
        written = _wait_for_partial(out.parent, out.name, 0.3 * whole_size, process)
        sent = time.perf_counter()
        process.send_signal(signum)
        _, stderr = process.communicate(timeout=60)
        stopped_in = time.perf_counter() - sent
    finally:
        if process.poll() is None:
            process.kill()
    assert written >= 0.3 * whole_size, "the replay ended before 30 % of its recording was written"
    assert process.returncode == 128 + signum == interrupt_exit_code(_interrupt(signum)), stderr
    assert stderr.strip() == f"replay: interrupted ({signal.Signals(signum).name})", stderr
    assert list(out.parent.iterdir()) == []
    assert stopped_in < 15


def _wait_for_partial(folder: Path, name: str, size: float, process: subprocess.Popen[str]) -> int:
    """Poll the temporary recording until it holds *size* bytes; its size then."""
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and process.poll() is None:
        for part in folder.glob(f"{PARTIAL_PREFIX}*/{name}") if folder.is_dir() else []:
            with contextlib.suppress(OSError):
                if (current := part.stat().st_size) >= size:
                    return current
        time.sleep(0.005)
    return 0


def _interrupt(signum: int) -> KeyboardInterrupt:
    """The exception the handler raises for *signum*, caught as main() catches it."""
    try:
        with interrupt_on_signals():
            signal.raise_signal(signum)
    except KeyboardInterrupt as err:
        return err
    raise AssertionError("no KeyboardInterrupt")


class _SignalsItselfWhenCollected:
    """A finalizer that receives a signal: Python prints and ignores what a ``__del__`` raises."""

    def __init__(self, signum: int) -> None:
        self.signum = signum

    def __del__(self) -> None:
        signal.raise_signal(self.signum)


@pytest.mark.filterwarnings("ignore::pytest.PytestUnraisableExceptionWarning")  # the ignored raise
@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT], ids=lambda s: s.name)
def test_a_signal_swallowed_by_a_finalizer_still_stops_the_run(signum: int) -> None:
    """Seen in the Ctrl-C test of a batch: the signal landed in a Rerun stream's ``__del__``, its
    KeyboardInterrupt was ignored and every drive was finished. The loops' next check raises it."""
    from replay.fleet.engine import InProcessEngine

    done: list[int] = []

    def drive(item: int, _shared: None) -> int:
        if item == 2:
            _SignalsItselfWhenCollected(signum)  # collected at once: the handler runs in __del__
        done.append(item)
        return item

    with interrupt_on_signals():
        check_interrupted()  # nothing received yet
        with pytest.raises(Interrupted) as caught:
            list(InProcessEngine().map(drive, list(range(6)), None))
    assert caught.value.signum == signum and interrupt_exit_code(caught.value) == 128 + signum
    assert done == [0, 1, 2]  # the drive in hand finishes; no other starts
    check_interrupted()  # left the block: forgotten


def _dead_pid() -> int:
    """The id of a process that has ended (and been reaped)."""
    ended = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True,
                           text=True, check=True)
    return int(ended.stdout)


def test_folders_of_processes_that_are_gone_are_swept_and_no_others(tmp_path: Path) -> None:
    from replay import outputs

    host = outputs._HOST  # this host, as private_folder names its folders
    dead, alive = _dead_pid(), os.getpid()
    names = {
        f"{PARTIAL_PREFIX}{host}-{dead}-0a1b2c3d": False,   # this host, process gone: swept
        f"{PARTIAL_PREFIX}{host}-{alive}-0a1b2c3d": True,   # this host, process alive
        f"{PARTIAL_PREFIX}other-host-{dead}-0a1b2c3d": True,  # another host (a shared file system)
        f"{PARTIAL_PREFIX}{dead}-0a1b2c3d": True,           # the old naming, no host: not ours to judge
        "unrelated": True,
    }
    for name in names:
        (tmp_path / name).mkdir()
        (tmp_path / name / "x.rrd").write_bytes(b"partial")
    (tmp_path / f"{PARTIAL_PREFIX}{host}-{dead}-file").write_bytes(b"a file, not a folder: kept")
    removed = sweep_abandoned(tmp_path, PARTIAL_PREFIX)
    assert [p.name for p in removed] == [n for n, kept in names.items() if not kept]
    assert {p.name for p in tmp_path.iterdir()} == {n for n, kept in names.items() if kept} | {
        f"{PARTIAL_PREFIX}{host}-{dead}-file"}


def test_a_replay_killed_with_sigkill_leaves_a_folder_the_next_run_removes(ws: Workspace) -> None:
    """SIGKILL (the OOM killer, a scheduler) gives no process a chance to clean up: the partial
    recording's folder stays beside the output, and the next run writing there removes it."""
    out = ws.root / "out"
    env = {**os.environ, "RERUN_ANALYTICS": "0", "PYTHONPATH": str(Path(__file__).resolve().parents[1])}
    command = [sys.executable, "-m", "replay.cli", str(ws.drive), "-o", str(out / "a.rrd"), "-q"]
    killed = subprocess.Popen(command, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    while not list(out.glob(f"{PARTIAL_PREFIX}*")) and killed.poll() is None and time.monotonic() < deadline:
        time.sleep(0.01)
    killed.kill()
    killed.wait(timeout=30)
    left = list(out.glob(f"{PARTIAL_PREFIX}*"))
    assert left and not (out / "a.rrd").exists(), "the run finished before it could be killed"
    run = run_process(ws.drive, "-o", out / "b.rrd", "-q")
    assert run.returncode == 0, run.stderr
    assert (out / "b.rrd").is_file() and not any(p.exists() for p in left)
    assert not list(out.glob(f"{PARTIAL_PREFIX}*"))


def test_a_batch_worker_folder_left_in_the_temporary_directory_is_removed(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """replay batch / eval / train tasks work in a scratch folder in the temporary directory; a
    worker killed mid-drive (Ctrl-C, Ray's shutdown) left it there, one per interrupted drive."""
    import tempfile

    from replay import outputs

    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    monkeypatch.setattr(outputs, "_SWEPT", set())
    host = outputs._HOST
    abandoned = tmp_path / f"replay-batch-{host}-{_dead_pid()}-00ff00ff"
    abandoned.mkdir()
    with outputs.scratch_folder("replay-batch-") as scratch:
        assert scratch.parent == tmp_path and scratch.name.startswith(f"replay-batch-{host}-{os.getpid()}-")
        assert not abandoned.exists()
        (scratch / "drive.mcap").write_bytes(b"x")
    assert not scratch.exists()
