"""Generated motorways placed at real coordinates: beside the E18 near Kotka, and a curved one.

The bundled E18 extract is real but its motorway is short: about 2 km per direction with one
interchange, so an ego is on the motorway for some 15 s between the on- and off-ramp, too short to
overtake. For motorway lane changes and for more entries and exits the simulator also builds
generated networks: NOT real road geometry, but a motorway of :class:`MotorwayLayout`'s length and
lanes with an interchange every ``interchange_spacing_m`` (diamond ramps to a crossing secondary
road) and parallel service roads that link the crossings, geo-referenced with a transverse
Mercator projection at the layout's origin (netconvert ``--proj.plain-geo``), so its drives have
plausible GPS coordinates. Edge types are the OSM ones netconvert uses (``highway.motorway``,
``highway.motorway_link``, ``highway.secondary``, ``highway.tertiary``).

Two layouts: ``e18-motorway`` (:data:`E18_MOTORWAY`: straight, 2+2 lanes, 120 km/h, laid out along
the bearing of the E18 west of Kotka) and ``curved-motorway`` (:data:`CURVED_MOTORWAY`: 3+3 lanes,
130 km/h, S-bends, east of Braunschweig), so that leaving one motorway area out of training still
leaves motorway lane changes in it.

:func:`_layout` is the one definition: the SUMO plain-XML input (:func:`_plain_xml`) and the
OpenStreetMap export the replay reads for the roadway condition (:func:`osm_xml`,
``recordings/e18_motorway.osm`` and ``recordings/curved_motorway.osm``, marked as generated, never
OSM data) are both made from it.
"""

from __future__ import annotations

import functools
import hashlib
import itertools
import logging
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from geo.projection import LocalProjection
from sim.network import RECORDINGS_DIR, Network, load_network, run_tool, sumo_binary
from sim.osm_extract import add_bounds

logger = logging.getLogger(__name__)

GENERATED_MOTORWAY = "e18-motorway"
ORIGIN_LAT, ORIGIN_LON = 60.4990, 26.7400  # beside the E18 between Loviisa and Kotka
BEARING_DEG = 75.0  # direction of the motorway's x axis, clockwise from north (the E18 runs ENE)
CARRIAGEWAY_OFFSET_M = 12.0  # half the distance between the two carriageways (2 lanes each way)
RAMP_END_Y_M = 120.0  # where the ramps meet the crossing road, beside the motorway
SERVICE_ROAD_Y_M = 500.0
#: The motorway's ``ref`` in the OSM export: marked as generated, so it is never taken for the real E18.
MOTORWAY_REF = "E18 (generated)"
SHAPE_STEP_M = 50.0  # longest chord of a bent layout's roads (SUMO edge shapes, OSM way nodes)


@dataclass(frozen=True)
class MotorwayLayout:
    """The parameters of one generated motorway: where it lies, its size, lanes, speeds and bends.

    The layout is made in local coordinates (x along the motorway, y to its left) and then bent:
    with ``bend_deg`` > 0 the motorway's heading sways by that amplitude with ``bend_wavelength_m``
    (curves of radius ``wavelength / (2 pi amplitude)``), every point keeping its distance along
    and beside the centre line, so ramps, crossings and service roads follow the bends.
    """

    name: str  #: the ``--map`` name and the area's name in the corpora
    osm_file: str  #: the export's file name in ``recordings/``
    origin_lat: float
    origin_lon: float
    bearing_deg: float  #: direction of the x axis at the origin, clockwise from north
    ref: str  #: the OSM ``ref`` of the motorway, marked as generated
    place: str  #: where it lies, for the export's note
    length_m: float = 9000.0
    interchange_spacing_m: float = 2000.0
    ramp_offset_m: float = 350.0  #: distance along the motorway from the crossing to the ramp nose
    lanes: int = 2  #: per carriageway
    motorway_speed: float = 33.33  # 120 km/h
    ramp_speed: float = 22.2  # 80 km/h
    local_speed: float = 16.67  # 60 km/h
    bend_deg: float = 0.0
    bend_wavelength_m: float = 6000.0

    @property
    def carriageway_offset_m(self) -> float:
        return CARRIAGEWAY_OFFSET_M + 3.2 * (self.lanes - 2)  # a lane is 3.2 m wide in SUMO

    @property
    def osm_path(self) -> Path:
        return RECORDINGS_DIR / self.osm_file

    def note(self) -> str:
        """The export's note: what the file is, and that it is not OpenStreetMap data."""
        interchanges = len(_crossings(self))
        bends = ""
        if self.bend_deg:
            bends = f"{self.bend_deg:g}-degree bends every {self.bend_wavelength_m / 1000:g} km, "
        numbers = {2: "two", 3: "three", 4: "four", 5: "five", 6: "six"}
        return (
            f"GENERATED road layout, NOT OpenStreetMap data: a {self.length_m / 1000:g} km "
            f"{self.lanes}+{self.lanes}-lane motorway with {bends}"
            f"{numbers.get(interchanges, str(interchanges))} diamond "
            "interchanges, crossing roads and service roads, made by sim/highway.py of the replay project "
            "(the same definition the simulator's SUMO network is built from) and placed at real "
            f"coordinates {self.place} ({self.origin_lat} N, {self.origin_lon} E, bearing "
            f"{self.bearing_deg:g} deg). No such roads exist there. Never upload it to OpenStreetMap."
        )


#: The first generated motorway: straight, 2+2 lanes, four interchanges, beside the E18 near Kotka.
E18_MOTORWAY = MotorwayLayout(
    GENERATED_MOTORWAY, "e18_motorway.osm", ORIGIN_LAT, ORIGIN_LON, BEARING_DEG, MOTORWAY_REF,
    "beside the E18 between Loviisa and Kotka",
)  # fmt: skip
#: A second one, for a second motorway area: 3+3 lanes at 130 km/h, S-bends, wider interchange
#: spacing and slower ramps, placed in Lower Saxony east of Braunschweig, so a model
#: that has never seen the first still meets motorway lane changes far from any junction.
CURVED_MOTORWAY = MotorwayLayout(
    "curved-motorway", "curved_motorway.osm", 52.3650, 10.9300, 120.0, "A39 (generated)",
    "east of Braunschweig, Lower Saxony", length_m=12000.0, interchange_spacing_m=2600.0,
    ramp_offset_m=420.0, lanes=3, motorway_speed=36.11, ramp_speed=19.44, local_speed=13.89,
    bend_deg=16.0, bend_wavelength_m=5600.0,
)  # fmt: skip
GENERATED_MOTORWAYS: dict[str, MotorwayLayout] = {m.name: m for m in (E18_MOTORWAY, CURVED_MOTORWAY)}


Edge = tuple[str, str, str, str, int, float]  # id, from node, to node, type, lanes, speed


@dataclass(frozen=True)
class Road:
    """One road of the layout: an OSM way, and the SUMO edge(s) along each pair of its nodes.

    ``edge_ids`` names the forward SUMO edge of each consecutive node pair; a two-way road also
    gets the reverse edge ``{b}_{a}`` right after each forward one. ``lanes`` is per direction.
    """

    highway: str  # the OSM highway type (SUMO edge type ``highway.<type>``)
    name: str
    ref: str
    lanes: int
    speed: float  # m/s
    nodes: tuple[str, ...]
    edge_ids: tuple[str, ...]
    oneway: bool
    bridge: bool = False

    def edges(self) -> list[Edge]:
        sumo_type = f"highway.{self.highway}"
        out: list[Edge] = []
        for edge_id, (a, b) in zip(self.edge_ids, itertools.pairwise(self.nodes), strict=True):
            out.append((edge_id, a, b, sumo_type, self.lanes, self.speed))
            if not self.oneway:
                out.append((f"{b}_{a}", b, a, sumo_type, self.lanes, self.speed))
        return out


def _two_way(layout: MotorwayLayout, highway: str, name: str, nodes: list[str], bridge: bool = False) -> Road:
    ids = tuple(f"{a}_{b}" for a, b in itertools.pairwise(nodes))
    return Road(highway, name, "", 1, layout.local_speed, tuple(nodes), ids, oneway=False, bridge=bridge)


def _ramp(layout: MotorwayLayout, edge_id: str, a: str, b: str) -> Road:
    return Road("motorway_link", "", "", 1, layout.ramp_speed, (a, b), (edge_id,), oneway=True)


def _crossings(layout: MotorwayLayout) -> np.ndarray:
    """Where the interchanges' crossing roads cross the motorway (x, m)."""
    return np.arange(layout.interchange_spacing_m, layout.length_m - 500.0, layout.interchange_spacing_m)


def _layout(
    layout: MotorwayLayout = E18_MOTORWAY,
) -> tuple[dict[str, tuple[float, float]], list[Road]]:
    """Nodes (id -> local x along the motorway, y to its left) and the roads between them.

    The one definition of the network: the SUMO edges (:func:`_plain_xml`) and the OpenStreetMap
    export (:func:`write_osm`) are both made from it, so they cannot disagree.
    """
    nodes: dict[str, tuple[float, float]] = {}
    roads: list[Road] = []
    crossings = _crossings(layout)
    length, offset = layout.length_m, layout.carriageway_offset_m
    east_chain, west_chain = ["E_start"], ["W_start"]
    nodes["E_start"], nodes["W_start"] = (0.0, -offset), (length, offset)
    for k, xk in enumerate(crossings):
        # eastbound (right-hand traffic: its ramps are on the south side, y < 0)
        before, after = xk - layout.ramp_offset_m, xk + layout.ramp_offset_m
        east_y, west_y = -offset, offset
        nodes[f"E_off{k}"], nodes[f"E_on{k}"] = (before, east_y), (after, east_y)
        nodes[f"W_off{k}"], nodes[f"W_on{k}"] = (after, west_y), (before, west_y)
        nodes[f"S{k}"], nodes[f"N{k}"] = (xk, -RAMP_END_Y_M), (xk, RAMP_END_Y_M)
        nodes[f"SS{k}"], nodes[f"NN{k}"] = (xk, -SERVICE_ROAD_Y_M), (xk, SERVICE_ROAD_Y_M)
        east_chain += [f"E_off{k}", f"E_on{k}"]
        roads += [
            _ramp(layout, f"ramp_E_off{k}", f"E_off{k}", f"S{k}"),
            _ramp(layout, f"ramp_E_on{k}", f"S{k}", f"E_on{k}"),
            _ramp(layout, f"ramp_W_off{k}", f"W_off{k}", f"N{k}"),
            _ramp(layout, f"ramp_W_on{k}", f"N{k}", f"W_on{k}"),
        ]
        # the crossing road: a bridge over the motorway (no junction with it) between the ramp ends
        crossing = f"Interchange {k + 1} road"
        roads += [
            _two_way(layout, "secondary", crossing, [f"SS{k}", f"S{k}"]),
            _two_way(layout, "secondary", crossing, [f"S{k}", f"N{k}"], bridge=True),
            _two_way(layout, "secondary", crossing, [f"N{k}", f"NN{k}"]),
        ]
    west_chain += [n for k in reversed(range(len(crossings))) for n in (f"W_off{k}", f"W_on{k}")]
    nodes["E_end"], nodes["W_end"] = (length, -offset), (0.0, offset)
    east_chain.append("E_end")
    west_chain.append("W_end")
    for chain, direction in ((east_chain, "eastbound"), (west_chain, "westbound")):
        ids = tuple(f"mw_{a}_{b}" for a, b in itertools.pairwise(chain))
        name = f"Generated motorway ({direction})"
        roads.append(Road("motorway", name, layout.ref, layout.lanes, layout.motorway_speed, tuple(chain),
                          ids, True))  # fmt: skip
    # service roads linking the crossings on both sides, with fringe ends for local traffic
    for side, y, name in (("SS", -SERVICE_ROAD_Y_M, "South"), ("NN", SERVICE_ROAD_Y_M, "North")):
        nodes[f"{side}_w"], nodes[f"{side}_e"] = (crossings[0] - 900.0, y), (crossings[-1] + 900.0, y)
        chain = [f"{side}_w", *(f"{side}{k}" for k in range(len(crossings))), f"{side}_e"]
        roads.append(_two_way(layout, "tertiary", f"{name} service road", chain))
    return nodes, roads


@functools.lru_cache(maxsize=4)
def _centre_line(layout: MotorwayLayout) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """A bent layout's centre line on a fixed 1 m grid: (x along it, its east, north, heading),
    integrated once per layout (every edge's shape points are mapped through it)."""
    amplitude, k = np.radians(layout.bend_deg), 2.0 * np.pi / layout.bend_wavelength_m
    grid = np.arange(-2000.0, layout.length_m + 2000.0 + 1.0, 1.0)
    heading = amplitude * np.sin(k * grid)
    step = np.diff(grid)
    mid = amplitude * np.sin(k * (grid[:-1] + 0.5 * step))  # midpoint rule per metre
    cx = np.concatenate([[0.0], np.cumsum(np.cos(mid) * step)])
    cy = np.concatenate([[0.0], np.cumsum(np.sin(mid) * step)])
    origin = np.searchsorted(grid, 0.0)
    return grid, cx - cx[origin], cy - cy[origin], heading


def _bent(layout: MotorwayLayout, local: np.ndarray) -> np.ndarray:
    """Local (x, y) points of the straight layout -> the same points on the bent one (n x 2).

    x is distance along the centre line, whose heading is ``bend_deg * sin(2 pi x / wavelength)``;
    y is the distance to its left. The centre line is integrated on a fixed 1 m grid, so a point
    maps to the same place in every call.
    """
    if not layout.bend_deg:
        return local
    grid, cx, cy, heading = _centre_line(layout)
    x, y = local[:, 0], local[:, 1]
    px, py = np.interp(x, grid, cx), np.interp(x, grid, cy)
    theta = np.interp(x, grid, heading)
    return np.column_stack([px - y * np.sin(theta), py + y * np.cos(theta)])


def _to_geodetic(layout: MotorwayLayout, local: np.ndarray) -> list[tuple[float, float]]:
    """Local points (n x 2) -> (lat, lon) in degrees, rounded to 1e-7 (OSM's resolution, ~1 cm)."""
    proj = LocalProjection(layout.origin_lat, layout.origin_lon)
    theta = np.radians(90.0 - layout.bearing_deg)  # the motorway x axis, CCW from east
    bent = _bent(layout, local)
    east = bent[:, 0] * np.cos(theta) - bent[:, 1] * np.sin(theta)
    north = bent[:, 0] * np.sin(theta) + bent[:, 1] * np.cos(theta)
    lat, lon = proj.to_geodetic(east, north)
    return [(round(float(la), 7), round(float(lo), 7)) for la, lo in zip(lat, lon, strict=True)]


def _geodetic(
    nodes: dict[str, tuple[float, float]], layout: MotorwayLayout = E18_MOTORWAY
) -> dict[str, tuple[float, float]]:
    """Node id -> (lat, lon) in degrees (see :func:`_to_geodetic`)."""
    ids = list(nodes)
    return dict(zip(ids, _to_geodetic(layout, np.array([nodes[i] for i in ids])), strict=True))


def _shape_points(
    layout: MotorwayLayout, nodes: dict[str, tuple[float, float]], a: str, b: str
) -> list[tuple[float, float]]:
    """The (lat, lon) points strictly between nodes a and b that draw their road on a bent layout:
    none on a straight one, else one every ``SHAPE_STEP_M`` at most."""
    pa, pb = np.array(nodes[a]), np.array(nodes[b])
    pieces = int(np.ceil(np.linalg.norm(pb - pa) / SHAPE_STEP_M))
    if not layout.bend_deg or pieces < 2:
        return []
    fractions = np.arange(1, pieces) / pieces
    return _to_geodetic(layout, pa + fractions[:, None] * (pb - pa))


def _plain_xml(work_dir: Path, layout: MotorwayLayout = E18_MOTORWAY) -> tuple[Path, Path]:
    nodes, roads = _layout(layout)
    geo = _geodetic(nodes, layout)
    nod = work_dir / f"{layout.name}.nod.xml"
    edg = work_dir / f"{layout.name}.edg.xml"
    node_lines = [f'    <node id="{i}" x="{lo:.7f}" y="{la:.7f}"/>' for i, (la, lo) in geo.items()]
    nod.write_text("<nodes>\n" + "\n".join(node_lines) + "\n</nodes>\n")
    edges = [e for road in roads for e in road.edges()]
    edge_lines = []
    for e, a, b, t, n, v in edges:
        inner = _shape_points(layout, nodes, a, b)
        shape = ""
        if inner:  # from node to node through the bend (geo coordinates, as the nodes')
            points = [geo[a], *inner, geo[b]]
            shape = ' shape="' + " ".join(f"{lo:.7f},{la:.7f}" for la, lo in points) + '"'
        edge_lines.append(
            f'    <edge id="{e}" from="{a}" to="{b}" type="{t}" numLanes="{n}" speed="{v}" '
            f'priority="{9 if t == "highway.motorway" else 5}"{shape}/>'
        )
    edg.write_text("<edges>\n" + "\n".join(edge_lines) + "\n</edges>\n")
    return nod, edg


#: Where the OpenStreetMap export of this layout is kept (committed; regenerate with
#: ``python -m sim.highway``). The replay finds it beside the drives.
GENERATED_MOTORWAY_OSM = E18_MOTORWAY.osm_path
OSM_NOTE = E18_MOTORWAY.note()


def osm_xml(layout: MotorwayLayout = E18_MOTORWAY) -> str:
    """The layout as OpenStreetMap XML: one node per layout node, one way per :class:`Road`.

    Ways share a node exactly where SUMO edges meet at a junction; the crossing road's bridge
    over the motorway shares none with it (as in the SUMO network). A bent layout's ways also
    pass through shape nodes (no ``sumo:id``) where the SUMO edges have shape points. Node and way
    ids count from 1 in layout order, so the file is the same on every run.
    """
    nodes, roads = _layout(layout)
    geo = _geodetic(nodes, layout)
    node_ids = {name: i for i, name in enumerate(geo, start=1)}
    shape_nodes: dict[str, tuple[float, float]] = {}
    way_refs: list[list[str]] = []
    for road in roads:
        refs = [road.nodes[0]]
        for edge_id, (a, b) in zip(road.edge_ids, itertools.pairwise(road.nodes), strict=True):
            for i, point in enumerate(_shape_points(layout, nodes, a, b), start=1):
                shape_nodes[f"{edge_id}:{i}"] = point
                refs.append(f"{edge_id}:{i}")
            refs.append(b)
        way_refs.append(refs)
    for key in shape_nodes:
        node_ids[key] = len(node_ids) + 1
    points = {**geo, **shape_nodes}
    lats = [la for la, _ in points.values()]
    lons = [lo for _, lo in points.values()]
    # upload="never": JOSM's marker for data that must not go to the OSM database
    root = ET.Element("osm", version="0.6", generator="replay sim.highway", upload="never")
    ET.SubElement(root, "note").text = layout.note()
    ET.SubElement(root, "meta", source="generated by sim/highway.py", license="same as the replay project")
    add_bounds(root, lats, lons)
    for name, (lat, lon) in points.items():
        node = ET.SubElement(root, "node", id=str(node_ids[name]), version="1", lat=f"{lat:.7f}",
                             lon=f"{lon:.7f}")  # fmt: skip
        if name in geo:
            ET.SubElement(node, "tag", k="sumo:id", v=name)
    for way_id, (road, refs) in enumerate(zip(roads, way_refs, strict=True), start=1):
        way = ET.SubElement(root, "way", id=str(way_id), version="1")
        for name in refs:
            ET.SubElement(way, "nd", ref=str(node_ids[name]))
        for key, value in _osm_tags(road):
            ET.SubElement(way, "tag", k=key, v=value)
    ET.indent(root, space=" ")
    return "<?xml version='1.0' encoding='UTF-8'?>\n" + ET.tostring(root, encoding="unicode") + "\n"


def _osm_tags(road: Road) -> list[tuple[str, str]]:
    tags = [("highway", road.highway)]
    tags += [(k, v) for k, v in (("name", road.name), ("ref", road.ref)) if v]
    # OSM's lanes= counts both directions of a two-way road
    tags += [
        ("oneway", "yes" if road.oneway else "no"),
        ("lanes", str(road.lanes * (1 if road.oneway else 2))),
    ]
    tags.append(("maxspeed", str(round(road.speed * 3.6))))
    if road.bridge:
        tags += [("bridge", "yes"), ("layer", "1")]
    tags.append(("source", "generated (sim/highway.py), not survey or imagery"))
    return tags


def write_osm(path: Path, layout: MotorwayLayout = E18_MOTORWAY) -> Path:
    """Write :func:`osm_xml` to *path* (the committed copy is ``layout.osm_path``)."""
    path.write_text(osm_xml(layout), encoding="utf-8")
    return path


def build_generated_motorway(work_dir: Path, layout: MotorwayLayout = E18_MOTORWAY) -> Network:
    """Build (or reuse) the generated motorway network of *layout* in *work_dir*."""
    work_dir.mkdir(parents=True, exist_ok=True)
    nod, edg = _plain_xml(work_dir, layout)
    digest = hashlib.sha256(nod.read_bytes() + edg.read_bytes()).hexdigest()[:12]
    net_path = work_dir / f"{layout.name}-{digest}.net.xml"
    if not net_path.exists():
        tmp = net_path.with_suffix(".tmp.xml")
        run_tool(
            [
                str(sumo_binary("netconvert")), "--node-files", str(nod), "--edge-files", str(edg),
                "--proj.plain-geo", "--proj.utm", "--ramps.guess", "--no-turnarounds.except-deadend",
                "--junctions.corner-detail", "5", "-o", str(tmp), "--no-warnings",
            ],
            f"netconvert of the generated motorway {layout.name}",
            work_dir,
        )  # fmt: skip
        tmp.rename(net_path)
        logger.info("built %s", net_path)
    return load_network(Path(layout.name), net_path)


if __name__ == "__main__":  # python -m sim.highway: (re)write the OSM exports in recordings/
    for generated in GENERATED_MOTORWAYS.values():
        print(write_osm(generated.osm_path, generated))
