"""A generated motorway placed at real coordinates beside the E18 near Kotka, Finland.

The bundled E18 extract is real but its motorway is short: about 2 km per direction with one
interchange, so an ego is on the motorway for some 15 s between the on- and off-ramp, too short to
overtake. For motorway lane changes and for more entries and exits the simulator also builds this
network: NOT real road geometry, but a 2+2-lane motorway of ``LENGTH_M`` with an interchange every
``INTERCHANGE_SPACING_M`` (diamond ramps to a crossing secondary road), parallel service roads that
link the crossings, laid out along the bearing of the E18 west of Kotka and geo-referenced with a
transverse Mercator projection at ``ORIGIN_LAT, ORIGIN_LON`` (netconvert ``--proj.plain-geo``),
so its drives have plausible GPS coordinates. Edge types are the OSM ones netconvert uses
(``highway.motorway``, ``highway.motorway_link``, ``highway.secondary``, ``highway.tertiary``).

:func:`_layout` is the one definition: the SUMO plain-XML input (:func:`_plain_xml`) and the
OpenStreetMap export the replay reads for the roadway condition (:func:`osm_xml`,
``recordings/e18_motorway.osm``, marked as generated, never OSM data) are both made from it.
"""

from __future__ import annotations

import hashlib
import itertools
import logging
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from geo.projection import LocalProjection
from sim.network import RECORDINGS_DIR, Network, load_network, run_tool, sumo_binary

logger = logging.getLogger(__name__)

GENERATED_MOTORWAY = "e18-motorway"
ORIGIN_LAT, ORIGIN_LON = 60.4990, 26.7400  # beside the E18 between Loviisa and Kotka
BEARING_DEG = 75.0  # direction of the motorway's x axis, clockwise from north (the E18 runs ENE)
LENGTH_M = 9000.0
INTERCHANGE_SPACING_M = 2000.0
RAMP_OFFSET_M = 350.0  # distance along the motorway from the crossing to the ramp nose
CARRIAGEWAY_OFFSET_M = 12.0  # half the distance between the two carriageways
RAMP_END_Y_M = 120.0  # where the ramps meet the crossing road, beside the motorway
SERVICE_ROAD_Y_M = 500.0
MOTORWAY_SPEED = 33.33  # 120 km/h
RAMP_SPEED = 22.2  # 80 km/h
LOCAL_SPEED = 16.67  # 60 km/h
#: The motorway's ``ref`` in the OSM export: marked as generated, so it is never taken for the real E18.
MOTORWAY_REF = "E18 (generated)"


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


def _two_way(highway: str, name: str, nodes: list[str], bridge: bool = False) -> Road:
    ids = tuple(f"{a}_{b}" for a, b in itertools.pairwise(nodes))
    return Road(highway, name, "", 1, LOCAL_SPEED, tuple(nodes), ids, oneway=False, bridge=bridge)


def _ramp(edge_id: str, a: str, b: str) -> Road:
    return Road("motorway_link", "", "", 1, RAMP_SPEED, (a, b), (edge_id,), oneway=True)


def _layout() -> tuple[dict[str, tuple[float, float]], list[Road]]:
    """Nodes (id -> local x along the motorway, y to its left) and the roads between them.

    The one definition of the network: the SUMO edges (:func:`_plain_xml`) and the OpenStreetMap
    export (:func:`write_osm`) are both made from it, so they cannot disagree.
    """
    nodes: dict[str, tuple[float, float]] = {}
    roads: list[Road] = []
    crossings = np.arange(INTERCHANGE_SPACING_M, LENGTH_M - 500.0, INTERCHANGE_SPACING_M)
    east_chain, west_chain = ["E_start"], ["W_start"]
    nodes["E_start"], nodes["W_start"] = (0.0, -CARRIAGEWAY_OFFSET_M), (LENGTH_M, CARRIAGEWAY_OFFSET_M)
    for k, xk in enumerate(crossings):
        # eastbound (right-hand traffic: its ramps are on the south side, y < 0)
        before, after = xk - RAMP_OFFSET_M, xk + RAMP_OFFSET_M
        east_y, west_y = -CARRIAGEWAY_OFFSET_M, CARRIAGEWAY_OFFSET_M
        nodes[f"E_off{k}"], nodes[f"E_on{k}"] = (before, east_y), (after, east_y)
        nodes[f"W_off{k}"], nodes[f"W_on{k}"] = (after, west_y), (before, west_y)
        nodes[f"S{k}"], nodes[f"N{k}"] = (xk, -RAMP_END_Y_M), (xk, RAMP_END_Y_M)
        nodes[f"SS{k}"], nodes[f"NN{k}"] = (xk, -SERVICE_ROAD_Y_M), (xk, SERVICE_ROAD_Y_M)
        east_chain += [f"E_off{k}", f"E_on{k}"]
        roads += [
            _ramp(f"ramp_E_off{k}", f"E_off{k}", f"S{k}"),
            _ramp(f"ramp_E_on{k}", f"S{k}", f"E_on{k}"),
            _ramp(f"ramp_W_off{k}", f"W_off{k}", f"N{k}"),
            _ramp(f"ramp_W_on{k}", f"N{k}", f"W_on{k}"),
        ]
        # the crossing road: a bridge over the motorway (no junction with it) between the ramp ends
        crossing = f"Interchange {k + 1} road"
        roads += [
            _two_way("secondary", crossing, [f"SS{k}", f"S{k}"]),
            _two_way("secondary", crossing, [f"S{k}", f"N{k}"], bridge=True),
            _two_way("secondary", crossing, [f"N{k}", f"NN{k}"]),
        ]
    west_chain += [n for k in reversed(range(len(crossings))) for n in (f"W_off{k}", f"W_on{k}")]
    nodes["E_end"], nodes["W_end"] = (LENGTH_M, -CARRIAGEWAY_OFFSET_M), (0.0, CARRIAGEWAY_OFFSET_M)
    east_chain.append("E_end")
    west_chain.append("W_end")
    for chain, direction in ((east_chain, "eastbound"), (west_chain, "westbound")):
        ids = tuple(f"mw_{a}_{b}" for a, b in itertools.pairwise(chain))
        name = f"Generated motorway ({direction})"
        roads.append(Road("motorway", name, MOTORWAY_REF, 2, MOTORWAY_SPEED, tuple(chain), ids, True))
    # service roads linking the crossings on both sides, with fringe ends for local traffic
    for side, y, name in (("SS", -SERVICE_ROAD_Y_M, "South"), ("NN", SERVICE_ROAD_Y_M, "North")):
        nodes[f"{side}_w"], nodes[f"{side}_e"] = (crossings[0] - 900.0, y), (crossings[-1] + 900.0, y)
        chain = [f"{side}_w", *(f"{side}{k}" for k in range(len(crossings))), f"{side}_e"]
        roads.append(_two_way("tertiary", f"{name} service road", chain))
    return nodes, roads


def _geodetic(nodes: dict[str, tuple[float, float]]) -> dict[str, tuple[float, float]]:
    """Node id -> (lat, lon) in degrees, rounded to 1e-7 (OSM's resolution, ~1 cm) for both outputs."""
    proj = LocalProjection(ORIGIN_LAT, ORIGIN_LON)
    theta = np.radians(90.0 - BEARING_DEG)  # the motorway x axis, CCW from east
    ids = list(nodes)
    local = np.array([nodes[i] for i in ids])
    east = local[:, 0] * np.cos(theta) - local[:, 1] * np.sin(theta)
    north = local[:, 0] * np.sin(theta) + local[:, 1] * np.cos(theta)
    lat, lon = proj.to_geodetic(east, north)
    return {i: (round(float(la), 7), round(float(lo), 7)) for i, la, lo in zip(ids, lat, lon, strict=True)}


def _plain_xml(work_dir: Path) -> tuple[Path, Path]:
    nodes, roads = _layout()
    nod = work_dir / "motorway.nod.xml"
    edg = work_dir / "motorway.edg.xml"
    node_lines = [
        f'    <node id="{i}" x="{lo:.7f}" y="{la:.7f}"/>' for i, (la, lo) in _geodetic(nodes).items()
    ]
    nod.write_text("<nodes>\n" + "\n".join(node_lines) + "\n</nodes>\n")
    edges = [e for road in roads for e in road.edges()]
    edge_lines = [
        f'    <edge id="{e}" from="{a}" to="{b}" type="{t}" numLanes="{n}" speed="{v}" '
        f'priority="{9 if t == "highway.motorway" else 5}"/>'
        for e, a, b, t, n, v in edges
    ]
    edg.write_text("<edges>\n" + "\n".join(edge_lines) + "\n</edges>\n")
    return nod, edg


#: Where the OpenStreetMap export of this layout is kept (committed; regenerate with
#: ``python -m sim.highway recordings/e18_motorway.osm``). The replay finds it beside the drives.
GENERATED_MOTORWAY_OSM = RECORDINGS_DIR / "e18_motorway.osm"
OSM_NOTE = (
    "GENERATED road layout, NOT OpenStreetMap data: a 9 km 2+2-lane motorway with four diamond "
    "interchanges, crossing roads and service roads, made by sim/highway.py of the replay project "
    "(the same definition the simulator's SUMO network is built from) and placed at real "
    f"coordinates beside the E18 between Loviisa and Kotka ({ORIGIN_LAT} N, {ORIGIN_LON} E, bearing "
    f"{BEARING_DEG:g} deg). No such roads exist there. Never upload it to OpenStreetMap."
)


def osm_xml() -> str:
    """The layout as OpenStreetMap XML: one node per layout node, one way per :class:`Road`.

    Ways share a node exactly where SUMO edges meet at a junction; the crossing road's bridge
    over the motorway shares none with it (as in the SUMO network). Node and way ids count
    from 1 in layout order, so the file is the same on every run.
    """
    nodes, roads = _layout()
    geo = _geodetic(nodes)
    node_ids = {name: i for i, name in enumerate(geo, start=1)}
    lats = [la for la, _ in geo.values()]
    lons = [lo for _, lo in geo.values()]
    # upload="never": JOSM's marker for data that must not go to the OSM database
    root = ET.Element("osm", version="0.6", generator="replay sim.highway", upload="never")
    ET.SubElement(root, "note").text = OSM_NOTE
    ET.SubElement(root, "meta", source="generated by sim/highway.py", license="same as the replay project")
    ET.SubElement(root, "bounds", minlat=f"{min(lats):.7f}", minlon=f"{min(lons):.7f}",
                  maxlat=f"{max(lats):.7f}", maxlon=f"{max(lons):.7f}")  # fmt: skip
    for name, (lat, lon) in geo.items():
        node = ET.SubElement(root, "node", id=str(node_ids[name]), version="1", lat=f"{lat:.7f}",
                             lon=f"{lon:.7f}")  # fmt: skip
        ET.SubElement(node, "tag", k="sumo:id", v=name)
    for way_id, road in enumerate(roads, start=1):
        way = ET.SubElement(root, "way", id=str(way_id), version="1")
        for name in road.nodes:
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


def write_osm(path: Path) -> Path:
    """Write :func:`osm_xml` to *path* (the committed copy is ``GENERATED_MOTORWAY_OSM``)."""
    path.write_text(osm_xml(), encoding="utf-8")
    return path


def build_generated_motorway(work_dir: Path) -> Network:
    """Build (or reuse) the generated motorway network in *work_dir*."""
    work_dir.mkdir(parents=True, exist_ok=True)
    nod, edg = _plain_xml(work_dir)
    digest = hashlib.sha256(nod.read_bytes() + edg.read_bytes()).hexdigest()[:12]
    net_path = work_dir / f"{GENERATED_MOTORWAY}-{digest}.net.xml"
    if not net_path.exists():
        tmp = net_path.with_suffix(".tmp.xml")
        run_tool(
            [
                str(sumo_binary("netconvert")), "--node-files", str(nod), "--edge-files", str(edg),
                "--proj.plain-geo", "--proj.utm", "--ramps.guess", "--no-turnarounds.except-deadend",
                "--junctions.corner-detail", "5", "-o", str(tmp), "--no-warnings",
            ],
            "netconvert of the generated motorway",
            work_dir,
        )  # fmt: skip
        tmp.rename(net_path)
        logger.info("built %s", net_path)
    return load_network(Path(GENERATED_MOTORWAY), net_path)


if __name__ == "__main__":  # python -m sim.highway [OUT.osm]: (re)write the OSM export
    write_osm(Path(sys.argv[1]) if len(sys.argv) > 1 else GENERATED_MOTORWAY_OSM)
