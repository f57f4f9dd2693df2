"""Running ahead: the first steps of a drive's pipeline in a forked child process, on a second core.

``replay DRIVE`` spends its time in two halves of about the same size: reading, decoding,
alignment, the Kalman filter, the roadway classifier, the features and the DSS (steps 1-7 of
:mod:`replay.pipeline`), and the attribution and the recording's views (steps 8-9, the sink).
Each half is Python-heavy, so threads would only take turns; a child process runs the first half
while this one runs the second. :class:`Ahead` is the mechanism, nothing of the pipeline: a
generator run in the child, its items sent through a pipe, its return value (what the run found:
warnings, statistics) sent at the end, its exception raised here as the same exception. A full
pipe stops the child, so memory stays bounded by a few items.

The child is forked (a few milliseconds, where a fresh interpreter would cost 0.4-0.6 s of
imports), so it starts with everything this process has built: settings, models, the DBC, the
map resolver. It must open its own files (an sqlite3 connection must not cross a fork) and never
calls into a library's threads (numpy's and Rerun's start at import; Python 3.12+ warns about
forking them, and the warning is silenced here for that reason). Records our packages log in the
child are logged again here, so the terminal and the recording see them as if logged here. The
child ignores Ctrl-C (the whole process group gets it; this process decides and stops the child)
and ends when this process closes the pipe or dies (it holds no copy of this process's end).
"""

from __future__ import annotations

import contextlib
import fcntl
import logging
import multiprocessing
import os
import signal
import sys
import warnings
from collections.abc import Callable, Generator
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any, Generic, TypeVar

from replay.errors import DriveError

T = TypeVar("T")
R = TypeVar("R")

#: Bytes the pipe holds (Linux): several blocks of 10 s, where the default 64 KiB is half of one
#: and the child would wait for every block to be taken.
PIPE_BYTES = 1 << 20


def worth_running_ahead() -> bool:
    """A second core on Linux; ``REPLAY_AHEAD=0`` keeps every step in this process.

    Linux only: a forked child is safe there with numpy's OpenBLAS (it re-initialises its threads
    after a fork), while macOS's Accelerate and system frameworks are not fork-safe without exec.
    """
    if os.environ.get("REPLAY_AHEAD", "1") == "0" or not sys.platform.startswith("linux"):
        return False
    return len(os.sched_getaffinity(0)) >= 2


class Ahead(Generic[T, R]):
    """The items of ``produce()`` made in a child process forked now; one pass.

    Iterate :meth:`items`; its return value (``yield from``) is ``produce``'s. *path* names the
    drive in the error raised when the child dies without a word.
    """

    def __init__(self, produce: Callable[[], Generator[T, None, R]], *, path: Path, name: str) -> None:
        self.path = path
        context = multiprocessing.get_context("fork")
        self._conn, child_end = context.Pipe(duplex=False)
        _widen(child_end)
        self._process = context.Process(target=_run_child, args=(produce, child_end, self._conn),
                                        daemon=True, name=name)
        try:
            with warnings.catch_warnings():
                # Python 3.12+: forking a process with threads may deadlock the child; this child
                # uses none of them (see the module's docstring).
                warnings.simplefilter("ignore", DeprecationWarning)
                self._process.start()
        except BaseException:  # no child (EAGAIN, ENOMEM): no pipe left open either
            self._conn.close()
            raise
        finally:
            child_end.close()

    def items(self) -> Generator[T, None, R]:
        if self._conn.closed:
            raise RuntimeError(f"{self.path}: the child's items were read once already")
        try:
            while True:
                try:
                    kind, payload = self._conn.recv()
                except EOFError:
                    self._process.join()
                    raise DriveError(f"{self.path}: the process reading the drive ended unexpectedly "
                                     f"(exit code {self._process.exitcode})") from None
                except Exception as err:  # what it sent does not unpickle (an exception's own args)
                    raise DriveError(f"{self.path}: the process reading the drive sent what cannot be "
                                     f"read back: {type(err).__name__}: {err}") from err
                if kind == "item":
                    yield payload
                elif kind == "log":
                    name, level, message = payload
                    logging.getLogger(name).log(level, "%s", message)
                elif kind == "done":
                    result: R = payload
                    return result
                else:
                    raise payload
        finally:
            self.close()

    def close(self) -> None:
        """Stop the child (at once if it is still working) and release the pipe; idempotent."""
        self._conn.close()
        if self._process.is_alive():
            self._process.terminate()
        self._process.join()


def _widen(conn: Connection) -> None:
    """Let the pipe hold :data:`PIPE_BYTES` where the system allows it (Linux; no-op elsewhere)."""
    set_size = getattr(fcntl, "F_SETPIPE_SZ", None)
    if set_size is None:
        return
    with contextlib.suppress(OSError):  # above /proc/sys/fs/pipe-max-size: keep the default
        fcntl.fcntl(conn.fileno(), set_size, PIPE_BYTES)


class _Forward(logging.Handler):
    """In the child: every record that reaches the root logger, sent to the parent to be logged."""

    def __init__(self, conn: Connection) -> None:
        super().__init__()
        self.conn = conn

    def emit(self, record: logging.LogRecord) -> None:
        self.conn.send(("log", (record.name, record.levelno, record.getMessage())))


def _run_child(produce: Callable[[], Generator[Any, None, Any]], conn: Connection,
               parent_end: Connection) -> None:
    """The child: send each item, then the return value; or the error."""
    # The fork copied the parent's end of the pipe: closed here, the parent's death leaves the pipe
    # without a reader, and the next send fails (BrokenPipeError) instead of waiting for ever.
    parent_end.close()
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C reaches the whole group: the parent decides
    for number in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(number, signal.SIG_DFL)  # not the parent's handlers, inherited with the fork
    root = logging.getLogger()
    for handler in list(root.handlers):  # the parent prints what the child logs, once
        root.removeHandler(handler)
    root.addHandler(_Forward(conn))
    try:
        items = produce()
        while True:
            try:
                item = next(items)
            except StopIteration as stop:
                conn.send(("done", stop.value))
                break
            conn.send(("item", item))
    except BrokenPipeError:  # the parent stopped listening
        pass
    except BaseException as err:  # every error goes to the parent, which raises it
        _send_error(conn, err)
    finally:
        conn.close()


def _send_error(conn: Connection, err: BaseException) -> None:
    try:
        conn.send(("error", err))
    except BrokenPipeError:
        return
    except Exception:  # an exception that does not pickle: its message does
        with contextlib.suppress(BrokenPipeError):
            conn.send(("error", DriveError(f"{type(err).__name__}: {err}")))
