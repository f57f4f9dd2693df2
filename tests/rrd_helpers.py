"""Helpers for the end-to-end tests: labelled drive files, models trained on them, recordings read back.

``write_labelled_drive`` turns the kinematic generator of ``tests/kinematics.py`` into what a user
hands the tool: a bare MCAP drive (NavSatFix at 10 Hz, raw CAN frames of the reference vehicle at
100 Hz, a small JPEG camera at 10 Hz) written with the real :class:`replay.drive_writer.DriveWriter`,
and ``<stem>.labels.csv`` beside it whose intervals are the generator's own segments (never the
estimator's output). ``trained_models`` trains a model file on such drives with ``replay train``
once per test session; ``read_recording`` reads an ``.rrd`` back into rows per entity path;
``assert_contract_report`` checks a ``replay eval --json`` report against the contract's shape.
"""

from __future__ import annotations

import io
import math
from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from kinematics import (
    Segment,
    city_drive,
    lane_change,
    left_turn,
    right_turn,
    simulate_drive,
    stop,
    straight,
)
from PIL import Image as PilImage

from estimator.vocabulary import MANEUVERS
from replay.drive_writer import DriveWriter
from replay.labels import LabelInterval, write_labels
from replay.records import CameraImage, GpsFix
from sim.can_encoding import encode_message, load_dbc

#: The drives' clock starts at 2026-01-01T00:00:00Z.
T0_NS = 1_767_225_600_000_000_000
CAN_RATE_HZ = 100
GPS_EVERY = 10  # one fix (and one camera image) every tenth CAN cycle: 10 Hz


@dataclass
class Entity:
    """The rows of one entity path in a recording: static rows and temporal rows (sorted by frame)."""

    static: list[dict[str, Any]] = field(default_factory=list)
    rows: list[dict[str, Any]] = field(default_factory=list)


def read_recording(path: Path) -> dict[str, Entity]:
    """Every chunk of an ``.rrd`` as rows (column name -> value) per entity path."""
    from rerun.chunk import RrdReader

    entities: dict[str, Entity] = defaultdict(Entity)
    for chunk in RrdReader(path).stream().to_chunks():
        table = chunk.to_record_batch().to_pydict()
        table.pop("rerun.controls.RowId", None)
        rows = [dict(zip(table, values, strict=True)) for values in zip(*table.values(), strict=True)]
        target = entities[chunk.entity_path]
        (target.static if chunk.is_static else target.rows).extend(rows)
    for entity in entities.values():
        entity.rows.sort(key=lambda row: row.get("frame", -1))
    return entities


def training_route(laps: int = 6) -> list[Segment]:
    """Enough examples of every maneuver (five apiece at least) for `replay train`; the highway ones
    are stood in for by hard acceleration and braking (see :func:`_frame_kinds`)."""
    route: list[Segment] = []
    for lap in range(laps):
        route += city_drive()
        # vary the geometry a little from lap to lap so the HMMs see more than one shape
        route += [left_turn(80 + 5 * lap, 12 + lap), straight(3.0), lane_change(-1), straight(3.0),
                  lane_change(+1), straight(2.0), right_turn(85 + 3 * lap), stop(2.0), straight(4.0, 1.0),
                  straight(3.0), straight(3.0, -1.2), straight(2.0)]
    return route


def _frame_kinds(kinds: Sequence[str], accel: np.ndarray) -> list[str]:
    """The segment kind of each frame, straights split by their acceleration.

    The kinematic generator has no ramps; a hard acceleration stands in for entering a highway and
    a braking straight for leaving it, so the fixture's models have all eight metastates, as the
    shipped ones (and the DSS configuration's ``Unknown`` and ``Ramp`` sets) do.
    """
    out = []
    for kind, a in zip(kinds, accel, strict=True):
        if kind == "straight" and a > 0.5:
            kind = "speed_up"
        elif kind == "straight" and a < -0.5:
            kind = "slow_down"
        out.append(kind)
    return out


def _labels_of(kinds: Sequence[str], yaw_rate: np.ndarray, t_ns: np.ndarray) -> list[LabelInterval]:
    """Label intervals from the frames' segment kinds; directions from the true yaw rate."""
    intervals: list[LabelInterval] = []
    start = 0
    for i in range(1, len(kinds) + 1):
        if i < len(kinds) and kinds[i] == kinds[start]:
            continue
        kind, lo, hi = kinds[start], start, i
        start = i
        yaw = yaw_rate[lo:hi]
        if kind == "turn":
            maneuver = "LeftTurn" if yaw.sum() > 0 else "RightTurn"
        elif kind == "lane_change":
            first_half = yaw[: max(1, (hi - lo) // 2)]
            maneuver = "LeftLaneChange" if first_half.sum() > 0 else "RightLaneChange"
        elif kind == "stop":
            maneuver = "Stop"
        elif kind == "speed_up":
            maneuver = "EnterHighway"
        elif kind == "slow_down":
            maneuver = "ExitHighway"
        else:
            continue  # uncovered time is Straight
        end = int(t_ns[hi]) if hi < len(t_ns) else int(t_ns[-1]) + 10_000_000
        intervals.append(LabelInterval(int(t_ns[lo]), end, maneuver))
    return intervals


def small_jpeg() -> bytes:
    buffer = io.BytesIO()
    PilImage.new("RGB", (16, 12), (90, 120, 200)).save(buffer, format="JPEG")
    return buffer.getvalue()


def _can_frames(signals: dict[str, np.ndarray], t_ns: np.ndarray) -> list[tuple[int, np.ndarray, np.ndarray]]:
    """(can id, times, payloads) of the reference vehicle's six messages, 1 ms apart in each cycle."""
    db = load_dbc()
    physical = {
        "ENGINE_DATA": {"XMISSION_SPEED": signals["speed"] * 3.6, "ENGINE_RPM": 800 + 60 * signals["speed"]},
        "YAW_RATE_SENSOR": {"YAW_RATE": signals["yaw_rate"]},
        "ACCEL_SENSOR": {"LAT_ACCEL": signals["lat_accel"], "LONG_ACCEL": signals["long_accel"]},
        "STEERING_SENSORS": {"STEER_ANGLE": signals["steering_wheel_angle"]},
        "PEDALS": {"BRAKE_PRESSURE": signals["brake"] * 100, "THROTTLE_POS": signals["throttle"] * 100},
        "SCM_FEEDBACK": {"LEFT_BLINKER": signals["turn_left"], "RIGHT_BLINKER": signals["turn_right"]},
    }
    frames = []
    for offset_ms, (name, values) in enumerate(physical.items()):
        encoded = encode_message(db, name, t_ns + offset_ms * 1_000_000, values)
        frames.append((encoded.can_id, encoded.t_ns, encoded.data))
    return frames


def write_labelled_drive(path: Path, segments: Sequence[Segment], *, seed: int, t0_ns: int = T0_NS,
                         labels: bool = True, gps_from_s: float = 0.0) -> Path:
    """Write *segments* as a bare MCAP drive (and ``<stem>.labels.csv`` beside it); returns *path*.

    ``gps_from_s``: no GPS fix before this many seconds into the drive (CAN and camera from the start).
    """
    sim = simulate_drive(segments, seed=seed, rate_hz=CAN_RATE_HZ, t0_ns=t0_ns, gps_sigma_m=1.5)
    obs = sim.observations
    t_ns = np.array([o.t_ns for o in obs], dtype=np.int64)
    names = obs[0].signals.keys()
    signals = {n: np.array([o.signals[n] for o in obs]) for n in names}
    can = _can_frames(signals, t_ns)
    jpeg = small_jpeg()
    with DriveWriter(path, "mcap") as writer:
        # Write in time order one 100 ms cycle at a time: its CAN frames, then its fix and image.
        for lo in range(0, len(obs), GPS_EVERY):
            hi = min(lo + GPS_EVERY, len(obs))
            cycle_t = np.concatenate([frames_t[lo:hi] for _, frames_t, _ in can])
            order = np.argsort(cycle_t, kind="stable")
            ids = np.concatenate([np.full(hi - lo, can_id, np.uint32) for can_id, _, _ in can])
            data = np.concatenate([payload[lo:hi] for _, _, payload in can])
            writer.write_can_batch(cycle_t[order], ids[order], data[order])
            fix = obs[hi - 1].gps  # where the car is at the end of the cycle
            stamp = int(t_ns[hi - 1]) + 9_000_000  # just after the cycle's last CAN frame
            late_enough = t_ns[lo] - t0_ns >= gps_from_s * 1e9
            if fix is not None and math.isfinite(fix.lat) and late_enough:
                cov = (2.25, 0.0, 0.0, 0.0, 2.25, 0.0, 0.0, 0.0, 9.0)
                writer.write_gps(GpsFix(stamp, "", fix.lat, fix.lon, 20.0, 0, cov))
            writer.write_image(CameraImage(stamp + 100_000, "", "front", jpeg, "jpeg"))
    if labels:
        kinds = _frame_kinds(sim.truth.kind, sim.truth.accel)
        truth = _labels_of(kinds, sim.truth.yaw_rate, sim.truth.t_ns)
        write_labels(labels_path(path), truth)
    return path


def labels_path(drive: Path) -> Path:
    return drive.with_name(f"{drive.stem}.labels.csv")


def short_route() -> list[Segment]:
    """About 40 s: a left turn, a stop, a right turn (a drive quick to replay in a test)."""
    return [straight(5.0), left_turn(), straight(4.0), stop(2.0), straight(4.0, 1.0), right_turn(),
            straight(5.0)]


def training_drives(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A folder with a labelled training drive and a short labelled test drive (made once a session)."""
    folder = tmp_path_factory.getbasetemp() / "labelled_drives"
    done = folder / "complete"
    if not done.exists():
        folder.mkdir(exist_ok=True)
        for stale in folder.iterdir():
            stale.unlink()
        write_labelled_drive(folder / "train.mcap", training_route(laps=4), seed=3)
        write_labelled_drive(folder / "short.mcap", short_route(), seed=4, t0_ns=T0_NS + 10**12)
        done.touch()
    return folder


def trained_models(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A model file (every metastate) from ``replay train`` on the training drive, made once a session."""
    from replay.cli import main

    out = tmp_path_factory.getbasetemp() / "trained_models" / "models.npz"
    if not out.exists():
        drives = training_drives(tmp_path_factory)
        code = main(["train", str(drives / "train.mcap"), "-o", str(out), "-q"])
        assert code == 0 and out.is_file(), "replay train failed on the generated training drive"
    return out


def assert_contract_report(report: dict[str, Any], drives: int) -> None:
    """A ``replay eval --json`` report has the contract's shape, its figures in range and consistent."""
    assert set(report) >= {"drives", "frames", "frame_accuracy", "macro_f1", "per_maneuver", "events",
                           "confusion"}
    assert report["drives"] == drives
    frames = report["frames"]
    assert isinstance(frames, int) and frames > 0
    for key in ("frame_accuracy", "macro_f1"):
        value = report[key]
        assert isinstance(value, float | int) and 0.0 <= value <= 1.0, (key, value)
    per_maneuver = report["per_maneuver"]
    assert isinstance(per_maneuver, dict) and per_maneuver and set(per_maneuver) <= set(MANEUVERS)
    for name, figures in per_maneuver.items():
        assert set(figures) == {"precision", "recall", "f1", "support"}, name
        assert all(0.0 <= figures[k] <= 1.0 for k in ("precision", "recall", "f1")), (name, figures)
        assert isinstance(figures["support"], int) and figures["support"] >= 0
    assert sum(f["support"] for f in per_maneuver.values()) == frames
    events = report["events"]
    assert isinstance(events, dict) and set(events) == {"total", "detected", "false", "mean_latency_s"}
    assert 0 <= events["detected"] <= events["total"] and events["false"] >= 0
    latency = events["mean_latency_s"]
    assert latency is None or latency >= 0.0
    confusion = report["confusion"]
    assert isinstance(confusion, dict)
    assert sum(n for row in confusion.values() for n in row.values()) == frames
    for truth, row in confusion.items():
        assert sum(row.values()) == per_maneuver[truth]["support"], truth
