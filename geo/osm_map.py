"""The road map: drivable OpenStreetMap ways and the intersections between them.

``RoadMap.load(path)`` reads an OSM PBF or XML file with osmium (one streaming pass, nodes before
ways as every OSM file orders them) and keeps only drivable ways (``DRIVABLE_HIGHWAYS``).

What an intersection is (see docs/GEO.md for the reasoning):

* The **degree** of a node is the number of drivable way *segments* incident at it: a node in the
  middle of a way adds 2, a way's first or last node adds 1. A road split into two ways at a node
  (tag changes) gives degree 2, a T junction 3, a crossing 4.
* A node is an **intersection** when its degree is >= 3. Two distinct roads crossing at a shared
  node always have degree 4, so the "distinct roads cross" rule is implied by the degree rule.
* Nodes whose incident segments are *all* ``service`` (parking aisles meeting driveways) are not
  intersections. Nodes where service roads meet exactly one public road (a driveway or car-park
  entrance) are kept but marked ``minor=True``, so the RCS can choose whether they count.
* ``kind``: "merge" when every incident way is motorway or motorway_link and both occur (a ramp
  joining or leaving the carriageway); "interchange" when every incident way is motorway or
  motorway_link but not that mix (link-to-link branches, carriageway splits); "urban" otherwise,
  including the ramp terminal where a link meets a local road (drivers stop and turn there).
* Dual carriageways and turn slips give several intersection nodes a few metres apart. Nodes
  within ``JUNCTION_CLUSTER_M`` of each other (single linkage) form one **junction**; each record
  carries ``junction_id`` (the smallest node id of its cluster). Records stay one per OSM node, so
  distances are measured to real junction nodes.

Ways cut by the edge of an extract reference nodes that are not in the file; such a way is split
into runs of consecutive present nodes (``part`` numbers them), so no false segment spans a gap.
Ways tagged ``oneway=-1`` are stored reversed, so geometry order is always the travel direction.
"""

from __future__ import annotations

import logging
import math
from collections import defaultdict
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from geo.errors import MapError
from geo.spatial import PointIndex

logger = logging.getLogger(__name__)

DRIVABLE_HIGHWAYS: frozenset[str] = frozenset(
    {
        "motorway",
        "motorway_link",
        "trunk",
        "trunk_link",
        "primary",
        "primary_link",
        "secondary",
        "secondary_link",
        "tertiary",
        "tertiary_link",
        "unclassified",
        "residential",
        "living_street",
        "service",
        "road",
    }
)
#: Controlled-access types used to tell interchanges and ramp merges from urban intersections.
MOTORWAY_TYPES: frozenset[str] = frozenset({"motorway", "motorway_link"})
#: Ways types that imply oneway=yes in OSM unless tagged otherwise.
IMPLIED_ONEWAY: frozenset[str] = frozenset({"motorway", "motorway_link"})
#: Intersection nodes closer than this (metres) belong to one physical junction.
JUNCTION_CLUSTER_M = 20.0

_EARTH_RADIUS_M = 6_371_008.8


@dataclass(frozen=True, eq=False)  # eq=False: arrays have no single truth value; identity is enough
class Way:
    """One drivable way (or one contiguous part of a way cut by the extract's edge)."""

    id: int
    highway: str
    lanes: int | None
    name: str
    ref: str
    oneway: bool
    lat: np.ndarray = field(repr=False)  # (N,) degrees, in travel order when oneway
    lon: np.ndarray = field(repr=False)
    node_ids: np.ndarray = field(repr=False)  # (N,) int64 OSM node ids
    bridge: bool = False
    tunnel: bool = False
    part: int = 0

    @property
    def grade_separated(self) -> bool:
        """On a bridge or in a tunnel: may pass over/under junctions it is not part of."""
        return self.bridge or self.tunnel


@dataclass(frozen=True)
class Intersection:
    """A junction node (see the module docstring for the definition)."""

    id: int  # the OSM node id
    lat: float
    lon: float
    kind: str  # "urban" | "interchange" | "merge"
    way_ids: tuple[int, ...]
    degree: int
    way_types: tuple[str, ...]  # highway types of the incident ways, sorted, unique
    names: tuple[str, ...]  # names (or refs) of the incident ways, sorted, unique, non-empty
    minor: bool = False  # service roads meeting a single public road (driveway, car-park entrance)
    junction_id: int = 0  # smallest node id of the physical junction this node belongs to


@dataclass(frozen=True)
class Bounds:
    min_lat: float
    min_lon: float
    max_lat: float
    max_lon: float

    def contains(self, lat: float, lon: float, margin_deg: float = 0.0) -> bool:
        return (
            self.min_lat - margin_deg <= lat <= self.max_lat + margin_deg
            and self.min_lon - margin_deg <= lon <= self.max_lon + margin_deg
        )


@dataclass(frozen=True, eq=False)
class RoadMap:
    """Drivable ways and intersections of one OSM file."""

    path: Path
    ways: tuple[Way, ...]
    intersections: tuple[Intersection, ...]
    bounds: Bounds

    @classmethod
    def load(cls, path: str | Path) -> RoadMap:
        """Read an OSM PBF or XML file; raises :class:`MapError` naming the file."""
        return cls.from_ways(read_ways(path))

    @classmethod
    def from_ways(cls, read: MapWays) -> RoadMap:
        """The map of ways already read (:func:`read_ways`): its intersections found."""
        intersections = _find_intersections(read.ways)
        logger.info("%s: %d ways, %d intersections", read.path, len(read.ways), len(intersections))
        return cls(path=read.path, ways=read.ways, intersections=intersections, bounds=read.bounds)

    def intersection_by_id(self, node_id: int) -> Intersection:
        for inter in self.intersections:
            if inter.id == node_id:
                return inter
        raise KeyError(node_id)


@dataclass(frozen=True, eq=False)
class MapWays:
    """The drivable ways of one OSM file and their bounds: enough to tell whether the map covers a
    drive, before its intersections are found (which costs more than reading it)."""

    path: Path
    ways: tuple[Way, ...]
    bounds: Bounds


def declared_bounds(path: str | Path) -> Bounds | None:
    """The area an OSM file declares in its header (XML ``<bounds>``, the PBF header's bbox), read
    without reading its data (a few ms); None when it declares none or cannot be read.

    A declared box is what the writer said, not what the data covers: use it only to rule a file
    out by a wide margin (``replay.setup.map_source``), never to choose one.
    """
    try:
        import osmium

        reader = osmium.io.Reader(str(path), osmium.osm.osm_entity_bits.NOTHING)
        try:
            box = reader.header().box()
        finally:
            reader.close()
    except (RuntimeError, OSError, ValueError):
        return None  # read_ways says what is wrong with the file
    if not box.valid():
        return None
    bottom_left, top_right = box.bottom_left, box.top_right
    return Bounds(bottom_left.lat, bottom_left.lon, top_right.lat, top_right.lon)


def read_ways(path: str | Path) -> MapWays:
    """The drivable ways of an OSM PBF or XML file; raises :class:`MapError` naming the file."""
    path = Path(path)
    if not path.is_file():
        raise MapError(f"{path}: map file not found")
    node_locations, raw_ways = _read_osm(path)
    ways = tuple(w for raw in raw_ways for w in _build_ways(raw, node_locations))
    if not ways:
        raise MapError(f"{path}: no drivable roads (highway=motorway..service) in the map file")
    all_lat = np.concatenate([w.lat for w in ways])
    all_lon = np.concatenate([w.lon for w in ways])
    bounds = Bounds(float(all_lat.min()), float(all_lon.min()), float(all_lat.max()), float(all_lon.max()))
    return MapWays(path, ways, bounds)


@dataclass(frozen=True)
class _RawWay:
    id: int
    tags: dict[str, str]
    refs: list[int]


def _read_osm(path: Path) -> tuple[dict[int, tuple[float, float]], list[_RawWay]]:
    nodes: dict[int, tuple[float, float]] = {}
    ways: list[_RawWay] = []
    try:
        import osmium  # imported here: a run without a map never pays for it

        for obj in osmium.FileProcessor(str(path), osmium.osm.NODE | osmium.osm.WAY):
            if isinstance(obj, osmium.osm.Node):
                if obj.location.valid():
                    nodes[obj.id] = (obj.location.lat, obj.location.lon)
            elif isinstance(obj, osmium.osm.Way) and obj.tags.get("highway") in DRIVABLE_HIGHWAYS:
                ways.append(_RawWay(obj.id, dict(obj.tags), [n.ref for n in obj.nodes]))
    except (RuntimeError, OSError, ValueError) as err:
        raise MapError(f"{path}: cannot read OpenStreetMap data: {err}") from err
    return nodes, ways


def _parse_lanes(value: str | None) -> int | None:
    if value is None:
        return None
    try:
        lanes = int(value.split(";")[0].strip())
    except ValueError:
        return None
    return lanes if lanes > 0 else None


def _build_ways(raw: _RawWay, nodes: dict[int, tuple[float, float]]) -> list[Way]:
    tags = raw.tags
    highway = tags["highway"]
    oneway_tag = tags.get("oneway", "")
    reverse = oneway_tag == "-1"
    oneway = (
        reverse
        or oneway_tag in ("yes", "true", "1")
        or (oneway_tag == "" and (highway in IMPLIED_ONEWAY or tags.get("junction") == "roundabout"))
    )
    refs = raw.refs[::-1] if reverse else raw.refs
    runs: list[list[int]] = [[]]
    for ref in refs:
        if ref in nodes:
            runs[-1].append(ref)
        elif runs[-1]:
            runs.append([])
    parts: list[Way] = []
    for run in (r for r in runs if len(r) >= 2):
        coords = np.array([nodes[r] for r in run], dtype=float)
        parts.append(
            Way(
                id=raw.id,
                highway=highway,
                lanes=_parse_lanes(tags.get("lanes")),
                name=tags.get("name", ""),
                ref=tags.get("ref", ""),
                oneway=oneway,
                lat=coords[:, 0],
                lon=coords[:, 1],
                node_ids=np.array(run, dtype=np.int64),
                bridge=tags.get("bridge", "no") not in ("no", ""),
                tunnel=tags.get("tunnel", "no") not in ("no", ""),
                part=len(parts),
            )
        )
    return parts


def _find_intersections(ways: tuple[Way, ...]) -> tuple[Intersection, ...]:
    degree: dict[int, int] = defaultdict(int)
    incident: dict[int, list[Way]] = defaultdict(list)
    location: dict[int, tuple[float, float]] = {}
    for way in ways:
        last = len(way.node_ids) - 1
        for i, node in enumerate(way.node_ids.tolist()):
            degree[node] += (i > 0) + (i < last)
            incident[node].append(way)
            location[node] = (float(way.lat[i]), float(way.lon[i]))
    found = []
    for node, deg in degree.items():
        if deg < 3:
            continue
        node_ways = incident[node]
        types = {w.highway for w in node_ways}
        if types == {"service"}:
            continue  # parking aisles and driveways meeting each other
        public = {(w.name or w.ref or str(w.id)) for w in node_ways if w.highway != "service"}
        kind = "urban"
        if types <= MOTORWAY_TYPES:
            kind = "merge" if types == MOTORWAY_TYPES else "interchange"
        lat, lon = location[node]
        found.append(
            Intersection(
                id=node,
                lat=lat,
                lon=lon,
                kind=kind,
                way_ids=tuple(sorted({w.id for w in node_ways})),
                degree=deg,
                way_types=tuple(sorted(types)),
                names=tuple(sorted({w.name or w.ref for w in node_ways} - {""})),
                minor="service" in types and len(public) == 1,
            )
        )
    return _cluster_junctions(found)


def _cluster_junctions(found: list[Intersection]) -> tuple[Intersection, ...]:
    """Give nodes within JUNCTION_CLUSTER_M of each other (single linkage) one junction id."""
    if not found:
        return ()
    lat = np.array([i.lat for i in found])
    lon = np.array([i.lon for i in found])
    # Equirectangular metres around the mean latitude: exact enough for a 20 m threshold.
    lat0 = math.radians(float(lat.mean()))
    xy = np.column_stack(
        (np.radians(lon) * math.cos(lat0) * _EARTH_RADIUS_M, np.radians(lat) * _EARTH_RADIUS_M)
    )
    parent = list(range(len(found)))

    def root(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for a, b in PointIndex(xy).pairs_within(JUNCTION_CLUSTER_M):
        parent[root(a)] = root(b)
    cluster_min: dict[int, int] = {}
    for i, inter in enumerate(found):
        r = root(i)
        cluster_min[r] = min(cluster_min.get(r, inter.id), inter.id)
    clustered = [replace(inter, junction_id=cluster_min[root(i)]) for i, inter in enumerate(found)]
    return tuple(sorted(clustered, key=lambda it: it.id))
