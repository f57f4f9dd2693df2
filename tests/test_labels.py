"""Ground-truth labels CSV: reading, validation messages, and truth at frame times."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from replay.errors import LabelsError
from replay.labels import LabelInterval, load_labels, write_labels

T0 = 1_700_000_000_000_000_000


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "drive.labels.csv"
    path.write_text(text)
    return path


def test_truth_at_uses_the_intervals_and_straight_elsewhere(tmp_path: Path) -> None:
    path = _write(
        tmp_path,
        f"start_ns,end_ns,maneuver\n{T0 + 500},{T0 + 900},RightTurn\n\n{T0 + 100},{T0 + 200},Stop\n",
    )
    labels = load_labels(path)
    assert [iv.maneuver for iv in labels.intervals] == ["Stop", "RightTurn"]  # sorted by start
    times = np.array([T0, T0 + 100, T0 + 199, T0 + 200, T0 + 600, T0 + 900, T0 + 5000])
    # half-open intervals: the end instant is already Straight again
    assert labels.truth_at(times) == [
        "Straight",
        "Stop",
        "Stop",
        "Straight",
        "RightTurn",
        "Straight",
        "Straight",
    ]
    assert labels.truth_at([]) == []


def test_write_then_load_round_trips(tmp_path: Path) -> None:
    intervals = [LabelInterval(T0, T0 + 10, "LeftTurn"), LabelInterval(T0 + 20, T0 + 30, "EnterHighway")]
    path = tmp_path / "x.labels.csv"
    write_labels(path, intervals)
    loaded = load_labels(path)
    assert [(iv.start_ns, iv.end_ns, iv.maneuver) for iv in loaded.intervals] == [
        (iv.start_ns, iv.end_ns, iv.maneuver) for iv in intervals
    ]


@pytest.mark.parametrize(
    ("body", "message"),
    [
        ("start,end,maneuver\n", r":1: expected the header"),
        ("start_ns,end_ns,maneuver\n1,2,Continue\n", r":2: unknown maneuver 'Continue'"),
        ("start_ns,end_ns,maneuver\n1,2,Stop\n5,5,Stop\n", r":3: end_ns 5 is not after start_ns 5"),
        ("start_ns,end_ns,maneuver\n1.5,2,Stop\n", r":2: times must be integer nanoseconds"),
        ("start_ns,end_ns,maneuver\n1,2\n", r":2: expected 3 fields"),
        (
            "start_ns,end_ns,maneuver\n1,10,Stop\n5,20,LeftTurn\n",
            r":3: interval 5..20 \(LeftTurn\) overlaps .* line 2",
        ),
    ],
)
def test_bad_rows_name_the_file_and_line(tmp_path: Path, body: str, message: str) -> None:
    path = _write(tmp_path, body)
    with pytest.raises(LabelsError, match=message) as info:
        load_labels(path)
    assert str(path) in str(info.value)


def test_missing_file_is_a_labels_error(tmp_path: Path) -> None:
    with pytest.raises(LabelsError, match="cannot read labels"):
        load_labels(tmp_path / "absent.labels.csv")
