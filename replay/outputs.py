"""Everything a command writes goes through here: no output onto an input, never a partial file.

Three rules, one module, used by every command that writes (the recording, ``--mismatches``,
``train -o``, tables and reports):

1. :class:`OutputGuard` refuses, before any work, an output that is an input of the run (by resolved
   path and by ``(st_dev, st_ino)``, every file inside a rosbag2 directory included), lies inside an
   input directory, is a directory, a device, a FIFO or a socket, is named twice in one run, or lies
   in a folder that cannot be made or written. The refusal is a :class:`UsageError` naming the file.
2. :func:`atomic_write` yields a temporary path in a private folder beside the output (same file
   system); on success the file is fsynced, verified (``.rrd``: :func:`verify_rrd`), renamed onto the
   output and the folder fsynced; on any error or interruption the temporary folder is removed. A
   full disk or any other ``OSError`` is an :class:`OutputError` (exit 2) naming the output.
3. :func:`interrupt_on_signals` turns SIGTERM and SIGHUP into :class:`Interrupted` (a
   ``KeyboardInterrupt``), like SIGINT, so the same clean-up runs; the exit status is then
   128 + the signal's number (:func:`interrupt_exit_code`: 130 SIGINT, 143 SIGTERM, 129 SIGHUP).

It also holds the edge checks of a command's inputs that protect against hangs and data loss
(:func:`check_drive`: a FIFO or device given as the drive is refused before it is opened;
:func:`guard_run`: the same for every side file, and the guard of the run's outputs).
"""

from __future__ import annotations

import argparse
import contextlib
import logging
import os
import secrets
import shutil
import signal
import socket
import stat
import struct
import subprocess
import tempfile
import threading
from collections.abc import Callable, Iterable, Iterator, Mapping
from pathlib import Path
from types import FrameType

from replay.beside import is_map_name
from replay.errors import DriveError, OutputError, UsageError

log = logging.getLogger(__name__)

#: What an output is refused for, by the file type ``os.stat`` reports.
_SPECIAL_FILES: tuple[tuple[Callable[[int], bool], str], ...] = (
    (stat.S_ISDIR, "a directory"),
    (stat.S_ISCHR, "a character device"),
    (stat.S_ISBLK, "a block device"),
    (stat.S_ISFIFO, "a FIFO (named pipe)"),
    (stat.S_ISSOCK, "a socket"),
)

#: Prefix of the private temporary folders :func:`atomic_write` makes beside an output.
PARTIAL_PREFIX = ".replay-partial-"


def _kind(mode: int) -> str | None:
    """'a directory', 'a FIFO (named pipe)', ... for a non-regular file; None for a regular one."""
    for test, name in _SPECIAL_FILES:
        if test(mode):
            return name
    return None if stat.S_ISREG(mode) else "not a regular file"


# ---- the inputs of a run ---------------------------------------------------------------------------


def drive_files(path: Path) -> list[Path]:
    """Every file of a drive: the file itself, or every file under a rosbag2 directory.

    The one place that knows it; to become ``Drive.files`` once the reader provides it.
    """
    if not path.is_dir():
        return [path]
    files: list[Path] = []
    for folder, _dirs, names in os.walk(path):
        files.extend(Path(folder) / name for name in names)
    return sorted(files)


def check_drive(path: Path) -> None:
    """Refuse a drive that is neither a regular file nor a directory (a FIFO would hang the reader,
    a device would be read forever), and a rosbag2 directory holding such a file, before opening it.

    A missing path is left to the reader, whose message says so.
    """
    for file in drive_files(path):
        try:
            mode = os.stat(file).st_mode
        except OSError:
            continue
        kind = _kind(mode)
        if kind is not None:
            where = f"{file}" if file == path else f"{path}: {file.name}"
            raise DriveError(f"{where}: is {kind}, not a drive file (an .mcap or .bag file, or a rosbag2 "
                             "directory)")


def run_inputs(args: argparse.Namespace, drives: Iterable[Path]) -> dict[Path, str]:
    """Every input file of a command, path -> role, from its parsed command line and its drives.

    Drives (every file inside a rosbag2 directory), their labels (``--labels`` or beside each drive),
    the models (``--models`` or the shipped file), the DSS configuration (shipped and ``--dss-config``),
    the map (``--map``, else every map file beside each drive), the DBC and signal map (given or the
    reference vehicle's, and any vehicle description beside a drive) and ``--config``. Options a
    command lacks are skipped.
    """
    from estimator.dss_config import SHIPPED_PATH
    from replay.can import DEFAULT_DBC, DEFAULT_SIGNALS
    from replay.setup import labels_beside, shipped_models_path

    inputs: dict[Path, str] = {}

    def add(path: Path | None, role: str) -> None:
        if path is not None:
            inputs.setdefault(Path(path), role)

    folders: set[Path] = set()  # a fleet's drives share few folders: list each folder's maps once
    for drive in drives:
        for file in drive_files(drive):
            add(file, "drive" if file == drive else f"file of the drive {drive}")
        add(drive, "drive")
        if getattr(args, "labels", None) is None:
            add(labels_beside(drive), "labels")
        if drive.parent not in folders and drive.parent.is_dir():
            folders.add(drive.parent)
            for candidate in drive.parent.iterdir():
                role = _beside_role(candidate.name, map_given=getattr(args, "map", None) is not None)
                if role is not None and candidate.is_file():
                    add(candidate, role)
    add(getattr(args, "labels", None), "labels")
    add(getattr(args, "map", None), "map")
    if hasattr(args, "models"):
        add(args.models if args.models is not None else shipped_models_path(), "models")
    if hasattr(args, "dss_config"):
        add(SHIPPED_PATH, "DSS configuration")
        add(args.dss_config, "DSS configuration")
    if hasattr(args, "dbc"):
        add(args.dbc if args.dbc is not None else DEFAULT_DBC, "DBC")
    if hasattr(args, "signals"):
        add(args.signals if args.signals is not None else DEFAULT_SIGNALS, "signal map")
    add(getattr(args, "config", None), "settings file")
    return inputs


#: Vehicle descriptions beside drives (a fleet keeps each car's drives in a folder with its
#: ``vehicle.dbc`` and ``vehicle.signals.toml``): counted as inputs whatever their names.
VEHICLE_SUFFIXES = (".dbc", ".signals.toml")


def _beside_role(name: str, *, map_given: bool) -> str | None:
    """The role of a file found beside a drive that the run may read (maps, vehicle files)."""
    if not map_given and is_map_name(name):
        return "map"
    if name.endswith(VEHICLE_SUFFIXES):
        return "vehicle description"
    return None


def guard_run(args: argparse.Namespace, drives: Iterable[Path]) -> OutputGuard:
    """The edge checks of a command before any work; returns the guard for its outputs.

    Every side file named on the command line (labels, map, models, DSS configuration, DBC, signal
    map, ``--config``) must be a regular file: a FIFO would hang the loader, a device would be read
    forever. (Drives are checked one by one with :func:`check_drive`, so that a bad one fails alone.)
    """
    for path, role in run_inputs(args, []).items():
        try:
            mode = os.stat(path).st_mode
        except OSError:
            continue  # missing or unreadable: the loader names it
        kind = _kind(mode)
        if kind is not None:
            raise UsageError(f"{path}: the {role} file is {kind}, not a regular file")
    return OutputGuard(run_inputs(args, drives))


# ---- the guard -------------------------------------------------------------------------------------


class OutputGuard:
    """Checks each output path of a run against every input of the run (and against each other).

    ``OutputGuard(inputs)`` takes the input paths (a mapping path -> role names the role in the
    message). :meth:`check` returns the path to write or raises :class:`UsageError` naming it.
    """

    def __init__(self, inputs: Iterable[Path]) -> None:
        roles = inputs if isinstance(inputs, Mapping) else dict.fromkeys(inputs, "input")
        self._by_path: dict[Path, str] = {}
        self._by_inode: dict[tuple[int, int], str] = {}
        self._folders: dict[Path, str] = {}
        self._outputs: dict[Path, str] = {}
        for path, role in roles.items():
            self.add(Path(path), str(role))

    def add(self, path: Path, role: str = "input") -> None:
        """One more input (a file, or a directory: then every file in it, and the directory itself)."""
        if path.is_dir():
            for file in drive_files(path):
                self._remember(file, f"a file of the {role} {path}")
            self._folders[path.resolve()] = f"the {role} {path}"
        self._remember(path, f"a {role}" if role.startswith("file of ") else f"the {role} {path}")

    def _remember(self, path: Path, description: str) -> None:
        self._by_path.setdefault(path.resolve(), description)
        with contextlib.suppress(OSError):
            st = os.stat(path)
            self._by_inode.setdefault((st.st_dev, st.st_ino), description)

    def check(self, path: Path, what: str) -> Path:
        """*path* if the *what* (``"recording"``, ``"mismatch CSV"`` ...) may be written there."""
        path = Path(path)
        resolved = path.resolve()

        def refuse(reason: str) -> UsageError:
            return UsageError(f"{path}: refusing to write the {what} there: {reason}")

        known = self._by_path.get(resolved)
        if known is not None:
            raise refuse(f"it is an input of this run ({known})")
        for folder, role in self._folders.items():
            if resolved.is_relative_to(folder):
                raise refuse(f"it lies inside an input of this run ({role})")
        if resolved in self._outputs:
            raise refuse(f"it is already the {self._outputs[resolved]} of this run")
        try:
            st = os.stat(path)
        except (FileNotFoundError, NotADirectoryError):
            st = None  # nothing there yet (or a file where a folder should be: _check_folder says so)
        except OSError as err:
            raise refuse(f"cannot inspect it ({err.strerror})") from err
        if st is not None:
            known = self._by_inode.get((st.st_dev, st.st_ino))
            if known is not None:
                raise refuse(f"it is the same file as an input of this run ({known})")
            kind = _kind(st.st_mode)
            if kind is not None:
                raise refuse(f"it is {kind}; give the name of a regular file")
        _check_folder(path, refuse)
        self._outputs[resolved] = what
        return path


def _check_folder(path: Path, refuse: Callable[[str], UsageError]) -> None:
    """The nearest existing folder of *path* must be a folder in which a file can be created."""
    folder = path.absolute().parent
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    if not folder.is_dir():
        raise refuse(f"{folder} is not a folder")
    try:
        probe = folder / f"{PARTIAL_PREFIX}probe-{os.getpid()}-{secrets.token_hex(4)}"
        fd = os.open(probe, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
        os.close(fd)
        os.unlink(probe)
    except OSError as err:
        missing = "" if folder == path.absolute().parent else f" (to make {path.parent})"
        raise refuse(f"cannot create files in {folder}{missing}: {err.strerror}") from err


# ---- writing ---------------------------------------------------------------------------------------


@contextlib.contextmanager
def atomic_write(
    path: Path,
    verify: Callable[[Path], object] | None = None,
    *,
    what: str = "output",
    pipe: bool = False,
) -> Iterator[Path]:
    """Yield a temporary path for *path*; make it *path* only when everything succeeded.

    The temporary file is ``<folder>/.replay-partial-<random>/<name>``: same file system (so the
    rename is atomic), same name (writers that look at the suffix behave), and whatever a writer
    creates beside it (its own ``.tmp``) goes with the folder. On success: fsync the file, run
    *verify* (raise :class:`OutputError` to reject it), rename it onto *path*, fsync *path*'s folder.
    On any exception or interruption the temporary folder is removed; an ``OSError``, or any error
    while the file system is full, becomes an :class:`OutputError` naming *path*.

    ``pipe=True`` yields a named pipe instead, for a writer that writes from a thread of its own and
    cannot report a write error to its caller (Rerun's ``FileSink``, which on a full disk loses its
    writer thread and can then hang the process in ``flush``): a thread of ours copies the pipe into
    the temporary file, keeps the first write error, and goes on reading (and dropping) what the
    writer sends, so the writer never fails; the error is raised here once the writer has closed
    the pipe (the caller closes it inside the block: ``RecordingStream.disconnect()``).
    """
    path = Path(path)
    folder = path.parent
    try:
        folder.mkdir(parents=True, exist_ok=True)
        scratch = private_folder(folder, PARTIAL_PREFIX)
    except OSError as err:
        raise _write_error(path, what, err, folder) from err
    partial = scratch / path.name
    try:
        try:
            if pipe:
                with _Drain(partial) as fifo:
                    yield fifo
            else:
                yield partial
            if not partial.is_file():
                raise RuntimeError(f"{path}: the writer of the {what} wrote no file at {partial}")
            _fsync(partial)
            if verify is not None:
                _verified(verify, partial, path, what)
            partial.chmod(0o666 & ~_umask())
            os.replace(partial, path)
            _fsync(folder, directory=True)
        except OutputError:
            raise
        except OSError as err:
            raise _write_error(path, what, err, folder) from err
        except Exception as err:
            if _disk_full(folder):  # e.g. rerun's "File-writer thread shut down prematurely"
                raise OutputError(f"{path}: cannot write the {what}: no space left on device") from err
            raise
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def private_folder(parent: Path, prefix: str) -> Path:
    """A new folder ``<parent>/<prefix><host>-<pid>-<random>`` (mode 0700), for this process alone.

    First, once per process and folder, the folders of the same prefix that processes of this host
    left behind and that are gone (:func:`sweep_abandoned`): what a run killed with SIGKILL (the
    OOM killer, a scheduler) or a Ray worker killed mid-drive could not remove.
    """
    key = (str(parent), prefix)
    if key not in _SWEPT:
        _SWEPT.add(key)
        sweep_abandoned(parent, prefix)
    folder = parent / f"{prefix}{_HOST}-{os.getpid()}-{secrets.token_hex(4)}"
    folder.mkdir(mode=0o700)
    return folder


@contextlib.contextmanager
def scratch_folder(prefix: str) -> Iterator[Path]:
    """A :func:`private_folder` in the temporary directory, removed at the end (like
    ``tempfile.TemporaryDirectory``, but one that a killed process left is removed later)."""
    folder = private_folder(Path(tempfile.gettempdir()), prefix)
    try:
        yield folder
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def sweep_abandoned(parent: Path, prefix: str) -> list[Path]:
    """Remove the folders :func:`private_folder` made in *parent* for processes of this host that
    no longer exist; returns them. A folder of another host (a shared file system) or of a live
    process is never touched; a reused process id only keeps a folder longer."""
    removed: list[Path] = []
    mine = f"{prefix}{_HOST}-"
    try:
        entries = list(os.scandir(parent))
    except OSError:
        return removed
    for entry in entries:
        if not entry.name.startswith(mine):
            continue
        pid_text = entry.name[len(mine):].split("-", 1)[0]
        if not pid_text.isdigit() or _alive(int(pid_text)):
            continue
        with contextlib.suppress(OSError):
            if entry.is_dir(follow_symlinks=False):
                shutil.rmtree(entry.path, ignore_errors=True)
                removed.append(Path(entry.path))
    if removed:
        log.debug("removed %d folder(s) left in %s by processes that are gone", len(removed), parent)
    return removed


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's process
        return True
    return True


#: This host in private folders' names (letters, digits, dots and dashes only).
_HOST = "".join(c if c.isalnum() or c in ".-" else "-" for c in socket.gethostname()) or "host"
_SWEPT: set[tuple[str, str]] = set()


class _Drain:
    """A named pipe beside *target* and a thread copying it into *target* (see :func:`atomic_write`).

    ``with _Drain(target) as fifo:`` -- on a clean exit, waits (interruptibly) until the writer has
    closed the pipe and raises the first write error; on an exception, stops writing and lets the
    thread drop whatever still comes until the writer closes.
    """

    CHUNK = 1 << 20

    def __init__(self, target: Path) -> None:
        # a short fixed name in the write's own scratch folder: "<name>.pipe" did not fit the file
        # system for a name of 251+ characters, which the output itself still fits
        self.fifo = target.with_name("writer.pipe")
        self.error: OSError | None = None
        self._abandoned = False
        os.mkfifo(self.fifo, 0o600)
        self._out: int | None = os.open(target, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
        self._thread = threading.Thread(target=self._run, name=f"drain {target.name}", daemon=True)

    def __enter__(self) -> Path:
        self._thread.start()
        return self.fifo

    def __exit__(self, kind: type[BaseException] | None, *_: object) -> None:
        if kind is not None:
            self._abandoned = True
            self._unblock()
            return
        while self._thread.is_alive():  # the writer closes the pipe when it is done
            self._thread.join(0.2)  # short waits: signals are handled in between
        if self.error is not None:
            raise self.error

    def _unblock(self) -> None:
        """Let the thread's ``open`` return if the writer never opened the pipe."""
        with contextlib.suppress(OSError):
            os.close(os.open(self.fifo, os.O_WRONLY | os.O_NONBLOCK))

    def _run(self) -> None:
        try:
            with open(self.fifo, "rb", buffering=0) as source:
                while piece := source.read(self.CHUNK):
                    self._write(piece)
        except OSError as err:
            self.error = self.error or err
        finally:
            self._close()

    def _write(self, piece: bytes) -> None:
        if self._out is None:
            return
        if self._abandoned:
            self._close()
            return
        try:
            view = memoryview(piece)
            while view:
                view = view[os.write(self._out, view):]
        except OSError as err:
            self.error = err
            self._close()

    def _close(self) -> None:
        if self._out is not None:
            fd, self._out = self._out, None
            with contextlib.suppress(OSError):
                os.close(fd)


def _verified(verify: Callable[[Path], object], partial: Path, path: Path, what: str) -> None:
    """Run *verify* on the written file; any failure is an :class:`OutputError` naming *path*."""
    try:
        verify(partial)
    except OutputError as err:
        raise OutputError(str(err).replace(str(partial), str(path))) from err
    except Exception as err:
        if isinstance(err, OSError) or _disk_full(partial.parent):
            raise
        reason = str(err).replace(str(partial), str(path))
        raise OutputError(f"{path}: the {what} written does not read back: {reason}") from err


def _write_error(path: Path, what: str, err: OSError, folder: Path) -> OutputError:
    reason = err.strerror or str(err)
    if _disk_full(folder) and "space" not in reason:
        reason = f"{reason} (no space left on device)"
    return OutputError(f"{path}: cannot write the {what}: {reason}")


def _disk_full(folder: Path) -> bool:
    """True when the file system of *folder* has (almost) no free block or inode left."""
    try:
        vfs = os.statvfs(folder)
    except OSError:
        return False
    return vfs.f_bavail * vfs.f_frsize < 64 * 1024 or (vfs.f_files > 0 and vfs.f_favail == 0)


def _fsync(path: Path, *, directory: bool = False) -> None:
    fd = os.open(path, os.O_RDONLY | (os.O_DIRECTORY if directory else 0))
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


_UMASK_LOCK = threading.Lock()


def _umask() -> int:
    with _UMASK_LOCK:
        mask = os.umask(0o022)
        os.umask(mask)
    return mask


# ---- verifying a Rerun recording -------------------------------------------------------------------

#: The end of a Rerun 0.41 .rrd: the ``End`` message (a 16-byte header: kind 0, payload length, then
#: the RRD footer payload), then a 32-byte stream footer: payload offset (u64), payload length (u64),
#: checksum (u32), b"RRF2", b"FOOT", footer version (u32); the file starts with b"RRF2".
_RRD_MAGIC = b"RRF2"
_STREAM_FOOTER = struct.Struct("<QQI4s4sI")
_MESSAGE_HEADER = struct.Struct("<QQ")
_END_MESSAGE = 0
#: The Rerun versions whose footer layout :func:`verify_rrd` reads; others go to ``rerun rrd verify``.
_KNOWN_FOOTER_VERSIONS = ("0.41.",)


def verify_rrd(path: Path) -> None:
    """Raise :class:`OutputError` unless the .rrd at *path* ends in a complete Rerun footer.

    Reads 60 bytes (microseconds, whatever the size): the header magic, the stream footer and the
    ``End`` message header it points to, and checks that they agree with each other and with the
    file's length. A file cut anywhere (full disk, killed writer) fails. The payload's checksum is
    not computed (that is what ``rerun rrd verify`` adds, at ~0.15 s per 8 MB).
    """
    import rerun

    if not rerun.__version__.startswith(_KNOWN_FOOTER_VERSIONS):
        _verify_rrd_with_cli(path)
        return
    problem = _rrd_footer_problem(path)
    if problem is not None:
        raise OutputError(f"{path}: the recording is incomplete ({problem})")


def _rrd_footer_problem(path: Path) -> str | None:
    """What is wrong with the end of the .rrd at *path*, or None when its footer is complete."""
    with path.open("rb") as handle:
        size = os.fstat(handle.fileno()).st_size
        if size < 12 + _MESSAGE_HEADER.size + _STREAM_FOOTER.size:
            return f"{size} bytes, too short for a recording"
        if handle.read(4) != _RRD_MAGIC:
            return "no Rerun header"
        handle.seek(size - _STREAM_FOOTER.size)
        offset, length, _crc, magic, ident, _version = _STREAM_FOOTER.unpack(handle.read(_STREAM_FOOTER.size))
        if (magic, ident) != (_RRD_MAGIC, b"FOOT"):
            return "no end-of-stream footer: the file was cut"
        if offset < _MESSAGE_HEADER.size or offset + length + _STREAM_FOOTER.size != size:
            return "the footer does not match the file's length"
        handle.seek(offset - _MESSAGE_HEADER.size)
        kind, header_length = _MESSAGE_HEADER.unpack(handle.read(_MESSAGE_HEADER.size))
        if kind != _END_MESSAGE or header_length != length:
            return "the footer does not point at the end-of-stream message"
    return None


def _verify_rrd_with_cli(path: Path) -> None:
    """``rerun rrd verify`` (a Rerun version whose footer layout this module does not know)."""
    import sys

    rerun_cli = shutil.which("rerun", path=str(Path(sys.executable).parent)) or shutil.which("rerun")
    if rerun_cli is None:
        log.warning("cannot verify %s: no `rerun` command found", path)
        return
    result = subprocess.run([rerun_cli, "rrd", "verify", str(path)], capture_output=True, text=True)
    if result.returncode != 0:
        reason = (result.stderr.strip().splitlines() or ["rejected by rerun rrd verify"])[-1]
        raise OutputError(f"{path}: the recording is incomplete ({reason})")


# ---- signals ---------------------------------------------------------------------------------------


class Interrupted(KeyboardInterrupt):
    """SIGTERM or SIGHUP (or SIGINT) received: unwinds like Ctrl-C; ``signum`` says which."""

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


#: The signals a run ends on as on Ctrl-C: what ``timeout``, CI runners, schedulers and a closed
#: terminal send.
INTERRUPT_SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)


#: Signals received inside :func:`interrupt_on_signals` (the last one counts).
_received: list[int] = []


def check_interrupted() -> None:
    """Raise :class:`Interrupted` again for a signal already received.

    The handler's own raise is lost when the signal lands while Python runs a finalizer (a
    ``__del__``, such as a Rerun stream's flush on garbage collection) or a callback whose errors
    it prints and ignores: the run would then go on to the end (seen: a Ctrl-C during a batch
    finished every drive). The loops call this at every block and every drive.
    """
    if _received:
        raise Interrupted(_received[-1])


@contextlib.contextmanager
def interrupt_on_signals() -> Iterator[None]:
    """While inside, SIGINT, SIGTERM and SIGHUP raise :class:`Interrupted` in the main thread, and
    :func:`check_interrupted` raises it again until the block is left.

    Outside the main thread (no signal handlers can be set there) this does nothing.
    """

    def handler(signum: int, _frame: FrameType | None) -> None:
        _received.append(signum)
        raise Interrupted(signum)

    _received.clear()
    previous: dict[int, object] = {}
    try:
        for signum in INTERRUPT_SIGNALS:
            previous[signum] = signal.signal(signum, handler)
    except ValueError:  # not the main thread
        pass
    try:
        yield
    finally:
        for number, old in previous.items():
            signal.signal(number, old)  # type: ignore[arg-type]
        _received.clear()


def interrupt_exit_code(err: KeyboardInterrupt) -> int:
    """128 + the signal's number (the shell's convention): 130 Ctrl-C, 143 SIGTERM, 129 SIGHUP."""
    return 128 + getattr(err, "signum", signal.SIGINT)
