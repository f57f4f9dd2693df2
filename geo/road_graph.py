"""The road network as a graph of directed ways: ramp direction and distances along the road.

The map (:mod:`geo.osm_map`) stores each way in its travel order (oneway) or in file order
(two-way). Here every way becomes one **directed part** per direction it may be driven (a oneway:
one, a two-way road: two), and each part knows, at its exit node, which part the road continues
on (:meth:`RoadGraph.successor`) and, at its entry node, which part it came from
(:meth:`RoadGraph.predecessor`): among the parts leaving (arriving at) that node, other than the
same way driven back, the one of the same road class (highway / link / other) with the smallest
change of heading. That is "the road ahead" for distances and curvature.

**Ramp direction** (:func:`RoadGraph.ramp_kind`), for a link way (``motorway_link``,
``trunk_link``) driven in a given direction: it is an **on-ramp** when the chain of links ahead of
it reaches a highway way (motorway / trunk) and the chain behind it does not come from one; an
**off-ramp** when the chain behind comes from a highway and the chain ahead does not reach one. A
link that does both (a motorway-to-motorway connector) is an off-ramp while the highway behind is
nearer than the one ahead, then an on-ramp. A link that does neither in the map (cut by the
extract's edge, or linking local roads) is judged by geometry: an on-ramp when its exit is nearer
to a highway way than its entry.

**Distances along the road** (metres, from any point of a way in a direction of travel, over the
parts ahead/behind up to ``cap_m``; ``inf`` beyond): to the next event node ahead and since the last
one behind, for three kinds of node: *junction* (an urban intersection node), *diverge* (a node of
a highway way where a link leaves it: an off-ramp's start) and *merge* (a node of a highway way
where a link joins it: an on-ramp's end).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np

from geo.osm_map import Way

ON, OFF = "on", "off"
EVENTS = ("junction", "diverge", "merge")
_CLASS_HIGHWAY, _CLASS_LINK, _CLASS_OTHER = 0, 1, 2


@dataclass(frozen=True, eq=False)
class _Part:
    way: int  # index into the ways
    sign: int  # +1 along the stored geometry, -1 against it
    nodes: np.ndarray  # (n,) node ids in travel order
    x: np.ndarray  # (n,) local metres in travel order
    y: np.ndarray
    cum: np.ndarray  # (n,) distance from the entry node
    node_list: list[int] = field(init=False)  # the node ids as Python ints, for set lookups

    def __post_init__(self) -> None:
        object.__setattr__(self, "node_list", self.nodes.tolist())

    @property
    def length(self) -> float:
        return float(self.cum[-1])

    def heading_out(self) -> float:
        return math.atan2(self.y[-1] - self.y[-2], self.x[-1] - self.x[-2])

    def heading_in(self) -> float:
        return math.atan2(self.y[1] - self.y[0], self.x[1] - self.x[0])


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2 * math.pi) - math.pi


@dataclass(frozen=True, eq=False)
class WayDistances:
    """Per way, per segment k (vertex k to k+1), along-way coordinates of the events around it.

    For an event kind: ``next_s[k]`` is the along-way distance (from the way's first vertex) of the
    first event at a vertex after k travelling forward (beyond the way's end: its length plus the
    distance on the parts ahead; inf when none within the cap); ``prev_ahead_s[k]`` the same for
    travelling backwards (a two-way way; the last event at a vertex <= k, or minus the distance on
    the parts ahead of the reversed way); ``prev_behind_s[k]`` the last event at a vertex <= k seen
    by a forward traveller (beyond the start: minus the distance on the parts behind);
    ``next_behind_s[k]`` the first event after k seen behind by a backward traveller.
    """

    next_s: np.ndarray
    prev_ahead_s: np.ndarray
    prev_behind_s: np.ndarray
    next_behind_s: np.ndarray
    #: the node ids of those events (-1 when none)
    next_node: np.ndarray
    prev_ahead_node: np.ndarray
    prev_behind_node: np.ndarray
    next_behind_node: np.ndarray


class RoadGraph:
    """Directed parts of the ways, their successors, ramp kinds and along-road distances."""

    def __init__(
        self,
        ways: Sequence[Way],
        xy: Sequence[tuple[np.ndarray, np.ndarray]],
        highway_types: Iterable[str],
        link_types: Iterable[str],
        junction_nodes: Iterable[int],
        cap_m: float = 400.0,
    ) -> None:
        self.ways = ways
        self.cap_m = cap_m
        highway, link = set(highway_types), set(link_types)
        self.way_class = np.array([
            _CLASS_HIGHWAY if w.highway in highway else _CLASS_LINK if w.highway in link else _CLASS_OTHER
            for w in ways
        ])
        self.parts: list[_Part] = []
        self.part_of: dict[tuple[int, int], int] = {}
        for i, (way, (x, y)) in enumerate(zip(ways, xy, strict=True)):
            for sign in (1,) if way.oneway else (1, -1):
                sl = slice(None, None, sign)
                px, py = np.asarray(x, float)[sl], np.asarray(y, float)[sl]
                cum = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(px), np.diff(py)))])
                self.part_of[(i, sign)] = len(self.parts)
                self.parts.append(_Part(i, sign, way.node_ids[sl], px, py, cum))
        self._leaving: dict[int, list[int]] = {}
        self._arriving: dict[int, list[int]] = {}
        for index, part in enumerate(self.parts):
            self._leaving.setdefault(int(part.nodes[0]), []).append(index)
            self._arriving.setdefault(int(part.nodes[-1]), []).append(index)
        on_highway = {int(n) for i, w in enumerate(ways) if self.way_class[i] == _CLASS_HIGHWAY
                      for n in w.node_ids}
        self.highway_nodes = frozenset(on_highway)
        self._successor = [self._best(p, self._leaving.get(int(p.nodes[-1]), []), ahead=True)
                           for p in self.parts]
        self._predecessor = [self._best(p, self._arriving.get(int(p.nodes[0]), []), ahead=False)
                             for p in self.parts]
        self.ramp_info = self._ramp_kinds()
        diverge: set[int] = set()
        merge: set[int] = set()
        for part in self.parts:
            if self.way_class[part.way] != _CLASS_LINK:
                continue
            entry, exit_ = int(part.nodes[0]), int(part.nodes[-1])
            if entry in on_highway:
                diverge.add(entry)
            if exit_ in on_highway:
                merge.add(exit_)
        self.events: dict[str, frozenset[int]] = {
            "junction": frozenset(int(n) for n in junction_nodes),
            "diverge": frozenset(diverge),
            "merge": frozenset(merge),
        }
        self.distances = {kind: [self._way_distances(i, self.events[kind]) for i in range(len(ways))]
                          for kind in EVENTS}

    # -- topology -----------------------------------------------------------------------------
    def _best(self, part: _Part, candidates: list[int], ahead: bool) -> int:
        """The continuing part: same class first, then the smallest change of heading; -1 if none."""
        best, key = -1, (9, 9.0)
        here = part.heading_out() if ahead else part.heading_in()
        for index in candidates:
            other = self.parts[index]
            if other.way == part.way:
                continue  # the same way driven back (or itself, a closed way)
            there = other.heading_in() if ahead else other.heading_out()
            k = (int(self.way_class[other.way] != self.way_class[part.way]), abs(_wrap(there - here)))
            if k < key:
                best, key = index, k
        return best

    def successor(self, part: int) -> int:
        return self._successor[part]

    def predecessor(self, part: int) -> int:
        return self._predecessor[part]

    def _link_reach(self, part: int, ahead: bool) -> tuple[float, int, int] | None:
        """Along the chain of links ahead (behind): (distance to the highway, node, highway way
        index) where it reaches one, else None. Follows every link branch (breadth first)."""
        start = self.parts[part]
        frontier = [(0.0, part)]
        seen = {part}
        while frontier:
            dist, index = frontier.pop(0)
            p = self.parts[index]
            node = int(p.nodes[-1] if ahead else p.nodes[0])
            length = p.length if index != part else 0.0
            if node in self.highway_nodes:
                ways = [q for q in (self._leaving if ahead else self._arriving).get(node, [])
                        if self.way_class[self.parts[q].way] == _CLASS_HIGHWAY]
                ways = ways or [q for q in (self._arriving if ahead else self._leaving).get(node, [])
                                if self.way_class[self.parts[q].way] == _CLASS_HIGHWAY]
                return dist + length, node, self.parts[ways[0]].way if ways else -1
            if dist > 5 * self.cap_m:
                continue
            nexts = (self._leaving if ahead else self._arriving).get(node, [])
            for q in nexts:
                other = self.parts[q]
                if q in seen or other.way == start.way or self.way_class[other.way] != _CLASS_LINK:
                    continue
                seen.add(q)
                frontier.append((dist + length, q))
        return None

    def _ramp_kinds(self) -> dict[int, tuple[str, str, int, int]]:
        """Per link part: (kind "on"/"off", rule, node where it meets the highway, highway way index)."""
        out: dict[int, tuple[str, str, int, int]] = {}
        highway_xy = [(p.x, p.y) for p in self.parts if self.way_class[p.way] == _CLASS_HIGHWAY]
        for index, part in enumerate(self.parts):
            if self.way_class[part.way] != _CLASS_LINK:
                continue
            ahead = self._link_reach(index, ahead=True)
            behind = self._link_reach(index, ahead=False)
            if ahead and not behind:
                out[index] = (ON, "leads onto the highway", ahead[1], ahead[2])
            elif behind and not ahead:
                out[index] = (OFF, "leaves the highway", behind[1], behind[2])
            elif ahead and behind:
                # connector: an off-ramp nearer the highway it left, then an on-ramp
                half = part.length / 2
                if behind[0] + half <= ahead[0] + half:
                    out[index] = (OFF, "connector, nearer the highway it leaves", behind[1], behind[2])
                else:
                    out[index] = (ON, "connector, nearer the highway it joins", ahead[1], ahead[2])
            else:
                d_in = _nearest(highway_xy, part.x[0], part.y[0])
                d_out = _nearest(highway_xy, part.x[-1], part.y[-1])
                kind = ON if d_out < d_in else OFF
                out[index] = (kind, "no link path to a highway in the map; by geometry", -1, -1)
        return out

    def ramp_kind(self, way: int, sign: int) -> tuple[str, str, int, int] | None:
        """(kind, rule, highway node, highway way index) of a link way driven in direction *sign*."""
        part = self.part_of.get((way, sign))
        if part is None:  # a oneway driven against its direction: take its own direction
            part = self.part_of.get((way, 1))
        return self.ramp_info.get(part) if part is not None else None

    # -- distances ----------------------------------------------------------------------------
    def _tail(self, part: int, events: frozenset[int], ahead: bool) -> tuple[float, int]:
        """(distance, node) from the part's exit (entry) node to the next (previous) event on the
        parts ahead (behind), not counting that node itself; (inf, -1) beyond the cap."""
        dist = 0.0
        index = part
        none = (math.inf, -1)
        for _ in range(1000):
            index = self._successor[index] if ahead else self._predecessor[index]
            if index < 0 or index == part:
                return none
            p = self.parts[index]
            nodes = p.node_list[1:] if ahead else p.node_list[-2::-1]
            # a set lookup per node: np.isin on these few-node arrays cost 0.4 s of a map's start-up
            j = next((k for k, node in enumerate(nodes) if node in events), -1)
            if j >= 0:
                step = p.cum[j + 1] if ahead else p.length - p.cum[len(p.nodes) - 2 - j]
                return (dist + float(step), nodes[j]) if dist + step <= self.cap_m else none
            dist += p.length
            if dist > self.cap_m:
                return none
        return none

    def _way_distances(self, way: int, events: frozenset[int]) -> WayDistances:
        w = self.ways[way]
        fwd = self.parts[self.part_of[(way, 1)]]
        cum = fwd.cum
        n = len(cum)
        is_event = [node in events for node in fwd.node_list]
        length = float(cum[-1])
        none = (math.inf, -1)
        tail_fwd = self._tail(self.part_of[(way, 1)], events, ahead=True)
        tail_back = self._tail(self.part_of[(way, 1)], events, ahead=False)
        rev = self.part_of.get((way, -1))
        tail_rev_ahead = self._tail(rev, events, ahead=True) if rev is not None else none
        tail_rev_back = self._tail(rev, events, ahead=False) if rev is not None else none
        m = max(n - 1, 0)
        next_s, next_behind_s, prev_ahead_s, prev_behind_s = (np.empty(m) for _ in range(4))
        next_node, next_behind_node, prev_ahead_node, prev_behind_node = (
            np.empty(m, np.int64) for _ in range(4))
        # next event at a vertex j >= k+1 (segment k), else beyond the way's end
        ahead = (length + tail_fwd[0], tail_fwd[1])
        behind = (length + tail_rev_back[0], tail_rev_back[1])
        for j in range(n - 1, 0, -1):
            if is_event[j]:
                ahead = behind = (float(cum[j]), int(w.node_ids[j]))
            next_s[j - 1], next_node[j - 1] = ahead
            next_behind_s[j - 1], next_behind_node[j - 1] = behind
        # last event at a vertex j <= k, else before the way's start
        ahead = (-tail_rev_ahead[0], tail_rev_ahead[1])
        behind = (-tail_back[0], tail_back[1])
        for k in range(n - 1):
            if is_event[k]:
                ahead = behind = (float(cum[k]), int(w.node_ids[k]))
            prev_ahead_s[k], prev_ahead_node[k] = ahead
            prev_behind_s[k], prev_behind_node[k] = behind
        return WayDistances(next_s, prev_ahead_s, prev_behind_s, next_behind_s,
                            next_node, prev_ahead_node, prev_behind_node, next_behind_node)

    def heading_ahead(self, way: int, sign: int, s: float, distance: float) -> float:
        """Road heading (rad) at *distance* ahead of along-way position *s*, following successors."""
        index = self.part_of.get((way, sign), self.part_of[(way, 1)])
        p = self.parts[index]
        pos = s if p.sign == 1 else p.length - s
        pos += distance
        for _ in range(100):
            if pos <= p.length or self._successor[index] < 0:
                k = int(np.clip(np.searchsorted(p.cum, min(pos, p.length)) - 1, 0, len(p.cum) - 2))
                return math.atan2(p.y[k + 1] - p.y[k], p.x[k + 1] - p.x[k])
            pos -= p.length
            index = self._successor[index]
            p = self.parts[index]
        return p.heading_out()


def _nearest(polylines: list[tuple[np.ndarray, np.ndarray]], x: float, y: float) -> float:
    if not polylines:
        return math.inf
    return min(float(np.min(np.hypot(px - x, py - y))) for px, py in polylines)
