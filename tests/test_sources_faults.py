"""Fault injection at reader level: cut and damaged drives are read as far as they can be, or refused
with one line naming the file; never another exception, never unbounded time or memory.

The seed comes from conftest (``REPLAY_TEST_SEED``). Per container, the cases are: cuts at every
chunk boundary (and one byte either side) and at random offsets; single-byte flips at random
offsets inside chunks, in the summary section and at every byte of the footer; a rosbag2 directory
whose MCAP is cut (with and without its metadata.yaml); cut and damaged ROS 1 bags. Every case
ends with records (and, when something was lost, a warning and ``Drive.partial``) or a
:class:`DriveError` naming the file. What a cut drive yields is always a subset of what was
written; so is what a damaged drive yields when its chunks carry CRCs (without CRCs a flipped bit
inside compressed data can decompress to different bytes, which no reader can tell).
"""

from __future__ import annotations

import shutil
import time
import tracemalloc
from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from drive_variants import (
    RichDrive,
    Stream,
    expected_stream,
    mcap_chunk_bounds,
    normal_form,
    rewrite_mcap,
    rich_drive,
    write_drive,
)

from replay.errors import DriveError
from replay.sources import open_drive

#: Bounds every case must keep (generous: the machine is shared; a case takes ~10 ms).
CASE_SECONDS = 10.0
CASE_BYTES = 1 << 30
RANDOM_CUTS = 12
RANDOM_FLIPS = 12
#: Sources whose every footer byte is flipped (one case each)
FOOTER_SOURCES = ("rosbags-mcap", "mcap-zstd")


@dataclass
class Outcome:
    kind: str  # "read" or "refused"
    stream: Stream | None = None
    message: str = ""


def attempt(path: Path) -> Outcome:
    """Open and read ``path`` within the time and memory bounds; DriveError is a valid outcome."""
    tracemalloc.reset_peak()
    started = time.perf_counter()
    try:
        with open_drive(path) as drive:
            records = list(drive.records())
            outcome = Outcome(
                "read", normal_form(records, list(drive.warnings), drive.partial, drive.read_report)
            )
    except DriveError as err:
        message = str(err)
        assert message.startswith(f"{path}: "), message
        assert "\n" not in message
        outcome = Outcome("refused", message=message)
    elapsed = time.perf_counter() - started
    peak = tracemalloc.get_traced_memory()[1]
    assert elapsed < CASE_SECONDS, f"{path}: {elapsed:.1f} s"
    assert peak < CASE_BYTES, f"{path}: peak {peak / 2**20:.0f} MiB"
    return outcome


def assert_subset(got: Stream, full: Stream) -> None:
    """Everything read was written (no invented or altered record)."""
    assert all(fix in full.gps for fix in got.gps)
    assert all(image in full.images for image in got.images)
    assert all(text in full.texts for text in got.texts)
    rows = {row.tobytes() for row in full.can}
    assert all(row.tobytes() in rows for row in got.can)
    if got.imu:
        assert set(got.imu["t_ns"].tolist()) <= set(full.imu["t_ns"].tolist())


def lost_something(got: Stream, full: Stream) -> bool:
    return (len(got.gps), len(got.images), len(got.texts), len(got.can)) != (
        len(full.gps),
        len(full.images),
        len(full.texts),
        len(full.can),
    )


@pytest.fixture(scope="module")
def drive() -> RichDrive:
    return rich_drive(np.random.default_rng(7), seconds=2.0)


@pytest.fixture(scope="module")
def sources(drive: RichDrive, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    base = tmp_path_factory.mktemp("fault_sources")
    rosbags_mcap = write_drive(drive, base / "rosbags.mcap")
    files = {
        "rosbags-mcap": rosbags_mcap,
        "mcap-zstd": rewrite_mcap(rosbags_mcap, base / "zstd.mcap", compression="zstd", chunk_size=16384),
        "mcap-lz4": rewrite_mcap(rosbags_mcap, base / "lz4.mcap", compression="lz4", chunk_size=16384),
        "mcap-none": rewrite_mcap(rosbags_mcap, base / "none.mcap", compression="none", chunk_size=16384),
        "mcap-unchunked": rewrite_mcap(rosbags_mcap, base / "unchunked.mcap", use_chunking=False),
        "ros1": write_drive(drive, base / "plain.bag", "ros1", chunk_bytes=16384),
        "ros1-lz4": write_drive(drive, base / "lz4.bag", "ros1", compression="lz4", chunk_bytes=16384),
        "ros1-bz2": write_drive(drive, base / "bz2.bag", "ros1", compression="bz2", chunk_bytes=16384),
    }
    return files


#: Files whose chunks carry CRCs: a flip inside them is detected, never read as data.
WITH_CRCS = {"mcap-zstd", "mcap-lz4", "mcap-none"}


def mcap_summary_start(path: Path) -> int:
    blob = path.read_bytes()
    return int.from_bytes(blob[-8 - 20 : -8 - 12], "little")


def ros1_chunk_bounds(path: Path) -> list[int]:
    from rosbags.rosbag1 import Reader

    with Reader(path) as reader:
        return sorted({c.pos for c in reader.chunk_infos})


def cut(src: Path, dst: Path, at: int) -> Path:
    dst.write_bytes(src.read_bytes()[:at])
    return dst


def flip(src: Path, dst: Path, at: int, rng: np.random.Generator) -> Path:
    blob = bytearray(src.read_bytes())
    blob[at] ^= int(rng.integers(1, 256))
    dst.write_bytes(bytes(blob))
    return dst


def cases(
    sources: dict[str, Path], tmp: Path, rng: np.random.Generator
) -> Iterator[tuple[str, str, Path, bool]]:
    """(class of fault, source name, damaged file, whether it must be readable) for every case:
    a file cut after its first complete chunk has a channel and messages to read."""
    for name, src in sources.items():
        size = src.stat().st_size
        is_mcap = src.suffix == ".mcap"
        bounds = (
            (mcap_chunk_bounds(src) if name != "mcap-unchunked" else [])
            if is_mcap
            else ros1_chunk_bounds(src)
        )
        first_chunk_end = bounds[1] if is_mcap and len(bounds) > 1 else None
        if not is_mcap and len(bounds) > 1:
            first_chunk_end = bounds[1]  # the next chunk's start: the first one and its index are whole
        edges = {b + d for b in bounds[:4] for d in (-1, 1)} | set(bounds)
        cuts = sorted(e for e in edges if 0 < e < size) + sorted(rng.integers(1, size, RANDOM_CUTS).tolist())
        for i, at in enumerate(cuts):
            fault = "cut at a chunk boundary" if at in edges else "cut at a random offset"
            readable = first_chunk_end is not None and at >= first_chunk_end
            yield fault, name, cut(src, tmp / f"{name}-cut{i}{src.suffix}", at), readable
        first_data = 8 + 30 if is_mcap else 4096 + 13
        data_end = mcap_summary_start(src) if is_mcap else size
        for i, at in enumerate(rng.integers(first_data, data_end, RANDOM_FLIPS).tolist()):
            yield (
                "byte flip in the data",
                name,
                flip(src, tmp / f"{name}-flip{i}{src.suffix}", at, rng),
                False,
            )
        if is_mcap:
            summary = mcap_summary_start(src)
            footer = size - 8 - 29
            for i, at in enumerate(rng.integers(summary, footer, RANDOM_FLIPS).tolist()):
                yield (
                    "byte flip in the summary",
                    name,
                    flip(src, tmp / f"{name}-sflip{i}{src.suffix}", at, rng),
                    True,  # a damaged summary is read around by a scan
                )
            for i, at in enumerate(range(footer, size) if name in FOOTER_SOURCES else ()):
                yield (
                    "byte flip in the footer",
                    name,
                    flip(src, tmp / f"{name}-fflip{i}{src.suffix}", at, rng),
                    True,
                )


def test_damaged_drives_are_read_as_far_as_possible(
    sources: dict[str, Path], drive: RichDrive, tmp_path: Path, seed: int
) -> None:
    rng = np.random.default_rng(seed)
    full = expected_stream(drive)
    table: Counter[tuple[str, str]] = Counter()
    tracemalloc.start()
    try:
        for fault, name, path, readable in cases(sources, tmp_path, rng):
            outcome = attempt(path)
            table[(fault, outcome.kind)] += 1
            assert outcome.kind == "read" or not readable, outcome.message
            if outcome.stream is None:
                continue
            got = outcome.stream
            if fault.startswith("cut") or name in WITH_CRCS:
                assert_subset(got, full)
            if fault.startswith("cut") and lost_something(got, full):
                assert got.partial, f"{path}: lost records without saying so: {got.report}"
                assert any("read only in part" in w for w in got.warnings), got.warnings
            path.unlink()
    finally:
        tracemalloc.stop()
    print("\nfault class / outcome / cases:")  # the report's table (pytest -s shows it)
    for (fault, kind), n in sorted(table.items()):
        print(f"  {fault:28s} {kind:8s} {n}")
    assert sum(table.values()) > 300


def test_cut_mcap_keeps_every_chunk_before_the_cut(
    sources: dict[str, Path], drive: RichDrive, tmp_path: Path
) -> None:
    """Cut exactly at the start of chunk k: every message of chunks 0..k-1 is read."""
    src = sources["mcap-zstd"]
    full = expected_stream(drive)
    counts = []
    for k, at in enumerate(mcap_chunk_bounds(src)[2::6]):
        got = attempt(cut(src, tmp_path / f"k{k}.mcap", at)).stream
        assert got is not None
        assert_subset(got, full)
        assert got.partial and "truncated" in got.warnings[0]
        counts.append(len(got.can) + len(got.gps) + len(got.images))
    assert counts == sorted(counts) and counts[0] < counts[-1]


def test_rosbag2_with_a_cut_mcap_reads_up_to_the_cut(drive: RichDrive, tmp_path: Path, seed: int) -> None:
    rng = np.random.default_rng(seed)
    bag = write_drive(drive, tmp_path / "bag", "rosbag2")
    storage = next(bag.glob("*.mcap"))
    blob = storage.read_bytes()
    full = expected_stream(drive)
    tracemalloc.start()
    try:
        for i, at in enumerate(sorted(rng.integers(len(blob) // 10, len(blob), 12).tolist())):
            for keep_metadata in (True, False):
                damaged = tmp_path / f"cut{i}{'m' if keep_metadata else ''}"
                shutil.copytree(bag, damaged)
                (damaged / storage.name).write_bytes(blob[:at])
                if not keep_metadata:
                    (damaged / "metadata.yaml").unlink()
                outcome = attempt(damaged)
                assert outcome.stream is not None, outcome.message
                assert_subset(outcome.stream, full)
                assert outcome.stream.partial == lost_something(outcome.stream, full)
                assert any("truncated" in w for w in outcome.stream.warnings)
                if not keep_metadata:
                    assert any("no metadata.yaml" in w for w in outcome.stream.warnings)
    finally:
        tracemalloc.stop()


def test_cut_ros1_bag_reads_up_to_the_cut(sources: dict[str, Path], drive: RichDrive, tmp_path: Path) -> None:
    full = expected_stream(drive)
    for name in ("ros1", "ros1-lz4", "ros1-bz2"):
        src = sources[name]
        size = src.stat().st_size
        got = attempt(cut(src, tmp_path / f"{name}.bag", size * 2 // 3)).stream
        assert got is not None
        assert_subset(got, full)
        assert got.partial
        assert 0.4 * len(full.can) < len(got.can) < len(full.can)
        assert "truncated ROS 1 bag" in got.warnings[0]


def test_corrupt_chunk_is_skipped_and_reading_goes_on(
    sources: dict[str, Path], drive: RichDrive, tmp_path: Path
) -> None:
    """A zstd chunk whose data is corrupt ("data corruption") costs that chunk only."""
    src = sources["mcap-zstd"]
    bounds = mcap_chunk_bounds(src)
    middle = (bounds[len(bounds) // 2] + bounds[len(bounds) // 2 + 1]) // 2
    blob = bytearray(src.read_bytes())
    blob[middle : middle + 16] = bytes(16)
    damaged = tmp_path / "corrupt.mcap"
    damaged.write_bytes(bytes(blob))
    got = attempt(damaged).stream
    assert got is not None
    full = expected_stream(drive)
    assert_subset(got, full)
    assert got.partial
    assert 0.5 * len(full.can) < len(got.can) < len(full.can)
    assert any("1 corrupt chunk skipped" in w for w in got.warnings), got.warnings
    times = got.can["t_ns"]
    assert times[-1] == full.can["t_ns"][-1]  # reading went on after it


def test_bad_summary_start_falls_back_to_a_scan(
    sources: dict[str, Path], drive: RichDrive, tmp_path: Path
) -> None:
    """A footer pointing past the file (an OverflowError in the first release) is a linear scan."""
    for value in (2**64 - 1, 2**63, 10**12):
        blob = bytearray(sources["mcap-zstd"].read_bytes())
        at = len(blob) - 8 - 20
        blob[at : at + 8] = value.to_bytes(8, "little")
        damaged = tmp_path / f"summary{value}.mcap"
        damaged.write_bytes(bytes(blob))
        got = attempt(damaged).stream
        assert got is not None and got.same_records(expected_stream(drive))
        assert any("outside the file" in w and "linear scan" in w for w in got.warnings)


def test_cut_and_damaged_sqlite3_storage(drive: RichDrive, tmp_path: Path, seed: int) -> None:
    """A rosbag2 sqlite3 database cut short or with flipped bytes: records or a DriveError."""
    rng = np.random.default_rng(seed)
    bag = write_drive(drive, tmp_path / "bag", "rosbag2", storage="sqlite3")
    storage = next(bag.glob("*.db3"))
    blob = storage.read_bytes()
    full = expected_stream(drive)
    outcomes: Counter[str] = Counter()
    tracemalloc.start()
    try:
        for i, at in enumerate(rng.integers(0, len(blob), 16).tolist()):
            for fault in ("cut", "flip"):
                damaged = tmp_path / f"{fault}{i}"
                shutil.copytree(bag, damaged)
                target = damaged / storage.name
                target.write_bytes(
                    blob[:at] if fault == "cut" else flip(storage, target, at, rng).read_bytes()
                )
                outcome = attempt(damaged)
                outcomes[outcome.kind] += 1
                if outcome.stream is not None and fault == "cut":
                    assert_subset(outcome.stream, full)
    finally:
        tracemalloc.stop()
    assert sum(outcomes.values()) == 32


def test_rosbag2_compressed_file_by_file_and_cut(drive: RichDrive, tmp_path: Path) -> None:
    """A ``.mcap.zstd`` storage file (compression mode "file") cut short: decompressed as far as
    it goes, then read up to the cut like a bare MCAP file."""
    drive = rich_drive(np.random.default_rng(11), seconds=12.0)  # several zstd blocks of 128 KiB
    bag = write_drive(drive, tmp_path / "bag", "rosbag2", compression="zstd", compression_mode="file")
    (storage,) = bag.glob("*.mcap.zstd")
    blob = storage.read_bytes()
    full = expected_stream(drive)
    storage.write_bytes(blob[: len(blob) * 2 // 3])
    got = attempt(bag).stream
    assert got is not None
    assert_subset(got, full)
    assert got.partial and 0 < len(got.can) < len(full.can)


def _span_fault(blob: bytes, at: int, fault: str, rng: np.random.Generator) -> bytes:
    """``blob`` with bytes inserted at ``at``, deleted from it, or zeroed there."""
    if fault == "insert":
        return blob[:at] + rng.integers(0, 256, 700, np.uint8).tobytes() + blob[at:]
    if fault == "delete":
        return blob[:at] + blob[at + 300 :]
    return blob[:at] + bytes(400) + blob[at + 400 :]


@pytest.mark.parametrize("name", ["mcap-zstd", "mcap-lz4", "mcap-none"])
@pytest.mark.parametrize("fault", ["insert", "delete", "zeros"])
@pytest.mark.parametrize("chunk", ["first", "middle"])
def test_damage_inside_a_chunk_costs_that_chunk_not_the_rest(
    sources: dict[str, Path], drive: RichDrive, tmp_path: Path, seed: int, name: str, fault: str, chunk: str
) -> None:
    """Bytes inserted into a chunk, deleted from it or zeroed in it. An insertion or deletion moves
    every offset after it, the summary's too, so the file is read by a scan; the scan used to stop
    at the first record that was not where the last one said, and the rest of the drive was lost
    (the first chunk, which defines the channels: the whole drive). It now resynchronises at the
    next record, names the span it read around, and takes the channels from the summary."""
    rng = np.random.default_rng(seed)
    src = sources[name]
    bounds = mcap_chunk_bounds(src)  # start, end of every chunk
    k = 0 if chunk == "first" else 2 * (len(bounds) // 4)
    middle = (bounds[k] + bounds[k + 1]) // 2
    damaged = tmp_path / f"{fault}.mcap"
    damaged.write_bytes(_span_fault(src.read_bytes(), middle, fault, rng))
    full = expected_stream(drive)
    got = attempt(damaged).stream
    assert got is not None
    assert_subset(got, full)  # nothing invented from the damaged bytes
    assert got.partial and any("read only in part" in w for w in got.warnings), got.warnings
    # One chunk of many is lost at most, and reading went on to the end of the drive.
    assert len(got.can) > 0.6 * len(full.can)
    assert got.can["t_ns"][-1] == full.can["t_ns"][-1]
    assert got.gps and got.gps[-1] == full.gps[-1]
    if fault != "zeros":  # an insertion or a deletion leaves a span that is no record
        assert any("damaged span read around" in w for w in got.warnings), got.warnings


def test_random_bytes_in_a_chunk_are_not_read_as_records(
    sources: dict[str, Path], drive: RichDrive, tmp_path: Path, seed: int
) -> None:
    """64 KiB of random bytes inserted into an uncompressed chunk: the resynchronising scan does
    not take a record out of them (every record read was written) and finds the real ones after."""
    rng = np.random.default_rng(seed)
    src = sources["mcap-none"]
    bounds = mcap_chunk_bounds(src)
    at = (bounds[2] + bounds[3]) // 2
    blob = src.read_bytes()
    damaged = tmp_path / "random.mcap"
    damaged.write_bytes(blob[:at] + rng.integers(0, 256, 1 << 16, np.uint8).tobytes() + blob[at:])
    full = expected_stream(drive)
    got = attempt(damaged).stream
    assert got is not None
    assert_subset(got, full)
    assert got.can["t_ns"][-1] == full.can["t_ns"][-1]


def _read_with_a_damaged_start(src: Path, damaged: Path, span: int, full: Stream) -> Stream:
    """``src`` with its first ``span`` bytes overwritten, read: nothing invented, and a warning."""
    blob = bytearray(src.read_bytes())
    blob[:span] = bytes(range(1, 256)) * (span // 255) + bytes(range(1, span % 255 + 1))
    damaged.write_bytes(bytes(blob))
    got = attempt(damaged).stream
    assert got is not None
    assert_subset(got, full)
    assert any("damaged start" in w for w in got.warnings), got.warnings
    return got


@pytest.mark.parametrize("span", [3, 8, 30, 60])
def test_mcap_with_a_damaged_start_is_read_from_its_first_intact_record(
    sources: dict[str, Path], drive: RichDrive, tmp_path: Path, span: int
) -> None:
    """The magic (and the Header record) overwritten: the file still ends as an MCAP file, so it is
    read (was: "not a drive"); only records the damage reached are lost, with a warning."""
    full = expected_stream(drive)
    got = _read_with_a_damaged_start(sources["mcap-zstd"], tmp_path / f"start{span}.mcap", span, full)
    if span <= 30:  # magic and Header only: every message is there
        assert got.same_records(full)
    else:  # into the first chunk: that chunk is lost and said so
        assert got.partial and len(got.can) > 0.6 * len(full.can)


def test_a_file_that_is_no_mcap_at_either_end_is_still_refused(tmp_path: Path) -> None:
    junk = tmp_path / "junk.mcap"
    junk.write_bytes(bytes(range(256)) * 64)
    with pytest.raises(DriveError, match=r"junk\.mcap: not a drive"):
        open_drive(junk)


@pytest.mark.parametrize("name", ["ros1", "ros1-lz4", "ros1-bz2"])
@pytest.mark.parametrize("fault", ["insert", "delete", "zeros"])
def test_damage_inside_a_ros1_chunk_costs_that_chunk_not_the_rest(
    sources: dict[str, Path], drive: RichDrive, tmp_path: Path, seed: int, name: str, fault: str
) -> None:
    """The ROS 1 counterpart: an insertion or deletion moves the index the bag header points at,
    so the bag is scanned, and the scan used to stop at the damage. It resynchronises at the next
    record now; the chunks after the damage are read."""
    rng = np.random.default_rng(seed)
    src = sources[name]
    starts = ros1_chunk_bounds(src)
    middle = (starts[1] + starts[2]) // 2
    damaged = tmp_path / f"{fault}.bag"
    damaged.write_bytes(_span_fault(src.read_bytes(), middle, fault, rng))
    full = expected_stream(drive)
    got = attempt(damaged).stream
    assert got is not None
    assert_subset(got, full)
    assert got.partial, got.report
    assert len(got.can) > 0.6 * len(full.can)
    assert got.can["t_ns"][-1] == full.can["t_ns"][-1]


@pytest.mark.parametrize("span", [5, 13, 40, 5000])
def test_ros1_bag_with_a_damaged_start_is_read_from_its_first_intact_record(
    sources: dict[str, Path], drive: RichDrive, tmp_path: Path, span: int
) -> None:
    """The magic (and, beyond 13 bytes, the bag header) overwritten: a ``.bag`` is still read (was:
    "not a drive"); with the bag header gone the index cannot be found, so the chunks are scanned."""
    full = expected_stream(drive)
    got = _read_with_a_damaged_start(sources["ros1-lz4"], tmp_path / f"start{span}.bag", span, full)
    if span <= 4096:  # the bag header is padded to 4 KiB: the first chunk is intact
        assert got.same_records(full)


def test_a_mcap_cut_in_its_first_chunk_and_padded_with_garbage_keeps_what_decompresses(
    sources: dict[str, Path], drive: RichDrive, tmp_path: Path, seed: int
) -> None:
    """A recorder that died inside its first chunk, the file then padded with bytes that are no
    zstd data: the part of the chunk before the cut decompresses and is read (was: nothing, the
    error ended the prefix and the drive was refused)."""
    rng = np.random.default_rng(seed)
    src = sources["rosbags-mcap"]
    first = mcap_chunk_bounds(src)
    blob = src.read_bytes()
    at = first[0] + 3 * (first[1] - first[0]) // 4
    damaged = tmp_path / "padded.mcap"
    damaged.write_bytes(blob[:at] + rng.integers(0, 256, first[1] - at + 5000, np.uint8).tobytes())
    got = attempt(damaged).stream
    assert got is not None
    assert got.can.size and got.partial
    assert_subset(got, expected_stream(drive))


@pytest.fixture(scope="module")
def sqlite_bag(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A sqlite3 bag whose camera frames (20 KB) span overflow pages."""
    import dataclasses

    rng = np.random.default_rng(11)
    rich = rich_drive(rng, seconds=6.0)
    frame = b"\xff\xd8" + rng.integers(0, 256, 20_000, np.uint8).tobytes() + b"\xff\xd9"
    rich.images = [dataclasses.replace(image, data=frame) for image in rich.images]
    return write_drive(rich, tmp_path_factory.mktemp("sqlite") / "bag", "rosbag2", storage="sqlite3")


def test_the_page_scan_of_an_intact_sqlite3_file_finds_every_row(sqlite_bag: Path) -> None:
    """The page-by-page reader against sqlite itself on an undamaged file: the same topics, and
    every message row with the same topic, timestamp and data (overflow pages included)."""
    import sqlite3

    from replay.sources.sqlite_pages import message_data, salvage

    storage = next(sqlite_bag.glob("*.db3"))
    found, reader = salvage(storage)
    try:
        db = sqlite3.connect(storage)
        query = "SELECT id, name, type, serialization_format FROM topics"
        topics = {i: (n, t, s) for i, n, t, s in db.execute(query)}
        query = "SELECT id, topic_id, timestamp, data FROM messages"
        rows = {i: (t, ts, bytes(d)) for i, t, ts, d in db.execute(query)}
        db.close()
        assert found.topics == topics and found.skipped == 0
        assert sorted(found.rowid.tolist()) == sorted(rows)
        assert any(len(d) > reader.usable for _, _, d in rows.values())  # some rows overflow a page
        for k, rowid in enumerate(found.rowid.tolist()):
            topic, stamp, data = rows[rowid]
            assert (found.topic_id[k], found.timestamp[k]) == (topic, stamp)
            assert message_data(reader, int(found.cell[k])) == data
        assert np.all(np.diff(found.timestamp) >= 0)
    finally:
        reader.close()


@pytest.mark.parametrize("fault", ["cut at 3/4", "burst in the middle", "damaged header", "zeroed pages"])
def test_a_damaged_sqlite3_bag_is_read_page_by_page(
    sqlite_bag: Path, tmp_path: Path, seed: int, fault: str
) -> None:
    """sqlite refuses a query at the first damaged page (every message lost: "database disk image
    is malformed"); the reader then reads the rows the pages still hold, and says so."""
    import sqlite3

    rng = np.random.default_rng(seed)
    storage = next(sqlite_bag.glob("*.db3"))
    blob = bytearray(storage.read_bytes())
    n = len(blob)
    if fault == "cut at 3/4":
        blob = blob[: 3 * n // 4]
    elif fault == "burst in the middle":  # over a leaf page of rows (sqlite misses an overflow page)
        leaf = next(at for at in range(n // 2 // 4096 * 4096, n, 4096) if blob[at] == 0x0D)
        blob[leaf : leaf + 3000] = rng.integers(0, 256, 3000, np.uint8).tobytes()
    elif fault == "damaged header":
        blob[:40] = bytes(40)
    else:
        blob[n // 3 : n // 3 + 3 * 4096] = bytes(3 * 4096)
    damaged = tmp_path / "bag"
    shutil.copytree(sqlite_bag, damaged)
    (damaged / storage.name).write_bytes(bytes(blob))
    with sqlite3.connect(damaged / storage.name) as db, pytest.raises(sqlite3.DatabaseError):
        db.execute("SELECT topic_id, timestamp, data FROM messages ORDER BY timestamp").fetchall()
    with open_drive(sqlite_bag) as drive:
        full = normal_form(list(drive.records()), [], False, "")
    got = attempt(damaged).stream
    assert got is not None
    assert_subset(got, full)
    assert got.partial and any("read page by page" in w for w in got.warnings), got.warnings
    assert len(got.can) > 0.5 * len(full.can) and len(got.gps) > 0.5 * len(full.gps)


#: A record of an opcode in 0x10-0x7F, which the MCAP spec reserves for later minor versions.
LATER_VERSION_RECORD = bytes([0x42]) + (12).to_bytes(8, "little") + bytes(range(12))
DATA_END_BYTES = 1 + 8 + 4


@pytest.mark.parametrize("where", ["data section", "summary"])
def test_a_record_of_a_later_mcap_version_is_skipped_not_taken_for_damage(
    sources: dict[str, Path], drive: RichDrive, tmp_path: Path, where: str
) -> None:
    """The spec keeps files backward compatible within a major version, new records included, so
    a reader skips a record whose opcode it does not know. One such record (0x42) in a summary
    used to throw the whole index away ("unknown opcode"), and in a data section it was reported
    as a damaged span and the drive marked read only in part."""
    from mcap.writer import IndexType

    # Without chunk indexes the data section is walked (no damage: the writer chose it); with
    # them the summary is read and the data section is not.
    index_types = IndexType.NONE if where == "data section" else IndexType.ALL
    src = rewrite_mcap(
        sources["rosbags-mcap"], tmp_path / "src.mcap", compression="zstd", chunk_size=16384,
        index_types=index_types, use_summary_offsets=False, enable_crcs=False,
    )  # fmt: skip
    blob = src.read_bytes()
    summary_start = mcap_summary_start(src)
    at = summary_start - DATA_END_BYTES if where == "data section" else summary_start
    if where == "data section":  # the summary moves on by the record: the footer says so
        footer = len(blob) - 8 - 20
        moved = (summary_start + len(LATER_VERSION_RECORD)).to_bytes(8, "little")
        blob = blob[:footer] + moved + blob[footer + 8 :]
    later = tmp_path / "later.mcap"
    later.write_bytes(blob[:at] + LATER_VERSION_RECORD + blob[at:])
    full = expected_stream(drive)
    got = attempt(later).stream
    assert got is not None
    assert not lost_something(got, full)
    assert not got.partial
    assert got.warnings == [], got.warnings
