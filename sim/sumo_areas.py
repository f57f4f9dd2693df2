"""More map areas: the OpenStreetMap-derived road networks that SUMO itself ships.

The ``eclipse-sumo`` wheel ships, among its demo scenarios (``tools/game``), SUMO networks that
were converted from OpenStreetMap: central Braunschweig (``bs3d/bs.net.xml``, a city), the A10
at Königs Wusterhausen south of Berlin (``A10KW/osm.net.xml``, a real motorway interchange with its
ramps and the local roads around it) and Berlin-Adlershof (``DRT/osm.net.xml``, a science park and
its arterials, most of them two lanes each way: Rudower Chaussee, Groß-Berliner Damm). All are
geo-referenced (``<location projParameter=...>``), so they give drives in three more areas, in
another country, with real OSM ramp and street geometry that is neither of the Finnish extracts.
Data © OpenStreetMap contributors, ODbL.

For the simulation the network is re-converted with netconvert (passenger roads only, the largest
connected part, ramps guessed, signals). For the replay the same converted network is exported as
OpenStreetMap XML (:func:`osm_xml`: one node per SUMO junction and shape point, one way per road,
the two directions of a two-way road merged into one way, ``highway=*`` from the SUMO edge type),
committed as ``recordings/<file>`` and put beside the drives, so map and simulation agree.
Regenerate with ``python -m sim.sumo_areas`` (needs SUMO).
"""

from __future__ import annotations

import hashlib
import logging
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import sumolib

from sim.network import RECORDINGS_DIR, Network, load_network, run_tool, sumo_binary, sumo_home
from sim.osm_extract import add_bounds

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class SumoArea:
    """A network shipped with SUMO: where it is inside SUMO_HOME and the OSM export's file name."""

    name: str
    net_in_sumo_home: str
    osm_file: str
    description: str

    @property
    def osm_path(self) -> Path:
        return RECORDINGS_DIR / self.osm_file

    def source(self) -> Path:
        return sumo_home() / self.net_in_sumo_home


SUMO_AREAS: dict[str, SumoArea] = {
    "braunschweig": SumoArea("braunschweig", "tools/game/bs3d/bs.net.xml", "braunschweig.osm",
                             "central Braunschweig, Germany (SUMO tools/game/bs3d)"),
    "a10-kw": SumoArea("a10-kw", "tools/game/A10KW/osm.net.xml", "a10_koenigs_wusterhausen.osm",
                       "the A10 at Königs Wusterhausen, Germany (SUMO tools/game/A10KW)"),
    "berlin-adlershof": SumoArea("berlin-adlershof", "tools/game/DRT/osm.net.xml", "berlin_adlershof.osm",
                                 "Berlin-Adlershof, Germany (SUMO tools/game/DRT)"),
}  # fmt: skip

NETCONVERT_OPTIONS: tuple[str, ...] = (
    "--keep-edges.by-vclass", "passenger",
    "--remove-edges.isolated",
    "--keep-edges.components", "1",
    # the game scenarios' signal programmes are the player's to switch; rebuild standard ones
    "--tls.rebuild",
)  # fmt: skip


def build_sumo_area(name: str, work_dir: Path) -> Network:
    """Re-convert the SUMO-shipped network *name* (cached by content and options)."""
    area = SUMO_AREAS[name]
    source = area.source()
    if not source.is_file():
        raise FileNotFoundError(f"{source}: network of map {name!r} not found in the SUMO installation")
    digest = hashlib.sha256(source.read_bytes() + " ".join(NETCONVERT_OPTIONS).encode()).hexdigest()[:12]
    net_path = work_dir / f"{name}-{digest}.net.xml"
    if not net_path.exists():
        work_dir.mkdir(parents=True, exist_ok=True)
        tmp = net_path.with_suffix(".tmp.xml")
        cmd = [str(sumo_binary("netconvert")), "--sumo-net-file", str(source), "-o", str(tmp),
               "--no-warnings"]
        run_tool([*cmd, *NETCONVERT_OPTIONS], f"netconvert of {source}", work_dir)
        tmp.rename(net_path)
        logger.info("built %s from %s", net_path, source)
    return load_network(area.osm_path, net_path)


def _way_points(edge: sumolib.net.edge.Edge) -> list[tuple[float, float]]:
    """The edge from its from-junction's centre through its shape to its to-junction's centre."""
    shape = [tuple(p[:2]) for p in edge.getShape()]
    start = tuple(edge.getFromNode().getCoord()[:2])
    end = tuple(edge.getToNode().getCoord()[:2])
    return [start, *shape[1:-1], end] if len(shape) > 2 else [start, end]


def osm_xml(net: sumolib.net.Net, note: str) -> str:
    """The passenger roads of *net* as OpenStreetMap XML (see the module docstring)."""
    edges = [e for e in net.getEdges(withInternal=False) if e.allows("passenger")]
    by_ends = {(e.getFromNode().getID(), e.getToNode().getID(), e.getType()): e for e in edges}
    node_ids: dict[str, int] = {}
    nodes: list[tuple[int, float, float]] = []

    def node(key: str, xy: tuple[float, float]) -> int:
        if key not in node_ids:
            node_ids[key] = len(node_ids) + 1
            lon, lat = net.convertXY2LonLat(xy[0], xy[1])
            nodes.append((node_ids[key], round(float(lat), 7), round(float(lon), 7)))
        return node_ids[key]

    ways = []
    done: set[str] = set()
    for edge in sorted(edges, key=lambda e: e.getID()):
        if edge.getID() in done:
            continue
        a, b = edge.getFromNode().getID(), edge.getToNode().getID()
        back = by_ends.get((b, a, edge.getType()))
        two_way = back is not None and back.getID() not in done and a != b
        done.add(edge.getID())
        if two_way and back is not None:
            done.add(back.getID())
        points = _way_points(edge)
        refs = [node(f"j:{a}", points[0])]
        refs += [node(f"s:{edge.getID()}:{i}", p) for i, p in enumerate(points[1:-1], start=1)]
        refs.append(node(f"j:{b}", points[-1]))
        highway = edge.getType().removeprefix("highway.") or "road"
        lanes = edge.getLaneNumber() + (back.getLaneNumber() if two_way and back is not None else 0)
        tags = [("highway", highway), ("oneway", "no" if two_way else "yes"), ("lanes", str(lanes)),
                ("maxspeed", str(round(edge.getSpeed() * 3.6))), ("sumo:edge", edge.getID())]
        if edge.getName():
            tags.insert(1, ("name", edge.getName()))
        ways.append((refs, tags))
    root = ET.Element("osm", version="0.6", generator="replay sim.sumo_areas", upload="never")
    ET.SubElement(root, "note").text = note
    add_bounds(root, [lat for _, lat, _ in nodes], [lon for _, _, lon in nodes])
    for nid, lat, lon in nodes:
        ET.SubElement(root, "node", id=str(nid), version="1", lat=f"{lat:.7f}", lon=f"{lon:.7f}")
    for wid, (refs, tags) in enumerate(ways, start=1):
        way = ET.SubElement(root, "way", id=str(wid), version="1")
        for ref in refs:
            ET.SubElement(way, "nd", ref=str(ref))
        for k, v in tags:
            ET.SubElement(way, "tag", k=k, v=v)
    ET.indent(root, space=" ")
    return "<?xml version='1.0' encoding='UTF-8'?>\n" + ET.tostring(root, encoding="unicode") + "\n"


def export_note(area: SumoArea) -> str:
    """The export's note: where the data comes from, its licence, and that it is not to be uploaded."""
    return (f"Road network of {area.description}: OpenStreetMap data (c) OpenStreetMap contributors, "
            "ODbL, as converted to a SUMO network and shipped by Eclipse SUMO, re-exported as OSM XML "
            "by sim/sumo_areas.py (passenger roads only; ids are not OSM ids). Never upload.")


def export_osm(name: str, work_dir: Path) -> Path:
    """Build area *name* and write its OSM export to ``recordings/``."""
    area = SUMO_AREAS[name]
    network = build_sumo_area(name, work_dir)
    area.osm_path.write_text(osm_xml(network.net, export_note(area)), encoding="utf-8")
    return area.osm_path


if __name__ == "__main__":  # python -m sim.sumo_areas [WORK_DIR]: (re)write the OSM exports
    import tempfile

    logging.basicConfig(level=logging.INFO)
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(tmp)
        for area_name in SUMO_AREAS:
            print(export_osm(area_name, work))
