"""Decompression of chunks and messages: zstd, lz4 (frame format) and bz2, with their real errors.

The one module that imports the decompressors. Each call is bounded: the output never grows past
the size the container declares (plus one byte, to notice a chunk that is longer than declared),
so a corrupt size field or a decompression bomb cannot exhaust memory. Every failure of a
decompressor (zstd "data corruption", lz4 frame errors, bz2 "invalid data stream", data that ends
early) becomes one :class:`CorruptData`, whose message names the codec and the cause; the callers
skip that chunk and go on.

:func:`decompress_prefix` is for the last chunk of a file cut short: it returns whatever the
stream yields before the cut instead of failing.

zstd comes from the standard library from Python 3.14 (``compression.zstd``) and from its
backport ``backports.zstd`` before; lz4 from ``lz4.frame``. Both are declared dependencies: a
missing one is an ImportError here, at import, naming the package to install.
"""

from __future__ import annotations

import bz2
import sys
from collections.abc import Callable
from typing import Protocol

if sys.version_info >= (3, 14):
    from compression import zstd
else:
    try:
        from backports import zstd
    except ImportError as err:  # pragma: no cover - the dependency is declared
        raise ImportError(
            "replay needs the zstd decompressor: pip install 'backports.zstd' (Python < 3.14)"
        ) from err
try:
    import lz4.frame as lz4_frame
except ImportError as err:  # pragma: no cover - the dependency is declared
    raise ImportError("replay needs the lz4 decompressor: pip install lz4") from err

#: Codec names as containers spell them (MCAP: "", "zstd", "lz4"; ROS 1: "none", "bz2", "lz4").
CODECS = ("", "none", "zstd", "lz4", "bz2")

#: Errors the decompressors raise on corrupt input (lz4 raises RuntimeError, bz2 OSError/EOFError).
DECOMPRESSION_ERRORS: tuple[type[BaseException], ...] = (
    zstd.ZstdError,
    RuntimeError,
    OSError,
    EOFError,
    ValueError,
)


class CorruptData(Exception):
    """Compressed data that does not decompress, or not to the size declared for it."""


_PREFIX_ERRORS: tuple[type[BaseException], ...] = (CorruptData, *DECOMPRESSION_ERRORS)


class _Decompressor(Protocol):
    def decompress(self, data: bytes, max_length: int = -1) -> bytes: ...


def _decompressor(codec: str) -> _Decompressor:
    if codec == "zstd":
        return zstd.ZstdDecompressor()
    if codec == "lz4":
        return lz4_frame.LZ4FrameDecompressor()
    if codec == "bz2":
        return bz2.BZ2Decompressor()
    raise CorruptData(f"unknown compression {codec!r}")


def decompress(data: bytes, codec: str, size: int) -> bytes:
    """``data`` decompressed with ``codec``; exactly ``size`` bytes or :class:`CorruptData`."""
    if codec in ("", "none"):
        if len(data) != size:
            raise CorruptData(f"uncompressed data of {len(data)} bytes, {size} declared")
        return data
    if size < 0:
        raise CorruptData(f"negative declared size {size}")
    decompressor = _decompressor(codec)
    try:
        out = decompressor.decompress(data, max_length=size + 1)
    except DECOMPRESSION_ERRORS as err:
        raise CorruptData(f"{codec}: {err}") from err
    if len(out) != size:
        raise CorruptData(f"{codec}: decompressed to {len(out)} bytes, {size} declared")
    return out


def decompress_prefix(data: bytes, codec: str, size: int) -> bytes:
    """As much of ``data`` (a compressed stream cut short) as decompresses, at most ``size`` bytes."""
    if codec in ("", "none"):
        return data[:size]
    try:
        decompressor = _decompressor(codec)
        return decompressor.decompress(data, max_length=max(size, 0))
    except _PREFIX_ERRORS:
        return b""


def zstd_message(data: bytes, limit: int) -> bytes:
    """One zstd frame (e.g. a message of a rosbag2 bag compressed message by message), at most
    ``limit`` bytes decompressed; :class:`CorruptData` on any error or an incomplete frame."""
    decompressor = zstd.ZstdDecompressor()
    try:
        out: bytes = decompressor.decompress(data, max_length=limit)
    except DECOMPRESSION_ERRORS as err:
        raise CorruptData(f"zstd: {err}") from err
    if not decompressor.eof:
        raise CorruptData(f"zstd: message incomplete or larger than {limit} bytes")
    return out


def open_zstd_file(path: str) -> Callable[[int], bytes]:
    """A reader of the zstd-compressed file ``path``: ``read(n)`` returns up to n decompressed bytes
    (b"" at its end); a cut or corrupt file ends the stream early with :class:`CorruptData`."""
    handle = zstd.open(path, "rb")

    def read(n: int) -> bytes:
        try:
            chunk: bytes = handle.read(n)
        except DECOMPRESSION_ERRORS as err:
            handle.close()
            raise CorruptData(f"zstd: {err}") from err
        if not chunk:
            handle.close()
        return chunk

    return read
