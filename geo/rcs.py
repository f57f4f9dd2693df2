"""The roadway condition state (RCS): RC(t) from the filtered position, heading and the road map.

Per position, in local metres of a :class:`geo.projection.LocalProjection`:

1. **Map matching**: the road segment with the least cost ``distance + heading_weight_m * penalty``,
   where ``penalty`` is ``|sin(dheading)|`` on a two-way road (either direction of travel fits) and
   ``(1 - cos(dheading)) / 2`` on a oneway (driving against it costs the full weight). That is what
   chooses between parallel roads: the two carriageways of a motorway, a link beside it, a frontage
   road. Candidates come from a k-d tree (geo.spatial) over the midpoints of segments cut to <= ``densify_m``;
   only the ``candidates`` nearest are scored, never all ways. The direction of travel on the
   matched way is its geometry's on a oneway, else the one nearer the heading.
2. **The state**, first rule that applies:
   * ``Unknown`` when no road lies within ``max_match_distance_m`` (off the map or off-road);
   * ``Intersection`` within ``intersection_radius_m`` of an urban junction node (see
     :mod:`geo.osm_map`). On a highway, a link, a bridge or in a tunnel the junction counts only if
     the matched way is one of its ways; on a link it never wins (``link_beats_intersection``);
   * ``OnRamp`` / ``OffRamp`` on a link of a highway type (motorway_link, trunk_link) by its
     direction (:mod:`geo.road_graph`: a link that leads onto the highway in the direction of
     travel is an on-ramp, one that leaves it an off-ramp);
   * on a highway way: ``OffRamp`` within ``diverge_zone_m`` *along the road* before a diverge (a
     node where an off-ramp leaves this carriageway), ``OnRamp`` within ``merge_zone_m`` after a
     merge (where an on-ramp joined it); both: the nearer node decides;
   * ``Highway`` on a way of ``highway_types``;
   * ``Road`` otherwise.
3. **Hysteresis** (``update`` / ``update_many`` only): a zone is entered at its radius and left at
   radius + ``hysteresis_band_m``; the previously matched way gets a ``match_stickiness_m`` bonus;
   a new state must persist ``min_dwell_s`` before it is reported (0 = at once).

Every decision carries its **basis** (a sentence naming the way, the junction or the ramp node and
the rule) and the map-relative quantities the feature extractor uses (road heading, heading
relative to the road, lateral offset from the way's centre line, curvature ahead, distances along
the road to the next junction / diverge / merge). ``update_many`` gives B consecutive frames at
once (a :class:`RoadBlock`), equal to calling ``update`` frame by frame.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, fields
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from geo.osm_map import Intersection, RoadMap
from geo.projection import LocalProjection
from geo.road_graph import OFF, ON, RoadGraph
from geo.spatial import PointIndex

logger = logging.getLogger(__name__)

INTERSECTION = "Intersection"
ROAD = "Road"
HIGHWAY = "Highway"
ON_RAMP = "OnRamp"
OFF_RAMP = "OffRamp"
UNKNOWN = "Unknown"

_NO_INDEX = -1
_FAR_AWAY_M = 1e9
_NODE_CANDIDATES = 6  # junction nodes examined per position (some may not count for the matched way)
_CHUNK = 65_536  # positions per vectorised block: bounds memory at ~ chunk * candidates * 8 B


@dataclass(frozen=True)
class RcsConfig:
    """What decides RC; every distance in metres."""

    intersection_radius_m: float = 30.5  # the paper's 100 ft
    highway_types: tuple[str, ...] = ("motorway", "trunk")
    on_ramp_state: str = ON_RAMP
    off_ramp_state: str = OFF_RAMP
    #: on the highway, this far along the road before a diverge (an off-ramp's start) is OffRamp
    diverge_zone_m: float = 300.0
    #: on the highway, this far along the road after a merge (an on-ramp's end) is OnRamp
    merge_zone_m: float = 200.0
    hysteresis_band_m: float = 5.0  # leave a zone at radius + band
    min_dwell_s: float = 0.0  # a new state must last this long before it is reported
    heading_weight_m: float = 15.0  # cost of a perpendicular (two-way) / opposite (oneway) heading
    match_stickiness_m: float = 2.0  # bonus of the previously matched way in update()
    max_match_distance_m: float = 50.0
    include_minor_intersections: bool = True  # driveway / car-park entrances count as junctions
    # On a motorway/trunk link, the ramp state wins over Intersection at the link's terminal
    # junction: the first and last ramp steps (where EnterHighway starts and ExitHighway ends) lie there.
    link_beats_intersection: bool = True
    densify_m: float = 10.0
    candidates: int = 12
    #: the road's curvature is its heading change over this distance ahead, divided by it
    curvature_lookahead_m: float = 30.0
    #: distances along the road are followed this far; beyond, they are inf
    lookahead_cap_m: float = 400.0

    def __post_init__(self) -> None:
        for name in ("intersection_radius_m", "diverge_zone_m", "merge_zone_m", "max_match_distance_m",
                     "densify_m", "curvature_lookahead_m", "lookahead_cap_m"):
            if not getattr(self, name) > 0:
                raise ValueError(f"RcsConfig.{name} must be > 0, got {getattr(self, name)!r}")
        for name in ("hysteresis_band_m", "min_dwell_s", "heading_weight_m", "match_stickiness_m"):
            if getattr(self, name) < 0:
                raise ValueError(f"RcsConfig.{name} must be >= 0, got {getattr(self, name)!r}")
        if self.candidates < 1:
            raise ValueError(f"RcsConfig.candidates must be >= 1, got {self.candidates!r}")

    @property
    def link_types(self) -> tuple[str, ...]:
        return tuple(f"{t}_link" for t in self.highway_types)

    @property
    def ramp_states(self) -> tuple[str, str]:
        return (self.on_ramp_state, self.off_ramp_state)


@dataclass(frozen=True)
class RcDecision:
    """One RC decision, what it was based on (for the recording) and the road around the car."""

    state: str
    intersection_id: int | None  # nearest junction node that counts (within radius + band), else None
    intersection_distance_m: float  # to that node; inf when none
    way_id: int | None  # matched OSM way; None when state is Unknown
    way_type: str
    way_name: str
    changed: bool  # state differs from the previous update's
    match_distance_m: float = math.inf
    junction_id: int | None = None
    #: the highway node that made the state a ramp state: the diverge ahead / merge behind on the
    #: highway, or where the matched link joins / leaves the highway
    ramp_node_id: int | None = None
    basis: str = ""  #: one sentence: the rule that decided and the way / node it was based on
    ramp_way_id: int | None = None  #: the link of a ramp state (matched, ahead or behind)
    road_heading_rad: float = math.nan  #: direction of travel along the matched way, CCW from east
    heading_rel_rad: float = math.nan  #: vehicle heading - road heading, wrapped to [-pi, pi)
    lateral_offset_m: float = math.nan  #: from the way's centre line, positive left of travel
    curvature_ahead: float = math.nan  #: 1/m, road heading change over the lookahead / lookahead (+ left)
    junction_ahead_m: float = math.inf  #: along the road to the next urban junction node ahead
    diverge_ahead_m: float = math.inf  #: along the road to the next diverge node ahead
    merge_ahead_m: float = math.inf  #: along the road to the next merge node ahead
    merge_behind_m: float = math.inf  #: along the road back to the last merge node passed


#: RoadBlock integer fields where -1 means None in the RcDecision.
_ID_FIELDS = ("intersection_id", "way_id", "junction_id", "ramp_node_id", "ramp_way_id")


@dataclass(frozen=True, eq=False)
class RoadBlock:
    """The RC decisions of B consecutive frames as (B,) arrays (see :class:`RcDecision`).

    ``updated[i]`` is False for a frame without a position (NaN): no RC update happened, the
    state is the previous one (``Unknown`` before the first) and :meth:`decision` gives None.
    Ids are int64 with -1 for None; strings are object arrays.
    """

    updated: np.ndarray
    state: np.ndarray
    changed: np.ndarray
    intersection_id: np.ndarray
    intersection_distance_m: np.ndarray
    way_id: np.ndarray
    way_type: np.ndarray
    way_name: np.ndarray
    match_distance_m: np.ndarray
    junction_id: np.ndarray
    ramp_node_id: np.ndarray
    basis: np.ndarray
    ramp_way_id: np.ndarray
    road_heading_rad: np.ndarray
    heading_rel_rad: np.ndarray
    lateral_offset_m: np.ndarray
    curvature_ahead: np.ndarray
    junction_ahead_m: np.ndarray
    diverge_ahead_m: np.ndarray
    merge_ahead_m: np.ndarray
    merge_behind_m: np.ndarray

    def __len__(self) -> int:
        return len(self.state)

    def decision(self, i: int) -> RcDecision | None:
        """Frame *i* as the per-frame :class:`RcDecision` (None where no update happened)."""
        if not self.updated[i]:
            return None
        values: dict[str, object] = {}
        for f in fields(RcDecision):
            v = getattr(self, f.name)[i]
            if f.name in _ID_FIELDS:
                values[f.name] = None if v < 0 else int(v)
            elif f.name == "changed":
                values[f.name] = bool(v)
            elif isinstance(v, str):
                values[f.name] = v
            else:
                values[f.name] = float(v)
        return RcDecision(**values)  # type: ignore[arg-type]

    @classmethod
    def from_decisions(cls, decisions: list[RcDecision | None], states: list[str]) -> RoadBlock:
        """A block of per-frame decisions (None = no update; *states* the state held then)."""
        cols: dict[str, list[object]] = {f.name: [] for f in fields(cls)}
        for d, state in zip(decisions, states, strict=True):
            cols["updated"].append(d is not None)
            for f in fields(RcDecision):
                v = getattr(d, f.name) if d is not None else None
                if f.name == "state":
                    v = d.state if d is not None else state
                elif f.name in _ID_FIELDS:
                    v = -1 if v is None else v
                elif f.name == "changed":
                    v = bool(v)
                elif f.name in ("way_type", "way_name", "basis"):
                    v = v or ""
                elif v is None:
                    v = math.inf if f.name.endswith(("_ahead_m", "_behind_m", "distance_m")) else math.nan
                cols[f.name].append(v)
        out = {}
        for name, values in cols.items():
            if name in ("state", "way_type", "way_name", "basis"):
                out[name] = np.array(values, dtype=object)
            elif name in ("updated", "changed"):
                out[name] = np.array(values, dtype=bool)
            elif name in _ID_FIELDS:
                out[name] = np.array(values, dtype=np.int64)
            else:
                out[name] = np.array(values, dtype=float)
        return cls(**out)


@dataclass(frozen=True)
class _Match:
    """Per position: the candidate pieces (k nearest) and their costs, before stickiness."""

    cand: np.ndarray  # (N, k) piece indices
    dist: np.ndarray  # (N, k) distance to each piece
    cost: np.ndarray  # (N, k) distance + heading penalty
    code: np.ndarray  # (N, k) way code of each piece


@dataclass(frozen=True)
class _Located:
    """Per position, after matching: everything that does not depend on the hysteresis state."""

    way: np.ndarray  # (N,) way index, -1 unmatched
    piece: np.ndarray  # (N,) piece index (valid where matched)
    match_distance: np.ndarray
    sign: np.ndarray  # (N,) +1 travelling along the way's geometry, -1 against
    inter: np.ndarray  # (N,) urban node index (within the large reach), -1 none
    inter_distance: np.ndarray
    road_heading: np.ndarray
    heading_rel: np.ndarray
    lateral: np.ndarray
    curvature: np.ndarray
    junction_ahead: np.ndarray
    diverge_ahead: np.ndarray
    merge_ahead: np.ndarray
    merge_behind: np.ndarray
    diverge_node: np.ndarray  # node id of the diverge ahead, -1
    merge_node: np.ndarray  # node id of the merge behind, -1


class RoadwayClassifier:
    """RC(t) for one drive: ``update`` / ``update_many`` with hysteresis, ``classify_many`` without."""

    def __init__(self, road_map: RoadMap, projection: LocalProjection, config: RcsConfig | None = None):
        self.road_map = road_map
        self.projection = projection
        self.config = config or RcsConfig()
        self._build_segments()
        self._build_junctions()
        self._build_graph()
        self._state: str | None = None
        self._way: int = _NO_INDEX
        self._pending: tuple[str, int] | None = None  # (state, first t_ns seen)

    # ---- index construction -------------------------------------------------------------------

    def _build_segments(self) -> None:
        cfg = self.config
        ways = self.road_map.ways
        self._ways = ways
        self._way_id = np.array([w.id for w in ways], dtype=np.int64)
        # Parts of one OSM way (cut by the extract's edge) share a code for incidence tests.
        unique_ids, self._way_code = np.unique(self._way_id, return_inverse=True)
        self._n_codes = len(unique_ids)
        self._way_highway = np.array([w.highway in cfg.highway_types for w in ways])
        self._way_link = np.array([w.highway in cfg.link_types for w in ways])
        self._way_fenced = self._way_highway | self._way_link | np.array([w.grade_separated for w in ways])
        self._way_oneway = np.array([w.oneway for w in ways])
        # way type / name per way index, "" at index -1 (unmatched)
        self._way_type_obj = np.array([w.highway for w in ways] + [""], dtype=object)
        self._way_name_obj = np.array([(w.name or w.ref) for w in ways] + [""], dtype=object)
        self._way_xy = []
        starts, ends, owner, seg_k, seg_s0 = [], [], [], [], []
        for index, way in enumerate(ways):
            x, y = self.projection.to_local(way.lat, way.lon)
            self._way_xy.append((x, y))
            a = np.column_stack((x[:-1], y[:-1]))
            b = np.column_stack((x[1:], y[1:]))
            seg_len = np.hypot(*(b - a).T)
            cum = np.concatenate([[0.0], np.cumsum(seg_len)])
            pieces = np.maximum(1, np.ceil(seg_len / cfg.densify_m)).astype(int)
            # Cut each segment into `pieces` equal parts so midpoints are <= densify_m / 2 apart.
            rep_a, rep_b = np.repeat(a, pieces, axis=0), np.repeat(b, pieces, axis=0)
            k = np.concatenate([np.arange(p) for p in pieces])[:, None]
            n = np.repeat(pieces, pieces)[:, None]
            starts.append(rep_a + (rep_b - rep_a) * (k / n))
            ends.append(rep_a + (rep_b - rep_a) * ((k + 1) / n))
            owner.append(np.full(len(k), index))
            seg = np.repeat(np.arange(len(pieces)), pieces)
            seg_k.append(seg)
            seg_s0.append(cum[seg] + seg_len[seg] * (k[:, 0] / n[:, 0]))
        self._seg_a = np.concatenate(starts)
        self._seg_b = np.concatenate(ends)
        self._seg_way = np.concatenate(owner)
        self._seg_k = np.concatenate(seg_k)  # the way segment (vertex k to k+1) each piece lies on
        self._seg_s0 = np.concatenate(seg_s0)  # along-way distance of each piece's start
        d = self._seg_b - self._seg_a
        length = np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-9)
        # Flat per-segment columns: gathering 1-D arrays is what makes classify_many fast.
        self._seg_ax, self._seg_ay = self._seg_a[:, 0].copy(), self._seg_a[:, 1].copy()
        self._seg_ux, self._seg_uy = d[:, 0] / length, d[:, 1] / length  # unit direction = (cos, sin) heading
        self._seg_len = length
        self._seg_oneway = self._way_oneway[self._seg_way]
        self._seg_tree = PointIndex((self._seg_a + self._seg_b) / 2)

    def _build_junctions(self) -> None:
        cfg = self.config
        controlled = set(cfg.highway_types) | set(cfg.link_types)
        junction_ways: dict[int, set[int]] = {}
        for inter in self.road_map.intersections:
            junction_ways.setdefault(inter.junction_id, set()).update(inter.way_ids)
        urban = [
            i
            for i in self.road_map.intersections
            if not set(i.way_types) <= controlled and (cfg.include_minor_intersections or not i.minor)
        ]
        self._urban = urban
        self._urban_ids = np.array([i.id for i in urban] + [-1], dtype=np.int64)
        self._urban_junction = np.array([i.junction_id for i in urban] + [-1], dtype=np.int64)
        self._urban_tree, self._urban_keys = self._node_table(urban, junction_ways)
        logger.debug("RCS index: %d segments, %d junction nodes", len(self._seg_way), len(urban))

    def _node_table(
        self, nodes: list[Intersection], junction_ways: dict[int, set[int]]
    ) -> tuple[Any, np.ndarray]:
        """KD-tree of node positions, and sorted (node index, way code) keys for incidence tests."""
        if not nodes:
            return None, np.empty(0, dtype=np.int64)
        x, y = self.projection.to_local([n.lat for n in nodes], [n.lon for n in nodes])
        code_of = dict(zip(self._way_id.tolist(), self._way_code.tolist(), strict=True))
        keys: list[int] = []
        for index, node in enumerate(nodes):
            ids = junction_ways[node.junction_id]
            keys.extend(index * self._n_codes + code_of[w] for w in ids if w in code_of)
        return PointIndex(np.column_stack((x, y))), np.unique(np.array(keys, dtype=np.int64))

    def _build_graph(self) -> None:
        """Ramp kinds, along-road distances and curvature per piece, from :class:`RoadGraph`."""
        cfg = self.config
        graph = RoadGraph(self._ways, self._way_xy, cfg.highway_types, cfg.link_types,
                          [i.id for i in self._urban], cap_m=cfg.lookahead_cap_m)
        self.graph = graph
        n_ways = len(self._ways)
        #: highway node -> the link way (OSM id) that leaves or joins the highway there
        self._link_at_node: dict[int, int] = {}
        for part in graph.parts:
            if self._way_link[part.way]:
                for node in (int(part.nodes[0]), int(part.nodes[-1])):
                    if node in graph.highway_nodes:
                        self._link_at_node.setdefault(node, int(self._way_id[part.way]))
        # ramp kind per way and direction: 0 none, 1 on, 2 off; its highway node and way
        self._ramp = np.zeros((n_ways, 2), dtype=np.int8)
        self._ramp_node = np.full((n_ways, 2), -1, dtype=np.int64)
        self._ramp_rule: dict[tuple[int, int], str] = {}
        for w in np.flatnonzero(self._way_link):
            for col, sign in ((0, 1), (1, -1)):
                info = graph.ramp_kind(int(w), sign)
                if info is None:
                    continue
                kind, rule, node, _hw = info
                self._ramp[w, col] = 1 if kind == ON else 2 if kind == OFF else 0
                self._ramp_node[w, col] = node
                self._ramp_rule[(int(w), col)] = rule
        way, k = self._seg_way, self._seg_k
        self._dist: dict[str, tuple[np.ndarray, ...]] = {}
        for kind in ("junction", "diverge", "merge"):
            per_way = graph.distances[kind]
            cols = []
            for attr in ("next_s", "prev_ahead_s", "prev_behind_s", "next_behind_s", "next_node",
                         "prev_ahead_node", "prev_behind_node", "next_behind_node"):
                cat = np.concatenate([getattr(per_way[w], attr) for w in range(n_ways)])
                offset = np.concatenate([[0], np.cumsum([len(per_way[w].next_s) for w in range(n_ways)])])
                cols.append(cat[offset[way] + k])
            self._dist[kind] = tuple(cols)
        # curvature ahead of each piece's midpoint, in both directions
        look = cfg.curvature_lookahead_m
        curv = np.zeros((len(way), 2))
        mid = self._seg_s0 + self._seg_len / 2
        heading = np.arctan2(self._seg_uy, self._seg_ux)
        for p in range(len(way)):
            owner = int(way[p])
            for col, sign in ((0, 1), (1, -1)):
                if sign == -1 and self._way_oneway[owner]:
                    continue
                here = heading[p] if sign == 1 else heading[p] + math.pi
                there = graph.heading_ahead(owner, sign, float(mid[p]), look)
                curv[p, col] = ((there - here + math.pi) % (2 * math.pi) - math.pi) / look
        self._curv = curv

    # ---- vectorised core ----------------------------------------------------------------------

    def _candidates(self, xy: np.ndarray, heading: np.ndarray) -> _Match:
        cfg = self.config
        k = min(cfg.candidates, len(self._seg_way))
        _, cand = self._seg_tree.query(xy, k=k)
        cand = cand.reshape(len(xy), k)
        px = xy[:, 0:1] - self._seg_ax[cand]  # (N, k) vehicle relative to segment start
        py = xy[:, 1:2] - self._seg_ay[cand]
        ux, uy = self._seg_ux[cand], self._seg_uy[cand]
        along = np.clip(px * ux + py * uy, 0.0, self._seg_len[cand])
        dist = np.sqrt((px - along * ux) ** 2 + (py - along * uy) ** 2)
        # cos/sin of (vehicle heading - segment heading) without trigonometry on N*k values.
        ch, sh = np.cos(heading)[:, None], np.sin(heading)[:, None]
        cos_dh = ch * ux + sh * uy
        sin_dh = sh * ux - ch * uy
        penalty = np.where(self._seg_oneway[cand], (1.0 - cos_dh) / 2.0, np.abs(sin_dh))
        cost = dist + cfg.heading_weight_m * np.nan_to_num(penalty, nan=0.0)
        return _Match(cand, dist, cost, self._way_code[self._seg_way[cand]])

    def _pick(self, match: _Match, prev_code: np.ndarray) -> np.ndarray:
        """Column of the chosen candidate per row, the way of code *prev_code* (-1: none) sticky."""
        cost = match.cost - self.config.match_stickiness_m * (match.code == prev_code[:, None])
        return np.argmin(cost, axis=1)

    def _chosen_code(self, match: _Match, col: np.ndarray) -> np.ndarray:
        rows = np.arange(len(col))
        code = match.code[rows, col]
        return np.where(match.dist[rows, col] <= self.config.max_match_distance_m, code, -1)

    def _pick_sequential(self, match: _Match, first_prev: int) -> np.ndarray:
        """Columns as ``update`` chooses them frame after frame (each frame's match is the next's
        sticky way): a fixed point of guesses, every round settling at least one more frame."""
        n = len(match.cost)
        prev = np.full(n, -1, dtype=np.int64)
        col = self._pick(match, prev)
        settled = 0
        while True:
            want = np.concatenate([[first_prev], self._chosen_code(match, col)[:-1]])
            wrong = np.flatnonzero(want[settled:] != prev[settled:])
            if not len(wrong):
                return col
            settled += int(wrong[0])
            prev[settled:] = want[settled:]
            col[settled:] = self._pick(_Match(*(a[settled:] for a in (match.cand, match.dist, match.cost,
                                                                      match.code))), prev[settled:])
            settled += 1 if settled < n and want[settled] == prev[settled] else 0

    def _nearest_node(
        self, xy: np.ndarray, way: np.ndarray, reach: float, incident_only: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Nearest urban node within `reach` that counts for the matched way; (-1, inf) when none."""
        tree, keys = self._urban_tree, self._urban_keys
        n = len(xy)
        if tree is None:
            return np.full(n, _NO_INDEX), np.full(n, math.inf)
        k = min(_NODE_CANDIDATES, tree.n)
        dist, idx = tree.query(xy, k=k, distance_upper_bound=reach)
        dist, idx = dist.reshape(n, k), idx.reshape(n, k)
        found = idx < tree.n
        code = np.where(way >= 0, self._way_code[np.maximum(way, 0)], -1)
        key = np.where(found, idx, 0) * self._n_codes + code[:, None]
        if len(keys):
            pos = np.minimum(np.searchsorted(keys, key), len(keys) - 1)
            incident = (keys[pos] == key) & (code[:, None] >= 0)
        else:
            incident = np.zeros(key.shape, dtype=bool)
        counts = found & (incident | ~incident_only[:, None])
        dist = np.where(counts, dist, math.inf)
        best = np.argmin(dist, axis=1)
        rows = np.arange(n)
        best_dist = dist[rows, best]
        return np.where(np.isfinite(best_dist), idx[rows, best], _NO_INDEX), best_dist

    def _locate(self, xy: np.ndarray, heading: np.ndarray, match: _Match, col: np.ndarray,
                inter_reach: float) -> _Located:
        """Everything about N matched positions that does not depend on the hysteresis state."""
        cfg = self.config
        rows = np.arange(len(xy))
        piece = match.cand[rows, col]
        match_distance = match.dist[rows, col]
        way = np.where(match_distance <= cfg.max_match_distance_m, self._seg_way[piece], _NO_INDEX)
        matched = way >= 0
        safe = np.maximum(way, 0)
        fenced = np.where(matched, self._way_fenced[safe], True)
        inter, inter_d = self._nearest_node(xy, way, inter_reach, fenced)
        # direction of travel: the geometry's on a oneway, else the one nearer the heading
        ux, uy = self._seg_ux[piece], self._seg_uy[piece]
        cos_dh = np.cos(heading) * ux + np.sin(heading) * uy
        forward = self._seg_oneway[piece] | ~(cos_dh < 0)  # NaN heading: forward
        sign = np.where(forward, 1, -1)
        seg_heading = np.arctan2(uy, ux)
        road_heading = np.where(forward, seg_heading, seg_heading + math.pi)
        road_heading = (road_heading + math.pi) % (2 * math.pi) - math.pi
        heading_rel = (heading - road_heading + math.pi) % (2 * math.pi) - math.pi
        px, py = xy[:, 0] - self._seg_ax[piece], xy[:, 1] - self._seg_ay[piece]
        along = np.clip(px * ux + py * uy, 0.0, self._seg_len[piece])
        left = ux * py - uy * px  # signed offset, positive left of the geometry's direction
        lateral = np.where(forward, left, -left)
        s = self._seg_s0[piece] + along
        curvature = np.where(forward, self._curv[piece, 0], self._curv[piece, 1])

        def ahead(kind: str) -> tuple[np.ndarray, np.ndarray]:
            nxt, prev_a, _pb, _nb, n_node, pa_node, _pbn, _nbn = self._dist[kind]
            return np.where(forward, nxt[piece] - s, s - prev_a[piece]), np.where(
                forward, n_node[piece], pa_node[piece])

        def behind(kind: str) -> tuple[np.ndarray, np.ndarray]:
            _n, _pa, prev_b, next_b, _nn, _pan, pb_node, nb_node = self._dist[kind]
            return np.where(forward, s - prev_b[piece], next_b[piece] - s), np.where(
                forward, pb_node[piece], nb_node[piece])

        junction_ahead, _ = ahead("junction")
        diverge_ahead, diverge_node = ahead("diverge")
        merge_ahead, _ = ahead("merge")
        merge_behind, merge_node = behind("merge")
        nan = np.where(matched, 1.0, math.nan)
        inf = np.where(matched, 1.0, math.inf)
        return _Located(
            way, piece, match_distance, sign, inter, inter_d,
            road_heading * nan, heading_rel * nan, lateral * nan, curvature * nan,
            np.maximum(junction_ahead, 0) * inf, np.maximum(diverge_ahead, 0) * inf,
            np.maximum(merge_ahead, 0) * inf, np.maximum(merge_behind, 0) * inf,
            np.where(matched, diverge_node, -1), np.where(matched, merge_node, -1),
        )  # fmt: skip

    def _prepare(self, x: ArrayLike, y: ArrayLike, heading: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        xy = np.column_stack((np.asarray(x, dtype=float).ravel(), np.asarray(y, dtype=float).ravel()))
        h = np.broadcast_to(np.asarray(heading, dtype=float), (len(xy),)).ravel()
        # A missing position (NaN) matches nothing: moved far away it becomes Unknown.
        xy = np.where(np.isfinite(xy).all(axis=1, keepdims=True), xy, _FAR_AWAY_M)
        return xy, h

    # ---- the state ----------------------------------------------------------------------------

    def _zone(self, loc: _Located, i: int, previous: str | None) -> tuple[str, int, int]:
        """(state, reported urban node index or -1, ramp node id or -1) of row *i*, given the state held."""
        cfg = self.config
        w = int(loc.way[i])
        if w < 0:
            return UNKNOWN, -1, -1
        band = cfg.hysteresis_band_m
        reach = cfg.intersection_radius_m + (band if previous == INTERSECTION else 0.0)
        inter = int(loc.inter[i]) if loc.inter_distance[i] <= reach else -1
        link = bool(self._way_link[w])
        if inter >= 0 and not (link and cfg.link_beats_intersection):
            return INTERSECTION, inter, -1
        if link:
            col = 0 if loc.sign[i] > 0 else 1
            kind = self._ramp[w, col]
            state = cfg.on_ramp_state if kind == 1 else cfg.off_ramp_state
            return state, inter, int(self._ramp_node[w, col])
        if self._way_highway[w]:
            off_reach = cfg.diverge_zone_m + (band if previous == cfg.off_ramp_state else 0.0)
            on_reach = cfg.merge_zone_m + (band if previous == cfg.on_ramp_state else 0.0)
            off = loc.diverge_ahead[i] <= off_reach
            on = loc.merge_behind[i] <= on_reach
            if off and (not on or loc.diverge_ahead[i] <= loc.merge_behind[i]):
                return cfg.off_ramp_state, inter, int(loc.diverge_node[i])
            if on:
                return cfg.on_ramp_state, inter, int(loc.merge_node[i])
            return HIGHWAY, inter, -1
        return ROAD, inter, -1

    def _advance(self, t_ns: int, candidate: str) -> tuple[str, bool]:
        """Hysteresis in time (dwell): the reported state after a candidate at *t_ns*, and changed."""
        previous = self._state
        if previous is None or candidate == previous:
            self._pending = None
            self._state = candidate
        elif self._pending is None or self._pending[0] != candidate:
            self._pending = (candidate, t_ns)
        if self._pending is not None and t_ns - self._pending[1] >= self.config.min_dwell_s * 1e9:
            self._state, self._pending = self._pending[0], None
        assert self._state is not None
        return self._state, previous is not None and self._state != previous

    def _basis(self, loc: _Located, i: int, state: str, inter: int, ramp_node: int) -> str:
        w = int(loc.way[i])
        if w < 0:
            return f"Unknown: no road within {self.config.max_match_distance_m:g} m"
        way = self._ways[w]
        name = f" '{way.name or way.ref}'" if (way.name or way.ref) else ""
        on = f"{way.highway} {way.id}{name}"
        if state == INTERSECTION:
            node = self._urban[inter]
            return (f"Intersection: {loc.inter_distance[i]:.1f} m from junction node {node.id} "
                    f"(junction {node.junction_id}), on {on}")
        if state in self.config.ramp_states:
            if self._way_link[w]:
                col = 0 if loc.sign[i] > 0 else 1
                rule = self._ramp_rule.get((w, col), "")
                at = f" at node {ramp_node}" if ramp_node >= 0 else ""
                return f"{state}: on {on}, which {rule}{at}"
            if state == self.config.off_ramp_state:
                return (f"{state}: on {on}, {loc.diverge_ahead[i]:.0f} m before diverge node {ramp_node} "
                        f"(zone {self.config.diverge_zone_m:g} m)")
            return (f"{state}: on {on}, {loc.merge_behind[i]:.0f} m after merge node {ramp_node} "
                    f"(zone {self.config.merge_zone_m:g} m)")
        return f"{state}: on {on}"

    def _ramp_way(self, loc: _Located, i: int, state: str, ramp_node: int) -> int:
        """The link of a ramp state: the matched link, or the link leaving / joining at the node."""
        w = int(loc.way[i])
        if w < 0 or state not in self.config.ramp_states:
            return -1
        if self._way_link[w]:
            return int(self._way_id[w])
        return self._link_at_node.get(ramp_node, -1)

    # ---- public API ---------------------------------------------------------------------------

    def classify_many(self, x: ArrayLike, y: ArrayLike, heading: ArrayLike) -> dict[str, np.ndarray]:
        """RC for N positions at once, no hysteresis (each position judged alone).

        Returns arrays of shape (N,): ``state`` (object, str), ``way_id`` (int64, -1 unmatched),
        ``match_distance_m``, ``intersection_id`` (int64, -1 none), ``intersection_distance_m``.
        """
        xy_all, heading_all = self._prepare(x, y, heading)
        names = ("state", "way_id", "match_distance_m", "intersection_id", "intersection_distance_m")
        parts: list[tuple[np.ndarray, ...]] = []
        for start in range(0, len(xy_all), _CHUNK):
            xy, h = xy_all[start : start + _CHUNK], heading_all[start : start + _CHUNK]
            match = self._candidates(xy, h)
            col = self._pick(match, np.full(len(xy), -1, dtype=np.int64))
            loc = self._locate(xy, h, match, col, self.config.intersection_radius_m)
            zones = [self._zone(loc, i, None) for i in range(len(xy))]
            state = np.array([z[0] for z in zones], dtype=object)
            inter = np.array([z[1] for z in zones], dtype=np.int64)
            way_id = np.where(loc.way >= 0, self._way_id[np.maximum(loc.way, 0)], -1)
            parts.append((state, way_id, loc.match_distance, self._urban_ids[inter],
                          np.where(inter >= 0, loc.inter_distance, math.inf)))
        if not parts:
            return {name: np.empty(0) for name in names}
        return {name: np.concatenate([p[i] for p in parts]) for i, name in enumerate(names)}

    def update(self, t_ns: int, x: float, y: float, heading_rad: float) -> RcDecision:
        """RC at one filtered position (local metres) and heading (rad CCW from east), with hysteresis."""
        cfg = self.config
        xy, h = self._prepare([x], [y], [heading_rad])
        match = self._candidates(xy, h)
        prev = self._way_code[self._way] if self._way != _NO_INDEX else -1
        col = self._pick(match, np.array([prev], dtype=np.int64))
        loc = self._locate(xy, h, match, col, cfg.intersection_radius_m + cfg.hysteresis_band_m)
        return self._step(loc, 0, t_ns)

    def update_many(self, t_ns: ArrayLike, x: ArrayLike, y: ArrayLike, heading: ArrayLike) -> RoadBlock:
        """:meth:`update` for B consecutive frames (arrays (B,)); NaN x or y = no position: no update
        that frame (the state is kept). Equal to calling ``update`` frame by frame."""
        cfg = self.config
        t = np.asarray(t_ns, dtype=np.int64).ravel()
        xa, ya = np.asarray(x, dtype=float).ravel(), np.asarray(y, dtype=float).ravel()
        if not len(t) == len(xa) == len(ya):
            raise ValueError(
                f"update_many needs arrays of one length: t_ns {len(t)}, x {len(xa)}, y {len(ya)}")
        ha = np.broadcast_to(np.asarray(heading, dtype=float), xa.shape).ravel()
        valid = np.isfinite(xa) & np.isfinite(ya)
        loc = None
        if valid.any():
            xy, h = self._prepare(xa[valid], ya[valid], ha[valid])
            match = self._candidates(xy, h)
            first = int(self._way_code[self._way]) if self._way != _NO_INDEX else -1
            col = self._pick_sequential(match, first)
            loc = self._locate(xy, h, match, col, cfg.intersection_radius_m + cfg.hysteresis_band_m)
        n = len(t)
        state = np.empty(n, dtype=object)
        basis = np.full(n, "", dtype=object)
        changed = np.zeros(n, dtype=bool)
        inter = np.full(n, -1, dtype=np.int64)
        ramp_node = np.full(n, -1, dtype=np.int64)
        ramp_way = np.full(n, -1, dtype=np.int64)
        j = 0
        for i, ok in enumerate(valid.tolist()):  # the sequential part: band, stickiness, dwell
            if not ok:
                state[i] = self._state or UNKNOWN
                continue
            assert loc is not None
            candidate, inter[i], ramp_node[i] = self._zone(loc, j, self._state)
            self._way = int(loc.way[j])
            state[i], changed[i] = self._advance(int(t[i]), candidate)
            if state[i] == candidate:
                basis[i] = self._basis(loc, j, state[i], int(inter[i]), int(ramp_node[i]))
            else:
                basis[i] = f"{state[i]}: held for the dwell time ({candidate} at this position)"
            ramp_way[i] = self._ramp_way(loc, j, candidate, int(ramp_node[i]))
            j += 1
        return self._block(valid, loc, state, basis, changed, inter, ramp_node, ramp_way)

    def _block(
        self, valid: np.ndarray, loc: _Located | None, state: np.ndarray, basis: np.ndarray,
        changed: np.ndarray, inter: np.ndarray, ramp_node: np.ndarray, ramp_way: np.ndarray,
    ) -> RoadBlock:
        """Assemble a RoadBlock: the per-frame results and the located quantities, as arrays."""
        n = len(valid)

        def put(values: np.ndarray | None, fill: object, dtype: object) -> np.ndarray:
            out = np.full(n, fill, dtype=dtype)  # type: ignore[call-overload]
            if values is not None:
                out[valid] = values
            return out

        way = loc.way if loc is not None else None
        found = inter >= 0
        way_id = None if way is None else np.where(way >= 0, self._way_id[np.maximum(way, 0)], -1)
        return RoadBlock(
            updated=valid.copy(), state=state, changed=changed,
            intersection_id=np.where(found, self._urban_ids[inter], -1),
            intersection_distance_m=np.where(found, put(None if loc is None else loc.inter_distance, math.inf,
                                                        float), math.inf),
            way_id=put(way_id, -1, np.int64),
            way_type=put(None if way is None else self._way_type_obj[way], "", object),
            way_name=put(None if way is None else self._way_name_obj[way], "", object),
            match_distance_m=put(None if loc is None else loc.match_distance, math.inf, float),
            junction_id=np.where(found, self._urban_junction[inter], -1),
            ramp_node_id=ramp_node, basis=basis, ramp_way_id=ramp_way,
            road_heading_rad=put(None if loc is None else loc.road_heading, math.nan, float),
            heading_rel_rad=put(None if loc is None else loc.heading_rel, math.nan, float),
            lateral_offset_m=put(None if loc is None else loc.lateral, math.nan, float),
            curvature_ahead=put(None if loc is None else loc.curvature, math.nan, float),
            junction_ahead_m=put(None if loc is None else loc.junction_ahead, math.inf, float),
            diverge_ahead_m=put(None if loc is None else loc.diverge_ahead, math.inf, float),
            merge_ahead_m=put(None if loc is None else loc.merge_ahead, math.inf, float),
            merge_behind_m=put(None if loc is None else loc.merge_behind, math.inf, float),
        )  # fmt: skip

    def _step(self, loc: _Located, i: int, t_ns: int) -> RcDecision:
        """One frame of the sequential part: zone with the band of the state held, stickiness, dwell."""
        candidate, inter, ramp_node = self._zone(loc, i, self._state)
        self._way = int(loc.way[i])
        state, changed = self._advance(t_ns, candidate)
        way_index = int(loc.way[i])
        way = self._ways[way_index] if way_index >= 0 else None
        node = self._urban[inter] if inter >= 0 else None
        if state == candidate:
            basis = self._basis(loc, i, state, inter, ramp_node)
        else:
            basis = f"{state}: held for the dwell time ({candidate} at this position)"
        ramp_way = self._ramp_way(loc, i, candidate, ramp_node)
        return RcDecision(
            state=state,
            intersection_id=node.id if node else None,
            intersection_distance_m=float(loc.inter_distance[i]) if node else math.inf,
            way_id=way.id if way else None,
            way_type=way.highway if way else "",
            way_name=(way.name or way.ref) if way else "",
            changed=changed,
            match_distance_m=float(loc.match_distance[i]),
            junction_id=node.junction_id if node else None,
            ramp_node_id=ramp_node if ramp_node >= 0 else None,
            basis=basis,
            ramp_way_id=ramp_way if ramp_way >= 0 else None,
            road_heading_rad=float(loc.road_heading[i]),
            heading_rel_rad=float(loc.heading_rel[i]),
            lateral_offset_m=float(loc.lateral[i]),
            curvature_ahead=float(loc.curvature[i]),
            junction_ahead_m=float(loc.junction_ahead[i]),
            diverge_ahead_m=float(loc.diverge_ahead[i]),
            merge_ahead_m=float(loc.merge_ahead[i]),
            merge_behind_m=float(loc.merge_behind[i]),
        )

    def indexed_segments(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The matched-against segments: start (M, 2), end (M, 2) in local metres, OSM way id (M,)."""
        return self._seg_a.copy(), self._seg_b.copy(), self._way_id[self._seg_way]

    def reset(self) -> None:
        """Forget the hysteresis state (a new drive, or a long GPS gap)."""
        self._state, self._way, self._pending = None, _NO_INDEX, None
