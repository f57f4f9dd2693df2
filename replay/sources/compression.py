"""Decompression of chunks and messages: zstd, lz4 (frame format) and bz2, with their real errors.

The one module that imports the decompressors. Each call is bounded: the output never grows past
the size the container declares (a zstd frame's own content size is checked against it before
anything is allocated), so a corrupt size field or a decompression bomb cannot exhaust memory.
Every failure of a decompressor (zstd "data corruption", lz4 frame errors, bz2 "invalid data
stream", data that ends early) becomes one :class:`CorruptData`, whose message names the codec
and the cause; the callers skip that chunk or message and go on.

:func:`decompress_prefix` is for the last chunk of a file cut short: it returns whatever the
stream yields before the cut instead of failing.

zstd is read with ``zstandard``, whose decompression context is reused from call to call: a
rosbag2 bag compressed message by message holds millions of zstd frames, and a new context per
frame (what ``compression.zstd`` / ``backports.zstd`` do) costs 50 us each, 100 times the
decompression itself. lz4 comes from ``lz4.frame``, bz2 from the standard library. Both are
declared dependencies: a missing one is an ImportError here, at import, naming the package.
"""

from __future__ import annotations

import bz2
import io
from collections.abc import Callable
from typing import Protocol

import numpy as np

from replay.sources.cdr import gather

try:
    import zstandard
except ImportError as err:  # pragma: no cover - the dependency is declared
    raise ImportError("replay needs the zstd decompressor: pip install zstandard") from err
try:
    import lz4.frame as lz4_frame
except ImportError as err:  # pragma: no cover - the dependency is declared
    raise ImportError("replay needs the lz4 decompressor: pip install lz4") from err

#: Codec names as containers spell them (MCAP: "", "zstd", "lz4"; ROS 1: "none", "bz2", "lz4").
CODECS = ("", "none", "zstd", "lz4", "bz2")

#: What the decompressors raise on corrupt input: zstandard its ZstdError, lz4 RuntimeError, bz2
#: OSError ("invalid data stream"), ValueError or EOFError (data that ends early).
DECOMPRESSION_ERRORS: tuple[type[BaseException], ...] = (
    zstandard.ZstdError,
    RuntimeError,
    OSError,
    EOFError,
    ValueError,
)

_ZSTD = zstandard.ZstdDecompressor()  # one context, reused (not shared across threads)
#: Bytes read from a zstd stream at a time (whole-file decompression, cut chunks).
STREAM_BLOCK = 1 << 20
#: Read size of :func:`decompress_prefix` (what one read decompressed is lost with it on an error).
PREFIX_BLOCK = 1 << 16
#: Decompressed bytes of the frames decompressed in one call at most.
MAX_BULK_BYTES = 1 << 30


class CorruptData(Exception):
    """Compressed data that does not decompress, or not to the size declared for it."""


_PREFIX_ERRORS: tuple[type[BaseException], ...] = (CorruptData, *DECOMPRESSION_ERRORS)


class _Decompressor(Protocol):
    def decompress(self, data: bytes, max_length: int = -1) -> bytes: ...


def _streaming(codec: str) -> _Decompressor:
    if codec == "lz4":
        return lz4_frame.LZ4FrameDecompressor()
    if codec == "bz2":
        return bz2.BZ2Decompressor()
    raise CorruptData(f"unknown compression {codec!r}")


def _zstd(data: bytes, limit: int) -> bytes:
    """One zstd frame, at most ``limit`` bytes (its declared content size checked first)."""
    try:
        declared = zstandard.frame_content_size(data)
        if declared > limit:
            raise CorruptData(f"zstd: frame declares {declared:,} bytes, more than {limit:,}")
        out: bytes = _ZSTD.decompress(data, max_output_size=limit)
    except zstandard.ZstdError as err:
        raise CorruptData(f"zstd: {err}") from err
    return out


def decompress(data: bytes, codec: str, size: int) -> bytes:
    """``data`` decompressed with ``codec``; exactly ``size`` bytes or :class:`CorruptData`."""
    if codec in ("", "none"):
        if len(data) != size:
            raise CorruptData(f"uncompressed data of {len(data)} bytes, {size} declared")
        return data
    if size < 0:
        raise CorruptData(f"negative declared size {size}")
    if codec == "zstd":
        out = _zstd(data, size)
    else:
        try:
            out = _streaming(codec).decompress(data, max_length=size + 1)
        except DECOMPRESSION_ERRORS as err:
            raise CorruptData(f"{codec}: {err}") from err
    if len(out) != size:
        raise CorruptData(f"{codec}: decompressed to {len(out)} bytes, {size} declared")
    return out


def decompress_prefix(data: bytes, codec: str, size: int) -> bytes:
    """As much of ``data`` (a compressed stream cut short) as decompresses, at most ``size`` bytes."""
    size = max(size, 0)
    if codec in ("", "none"):
        return data[:size]
    pieces: list[bytes] = []
    try:
        if codec == "zstd":
            # What decompressed before an error is kept: a file cut inside a chunk and then
            # overwritten (or padded with garbage) fails at the first damaged block, not before.
            reader = _ZSTD.stream_reader(io.BytesIO(data))
            got = 0
            while got < size and (piece := reader.read(min(PREFIX_BLOCK, size - got))):
                pieces.append(piece)
                got += len(piece)
            return b"".join(pieces)
        return _streaming(codec).decompress(data, max_length=size)
    except _PREFIX_ERRORS:
        return b"".join(pieces)


def zstd_message(data: bytes, limit: int) -> bytes:
    """One zstd frame (a message of a rosbag2 bag compressed message by message), at most
    ``limit`` bytes; :class:`CorruptData` on any error."""
    return _zstd(data, limit)


def open_zstd_file(path: str) -> Callable[[int], bytes]:
    """A reader of the zstd-compressed file ``path``: ``read(n)`` returns up to n decompressed bytes
    (b"" at its end, or where a cut file ends); corrupt data raises :class:`CorruptData`."""
    handle = open(path, "rb")  # noqa: SIM115 (closed when the stream ends)
    reader = _ZSTD.stream_reader(handle, closefd=True)

    def read(n: int) -> bytes:
        try:
            chunk: bytes = reader.read(n)
        except DECOMPRESSION_ERRORS as err:
            reader.close()
            raise CorruptData(f"zstd: {err}") from err
        if not chunk:
            reader.close()
        return chunk

    return read


# --- many zstd frames at once (rosbag2 messages compressed one by one) ------------------------------

ZSTD_MAGIC = 0xFD2FB528
#: A zstd frame header (RFC 8878 3.1.1) is at most magic (4), descriptor (1), window (1),
#: dictionary id (4) and content size (8) bytes long.
ZSTD_HEADER_MAX = 18
_DICTIONARY_ID_BYTES = np.array([0, 1, 2, 4], np.int64)
_CONTENT_SIZE_BYTES = np.array([0, 2, 4, 8], np.int64)  # flag 0: 1 byte in a single-segment frame


def zstd_content_sizes(buf: np.ndarray, starts: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    """The content size each zstd frame at ``buf[starts[i]:]`` declares in its header, or -1
    (not a zstd frame, or a frame that does not say)."""
    head = gather(buf, starts, ZSTD_HEADER_MAX)
    magic = np.ascontiguousarray(head[:, :4]).view("<u4")[:, 0]
    descriptor = head[:, 4].astype(np.int64)
    single_segment = (descriptor >> 5) & 1
    size_flag = descriptor >> 6
    field = np.where((size_flag == 0) & (single_segment == 1), 1, _CONTENT_SIZE_BYTES[size_flag])
    at = 5 + (1 - single_segment) + _DICTIONARY_ID_BYTES[descriptor & 3]
    raw = gather(head.reshape(-1), np.arange(len(starts)) * ZSTD_HEADER_MAX + at, 8)
    value = np.ascontiguousarray(raw).view("<u8")[:, 0]
    mask = np.where(
        field >= 8, np.uint64(2**64 - 1), (np.uint64(1) << (8 * field).astype(np.uint64)) - np.uint64(1)
    )
    size = (value & mask).astype(np.int64)
    size = np.where(field == 2, size + 256, size)  # the 2-byte field is offset by 256
    valid = (magic == ZSTD_MAGIC) & (field > 0) & (lengths >= at + field) & (size >= 0)
    return np.where(valid, size, -1)


def decompress_zstd_frames(
    buf: np.ndarray, starts: np.ndarray, lengths: np.ndarray, limit: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """N zstd frames decompressed in one call: (buffer, starts, lengths) of their contents, or None
    when any frame lacks a content size within ``limit`` or does not decompress (the caller then
    decompresses them one by one, to find which)."""
    if not len(starts):
        empty = np.zeros(0, np.int64)
        return np.zeros(0, np.uint8), empty, empty
    sizes = zstd_content_sizes(buf, starts, lengths)
    if (sizes < 0).any() or sizes.max() > limit or int(sizes.sum()) > MAX_BULK_BYTES:
        return None
    segments = np.stack([starts, lengths], axis=1).astype("<u8")
    try:
        frames = zstandard.BufferWithSegments(np.ascontiguousarray(buf).data, segments.tobytes())
        decompressed = _ZSTD.multi_decompress_to_buffer(frames, threads=0)
    except zstandard.ZstdError:
        return None
    if decompressed.size() != int(sizes.sum()):
        return None
    out = np.frombuffer(b"".join(decompressed[i].tobytes() for i in range(len(decompressed))), np.uint8)
    out_starts = np.zeros(len(sizes), np.int64)
    np.cumsum(sizes[:-1], out=out_starts[1:])
    return out, out_starts, sizes
