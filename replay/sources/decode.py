"""Decoders: serialized messages of one topic (a :class:`~replay.sources.blocks.Messages`) -> records.

One decoder per message kind, listed in :data:`replay.sources.registry.MESSAGE_KINDS`. Each takes
every message of its topic in a window at once: CAN frames and IMU samples are parsed with numpy
into one array record; fixes and images go message by message through the fast paths of
:mod:`~replay.sources.cdr`. Whatever a fast path cannot read goes through rosbags' generic
deserializer; a message that does not deserialize either is skipped and counted (the first few
per topic are named in the warnings). Times follow rule (a) of :mod:`~replay.sources.timeline`.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from replay.records import CameraImage, CanBatch, DriveRecord, GpsFix, SignalSamples, TextMessage
from replay.sources.blocks import Messages
from replay.sources.can_wire import (
    CAN_FD_TYPE,
    CLASSIC_BYTES,
    FD_BYTES,
    CanFrames,
    pack_messages,
    parse_can_buffer,
    parse_can_fd_buffer,
)
from replay.sources.cdr import compressed_image_batch, imu_batch, navsatfix_batch
from replay.sources.names import COMPRESSED_IMAGE_TYPE, camera_name
from replay.sources.timeline import TimelineConfig, TimelineStats, choose_time, choose_times, count_replaced
from replay.sources.typestore import deserialize

#: Undecodable messages named per topic; more are only counted (Drive.undecodable).
UNDECODABLE_WARNINGS = 5
#: Canonical signals an IMU provides (see the contract's table of units and signs).
IMU_SIGNALS = ("yaw_rate", "long_accel", "lat_accel")


@dataclass(frozen=True, slots=True)
class Stream:
    """A selected topic: its role, message type and serialization (1 = ROS 1, 2 = CDR)."""

    topic: str
    role: str
    msgtype: str
    ros_version: int


@dataclass
class DecodeContext:
    """Settings and counters shared by the decoders of one pass over a drive."""

    config: TimelineConfig
    timeline: TimelineStats
    #: topic -> messages skipped because they could not be decoded
    undecodable: Counter[str] = field(default_factory=Counter)
    #: CAN frames among them
    undecodable_can: int = 0
    #: the first few of them, worded (one line each)
    examples: list[str] = field(default_factory=list)

    def skipped(self, stream: Stream, err: BaseException, can: bool = False) -> None:
        """Count an undecodable message; word the first few per topic."""
        self.undecodable[stream.topic] += 1
        if can:
            self.undecodable_can += 1
        n = self.undecodable[stream.topic]
        if n <= UNDECODABLE_WARNINGS:
            more = (
                " (further ones on this topic are counted, not listed)" if n == UNDECODABLE_WARNINGS else ""
            )
            self.examples.append(f"skipped an undecodable {stream.msgtype} on {stream.topic}: {err}{more}")

    def retimed(self, stream: Stream, record: Any, log: int) -> Any:
        """``record`` (whose ``t_ns`` is its header stamp, or ``log`` when that is zero) at its
        rule-(a) time: its log time when the stamp is too far from it."""
        stamp = record.t_ns
        if stamp == log:
            return record
        t, far = choose_time(stamp, log, self.config)
        if not far:
            return record
        count_replaced(self.timeline, stream.topic, np.array([stamp]), np.array([log]), np.array([True]))
        return replace(record, t_ns=t)


Decoder = Callable[[Stream, Messages, DecodeContext], list[DriveRecord]]


def _stamp(msg: Any) -> int:
    """A deserialized message's header stamp in ns (rosbags spells ROS 1 time as ROS 2's)."""
    stamp = msg.header.stamp
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


# --- per message ------------------------------------------------------------------------------------


def decode_gps(stream: Stream, messages: Messages, ctx: DecodeContext) -> list[DriveRecord]:
    """sensor_msgs/msg/NavSatFix, parsed in one batch; what the batch cannot read via rosbags."""
    batch = navsatfix_batch(messages.buf, messages.starts, messages.lengths, stream.ros_version)
    t_ns, far = choose_times(batch.stamp_ns, messages.log_ns, ctx.config)
    count_replaced(ctx.timeline, stream.topic, batch.stamp_ns, messages.log_ns, far & batch.ok)
    out: list[DriveRecord] = []
    topic = stream.topic
    rows = zip(
        batch.ok.tolist(),
        t_ns.tolist(),
        batch.status.tolist(),
        batch.values.tolist(),
        batch.covariance_type.tolist(),
        strict=True,
    )
    for k, (ok, t, status, values, covariance_type) in enumerate(rows):
        if ok:
            cov = tuple(values[3:]) if covariance_type != 0 else None
            out.append(GpsFix(t, topic, values[0], values[1], values[2], status, cov))
            continue
        log = int(messages.log_ns[k])
        try:
            msg = deserialize(messages.raw(k), stream.msgtype, stream.ros_version)
        except ValueError as err:
            ctx.skipped(stream, err)
            continue
        cov = None
        if msg.position_covariance_type != 0:
            cov = tuple(float(v) for v in msg.position_covariance)
        position = (float(msg.latitude), float(msg.longitude), float(msg.altitude))
        fix = GpsFix(_stamp(msg) or log, topic, *position, int(msg.status.status), cov)
        out.append(ctx.retimed(stream, fix, log))
    return out


def decode_image(stream: Stream, messages: Messages, ctx: DecodeContext) -> list[DriveRecord]:
    """sensor_msgs/msg/CompressedImage (parsed in one batch) or Image; the bytes are passed
    through, never decoded."""
    camera = camera_name(stream.topic)
    if stream.msgtype != COMPRESSED_IMAGE_TYPE:
        return [r for k in range(messages.n) if (r := _image_via_rosbags(stream, messages, k, camera, ctx))]
    batch = compressed_image_batch(messages.buf, messages.starts, messages.lengths, stream.ros_version)
    t_ns, far = choose_times(batch.stamp_ns, messages.log_ns, ctx.config)
    count_replaced(ctx.timeline, stream.topic, batch.stamp_ns, messages.log_ns, far & batch.ok)
    buf = messages.buf
    formats: dict[bytes, str | None] = {}
    out: list[DriveRecord] = []
    columns = (batch.ok, t_ns, batch.format_at, batch.format_len, batch.data_at, batch.data_len)
    for k, (ok, t, fmt_at, fmt_len, at, size) in enumerate(zip(*(c.tolist() for c in columns), strict=True)):
        image_format = None
        if ok:
            raw_format = buf[fmt_at : fmt_at + fmt_len].tobytes()
            if raw_format not in formats:
                try:
                    formats[raw_format] = raw_format.decode()
                except UnicodeDecodeError:
                    formats[raw_format] = None  # rosbags reports it
            image_format = formats[raw_format]
        if image_format is None:
            record = _image_via_rosbags(stream, messages, k, camera, ctx)
            if record is not None:
                out.append(record)
            continue
        out.append(CameraImage(t, stream.topic, camera, buf[at : at + size].tobytes(), image_format))
    return out


def _image_via_rosbags(
    stream: Stream, messages: Messages, k: int, camera: str, ctx: DecodeContext
) -> CameraImage | None:
    log = int(messages.log_ns[k])
    try:
        msg = deserialize(messages.raw(k), stream.msgtype, stream.ros_version)
    except ValueError as err:
        ctx.skipped(stream, err)
        return None
    t = _stamp(msg) or log
    if stream.msgtype == COMPRESSED_IMAGE_TYPE:
        image = CameraImage(t, stream.topic, camera, bytes(msg.data), msg.format)
    else:
        geometry = (int(msg.width), int(msg.height), int(msg.step))
        image = CameraImage(t, stream.topic, camera, bytes(msg.data), msg.encoding, *geometry)
    return ctx.retimed(stream, image, log)


def decode_text(stream: Stream, messages: Messages, ctx: DecodeContext) -> list[DriveRecord]:
    """std_msgs/msg/String: no header, so the log time is its time."""
    out: list[DriveRecord] = []
    for k, log in enumerate(messages.log_ns.tolist()):
        try:
            msg = deserialize(messages.raw(k), stream.msgtype, stream.ros_version)
        except ValueError as err:
            ctx.skipped(stream, err)
            continue
        out.append(TextMessage(log, stream.topic, stream.role, str(msg.data)))
    return out


def fix_from_bytes(raw: bytes, topic: str, log_time: int, ros_version: int = 2) -> GpsFix | None:
    """One NavSatFix through the batch parser (time: stamp, else log time; no rule (a)), or None
    when the parser leaves it to rosbags. For the tests that pin the parser to rosbags."""
    buf, starts, lengths = pack_messages([raw])
    batch = navsatfix_batch(buf, starts, lengths, ros_version)
    if not batch.ok[0]:
        return None
    values = batch.values[0].tolist()
    cov = tuple(values[3:]) if batch.covariance_type[0] != 0 else None
    t = int(batch.stamp_ns[0]) or log_time
    return GpsFix(t, topic, values[0], values[1], values[2], int(batch.status[0]), cov)


def image_from_bytes(raw: bytes, topic: str, log_time: int, ros_version: int = 2) -> CameraImage | None:
    """One CompressedImage through the batch parser (as :func:`fix_from_bytes`)."""
    buf, starts, lengths = pack_messages([raw])
    batch = compressed_image_batch(buf, starts, lengths, ros_version)
    if not batch.ok[0]:
        return None
    fmt_at, fmt_len, at, size = (
        int(batch.format_at[0]),
        int(batch.format_len[0]),
        int(batch.data_at[0]),
        int(batch.data_len[0]),
    )
    try:
        image_format = raw[fmt_at : fmt_at + fmt_len].decode()
    except UnicodeDecodeError:
        return None
    t = int(batch.stamp_ns[0]) or log_time
    return CameraImage(t, topic, camera_name(topic), raw[at : at + size], image_format)


# --- per batch ----------------------------------------------------------------------------------


def decode_can(stream: Stream, messages: Messages, ctx: DecodeContext) -> list[DriveRecord]:
    """Raw frames as one :class:`CanBatch` (the drive sorts, joins and cuts batches)."""
    fd = stream.msgtype == CAN_FD_TYPE
    parse = parse_can_fd_buffer if fd else parse_can_buffer
    frames = parse(messages.buf, messages.starts, messages.lengths, messages.log_ns, stream.ros_version)
    keep = _repair_can(stream, messages, frames, ctx, FD_BYTES if fd else CLASSIC_BYTES)
    t_ns, far = choose_times(frames["stamp_ns"], frames["log_ns"], ctx.config)
    count_replaced(ctx.timeline, stream.topic, frames["stamp_ns"], frames["log_ns"], far & keep)
    if not keep.all():
        frames = {k: v[keep] for k, v in frames.items()}
        t_ns = t_ns[keep]
    if not len(t_ns):
        return []
    batch = CanBatch(
        stream.topic,
        t_ns,
        frames["can_id"],
        frames["is_extended"],
        frames["dlc"],
        frames["data"],
        frames["is_rtr"],
        frames["is_error"],
    )
    return [batch]


def _repair_can(
    stream: Stream, messages: Messages, frames: CanFrames, ctx: DecodeContext, width: int
) -> np.ndarray:
    """Frames the numpy parser could not read (big-endian CDR, odd layouts) through rosbags, in
    place; returns the mask of frames to keep (the undecodable ones are counted and dropped)."""
    keep = np.ones(len(frames["ok"]), bool)
    for i in np.flatnonzero(~frames["ok"]).tolist():
        try:
            msg = deserialize(messages.raw(i), stream.msgtype, stream.ros_version)
            payload = np.asarray(msg.data, np.uint8)[:width]
        except (ValueError, TypeError) as err:
            ctx.skipped(stream, err, can=True)
            keep[i] = False
            continue
        frames["stamp_ns"][i] = _stamp(msg)
        frames["can_id"][i] = msg.id
        frames["is_extended"][i] = msg.is_extended
        frames["is_error"][i] = msg.is_error
        fd = stream.msgtype == CAN_FD_TYPE  # FdFrame: no remote frames, the length is "len"
        frames["is_rtr"][i] = False if fd else bool(msg.is_rtr)
        length = int(msg.len) if fd else int(msg.dlc)
        frames["dlc"][i] = min(length, len(payload), width)
        frames["data"][i] = 0
        frames["data"][i, : len(payload)] = payload
    return keep


def decode_imu(stream: Stream, messages: Messages, ctx: DecodeContext) -> list[DriveRecord]:
    """sensor_msgs/msg/Imu -> yaw rate (deg/s, positive left = angular_velocity.z in rad/s), long and
    lat acceleration (linear_acceleration.x, .y in m/s^2): REP-103 body frame, x forward, y left, z up."""
    batch = imu_batch(messages.buf, messages.starts, messages.lengths, stream.ros_version)
    stamp = batch.stamp_ns.copy()
    angular = batch.angular_velocity
    linear = batch.linear_acceleration
    keep = batch.ok.copy()
    for i in np.flatnonzero(~batch.ok).tolist():
        try:
            msg = deserialize(messages.raw(i), stream.msgtype, stream.ros_version)
        except ValueError as err:
            ctx.skipped(stream, err)
            continue
        keep[i] = True
        stamp[i] = _stamp(msg)
        w, a = msg.angular_velocity, msg.linear_acceleration
        angular[i] = (w.x, w.y, w.z)
        linear[i] = (a.x, a.y, a.z)
    t_ns, far = choose_times(stamp, messages.log_ns, ctx.config)
    count_replaced(ctx.timeline, stream.topic, stamp, messages.log_ns, far & keep)
    if not keep.any():
        return []
    values = {
        "yaw_rate": np.degrees(angular[keep, 2]),
        "long_accel": linear[keep, 0].copy(),
        "lat_accel": linear[keep, 1].copy(),
    }
    return [SignalSamples(stream.topic, "imu", t_ns[keep], values)]
