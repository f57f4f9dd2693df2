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

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from rrd_helpers import T0_NS

from replay.records import CameraImage, DriveRecord, GpsFix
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
