"""The notebook API: read a drive and walk its aligned frames in a few lines.

>>> from replay import iter_frames
>>> for frame in iter_frames("drive.mcap"):
...     print(frame.observation.t_ns, frame.observation.signals["speed"])
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from pathlib import Path

from replay.align import DEFAULT_BLOCK_FRAMES, AlignedBlock, Aligner, FrameBundle
from replay.can import CanDecoder
from replay.sources import Drive, open_drive

__all__ = ["AlignedBlock", "Drive", "FrameBundle", "iter_blocks", "iter_frames", "open_drive"]


def iter_frames(
    path: str | Path,
    dbc: str | Path | None = None,
    signals: str | Path | None = None,
    rate_hz: float = 10.0,
    topics: Mapping[str, str] | None = None,
) -> Iterator[FrameBundle]:
    """Frames of the drive at ``path`` (see :mod:`replay.align`), decoded with ``dbc``/``signals``
    (None = the reference vehicle). The drive is closed when the iterator is exhausted or closed.

    Raises :class:`~replay.errors.DriveError` / :class:`~replay.errors.CanConfigError` at the
    first ``next()``, naming the file.
    """
    decoder = CanDecoder.from_files(dbc, signals)
    with open_drive(path, topics) as drive:
        yield from Aligner(decoder, rate_hz).frames(drive.records())


def iter_blocks(
    path: str | Path,
    dbc: str | Path | None = None,
    signals: str | Path | None = None,
    rate_hz: float = 10.0,
    topics: Mapping[str, str] | None = None,
    block_frames: int = DEFAULT_BLOCK_FRAMES,
) -> Iterator[AlignedBlock]:
    """The same frames as :func:`iter_frames`, a block of arrays at a time (:class:`AlignedBlock`)."""
    decoder = CanDecoder.from_files(dbc, signals)
    with open_drive(path, topics) as drive:
        yield from Aligner(decoder, rate_hz, block_frames).blocks(drive.records())
