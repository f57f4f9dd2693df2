"""Reading ahead: the drive read, decoded and aligned in a child process while this one estimates.

Reading, CAN decoding and alignment (step 1 of :mod:`replay.pipeline`) are Python-heavy and need
nothing of the estimator, so on a machine with a second core they run there: a child process opens
the same drive again (by path, with the same topics, time rules and CAN decoder), runs the same
:meth:`Aligner.blocks <replay.align.Aligner.blocks>` and sends each :class:`AlignedBlock` through a
pipe. The estimator's blocks are the very blocks the in-process reader makes (tests pin the two
together). A full pipe stops the child, so memory stays bounded by a few blocks.

When the child has read everything, it sends what reading found (the drive's warnings, report and
span; the aligner's statistics), and the parent's :class:`Drive` and :class:`Aligner` take it over:
after the last block they say exactly what they would have said had they read the drive
themselves. An error in the child (a drive cut before any data, a disk error) is raised here, the
same exception with the same message.

The child is forked (a few milliseconds, where a fresh interpreter costs 0.4-0.6 s of imports) when
the pipeline is made, before the recording is opened, and opens its own file handles: it shares no
handle (an sqlite3 connection must not cross a fork) and never calls into a library's threads. It
ignores Ctrl-C (the parent decides, and stops it) and ends when the parent closes the pipe.
"""

from __future__ import annotations

import contextlib
import fcntl
import multiprocessing
import os
import signal
import warnings
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, replace
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any

from geo.projection import LocalProjection
from replay.align import AlignedBlock, Aligner
from replay.can import CanDecoder
from replay.errors import DriveError
from replay.sources import Drive, open_drive
from replay.sources.timeline import TimelineConfig


def worth_reading_ahead() -> bool:
    """A second core to read on, and fork to start the reader cheaply (Linux, macOS);
    ``REPLAY_READ_AHEAD=0`` reads in the process all the same."""
    if os.environ.get("REPLAY_READ_AHEAD", "1") == "0":
        return False
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        cores = os.cpu_count() or 1
    return cores >= 2 and "fork" in multiprocessing.get_all_start_methods()


@dataclass(frozen=True, slots=True)
class _Request:
    """What the child needs to read the drive as the parent would."""

    path: Path
    topics: Mapping[str, str]
    timeline: TimelineConfig
    decoder: CanDecoder
    rate_hz: float
    block_frames: int


class ReadAhead:
    """The blocks of *drive*, aligned as *aligner* would, read in a child process started now."""

    def __init__(self, drive: Drive, aligner: Aligner) -> None:
        self.drive = drive
        self.aligner = aligner
        request = _Request(drive.path, dict(drive.overrides), drive.config, aligner.decoder,
                           aligner.rate_hz, aligner.block_frames)
        context = multiprocessing.get_context("fork")
        self._conn, child_end = context.Pipe(duplex=False)
        _widen(child_end)
        self._process = context.Process(target=_read, args=(request, child_end), daemon=True,
                                        name=f"replay-read {drive.path.name}")
        with warnings.catch_warnings():
            # Python 3.12+ warns that forking a process with threads (here: the ones numpy and
            # Rerun start at import) may deadlock the child; this child uses none of them.
            warnings.simplefilter("ignore", DeprecationWarning)
            self._process.start()
        child_end.close()

    def blocks(self) -> Iterator[AlignedBlock]:
        """Every block in order; then the drive and the aligner hold what the reading found.
        One pass, as :meth:`Drive.records`."""
        if self._conn.closed:
            raise RuntimeError(f"{self.drive.path}: the drive was read ahead once already")
        projection: LocalProjection | None = None
        try:
            while True:
                try:
                    message = self._conn.recv()
                except EOFError:
                    self._process.join()
                    raise DriveError(f"{self.drive.path}: the reading process ended unexpectedly "
                                     f"(exit code {self._process.exitcode})") from None
                kind = message[0]
                if kind == "block":
                    _, block, new_projection = message
                    if new_projection is not None:
                        projection = new_projection
                    yield replace(block, projection=projection) if projection is not None else block
                elif kind == "done":
                    _, drive_state, aligner_state = message
                    self.drive.adopt_reading(drive_state)
                    self.aligner.adopt_reading(aligner_state)
                    return
                else:
                    raise message[1]
        finally:
            self.close()

    def close(self) -> None:
        """Stop the child (at once if it is still reading) and release the pipe."""
        self._conn.close()
        if self._process.is_alive():
            self._process.terminate()
        self._process.join()


#: Bytes the pipe holds (Linux): ~8 blocks of 10 s ahead, where the default 64 KiB is half a block
#: and the reader would wait for every block to be taken.
PIPE_BYTES = 1 << 20


def _widen(conn: Connection) -> None:
    """Let the pipe hold :data:`PIPE_BYTES` where the system allows it (Linux; no-op elsewhere)."""
    set_size = getattr(fcntl, "F_SETPIPE_SZ", None)
    if set_size is None:
        return
    with contextlib.suppress(OSError):  # above /proc/sys/fs/pipe-max-size: keep the default
        fcntl.fcntl(conn.fileno(), set_size, PIPE_BYTES)


def _read(request: _Request, conn: Connection) -> None:
    """The child: read and align the drive, send each block, then what the reading found."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C reaches the whole group: the parent decides
    for number in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(number, signal.SIG_DFL)  # not the parent's handlers, inherited with the fork
    try:
        with open_drive(request.path, request.topics, timeline=request.timeline) as drive:
            aligner = Aligner(request.decoder, request.rate_hz, request.block_frames)
            sent: LocalProjection | None = None
            for block in aligner.blocks(drive.records()):
                # the projection, made once, crosses the pipe once (rebuilding it costs 0.1 ms)
                new = block.projection if block.projection is not sent else None
                sent = block.projection
                conn.send(("block", replace(block, projection=None), new))
            conn.send(("done", drive.reading_state(), aligner.reading_state()))
    except BrokenPipeError:  # the parent stopped listening
        pass
    except BaseException as err:  # every error goes to the parent, which raises it
        _send_error(conn, request.path, err)
    finally:
        conn.close()


def _send_error(conn: Connection, path: Path, err: BaseException) -> None:
    error: Any = err
    try:
        conn.send(("error", error))
    except BrokenPipeError:
        return
    except Exception:  # an exception that does not pickle: its message does
        try:
            conn.send(("error", DriveError(f"{path}: {type(err).__name__}: {err}")))
        except BrokenPipeError:
            return
