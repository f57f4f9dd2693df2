"""Two estimators on the same drive: `replay compare` and `replay eval` with two models files.

The second models file is trained in the session on the kinematic training drive
(``rrd_helpers.trained_models``); the first is the shipped one.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from rrd_helpers import read_recording, trained_models

from replay import entities as ep
from replay.cli import build_eval_parser, main
from replay.compare import differs_state, split_sides
from replay.errors import UsageError

os.environ["RERUN_ANALYTICS"] = "0"
REPO = Path(__file__).resolve().parents[1]
SHIPPED = REPO / "estimator" / "data" / "models.npz"
DEMO = REPO / "recordings" / "demo_helsinki.mcap"
SHORT = REPO / "recordings" / "short_city.mcap"
HIGHWAY = REPO / "recordings" / "short_highway.mcap"


def _rerun_verify(path: Path) -> None:
    rerun_cli = shutil.which("rerun", path=str(Path(sys.executable).parent)) or shutil.which("rerun")
    assert rerun_cli
    result = subprocess.run(
        [rerun_cli, "rrd", "verify", str(path)],
        capture_output=True,
        text=True,
        timeout=300,
        env={**os.environ, "RERUN_ANALYTICS": "0"},
    )
    assert result.returncode == 0, result.stderr


def _lane(entity: object, frames: int) -> list[str]:
    """A single state lane's value at every frame (the last logged at or before it; "" before any)."""
    by_frame = {row["frame"]: row["StateChange:state"][0] for row in entity.rows}  # type: ignore[attr-defined]
    values, current = [], ""
    for frame in range(frames):
        current = by_frame.get(frame, current)
        values.append(current)
    return values


def _recording_id(path: Path) -> str:
    from rerun.chunk import RrdReader

    (entry,) = [e for e in RrdReader(path).recordings() if e.kind == "recording"]
    return entry.recording_id


@pytest.mark.slow
def test_two_model_files_on_the_demo_drive_give_one_recording_with_both(
    tmp_path: Path, tmp_path_factory: pytest.TempPathFactory
) -> None:
    other = trained_models(tmp_path_factory)
    out = tmp_path / "demo.compare.rrd"
    code = main(
        [
            "compare",
            str(DEMO),
            "--models",
            str(SHIPPED),
            "--models",
            str(other),
            "--name",
            "shipped",
            "--name",
            "kinematic",
            "-o",
            str(out),
            "-q",
        ]
    )
    assert code == 0 and out.is_file()
    _rerun_verify(out)
    entities = read_recording(out)
    frames = len({row["frame"] for row in entities["/compare/shipped" + ep.loglik_path("Straight")].rows})
    assert frames > 3000
    a = _lane(entities["/compare/shipped" + ep.DSS_ESTIMATE], frames)
    b = _lane(entities["/compare/kinematic" + ep.DSS_ESTIMATE], frames)
    truth = _lane(entities[ep.TRUTH_MANEUVER], frames)
    differs = _lane(entities[ep.COMPARE_DIFFERS], frames)
    assert differs == [
        differs_state(x, y, t, ("shipped", "kinematic")) for x, y, t in zip(a, b, truth, strict=True)
    ]
    assert any(differs), "two different models differ somewhere on a 6-minute drive"
    for name in ("shipped", "kinematic"):
        root = f"/compare/{name}"
        for path in (
            ep.DSS_MARGIN,
            ep.explain_path("speed"),
            ep.posterior_path("Straight"),
            ep.DSS_MEMBERS,
            ep.EVAL_MISMATCH,
            ep.EVAL_SUMMARY,
            ep.PROVENANCE,
        ):
            assert entities[root + path].rows or entities[root + path].static, root + path
    assert entities[ep.COMPARE_SUMMARY].static
    events = [row["TextLog:text"][0] for row in entities[ep.COMPARE_EVENTS].rows]
    assert all(": fixed by kinematic: " in e or ": broken by kinematic: " in e for e in events)
    assert events, "the kinematic models miss or find some of the demo drive's 22 events differently"
    provenance = entities[ep.PROVENANCE].static[0]["TextDocument:text"][0]
    assert "## shipped" in provenance and "## kinematic" in provenance


def test_the_same_models_twice_give_an_empty_difference_lane(tmp_path: Path) -> None:
    copy = tmp_path / "other" / "models.npz"  # the same stem: the sides are named a and b
    copy.parent.mkdir()
    shutil.copy(SHIPPED, copy)
    out = tmp_path / "same.rrd"
    assert (
        main(["compare", str(SHORT), "--models", str(SHIPPED), "--models", str(copy), "-o", str(out), "-q"])
        == 0
    )
    _rerun_verify(out)
    entities = read_recording(out)
    assert not entities[ep.COMPARE_DIFFERS].rows, "no frame where identical estimators differ"
    assert not entities[ep.COMPARE_EVENTS].rows
    assert entities["/compare/a" + ep.DSS_ESTIMATE].rows and entities["/compare/b" + ep.DSS_ESTIMATE].rows


def test_two_plain_runs_with_different_models_have_different_recording_ids(
    tmp_path: Path, tmp_path_factory: pytest.TempPathFactory
) -> None:
    other = trained_models(tmp_path_factory)
    ids = []
    for models in (SHIPPED, other, SHIPPED):
        out = tmp_path / f"run{len(ids)}.rrd"
        assert main([str(SHORT), "--models", str(models), "-o", str(out), "-q"]) == 0
        ids.append(_recording_id(out))
    assert ids[0] != ids[1], "other models, another recording id: the viewer never merges the two runs"
    assert ids[0] == ids[2], "the same inputs and settings, the same id"
    assert ids[0].startswith(f"replay-{SHORT.name}-")
    out = tmp_path / "margin.rrd"
    assert main([str(SHORT), "--set", "dss.switch_margin=3", "-o", str(out), "-q"]) == 0
    assert _recording_id(out) not in ids, "other settings, another recording id"


def test_eval_with_two_model_files_prints_both_and_their_differences(
    tmp_path_factory: pytest.TempPathFactory, capsys: pytest.CaptureFixture[str]
) -> None:
    other = trained_models(tmp_path_factory)
    code = main(
        [
            "eval",
            str(SHORT),
            str(HIGHWAY),
            "--models",
            str(SHIPPED),
            "--models",
            str(other),
            "--name",
            "shipped",
            "--name",
            "kinematic",
            "--json",
            "--workers",
            "1",
        ]
    )
    assert code == 0
    data = json.loads(capsys.readouterr().out)
    a, b = data["estimators"]["shipped"], data["estimators"]["kinematic"]
    single = {}
    for models in (SHIPPED, other):
        assert (
            main(["eval", str(SHORT), str(HIGHWAY), "--models", str(models), "--json", "--workers", "1"]) == 0
        )
        single[models] = json.loads(capsys.readouterr().out)
        del single[models]["per_drive"]  # the comparison has its own per-drive rows
    assert a == single[SHIPPED] and b == single[other], "each side's figures are its plain eval's"
    assert data["difference"]["frame_accuracy"] == pytest.approx(b["frame_accuracy"] - a["frame_accuracy"])
    for m, d in data["difference"]["per_maneuver"].items():
        pa = a["per_maneuver"].get(m, {"f1": 0.0})
        pb = b["per_maneuver"].get(m, {"f1": 0.0})
        assert d["f1"] == pytest.approx(pb["f1"] - pa["f1"], abs=1e-6)
    assert len(data["per_drive"]) == 2
    for row in data["per_drive"]:
        fixed = sum(1 for c in data["events_fixed"] if c["drive"] == row["drive"])
        broken = sum(1 for c in data["events_broken"] if c["drive"] == row["drive"])
        assert row["kinematic"]["events_detected"] - row["shipped"]["events_detected"] == fixed - broken
    assert main(["eval", str(SHORT), "--models", str(SHIPPED), "--models", str(other), "--workers", "1"]) == 0
    text = capsys.readouterr().out
    assert "frame accuracy" in text and "difference" in text and "events fixed by" in text


def _args(*argv: str) -> argparse.Namespace:
    return build_eval_parser().parse_args([str(SHORT), *argv])


def test_sides_take_an_option_once_for_both_or_twice_for_each() -> None:
    sides, names = split_sides(_args("--models", "x/new.npz", "--models", "y/old.npz", "--window", "2"))
    assert names == ["new", "old"]
    assert [s.models for s in sides] == [Path("x/new.npz"), Path("y/old.npz")]
    assert [s.window for s in sides] == [2.0, 2.0]
    sides, names = split_sides(_args("--dss-mode", "reset", "--dss-mode", "carry"))
    assert names == ["reset", "carry"] and [s.dss_mode for s in sides] == ["reset", "carry"]
    sides, names = split_sides(_args("--set", "dss.evidence_scale=0.5", "--set", "b:dss.switch_margin=3"))
    assert names == ["a", "b"]
    assert sides[0].set == [("dss.evidence_scale", 0.5)]
    assert sides[1].set == [("dss.evidence_scale", 0.5), ("dss.switch_margin", 3)]
    sides, names = split_sides(_args("--models", "m.npz"))
    assert len(sides) == 1 and sides[0].models == Path("m.npz")
    with pytest.raises(UsageError, match="replay compare"):
        split_sides(_args("--models", "a.npz", "--models", "b.npz"), max_sides=1)
    with pytest.raises(UsageError, match="more than twice"):
        split_sides(_args("--models", "a", "--models", "b", "--models", "c"))


def test_single_estimator_commands_refuse_two_models(capsys: pytest.CaptureFixture[str]) -> None:
    code = main([str(SHORT), "--models", str(SHIPPED), "--models", str(SHIPPED), "-o", "/nonexistent/x.rrd"])
    assert code == 2
    assert "replay compare" in capsys.readouterr().err


def test_compare_needs_two_sides(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["compare", str(SHORT), "-q"]) == 2
    assert "needs two estimators" in capsys.readouterr().err
