"""The time rules (replay.sources.timeline): rogue stamps of each kind in each stream, clock jumps,
long gaps, uptime clocks. The records a drive yields always span only the time that has data, so
the frames an aligner makes are bounded by the data, never by the clock; every change is counted."""

from __future__ import annotations

import tracemalloc
from pathlib import Path

import numpy as np
import pytest

from replay.drive_writer import DriveWriter
from replay.records import CameraImage, CanBatch, DriveRecord, Gap, GpsFix, SignalSamples
from replay.sources import open_drive, typestore_for
from replay.sources.can_wire import serialize_can_cdr
from replay.sources.timeline import (
    TimelineConfig,
    TimelineStats,
    choose_times,
    segment,
    split_at_holes,
    timeline_warnings,
)

T0 = 1_767_225_600_000_000_000  # 2026-01-01
S = 1_000_000_000
BOOT = 5 * S  # a stamp at boot time (1970-01-01T00:00:05)
Y2037 = 2_114_380_800 * S  # a GPS fix in 2037
DAY = 86_400 * S
RATE_HZ = 10


# --- pure functions ---------------------------------------------------------------------------------


def fix(t: int) -> GpsFix:
    return GpsFix(t, "/gps/fix", 60.0, 25.0, 0.0, 0, None)


def can(times: list[int] | np.ndarray) -> CanBatch:
    t = np.asarray(times, np.int64)
    n = len(t)
    return CanBatch("/can/rx", t, np.full(n, 344, np.uint32), np.zeros(n, bool), np.full(n, 8, np.uint8),
                    np.zeros((n, 8), np.uint8), np.zeros(n, bool), np.zeros(n, bool))  # fmt: skip


def dense(start: int, seconds: float, hz: int = 20) -> list[DriveRecord]:
    return [fix(start + k * S // hz) for k in range(int(seconds * hz))]


def run(
    records: list[DriveRecord], config: TimelineConfig | None = None
) -> tuple[list[DriveRecord], TimelineStats]:
    stats = TimelineStats()
    return list(segment(records, config or TimelineConfig(), stats)), stats


def test_config_is_validated() -> None:
    with pytest.raises(ValueError, match="gap_s must be a finite number"):
        TimelineConfig(gap_s=float("nan"))
    with pytest.raises(ValueError, match="must exceed reorder_window_s"):
        TimelineConfig(gap_s=0.5, reorder_window_s=1.0)
    with pytest.raises(ValueError, match="min_island_records must be an integer"):
        TimelineConfig(min_island_records=-1)
    with pytest.raises(AttributeError):
        TimelineConfig().gap_s = 1.0  # type: ignore[misc]


def test_rule_a_far_stamps_use_the_log_time() -> None:
    stamps = np.array([0, T0 + 5, BOOT, Y2037, T0 - 59 * S, T0 + 61 * S])
    logs = np.full(6, T0)
    times, far = choose_times(stamps, logs, TimelineConfig())
    assert times.tolist() == [T0, T0 + 5, T0, T0, T0 - 59 * S, T0]
    assert far.tolist() == [False, False, True, True, False, True]  # a zero stamp is no stamp, not far


def test_a_long_gap_cuts_the_stream_with_a_gap_record() -> None:
    records = dense(T0, 10) + dense(T0 + 10 * S + 3600 * S, 10)
    out, stats = run(records)
    gaps = [r for r in out if isinstance(r, Gap)]
    assert len(gaps) == 1 and stats.gaps == [(gaps[0].start_ns, gaps[0].end_ns)]
    assert gaps[0].end_ns - gaps[0].start_ns == pytest.approx(3600 * S, abs=S)
    assert [r for r in out if not isinstance(r, Gap)] == records  # nothing lost
    assert out.index(gaps[0]) == 200  # between the two parts
    (line,) = timeline_warnings(stats, TimelineConfig())
    assert line.startswith("gap of 3600.1 s at 2026-01-01T00:00:09.950Z: no data, the estimator restarts")


def test_short_silence_is_no_gap() -> None:
    records = dense(T0, 10) + dense(T0 + 14 * S, 10)  # 4 s of silence < 5 s
    out, stats = run(records)
    assert out == records and stats.gaps == []


@pytest.mark.parametrize("where", ["start", "end", "middle"])
def test_islands_of_rogue_stamps_are_dropped(where: str) -> None:
    data = dense(T0, 30)
    if where == "start":
        records = [fix(BOOT), fix(BOOT + 1), *data]
    elif where == "end":
        records = [*data, fix(Y2037)]
    else:  # in time order: data, a burst 30 days later, silence, data again
        records = [
            *dense(T0, 15),
            fix(T0 + 30 * DAY),
            fix(T0 + 30 * DAY + 1),
            *dense(T0 + 30 * DAY + 60 * S, 15),
        ]
    out, stats = run(records)
    dropped = sum(stats.rogue_dropped.values())
    assert dropped == (2 if where != "end" else 1)
    assert all(isinstance(r, GpsFix | Gap) for r in out)
    assert len([r for r in out if isinstance(r, GpsFix)]) == len(records) - dropped
    line = next(w for w in timeline_warnings(stats, TimelineConfig()) if "far outside" in w)
    assert line.startswith(f"{dropped} records with timestamps far outside the drive dropped (first at")


def test_a_clock_jump_between_two_parts_of_data_keeps_both() -> None:
    records = dense(T0, 20) + dense(T0 + 30 * DAY, 20)
    out, stats = run(records)
    assert len(stats.gaps) == 1 and sum(stats.rogue_dropped.values()) == 0
    assert len(out) == len(records) + 1


def test_a_tiny_drive_is_kept_whole() -> None:
    records = [fix(T0), fix(T0 + 10 * S), fix(T0 + 20 * S)]  # nothing qualifies as data
    out, stats = run(records)
    assert [r for r in out if not isinstance(r, Gap)] == records
    assert len(stats.gaps) == 2 and not stats.rogue_dropped


def test_far_late_records_are_dropped_near_late_ones_kept() -> None:
    far, near = fix(T0 + 10 * S + 1), fix(T0 + 19 * S + 1)
    records = [*dense(T0, 20), far, near, *dense(T0 + 20 * S, 5)]
    out, stats = run(records)
    assert sum(stats.late_dropped.values()) == 1  # 10 s behind: dropped; 1 s behind: kept (late)
    assert near in out and far not in out


def test_arrays_are_cut_at_holes_and_their_late_samples_dropped() -> None:
    t = np.concatenate([T0 + np.arange(100) * 10_000_000, T0 + 3600 * S + np.arange(100) * 10_000_000])
    pieces = split_at_holes(can(t), TimelineConfig().gap_ns, 64)
    assert [len(p.t_ns) for p in pieces] == [64, 36, 64, 36]
    out, stats = run([*dense(T0, 30), can(np.array([T0 + 1 * S, T0 + 29 * S]))])
    assert sum(stats.late_dropped.values()) == 1
    batch = next(r for r in out if isinstance(r, CanBatch))
    assert batch.t_ns.tolist() == [T0 + 29 * S]


# --- real drives with rogue stamps ----------------------------------------------------------------

STREAMS = ("gps", "can", "camera", "imu")


def write_drive_with(path: Path, rogue: dict[str, list[tuple[int, int]]], seconds: float = 20.0) -> None:
    """GPS and camera at 10 Hz, CAN at 100 Hz, IMU at 50 Hz from T0 for ``seconds``; ``rogue``:
    per stream, extra (header stamp, log time) messages, written where their log time falls."""
    store = typestore_for(2)
    events: list[tuple[int, str, int]] = []  # (log time, stream, stamp)
    for k in range(int(seconds * 10)):
        events += [(T0 + k * 100_000_000, "gps", 0), (T0 + k * 100_000_000 + 1, "camera", 0)]
    events += [(T0 + k * 10_000_000 + 2, "can", 0) for k in range(int(seconds * 100))]
    events += [(T0 + k * 20_000_000 + 3, "imu", 0) for k in range(int(seconds * 50))]
    for stream, pairs in rogue.items():
        events += [(log, stream, stamp) for stamp, log in pairs]
    events.sort()
    with DriveWriter(path) as writer:
        for log, stream, stamp in events:
            t = stamp or log
            if stream == "gps":
                writer._write_raw("/gps/fix", "sensor_msgs/msg/NavSatFix", log, _navsatfix(store, t))
            elif stream == "camera":
                image = CameraImage(t, "/camera/front/image/compressed", "front", b"\xff\xd8\xff\xd9", "jpeg")
                topic, msgtype = writer._image_topic(image)
                msg = store.types[msgtype](
                    header=writer._header(t), format="jpeg", data=np.frombuffer(image.data, np.uint8)
                )
                writer._write_raw(topic, msgtype, log, bytes(store.serialize_cdr(msg, msgtype)))
            elif stream == "can":
                row = serialize_can_cdr(
                    np.array([t]),
                    np.array([344]),
                    np.zeros((1, 8), np.uint8),
                    np.array([False]),
                    np.array([8]),
                )
                writer._write_raw("/can/rx", "can_msgs/msg/Frame", log, row.tobytes())
            else:
                msg = _imu(store, writer, t)
                writer._write_raw(
                    "/imu/data",
                    "sensor_msgs/msg/Imu",
                    log,
                    bytes(store.serialize_cdr(msg, "sensor_msgs/msg/Imu")),
                )


def _navsatfix(store: object, t_ns: int) -> bytes:
    types = store.types  # type: ignore[attr-defined]
    stamp = types["builtin_interfaces/msg/Time"](*divmod(t_ns, S))
    msg = types["sensor_msgs/msg/NavSatFix"](
        header=types["std_msgs/msg/Header"](stamp=stamp, frame_id=""),
        status=types["sensor_msgs/msg/NavSatStatus"](status=0, service=1),
        latitude=60.0, longitude=25.0, altitude=0.0,
        position_covariance=np.zeros(9), position_covariance_type=0,
    )  # fmt: skip
    return bytes(store.serialize_cdr(msg, "sensor_msgs/msg/NavSatFix"))  # type: ignore[attr-defined]


def _imu(store: object, writer: DriveWriter, t_ns: int) -> object:
    types = store.types  # type: ignore[attr-defined]
    vector = types["geometry_msgs/msg/Vector3"]
    return types["sensor_msgs/msg/Imu"](
        header=writer._header(t_ns), orientation=types["geometry_msgs/msg/Quaternion"](0.0, 0.0, 0.0, 1.0),
        orientation_covariance=np.zeros(9), angular_velocity=vector(0.0, 0.0, 0.1),
        angular_velocity_covariance=np.zeros(9), linear_acceleration=vector(0.5, 0.0, 9.8),
        linear_acceleration_covariance=np.zeros(9),
    )  # fmt: skip


def frames_needed(records: list[DriveRecord]) -> int:
    """The frames an aligner at RATE_HZ makes for these records, a segment between gaps at a time."""
    frames, start, end = 0, None, None
    for record in records:
        if isinstance(record, Gap):
            if start is not None and end is not None:
                frames += (end - start) * RATE_HZ // S + 1
            start = end = None
            continue
        first, last = int(np.min(record.t_ns)), int(np.max(record.t_ns))
        start = first if start is None else min(start, first)
        end = last if end is None else max(end, last)
    if start is not None and end is not None:
        frames += (end - start) * RATE_HZ // S + 1
    return frames


def read(path: Path) -> tuple[list[DriveRecord], list[str], object]:
    tracemalloc.start()
    try:
        with open_drive(path) as drive:
            records = list(drive.records())
            peak = tracemalloc.get_traced_memory()[1]
            assert peak < 200 << 20, f"peak {peak / 2**20:.0f} MiB"
            return records, drive.warnings, drive
    finally:
        tracemalloc.stop()


KINDS = {
    # a stamp far from its (correct) log time: rule (a)
    "boot-time stamp": lambda: [(BOOT, T0 + 7 * S + 5)],
    "stamp in 2037": lambda: [(Y2037, T0 + 8 * S + 5)],
    # both stamp and log time wrong: an island, rule (c)
    "logged at boot time": lambda: [(BOOT, BOOT)],
    "logged in 2037": lambda: [(Y2037, Y2037)],
    # a uint64 log time past int64 (damage): read as the far future, not cast to 1685, where an
    # integer difference with the drive's times overflowed and no hole was found (a hang)
    "logged past int64": lambda: [(Y2037, 2**63 + 12_345)],
    "30-day jump for a moment": lambda: [
        (T0 + 30 * DAY, T0 + 30 * DAY),
        (T0 + 30 * DAY + S, T0 + 30 * DAY + S),
    ],
}


@pytest.mark.parametrize("stream", STREAMS)
@pytest.mark.parametrize("kind", list(KINDS))
def test_rogue_stamp_in_each_stream(tmp_path: Path, stream: str, kind: str) -> None:
    path = tmp_path / "rogue.mcap"
    write_drive_with(path, {stream: KINDS[kind]()})
    records, warnings, drive = read(path)
    assert frames_needed(records) <= 20 * RATE_HZ + 2
    assert not any(isinstance(r, Gap) for r in records)
    assert drive.start_ns >= T0 and drive.end_ns < T0 + 21 * S  # type: ignore[attr-defined]
    topic = {
        "gps": "/gps/fix",
        "can": "/can/rx",
        "camera": "/camera/front/image/compressed",
        "imu": "/imu/data",
    }[stream]
    if kind.endswith("stamp") or kind == "stamp in 2037":
        assert any(
            w.endswith("their log time is used") and f": {topic}: 1 header stamps" in w for w in warnings
        ), warnings
    else:
        n = len(KINDS[kind]())
        assert any(
            f"{n} records with timestamps far outside the drive dropped" in w and topic in w for w in warnings
        ), warnings


@pytest.mark.parametrize("stream", ["gps", "can", "imu"])
def test_a_stream_on_an_uptime_clock_is_read_on_the_recorder_clock(tmp_path: Path, stream: str) -> None:
    """Header stamps counted from boot (1000 s ...) while the recorder logs epoch time."""
    path = tmp_path / "uptime.mcap"
    count = {"gps": 200, "can": 2000, "imu": 1000}[stream]
    step = 20 * S // count
    write_drive_with(path, {stream: [(1000 * S + k * step, T0 + k * step + 4) for k in range(count)]})
    records, warnings, _ = read(path)
    assert frames_needed(records) <= 20 * RATE_HZ + 2
    assert any(f"{count:,} header stamps more than 60 s from their log time" in w for w in warnings), warnings


def test_a_long_gap_and_a_clock_jump_give_gap_records(tmp_path: Path) -> None:
    """Data, 1 h of nothing, data, a 30-day jump, data: two Gap records, no frame across them."""
    path = tmp_path / "gaps.mcap"
    with DriveWriter(path) as writer:
        for start in (T0, T0 + 3600 * S, T0 + 30 * DAY):
            for k in range(50):
                writer.write_gps(fix(start + k * 100_000_000))
                writer.write_can(start + k * 100_000_000 + 5, 344, bytes(8))
    records, warnings, _ = read(path)
    gaps = [r for r in records if isinstance(r, Gap)]
    assert len(gaps) == 2
    assert frames_needed(records) <= 3 * (5 * RATE_HZ + 1)
    assert sum("no data, the estimator restarts after it" in w for w in warnings) == 2


def test_aligner_frames_stay_bounded_by_the_data(tmp_path: Path) -> None:
    """The aligner as it is (it knows nothing of the rules) makes 20 s of frames from a drive with a
    CAN frame logged at boot time and a fix logged in 2037 (the first release asked for 25-133 GiB)."""
    from replay.align import Aligner
    from replay.can import CanDecoder

    path = tmp_path / "worst.mcap"
    write_drive_with(path, {"can": [(BOOT, BOOT)], "gps": [(Y2037, Y2037)], "camera": [(BOOT, T0 + S)]})
    tracemalloc.start()
    try:
        with open_drive(path) as drive:
            records = [r for r in drive.records() if not isinstance(r, SignalSamples)]
        frames = sum(1 for _ in Aligner(CanDecoder.from_files()).frames(iter(records)))
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert frames <= 20 * RATE_HZ + 2
    assert peak < 200 << 20
