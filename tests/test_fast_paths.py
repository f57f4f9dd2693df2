"""The replay's fast paths against the slow, general code they replace.

* The direct CDR parsers of ``sensor_msgs/msg/NavSatFix`` and ``CompressedImage`` in
  :mod:`replay.sources` give what rosbags' own deserializer gives, over a property-style range of
  messages (alignment after frame_ids of every length, covariance types, statuses, formats), and
  never misread what they cannot parse (big-endian, truncated): they return None, and the reader
  falls back to rosbags.
* :class:`replay.sink.NamedValues` behaves as the equivalent read-only dict.
* :class:`replay.sink.RerunSink`'s preallocated column blocks, reused block after block, put every
  value and image at its own frame in the ``.rrd`` (read back, not inspected in memory).
"""

from __future__ import annotations

import io
import uuid
from collections.abc import Mapping
from dataclasses import FrozenInstanceError
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import rerun as rr
from hypothesis import given, settings
from hypothesis import strategies as st
from PIL import Image as PilImage
from rrd_helpers import T0_NS, Entity, read_recording

from replay import entities as ep
from replay.records import CameraImage, DriveRecord, GpsFix
from replay.sink import FrameLog, NamedValues, RerunSink
from replay.sources import (
    COMPRESSED_IMAGE_TYPE,
    GPS_TYPE,
    _fast_compressed_image,
    _fast_navsatfix,
    camera_name,
    open_drive,
    typestore_for,
)

STORE = typestore_for(2)
TYPES = STORE.types
GPS_TOPIC = "/gps/fix"
CAMERA_TOPIC = "/camera/front/image/compressed"
#: Formats seen in the field: plain, and image_transport's "<encoding>; <codec> compressed <encoding>".
IMAGE_FORMATS = ("jpeg", "png", "rgb8; jpeg compressed bgr8", "")

# --- messages and the reference (rosbags) reading ------------------------------------------------


def header(sec: int, nanosec: int, frame_id: str) -> Any:
    stamp = TYPES["builtin_interfaces/msg/Time"](sec=sec, nanosec=nanosec)
    return TYPES["std_msgs/msg/Header"](stamp=stamp, frame_id=frame_id)


def navsatfix(
    sec: int,
    nanosec: int,
    frame_id: str,
    status: int,
    position: tuple[float, float, float],
    covariance: list[float],
    covariance_type: int,
) -> Any:
    lat, lon, alt = position
    return TYPES[GPS_TYPE](
        header=header(sec, nanosec, frame_id),
        status=TYPES["sensor_msgs/msg/NavSatStatus"](status=status, service=1),
        latitude=lat,
        longitude=lon,
        altitude=alt,
        position_covariance=np.asarray(covariance, np.float64),
        position_covariance_type=covariance_type,
    )


def compressed_image(sec: int, nanosec: int, frame_id: str, image_format: str, data: bytes) -> Any:
    return TYPES[COMPRESSED_IMAGE_TYPE](
        header=header(sec, nanosec, frame_id), format=image_format, data=np.frombuffer(data, np.uint8)
    )


def cdr(msg: Any, msgtype: str, little_endian: bool = True) -> bytes:
    # The reader hands the parsers bytes (rosbags' readers and the chunk path all give bytes).
    return bytes(STORE.serialize_cdr(msg, msgtype, little_endian=little_endian))


def reference_record(raw: bytes, msgtype: str, topic: str, log_time: int) -> DriveRecord:
    """The record rosbags' deserialization of *raw* stands for (records.py: stamp, else log time)."""
    msg = STORE.deserialize_cdr(raw, msgtype)
    stamp = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
    t_ns = stamp or log_time
    if msgtype == GPS_TYPE:
        covariance = None
        if msg.position_covariance_type != 0:
            covariance = tuple(float(v) for v in msg.position_covariance)
        return GpsFix(
            t_ns,
            topic,
            float(msg.latitude),
            float(msg.longitude),
            float(msg.altitude),
            int(msg.status.status),
            covariance,
        )
    return CameraImage(t_ns, topic, camera_name(topic), bytes(msg.data), msg.format)


def fast_record(raw: bytes, msgtype: str, topic: str, log_time: int) -> DriveRecord | None:
    """The direct parser the reader uses for *msgtype*, called as ``Drive._decode`` calls it."""
    parse = _fast_navsatfix if msgtype == GPS_TYPE else _fast_compressed_image
    return parse(raw, topic, log_time)


def assert_fast_equals_rosbags(msg: Any, msgtype: str, topic: str, log_time: int) -> DriveRecord:
    raw = cdr(msg, msgtype)
    expected = reference_record(raw, msgtype, topic, log_time)
    got = fast_record(raw, msgtype, topic, log_time)
    assert got == expected
    assert got is not None and type(got.t_ns) is int
    if isinstance(got, CameraImage):
        assert type(got.data) is bytes  # bytes, as rosbags' path gives (the sink joins them)
    # Whatever cannot be read as little-endian CDR is left to rosbags, never misread.
    assert fast_record(cdr(msg, msgtype, little_endian=False), msgtype, topic, log_time) is None
    for cut in range(len(raw)):
        assert fast_record(raw[:cut], msgtype, topic, log_time) is None, f"read a message cut at {cut}"
    return got


# --- the direct parsers, example by example ------------------------------------------------------

# Frame ids of 0..8 bytes (and multi-byte UTF-8) move everything after the header through every
# alignment of the 2-, 4- and 8-byte fields.
FRAME_IDS = ("", "a", "ab", "abc", "gps", "gnss", "gps_l", "antenna", "base_lnk", "é", "カメラ", "x" * 37)
STAMPS = ((0, 0), (1_767_225_600, 123_456_789), (0, 1), (5, 0))
LOG_TIME = T0_NS + 42


@pytest.mark.parametrize("frame_id", FRAME_IDS)
@pytest.mark.parametrize("status", (-1, 0, 2))
@pytest.mark.parametrize("covariance_type", (0, 1, 3))
def test_navsatfix_parser_equals_rosbags(frame_id: str, status: int, covariance_type: int) -> None:
    covariance = [0.1 * (k + 1) for k in range(9)]
    for sec, nanosec in STAMPS:
        msg = navsatfix(sec, nanosec, frame_id, status, (48.137, 11.575, 519.5), covariance, covariance_type)
        fix = assert_fast_equals_rosbags(msg, GPS_TYPE, GPS_TOPIC, LOG_TIME)
        assert isinstance(fix, GpsFix) and fix.status == status
        assert fix.covariance == (None if covariance_type == 0 else tuple(covariance))
        assert fix.t_ns == (sec * 1_000_000_000 + nanosec or LOG_TIME)


@pytest.mark.parametrize("frame_id", FRAME_IDS)
@pytest.mark.parametrize("image_format", IMAGE_FORMATS)
def test_compressed_image_parser_equals_rosbags(frame_id: str, image_format: str) -> None:
    for data in (b"", b"\xff", b"\xff\xd8\xff\xd9", bytes(range(256)) * 3):
        for sec, nanosec in STAMPS:
            msg = compressed_image(sec, nanosec, frame_id, image_format, data)
            image = assert_fast_equals_rosbags(msg, COMPRESSED_IMAGE_TYPE, CAMERA_TOPIC, LOG_TIME)
            assert isinstance(image, CameraImage)
            assert (image.data, image.format, image.camera) == (data, image_format, "front")
            assert image.t_ns == (sec * 1_000_000_000 + nanosec or LOG_TIME)


# --- the direct parsers, property-style ----------------------------------------------------------

# Any text a ROS string can carry: encodable as UTF-8 (no lone surrogates), no NUL (the terminator).
frame_ids = st.text(st.characters(codec="utf-8", exclude_characters="\x00"), max_size=24)
stamps = st.one_of(
    st.just((0, 0)),
    st.tuples(st.integers(0, 2**31 - 1), st.integers(0, 999_999_999)),
)
log_times = st.integers(1, 2**63 - 1)
finite = st.floats(allow_nan=False)  # NaN != NaN: the records could not be compared


@settings(max_examples=150, deadline=None, derandomize=True, database=None)  # seeded: reproducible
@given(
    stamp=stamps,
    frame_id=frame_ids,
    status=st.integers(-128, 127),
    position=st.tuples(finite, finite, finite),
    covariance=st.lists(finite, min_size=9, max_size=9),
    covariance_type=st.integers(0, 255),
    log_time=log_times,
)
def test_navsatfix_parser_property(
    stamp: tuple[int, int],
    frame_id: str,
    status: int,
    position: tuple[float, float, float],
    covariance: list[float],
    covariance_type: int,
    log_time: int,
) -> None:
    msg = navsatfix(*stamp, frame_id, status, position, covariance, covariance_type)
    assert_fast_equals_rosbags(msg, GPS_TYPE, GPS_TOPIC, log_time)


@settings(max_examples=150, deadline=None, derandomize=True, database=None)  # seeded: reproducible
@given(
    stamp=stamps,
    frame_id=frame_ids,
    image_format=st.one_of(st.sampled_from(IMAGE_FORMATS), frame_ids),
    data=st.binary(max_size=64),
    topic=st.sampled_from((CAMERA_TOPIC, "/cam/rear/compressed", "/front_cam/image/compressed")),
    log_time=log_times,
)
def test_compressed_image_parser_property(
    stamp: tuple[int, int], frame_id: str, image_format: str, data: bytes, topic: str, log_time: int
) -> None:
    msg = compressed_image(*stamp, frame_id, image_format, data)
    assert_fast_equals_rosbags(msg, COMPRESSED_IMAGE_TYPE, topic, log_time)


# --- end to end: a bag written by rosbags, read by open_drive ------------------------------------

STEP_NS = 10_000_000


def varied_messages(rng: np.random.Generator, count: int) -> list[tuple[str, str, int, bytes]]:
    """(topic, type, log time, CDR bytes): alternating fixes and images, 10 ms apart, covering the
    variants above. A non-zero stamp is 1 ms before the log time, so record times stay in order."""
    messages = []
    for i in range(count):
        log_time = T0_NS + i * STEP_NS
        sec, nanosec = (0, 0) if i % 3 == 0 else divmod(log_time - 1_000_000, 1_000_000_000)
        frame_id = FRAME_IDS[i % len(FRAME_IDS)]
        if i % 2 == 0:
            covariance = [float(v) for v in rng.uniform(0.1, 9.0, 9)]
            msg = navsatfix(
                sec,
                nanosec,
                frame_id,
                (-1, 0, 2)[i % 3],
                tuple(float(v) for v in rng.normal(0, 90, 3)),  # type: ignore[arg-type]
                covariance,
                (0, 2, 3)[(i // 2) % 3],
            )
            messages.append((GPS_TOPIC, GPS_TYPE, log_time, cdr(msg, GPS_TYPE)))
        else:
            data = rng.bytes(int(rng.integers(0, 300))) if i % 5 else b""
            msg = compressed_image(sec, nanosec, frame_id, IMAGE_FORMATS[(i // 2) % 4], data)
            messages.append((CAMERA_TOPIC, COMPRESSED_IMAGE_TYPE, log_time, cdr(msg, COMPRESSED_IMAGE_TYPE)))
    return messages


def write_rosbag2(path: Path, messages: list[tuple[str, str, int, bytes]], storage: str) -> Path:
    from rosbags.rosbag2 import StoragePlugin, Writer

    plugin = StoragePlugin.SQLITE3 if storage == "sqlite3" else StoragePlugin.MCAP
    writer = Writer(path, version=9, storage_plugin=plugin)
    writer.open()
    connections: dict[str, Any] = {}
    for topic, msgtype, log_time, raw in messages:
        if topic not in connections:
            connections[topic] = writer.add_connection(topic, msgtype, typestore=STORE)
        writer.write(connections[topic], log_time, raw)
    writer.close()
    return path


@pytest.mark.parametrize("container", ("bare_mcap", "rosbag2_mcap", "rosbag2_sqlite3"))
def test_drive_records_equal_rosbags_deserialization(
    tmp_path: Path, rng: np.random.Generator, container: str
) -> None:
    messages = varied_messages(rng, 120)
    bag = write_rosbag2(tmp_path / "bag", messages, "sqlite3" if container.endswith("sqlite3") else "mcap")
    path = next(bag.glob("*.mcap")) if container == "bare_mcap" else bag
    expected = [reference_record(raw, msgtype, topic, t) for topic, msgtype, t, raw in messages]
    with open_drive(path) as drive:
        records = list(drive.records())
        assert drive.warnings == []
    assert records == expected
    assert all(type(r.data) is bytes for r in records if isinstance(r, CameraImage))
    # the variants really are there: zero stamps read as log time, both covariance kinds
    assert any(r.t_ns == messages[0][2] for r in records)
    assert {r.covariance is None for r in records if isinstance(r, GpsFix)} == {True, False}


def test_undecodable_messages_are_skipped_with_a_warning(tmp_path: Path) -> None:
    """A cut NavSatFix and a CompressedImage whose format is not UTF-8: the parsers give up (or the
    decode fails), rosbags cannot read them either, and the drive's other messages still come."""
    good_fix = cdr(navsatfix(0, 0, "gps", 0, (1.0, 2.0, 3.0), [1.0] * 9, 2), GPS_TYPE)
    good_image = cdr(compressed_image(0, 0, "cam", "jpeg", b"\xff\xd8"), COMPRESSED_IMAGE_TYPE)
    bad_image = cdr(compressed_image(0, 0, "cam", "jpég", b"\xff\xd8"), COMPRESSED_IMAGE_TYPE)
    bad_image = bad_image.replace("é".encode(), b"\xff\xfe")
    messages = [
        (GPS_TOPIC, GPS_TYPE, T0_NS, good_fix),
        (GPS_TOPIC, GPS_TYPE, T0_NS + STEP_NS, good_fix[:-3]),
        (CAMERA_TOPIC, COMPRESSED_IMAGE_TYPE, T0_NS + 2 * STEP_NS, bad_image),
        (CAMERA_TOPIC, COMPRESSED_IMAGE_TYPE, T0_NS + 3 * STEP_NS, good_image),
    ]
    bag = write_rosbag2(tmp_path / "bag", messages, "mcap")
    with open_drive(bag) as drive:
        records = list(drive.records())
        warnings = list(drive.warnings)
    assert [r.t_ns for r in records] == [T0_NS, T0_NS + 3 * STEP_NS]
    assert len(warnings) == 2 and all("undecodable" in w for w in warnings)


# --- NamedValues ---------------------------------------------------------------------------------

NAMES = ("speed", "can/yaw_rate", "lat_accel", "brake")


@pytest.mark.parametrize("vector", ([10.5, -0.25, 0.0, 1.0], np.array([10.5, -0.25, 0.0, 1.0])))
def test_named_values_is_the_equivalent_read_only_dict(vector: Any) -> None:
    values = NamedValues(NAMES, vector)
    as_dict = dict(zip(NAMES, [10.5, -0.25, 0.0, 1.0], strict=True))
    assert isinstance(values, Mapping)
    assert len(values) == 4 and list(values) == list(NAMES)  # the names' order
    assert [values[n] for n in NAMES] == [10.5, -0.25, 0.0, 1.0]
    assert all(type(values[n]) is float for n in NAMES)
    assert values == as_dict and as_dict == values
    assert not values != as_dict  # noqa: SIM202 (the != operator itself is under test)
    assert dict(values) == as_dict and list(values.items()) == list(as_dict.items())
    assert list(values.keys()) == list(NAMES) and list(values.values()) == list(as_dict.values())
    assert "brake" in values and "throttle" not in values
    assert values.get("throttle") is None and values.get("speed") == 10.5
    with pytest.raises(KeyError, match="throttle"):
        values["throttle"]
    assert values != {**as_dict, "brake": 2.0}
    assert values != {n: as_dict[n] for n in NAMES[:3]}
    assert values != {**as_dict, "throttle": 0.0}
    assert values == NamedValues(NAMES, list(as_dict.values()))
    assert NamedValues((), []) == {} and len(NamedValues((), [])) == 0
    with pytest.raises(TypeError):
        values["speed"] = 1.0  # type: ignore[index]
    with pytest.raises(TypeError):
        del values["speed"]  # type: ignore[attr-defined]
    with pytest.raises(FrozenInstanceError):
        setattr(values, "names", ("x",))  # noqa: B010 (a plain assignment would not type-check)
    with pytest.raises(TypeError):
        hash(values)  # unhashable, like the dict it equals
    assert not hasattr(values, "update") and not hasattr(values, "pop")


# --- RerunSink blocks: every value and image at its frame ----------------------------------------

N_FRAMES = 175  # three and a half blocks
FLUSH_EVERY = 50
DT_NS = 100_000_000
MANEUVERS = ("Straight", "LeftTurn", "Stop")
CSS_NAMES = ("speed", "can/yaw_rate", "sparse")  # "sparse" is NaN (no row) every seventh frame
FEATURES = {"speed_norm": 1.0, "yaw_norm": 2.0}
LEFT_TURN = range(30, 121)  # a member across two block boundaries
CAMERA_EVERY = {"front": 3, "rear": 4}


def css_value(frame: int, k: int) -> float:
    return np.nan if k == 2 and frame % 7 == 0 else frame * 0.5 + k


def loglik_value(frame: int, column: int) -> float:
    return -frame * 0.25 - column


def members_at(frame: int) -> tuple[str, ...]:
    return ("Straight", "LeftTurn") if frame in LEFT_TURN else ("Straight", "Stop")


def jpeg_at(frame: int, camera: str) -> bytes:
    buffer = io.BytesIO()
    shade = (frame * 37 + len(camera)) % 256
    PilImage.new("RGB", (8, 6), (shade, 255 - shade, frame % 256)).save(buffer, format="JPEG")
    return buffer.getvalue()


@pytest.fixture(scope="module")
def block_recording(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Entity]:
    path = tmp_path_factory.mktemp("blocks") / "blocks.rrd"
    # The batcher holds every chunk until the end: a block buffer that Arrow still shares (zero-copy)
    # when the sink reuses it for the next block would show as wrong frames and values, every run,
    # not only when the writer thread happens to lag (with the default batcher it rarely does).
    hold_everything = rr.ChunkBatcherConfig(flush_tick=60.0, flush_num_bytes=2**40, flush_num_rows=2**40)
    stream = rr.RecordingStream(
        "replay_fast_paths", recording_id=uuid.uuid4(), batcher_config=hold_everything
    )
    stream.save(path)
    sink = RerunSink(stream, maneuvers=MANEUVERS, flush_every_frames=FLUSH_EVERY)
    css_vector = np.empty(len(CSS_NAMES))  # one vector reused frame after frame, as the pipeline may
    for i in range(N_FRAMES):
        for camera, every in CAMERA_EVERY.items():
            if i % every == 0:
                topic = f"/camera/{camera}/image/compressed"
                image = CameraImage(T0_NS + i * DT_NS, topic, camera, jpeg_at(i, camera), "jpeg")
                sink.log_camera_image(image, i)
        css_vector[:] = [css_value(i, k) for k in range(len(CSS_NAMES))]
        members = members_at(i)
        sink.log_frame(
            FrameLog(
                frame=i,
                t_ns=T0_NS + i * DT_NS,
                estimate="Straight",
                members=members,
                loglik={m: loglik_value(i, MANEUVERS.index(m)) for m in members},
                css=NamedValues(CSS_NAMES, css_vector),
                features={
                    name: i * 0.5 + offset for name, offset in FEATURES.items()
                },  # a plain dict: the other path
            )
        )
    sink.close()
    stream.flush()
    stream.disconnect()
    return read_recording(path)


def series(entities: dict[str, Entity], path: str) -> dict[int, list[float]]:
    rows = entities[path].rows
    frames = [row["frame"] for row in rows]
    assert len(frames) == len(set(frames)), f"{path}: a frame logged twice"
    for row in rows:
        assert row["time"].value == T0_NS + row["frame"] * DT_NS, path
    return {row["frame"]: row["Scalars:scalars"] for row in rows}


def test_css_and_features_at_their_frames(block_recording: dict[str, Entity]) -> None:
    for k, name in enumerate(CSS_NAMES):
        got = series(block_recording, ep.css_path(name))
        expected = {i: [css_value(i, k)] for i in range(N_FRAMES) if np.isfinite(css_value(i, k))}
        assert got == expected, name
    for name, offset in FEATURES.items():
        got = series(block_recording, ep.feature_path(name))
        assert got == {i: [i * 0.5 + offset] for i in range(N_FRAMES)}, name


def test_loglik_at_member_frames(block_recording: dict[str, Entity]) -> None:
    for column, maneuver in enumerate(MANEUVERS):
        got = series(block_recording, ep.loglik_path(maneuver))
        member = [i for i in range(N_FRAMES) if maneuver in members_at(i)]
        expected: dict[int, list[float]] = {i: [loglik_value(i, column)] for i in member}
        # an empty row (a break in the line) at the first frame after each membership
        expected |= {i: [] for i in range(1, N_FRAMES) if i not in member and i - 1 in member}
        assert got == expected, maneuver
    assert set(series(block_recording, ep.loglik_path("LeftTurn"))) == {*LEFT_TURN, 121}


def test_images_at_their_frames_bytes_unchanged(block_recording: dict[str, Entity]) -> None:
    for camera, every in CAMERA_EVERY.items():
        rows = block_recording[ep.camera_path(camera)].rows
        assert [row["frame"] for row in rows] == list(range(0, N_FRAMES, every)), camera
        for row in rows:
            frame = row["frame"]
            assert row["time"].value == T0_NS + frame * DT_NS
            assert bytes(row["EncodedImage:blob"][0]) == jpeg_at(frame, camera), (camera, frame)
            assert row["EncodedImage:media_type"] == ["image/jpeg"]
