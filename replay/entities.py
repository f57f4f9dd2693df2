"""Entity paths and timeline names of the recording, defined once (the contract's table).

Everything that logs to or reads from a recording (the sink, the blueprint, tests, the README's
table) uses these names instead of repeating strings.
"""

from __future__ import annotations

import functools
import re
from typing import Final

#: Timelines: the drive's clock (timestamp, ns since the Unix epoch) and the estimator's frame index.
TIMELINE_TIME: Final = "time"
TIMELINE_FRAME: Final = "frame"

MAP_ROADS: Final = "/map/roads"
MAP_INTERSECTIONS: Final = "/map/intersections"

VEHICLE_GPS: Final = "/vehicle/gps"
#: The filtered position at each frame, coloured by the estimate.
VEHICLE_TRACK: Final = "/vehicle/track"
#: Static polylines of the whole filtered track, one strip per run of one estimate (in its colour).
VEHICLE_TRAIL: Final = "/vehicle/track/trail"

#: ``--no-tiles``: the same map and track in local metres (east, north up) for a 2D view that needs
#: no online map tiles (Rerun's map view always fetches them).
LOCAL_ROOT: Final = "/local"
LOCAL_ROADS: Final = "/local/map/roads"
LOCAL_INTERSECTIONS: Final = "/local/map/intersections"
LOCAL_TRACK: Final = "/local/track"

CSS_ROOT: Final = "/css"
#: The features fed to the HMMs live below the CSS (no canonical signal is called "features").
CSS_FEATURES_ROOT: Final = "/css/features"

DSS_LOGLIK_ROOT: Final = "/dss/loglik"
DSS_ESTIMATE: Final = "/dss/estimate"
DSS_PREDICTED: Final = "/dss/predicted"
DSS_MEMBERS: Final = "/dss/members"
DSS_EVENTS: Final = "/dss/events"
#: Scalars: posterior probability of each DSS member, normalised over the members at that frame.
DSS_POSTERIOR_ROOT: Final = "/dss/posterior"
#: Scalars: the arbiter's probability of each DSS member, normalised over the members (beyond the
#: contract: what the estimate follows when the model file has an arbiter).
DSS_ARBITER_ROOT: Final = "/dss/arbiter"
#: Scalars: log-likelihood margin of the estimate over the best other member.
DSS_MARGIN: Final = "/dss/margin"
#: Scalars: each feature's part of that margin (docs/ESTIMATOR.md, "Attribution").
EXPLAIN_ROOT: Final = "/explain"

RCS_STATE: Final = "/rcs/state"
#: TextLog: the basis of each RC decision (intersection, distance, way) when the RC state changes.
RCS_BASIS: Final = "/rcs/basis"
#: Scalars: distance to the intersection the RC decision is based on, at every frame that has one.
RCS_INTERSECTION_DISTANCE: Final = "/rcs/basis/intersection_distance_m"
ECS_STATE: Final = "/ecs/state"
TCS_STATE: Final = "/tcs/state"

CAMERA_ROOT: Final = "/camera"

TRUTH_MANEUVER: Final = "/truth/maneuver"
#: Scalars: log-likelihood margin of the estimate over the true maneuver (where it is another member).
TRUTH_MARGIN: Final = "/truth/margin"
#: Scalars: each feature's part of that margin.
TRUTH_EXPLAIN_ROOT: Final = "/truth/explain"
EVAL_MISMATCH: Final = "/eval/mismatch"
EVAL_SUMMARY: Final = "/eval/summary"
#: Static TextDocument: tool version, SHA-256 of every input file, every setting.
PROVENANCE: Final = "/provenance"
#: A compare recording: each estimator's /dss/... paths under its name, and where they differ.
COMPARE_ROOT: Final = "/compare"
#: StateChange lane: where the two estimates differ, and which one matches the truth.
COMPARE_DIFFERS: Final = "/compare/differs"
#: TextLog: each labelled event one estimator detects and the other misses (fixed / broken).
COMPARE_EVENTS: Final = "/compare/events"
#: TextDocument: both figure sets and their differences.
COMPARE_SUMMARY: Final = "/compare/summary"

_UNSAFE = re.compile(r"[^A-Za-z0-9_.\-]")


def _part(name: str) -> str:
    """One path component: characters outside ``[A-Za-z0-9_.-]`` become ``_`` (no escaping surprises)."""
    cleaned = _UNSAFE.sub("_", name.strip())
    return cleaned or "_"


def _parts(name: str) -> str:
    """A name whose ``/`` separate levels (``can/speed`` -> ``can/speed``), each level cleaned."""
    return "/".join(_part(level) for level in name.split("/") if level.strip()) or "_"


@functools.lru_cache(maxsize=1024)  # called per frame with a few dozen names
def css_path(signal: str) -> str:
    """``/css/<signal>``: a filtered continuous-state signal (``/`` in the name makes sub-levels)."""
    return f"{CSS_ROOT}/{_parts(signal)}"


@functools.lru_cache(maxsize=1024)  # called per frame with a few dozen names
def feature_path(feature: str) -> str:
    """``/css/features/<feature>``: one HMM input feature (``/`` in the name makes sub-levels)."""
    return f"{CSS_FEATURES_ROOT}/{_parts(feature)}"


@functools.lru_cache(maxsize=1024)  # called per frame with a few dozen names
def loglik_path(maneuver: str) -> str:
    """``/dss/loglik/<Maneuver>``: a metastate's log-likelihood while it is in the DSS."""
    return f"{DSS_LOGLIK_ROOT}/{_part(maneuver)}"


@functools.lru_cache(maxsize=1024)
def arbiter_path(maneuver: str) -> str:
    """``/dss/arbiter/<Maneuver>``: the arbiter's probability of a member (estimator/arbiter.py),
    normalised over the members, while it is in the DSS (recordings of models with an arbiter)."""
    return f"{DSS_ARBITER_ROOT}/{_part(maneuver)}"


def posterior_path(maneuver: str) -> str:
    """``/dss/posterior/<Maneuver>``: a member's posterior probability while it is in the DSS."""
    return f"{DSS_POSTERIOR_ROOT}/{_part(maneuver)}"


@functools.lru_cache(maxsize=1024)
def explain_path(feature: str) -> str:
    """``/explain/<feature>``: the feature's part of the estimate's margin over the runner-up."""
    return f"{EXPLAIN_ROOT}/{_parts(feature)}"


@functools.lru_cache(maxsize=1024)
def truth_explain_path(feature: str) -> str:
    """``/truth/explain/<feature>``: the feature's part of the estimate's margin over the truth."""
    return f"{TRUTH_EXPLAIN_ROOT}/{_parts(feature)}"


@functools.lru_cache(maxsize=1024)  # called per frame with a few dozen names
def camera_path(camera: str) -> str:
    """``/camera/<name>``: one camera's images."""
    return f"{CAMERA_ROOT}/{_part(camera)}"


def contract_paths(maneuvers: tuple[str, ...], have_truth: bool) -> tuple[str, ...]:
    """The fixed entity paths every recording of a drive with GPS and CAN holds (tests check them)."""
    paths = [
        MAP_ROADS,
        MAP_INTERSECTIONS,
        VEHICLE_GPS,
        VEHICLE_TRACK,
        DSS_ESTIMATE,
        DSS_PREDICTED,
        DSS_MEMBERS,
        DSS_EVENTS,
        RCS_STATE,
        ECS_STATE,
        TCS_STATE,
        DSS_MARGIN,
        PROVENANCE,
        *(loglik_path(m) for m in maneuvers),
        *(posterior_path(m) for m in maneuvers),
    ]
    if have_truth:
        paths += [TRUTH_MANEUVER, EVAL_MISMATCH, EVAL_SUMMARY]
    return tuple(paths)
