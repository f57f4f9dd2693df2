"""Column buffers the views share: rows gathered block by block, sent with ``send_columns``.

Every buffer keeps the frame index and the time of its rows and sends them on the contract's two
timelines. Arrays handed to Rerun are copies: Arrow keeps numpy's memory (zero-copy) until the
stream has written the chunk, and the buffers are reused.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from importlib.machinery import ModuleSpec
from typing import Any

import numpy as np
import pyarrow as pa
import rerun as rr

from replay import entities as ep

#: Cells of :class:`GappedSeries`: no row, a row with a value, an empty row (a break in the plot).
NO_ROW, VALUE, GAP = 0, 1, 2


class _WithheldPandas:
    """An import finder that says pandas is not installed (for :func:`spare_pandas_import`)."""

    def find_spec(self, name: str, path: object = None, target: object = None) -> ModuleSpec | None:
        if name == "pandas" or name.startswith("pandas."):
            raise ModuleNotFoundError("pandas withheld from pyarrow's first probe", name=name)
        return None


def spare_pandas_import() -> None:
    """Spare a recording's process the 0.3 s import of pandas.

    The first time pyarrow is given a Python list (Rerun does it for every archetype) it imports
    pandas, only to ask whether the list is a pandas object. A recording never holds one, so that
    first probe is answered "no pandas" here (pandas is withheld while it runs). pyarrow still
    imports pandas as soon as something asks for it (``to_pandas``, ``Table.from_pandas``: it
    retries the import then; ``tests/test_sink.py`` pins that). Does nothing once pandas is loaded.
    """
    if "pandas" in sys.modules:
        return
    finder = _WithheldPandas()
    sys.meta_path.insert(0, finder)
    try:
        pa.array([0])  # the probe: pyarrow remembers its answer for the process
    finally:
        sys.meta_path.remove(finder)


def time_columns(frames: np.ndarray, times: np.ndarray) -> list[rr.TimeColumn]:
    """The index columns of rows at *frames* / *times* (ns); timestamps go in as datetime64[ns]
    (plain numbers would be read as seconds)."""
    return [
        rr.TimeColumn(ep.TIMELINE_FRAME, sequence=np.array(frames, dtype=np.int64)),
        rr.TimeColumn(ep.TIMELINE_TIME, timestamp=np.array(times, dtype=np.int64).astype("datetime64[ns]")),
    ]


class Rows:
    """Rows of one entity: frame, time and one payload each (for the columns built at flush)."""

    __slots__ = ("frames", "payloads", "times")

    def __init__(self) -> None:
        self.frames: list[int] = []
        self.times: list[int] = []
        self.payloads: list[Any] = []

    def add(self, frame: int, t_ns: int, payload: Any) -> None:
        self.frames.append(frame)
        self.times.append(t_ns)
        self.payloads.append(payload)

    def __len__(self) -> int:
        return len(self.frames)

    def indexes(self) -> list[rr.TimeColumn]:
        return time_columns(np.asarray(self.frames, np.int64), np.asarray(self.times, np.int64))

    def clear(self) -> None:
        self.frames.clear()
        self.times.clear()
        self.payloads.clear()


class ScalarSeries:
    """A fixed group of scalar entities, one value each per frame; a non-finite value is no row."""

    def __init__(self, paths: Sequence[str]) -> None:
        self.paths = tuple(paths)
        self._frames: list[np.ndarray] = []
        self._times: list[np.ndarray] = []
        self._values: list[np.ndarray] = []

    def add(self, frames: np.ndarray, times: np.ndarray, values: np.ndarray) -> None:
        """*values* (n, P) for the P paths."""
        self._frames.append(frames)
        self._times.append(times)
        self._values.append(np.asarray(values, dtype=np.float64).reshape(len(frames), len(self.paths)))

    def flush(self, stream: rr.RecordingStream) -> None:
        if not self._frames:
            return
        frames, times = np.concatenate(self._frames), np.concatenate(self._times)
        values = np.concatenate(self._values)
        self._frames, self._times, self._values = [], [], []
        every_row: list[rr.TimeColumn] | None = None  # shared by the entities with a row every frame
        finite_all = np.isfinite(values)
        for column, path in enumerate(self.paths):
            finite = finite_all[:, column]
            if not finite.any():
                continue
            if finite.all():
                every_row = every_row or time_columns(frames, times)
                indexes = every_row
            else:
                indexes = time_columns(frames[finite], times[finite])
            stream.send_columns(path, indexes=indexes,
                                columns=rr.Scalars.columns(scalars=values[finite, column]))


class GappedSeries:
    """Scalar entities that exist only at some frames (a metastate while in the DSS).

    A value is NaN where the entity does not exist; the frame after it stops existing gets an
    empty row, which the viewer draws as a break in the line (it treats an empty scalar batch as
    a clear) instead of joining the line across the gap. A member's ``-inf`` (an impossible
    sequence) cannot be drawn: it is an empty row as well.
    """

    def __init__(self, paths: Sequence[str]) -> None:
        self.paths = tuple(paths)
        self._existed = np.zeros(len(self.paths), dtype=bool)
        self._frames: list[np.ndarray] = []
        self._times: list[np.ndarray] = []
        self._values: list[np.ndarray] = []
        self._kinds: list[np.ndarray] = []

    def add(self, frames: np.ndarray, times: np.ndarray, values: np.ndarray) -> None:
        """*values* (n, P): NaN where the entity does not exist at that frame."""
        values = np.asarray(values, dtype=np.float64).reshape(len(frames), len(self.paths))
        exists = ~np.isnan(values)
        before = np.vstack([self._existed[None, :], exists[:-1]])
        kinds = np.where(exists, np.where(np.isfinite(values), VALUE, GAP), np.where(before, GAP, NO_ROW))
        if len(exists):
            self._existed = exists[-1].copy()
        self._frames.append(frames)
        self._times.append(times)
        self._values.append(values)
        self._kinds.append(kinds.astype(np.int8))

    def flush(self, stream: rr.RecordingStream) -> None:
        if not self._frames:
            return
        frames, times = np.concatenate(self._frames), np.concatenate(self._times)
        values, kinds = np.concatenate(self._values), np.concatenate(self._kinds)
        self._frames, self._times, self._values, self._kinds = [], [], [], []
        every_row: list[rr.TimeColumn] | None = None  # shared by the entities with a row every frame
        for column, path in enumerate(self.paths):
            kind = kinds[:, column]
            rows = kind != NO_ROW
            if not rows.any():
                continue
            has_value = kind[rows] == VALUE
            columns = rr.Scalars.columns(scalars=values[kind == VALUE, column])
            if not has_value.all():
                columns = columns.partition(has_value.astype(np.int64))
            if rows.all():
                every_row = every_row or time_columns(frames, times)
                indexes = every_row
            else:
                indexes = time_columns(frames[rows], times[rows])
            stream.send_columns(path, indexes=indexes, columns=columns)


class StateLane:
    """A ``StateChange`` lane: a row only where the value differs from the last one logged
    (*initial*: the value taken as logged before the first row, e.g. "" for a lane that is empty
    until something happens)."""

    def __init__(self, path: str, initial: Any = None) -> None:
        self.path = path
        self._last: Any = initial
        self.rows = Rows()

    def add(self, frames: Sequence[int], times: Sequence[int], values: Sequence[Any]) -> None:
        last = self._last
        for frame, t_ns, value in zip(frames, times, values, strict=True):
            if value != last:
                self.rows.add(frame, t_ns, value)
                last = value
        self._last = last

    def flush(self, stream: rr.RecordingStream, lanes: int = 1) -> None:
        rows = self.rows
        if not len(rows):
            return
        if lanes == 1:
            columns = rr.StateChange.columns(state=list(rows.payloads))
        else:  # one lane per position of a tuple (the DSS members)
            flat = [lane for row in rows.payloads for lane in row]
            columns = rr.StateChange.columns(state=flat).partition([lanes] * len(rows.payloads))
        stream.send_columns(self.path, indexes=rows.indexes(), columns=columns)
        rows.clear()
