"""The roadway condition state (RCS): RC(t) from the filtered position, heading and the road map.

Per position, in local metres of a :class:`geo.projection.LocalProjection`:

1. **Map matching**: the road segment with the least cost ``distance + heading_weight_m * penalty``,
   where ``penalty`` is ``|sin(dheading)|`` on a two-way road (either direction of travel fits) and
   ``(1 - cos(dheading)) / 2`` on a oneway (driving against it costs the full weight). That is what
   chooses between parallel roads: the two carriageways of a motorway, a link beside it, a frontage
   road. Candidates come from a cKDTree over the midpoints of segments cut to <= ``densify_m``;
   only the ``candidates`` nearest are scored, never all ways.
2. **The state**, first rule that applies:
   * ``Unknown`` when no road lies within ``max_match_distance_m`` (off the map or off-road);
   * ``Intersection`` within ``intersection_radius_m`` of an urban junction node (see
     :mod:`geo.osm_map`). On a highway, a ramp, a bridge or in a tunnel the junction counts only if
     the matched way is one of its ways: a motorway over a roundabout is not at the roundabout;
   * ``Ramp`` (``ramp_state``) on a link of a highway type (motorway_link, trunk_link), or on the
     highway within ``ramp_zone_m`` of a node where such a link joins it (Enter/Exit Highway);
   * ``Highway`` on a way of ``highway_types``;
   * ``Road`` otherwise.
3. **Hysteresis** (``update`` only): a zone is entered at its radius and left at radius +
   ``hysteresis_band_m``; the previously matched way gets a ``match_stickiness_m`` bonus; a new
   state must persist ``min_dwell_s`` before it is reported (0 = at once).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.spatial import cKDTree

from geo.osm_map import Intersection, RoadMap
from geo.projection import LocalProjection

logger = logging.getLogger(__name__)

INTERSECTION = "Intersection"
ROAD = "Road"
HIGHWAY = "Highway"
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
    ramp_state: str = "Ramp"
    ramp_zone_m: float = 150.0  # on the highway, around the node where a link joins it
    hysteresis_band_m: float = 5.0  # leave a zone at radius + band
    min_dwell_s: float = 0.0  # a new state must last this long before it is reported
    heading_weight_m: float = 15.0  # cost of a perpendicular (two-way) / opposite (oneway) heading
    match_stickiness_m: float = 2.0  # bonus of the previously matched way in update()
    max_match_distance_m: float = 50.0
    include_minor_intersections: bool = True  # driveway / car-park entrances count as junctions
    # On a motorway/trunk link, Ramp wins over Intersection at the link's terminal junction: the
    # first and last ramp steps (where EnterHighway starts and ExitHighway ends) lie there.
    link_beats_intersection: bool = True
    densify_m: float = 10.0
    candidates: int = 12

    def __post_init__(self) -> None:
        for name in ("intersection_radius_m", "ramp_zone_m", "max_match_distance_m", "densify_m"):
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


@dataclass(frozen=True)
class RcDecision:
    """One RC decision and what it was based on (for the recording)."""

    state: str
    intersection_id: int | None  # nearest junction node that counts (within radius + band), else None
    intersection_distance_m: float  # to that node; inf when none
    way_id: int | None  # matched OSM way; None when state is Unknown
    way_type: str
    way_name: str
    changed: bool  # state differs from the previous update's
    match_distance_m: float = math.inf
    junction_id: int | None = None
    ramp_node_id: int | None = None  # link/highway merge node that made the state Ramp


@dataclass(frozen=True)
class _Batch:
    """Vectorised matching and zone results for N positions."""

    way: np.ndarray  # (N,) index into _ways, -1 when unmatched
    match_distance: np.ndarray
    inter: np.ndarray  # (N,) index into the junction-node table, -1 when none within reach
    inter_distance: np.ndarray
    ramp_node: np.ndarray  # (N,) index into ramp nodes, -1 when none applies
    ramp_distance: np.ndarray


class RoadwayClassifier:
    """RC(t) for one drive: ``update`` with hysteresis, ``classify_many`` without."""

    def __init__(self, road_map: RoadMap, projection: LocalProjection, config: RcsConfig | None = None):
        self.road_map = road_map
        self.projection = projection
        self.config = config or RcsConfig()
        self._build_segments()
        self._build_junctions()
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
        starts, ends, owner = [], [], []
        for index, way in enumerate(ways):
            x, y = self.projection.to_local(way.lat, way.lon)
            a = np.column_stack((x[:-1], y[:-1]))
            b = np.column_stack((x[1:], y[1:]))
            pieces = np.maximum(1, np.ceil(np.hypot(*(b - a).T) / cfg.densify_m)).astype(int)
            # Cut each segment into `pieces` equal parts so midpoints are <= densify_m / 2 apart.
            rep_a, rep_b = np.repeat(a, pieces, axis=0), np.repeat(b, pieces, axis=0)
            k = np.concatenate([np.arange(p) for p in pieces])[:, None]
            n = np.repeat(pieces, pieces)[:, None]
            starts.append(rep_a + (rep_b - rep_a) * (k / n))
            ends.append(rep_a + (rep_b - rep_a) * ((k + 1) / n))
            owner.append(np.full(len(k), index))
        self._seg_a = np.concatenate(starts)
        self._seg_b = np.concatenate(ends)
        self._seg_way = np.concatenate(owner)
        d = self._seg_b - self._seg_a
        length = np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-9)
        # Flat per-segment columns: gathering 1-D arrays is what makes classify_many fast.
        self._seg_ax, self._seg_ay = self._seg_a[:, 0].copy(), self._seg_a[:, 1].copy()
        self._seg_ux, self._seg_uy = d[:, 0] / length, d[:, 1] / length  # unit direction = (cos, sin) heading
        self._seg_len = length
        self._seg_oneway = np.array([w.oneway for w in ways])[self._seg_way]
        self._seg_tree = cKDTree((self._seg_a + self._seg_b) / 2)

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
        ramps = [
            i
            for i in self.road_map.intersections
            if set(i.way_types) <= controlled
            and set(i.way_types) & set(cfg.highway_types)
            and set(i.way_types) & set(cfg.link_types)
        ]
        self._urban = urban
        self._ramps = ramps
        self._urban_tree, self._urban_keys = self._node_table(urban, junction_ways, by_junction=True)
        self._ramp_tree, self._ramp_keys = self._node_table(ramps, junction_ways, by_junction=False)
        logger.debug(
            "RCS index: %d segments, %d junction nodes, %d ramp nodes",
            len(self._seg_way),
            len(urban),
            len(ramps),
        )

    def _node_table(
        self, nodes: list[Intersection], junction_ways: dict[int, set[int]], by_junction: bool
    ) -> tuple[cKDTree | None, np.ndarray]:
        """KD-tree of node positions, and sorted (node index, way id) keys for incidence tests."""
        if not nodes:
            return None, np.empty(0, dtype=np.int64)
        x, y = self.projection.to_local([n.lat for n in nodes], [n.lon for n in nodes])
        code_of = dict(zip(self._way_id.tolist(), self._way_code.tolist(), strict=True))
        keys: list[int] = []
        for index, node in enumerate(nodes):
            ids = junction_ways[node.junction_id] if by_junction else set(node.way_ids)
            keys.extend(index * self._n_codes + code_of[w] for w in ids if w in code_of)
        return cKDTree(np.column_stack((x, y))), np.unique(np.array(keys, dtype=np.int64))

    # ---- vectorised core ----------------------------------------------------------------------

    def _match(self, xy: np.ndarray, heading: np.ndarray, sticky_way: int) -> tuple[np.ndarray, np.ndarray]:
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
        way = self._seg_way[cand]
        if sticky_way != _NO_INDEX:
            cost = cost - cfg.match_stickiness_m * (self._way_code[way] == self._way_code[sticky_way])
        best = np.argmin(cost, axis=1)
        rows = np.arange(len(xy))
        best_way, best_dist = way[rows, best], dist[rows, best]
        best_way = np.where(best_dist <= cfg.max_match_distance_m, best_way, _NO_INDEX)
        return best_way, best_dist

    def _nearest_node(
        self,
        tree: cKDTree | None,
        keys: np.ndarray,
        xy: np.ndarray,
        way: np.ndarray,
        reach: float,
        incident_only: np.ndarray,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Nearest node within `reach` that counts for the matched way; (-1, inf) when none."""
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

    def _batch(
        self,
        xy: np.ndarray,
        heading: np.ndarray,
        inter_reach: float,
        ramp_reach: float,
        sticky_way: int = _NO_INDEX,
    ) -> _Batch:
        # A missing position (NaN) matches nothing: moved far away it becomes Unknown.
        xy = np.where(np.isfinite(xy).all(axis=1, keepdims=True), xy, _FAR_AWAY_M)
        way, match_distance = self._match(xy, heading, sticky_way)
        matched = way >= 0
        safe = np.maximum(way, 0)
        fenced = np.where(matched, self._way_fenced[safe], True)
        inter, inter_d = self._nearest_node(self._urban_tree, self._urban_keys, xy, way, inter_reach, fenced)
        on_highway = matched & self._way_highway[safe]
        ramp, ramp_d = self._nearest_node(
            self._ramp_tree, self._ramp_keys, xy, way, ramp_reach, np.ones(len(xy), dtype=bool)
        )
        ramp = np.where(on_highway, ramp, _NO_INDEX)
        return _Batch(way, match_distance, inter, inter_d, ramp, np.where(on_highway, ramp_d, math.inf))

    def _states(self, batch: _Batch) -> np.ndarray:
        safe = np.maximum(batch.way, 0)
        matched = batch.way >= 0
        state = np.full(len(batch.way), ROAD, dtype=object)
        state[matched & self._way_highway[safe]] = HIGHWAY
        state[matched & (self._way_link[safe] | (batch.ramp_node >= 0))] = self.config.ramp_state
        at_junction = matched & (batch.inter >= 0)
        if self.config.link_beats_intersection:
            at_junction &= ~self._way_link[safe]
        state[at_junction] = INTERSECTION
        state[~matched] = UNKNOWN
        return state

    # ---- public API ---------------------------------------------------------------------------

    def classify_many(self, x: ArrayLike, y: ArrayLike, heading: ArrayLike) -> dict[str, np.ndarray]:
        """RC for N positions at once, no hysteresis (each position judged alone).

        Returns arrays of shape (N,): ``state`` (object, str), ``way_id`` (int64, -1 unmatched),
        ``match_distance_m``, ``intersection_id`` (int64, -1 none), ``intersection_distance_m``.
        """
        xy_all = np.column_stack((np.asarray(x, dtype=float).ravel(), np.asarray(y, dtype=float).ravel()))
        heading_all = np.broadcast_to(np.asarray(heading, dtype=float), (len(xy_all),)).ravel()
        cfg = self.config
        parts: list[tuple[np.ndarray, ...]] = []
        urban_ids = np.array([i.id for i in self._urban] + [-1], dtype=np.int64)
        for start in range(0, len(xy_all), _CHUNK):
            xy = xy_all[start : start + _CHUNK]
            batch = self._batch(
                xy, heading_all[start : start + _CHUNK], cfg.intersection_radius_m, cfg.ramp_zone_m
            )
            way_id = np.where(batch.way >= 0, self._way_id[np.maximum(batch.way, 0)], -1)
            parts.append(
                (
                    self._states(batch),
                    way_id,
                    batch.match_distance,
                    urban_ids[batch.inter],
                    batch.inter_distance,
                )
            )
        names = ("state", "way_id", "match_distance_m", "intersection_id", "intersection_distance_m")
        if not parts:
            return {name: np.empty(0) for name in names}
        return {name: np.concatenate([p[i] for p in parts]) for i, name in enumerate(names)}

    def update(self, t_ns: int, x: float, y: float, heading_rad: float) -> RcDecision:
        """RC at one filtered position (local metres) and heading (rad CCW from east), with hysteresis."""
        cfg = self.config
        band_inter = cfg.hysteresis_band_m if self._state == INTERSECTION else 0.0
        band_ramp = cfg.hysteresis_band_m if self._state == cfg.ramp_state else 0.0
        batch = self._batch(
            np.array([[x, y]], dtype=float),
            np.array([heading_rad], dtype=float),
            cfg.intersection_radius_m + band_inter,
            cfg.ramp_zone_m + band_ramp,
            self._way,
        )
        candidate = str(self._states(batch)[0])
        self._way = int(batch.way[0])
        previous = self._state
        if previous is None or candidate == previous:
            self._pending = None
            self._state = candidate
        elif self._pending is None or self._pending[0] != candidate:
            self._pending = (candidate, t_ns)
        if self._pending is not None and t_ns - self._pending[1] >= cfg.min_dwell_s * 1e9:
            self._state, self._pending = self._pending[0], None
        state = self._state
        assert state is not None  # set on the first update
        return self._decision(batch, state, changed=previous is not None and state != previous)

    def _decision(self, batch: _Batch, state: str, changed: bool) -> RcDecision:
        way_index, inter, ramp = int(batch.way[0]), int(batch.inter[0]), int(batch.ramp_node[0])
        way = self._ways[way_index] if way_index >= 0 else None
        node = self._urban[inter] if inter >= 0 else None
        return RcDecision(
            state=state,
            intersection_id=node.id if node else None,
            intersection_distance_m=float(batch.inter_distance[0]),
            way_id=way.id if way else None,
            way_type=way.highway if way else "",
            way_name=(way.name or way.ref) if way else "",
            changed=changed,
            match_distance_m=float(batch.match_distance[0]),
            junction_id=node.junction_id if node else None,
            ramp_node_id=self._ramps[ramp].id if ramp >= 0 else None,
        )

    def indexed_segments(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The matched-against segments: start (M, 2), end (M, 2) in local metres, OSM way id (M,)."""
        return self._seg_a.copy(), self._seg_b.copy(), self._way_id[self._seg_way]

    def reset(self) -> None:
        """Forget the hysteresis state (a new drive, or a long GPS gap)."""
        self._state, self._way, self._pending = None, _NO_INDEX, None
