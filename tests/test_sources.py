"""replay.sources + replay.drive_writer: drives written with the real writer read back exactly."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from conftest import SmallDrive

from replay.errors import DriveError
from replay.records import CameraImage, CanBatch, DriveRecord, GpsFix, TextMessage
from replay.sources import camera_name, open_drive, typestore_for
from replay.sources.can_wire import CAN_CDR_EMPTY_ID, parse_can_frames, serialize_can_cdr

FORMATS = [
    ("mcap", "zstd.mcap", {"compression": "zstd"}),
    ("rosbag2", "zstd_bag", {"compression": "zstd"}),
    ("mcap", "drive.mcap", {}),
    ("rosbag2", "drive_bag", {}),
    ("rosbag2", "drive_sqlite", {"storage": "sqlite3"}),
    ("ros1", "drive.bag", {}),
]


def read_all(path: Path, **kwargs: object) -> tuple[list[DriveRecord], list[str]]:
    with open_drive(path, **kwargs) as drive:  # type: ignore[arg-type]
        records = list(drive.records())
        return records, drive.warnings


def split(
    records: list[DriveRecord],
) -> tuple[list[GpsFix], list[tuple[int, int, bytes]], list[CameraImage], list[TextMessage]]:
    gps = [r for r in records if isinstance(r, GpsFix)]
    images = [r for r in records if isinstance(r, CameraImage)]
    texts = [r for r in records if isinstance(r, TextMessage)]
    can: list[tuple[int, int, bytes]] = []
    for batch in (r for r in records if isinstance(r, CanBatch)):
        assert (np.diff(batch.t_ns) >= 0).all()
        for t, i, dlc, d in zip(batch.t_ns, batch.can_id, batch.dlc, batch.data, strict=True):
            can.append((int(t), int(i), d[:dlc].tobytes()))
    return gps, can, images, texts


def record_time(record: DriveRecord) -> int:
    return int(record.t_ns[0]) if isinstance(record, CanBatch) else record.t_ns


@pytest.mark.parametrize(("fmt", "name", "kwargs"), FORMATS, ids=[f[1] for f in FORMATS])
def test_round_trip_same_values_and_order(
    tmp_path: Path, small_drive: SmallDrive, fmt: str, name: str, kwargs: dict[str, object]
) -> None:
    path = small_drive.write(tmp_path / name, fmt, **kwargs)
    records, warnings = read_all(path)
    assert warnings == []
    times = [record_time(r) for r in records]
    assert times == sorted(times)
    gps, can, images, texts = split(records)
    assert gps == small_drive.gps
    assert can == small_drive.can
    assert images == small_drive.images
    assert texts == small_drive.texts
    with open_drive(path) as drive:
        assert drive.streams == {
            "gps": ["/gps/fix"],
            "can": ["/can/rx"],
            "camera": ["/camera/front/image/compressed"],
            "imu": [],
            "ecs": ["/ecs"],
            "tcs": ["/tcs"],
        }
        assert drive.start_ns == small_drive.gps[0].t_ns
        assert drive.end_ns == max(t for t, _, _ in small_drive.can)


def test_raw_image_keeps_encoding_and_geometry(tmp_path: Path, rng: np.random.Generator) -> None:
    pixels = rng.integers(0, 256, size=(4, 6, 3), dtype=np.uint8).tobytes()
    image = CameraImage(10**18, "/cam/left/image_raw", "left", pixels, "rgb8", 6, 4, 18)
    path = SmallDrive(images=[image]).write(tmp_path / "raw.mcap")
    records, _ = read_all(path)
    assert records == [image]


def test_header_stamp_orders_records_not_log_time(tmp_path: Path) -> None:
    """A fix logged after a CAN frame but stamped before it comes out first."""
    from replay.drive_writer import DriveWriter

    path = tmp_path / "stamps.mcap"
    with DriveWriter(path) as writer:
        writer.write_can(2_000_000_000, 344, bytes(8))
        writer._write_raw(
            "/gps/fix", "sensor_msgs/msg/NavSatFix", 2_100_000_000, _navsatfix_cdr(1_900_000_000)
        )
    records, _ = read_all(path)
    assert [type(r) for r in records] == [GpsFix, CanBatch]
    assert records[0].t_ns == 1_900_000_000


def _navsatfix_cdr(stamp_ns: int) -> bytes:
    store = typestore_for(2)
    t = store.types
    sec, nsec = divmod(stamp_ns, 1_000_000_000)
    msg = t["sensor_msgs/msg/NavSatFix"](
        header=t["std_msgs/msg/Header"](
            stamp=t["builtin_interfaces/msg/Time"](sec=sec, nanosec=nsec), frame_id="gps"
        ),
        status=t["sensor_msgs/msg/NavSatStatus"](status=0, service=1),
        latitude=1.0,
        longitude=2.0,
        altitude=3.0,
        position_covariance=np.zeros(9),
        position_covariance_type=0,
    )
    return bytes(store.serialize_cdr(msg, "sensor_msgs/msg/NavSatFix"))


def test_can_cdr_parse_matches_rosbags_deserializer(rng: np.random.Generator) -> None:
    """The numpy batch parser agrees with rosbags on frames with frame_ids of every padding length."""
    store = typestore_for(2)
    t = store.types
    raws, expected = [], []
    for i in range(40):
        frame_id = "can" * (i % 5)
        stamp = t["builtin_interfaces/msg/Time"](
            sec=int(rng.integers(0, 2**31)), nanosec=int(rng.integers(0, 10**9))
        )
        msg = t["can_msgs/msg/Frame"](
            header=t["std_msgs/msg/Header"](stamp=stamp, frame_id=frame_id),
            id=int(rng.integers(0, 2**29)),
            is_rtr=False,
            is_extended=bool(i % 2),
            is_error=False,
            dlc=int(rng.integers(0, 9)),
            data=rng.integers(0, 256, 8, dtype=np.uint8),
        )
        raws.append(bytes(store.serialize_cdr(msg, "can_msgs/msg/Frame")))
        expected.append(msg)
    frames = parse_can_frames(raws, [0] * len(raws), 2)
    assert frames["ok"].all()
    for i, msg in enumerate(expected):
        assert frames["t_ns"][i] == msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec
        assert frames["can_id"][i] == msg.id
        assert frames["is_extended"][i] == msg.is_extended
        assert frames["dlc"][i] == msg.dlc
        assert (frames["data"][i] == msg.data).all()


def test_can_serializer_layout_is_rosbags_cdr() -> None:
    rows = serialize_can_cdr(
        np.array([3_000_000_004]),
        np.array([7]),
        np.arange(8, dtype=np.uint8)[None],
        np.array([True]),
        np.array([5]),
    )
    assert rows.dtype == CAN_CDR_EMPTY_ID
    msg = typestore_for(2).deserialize_cdr(rows.tobytes(), "can_msgs/msg/Frame")
    assert (msg.header.stamp.sec, msg.header.stamp.nanosec, msg.id, msg.is_extended, msg.dlc) == (
        3,
        4,
        7,
        True,
        5,
    )


def test_truncated_mcap_reads_every_complete_message(tmp_path: Path, small_drive: SmallDrive) -> None:
    """A cut inside rosbags' single 1 MiB chunk still gives the messages before the cut (the
    chunk is decompressed as far as it goes), with one truncation warning and the read report."""
    full = small_drive.write(tmp_path / "full.mcap")
    blob = full.read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(blob[: int(len(blob) * 0.6)])
    with open_drive(cut) as drive:
        assert drive.partial  # known at open: the file ends inside a record
        records = list(drive.records())
        warnings, report, partial = drive.warnings, drive.read_report, drive.partial
    assert partial
    assert [w for w in warnings if "truncated MCAP" in w] == [warnings[0]]
    assert str(cut) in warnings[0]
    assert any(w.endswith(report) and "read only in part" in w for w in warnings)
    gps, can, _images, _ = split(records)
    full_gps, full_can, _, _ = split(read_all(full)[0])
    assert 0 < len(can) < len(full_can)
    assert gps == full_gps[: len(gps)]
    assert can == full_can[: len(can)]


def test_missing_file_is_drive_error_naming_it(tmp_path: Path) -> None:
    missing = tmp_path / "nope.mcap"
    with pytest.raises(DriveError, match=r"nope\.mcap"):
        open_drive(missing)


def test_text_file_is_not_a_drive(tmp_path: Path) -> None:
    text = tmp_path / "notes.mcap"
    text.write_text("this is not a bag\n")
    with pytest.raises(DriveError, match=r"notes\.mcap.*not a drive"):
        open_drive(text)


def test_corrupt_ros1_bag_is_drive_error(tmp_path: Path) -> None:
    bad = tmp_path / "bad.bag"
    bad.write_bytes(b"#ROSBAG V2.0\n" + b"\x00" * 10)
    with pytest.raises(DriveError, match=r"bad\.bag"):
        open_drive(bad)


def test_topic_override_and_errors(tmp_path: Path, small_drive: SmallDrive) -> None:
    path = small_drive.write(tmp_path / "d.mcap")
    with open_drive(path, topics={"ecs": "/tcs"}) as drive:
        assert drive.streams["ecs"] == ["/tcs"]
    with pytest.raises(DriveError, match="unknown topic role 'lidar'"):
        open_drive(path, topics={"lidar": "/x"})
    with pytest.raises(DriveError, match=r"d\.mcap: no topic /nope for role gps"):
        open_drive(path, topics={"gps": "/nope"})
    with pytest.raises(
        DriveError, match=r"topic /can/rx carries can_msgs/msg/Frame, not what role gps needs"
    ):
        open_drive(path, topics={"gps": "/can/rx"})


def test_camera_names() -> None:
    assert camera_name("/camera/front/image/compressed") == "front"
    assert camera_name("/front_cam/image_raw") == "front_cam"
    assert camera_name("/cameras/rear/image") == "rear"


def test_unreadable_rosbag2_directory_and_mcap_are_drive_errors(tmp_path: Path) -> None:
    bag = tmp_path / "broken_bag"
    bag.mkdir()
    (bag / "metadata.yaml").write_text("rosbag2_bagfile_information: {version: 4, : : [\n")
    with pytest.raises(DriveError, match=r"broken_bag: unreadable rosbag2"):
        open_drive(bag)
    with pytest.raises(DriveError, match=r"tmp.*without metadata\.yaml or storage files"):
        open_drive(tmp_path)
    no_channel = tmp_path / "header_only.mcap"
    header = b"\x89MCAP0\r\n" + b"\x01" + (16).to_bytes(8, "little") + (4).to_bytes(4, "little") + b"ros1"
    no_channel.write_bytes(header + (4).to_bytes(4, "little") + b"test" + bytes(37))
    with pytest.raises(DriveError, match=r"header_only\.mcap: unreadable MCAP file: cut at byte 33 before"):
        open_drive(no_channel)
    empty = tmp_path / "empty.bag"
    empty.write_bytes(b"")
    with pytest.raises(DriveError, match=r"empty\.bag: not a drive"):
        open_drive(empty)


def test_drive_without_can_or_gps_reads_what_it_has(tmp_path: Path, small_drive: SmallDrive) -> None:
    path = SmallDrive(texts=small_drive.texts).write(tmp_path / "texts.mcap")
    with open_drive(path) as drive:
        assert drive.streams["gps"] == [] and drive.streams["can"] == []
        assert list(drive.records()) == small_drive.texts


def test_writer_refuses_to_overwrite_and_reports_unwritable_paths(tmp_path: Path) -> None:
    from replay.drive_writer import DriveWriter

    existing = tmp_path / "exists.mcap"
    existing.write_bytes(b"keep me")
    with pytest.raises(DriveError, match=r"exists\.mcap: already exists"):
        DriveWriter(existing).open()
    assert existing.read_bytes() == b"keep me"
    with pytest.raises(DriveError, match=r"no_dir/d\.bag: cannot write"):
        DriveWriter(tmp_path / "no_dir" / "d.bag", "ros1").open()


def test_writer_refuses_compression_it_cannot_write(tmp_path: Path) -> None:
    """rosbags writes zstd MCAP chunks, zstd rosbag2 messages or files, and bz2/lz4 ROS 1 chunks;
    anything else is refused up front, before a file is made."""
    from replay.drive_writer import DriveWriter

    with pytest.raises(DriveError, match=r"d\.mcap: unknown compression 'lz4' for MCAP"):
        DriveWriter(tmp_path / "d.mcap", compression="lz4")
    with pytest.raises(DriveError, match=r"d\.mcap: unknown compression 'gzip'"):
        DriveWriter(tmp_path / "d.mcap", compression="gzip")  # type: ignore[arg-type]
    with pytest.raises(DriveError, match=r"d\.bag: zstd compression is not for a ROS 1 bag"):
        DriveWriter(tmp_path / "d.bag", "ros1", compression="zstd")
    with pytest.raises(DriveError, match=r"bag: zstd compression is for MCAP storage only, not sqlite3"):
        DriveWriter(tmp_path / "bag", "rosbag2", storage="sqlite3", compression="zstd")
    with pytest.raises(DriveError, match=r"d\.mcap: compression mode 'message' is for a rosbag2 directory"):
        DriveWriter(tmp_path / "d.mcap", compression="zstd", compression_mode="message")
    assert list(tmp_path.iterdir()) == []  # nothing written


def test_zstd_drive_is_smaller_and_reads_back_the_same(tmp_path: Path, small_drive: SmallDrive) -> None:
    plain = small_drive.write(tmp_path / "plain.mcap", "mcap")
    packed = small_drive.write(tmp_path / "packed.mcap", "mcap", compression="zstd")
    assert packed.stat().st_size < plain.stat().st_size
    (plain_records, _), (packed_records, warnings) = read_all(plain), read_all(packed)
    assert warnings == []
    assert split(packed_records) == split(plain_records)


def test_declared_topics_come_first_in_declared_order(tmp_path: Path, small_drive: SmallDrive) -> None:
    """declare() adds a stream before its first message, so the file lists it in that order."""
    from rosbags.highlevel import AnyReader

    from replay.drive_writer import DriveWriter

    path = tmp_path / "declared.mcap"
    with DriveWriter(path, compression="zstd") as writer:
        writer.declare(small_drive.images[0])
        writer.declare("can")
        writer.declare(small_drive.gps[0])
        for fix in small_drive.gps:  # GPS written first, yet listed last
            writer.write_gps(fix)
        for t, can_id, data in small_drive.can:
            writer.write_can(t, can_id, data)
    with AnyReader([path]) as reader:
        topics = [c.topic for c in reader.connections]
    assert topics == ["/camera/front/image/compressed", "/can/rx", "/gps/fix"]
    gps, can, images, _ = split(read_all(path)[0])
    assert gps == small_drive.gps and can == small_drive.can and images == []
