"""Re-write a bare MCAP drive with zstd chunk compression (for the drives bundled in git).

CAN frames are most of a drive and compress about 4:1; JPEG frames do not compress further. This
uses rosbags' public reader and writer only; the messages are copied byte for byte.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

from rosbags.highlevel import AnyReader
from rosbags.rosbag2 import CompressionFormat, CompressionMode, StoragePlugin, Writer

from replay.sources import typestore_for
from sim.errors import SimError


def compress_mcap(path: Path) -> int:
    """Replace the MCAP file *path* by a zstd-compressed copy; return the new size in bytes."""
    partial = path.with_name(f".{path.name}.zstd-partial")
    shutil.rmtree(partial, ignore_errors=True)
    store = typestore_for(2)
    writer = Writer(partial, version=9, storage_plugin=StoragePlugin.MCAP)
    writer.set_compression(CompressionMode.STORAGE, CompressionFormat.ZSTD)
    try:
        writer.open()
        with AnyReader([path]) as reader:
            out = {
                c.id: writer.add_connection(c.topic, c.msgtype, typestore=store) for c in reader.connections
            }
            for connection, t_ns, raw in reader.messages():
                writer.write(out[connection.id], t_ns, raw)
        writer.close()
    except Exception as err:
        shutil.rmtree(partial, ignore_errors=True)
        raise SimError(f"{path}: cannot compress ({err})") from err
    os.replace(partial / f"{partial.name}.mcap", path)
    shutil.rmtree(partial)
    return path.stat().st_size
