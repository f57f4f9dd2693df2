"""CAN frames: their ROS wire format, and decoding them into the canonical signals, with numpy.

The wire format (:func:`parse_can_buffer`, :func:`serialize_can_cdr`, ...) is how
:mod:`replay.sources` reads and :mod:`replay.drive_writer` writes ``can_msgs/msg/Frame`` in bulk,
without rosbags' generic per-message (de)serializer.

A :class:`CanDecoder` is built from a DBC file (loaded with cantools) and a signal map (TOML, the
contract's format: for each canonical signal the DBC ``message`` and ``signal`` that carry it and
``canonical = decoded * scale + offset``). Both are validated at start: a map naming a message or
signal the DBC lacks is a :class:`CanConfigError` naming the file and the name.

:meth:`CanDecoder.decode` turns a whole :class:`~replay.records.CanBatch` into arrays at once: the
8 data bytes of every frame of a message are read as one 64-bit integer (little-endian for Intel
signals, big-endian for Motorola), and each signal is a shift and a mask of it, sign-extended when
signed, then ``raw * factor + offset`` (the DBC) and ``* scale + offset`` (the map).

Bad data is counted, never silently used (``.stats``):

* frames whose ID the DBC does not define are skipped (``unknown_frames``, per ID in
  ``unknown_ids``);
* a value outside the DBC's ``[min|max]`` range of its signal is dropped (``out_of_range``), so
  the aligner keeps the previous good value and its age grows;
* a frame shorter (``dlc``) than the bytes a signal needs is dropped for that signal (``short``).
"""

from __future__ import annotations

import logging
import struct
import tomllib
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from estimator.observation import CANONICAL_SIGNALS
from replay.errors import CanConfigError
from replay.records import CanBatch

logger = logging.getLogger(__name__)

DATA_DIR = Path(__file__).parent / "data"
DEFAULT_DBC = DATA_DIR / "reference_vehicle.dbc"
DEFAULT_SIGNALS = DATA_DIR / "reference_signals.toml"
#: A value this close outside the DBC range is within it (the DBC range is in decimal; the scaled
#: raw value is binary floating point).
RANGE_TOLERANCE = 1e-9

SignalSeries = tuple[np.ndarray, np.ndarray]  # (t_ns int64, value float64)
CAN_TYPE = "can_msgs/msg/Frame"


@dataclass(frozen=True, slots=True)
class SignalSpec:
    """Where one canonical signal sits in its frame and how to scale it."""

    canonical: str
    message: str
    signal: str
    shift: int  # right shift of the 64-bit frame word (LSB of the signal)
    mask: int  # (1 << length) - 1
    length: int
    big_endian: bool
    signed: bool
    is_float: bool
    factor: float  # DBC
    offset: float  # DBC
    minimum: float | None
    maximum: float | None
    scale: float  # signal map: canonical = decoded * scale + offset
    map_offset: float
    bytes_needed: int  # the frame must carry at least this many data bytes


@dataclass
class CanStats:
    """Counters of what decoding skipped or dropped (see the module docstring)."""

    frames: int = 0
    unknown_frames: int = 0
    unknown_ids: Counter[int] = field(default_factory=Counter)
    out_of_range: Counter[str] = field(default_factory=Counter)
    short: Counter[str] = field(default_factory=Counter)
    decoded: Counter[str] = field(default_factory=Counter)

    def warnings(self, path: object, signals: tuple[str, ...] = ()) -> list[str]:
        """What decoding skipped or dropped, one line each (*signals*: the names mapped)."""
        lines: list[str] = []
        if self.unknown_frames:
            ids = ", ".join(f"0x{i:X}" for i, _ in self.unknown_ids.most_common(8))
            lines.append(f"{path}: {self.unknown_frames} CAN frames with IDs not in the DBC skipped ({ids})")
        for signal, count in sorted(self.out_of_range.items()):
            lines.append(f"{path}: CAN signal {signal}: {count} values outside the DBC range dropped")
        for signal, count in sorted(self.short.items()):
            lines.append(f"{path}: CAN signal {signal}: {count} frames too short to carry it dropped")
        missing = [name for name in signals if self.decoded[name] == 0]
        if self.frames and missing:
            lines.append(f"{path}: no values of CAN signal(s) {', '.join(missing)}; the estimator runs "
                         "without them")
        return lines


def _frame_key(can_id: np.ndarray | int, is_extended: np.ndarray | bool) -> np.ndarray:
    """One uint64 per frame: the ID with bit 32 set for extended frames (11- and 29-bit IDs apart)."""
    return np.asarray(can_id, np.uint64) | (np.asarray(is_extended, np.uint64) << np.uint64(32))


class CanDecoder:
    """Canonical signals from raw frames, for one vehicle (a DBC file and its signal map)."""

    def __init__(self, specs: list[SignalSpec], known_keys: np.ndarray, message_keys: dict[str, int]) -> None:
        self._by_message: dict[int, list[SignalSpec]] = {}
        for spec in specs:
            self._by_message.setdefault(message_keys[spec.message], []).append(spec)
        self._known_keys = np.sort(known_keys)
        self.signals: tuple[str, ...] = tuple(spec.canonical for spec in specs)
        self.stats = CanStats()

    @classmethod
    def from_files(
        cls, dbc_path: str | Path | None = None, signals_path: str | Path | None = None
    ) -> CanDecoder:
        """Load and cross-check a DBC and a signal map (None = the reference vehicle in replay/data/)."""
        import cantools

        dbc = Path(dbc_path) if dbc_path is not None else DEFAULT_DBC
        signals = Path(signals_path) if signals_path is not None else DEFAULT_SIGNALS
        try:
            database = cantools.database.load_file(str(dbc), strict=False)
        except FileNotFoundError as err:
            raise CanConfigError(f"{dbc}: no such DBC file") from err
        except Exception as err:  # cantools raises many parser-specific types
            raise CanConfigError(f"{dbc}: unreadable DBC file: {err}") from err
        if not hasattr(database, "messages"):
            raise CanConfigError(f"{dbc}: not a CAN database")
        table = _load_signal_map(signals)
        specs = [_signal_spec(name, entry, database, dbc, signals) for name, entry in table.items()]
        message_keys = {m.name: int(_frame_key(m.frame_id, m.is_extended_frame)) for m in database.messages}
        known = np.array(list(message_keys.values()), dtype=np.uint64)
        logger.info("CAN decoder: %d signals from %s via %s", len(specs), dbc, signals)
        return cls(specs, known, message_keys)

    def decode(self, batch: CanBatch, stats: CanStats | None = None) -> dict[str, SignalSeries]:
        """Canonical signal -> (t_ns int64, value float64) for the frames of ``batch`` that carry it."""
        if stats is not None:
            self.stats = stats
        keys = _frame_key(batch.can_id, batch.is_extended)
        self.stats.frames += len(keys)
        known = np.isin(keys, self._known_keys)
        if not known.all():
            unknown = batch.can_id[~known]
            self.stats.unknown_frames += len(unknown)
            ids, counts = np.unique(unknown, return_counts=True)
            self.stats.unknown_ids.update(dict(zip(ids.tolist(), counts.tolist(), strict=True)))
        out: dict[str, SignalSeries] = {}
        for key, specs in self._by_message.items():
            rows = np.flatnonzero(keys == key)
            if not len(rows):
                continue
            data = np.ascontiguousarray(batch.data[rows])
            words_le = data.view("<u8")[:, 0]
            words_be = data.view(">u8")[:, 0]
            t_ns = batch.t_ns[rows]
            dlc = batch.dlc[rows]
            for spec in specs:
                series = self._decode_signal(spec, words_be if spec.big_endian else words_le, t_ns, dlc)
                if series is not None:
                    out[spec.canonical] = series
        return out

    def _decode_signal(
        self, spec: SignalSpec, words: np.ndarray, t_ns: np.ndarray, dlc: np.ndarray
    ) -> SignalSeries | None:
        raw = (words >> np.uint64(spec.shift)) & np.uint64(spec.mask)
        if spec.is_float:
            bits = raw.astype(np.uint32 if spec.length == 32 else np.uint64)
            value = bits.view(np.float32 if spec.length == 32 else np.float64).astype(np.float64)
        elif spec.signed:
            signed = raw.astype(np.int64)
            negative = signed >= 1 << (spec.length - 1)  # two's complement sign bit
            value = np.where(negative, signed - (1 << spec.length), signed).astype(np.float64)
        else:
            value = raw.astype(np.float64)
        value = value * spec.factor + spec.offset
        keep = dlc >= spec.bytes_needed
        if not keep.all():
            self.stats.short[spec.canonical] += int((~keep).sum())
        in_range = np.ones(len(value), bool)
        if spec.minimum is not None:
            in_range &= value >= spec.minimum - RANGE_TOLERANCE * max(1.0, abs(spec.minimum))
        if spec.maximum is not None:
            in_range &= value <= spec.maximum + RANGE_TOLERANCE * max(1.0, abs(spec.maximum))
        bad = keep & ~in_range
        if bad.any():
            self.stats.out_of_range[spec.canonical] += int(bad.sum())
        keep &= in_range
        if not keep.any():
            return None
        self.stats.decoded[spec.canonical] += int(keep.sum())
        return t_ns[keep].astype(np.int64), value[keep] * spec.scale + spec.map_offset


# --- the ROS wire format of can_msgs/msg/Frame -------------------------------------------------

#: CDR (little-endian) of a can_msgs/msg/Frame with an empty frame_id: encapsulation header,
#: stamp sec/nanosec, frame_id length 1 + NUL + 3 pad bytes, id, is_rtr, is_extended, is_error, dlc,
#: data[8]. Offsets in CDR are aligned relative to the byte after the 4-byte encapsulation header.
CAN_CDR_EMPTY_ID = np.dtype(
    [
        ("encap", "<u4"),
        ("sec", "<i4"),
        ("nanosec", "<u4"),
        ("frame_id_len", "<u4"),
        ("frame_id", "u1", (4,)),
        ("id", "<u4"),
        ("is_rtr", "u1"),
        ("is_extended", "u1"),
        ("is_error", "u1"),
        ("dlc", "u1"),
        ("data", "u1", (8,)),
    ]
)
_CDR_LE_HEADER = b"\x00\x01\x00\x00"
_CDR_LE_WORD = int(np.frombuffer(_CDR_LE_HEADER, "<u4")[0])


def serialize_can_cdr(
    t_ns: np.ndarray, can_id: np.ndarray, data: np.ndarray, is_extended: np.ndarray, dlc: np.ndarray
) -> np.ndarray:
    """CDR bytes of N frames (empty frame_id) as an (N,) structured array; ``.tobytes()`` per row."""
    n = len(t_ns)
    out = np.zeros(n, dtype=CAN_CDR_EMPTY_ID)
    out["encap"] = np.frombuffer(_CDR_LE_HEADER, "<u4")[0]
    sec, nanosec = np.divmod(np.asarray(t_ns, dtype=np.int64), 1_000_000_000)
    out["sec"] = sec
    out["nanosec"] = nanosec
    out["frame_id_len"] = 1
    out["id"] = can_id
    out["is_extended"] = is_extended
    out["dlc"] = dlc
    out["data"] = data
    return out


#: ROS 1 serialization of can_msgs/Frame: Header(seq u32, stamp secs/nsecs u32, frame_id string)
#: then id, is_rtr, is_extended, is_error, dlc, data[8]; no alignment.
_ROS1_CAN = struct.Struct("<IIII")
_ROS1_CAN_TAIL = struct.Struct("<IBBBB8s")


def serialize_can_ros1(t_ns: int, can_id: int, data: bytes, is_extended: bool, dlc: int) -> bytes:
    sec, nanosec = divmod(t_ns, 1_000_000_000)
    return _ROS1_CAN.pack(0, sec, nanosec, 0) + _ROS1_CAN_TAIL.pack(
        can_id, 0, int(is_extended), 0, dlc, data.ljust(8, b"\0")
    )


def parse_can_frames(raws: list[bytes], log_times: list[int], ros_version: int) -> dict[str, np.ndarray]:
    """Parse N serialized can_msgs/msg/Frame messages at once (see :func:`parse_can_buffer`)."""
    n = len(raws)
    lengths = np.fromiter(map(len, raws), dtype=np.int64, count=n)
    starts = np.zeros(n, dtype=np.int64)
    np.cumsum(lengths[:-1], out=starts[1:])
    buf = np.frombuffer(b"".join(raws), dtype=np.uint8)
    return parse_can_buffer(buf, starts, lengths, np.asarray(log_times, np.int64), ros_version)


def parse_can_buffer(
    buf: np.ndarray, starts: np.ndarray, lengths: np.ndarray, log_times: np.ndarray, ros_version: int
) -> dict[str, np.ndarray]:
    """Parse N serialized can_msgs/msg/Frame messages lying at ``buf[starts[i]:starts[i]+lengths[i]]``.

    Returns arrays ``t_ns`` (header stamp, else log time), ``can_id``, ``is_extended``, ``dlc``,
    ``data`` (N, 8) and ``ok`` (False where the bytes did not have the expected layout; the caller
    deserializes those one by one). The common case (CDR, empty frame_id, 36 bytes) is one gather
    viewed through a structured dtype; otherwise the fields are gathered at per-message offsets
    computed from each frame_id length.
    """
    n = len(starts)
    size = CAN_CDR_EMPTY_ID.itemsize
    if ros_version == 2 and n and (lengths == size).all():
        if starts[-1] - starts[0] == (n - 1) * size:  # contiguous: a view, no copy
            rows = buf[starts[0] : starts[0] + n * size].view(CAN_CDR_EMPTY_ID)
        else:
            rows = buf[starts[:, None] + np.arange(size)].reshape(-1).view(CAN_CDR_EMPTY_ID)
        ok = (rows["encap"] == _CDR_LE_WORD) & (rows["frame_id_len"] == 1)
        if ok.all():
            columns = (
                rows["sec"],
                rows["nanosec"],
                rows["id"],
                rows["is_extended"],
                rows["dlc"],
                rows["data"],
            )
            return _frames_result(*columns, log_times, ok)
    ok = lengths >= 16
    safe = np.where(ok, starts, 0)

    def gather(offsets: np.ndarray, width: int) -> np.ndarray:
        if not len(buf):
            return np.zeros((n, width), np.uint8)
        return buf[np.minimum(offsets[:, None] + np.arange(width), len(buf) - 1)]

    head = gather(safe, 16)
    words = np.ascontiguousarray(head).view("<u4")  # (N, 4): encap|seq, sec, nanosec, frame_id length
    strlen = words[:, 3].astype(np.int64)
    if ros_version == 2:
        ok &= (head[:, 0] == 0) & (head[:, 1] == 1)  # CDR little-endian only; others fall back
        body = safe + 4 + ((12 + strlen + 3) & ~3)
    else:
        body = safe + 16 + strlen
    ok &= body + 16 <= starts + lengths
    fields = gather(np.where(ok, body, 0), 16)
    can_id = np.ascontiguousarray(fields[:, :4]).view("<u4")[:, 0]
    sec = words[:, 1].view("<i4")
    return _frames_result(
        sec, words[:, 2], can_id, fields[:, 5], fields[:, 7], fields[:, 8:16], log_times, ok
    )


def _frames_result(
    sec: np.ndarray,
    nanosec: np.ndarray,
    can_id: np.ndarray,
    is_extended: np.ndarray,
    dlc: np.ndarray,
    data: np.ndarray,
    log_times: np.ndarray,
    ok: np.ndarray,
) -> dict[str, np.ndarray]:
    stamp = sec.astype(np.int64) * 1_000_000_000 + nanosec.astype(np.int64)
    log = np.asarray(log_times, dtype=np.int64)
    return {
        "t_ns": np.where(stamp != 0, stamp, log),
        "can_id": can_id.astype(np.uint32),
        "is_extended": is_extended.astype(bool),
        "dlc": dlc.astype(np.uint8),
        "data": np.ascontiguousarray(data, dtype=np.uint8),
        "ok": ok,
    }


# --- DBC and signal map ------------------------------------------------------------------------


def _load_signal_map(path: Path) -> dict[str, dict[str, object]]:
    try:
        with path.open("rb") as f:
            document = tomllib.load(f)
    except FileNotFoundError as err:
        raise CanConfigError(f"{path}: no such signal map") from err
    except (OSError, tomllib.TOMLDecodeError) as err:
        raise CanConfigError(f"{path}: unreadable signal map: {err}") from err
    table = document.get("signals")
    if not isinstance(table, dict) or not table:
        raise CanConfigError(f"{path}: signal map has no [signals.<name>] tables")
    for name, entry in table.items():
        if name not in CANONICAL_SIGNALS:
            raise CanConfigError(
                f"{path}: unknown canonical signal {name!r} (known: {', '.join(CANONICAL_SIGNALS)})"
            )
        if (
            not isinstance(entry, dict)
            or not isinstance(entry.get("message"), str)
            or not isinstance(entry.get("signal"), str)
        ):
            raise CanConfigError(f"{path}: [signals.{name}] needs string keys 'message' and 'signal'")
        for key in ("scale", "offset"):
            if not isinstance(entry.get(key, 0.0), int | float) or isinstance(entry.get(key), bool):
                raise CanConfigError(
                    f"{path}: [signals.{name}] {key} must be a number, not {entry.get(key)!r}"
                )
    return table


def _signal_spec(
    name: str, entry: dict[str, object], database: object, dbc: Path, signals: Path
) -> SignalSpec:
    message_name, signal_name = str(entry["message"]), str(entry["signal"])
    try:
        message = database.get_message_by_name(message_name)  # type: ignore[attr-defined]
    except KeyError as err:
        raise CanConfigError(
            f"{signals}: [signals.{name}] names message {message_name!r}, which {dbc} does not define"
        ) from err
    try:
        signal = message.get_signal_by_name(signal_name)
    except KeyError as err:
        raise CanConfigError(
            f"{signals}: [signals.{name}] names signal {signal_name!r}, which message {message_name} "
            f"in {dbc} does not have"
        ) from err
    if signal.multiplexer_ids:
        raise CanConfigError(
            f"{signals}: [signals.{name}] {message_name}.{signal_name} is multiplexed (unsupported)"
        )
    big_endian = signal.byte_order == "big_endian"
    if big_endian:
        # DBC Motorola start bit = the MSB in "sawtooth" numbering (byte * 8 + bit, bit 7 = MSB of
        # the byte). In the big-endian 64-bit word, byte 0 is the most significant.
        msb = (7 - signal.start // 8) * 8 + signal.start % 8
        shift = msb - signal.length + 1
        last_bit = 63 - shift  # the LSB, counted from the first byte's MSB as bit 0
    else:
        shift = signal.start
        last_bit = signal.start + signal.length - 1
    if shift < 0 or shift + signal.length > 64:
        raise CanConfigError(f"{dbc}: signal {message_name}.{signal_name} does not fit in 8 bytes")
    return SignalSpec(
        canonical=name,
        message=message_name,
        signal=signal_name,
        shift=shift,
        mask=(1 << signal.length) - 1,
        length=signal.length,
        big_endian=big_endian,
        signed=bool(signal.is_signed),
        is_float=bool(signal.is_float),
        factor=float(signal.scale),
        offset=float(signal.offset),
        minimum=None if signal.minimum is None else float(signal.minimum),
        maximum=None if signal.maximum is None else float(signal.maximum),
        scale=float(entry.get("scale", 1.0)),  # type: ignore[arg-type]
        map_offset=float(entry.get("offset", 0.0)),  # type: ignore[arg-type]
        bytes_needed=last_bit // 8 + 1,
    )
