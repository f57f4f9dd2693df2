"""Build the pipeline's real block types from per-frame functions, to drive the sinks precisely.

The sink tests need exact control over what each frame holds (a graft at frame 80, a NaN signal
every seventh frame, images every third frame); these builders make real
:class:`~replay.pipeline.ResultBlock` values from plain per-frame functions.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from estimator.dss import DssEvent
from estimator.observation import SIGNAL_NAMES, CssBlock, GpsBlock, ObservationBlock
from geo.osm_map import RoadMap
from geo.projection import LocalProjection
from geo.rcs import RcDecision, RoadBlock
from replay.align import AlignedBlock
from replay.pipeline import DssFrames, ExternalBlock, GeoContext, ResultBlock
from replay.records import CameraImage, GpsFix


@dataclass
class Script:
    """What every frame of a synthetic drive holds (functions of the frame index)."""

    n_frames: int
    t0_ns: int
    dt_ns: int
    maneuvers: tuple[str, ...]
    members_at: Callable[[int], tuple[str, ...]]
    estimate_at: Callable[[int], str] = lambda i: "Straight"
    loglik_at: Callable[[int, str], float] = lambda i, m: -float(i)
    truth_at: Callable[[int], str] | None = None
    rc_at: Callable[[int], str] = lambda i: "Road"
    signal_at: Callable[[int, str], float] = lambda i, s: float("nan")
    css_speed_at: Callable[[int], float] = lambda i: 10.0
    track_from: int = 0
    fix_at: Callable[[int], GpsFix | None] = lambda i: None
    images_at: Callable[[int], list[CameraImage]] = lambda i: []
    feature_names: tuple[str, ...] = ()
    feature_at: Callable[[int, str], float] = lambda i, f: 0.0
    basis_at: Callable[[int], RcDecision | None] = lambda i: None
    events: Sequence[DssEvent] = ()
    road_map: RoadMap | None = None
    origin: tuple[float, float] = (42.36, -71.09)
    extra: dict[str, object] = field(default_factory=dict)

    def t(self, i: int) -> int:
        return self.t0_ns + i * self.dt_ns


def result_blocks(script: Script, block_frames: int) -> list[ResultBlock]:
    """The script's frames as ResultBlocks of *block_frames* frames."""
    projection = LocalProjection(*script.origin)
    context = GeoContext(projection, script.road_map, None)
    blocks = []
    for start in range(0, script.n_frames, block_frames):
        frames = list(range(start, min(start + block_frames, script.n_frames)))
        blocks.append(_block(script, frames, context))
    return blocks


def _block(script: Script, frames: list[int], context: GeoContext) -> ResultBlock:
    n = len(frames)
    index = np.array(frames, dtype=np.int64)
    t_ns = np.array([script.t(i) for i in frames], dtype=np.int64)
    signals = np.array([[script.signal_at(i, s) for s in SIGNAL_NAMES] for i in frames]).reshape(n, -1)
    ages = np.where(np.isfinite(signals), 0.0, np.inf)
    gps = GpsBlock.empty(n)
    fixes: list[list[GpsFix]] = []
    for row, i in enumerate(frames):
        fix = script.fix_at(i)
        fixes.append([fix] if fix is not None else [])
        if fix is not None:
            gps.has_fix[row] = True
            gps.lat[row], gps.lon[row] = fix.lat, fix.lon
    obs = ObservationBlock(index, t_ns, signals, ages, gps)
    aligned = AlignedBlock(obs, fixes, [script.images_at(i) for i in frames], [[] for _ in frames],
                           context.projection)
    on = np.array([i >= script.track_from for i in frames], dtype=bool)
    lat = np.where(on, script.origin[0] + index * 1e-5, np.nan)
    lon = np.where(on, script.origin[1] + index * 2e-6, np.nan)
    nan = np.full(n, np.nan)
    speed = np.array([script.css_speed_at(i) for i in frames])
    css = CssBlock(t_ns, nan, nan.copy(), lat, lon, np.zeros(n), speed, np.zeros(n), np.zeros(n),
                   np.zeros((n, 6)), on.copy(), np.zeros(n, bool), on)
    maneuvers = script.maneuvers
    members = [script.members_at(i) for i in frames]
    loglik = np.full((n, len(maneuvers)), np.nan)
    for row, i in enumerate(frames):
        for m in members[row]:
            loglik[row, maneuvers.index(m)] = script.loglik_at(i, m)
    with np.errstate(invalid="ignore"):
        peak = np.nanmax(loglik, axis=1, keepdims=True)
        weights = np.exp(loglik - peak)
        posterior = weights / np.nansum(weights, axis=1, keepdims=True)
    estimate = [script.estimate_at(i) for i in frames]
    dss = DssFrames(maneuvers, members, estimate, ["Straight"] * n, loglik, posterior, np.ones(n, bool))
    external = ExternalBlock([script.rc_at(i) for i in frames], ["Dry"] * n, ["FreeFlow"] * n)
    features = np.array([[script.feature_at(i, f) for f in script.feature_names] for i in frames]).reshape(
        n, len(script.feature_names))
    events = tuple(e for e in script.events if e.frame in set(frames))
    truth = [script.truth_at(i) for i in frames] if script.truth_at is not None else None
    decisions = [script.basis_at(i) for i in frames]
    road = None
    if any(d is not None for d in decisions):
        road = RoadBlock.from_decisions(decisions, [d.state if d else "Unknown" for d in decisions])
    return ResultBlock(aligned, context, css, road, external, script.feature_names, features, dss, events,
                       truth)
