"""``--mcap-out``: the estimate as MCAP topics, for Foxglove, PlotJuggler and other ROS tools.

Beside the recording, one MCAP file (ROS 2 messages, CDR, message definitions embedded, written
with rosbags) on the drive's clock::

    /replay/estimate, /replay/predicted, /replay/truth, /replay/rc    std_msgs/msg/String, per frame
    /replay/loglik/<Maneuver>, /replay/posterior/<Maneuver>          std_msgs/msg/Float64, while a member
    /replay/margin                                                     std_msgs/msg/Float64
    /replay/events                                                     std_msgs/msg/String: grafts,
                                                                       prunes, resets, mismatches

It is a :class:`~replay.sink.Sink`, fed the same blocks as the recording.
"""

from __future__ import annotations

import math
import os
import shutil
import struct
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from replay.sink.views import describe_dss_event, winner_margin

if TYPE_CHECKING:
    from replay.evaluation import DriveEvaluation
    from replay.pipeline import ResultBlock

STRING = "std_msgs/msg/String"
FLOAT64 = "std_msgs/msg/Float64"
_CDR_LE = b"\x00\x01\x00\x00"
_DOUBLE = struct.Struct("<d")
_U32 = struct.Struct("<I")


def cdr_string(text: str) -> bytes:
    """A std_msgs/msg/String in little-endian CDR."""
    data = text.encode() + b"\x00"
    return _CDR_LE + _U32.pack(len(data)) + data


def cdr_float64(value: float) -> bytes:
    """A std_msgs/msg/Float64 in little-endian CDR."""
    return _CDR_LE + _DOUBLE.pack(value)


class McapSink:
    """Writes the estimate's topics to one MCAP file at *path* (complete when :meth:`close` returns)."""

    def __init__(self, path: Path, maneuvers: Sequence[str]) -> None:
        from rosbags.rosbag2 import StoragePlugin, Writer

        from replay.sources import typestore_for

        self.path = Path(path)
        self.maneuvers = tuple(maneuvers)
        self._bag = self.path.with_name(f".{self.path.name}.bag")
        if self._bag.exists():
            shutil.rmtree(self._bag)
        self._writer: Any = Writer(self._bag, version=9, storage_plugin=StoragePlugin.MCAP)
        self._writer.open()
        self._store = typestore_for(2)
        self._connections: dict[str, Any] = {}

    def _write(self, topic: str, msgtype: str, t_ns: int, raw: bytes) -> None:
        connection = self._connections.get(topic)
        if connection is None:
            connection = self._writer.add_connection(topic, msgtype, typestore=self._store)
            self._connections[topic] = connection
        self._writer.write(connection, t_ns, raw)

    def add(self, block: ResultBlock) -> None:
        t_ns = block.observations.t_ns.tolist()
        dss = block.dss
        margin = winner_margin(dss.loglik, dss.estimate, self.maneuvers).tolist()
        loglik, posterior = dss.loglik.tolist(), dss.posterior.tolist()
        truth = block.truth
        for i, t in enumerate(t_ns):
            self._write("/replay/estimate", STRING, t, cdr_string(dss.estimate[i]))
            if dss.predicted_next[i] is not None:
                self._write("/replay/predicted", STRING, t, cdr_string(str(dss.predicted_next[i])))
            if truth is not None:
                self._write("/replay/truth", STRING, t, cdr_string(truth[i]))
            self._write("/replay/rc", STRING, t, cdr_string(block.external.rc[i]))
            for k, m in enumerate(self.maneuvers):
                if math.isfinite(loglik[i][k]):
                    self._write(f"/replay/loglik/{m}", FLOAT64, t, cdr_float64(loglik[i][k]))
                if math.isfinite(posterior[i][k]):
                    self._write(f"/replay/posterior/{m}", FLOAT64, t, cdr_float64(posterior[i][k]))
            if math.isfinite(margin[i]):
                self._write("/replay/margin", FLOAT64, t, cdr_float64(margin[i]))
        for event in block.events:
            self._write("/replay/events", STRING, event.t_ns, cdr_string(describe_dss_event(event)))

    def warn(self, t_ns: int, frame: int, text: str) -> None:
        self._write("/replay/events", STRING, t_ns, cdr_string(f"warning: {text}"))

    def finish(self, evaluation: DriveEvaluation | None, summary: str | None) -> None:
        if evaluation is None:
            return
        for seg in evaluation.segments:
            self._write("/replay/events", STRING, seg.start_ns, cdr_string(f"mismatch: {seg.describe()}"))

    def close(self) -> None:
        writer, self._writer = self._writer, None
        if writer is None:
            return
        writer.close()
        os.replace(self._bag / f"{self._bag.name}.mcap", self.path)
        shutil.rmtree(self._bag)
