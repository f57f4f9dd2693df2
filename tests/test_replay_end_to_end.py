"""Issue 6's end-to-end test: `replay DRIVE` writes a recording that tells the whole story.

The bundled demo drive (``recordings/demo_helsinki.mcap`` on the shipped models) is replayed with
no other argument than ``-o``, exactly as a user would; the same checks also run on a generated
drive laid over the bundled Helsinki map with models trained in the session, so the chain is
tested even before the bundled files exist. Read back, the recording must hold:

* every entity path of the contract (``replay.entities.contract_paths``);
* a log-likelihood series for every metastate of every DSS the drive passes through, logged
  exactly while it is a member, and members that are the DSS configuration's set for the RC/ECS/TCS
  state of each frame;
* at every change of the RC state that changes the DSS, graft and prune entries in ``/dss/events``
  at the same frame, naming exactly the metastates that entered and left;
* as many frames as the drive's duration times the frame rate (within one).

``replay eval --json`` on the bundled test drives prints the contract's JSON shape.
"""

from __future__ import annotations

import itertools
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest
from rrd_helpers import (
    Entity,
    assert_contract_report,
    read_recording,
    short_route,
    straight,
    trained_models,
    write_labelled_drive,
)

from estimator.dss_config import DssConfiguration
from estimator.models import MetastateModels
from estimator.vocabulary import STRAIGHT
from replay import entities as ep
from replay.sources import camera_name, open_drive

os.environ["RERUN_ANALYTICS"] = "0"

REPO = Path(__file__).resolve().parents[1]
RECORDINGS = REPO / "recordings"
DEMO_DRIVE = RECORDINGS / "demo_helsinki.mcap"
SHIPPED_MODELS = REPO / "estimator" / "data" / "models.npz"
HELSINKI_MAP = RECORDINGS / "helsinki_centre.osm.pbf"
RATE_HZ = 10.0
EVENT_LINE = re.compile(r"^(graft|prune) (\w+): (\S+) → (\S+), DSS (\d+) → (\d+)")


@dataclass(frozen=True)
class Replayed:
    """A drive replayed into a recording, and what the test needs to judge the recording."""

    drive: Path
    rrd: Path
    entities: dict[str, Entity]
    models: MetastateModels
    duration_s: float
    cameras: tuple[str, ...]
    have_truth: bool
    wall_s: float


def _replay(drive: Path, out: Path, *extra: str) -> float:
    """``replay DRIVE -o OUT -q [extra]`` in a real process; returns its wall time."""
    env = {**os.environ, "RERUN_ANALYTICS": "0", "PYTHONPATH": str(REPO)}
    started = time.perf_counter()
    result = subprocess.run([sys.executable, "-m", "replay.cli", str(drive), "-o", str(out), "-q", *extra],
                            capture_output=True, text=True, timeout=900, env=env, cwd=REPO)
    wall = time.perf_counter() - started
    assert result.returncode == 0, result.stderr
    return wall


def _replayed(drive: Path, rrd: Path, models_path: Path, wall_s: float) -> Replayed:
    with open_drive(drive) as opened:
        duration_s = (opened.end_ns - opened.start_ns) / 1e9
        cameras = tuple(camera_name(topic) for topic in opened.streams.get("camera", []))
    return Replayed(
        drive=drive,
        rrd=rrd,
        entities=read_recording(rrd),
        models=MetastateModels.load(models_path),
        duration_s=duration_s,
        cameras=cameras,
        have_truth=drive.with_name(f"{drive.stem}.labels.csv").is_file(),
        wall_s=wall_s,
    )


@pytest.fixture(scope="module", params=["demo", "generated"])
def replayed(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> Iterator[Replayed]:
    out_dir = tmp_path_factory.mktemp(f"e2e_{request.param}")
    if request.param == "demo":
        if not DEMO_DRIVE.is_file() or not SHIPPED_MODELS.is_file():
            pytest.skip(f"needs the bundled {DEMO_DRIVE.name} and the shipped {SHIPPED_MODELS.name} "
                        "(made by `replay simulate --recordings` and `replay train`)")
        rrd = out_dir / "demo_helsinki.rrd"
        wall = _replay(DEMO_DRIVE, rrd)  # the bundled map and models, found by default
        print(f"\nreplay {DEMO_DRIVE.name}: {wall:.1f} s wall")
        yield _replayed(DEMO_DRIVE, rrd, SHIPPED_MODELS, wall)
        return
    # A generated drive in the bundled map's area, the map beside it as a user would put it.
    models = trained_models(tmp_path_factory)
    drive = write_labelled_drive(out_dir / "helsinki_loop.mcap", [*short_route(), straight(4.0)], seed=11)
    os.symlink(HELSINKI_MAP, out_dir / HELSINKI_MAP.name)
    rrd = out_dir / "helsinki_loop.rrd"
    wall = _replay(drive, rrd, "--models", str(models))
    yield _replayed(drive, rrd, models, wall)


# --- reading the state lanes back, frame by frame --------------------------------------------------


def frame_count(rec: Replayed) -> int:
    """Frames of the recording: Straight is in every DSS, so its log-likelihood has one row a frame."""
    return len({row["frame"] for row in rec.entities[ep.loglik_path(STRAIGHT)].rows})


def lane(rec: Replayed, path: str, column: str = "StateChange:state") -> list[Any]:
    """The value of a state lane at every frame as the viewer shows it: the last logged at or before."""
    by_frame = {row["frame"]: row[column] for row in rec.entities[path].rows}
    assert 0 in by_frame, f"{path}: no state at frame 0"
    values, current = [], None
    for frame in range(frame_count(rec)):
        current = by_frame.get(frame, current)
        values.append(current)
    return values


def members_per_frame(rec: Replayed) -> list[frozenset[str]]:
    # /dss/members is one lane per metastate: the maneuver's name while a member, "" otherwise
    return [frozenset(name for name in row if name) for row in lane(rec, ep.DSS_MEMBERS)]


def single_lane(rec: Replayed, path: str) -> list[str]:
    return [row[0] for row in lane(rec, path)]


def rc_changes(rec: Replayed) -> list[tuple[int, str, str]]:
    """(frame, RC before, RC after) of every change of the RC state."""
    rc = single_lane(rec, ep.RCS_STATE)
    return [(f, rc[f - 1], rc[f]) for f in range(1, len(rc)) if rc[f] != rc[f - 1]]


# --- the tests --------------------------------------------------------------------------------------


@pytest.mark.slow
def test_rerun_verifies_the_recording(replayed: Replayed) -> None:
    rerun_cli = shutil.which("rerun", path=str(Path(sys.executable).parent)) or shutil.which("rerun")
    assert rerun_cli, "the rerun CLI ships with rerun-sdk"
    result = subprocess.run([rerun_cli, "rrd", "verify", str(replayed.rrd)], capture_output=True, text=True,
                            timeout=300, env={**os.environ, "RERUN_ANALYTICS": "0"})
    assert result.returncode == 0, result.stderr


@pytest.mark.slow
def test_every_contract_path_is_there(replayed: Replayed) -> None:
    ever_members = sorted(set().union(*members_per_frame(replayed)))
    expected = [
        *ep.contract_paths(tuple(ever_members), have_truth=replayed.have_truth),
        *(ep.camera_path(camera) for camera in replayed.cameras),
        ep.css_path("speed"),
    ]
    missing = [p for p in expected if not (replayed.entities[p].rows or replayed.entities[p].static)]
    assert not missing, f"entity paths missing from {replayed.rrd.name}: {missing}"
    assert any(p.startswith(ep.CSS_FEATURES_ROOT + "/") for p in replayed.entities), "no HMM features logged"
    assert replayed.entities[ep.MAP_ROADS].static, "the map is logged statically"


@pytest.mark.slow
def test_as_many_frames_as_the_drive_lasts(replayed: Replayed) -> None:
    frames = frame_count(replayed)
    assert abs(frames - replayed.duration_s * RATE_HZ) <= 1, (
        f"{frames} frames for {replayed.duration_s:.3f} s of drive at {RATE_HZ:g} Hz"
    )
    speed_frames = sorted(row["frame"] for row in replayed.entities[ep.feature_path("speed")].rows)
    assert speed_frames == list(range(frames)), "one feature row per frame, frames 0..N-1"


@pytest.mark.slow
def test_loglik_series_for_every_member_of_every_dss(replayed: Replayed) -> None:
    members = members_per_frame(replayed)
    dsses = set(members)
    assert len(dsses) >= 2, "the drive should pass through more than one DSS configuration"
    for maneuver in sorted(set().union(*dsses)):
        rows = replayed.entities[ep.loglik_path(maneuver)].rows
        valued = {r["frame"] for r in rows if r["Scalars:scalars"]}
        member_frames = {f for f, m in enumerate(members) if maneuver in m}
        assert valued == member_frames, f"{maneuver}: log-likelihood not logged exactly while a member"
        assert all(math.isfinite(v) for r in rows for v in r["Scalars:scalars"]), maneuver


@pytest.mark.slow
def test_the_arbiter_probabilities_are_there_while_a_member_and_sum_to_one(replayed: Replayed) -> None:
    """Both models have an arbiter (replay train fits one): ``/dss/arbiter/<Maneuver>`` is logged
    exactly while the maneuver is a member, and the members' values sum to 1 at every frame."""
    members = members_per_frame(replayed)
    total = [0.0] * len(members)
    for maneuver in sorted(set().union(*members)):
        rows = replayed.entities[ep.arbiter_path(maneuver)].rows
        valued = {r["frame"]: r["Scalars:scalars"][0] for r in rows if r["Scalars:scalars"]}
        assert set(valued) == {f for f, m in enumerate(members) if maneuver in m}, maneuver
        for frame, value in valued.items():
            total[frame] += value
    assert all(abs(t - 1.0) < 1e-6 for t in total)


@pytest.mark.slow
def test_members_follow_the_dss_configuration(replayed: Replayed) -> None:
    """Each frame's DSS is the configuration's set for that frame's RC, ECS and TCS."""
    config = DssConfiguration.load()
    trained = set(replayed.models.maneuvers)
    rc, ecs, tcs = (single_lane(replayed, p) for p in (ep.RCS_STATE, ep.ECS_STATE, ep.TCS_STATE))
    for frame, members in enumerate(members_per_frame(replayed)):
        expected = (set(config.members_for(rc[frame], ecs[frame], tcs[frame])) & trained) | {STRAIGHT}
        assert members == expected, f"frame {frame}: DSS {sorted(members)} for {rc[frame]}/{ecs[frame]}"


@pytest.mark.slow
def test_grafts_and_prunes_at_the_rc_changes(replayed: Replayed) -> None:
    members = members_per_frame(replayed)
    events: dict[int, list[re.Match[str]]] = {}
    for row in replayed.entities[ep.DSS_EVENTS].rows:
        match = EVENT_LINE.match(row["TextLog:text"][0])
        if match:
            events.setdefault(row["frame"], []).append(match)
    changes = [(f, old, new) for f, old, new in rc_changes(replayed) if members[f] != members[f - 1]]
    assert changes, "the drive should change its DSS at some RC change"
    for frame, before, after in changes:
        logged = events.get(frame, [])
        grafted = {m.group(2) for m in logged if m.group(1) == "graft"}
        pruned = {m.group(2) for m in logged if m.group(1) == "prune"}
        assert grafted == members[frame] - members[frame - 1], f"grafts at frame {frame} ({before} → {after})"
        assert pruned == members[frame - 1] - members[frame], f"prunes at frame {frame} ({before} → {after})"
        assert all(m.group(3).startswith(before) and m.group(4).startswith(after) for m in logged), frame
        # one metastate per event: the sizes step by one from the old DSS to the new
        sizes = [int(logged[0].group(5))] + [int(m.group(6)) for m in logged]
        assert sizes[0] == len(members[frame - 1]) and sizes[-1] == len(members[frame]), frame
        assert all(abs(b - a) == 1 for a, b in itertools.pairwise(sizes)), (frame, sizes)
    rc_frames = {f for f, _, _ in rc_changes(replayed)}
    assert set(events) <= rc_frames | _external_change_frames(replayed), "a graft or prune without a change"


@pytest.mark.slow
def test_reset_mode_resets_at_every_reconfiguration(tmp_path_factory: pytest.TempPathFactory) -> None:
    """The paper's mode: after the grafts and prunes of a frame, one reset of the DSS's history."""
    out_dir = tmp_path_factory.mktemp("e2e_reset")
    drive = write_labelled_drive(out_dir / "loop.mcap", short_route(), seed=12)
    os.symlink(HELSINKI_MAP, out_dir / HELSINKI_MAP.name)
    rrd = out_dir / "loop.rrd"
    _replay(drive, rrd, "--models", str(trained_models(tmp_path_factory)), "--dss-mode", "reset")
    kinds: dict[int, list[str]] = {}
    for row in read_recording(rrd)[ep.DSS_EVENTS].rows:
        kind = row["TextLog:text"][0].split(" ", 1)[0]
        if kind in ("graft", "prune", "reset"):
            kinds.setdefault(row["frame"], []).append(kind)
    assert kinds, "the drive should reconfigure its DSS"
    for frame, sequence in kinds.items():
        assert sequence[-1] == "reset" and sequence.count("reset") == 1, (frame, sequence)
        assert len(sequence) >= 2, f"a reset without a graft or prune at frame {frame}"


def _external_change_frames(rec: Replayed) -> set[int]:
    frames: set[int] = set()
    for path in (ep.ECS_STATE, ep.TCS_STATE):
        values = single_lane(rec, path)
        frames |= {f for f in range(1, len(values)) if values[f] != values[f - 1]}
    return frames


# --- replay eval --json on the bundled test drives --------------------------------------------------


def bundled_test_drives() -> list[Path]:
    return sorted(p for p in RECORDINGS.glob("short_*.mcap") if p.with_name(f"{p.stem}.labels.csv").is_file())


@pytest.mark.slow
def test_eval_json_on_a_bundled_test_drive(capsys: pytest.CaptureFixture[str]) -> None:
    drives = bundled_test_drives()
    if not drives or not SHIPPED_MODELS.is_file():
        pytest.skip("needs recordings/short_*.mcap with labels and the shipped models")
    from replay.cli import main

    code = main(["eval", str(drives[0]), "--json", "-q"])
    out, err = capsys.readouterr()
    assert code == 0, err
    assert_contract_report(json.loads(out), drives=1)
