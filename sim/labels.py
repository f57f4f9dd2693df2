"""Ground-truth maneuver labels from SUMO's own record of an ego's drive (never from the estimator).

The exact definitions (also in sim/README.md); t is simulation time, steps are 0.1 s:

* **LeftTurn / RightTurn** — every junction passage (a maximal run of steps on internal ``:``
  lanes) at an *intersection* (a junction node with at least three neighbouring nodes) whose
  connection, from the last normal lane before to the first normal lane after, has sumolib
  direction ``l``, ``L`` or ``t`` (left) or ``r``, ``R`` (right). Interval: from the first internal
  step minus ``TURN_LEAD_S``, extended further back while the yaw rate has the turn's sign and
  magnitude >= ``TURN_YAW_DPS`` (at most ``TURN_MAX_EXTENSION_S``), to the last internal step plus
  ``TURN_LEAD_S``, extended forward likewise. This spans the heading change.
* **LeftLaneChange / RightLaneChange** — every ``<change>`` of SUMO's lane-change output; left if
  the lane index increases (SUMO numbers lanes from the right). Interval: the run of steps around
  the change in which the lateral offset ``posLat`` is non-zero, i.e. the lateral motion of the
  ``--lanechange.duration`` maneuver.
* **Stop** — every run of speed < ``STOP_SPEED`` lasting >= ``STOP_MIN_S``, preceded by its braking:
  the interval starts where the continuous deceleration (long. accel < ``STOP_BRAKE_ACCEL``)
  leading into the standstill starts (at most ``STOP_MAX_BRAKING_S`` before), and ends at the last
  step below ``STOP_SPEED``.
* **EnterHighway** — a transition from a non-motorway edge over ``highway.motorway_link`` edges onto
  a ``highway.motorway`` edge: from the first step on the ramp to ``HIGHWAY_TAIL_S`` after the first
  motorway step, or to the end of the lane change out of the acceleration lane if that ends later.
* **ExitHighway** — the reverse: from ``HIGHWAY_TAIL_S`` before the last motorway step (or the start
  of a lane change onto the exit lane if earlier) to the last step on the ramp.

Two **label conventions** (:data:`CONVENTIONS`; a labeller has to choose, and the models learn the
choice): ``braking-merge`` (the default, the shipped models' convention) is the above;
``standing-link`` labels **Stop only while standing** (speed < ``STOP_SPEED``, no braking before it)
and **EnterHighway / ExitHighway only on the link** (EnterHighway ends at the last ramp step, where
the link merges; ExitHighway starts at the first ramp step, at the diverge): no motorway part.

Overlaps are resolved per step by priority, highest first: Enter/ExitHighway, Stop, Left/RightTurn,
Left/RightLaneChange; steps no label covers are ``Straight``. After that, label runs shorter than
``MIN_LABEL_S`` are dropped (become Straight).
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import sumolib

from estimator.vocabulary import STRAIGHT, check_maneuver
from replay.labels import LabelInterval
from sim.kinematics import Kinematics
from sim.run import LANE_CHANGE_DURATION_S, STEP_S, EgoTrace, LaneChangeEvent
from sim.traffic import LEFT_DIRECTIONS, MOTORWAY, MOTORWAY_LINK, RIGHT_DIRECTIONS

TURN_LEAD_S = 1.0
TURN_YAW_DPS = 2.0
TURN_MAX_EXTENSION_S = 4.0
STOP_SPEED = 0.5
STOP_MIN_S = 1.0
STOP_BRAKE_ACCEL = -0.3
STOP_MAX_BRAKING_S = 6.0
HIGHWAY_TAIL_S = 3.0
HIGHWAY_LANE_CHANGE_WINDOW_S = 25.0
MIN_LABEL_S = 0.5

#: Painting order: later entries overwrite earlier ones where intervals overlap.
PRIORITY = (
    "LeftLaneChange",
    "RightLaneChange",
    "LeftTurn",
    "RightTurn",
    "Stop",
    "EnterHighway",
    "ExitHighway",
)


@dataclass(frozen=True)
class LabelConvention:
    """How a labeller draws the edges of Stop and of the ramp maneuvers."""

    name: str
    stop_includes_braking: bool  #: Stop starts where the braking into the standstill starts
    ramp_includes_motorway: bool  #: Enter/Exit include the merge / diverge part on the motorway


#: The shipped models follow ``braking-merge``; ``standing-link`` is the other labeller's.
CONVENTIONS: dict[str, LabelConvention] = {
    "braking-merge": LabelConvention("braking-merge", True, True),
    "standing-link": LabelConvention("standing-link", False, False),
}
DEFAULT_CONVENTION = "braking-merge"


@dataclass(frozen=True)
class StepInterval:
    """A labelled interval as inclusive step indices into the trace."""

    start: int
    end: int
    maneuver: str
    source: str = ""  # what in SUMO's record produced it (junction id, lane change time, ...)


def is_intersection(node: sumolib.net.node.Node) -> bool:
    """A junction where roads meet (>= 3 neighbouring nodes), not a bend or a split in one road."""
    neighbours = {e.getFromNode().getID() for e in node.getIncoming()}
    neighbours |= {e.getToNode().getID() for e in node.getOutgoing()}
    neighbours.discard(node.getID())
    return len(neighbours) >= 3


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """Inclusive (start, end) index pairs of the True runs of *mask*."""
    padded = np.concatenate(([False], mask, [False])).astype(np.int8)
    edges = np.flatnonzero(np.diff(padded))
    return [(int(a), int(b) - 1) for a, b in zip(edges[::2], edges[1::2], strict=True)]


def _extend_while(cond: np.ndarray, start: int, step: int, limit: int) -> int:
    """Move from *start* by *step* while *cond* holds, at most *limit* steps; return the last index."""
    i = start
    for _ in range(limit):
        j = i + step
        if not 0 <= j < len(cond) or not cond[j]:
            break
        i = j
    return i


def turn_intervals(net: sumolib.net.Net, trace: EgoTrace, kin: Kinematics) -> list[StepInterval]:
    """Turns from the direction of each junction connection the ego took (see module docstring)."""
    lead = round(TURN_LEAD_S / STEP_S)
    limit = round(TURN_MAX_EXTENSION_S / STEP_S)
    last = len(trace.t_s) - 1
    out = []
    for a, b, direction, node_id in junction_passages(net, trace):
        if not is_intersection(net.getNode(node_id)):
            continue
        if direction in LEFT_DIRECTIONS:
            maneuver, turning = "LeftTurn", kin.yaw_rate_dps >= TURN_YAW_DPS
        elif direction in RIGHT_DIRECTIONS:
            maneuver, turning = "RightTurn", kin.yaw_rate_dps <= -TURN_YAW_DPS
        else:
            continue
        start = min(max(a - lead, 0), _extend_while(turning, a, -1, limit))
        end = max(min(b + lead, last), _extend_while(turning, b, 1, limit))
        out.append(StepInterval(start, end, maneuver, f"junction {node_id} dir {direction}"))
    return out


def junction_passages(net: sumolib.net.Net, trace: EgoTrace) -> list[tuple[int, int, str, str]]:
    """(first step, last step, direction, junction id) of every complete junction passage."""
    internal = np.array([lane.startswith(":") for lane in trace.lane])
    out = []
    for a, b in _runs(internal):
        if a == 0 or b == len(internal) - 1:
            continue  # passage cut by the drive's start or end: direction unknown
        passage = junction_connection(net, trace.lane[a - 1], trace.lane[b + 1])
        if passage is not None:
            out.append((a, b, *passage))
    return out


def intersections_passed(net: sumolib.net.Net, trace: EgoTrace) -> int:
    """How many intersections (see :func:`is_intersection`) the ego drove through."""
    return sum(is_intersection(net.getNode(node)) for _a, _b, _d, node in junction_passages(net, trace))


def junction_connection(net: sumolib.net.Net, from_lane: str, to_lane: str) -> tuple[str, str] | None:
    """(direction, junction id) of the connection between two normal lanes, or None if none."""
    try:
        lane = net.getLane(from_lane)
    except KeyError:
        return None
    to_edge = to_lane.rsplit("_", 1)[0]
    conns = [c for c in lane.getOutgoing() if c.getToLane().getID() == to_lane]
    conns = conns or [c for c in lane.getOutgoing() if c.getTo().getID() == to_edge]
    if not conns:
        return None
    return conns[0].getDirection(), lane.getEdge().getToNode().getID()


def lane_change_interval(trace: EgoTrace, change: LaneChangeEvent) -> StepInterval | None:
    """The lateral motion around one lane switch, or None if SUMO logged no change of lane index."""
    from_index = int(change.from_lane.rsplit("_", 1)[1])
    to_index = int(change.to_lane.rsplit("_", 1)[1])
    if to_index == from_index:
        return None
    moving_sideways = np.abs(trace.pos_lat) > 1e-3
    limit = round(2 * LANE_CHANGE_DURATION_S / STEP_S)
    i = int(np.clip(np.searchsorted(trace.t_s, change.t_s - 1e-6), 0, len(trace.t_s) - 1))
    start = _extend_while(moving_sideways, i, -1, limit)
    end = _extend_while(moving_sideways, i, 1, limit)
    maneuver = "LeftLaneChange" if to_index > from_index else "RightLaneChange"
    return StepInterval(start, end, maneuver, f"lane change at {change.t_s:.1f} s ({change.reason})")


def lane_change_intervals(trace: EgoTrace, changes: Sequence[LaneChangeEvent]) -> list[StepInterval]:
    """One interval per lane change of SUMO's lane-change output."""
    intervals = (lane_change_interval(trace, ch) for ch in changes)
    return [iv for iv in intervals if iv is not None]


def stop_intervals(kin: Kinematics, include_braking: bool = True) -> list[StepInterval]:
    """Standstills of at least STOP_MIN_S, with the braking that led into them (*include_braking*)."""
    braking = kin.long_accel < STOP_BRAKE_ACCEL
    limit = round(STOP_MAX_BRAKING_S / STEP_S)
    out = []
    for a, b in _runs(kin.speed < STOP_SPEED):
        if (b - a + 1) * STEP_S < STOP_MIN_S:
            continue
        start = _extend_while(braking, a, -1, limit) if include_braking and a > 0 and braking[a - 1] else a
        out.append(StepInterval(start, b, "Stop", f"standstill {kin.t_s[a]:.1f}-{kin.t_s[b]:.1f} s"))
    return out


def highway_intervals(
    net: sumolib.net.Net, trace: EgoTrace, changes: Sequence[LaneChangeEvent], include_motorway: bool = True
) -> list[StepInterval]:
    """EnterHighway / ExitHighway from ramp edges joining or leaving motorway edges.

    Without *include_motorway* each spans its link only (first to last ramp step).
    """
    kind = np.array([_edge_kind(net, e) for e in trace.edge])  # "m", "l" (link), "o", "" internal
    normal = np.flatnonzero(kind != "")
    tail = round(HIGHWAY_TAIL_S / STEP_S)
    out = []
    # Collapse the normal-edge steps into (kind, first step, last step) segments.
    segments: list[list] = []
    for i in normal:
        if segments and segments[-1][0] == kind[i]:
            segments[-1][2] = i
        else:
            segments.append([kind[i], i, i])
    lc_steps = [(int(np.searchsorted(trace.t_s, ch.t_s - 1e-6)), ch) for ch in changes]
    lc_intervals = {ch: iv for ch in changes if (iv := lane_change_interval(trace, ch)) is not None}
    for k in range(1, len(segments) - 1):
        before, ramp, after = segments[k - 1], segments[k], segments[k + 1]
        if ramp[0] != "l":
            continue
        if before[0] == "o" and after[0] == "m" and not include_motorway:
            out.append(StepInterval(ramp[1], ramp[2], "EnterHighway", "on-ramp (link only)"))
        elif before[0] == "m" and after[0] == "o" and not include_motorway:
            out.append(StepInterval(ramp[1], ramp[2], "ExitHighway", "off-ramp (link only)"))
        elif before[0] == "o" and after[0] == "m":
            end = after[1] + tail
            for step, ch in lc_steps:
                window = after[1] <= step <= after[1] + HIGHWAY_LANE_CHANGE_WINDOW_S / STEP_S
                if window and ch.direction > 0 and "OnRamp" in ch.from_lane and ch in lc_intervals:
                    end = max(end, lc_intervals[ch].end)
            out.append(StepInterval(ramp[1], min(end, len(kind) - 1), "EnterHighway", "on-ramp"))
        elif before[0] == "m" and after[0] == "o":
            start = before[2] - tail
            for step, ch in lc_steps:
                window = before[2] - HIGHWAY_LANE_CHANGE_WINDOW_S / STEP_S <= step <= before[2]
                if window and ch.direction < 0 and "OffRamp" in ch.to_lane and ch in lc_intervals:
                    start = min(start, lc_intervals[ch].start)
            out.append(StepInterval(max(start, 0), ramp[2], "ExitHighway", "off-ramp"))
    return out


def _edge_kind(net: sumolib.net.Net, edge_id: str) -> str:
    if edge_id.startswith(":"):
        return ""
    edge_type = net.getEdge(edge_id).getType()
    return {MOTORWAY: "m", MOTORWAY_LINK: "l"}.get(edge_type, "o")


def resolve(intervals: Sequence[StepInterval], n_steps: int) -> list[StepInterval]:
    """Paint intervals by PRIORITY onto the steps, then cut the result back into intervals."""
    painted = np.full(n_steps, STRAIGHT, dtype=object)
    rank = {m: i for i, m in enumerate(PRIORITY)}
    for iv in sorted(intervals, key=lambda iv: rank[check_maneuver(iv.maneuver)]):
        painted[iv.start : iv.end + 1] = iv.maneuver
    out = []
    change = np.flatnonzero(painted[1:] != painted[:-1]) + 1
    bounds = np.concatenate(([0], change, [n_steps]))
    for a, b in itertools.pairwise(bounds):
        if painted[a] != STRAIGHT and (b - a) * STEP_S >= MIN_LABEL_S:
            out.append(StepInterval(int(a), int(b) - 1, str(painted[a])))
    return out


def drive_labels(
    net: sumolib.net.Net,
    trace: EgoTrace,
    kin: Kinematics,
    changes: Sequence[LaneChangeEvent],
    convention: str = DEFAULT_CONVENTION,
) -> tuple[list[StepInterval], list[StepInterval]]:
    """(raw intervals of every source, resolved non-overlapping intervals) for one ego."""
    conv = CONVENTIONS[convention]
    raw = [
        *turn_intervals(net, trace, kin),
        *lane_change_intervals(trace, changes),
        *stop_intervals(kin, conv.stop_includes_braking),
        *highway_intervals(net, trace, changes, conv.ramp_includes_motorway),
    ]
    return raw, resolve(raw, len(trace.t_s))


def to_labels(intervals: Sequence[StepInterval], t_ns: np.ndarray) -> list[LabelInterval]:
    """Step intervals -> labels on the drive clock: [time of first step, time of last step + 1 step)."""
    step_ns = round(STEP_S * 1e9)
    last = int(t_ns[-1])
    return [
        LabelInterval(int(t_ns[iv.start]), min(int(t_ns[iv.end]) + step_ns, last), iv.maneuver)
        for iv in intervals
    ]
