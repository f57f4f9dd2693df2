"""The Rerun sink: drive it with synthetic frames into a real .rrd, read the file back, check the contract."""

from __future__ import annotations

import io
import math
import os
import shutil
import subprocess
import sys
import uuid
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import rerun as rr
from blocks import Script, result_blocks
from conftest import T0_NS
from PIL import Image as PilImage
from rerun.chunk import RrdReader
from rrd_helpers import Entity, read_recording

from estimator.dss import DssEvent
from estimator.vocabulary import MANEUVERS
from geo.osm_map import Bounds, Intersection, RoadMap, Way
from geo.rcs import RcDecision
from replay import entities as ep
from replay.blueprint import default_blueprint
from replay.evaluation import evaluate_drive, report, summary_markdown
from replay.records import CameraImage, GpsFix
from replay.sink import NullSink, RerunSink, Sink

N_FRAMES = 250
FLUSH_EVERY = 100
BLOCK_FRAMES = 30  # blocks and flushes deliberately out of step
DT_NS = 100_000_000
BASE = ("Straight", "Stop")


def members_at(i: int) -> tuple[str, ...]:
    """LeftTurn is grafted for frames 80..159, RightTurn from 200 to the end (across flush blocks)."""
    members = list(BASE)
    if 80 <= i < 160:
        members.append("LeftTurn")
    if i >= 200:
        members.append("RightTurn")
    return tuple(m for m in MANEUVERS if m in members)


def estimate_at(i: int) -> str:
    return "LeftTurn" if 100 <= i < 130 else "RightTurn" if 210 <= i < 230 else "Straight"


def truth_at(i: int) -> str:
    return "LeftTurn" if 95 <= i < 130 else "RightTurn" if 205 <= i < 235 else "Straight"


def rc_at(i: int) -> str:
    return "Intersection" if 80 <= i < 160 or i >= 200 else "Road"


def basis_at(i: int) -> RcDecision:
    return RcDecision(rc_at(i), 7, 50.0 - (i % 50), 3, "primary", "", False)


def fix_at(i: int) -> GpsFix | None:
    if i % 5 == 0:  # every fifth frame without a fix
        return None
    return GpsFix(T0_NS + i * DT_NS, "/gps", 42.36 + i * 1e-5 + 1e-6, -71.09 + i * 2e-6, 0.0, 0, None)


def signal_at(i: int, name: str) -> float:
    return 0.5 if name == "yaw_rate" else float("nan")


def _jpeg() -> bytes:
    buffer = io.BytesIO()
    PilImage.new("RGB", (8, 6), (200, 30, 30)).save(buffer, format="JPEG")
    return buffer.getvalue()


def small_map() -> RoadMap:
    ways = (
        Way(1, "motorway", 3, "I-90", "", True, np.array([42.36, 42.37]), np.array([-71.1, -71.0]),
            np.array([1, 2])),
        Way(2, "residential", None, "Elm", "", False, np.array([42.36, 42.36, 42.361]),
            np.array([-71.09, -71.08, -71.08]), np.array([3, 4, 5])),
    )
    inter = (Intersection(4, 42.36, -71.08, "urban", (2,), 3, ("residential",), ("Elm",)),)
    return RoadMap(Path("test.osm"), ways, inter, Bounds(42.36, -71.1, 42.37, -71.0))


def script(rng: np.random.Generator) -> Script:
    raw = bytes(rng.integers(0, 255, size=6 * 16, dtype=np.uint8))  # 4x6 rgb8, rows padded to 16
    t10, t11 = T0_NS + 10 * DT_NS, T0_NS + 11 * DT_NS
    images = {
        10: [CameraImage(t10, "/camera/front/image/compressed", "front", _jpeg(), "jpeg"),
             CameraImage(t10, "/camera/front/image_raw", "front", raw, "rgb8", 4, 6, 16)],
        # cut short: fewer bytes than step x height, skipped and counted
        11: [CameraImage(t11, "/camera/front/image_raw", "front", raw[:40], "rgb8", 4, 6, 16)],
    }
    loglik = {(i, m): float(-10.0 * rng.random() - i) for i in range(N_FRAMES) for m in MANEUVERS}
    events = [
        DssEvent(T0_NS + 80 * DT_NS, 80, "graft", "LeftTurn", {"rc": "Road"}, {"rc": "Intersection"}, 2, 3),
        DssEvent(T0_NS + 160 * DT_NS, 160, "prune", "LeftTurn", {"rc": "Intersection"}, {"rc": "Road"}, 3, 2),
    ]
    return Script(
        N_FRAMES, T0_NS, DT_NS, MANEUVERS, members_at, estimate_at=estimate_at,
        loglik_at=lambda i, m: loglik[(i, m)], truth_at=truth_at, rc_at=rc_at, signal_at=signal_at,
        track_from=3, fix_at=fix_at, images_at=lambda i: images.get(i, []),
        feature_names=("speed_norm",), feature_at=lambda i, f: 0.1 * i, basis_at=basis_at,
        events=events, road_map=small_map(),
    )


def write_recording(path: Path, rng: np.random.Generator) -> RerunSink:
    stream = rr.RecordingStream("replay_test", recording_id=uuid.uuid4())
    stream.save(path)
    stream.send_blueprint(default_blueprint(MANEUVERS, ["front"], have_truth=True))
    sink = RerunSink(stream, maneuvers=MANEUVERS, feature_names=("speed_norm",),
                     flush_every_frames=FLUSH_EVERY, provenance_markdown="# Provenance\n\ntest")
    for block in result_blocks(script(rng), BLOCK_FRAMES):
        sink.add(block)
    sink.warn(T0_NS, 0, "camera rear: no messages")
    times = [T0_NS + i * DT_NS for i in range(N_FRAMES)]
    evaluation = evaluate_drive(
        times,
        [truth_at(i) for i in range(N_FRAMES)],
        [estimate_at(i) for i in range(N_FRAMES)],
        rc=[rc_at(i) for i in range(N_FRAMES)],
        members=[members_at(i) for i in range(N_FRAMES)],
    )
    sink.finish(evaluation, summary_markdown(report(evaluation.counts), evaluation.segments))
    for warning in sink.warnings("drive.mcap"):
        sink.warn(T0_NS, 0, warning)
    sink.close()
    stream.flush()
    stream.disconnect()
    return sink


@pytest.fixture(scope="module")
def recording(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, Entity]]:
    path = tmp_path_factory.mktemp("sink") / "drive.rrd"
    write_recording(path, np.random.default_rng(20261212))
    return path, read_recording(path)


def test_rerun_verifies_the_file(recording: tuple[Path, dict[str, Entity]]) -> None:
    path, _ = recording
    rerun_cli = shutil.which("rerun", path=str(Path(sys.executable).parent)) or shutil.which("rerun")
    assert rerun_cli, "the rerun CLI ships with rerun-sdk"
    result = subprocess.run(
        [rerun_cli, "rrd", "verify", str(path)], capture_output=True, text=True, timeout=60
    )
    assert result.returncode == 0, result.stderr
    assert RrdReader(path).blueprints(), "the default blueprint travels with the recording"


def test_every_contract_path_is_there(recording: tuple[Path, dict[str, Entity]]) -> None:
    _, entities = recording
    ever_members = ("Straight", "Stop", "LeftTurn", "RightTurn")
    for path in ep.contract_paths(ever_members, have_truth=True):
        assert entities[path].rows or entities[path].static, f"{path} missing"
    for path in (
        ep.css_path("speed"),
        "/css/can/yaw_rate",
        ep.feature_path("speed_norm"),
        ep.camera_path("front"),
        ep.RCS_BASIS,
        ep.RCS_INTERSECTION_DISTANCE,
    ):
        assert entities[path].rows, f"{path} missing"
    assert entities[ep.MAP_ROADS].static and not entities[ep.MAP_ROADS].rows  # the map is static
    assert any(p.startswith(ep.VEHICLE_TRAIL + "/") and e.static for p, e in entities.items())
    assert not any(p.startswith("/") and "log_time" in row for p, e in entities.items() for row in e.rows)


def test_one_row_per_frame_on_both_timelines(recording: tuple[Path, dict[str, Entity]]) -> None:
    _, entities = recording
    speed = entities[ep.css_path("speed")].rows
    assert [row["frame"] for row in speed] == list(range(N_FRAMES))
    times = [row["time"].value for row in speed]  # pandas Timestamps -> ns
    assert times == [T0_NS + i * DT_NS for i in range(N_FRAMES)]
    track = entities[ep.VEHICLE_TRACK].rows
    assert [row["frame"] for row in track] == list(range(3, N_FRAMES))
    assert entities[ep.MAP_ROADS].static and entities[ep.MAP_INTERSECTIONS].static
    assert len(entities[ep.VEHICLE_GPS].rows) == N_FRAMES - N_FRAMES // 5


def test_loglik_only_while_a_member(recording: tuple[Path, dict[str, Entity]]) -> None:
    _, entities = recording
    for maneuver in MANEUVERS:
        rows = entities[ep.loglik_path(maneuver)].rows
        values = {r["frame"] for r in rows if r["Scalars:scalars"]}
        breaks = {r["frame"] for r in rows if not r["Scalars:scalars"]}
        assert all(math.isfinite(v) for r in rows for v in r["Scalars:scalars"])
        member_frames = {i for i in range(N_FRAMES) if maneuver in members_at(i)}
        assert values == member_frames, maneuver
        # an empty row (a clear: the viewer splits the line) at the first frame after each membership
        assert breaks == {i for i in range(1, N_FRAMES) if i not in member_frames and i - 1 in member_frames}
    assert {r["frame"] for r in entities[ep.loglik_path("LeftTurn")].rows} == set(range(80, 161))


def _latest_at(rows: list[dict[str, Any]], column: str) -> list[Any]:
    """The value of *column* at every frame, as the viewer shows it (last logged at or before)."""
    values, current, by_frame = [], None, {row["frame"]: row[column] for row in rows}
    for i in range(N_FRAMES):
        current = by_frame.get(i, current)
        values.append(current)
    return values


def test_state_lanes_reproduce_the_frames(recording: tuple[Path, dict[str, Entity]]) -> None:
    _, entities = recording
    estimate = entities[ep.DSS_ESTIMATE].rows
    assert len(estimate) == 5  # logged on change only: S, LT, S, RT, S
    shown = _latest_at(estimate, "StateChange:state")
    assert [v[0] for v in shown] == [estimate_at(i) for i in range(N_FRAMES)]
    truth = _latest_at(entities[ep.TRUTH_MANEUVER].rows, "StateChange:state")
    assert [v[0] for v in truth] == [truth_at(i) for i in range(N_FRAMES)]
    lanes = _latest_at(entities[ep.DSS_MEMBERS].rows, "StateChange:state")
    assert all(len(row) == len(MANEUVERS) for row in lanes)
    assert [tuple(m for m in row if m) for row in lanes] == [members_at(i) for i in range(N_FRAMES)]
    rc = _latest_at(entities[ep.RCS_STATE].rows, "StateChange:state")
    assert [v[0] for v in rc] == [rc_at(i) for i in range(N_FRAMES)]
    assert entities[ep.DSS_ESTIMATE].static, "the lane colours are logged statically"


def test_events_mismatches_and_summary(recording: tuple[Path, dict[str, Entity]]) -> None:
    _, entities = recording
    events = entities[ep.DSS_EVENTS].rows
    texts = {row["frame"]: row["TextLog:text"][0] for row in events}
    assert texts[80].startswith("graft LeftTurn: Road → Intersection, DSS 2 → 3")
    assert texts[160].startswith("prune LeftTurn")
    assert any(row["TextLog:level"] == ["WARN"] for row in events)
    basis = entities[ep.RCS_BASIS].rows
    assert [row["frame"] for row in basis] == [0, 80, 160, 200]  # one entry per RC change
    assert "intersection 7" in basis[1]["TextLog:text"][0]
    mismatch_text = [r for r in entities[ep.EVAL_MISMATCH].rows if r.get("TextLog:text")]
    assert [r["frame"] for r in mismatch_text] == [95, 205, 230]
    assert "LeftTurn shown as Straight" in mismatch_text[0]["TextLog:text"][0]
    summary = entities[ep.EVAL_SUMMARY].static[0]["TextDocument:text"][0]
    assert "# Evaluation" in summary


def test_unshowable_raw_image_is_counted_not_fatal(recording: tuple[Path, dict[str, Entity]]) -> None:
    _, entities = recording
    events = [row["TextLog:text"][0] for row in entities[ep.DSS_EVENTS].rows]
    assert any("camera front: 1 image(s) not shown: data shorter than step x height" in e for e in events)
    assert [row["frame"] for row in entities[ep.camera_path("front")].rows] == [10, 10]


def test_posterior_margin_and_provenance(recording: tuple[Path, dict[str, Entity]]) -> None:
    _, entities = recording
    for maneuver in ("Straight", "LeftTurn"):
        rows = entities[ep.posterior_path(maneuver)].rows
        member_frames = {i for i in range(N_FRAMES) if maneuver in members_at(i)}
        assert {r["frame"] for r in rows if r["Scalars:scalars"]} == member_frames
        assert all(0.0 <= v <= 1.0 for r in rows for v in r["Scalars:scalars"])
    margin = {r["frame"]: r["Scalars:scalars"][0] for r in entities[ep.DSS_MARGIN].rows}
    assert len(margin) == N_FRAMES  # every frame has at least two members here
    assert entities[ep.PROVENANCE].static[0]["TextDocument:text"][0].startswith("# Provenance")


def test_null_sink_is_the_protocol(rng: np.random.Generator) -> None:
    sink: Sink = NullSink()
    for block in result_blocks(script(rng), 40):
        sink.add(block)
    sink.warn(T0_NS, 0, "x")
    sink.finish(None, None)
    sink.close()
    assert isinstance(sink, NullSink) and sink.frames == N_FRAMES
    public = {n for n in dir(Sink) if not n.startswith("_")}
    assert public <= {n for n in dir(NullSink) if not n.startswith("_")}
    assert public <= {n for n in dir(RerunSink) if not n.startswith("_")}


def test_a_recording_spares_the_pandas_import_and_pandas_still_works_after(tmp_path: Path) -> None:
    """``replay DRIVE`` never imports pandas (0.3 s of start-up): pyarrow's first probe for pandas
    objects is answered "no pandas" (replay.sink.columns.spare_pandas_import). A pyarrow that did not
    import pandas later, when a table is converted, would break the tables: this pins that it does."""
    out = tmp_path / "short_city.rrd"
    drive = Path(__file__).resolve().parents[1] / "recordings" / "short_city.mcap"
    script = f"""
import sys
from replay.cli import main
main([{str(drive)!r}, "-o", {str(out)!r}, "-q"])
assert "pandas" not in sys.modules, "the replay imported pandas"
import pandas as pd
import pyarrow as pa
frame = pa.table({{"speed": [1.5, 2.5], "maneuver": ["Stop", "Straight"]}}).to_pandas()
assert list(frame["maneuver"]) == ["Stop", "Straight"]
back = pa.Table.from_pandas(pd.DataFrame({{"c": pd.Categorical(["a", "b"])}}))
assert str(back.schema.field("c").type).startswith("dictionary"), back.schema
series = pa.array(pd.Series([1, None], dtype="Int64"))  # an extension array: pandas-aware again
assert series.null_count == 1 and str(series.type) == "int64", series.type
"""
    env = {**os.environ, "RERUN_ANALYTICS": "0"}
    subprocess.run([sys.executable, "-c", script], check=True, env=env, timeout=120)
    assert out.stat().st_size > 10_000
