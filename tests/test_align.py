"""replay.align: fixed-rate frames with latest-value semantics, ages, GPS per interval."""

from __future__ import annotations

import functools
import math
from collections.abc import Iterator, Sequence
from pathlib import Path

import cantools
import numpy as np
import pytest
from conftest import T0_NS, SmallDrive

from replay.align import DEFAULT_BLOCK_FRAMES, Aligner, FrameBundle
from replay.can import DEFAULT_DBC, CanDecoder
from replay.records import CameraImage, CanBatch, DriveRecord, GpsFix, TextMessage
from replay.sources import open_drive

MS = 1_000_000


@functools.cache
def reference_dbc() -> cantools.database.can.Database:
    db = cantools.database.load_file(str(DEFAULT_DBC))
    assert isinstance(db, cantools.database.can.Database)
    return db


def speed_frame(kmh: float) -> bytes:
    return (
        reference_dbc()
        .get_message_by_name("ENGINE_DATA")
        .encode({"XMISSION_SPEED": kmh, "ENGINE_RPM": 0, "COUNTER": 0})
    )


def can_batch(times: list[int], frames: list[bytes], can_id: int = 344) -> CanBatch:
    n = len(times)
    return CanBatch(
        "/can/rx",
        np.asarray(times, np.int64),
        np.full(n, can_id, np.uint32),
        np.zeros(n, bool),
        np.full(n, 8, np.uint8),
        np.frombuffer(b"".join(frames), np.uint8).reshape(n, 8).copy(),
        np.zeros(n, bool),
        np.zeros(n, bool),
    )


def fix(t_ns: int, lat: float, lon: float, status: int = 0, cov: tuple[float, ...] | None = None) -> GpsFix:
    return GpsFix(t_ns, "/gps/fix", lat, lon, 100.0, status, cov)


def run(records: Sequence[DriveRecord], rate_hz: float = 10.0) -> tuple[Aligner, list[FrameBundle]]:
    aligner = Aligner(CanDecoder.from_files(), rate_hz)
    return aligner, list(aligner.frames(records))


def test_latest_value_and_age_at_each_tick() -> None:
    # speed frames at 0, 30, 250 ms, a fix at 300 ms ends the drive; ticks every 100 ms from t0 = 0
    batch = can_batch([T0_NS, T0_NS + 30 * MS, T0_NS + 250 * MS], [speed_frame(v) for v in (36, 72, 108)])
    _, frames = run([batch, fix(T0_NS + 300 * MS, 60.17, 24.94)])
    assert [f.observation.t_ns - T0_NS for f in frames] == [0, 100 * MS, 200 * MS, 300 * MS]
    speeds = [f.observation.signals["speed"] for f in frames]
    np.testing.assert_allclose(speeds, np.array([36, 72, 72, 108]) * 0.2777778)
    ages = [f.observation.ages_s["speed"] for f in frames]
    np.testing.assert_allclose(ages, [0.0, 0.07, 0.17, 0.05])
    assert math.isnan(frames[0].observation.signals["yaw_rate"])
    assert frames[-1].observation.ages_s["yaw_rate"] == math.inf
    assert [f.observation.index for f in frames] == [0, 1, 2, 3]


def test_matches_brute_force_over_many_blocks(rng: np.random.Generator) -> None:
    """Random CAN times over several blocks: every tick's value is the last sample at or before it."""
    times = np.sort(rng.integers(0, 5_000 * MS, 400)) + T0_NS
    kmh = rng.uniform(0, 250, len(times)).round(2)
    batches = [
        can_batch(times[i : i + 37].tolist(), [speed_frame(v) for v in kmh[i : i + 37]])
        for i in range(0, len(times), 37)
    ]
    _, frames = run(batches)
    assert len(frames) > 3 * 16
    for frame in frames:
        tick = frame.observation.t_ns
        seen = np.flatnonzero(times <= tick)
        assert seen.size  # t0 is the first sample's time
        last = seen[-1]
        assert frame.observation.signals["speed"] == pytest.approx(kmh[last] * 0.2777778)
        assert frame.observation.ages_s["speed"] == pytest.approx((tick - times[last]) / 1e9)
    # the last tick is the last one at or before the last record (floor(D * rate) + 1 frames)
    assert frames[-1].observation.t_ns <= times[-1] < frames[-1].observation.t_ns + 100 * MS


def test_gps_newest_valid_fix_per_interval_and_projection_origin() -> None:
    cov = (4.0, 0.5, 0.0, 0.5, 9.0, 0.0, 0.0, 0.0, 16.0)
    records = [
        fix(T0_NS, 0.0, 0.0, status=-1),  # no fix: ignored, not the origin
        fix(T0_NS + 20 * MS, 48.0, 11.0),
        fix(T0_NS + 60 * MS, 48.0001, 11.0, cov=cov),  # newest valid in (0, 100 ms]
        fix(T0_NS + 90 * MS, 50.0, 12.0, status=-1),
        fix(T0_NS + 150 * MS, 48.0002, 11.0, status=-1),  # the only fix of (100, 200]: invalid
        fix(T0_NS + 210 * MS, 48.0, 11.0001),
        TextMessage(T0_NS + 300 * MS, "/ecs", "ecs", "Dry"),  # the drive lasts to the 300 ms tick
    ]
    aligner, frames = run(records)
    assert aligner.projection is not None
    assert (aligner.projection.origin_lat, aligner.projection.origin_lon) == (48.0, 11.0)
    gps = [f.observation.gps for f in frames]
    assert gps[0] is None  # frame 0 holds only the t0 fix, which is invalid
    assert gps[1] is not None and gps[1].t_ns == T0_NS + 60 * MS
    assert gps[1].y == pytest.approx(11.12, abs=0.05)  # 0.0001 deg of latitude ~ 11.1 m north
    assert abs(gps[1].x) < 1e-6
    assert gps[1].covariance == ((4.0, 0.5), (0.5, 9.0))
    assert gps[2] is None
    assert gps[3] is not None and gps[3].covariance is None and gps[3].x > 7.0
    assert [len(f.fixes) for f in frames] == [1, 3, 1, 1]


def test_strings_land_in_the_frame_of_their_time() -> None:
    records = [
        TextMessage(T0_NS, "/ecs", "ecs", "Wet"),
        TextMessage(T0_NS + 150 * MS, "/tcs", "tcs", "Congested"),
        TextMessage(T0_NS + 250 * MS, "/ecs", "ecs", "Snow"),
        can_batch([T0_NS + 300 * MS], [speed_frame(0)]),  # the drive lasts to the 300 ms tick
    ]
    _, frames = run(records)
    assert [[t.text for t in f.texts] for f in frames] == [["Wet"], [], ["Congested"], ["Snow"]]


def test_every_raw_message_lands_in_exactly_one_frame(tmp_path: Path, small_drive: SmallDrive) -> None:
    path = small_drive.write(tmp_path / "d.mcap")
    with open_drive(path) as drive:
        aligner = Aligner(CanDecoder.from_files(), rate_hz=10.0)
        frames = list(aligner.frames(drive.records()))
    t0 = min(small_drive.gps[0].t_ns, small_drive.can[0][0])
    ticks = [f.observation.t_ns for f in frames]
    assert ticks == [t0 + k * 100 * MS for k in range(len(frames))]
    previous = t0 - 1
    for frame in frames:
        raw: list[GpsFix | CameraImage | TextMessage] = [*frame.fixes, *frame.images, *frame.texts]
        # a record belongs to the first tick at or after it; the final frame also takes the
        # records of the partial interval after the last tick (under one period)
        closing = 100 * MS if frame is frames[-1] else 0
        for record in raw:
            assert previous < record.t_ns <= frame.observation.t_ns + closing
        previous = frame.observation.t_ns
    assert [g for f in frames for g in f.fixes] == small_drive.gps
    assert [i for f in frames for i in f.images] == small_drive.images
    assert [t for f in frames for t in f.texts] == sorted(small_drive.texts, key=lambda t: t.t_ns)
    last = max(small_drive.images[-1].t_ns, small_drive.can[-1][0])
    assert ticks[-1] <= last < ticks[-1] + 100 * MS
    # all valid fixes used: one per frame whose interval has a valid fix
    assert sum(f.observation.gps is not None for f in frames) == sum(
        any(g.status >= 0 for g in f.fixes) for f in frames
    )


def test_rate_changes_tick_spacing() -> None:
    batch = can_batch([T0_NS, T0_NS + 990 * MS], [speed_frame(10), speed_frame(20)])
    _, frames = run([batch], rate_hz=4.0)
    # the drive lasts 990 ms: ticks 0 .. 750 ms, floor(0.99 * 4) + 1 = 4 frames
    assert [f.observation.t_ns - T0_NS for f in frames] == [0, 250 * MS, 500 * MS, 750 * MS]


def test_empty_drive_gives_no_frames() -> None:
    assert run([])[1] == []
    with pytest.raises(ValueError, match="positive"):
        Aligner(CanDecoder.from_files(), 0.0)


def test_frames_lag_records_by_a_bounded_amount() -> None:
    """Frames come out while records are still being read (memory stays bounded): when frame k is
    yielded, no record later than its tick plus one block of ticks (and a batch) has been read."""
    consumed: list[int] = []

    def records() -> Iterator[DriveRecord]:
        for i in range(600):  # 60 s, one 100 ms batch of 10 speed frames each
            times = [T0_NS + i * 100 * MS + k * 10 * MS for k in range(10)]
            consumed.append(times[0])
            yield can_batch(times, [speed_frame(50)] * 10)

    aligner = Aligner(CanDecoder.from_files(), 10.0)
    bound = (DEFAULT_BLOCK_FRAMES + 2) * 100 * MS
    count = 0
    for frame in aligner.frames(records()):
        assert consumed[-1] - frame.observation.t_ns <= bound
        count += 1
    assert count == 600  # ticks 0 .. 59.9 s; the records after 59.9 s join the final frame


def test_frame_count_follows_the_drive_duration() -> None:
    # A drive of 0.45 s at 10 Hz: ticks 0..400 ms (floor(4.5) + 1 = 5 frames); the fix in the
    # final partial interval (after the 400 ms tick) is delivered with the final frame, not lost.
    batch = can_batch([T0_NS + k * 50 * MS for k in range(9)], [speed_frame(36)] * 9)
    _, frames = run([batch, fix(T0_NS + 450 * MS, 60.17, 24.94)])
    assert [f.observation.t_ns - T0_NS for f in frames] == [k * 100 * MS for k in range(5)]
    assert [len(f.fixes) for f in frames] == [0, 0, 0, 0, 1]
