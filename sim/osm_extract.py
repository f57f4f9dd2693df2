"""Crop an OpenStreetMap file to its drivable ways, and convert PBF to the XML netconvert reads.

This is how the bundled extracts in ``recordings/`` were made (from Geofabrik's Finland extract,
cut to a bounding box with ``osmium extract -b``, then passed through :func:`extract_drivable`):

    python -m sim.osm_extract finland-crop.osm.pbf recordings/helsinki_centre.osm.pbf

Data © OpenStreetMap contributors, ODbL.
"""

from __future__ import annotations

import argparse
import logging
import sys
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path

import osmium

from sim.errors import SimError

logger = logging.getLogger(__name__)

#: OSM ``highway=*`` values a passenger car may drive on; everything else is dropped.
DRIVABLE_HIGHWAYS = frozenset(
    {
        "motorway", "motorway_link", "trunk", "trunk_link", "primary", "primary_link",
        "secondary", "secondary_link", "tertiary", "tertiary_link", "unclassified",
        "residential", "living_street", "service",
    }
)  # fmt: skip


def add_bounds(root: ET.Element, lats: Sequence[float], lons: Sequence[float]) -> None:
    """The ``<bounds>`` of an OSM XML export being written: the area it declares in its header, so
    ``replay`` rules out a map of another area without reading it (``geo.osm_map.declared_bounds``)."""
    ET.SubElement(root, "bounds", minlat=f"{min(lats):.7f}", minlon=f"{min(lons):.7f}",
                  maxlat=f"{max(lats):.7f}", maxlon=f"{max(lons):.7f}")  # fmt: skip


def extract_drivable(src: Path, dst: Path) -> tuple[int, int]:
    """Write the drivable ways of *src* and the nodes they use to *dst*; return (nodes, ways)."""
    try:
        keep_nodes: set[int] = set()
        for way in osmium.FileProcessor(str(src), osmium.osm.WAY):
            assert isinstance(way, osmium.osm.Way)  # the entity filter yields ways only
            if way.tags.get("highway") in DRIVABLE_HIGHWAYS:
                keep_nodes.update(n.ref for n in way.nodes)
        writer = osmium.SimpleWriter(str(dst), overwrite=True)
        n_nodes = n_ways = 0
        try:
            for obj in osmium.FileProcessor(str(src), osmium.osm.NODE | osmium.osm.WAY):
                assert isinstance(obj, osmium.osm.Node | osmium.osm.Way)
                if obj.is_node() and obj.id in keep_nodes:
                    writer.add_node(obj)
                    n_nodes += 1
                elif obj.is_way() and obj.tags.get("highway") in DRIVABLE_HIGHWAYS:
                    writer.add_way(obj)
                    n_ways += 1
        finally:
            writer.close()
    except RuntimeError as err:
        raise SimError(f"{src}: cannot read OpenStreetMap data ({err})") from err
    logger.info("%s: %d nodes, %d drivable ways", dst, n_nodes, n_ways)
    return n_nodes, n_ways


def to_osm_xml(src: Path, dst: Path) -> Path:
    """Copy an OSM file (PBF or XML) to OSM XML at *dst* (netconvert does not read PBF)."""
    try:
        writer = osmium.SimpleWriter(str(dst), overwrite=True)
        try:
            for obj in osmium.FileProcessor(str(src), osmium.osm.NODE | osmium.osm.WAY):
                assert isinstance(obj, osmium.osm.Node | osmium.osm.Way)
                if obj.is_node():
                    writer.add_node(obj)
                else:
                    writer.add_way(obj)
        finally:
            writer.close()
    except RuntimeError as err:
        raise SimError(f"{src}: cannot read OpenStreetMap data ({err})") from err
    return dst


def main(argv: list[str] | None = None) -> int:
    """Command line: ``python -m sim.osm_extract SRC DST``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("src", type=Path, help="input OSM file (PBF or XML)")
    parser.add_argument("dst", type=Path, help="output OSM file; the suffix chooses the format")
    args = parser.parse_args(argv)
    try:
        n_nodes, n_ways = extract_drivable(args.src, args.dst)
    except SimError as err:
        print(f"osm_extract: {err}", file=sys.stderr)
        return 2
    print(f"{args.dst}: {n_nodes} nodes, {n_ways} ways")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
