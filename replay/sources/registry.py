"""The place for sensors: one table from message type to role, decoder and record type.

:data:`MESSAGE_KINDS` drives both the choice of topics (:func:`select_streams`) and their
decoding; :data:`ROLES` says how many topics a role takes and whether a topic must be named for
it. A new stream is one :class:`MessageKind` (and its decoder in :mod:`~replay.sources.decode`);
a role no kind fills is an error, never a fallback.

The rule for choosing topics (also in the README's input table):

* a topic fills the role of its message type (``sensor_msgs/msg/NavSatFix`` -> ``gps``, ...);
* roles that share one type (``ecs`` and ``tcs``, both ``std_msgs/msg/String``) take a topic only
  when its last path segment is exactly the role's name (``/vehicle/ecs``, not ``/vehicle/specs``);
* ``camera`` takes every topic of its types; the other roles take one, the first by name, and the
  drive warns about the others;
* ``--topic ROLE=/name`` replaces the choice for that role; the topic must exist and carry a type
  of that role.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from replay.records import CameraImage, CanBatch, DriveRecord, GpsFix, SignalSamples, TextMessage
from replay.sources.decode import Decoder, decode_can, decode_gps, decode_image, decode_imu, decode_text
from replay.sources.names import (
    CAN_FD_TYPE,
    CAN_TYPE,
    COMPRESSED_IMAGE_TYPE,
    GPS_TYPE,
    IMAGE_TYPE,
    IMU_TYPE,
    STRING_TYPE,
)


@dataclass(frozen=True, slots=True)
class Role:
    """A stream the estimator can use."""

    name: str
    #: every topic of the role is read (cameras); otherwise one
    several: bool = False
    #: chosen automatically only for a topic whose last segment is the role's name
    named: bool = False


@dataclass(frozen=True, slots=True)
class MessageKind:
    """A message type the reader understands: the roles it fills, its decoder, its record type."""

    msgtype: str
    roles: tuple[str, ...]
    decode: Decoder
    record: type[DriveRecord]


ROLES: dict[str, Role] = {
    role.name: role
    for role in (
        Role("gps"),
        Role("can"),
        Role("camera", several=True),
        Role("imu"),
        Role("ecs", named=True),
        Role("tcs", named=True),
    )
}

MESSAGE_KINDS: dict[str, MessageKind] = {
    kind.msgtype: kind
    for kind in (
        MessageKind(GPS_TYPE, ("gps",), decode_gps, GpsFix),
        MessageKind(CAN_TYPE, ("can",), decode_can, CanBatch),
        MessageKind(CAN_FD_TYPE, ("can",), decode_can, CanBatch),
        MessageKind(COMPRESSED_IMAGE_TYPE, ("camera",), decode_image, CameraImage),
        MessageKind(IMAGE_TYPE, ("camera",), decode_image, CameraImage),
        MessageKind(IMU_TYPE, ("imu",), decode_imu, SignalSamples),
        MessageKind(STRING_TYPE, ("ecs", "tcs"), decode_text, TextMessage),
    )
}


def role_types(role: str) -> tuple[str, ...]:
    """The message types that can fill ``role``."""
    return tuple(kind.msgtype for kind in MESSAGE_KINDS.values() if role in kind.roles)


def _check_tables() -> None:
    """Every role a kind names exists, and every role has a kind (at import: a wrong table fails loudly)."""
    for kind in MESSAGE_KINDS.values():
        unknown = [r for r in kind.roles if r not in ROLES]
        if unknown:
            raise RuntimeError(f"message kind {kind.msgtype} names unknown roles {unknown}")
    orphans = [name for name in ROLES if not role_types(name)]
    if orphans:
        raise RuntimeError(f"roles without a message kind: {orphans}")


_check_tables()


class SelectionError(ValueError):
    """An override names an unknown role, a missing topic or a topic of the wrong type."""


def last_segment(topic: str) -> str:
    return topic.rstrip("/").rsplit("/", 1)[-1]


def select_streams(
    topic_types: Mapping[str, str], overrides: Mapping[str, str]
) -> tuple[dict[str, list[str]], list[str]]:
    """(role -> topics, warnings) for a drive whose topics carry ``topic_types`` (see the module
    docstring for the rule). Raises :class:`SelectionError` for a bad override."""
    streams: dict[str, list[str]] = {name: [] for name in ROLES}
    for topic, msgtype in sorted(topic_types.items()):
        kind = MESSAGE_KINDS.get(msgtype)
        if kind is None:
            continue
        for name in kind.roles:
            role = ROLES[name]
            if not role.named or last_segment(topic) == name:
                streams[name].append(topic)
    given = list(overrides.values())
    for topic in {t for t in given if given.count(t) > 1}:
        roles = sorted(name for name, t in overrides.items() if t == topic)
        raise SelectionError(f"topic {topic} given for several roles ({', '.join(roles)}); a topic fills one")
    for name, topic in overrides.items():
        if name not in ROLES:
            raise SelectionError(f"unknown topic role {name!r} (roles: {', '.join(ROLES)})")
        if topic not in topic_types:
            raise SelectionError(f"no topic {topic} for role {name}")
        wanted = role_types(name)
        if topic_types[topic] not in wanted:
            needs = " or ".join(wanted)
            raise SelectionError(
                f"topic {topic} carries {topic_types[topic]}, not what role {name} needs ({needs})"
            )
        streams[name] = [topic]
        for other, topics in streams.items():  # a topic fills one role
            if other != name and topic in topics:
                topics.remove(topic)
    warnings: list[str] = []
    for name, role in ROLES.items():
        if not role.several and len(streams[name]) > 1:
            chosen, *ignored = streams[name]
            warnings.append(
                f"several {name} topics; using {chosen}, ignoring {', '.join(ignored)} "
                f"(choose with --topic {name}=/name)"
            )
            streams[name] = [chosen]
    return streams, warnings
