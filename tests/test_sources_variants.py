"""One drive written with every writer option reads back to identical records.

The drive (every stream: GPS, classic CAN with remote and error frames, camera, ECS/TCS, IMU) is
written by rosbags' writers through DriveWriter in each container and compression, and its bare
MCAP file is rewritten message by message with the ``mcap`` writer under each of its options:
compression none/lz4/zstd, chunked or not, tiny and huge chunks, each index kind present or
absent, CRCs on or off, channels only in the data section, messages shuffled. Every variant must
give exactly the records that were written: same times, values, bytes and CAN arrays.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from drive_variants import RichDrive, expected_stream, read_stream, rewrite_mcap, rich_drive, write_drive

WRITERS: dict[str, tuple[str, dict[str, Any]]] = {
    "mcap": ("mcap", {}),
    "mcap-zstd-chunks": ("mcap", {"compression": "zstd"}),
    "rosbag2-mcap": ("rosbag2", {}),
    "rosbag2-mcap-zstd-chunks": ("rosbag2", {"compression": "zstd"}),
    "rosbag2-mcap-zstd-per-message": ("rosbag2", {"compression": "zstd", "compression_mode": "message"}),
    "rosbag2-mcap-zstd-per-file": ("rosbag2", {"compression": "zstd", "compression_mode": "file"}),
    "rosbag2-sqlite3": ("rosbag2", {"storage": "sqlite3"}),
    "rosbag2-sqlite3-zstd-per-message": (
        "rosbag2",
        {"storage": "sqlite3", "compression": "zstd", "compression_mode": "message"},
    ),
    "rosbag2-sqlite3-zstd-per-file": (
        "rosbag2",
        {"storage": "sqlite3", "compression": "zstd", "compression_mode": "file"},
    ),
    "ros1": ("ros1", {}),
    "ros1-bz2": ("ros1", {"compression": "bz2"}),
    "ros1-lz4": ("ros1", {"compression": "lz4"}),
    "ros1-tiny-chunks": ("ros1", {"chunk_bytes": 2048}),
    "ros1-lz4-tiny-chunks": ("ros1", {"compression": "lz4", "chunk_bytes": 2048}),
}


def _index(*names: str) -> Any:
    from mcap.writer import IndexType

    value = IndexType.NONE
    for name in names:
        value |= IndexType[name]
    return value


REWRITES: dict[str, dict[str, Any]] = {
    "none-1MiB": {"compression": "none"},
    "lz4-1MiB": {"compression": "lz4"},
    "zstd-1MiB": {"compression": "zstd"},
    "zstd-tiny-chunks": {"compression": "zstd", "chunk_size": 512},
    "lz4-tiny-chunks": {"compression": "lz4", "chunk_size": 512},
    "none-tiny-chunks": {"compression": "none", "chunk_size": 512},
    "zstd-huge-chunk": {"compression": "zstd", "chunk_size": 1 << 30},
    "unchunked": {"use_chunking": False},
    "unchunked-shuffled": {"use_chunking": False, "shuffle": True},
    "zstd-tiny-chunks-shuffled": {"compression": "zstd", "chunk_size": 2048, "shuffle": True},
    "no-message-index": {"chunk_size": 2048, "index_types": _index("CHUNK")},
    "no-chunk-index": {"chunk_size": 2048, "index_types": _index("MESSAGE")},
    "no-index": {"chunk_size": 2048, "index_types": _index()},
    "no-summary-channels": {"chunk_size": 2048, "repeat_channels": False, "repeat_schemas": False},
    "no-statistics-no-summary-offsets": {
        "chunk_size": 2048,
        "use_statistics": False,
        "use_summary_offsets": False,
    },
    "no-crcs": {"chunk_size": 2048, "enable_crcs": False},
    "data-crcs": {"chunk_size": 2048, "enable_data_crcs": True},
}


@pytest.fixture(scope="module")
def drive() -> RichDrive:
    return rich_drive(np.random.default_rng(20261215), seconds=4.0)


@pytest.fixture(scope="module")
def source(drive: RichDrive, tmp_path_factory: pytest.TempPathFactory) -> Path:
    return write_drive(drive, tmp_path_factory.mktemp("source") / "drive.mcap")


@pytest.mark.parametrize("variant", list(WRITERS))
def test_every_writer_gives_the_records_written(drive: RichDrive, tmp_path: Path, variant: str) -> None:
    fmt, kwargs = WRITERS[variant]
    name = "drive.bag" if fmt == "ros1" else "drive.mcap" if fmt == "mcap" else "drive_bag"
    got = read_stream(write_drive(drive, tmp_path / name, fmt, **kwargs))
    assert got.warnings == []
    assert not got.partial
    assert got.same_records(expected_stream(drive))
    assert got.report.startswith("read ")


@pytest.mark.parametrize("variant", list(REWRITES))
def test_every_mcap_writer_option_gives_the_records_written(
    drive: RichDrive, source: Path, tmp_path: Path, variant: str, seed: int
) -> None:
    options = dict(REWRITES[variant])
    shuffle = np.random.default_rng(seed) if options.pop("shuffle", False) else None
    path = rewrite_mcap(source, tmp_path / f"{variant}.mcap", shuffle=shuffle, **options)
    got = read_stream(path)
    assert not got.partial, got.warnings
    assert got.same_records(expected_stream(drive))
    # a file read without its index says so, once; a file with every index reads silently
    assert len(got.warnings) <= 1
    if "index" in variant or "summary-channels" in variant:
        assert "linear scan" in got.report or got.warnings == []


def test_variants_are_really_different_files(drive: RichDrive, source: Path, tmp_path: Path) -> None:
    """The options change the bytes (else the test above would compare a file with itself)."""
    sizes = set()
    for variant in ("none-1MiB", "zstd-tiny-chunks", "unchunked", "no-index"):
        options = dict(REWRITES[variant])
        sizes.add(rewrite_mcap(source, tmp_path / f"{variant}.mcap", **options).stat().st_size)
    assert len(sizes) == 4
