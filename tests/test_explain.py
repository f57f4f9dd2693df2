"""The attribution in the replay: per-frame ``/explain/<feature>`` series and a summary per mismatch.

On the bundled drives (shipped models, default settings) the parts logged at ``/explain/*`` sum to
``/dss/margin`` within 1e-6 nats at every frame; on the demo drive every mismatch stretch has a
summary, and each summary's margin is the mean margin computed from the DSS's own
log-likelihoods (independently of the parts).
"""

from __future__ import annotations

import os
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np
import pytest
from rrd_helpers import read_recording

from replay import entities as ep
from replay.cli import build_replay_parser, parse_one_side
from replay.explain import explain_block
from replay.pipeline import DrivePipeline
from replay.run import run_drive
from replay.setup import load_setup, map_source, truth_for
from replay.sink import NullSink
from replay.sources import open_drive

REPO = Path(__file__).resolve().parents[1]
DEMO = REPO / "recordings" / "demo_helsinki.mcap"
SHORT = REPO / "recordings" / "short_city.mcap"
TOL = 1e-6


def _pipeline(drive: Path, *options: str) -> DrivePipeline:
    args = parse_one_side(build_replay_parser(), [str(drive), *options])
    setup = load_setup(args)
    opened = open_drive(drive)
    return DrivePipeline(
        opened, setup, road_map=map_source(None, drive), truth=truth_for(None, drive), explain=True
    )


@pytest.mark.slow
def test_every_mismatch_stretch_of_the_demo_drive_has_a_summary() -> None:
    if not DEMO.is_file():
        pytest.skip("needs the bundled demo drive")
    pipeline = _pipeline(DEMO)
    # the margins of each frame, from the attribution's own log-likelihoods (its recursion keeps
    # tiny state probabilities in log space), checked against the DSS's: equal, except on the few
    # frames where the DSS's linear forward variable let a state underflow (docs/ESTIMATOR.md,
    # "A state lost to underflow")
    truth_margin: dict[int, float] = {}
    compared = differ = 0
    for block in pipeline.blocks():
        column = {m: k for k, m in enumerate(block.dss.maneuvers)}
        assert block.truth is not None and block.explain is not None
        exact, fast = block.explain.loglik, block.dss.loglik
        scored = ~np.isnan(fast)
        slack = TOL + 1e-9 * np.abs(exact[scored])  # rounding of sums of thousands of nats
        compared += int(scored.sum())
        differ += int((np.abs(fast[scored] - exact[scored]) > slack).sum())
        for i, (t, e) in enumerate(zip(block.truth, block.dss.estimate, strict=True)):
            if t != e and t in column and not np.isnan(fast[i, column[t]]):
                frame = int(block.observations.index[i])
                truth_margin[frame] = float(exact[i, column[e]] - exact[i, column[t]])
    assert differ <= 0.01 * compared, (differ, compared)
    pipeline.drive.close()
    pipeline = _pipeline(DEMO)
    run = run_drive(pipeline, NullSink())
    pipeline.drive.close()
    assert run.evaluation is not None and run.evaluation.segments
    for segment in run.evaluation.segments:
        assert segment.explanation, f"no summary for {segment.describe()}"
        assert segment.attribution is not None, segment.describe()
        summary = segment.attribution
        assert summary.winner == segment.estimate
        assert sum(v for _, v in summary.parts) == pytest.approx(summary.margin, abs=TOL)
        if segment.truth_in_dss:
            assert summary.loser == segment.truth
            frames = [f for f in range(segment.start_frame, segment.end_frame) if f in truth_margin]
            assert summary.frames == len(frames)
            assert summary.margin == pytest.approx(np.mean([truth_margin[f] for f in frames]), abs=TOL)
        else:
            assert segment.explanation.startswith(f"{segment.truth} not in the DSS")


@pytest.mark.parametrize("drive", ["short_city.mcap", "short_highway.mcap"])
def test_parts_sum_to_the_margin_at_every_frame(drive: str) -> None:
    pipeline = _pipeline(REPO / "recordings" / drive)
    from replay.sink.views import winner_margin

    frames = 0
    for block in pipeline.blocks():
        explained = explain_block(block)
        assert explained is not None
        margin = winner_margin(block.dss.loglik, block.dss.estimate, block.dss.maneuvers)
        assert np.array_equal(np.isnan(margin), np.isnan(explained.margin_runner))
        ok = ~np.isnan(margin)
        np.testing.assert_allclose(explained.margin_runner[ok], margin[ok], atol=TOL)
        truth_ok = ~np.isnan(explained.margin_truth)
        assert np.all(explained.truth_col[truth_ok] >= 0)
        frames += len(block)
    pipeline.drive.close()
    assert frames > 100


@pytest.mark.slow
def test_the_recording_holds_the_parts_and_the_why_of_each_mismatch(tmp_path: Path) -> None:
    out = tmp_path / "short.rrd"
    env = {**os.environ, "RERUN_ANALYTICS": "0", "PYTHONPATH": str(REPO)}
    result = subprocess.run(
        [sys.executable, "-m", "replay.cli", str(SHORT), "-o", str(out), "-q"],
        capture_output=True,
        text=True,
        timeout=600,
        env=env,
        cwd=REPO,
    )
    assert result.returncode == 0, result.stderr
    entities = read_recording(out)
    margin = {row["frame"]: row["Scalars:scalars"][0] for row in entities[ep.DSS_MARGIN].rows}
    parts: dict[int, float] = defaultdict(float)
    explain_paths = [p for p in entities if p.startswith(ep.EXPLAIN_ROOT + "/")]
    assert ep.explain_path("hidden_state") in explain_paths and ep.explain_path("speed") in explain_paths
    for path in explain_paths:
        for row in entities[path].rows:
            if row["Scalars:scalars"]:
                parts[row["frame"]] += row["Scalars:scalars"][0]
    assert set(parts) == set(margin)
    assert max(abs(parts[f] - margin[f]) for f in margin) < TOL
    texts = [row["TextLog:text"][0] for row in entities[ep.EVAL_MISMATCH].rows if row.get("TextLog:text")]
    assert texts and all(". Why: " in text for text in texts)
    assert entities[ep.TRUTH_MARGIN].rows, "the margin over the truth where the estimate is wrong"


@pytest.mark.slow
def test_the_arbiters_reasons_are_its_log_odds_on_the_demo_drive() -> None:
    """The shipped models' estimates are the arbiter's (estimator/arbiter.py): each mismatch's
    explanation also gives the arbiter's log-odds of the estimate over the compared maneuver, and
    that figure is the mean over the stretch of the log-odds computed from the arbiter's own
    probabilities (the parts printed are its exact decomposition)."""
    import re

    from estimator.vocabulary import MANEUVERS

    if not DEMO.is_file():
        pytest.skip("needs the bundled demo drive")
    pipeline = _pipeline(DEMO)
    arbiter = pipeline.setup.models.arbiter
    assert arbiter is not None, "the shipped models have an arbiter"
    log_proba: dict[int, np.ndarray] = {}
    for block in pipeline.blocks():
        assert block.dss.arbitrated and block.dss.arbiter_inputs is not None
        for frame, row in zip(block.observations.index.tolist(), arbiter.log_proba(block.dss.arbiter_inputs),
                              strict=True):
            log_proba[frame] = row
    pipeline.drive.close()
    pipeline = _pipeline(DEMO)
    run = run_drive(pipeline, NullSink())
    pipeline.drive.close()
    assert run.evaluation is not None
    checked = 0
    for segment in run.evaluation.segments:
        summary = segment.attribution
        if summary is None or summary.winner not in arbiter.classes or summary.loser not in arbiter.classes:
            continue
        found = re.search(r"the arbiter's log-odds of (\w+) over (\w+) ([+-]\d+\.\d)", segment.explanation)
        assert found, segment.explanation
        assert found.group(1, 2) == (summary.winner, summary.loser)
        w, lo = MANEUVERS.index(summary.winner), MANEUVERS.index(summary.loser)
        odds = [log_proba[f][w] - log_proba[f][lo] for f in range(segment.start_frame, segment.end_frame)]
        assert float(found.group(3)) == pytest.approx(np.mean(odds), abs=0.051)
        checked += 1
    assert checked >= 5
