"""Evaluation figures against a hand-made truth/estimate pair worked out by hand."""

from __future__ import annotations

import csv
import json

import pytest

from replay.evaluation import (
    DriveEvaluator,
    MismatchSegment,
    combine,
    evaluate_drive,
    format_table,
    mismatch_segments,
    report,
    summary_markdown,
    write_mismatch_csv,
)
from replay.labels import LabelInterval, labels_from_intervals

T0 = 1_700_000_000_000_000_000
DT = 100_000_000  # 10 Hz frames

S, LT, RT, STOP = "Straight", "LeftTurn", "RightTurn", "Stop"
# frame:    0  1  2  3  4   5   6   7   8   9  10  11  12  13  14    15 16    17    18    19
TRUTH = [S, S, S, S, LT, LT, LT, LT, S, S, RT, RT, RT, RT, S, S, STOP, STOP, STOP, S]
ESTIMATE = [S, S, S, S, S, S, LT, LT, LT, S, S, S, S, S, STOP, S, STOP, STOP, STOP, S]
# LeftTurn is detected late (frame 6, 0.2 s after its start), RightTurn is missed, the Stop at
# frame 14 is a false event, the Stop at 16 is detected at once.
RC = ["Road"] * 6 + ["Intersection"] * 3 + ["Road"] * 3 + ["Intersection"] * 8
BASE = (S, STOP)
MEMBERS = [BASE] * 6 + [(*BASE, LT)] * 3 + [BASE] * 3 + [(*BASE, RT)] * 8
TIMES = [T0 + i * DT for i in range(len(TRUTH))]


def test_figures_match_the_hand_computation() -> None:
    rep = report(evaluate_drive(TIMES, TRUTH, ESTIMATE, rc=RC, members=MEMBERS).counts)
    assert rep["drives"] == 1
    assert rep["frames"] == 20
    assert rep["frame_accuracy"] == pytest.approx(12 / 20)
    pm = rep["per_maneuver"]
    assert list(pm) == [S, STOP, LT, RT]  # vocabulary order
    assert pm[S] == pytest.approx(
        {"precision": 7 / 13, "recall": 7 / 9, "f1": 14 / 22, "support": 9}, abs=1e-6
    )
    assert pm[LT] == pytest.approx({"precision": 2 / 3, "recall": 2 / 4, "f1": 4 / 7, "support": 4}, abs=1e-6)
    assert pm[RT] == {"precision": 0.0, "recall": 0.0, "f1": 0.0, "support": 4}
    assert pm[STOP] == pytest.approx({"precision": 3 / 4, "recall": 1.0, "f1": 6 / 7, "support": 3}, abs=1e-6)
    assert rep["macro_f1"] == pytest.approx((14 / 22 + 4 / 7 + 0 + 6 / 7) / 4, abs=1e-6)
    assert rep["events"] == {"total": 3, "detected": 2, "false": 1, "mean_latency_s": pytest.approx(0.1)}
    assert rep["confusion"] == {
        S: {S: 7, STOP: 1, LT: 1},
        STOP: {STOP: 3},
        LT: {S: 2, LT: 2},
        RT: {S: 4},
    }


def test_labelled_intervals_give_exact_events_and_latency() -> None:
    labels = labels_from_intervals(
        [
            LabelInterval(TIMES[4] - 50_000_000, TIMES[8], LT),  # starts half a frame before frame 4
            LabelInterval(TIMES[10], TIMES[14], RT),
            LabelInterval(TIMES[16], TIMES[19], STOP),
            LabelInterval(TIMES[1] + 10_000_000, TIMES[1] + 60_000_000, "RightLaneChange"),  # no frame in it
        ]
    )
    truth = labels.truth_at(TIMES)
    assert truth == TRUTH
    rep = report(evaluate_drive(TIMES, truth, ESTIMATE, intervals=labels.intervals).counts)
    # 4 labelled events (the lane change between two frames is missed), latency (0.25 + 0) / 2.
    assert rep["events"] == {"total": 4, "detected": 2, "false": 1, "mean_latency_s": pytest.approx(0.125)}


def test_drives_combine_by_adding_counts() -> None:
    one = evaluate_drive(TIMES, TRUTH, ESTIMATE).counts
    perfect = evaluate_drive(TIMES, TRUTH, TRUTH).counts
    rep = report(combine([one, perfect]))
    assert rep["drives"] == 2 and rep["frames"] == 40
    assert rep["frame_accuracy"] == pytest.approx(32 / 40)  # not the mean of 0.6 and 1.0 by luck: 12+20
    assert rep["events"]["total"] == 6 and rep["events"]["detected"] == 5 and rep["events"]["false"] == 1
    # latencies 0.2, 0 (drive one) and 0, 0, 0 (perfect drive)
    assert rep["events"]["mean_latency_s"] == pytest.approx(0.2 / 5)
    assert rep["per_maneuver"][RT]["recall"] == pytest.approx(0.5)


def test_report_has_the_contract_json_shape() -> None:
    rep = report(evaluate_drive(TIMES, TRUTH, ESTIMATE).counts)
    decoded = json.loads(json.dumps(rep))
    assert set(decoded) == {
        "drives",
        "frames",
        "frame_accuracy",
        "macro_f1",
        "per_maneuver",
        "events",
        "confusion",
    }
    assert set(decoded["events"]) == {"total", "detected", "false", "mean_latency_s"}
    for row in decoded["per_maneuver"].values():
        assert set(row) == {"precision", "recall", "f1", "support"}
        assert all(0.0 <= row[k] <= 1.0 for k in ("precision", "recall", "f1"))
    assert sum(n for row in decoded["confusion"].values() for n in row.values()) == decoded["frames"]


def test_no_detection_gives_null_latency() -> None:
    rep = report(evaluate_drive(TIMES[:8], TRUTH[:8], [S] * 8).counts)
    assert rep["events"] == {"total": 1, "detected": 0, "false": 0, "mean_latency_s": None}


def test_mismatch_segments_explain_each_stretch() -> None:
    segments = mismatch_segments(TIMES, TRUTH, ESTIMATE, rc=RC, members=MEMBERS)
    got = [(s.start_frame, s.end_frame, s.truth, s.estimate, s.rc, s.truth_in_dss) for s in segments]
    assert got == [
        (4, 6, LT, S, "Road", False),  # LeftTurn not yet grafted: the paper's failure
        (8, 9, S, LT, "Intersection", True),
        (10, 12, RT, S, "Road", False),  # RC still Road: RightTurn not in the DSS
        (12, 14, RT, S, "Intersection", True),  # grafted, still missed
        (14, 15, S, STOP, "Intersection", True),
    ]
    assert segments[0].start_ns == TIMES[4] and segments[0].end_ns == TIMES[6]
    assert segments[0].members == BASE
    assert "LeftTurn shown as Straight" in segments[0].describe()
    # the frames of all stretches are exactly the mismatched frames
    mismatched = {i for i, (t, e) in enumerate(zip(TRUTH, ESTIMATE, strict=True)) if t != e}
    assert {f for s in segments for f in range(s.start_frame, s.end_frame)} == mismatched


def test_a_stretch_running_to_the_end_closes_one_period_after_the_last_frame() -> None:
    (segment,) = mismatch_segments(TIMES[:3], [S, LT, LT], [S, S, S])
    assert (segment.start_frame, segment.end_frame) == (1, 3)
    assert segment.end_ns == TIMES[2] + DT


def test_mismatch_csv_round_trips(tmp_path) -> None:
    segments = mismatch_segments(TIMES, TRUTH, ESTIMATE, rc=RC, members=MEMBERS)
    path = tmp_path / "mismatch.csv"
    write_mismatch_csv(path, segments, ["d.mcap"] * len(segments))
    with path.open() as handle:
        rows = list(csv.DictReader(handle))
    assert len(rows) == len(segments)
    assert {row["drive"] for row in rows} == {"d.mcap"}
    assert rows[0]["truth"] == LT and rows[0]["estimate"] == S
    assert rows[0]["truth_in_dss"] == "false" and rows[0]["members"] == "Straight;Stop"
    assert int(rows[2]["start_ns"]) == TIMES[10]


def test_frames_out_of_order_are_refused() -> None:
    evaluator = DriveEvaluator()
    evaluator.add(T0, 0, S, S)
    with pytest.raises(ValueError, match="in order"):
        evaluator.add(T0 - 1, 1, S, S)


def test_table_and_summary_show_the_figures() -> None:
    evaluation = evaluate_drive(TIMES, TRUTH, ESTIMATE, rc=RC, members=MEMBERS)
    rep = report(evaluation.counts)
    table = format_table(rep)
    assert "frame accuracy 0.600" in table and "RightTurn" in table
    summary = summary_markdown(rep, evaluation.segments)
    assert "# Evaluation" in summary and "5 stretches" in summary and "**no**" in summary
    assert isinstance(evaluation.segments[0], MismatchSegment)
