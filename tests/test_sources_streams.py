"""The registry of streams: topics chosen by type and exact name, the IMU stream, CAN FD frames,
remote and error flags, and the fast parsers against rosbags' deserializer."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
from drive_variants import RichDrive, expected_stream, read_stream, rich_drive, write_drive
from hypothesis import given, settings
from hypothesis import strategies as st

from replay.drive_writer import DriveWriter
from replay.errors import DriveError
from replay.records import CanBatch, SignalSamples, TextMessage
from replay.sources import MESSAGE_KINDS, ROLES, open_drive, role_types, typestore_for
from replay.sources.can_wire import (
    CAN_FD_TYPE,
    CAN_TYPE,
    pack_messages,
    parse_can_buffer,
    parse_can_fd_buffer,
    serialize_can_fd,
)
from replay.sources.cdr import imu_batch
from replay.sources.registry import SelectionError, select_streams
from replay.sources.typestore import deserialize

T0 = 1_767_225_600_000_000_000
STRING = "std_msgs/msg/String"


# --- the registry and the rule for choosing topics ------------------------------------------------


def test_every_kind_names_known_roles_and_every_role_has_a_kind() -> None:
    for kind in MESSAGE_KINDS.values():
        assert set(kind.roles) <= set(ROLES), kind
    for role in ROLES:
        assert role_types(role), role
    assert role_types("imu") == ("sensor_msgs/msg/Imu",)
    assert set(role_types("can")) == {CAN_TYPE, CAN_FD_TYPE}


def test_strings_fill_ecs_and_tcs_only_by_exact_last_segment() -> None:
    topics = {
        "/vehicle/specs": STRING,  # "ecs" is a substring: not the ECS stream
        "/notes/ecs_log": STRING,
        "/vehicle/ecs": STRING,
        "/traffic/tcs": STRING,
        "/tcs/raw": STRING,
    }
    streams, warnings = select_streams(topics, {})
    assert streams["ecs"] == ["/vehicle/ecs"]
    assert streams["tcs"] == ["/traffic/tcs"]
    assert warnings == []
    streams, _ = select_streams(topics, {"ecs": "/vehicle/specs"})
    assert streams["ecs"] == ["/vehicle/specs"]


def test_overrides_are_checked_and_a_topic_fills_one_role() -> None:
    topics = {"/ecs": STRING, "/tcs": STRING, "/gps": "sensor_msgs/msg/NavSatFix"}
    streams, _ = select_streams(topics, {"ecs": "/tcs"})
    assert streams["ecs"] == ["/tcs"] and streams["tcs"] == []
    with pytest.raises(SelectionError, match="unknown topic role 'lidar'"):
        select_streams(topics, {"lidar": "/x"})
    with pytest.raises(SelectionError, match="carries sensor_msgs/msg/NavSatFix, not what role imu needs"):
        select_streams(topics, {"imu": "/gps"})
    with pytest.raises(SelectionError, match="given for several roles"):
        select_streams(topics, {"ecs": "/ecs", "tcs": "/ecs"})


def test_several_topics_of_a_single_role_warn_once(tmp_path: Path) -> None:
    path = tmp_path / "two_imus.mcap"
    with DriveWriter(path) as writer:
        writer.write_imu(T0, (0, 0, 0.1), (0, 0, 9.8), topic="/imu/a")
        writer.write_imu(T0 + 1, (0, 0, 0.1), (0, 0, 9.8), topic="/imu/b")
    with open_drive(path) as drive:
        assert drive.streams["imu"] == ["/imu/a"]
        assert drive.warnings == [
            f"{path}: several imu topics; using /imu/a, ignoring /imu/b (choose with --topic imu=/name)"
        ]


def test_drive_files_list_every_file_of_the_drive(tmp_path: Path, rng: np.random.Generator) -> None:
    drive = rich_drive(rng, seconds=1.0)
    bare = write_drive(drive, tmp_path / "d.mcap")
    with open_drive(bare) as d:
        assert d.files == (bare,)
    bag = write_drive(drive, tmp_path / "bag", "rosbag2")
    with open_drive(bag) as d:
        assert set(d.files) == {bag / "metadata.yaml", *bag.glob("*.mcap")}
    packed = write_drive(drive, tmp_path / "packed", "rosbag2", compression="zstd", compression_mode="file")
    with open_drive(packed) as d:
        assert set(d.files) == {packed / "metadata.yaml", *packed.glob("*.mcap.zstd")}


def test_a_fifo_is_refused_without_blocking(tmp_path: Path) -> None:
    fifo = tmp_path / "drive.mcap"
    os.mkfifo(fifo)
    with pytest.raises(DriveError, match=r"drive\.mcap: not a regular file"):
        open_drive(fifo)


def test_a_whole_drive_reports_what_it_read(tmp_path: Path, rng: np.random.Generator) -> None:
    drive = rich_drive(rng, seconds=1.0)
    path = write_drive(drive, tmp_path / "d.bag", "ros1")
    with open_drive(path) as d:
        assert d.read_report == "" and not d.partial
        first = list(d.records())
        total = len(drive.gps) + len(drive.can) + len(drive.images) + len(drive.texts) + len(drive.imu)
        assert d.read_report == f"read {total:,} of ~{total:,} messages"
        assert not d.partial and d.warnings == []
        assert len(list(d.records())) == len(first)  # a second pass reads the same
        assert d.read_report == f"read {total:,} of ~{total:,} messages"


# --- IMU ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("fmt", ["mcap", "ros1", "rosbag2"])
def test_imu_becomes_canonical_signals(tmp_path: Path, fmt: str) -> None:
    """angular_velocity.z (rad/s, positive counter-clockwise seen from above: turning left) ->
    yaw_rate in deg/s positive left; linear_acceleration x, y -> long_accel, lat_accel (m/s^2)."""
    path = tmp_path / {"mcap": "imu.mcap", "ros1": "imu.bag", "rosbag2": "imu_bag"}[fmt]
    with DriveWriter(path, fmt) as writer:  # type: ignore[arg-type]
        for k in range(60):
            left_turn = np.radians(10.0) if k < 30 else -np.radians(5.0)
            writer.write_imu(T0 + k * 10_000_000, (0.01, 0.02, left_turn), (1.5, -0.5 + 0.01 * k, 9.81))
    with open_drive(path) as drive:
        assert drive.streams["imu"] == ["/imu/data"]
        records = list(drive.records())
    assert all(isinstance(r, SignalSamples) and r.source == "imu" and r.topic == "/imu/data" for r in records)
    t = np.concatenate([r.t_ns for r in records])
    yaw = np.concatenate([r.values["yaw_rate"] for r in records])
    assert (t == T0 + np.arange(60) * 10_000_000).all()
    np.testing.assert_allclose(yaw[:30], 10.0)
    np.testing.assert_allclose(yaw[30:], -5.0)
    lon = np.concatenate([r.values["long_accel"] for r in records])
    lat = np.concatenate([r.values["lat_accel"] for r in records])
    np.testing.assert_array_equal(lon, 1.5)
    np.testing.assert_allclose(lat, -0.5 + 0.01 * np.arange(60))
    assert set(records[0].values) == {"yaw_rate", "long_accel", "lat_accel"}


@settings(max_examples=60, deadline=None)
@given(
    frame_id=st.text(max_size=9),
    values=st.lists(st.floats(allow_nan=False, width=64), min_size=6, max_size=6),
    stamp=st.tuples(st.integers(0, 2**31 - 1), st.integers(0, 999_999_999)),
    ros_version=st.sampled_from([1, 2]),
)
def test_imu_batch_parser_equals_rosbags(
    frame_id: str, values: list[float], stamp: tuple[int, int], ros_version: int
) -> None:
    store = typestore_for(ros_version)
    t = store.types
    vector = t["geometry_msgs/msg/Vector3"]
    header = t["std_msgs/msg/Header"]
    time = t["builtin_interfaces/msg/Time"](stamp[0], stamp[1])
    head = header(0, time, frame_id) if ros_version == 1 else header(time, frame_id)
    msg = t["sensor_msgs/msg/Imu"](
        header=head,
        orientation=t["geometry_msgs/msg/Quaternion"](0.0, 0.0, 0.0, 1.0),
        orientation_covariance=np.arange(9, dtype=np.float64),
        angular_velocity=vector(*values[:3]),
        angular_velocity_covariance=np.zeros(9),
        linear_acceleration=vector(*values[3:]),
        linear_acceleration_covariance=np.ones(9),
    )
    serialize = store.serialize_ros1 if ros_version == 1 else store.serialize_cdr
    raw = bytes(serialize(msg, "sensor_msgs/msg/Imu"))
    buf, starts, lengths = pack_messages([raw, raw[:-1]])
    batch = imu_batch(buf, starts, lengths, ros_version)
    assert batch.ok.tolist() == [True, False]  # a message cut short is left to rosbags
    assert batch.stamp_ns[0] == stamp[0] * 10**9 + stamp[1]
    assert batch.angular_velocity[0].tolist() == values[:3]
    assert batch.linear_acceleration[0].tolist() == values[3:]


# --- CAN: FD frames, remote and error flags ---------------------------------------------------------


@pytest.mark.parametrize("fmt", ["mcap", "ros1"])
def test_can_fd_frames_carry_64_bytes(tmp_path: Path, fmt: str, rng: np.random.Generator) -> None:
    path = tmp_path / ("fd.mcap" if fmt == "mcap" else "fd.bag")
    frames = [
        (T0 + k * 1_000_000, int(rng.integers(0, 2**29)), rng.bytes(int(rng.integers(0, 65))))
        for k in range(200)
    ]
    with DriveWriter(path, fmt) as writer:  # type: ignore[arg-type]
        for k, (t, can_id, data) in enumerate(frames):
            writer.write_can_fd(t, can_id, data, is_extended=can_id > 0x7FF, is_error=k % 50 == 49)
    with open_drive(path) as drive:
        assert drive.streams["can"] == ["/can/fd/rx"]
        batches = list(drive.records())
    assert all(isinstance(b, CanBatch) and b.is_fd and b.data.shape[1] == 64 for b in batches)
    batch = batches[0] if len(batches) == 1 else None
    assert batch is not None
    assert batch.t_ns.tolist() == [f[0] for f in frames]
    assert batch.can_id.tolist() == [f[1] for f in frames]
    assert batch.dlc.tolist() == [len(f[2]) for f in frames]
    for row, (_, _, data) in zip(batch.data, frames, strict=True):
        assert row[: len(data)].tobytes() == data and not row[len(data) :].any()
    assert batch.is_error.tolist() == [k % 50 == 49 for k in range(200)]
    assert not batch.is_rtr.any()
    assert batch.is_extended.tolist() == [f[1] > 0x7FF for f in frames]


@settings(max_examples=60, deadline=None)
@given(
    frame_id=st.text(max_size=9),
    data=st.binary(max_size=64),
    can_id=st.integers(0, 2**29 - 1),
    flags=st.tuples(st.booleans(), st.booleans()),
    ros_version=st.sampled_from([1, 2]),
)
def test_can_fd_parser_equals_rosbags(
    frame_id: str, data: bytes, can_id: int, flags: tuple[bool, bool], ros_version: int
) -> None:
    store = typestore_for(ros_version)
    t = store.types
    time = t["builtin_interfaces/msg/Time"](12, 345)
    header = t["std_msgs/msg/Header"]
    head = header(0, time, frame_id) if ros_version == 1 else header(time, frame_id)
    msg = t[CAN_FD_TYPE](
        header=head,
        id=can_id,
        is_extended=flags[0],
        is_error=flags[1],
        len=len(data),
        data=np.frombuffer(data, np.uint8),
    )
    serialize = store.serialize_ros1 if ros_version == 1 else store.serialize_cdr
    raw = bytes(serialize(msg, CAN_FD_TYPE))
    if not frame_id:  # the writer's own bytes are the same message
        ours = serialize_can_fd(12_000_000_345, can_id, data, flags[0], flags[1], ros_version)
        mine, theirs = deserialize(ours, CAN_FD_TYPE, ros_version), deserialize(raw, CAN_FD_TYPE, ros_version)
        for m in (mine, theirs):
            assert (m.id, m.is_extended, m.is_error, m.len, bytes(m.data)) == (
                can_id,
                *flags,
                len(data),
                data,
            )
    buf, starts, lengths = pack_messages([raw])
    frames = parse_can_fd_buffer(buf, starts, lengths, np.array([7]), ros_version)
    assert frames["ok"].all()
    assert frames["t_ns"][0] == 12_000_000_345
    assert frames["can_id"][0] == can_id and frames["dlc"][0] == len(data)
    assert frames["data"][0, : len(data)].tobytes() == data
    assert (frames["is_extended"][0], frames["is_error"][0]) == flags


@pytest.mark.parametrize("fmt", ["mcap", "ros1"])
def test_remote_and_error_frames_are_flagged_not_data(tmp_path: Path, fmt: str) -> None:
    path = tmp_path / ("flags.mcap" if fmt == "mcap" else "flags.bag")
    with DriveWriter(path, fmt) as writer:  # type: ignore[arg-type]
        writer.write_can(T0, 0x123, bytes(range(8)))
        writer.write_can(T0 + 1, 0x123, b"", is_rtr=True)
        writer.write_can(T0 + 2, 0x20000080, bytes(8), is_extended=True, is_error=True)
    with open_drive(path) as drive:
        (batch,) = list(drive.records())
    assert isinstance(batch, CanBatch) and not batch.is_fd
    assert batch.is_rtr.tolist() == [False, True, False]
    assert batch.is_error.tolist() == [False, False, True]
    assert batch.dlc.tolist() == [8, 0, 8]


@settings(max_examples=80, deadline=None)
@given(
    frame_id=st.text(max_size=9),
    data=st.binary(min_size=8, max_size=8),
    dlc=st.integers(0, 8),
    flags=st.tuples(st.booleans(), st.booleans(), st.booleans()),
    ros_version=st.sampled_from([1, 2]),
)
def test_classic_can_parser_equals_rosbags(
    frame_id: str, data: bytes, dlc: int, flags: tuple[bool, bool, bool], ros_version: int
) -> None:
    store = typestore_for(ros_version)
    t = store.types
    time = t["builtin_interfaces/msg/Time"](2_000_000_000, 999_999_999)
    header = t["std_msgs/msg/Header"]
    head = header(0, time, frame_id) if ros_version == 1 else header(time, frame_id)
    rtr, extended, error = flags
    msg = t[CAN_TYPE](
        header=head,
        id=77,
        is_rtr=rtr,
        is_extended=extended,
        is_error=error,
        dlc=dlc,
        data=np.frombuffer(data, np.uint8),
    )
    serialize = store.serialize_ros1 if ros_version == 1 else store.serialize_cdr
    raw = bytes(serialize(msg, CAN_TYPE))
    buf, starts, lengths = pack_messages([raw, raw])
    frames = parse_can_buffer(buf, starts, lengths, np.array([1, 2]), ros_version)
    assert frames["ok"].all()
    assert frames["t_ns"].tolist() == [2_000_000_000 * 10**9 + 999_999_999] * 2
    assert frames["data"][0].tobytes() == data and frames["dlc"][0] == dlc
    assert (frames["is_rtr"][0], frames["is_extended"][0], frames["is_error"][0]) == flags


# --- the whole drive, every stream ------------------------------------------------------------------


@pytest.mark.parametrize("fmt", ["mcap", "ros1", "rosbag2"])
def test_every_stream_of_a_rich_drive(tmp_path: Path, rng: np.random.Generator, fmt: str) -> None:
    drive: RichDrive = rich_drive(rng, seconds=2.0)
    name = {"mcap": "d.mcap", "ros1": "d.bag", "rosbag2": "d_bag"}[fmt]
    path = write_drive(drive, tmp_path / name, fmt)
    with open_drive(path) as d:
        assert d.streams == {
            "gps": ["/gps/fix"],
            "can": ["/can/rx"],
            "camera": ["/camera/front/image/compressed"],
            "imu": ["/imu/data"],
            "ecs": ["/vehicle/ecs"],
            "tcs": ["/vehicle/tcs"],
        }
    got = read_stream(path)
    assert got.same_records(expected_stream(drive))
    texts = [r for r in got.texts if isinstance(r, TextMessage)]
    assert {t.role for t in texts} == {"ecs", "tcs"}


# --- NavSatFix and CompressedImage batch parsers in ROS 1 serialization -----------------------------


@settings(max_examples=60, deadline=None)
@given(
    frame_id=st.text(max_size=9),
    position=st.tuples(*(st.floats(allow_nan=False, width=64) for _ in range(3))),
    status=st.integers(-1, 2),
    covariance_type=st.integers(0, 3),
    image_format=st.sampled_from(["jpeg", "png", "rgb8; jpeg compressed bgr8", ""]),
    data=st.binary(max_size=40),
)
def test_ros1_fix_and_image_parsers_equal_rosbags(
    frame_id: str,
    position: tuple[float, float, float],
    status: int,
    covariance_type: int,
    image_format: str,
    data: bytes,
) -> None:
    """The reader's batch parsers on ROS 1 bytes (the CDR ones are pinned in test_fast_paths)."""
    from replay.sources.decode import fix_from_bytes, image_from_bytes

    store = typestore_for(1)
    t = store.types
    head = t["std_msgs/msg/Header"](7, t["builtin_interfaces/msg/Time"](1_800_000_000, 5), frame_id)
    fix_msg = t["sensor_msgs/msg/NavSatFix"](
        header=head,
        status=t["sensor_msgs/msg/NavSatStatus"](status=status, service=1),
        latitude=position[0],
        longitude=position[1],
        altitude=position[2],
        position_covariance=np.arange(9, dtype=np.float64),
        position_covariance_type=covariance_type,
    )
    raw = bytes(store.serialize_ros1(fix_msg, "sensor_msgs/msg/NavSatFix"))
    fix = fix_from_bytes(raw, "/gps", 1, ros_version=1)
    assert fix is not None
    assert (fix.t_ns, fix.lat, fix.lon, fix.alt, fix.status) == (1_800_000_000_000_000_005, *position, status)
    assert fix.covariance == (None if covariance_type == 0 else tuple(float(v) for v in range(9)))
    assert fix_from_bytes(raw[:-1], "/gps", 1, ros_version=1) is None
    image_msg = t["sensor_msgs/msg/CompressedImage"](
        header=head, format=image_format, data=np.frombuffer(data, np.uint8)
    )
    raw = bytes(store.serialize_ros1(image_msg, "sensor_msgs/msg/CompressedImage"))
    image = image_from_bytes(raw, "/camera/front/image/compressed", 1, ros_version=1)
    assert image is not None
    assert (image.t_ns, image.format, image.data, image.camera) == (
        1_800_000_000_000_000_005,
        image_format,
        data,
        "front",
    )
    assert image_from_bytes(raw[:-1], "/camera/front/image/compressed", 1, ros_version=1) is None


# --- rosbag2 messages compressed one by one ---------------------------------------------------------


def test_per_message_zstd_in_bulk_and_one_by_one() -> None:
    """Frames that declare their size decompress in one call; a frame without its size, or a corrupt
    one, sends the window through the one-by-one path, which drops and counts only the bad one."""
    import zstandard

    from replay.sources.blocks import Messages, ReadStats
    from replay.sources.rosbag2 import decompress_messages

    payloads = [bytes([k]) * (k * 7) for k in range(50)]
    frames = [zstandard.ZstdCompressor().compress(p) for p in payloads]
    log = np.arange(50, dtype=np.int64)

    def as_messages(raws: list[bytes]) -> Messages:
        return Messages(*pack_messages_with_log(raws, log[: len(raws)]))

    stats = ReadStats()
    out = decompress_messages(as_messages(frames), stats)
    assert [out.raw(k) for k in range(out.n)] == payloads and stats.corrupt_blocks == 0
    no_size = zstandard.ZstdCompressor(write_content_size=False).compress(payloads[10])
    out = decompress_messages(as_messages([*frames[:10], no_size, *frames[11:]]), stats)
    assert [out.raw(k) for k in range(out.n)] == payloads and stats.corrupt_blocks == 0
    broken = bytearray(frames[20])
    broken[-3:] = b"\xff\xff\xff"
    out = decompress_messages(as_messages([*frames[:20], bytes(broken), *frames[21:]]), stats)
    assert [out.raw(k) for k in range(out.n)] == payloads[:20] + payloads[21:]
    assert out.log_ns.tolist() == [k for k in range(50) if k != 20]
    assert stats.corrupt_blocks == 1 and stats.lost_messages == 1


def pack_messages_with_log(
    raws: list[bytes], log: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    buf, starts, lengths = pack_messages(raws)
    return buf, log, starts, lengths


def test_a_split_rosbag2_reads_its_files_in_order(tmp_path: Path, rng: np.random.Generator) -> None:
    """A bag recorded in several files (``ros2 bag record --max-bag-size``): metadata.yaml lists
    them, and their records come in one time order, as from one file."""
    from ruamel.yaml import YAML

    whole = rich_drive(rng, seconds=4.0)
    first, second = RichDrive(), RichDrive()
    for name in ("gps", "images", "texts"):
        items = getattr(whole, name)
        getattr(first, name).extend(i for i in items if i.t_ns < T0 + 2 * 10**9)
        getattr(second, name).extend(i for i in items if i.t_ns >= T0 + 2 * 10**9)
    for name in ("can", "imu"):
        items = getattr(whole, name)
        getattr(first, name).extend(i for i in items if i[0] < T0 + 2 * 10**9)
        getattr(second, name).extend(i for i in items if i[0] >= T0 + 2 * 10**9)
    bag = tmp_path / "split"
    parts = [write_drive(part, tmp_path / f"part{k}", "rosbag2") for k, part in enumerate((first, second))]
    bag.mkdir()
    yaml = YAML(typ="safe")
    meta = yaml.load((parts[0] / "metadata.yaml").read_text())
    names = []
    for k, part in enumerate(parts):
        (storage,) = part.glob("*.mcap")
        names.append(f"split_{k}.mcap")
        storage.rename(bag / names[-1])
    meta["rosbag2_bagfile_information"]["relative_file_paths"] = names
    meta["rosbag2_bagfile_information"]["message_count"] = 0
    for topic in meta["rosbag2_bagfile_information"]["topics_with_message_count"]:
        topic["message_count"] = 0  # unknown here: the report then counts what it reads
    with (bag / "metadata.yaml").open("w") as f:
        yaml.dump(meta, f)
    got = read_stream(bag)
    assert got.same_records(expected_stream(whole))
    assert got.warnings == []


def test_mcap_with_ros1_messages(tmp_path: Path) -> None:
    """MCAP's ros1 profile: channels whose message encoding is "ros1" are read with the ROS 1
    layouts (schema names in ROS 1 spelling); other encodings are not offered as streams."""
    from mcap.writer import Writer

    store = typestore_for(1)
    t = store.types
    path = tmp_path / "ros1.mcap"
    with path.open("wb") as f:
        writer = Writer(f)
        writer.start(profile="ros1", library="replay tests")
        gps = writer.register_channel(
            "/fix", "ros1", writer.register_schema("sensor_msgs/NavSatFix", "ros1msg", b"")
        )
        other = writer.register_channel("/json", "json", writer.register_schema("Thing", "jsonschema", b"{}"))
        for k in range(20):
            stamp = t["builtin_interfaces/msg/Time"](1_767_225_600 + k, 0)
            msg = t["sensor_msgs/msg/NavSatFix"](
                header=t["std_msgs/msg/Header"](k, stamp, "gps"),
                status=t["sensor_msgs/msg/NavSatStatus"](status=0, service=1),
                latitude=60.0 + k,
                longitude=25.0,
                altitude=1.0,
                position_covariance=np.zeros(9),
                position_covariance_type=0,
            )
            raw = bytes(store.serialize_ros1(msg, "sensor_msgs/msg/NavSatFix"))
            writer.add_message(gps, (1_767_225_600 + k) * 10**9, raw, (1_767_225_600 + k) * 10**9)
            writer.add_message(other, (1_767_225_600 + k) * 10**9, b"{}", (1_767_225_600 + k) * 10**9)
        writer.finish()
    with open_drive(path) as drive:
        assert drive.streams["gps"] == ["/fix"]
        fixes = list(drive.records())
    assert [f.lat for f in fixes] == [60.0 + k for k in range(20)]  # type: ignore[union-attr]
