"""The terminal side of a run's warnings: each printed once, and every one also kept for the recording.

A drive's warnings are found in several places: the reader, the stages and the sink list theirs
(:meth:`replay.sources.Drive.warnings`, :meth:`replay.pipeline.DrivePipeline.warnings`), and some
modules log theirs as they happen (the reader's truncation notice, the CSS filter's re-acquisitions).
:func:`configure` sets up the CLI's logging so that the terminal shows each distinct warning once
(:class:`WarningsOnce`), whatever ``-q`` says about printing; :func:`collect_warnings` keeps the
warnings our packages log while a drive runs, so that ``run_drive`` logs them into the recording's
event log with the others, once each.
"""

from __future__ import annotations

import contextlib
import logging
from collections.abc import Iterator

#: Loggers whose warnings belong to the drive (ours; not rerun's or numpy's).
PACKAGES = ("replay", "estimator", "geo")
FORMAT = "replay: %(levelname)s: %(message)s"


class WarningsOnce(logging.Filter):
    """Lets each distinct warning message through once."""

    def __init__(self) -> None:
        super().__init__()
        self._seen: set[str] = set()

    def filter(self, record: logging.LogRecord) -> bool:
        if record.levelno != logging.WARNING:
            return True
        message = record.getMessage()
        if message in self._seen:
            return False
        self._seen.add(message)
        return True


class _Terminal(logging.StreamHandler):
    """The CLI's own stderr handler (told apart from an embedding program's handlers)."""


def configure(*, verbose: bool, quiet: bool) -> None:
    """The CLI's logging: one stderr handler (unless the program embedding us has its own), warnings
    once, ``-q`` showing errors only. Warnings are still *emitted* under ``-q`` (the root level stays
    at WARNING) so that :func:`collect_warnings` gets them for the recording."""
    root = logging.getLogger()
    root.setLevel(logging.DEBUG if verbose else logging.WARNING)
    if not root.handlers:
        terminal = _Terminal()
        terminal.setFormatter(logging.Formatter(FORMAT))
        root.addHandler(terminal)
    for handler in root.handlers:
        for old in [f for f in handler.filters if isinstance(f, WarningsOnce)]:
            handler.removeFilter(old)
        handler.addFilter(WarningsOnce())
        if isinstance(handler, _Terminal):
            handler.setLevel(logging.ERROR if quiet else logging.NOTSET)


class _Collector(logging.Handler):
    def __init__(self) -> None:
        super().__init__(logging.WARNING)
        self.messages: list[str] = []

    def emit(self, record: logging.LogRecord) -> None:
        if record.name.split(".", 1)[0] in PACKAGES:
            self.messages.append(record.getMessage())


@contextlib.contextmanager
def collect_warnings() -> Iterator[list[str]]:
    """The warnings our packages log inside the block, in order (they still reach the terminal)."""
    collector = _Collector()
    root = logging.getLogger()
    root.addHandler(collector)
    try:
        yield collector.messages
    finally:
        root.removeHandler(collector)
