"""Geo-referenced SUMO networks from real OpenStreetMap extracts (netconvert).

netconvert projects the OSM lat/lon to UTM and writes the projection into the net's ``<location>``
element, so :meth:`sumolib.net.Net.convertXY2LonLat` turns every simulated x, y back into WGS84.
Edge types keep OSM's ``highway.*`` class (``highway.motorway``, ``highway.motorway_link``, ...),
which is what the highway labels are derived from.
"""

from __future__ import annotations

import hashlib
import logging
import os
import subprocess
from dataclasses import dataclass
from pathlib import Path

import sumolib

from sim.errors import SimError, SumoError
from sim.osm_extract import to_osm_xml

logger = logging.getLogger(__name__)

RECORDINGS_DIR = Path(__file__).resolve().parent.parent / "recordings"

#: The bundled real extracts, by the short names ``--map`` accepts (© OpenStreetMap contributors).
BUNDLED_MAPS: dict[str, Path] = {
    "helsinki": RECORDINGS_DIR / "helsinki_centre.osm.pbf",
    "e18": RECORDINGS_DIR / "e18_interchange.osm.pbf",
}

#: netconvert options, and why: guess ramps and signals the OSM data leaves implicit, merge the
#: clusters of OSM nodes that make up one real intersection, keep only the largest connected part
#: (so every random trip has a route) and only roads a passenger car may use.
NETCONVERT_OPTIONS: tuple[str, ...] = (
    "--geometry.remove",
    "--ramps.guess",
    "--junctions.join",
    "--tls.guess-signals",
    "--tls.discard-simple",
    "--tls.join",
    "--tls.default-type", "actuated",
    "--keep-edges.by-vclass", "passenger",
    "--remove-edges.isolated",
    "--keep-edges.components", "1",
    "--osm.turn-lanes",
    "--no-turnarounds.except-deadend",
    "--output.street-names",
    "--edges.join",
)  # fmt: skip


def sumo_home() -> Path:
    """The SUMO installation of the ``eclipse-sumo`` wheel (binaries in ``bin/``, ``tools/``)."""
    try:
        import sumo
    except ImportError as err:
        raise SumoError("SUMO is not installed: pip install 'maneuver-replay[sim]'") from err
    return Path(sumo.SUMO_HOME)


def sumo_binary(name: str) -> Path:
    """Path of a SUMO executable such as ``sumo`` or ``netconvert``."""
    path = sumo_home() / "bin" / name
    if not path.exists():
        raise SumoError(f"{path}: SUMO executable not found")
    return path


def run_tool(cmd: list[str], what: str, cwd: Path) -> None:
    """Run a SUMO tool in *cwd*; on failure raise :class:`SumoError` quoting its first error line.

    The working directory matters: some tools (randomTrips) write default-named files into it.
    """
    home = sumo_home()
    # the wheel carries its own proj.db; without it SUMO cannot convert to lat/lon
    env = dict(os.environ, SUMO_HOME=str(home), PROJ_DATA=str(home / "data" / "proj"))
    logger.debug("running %s", " ".join(cmd))
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=cwd, check=False)
    if proc.returncode != 0:
        lines = [ln for ln in (proc.stderr or proc.stdout).splitlines() if ln.strip()]
        errors = [ln for ln in lines if ln.startswith("Error")] or lines[-1:] or ["no output"]
        raise SumoError(f"{what} failed (exit {proc.returncode}): {errors[0]}")


def network_for(map_name: str, work_dir: Path) -> Network:
    """The network of a ``--map`` value: a bundled extract, an OSM file, a SUMO-shipped area or a
    generated motorway."""
    from sim.highway import GENERATED_MOTORWAYS, build_generated_motorway
    from sim.sumo_areas import SUMO_AREAS, build_sumo_area

    if map_name in GENERATED_MOTORWAYS:
        return build_generated_motorway(work_dir, GENERATED_MOTORWAYS[map_name])
    if map_name in SUMO_AREAS:
        return build_sumo_area(map_name, work_dir)
    return build_network(resolve_map(map_name), work_dir)


def resolve_map(name_or_path: str) -> Path:
    """A bundled map name (``helsinki``, ``e18``) or a path to an OSM file."""
    path = BUNDLED_MAPS.get(name_or_path, Path(name_or_path))
    if not path.exists():
        from sim.highway import GENERATED_MOTORWAYS
        from sim.sumo_areas import SUMO_AREAS

        names = ", ".join([*BUNDLED_MAPS, *GENERATED_MOTORWAYS, *SUMO_AREAS])
        raise SimError(f"{path}: map not found (not a file, nor one of the maps {names})")
    return path


@dataclass(frozen=True)
class Network:
    """A built SUMO network: the file and its sumolib object (with internal junction lanes)."""

    osm_path: Path
    net_path: Path
    net: sumolib.net.Net

    @property
    def name(self) -> str:
        return self.osm_path.name.split(".")[0]


def build_network(osm_path: Path, work_dir: Path) -> Network:
    """Convert *osm_path* with netconvert into *work_dir* (cached by the OSM file's content hash)."""
    digest = hashlib.sha256(osm_path.read_bytes() + " ".join(NETCONVERT_OPTIONS).encode()).hexdigest()[:12]
    stem = osm_path.name.split(".")[0]
    net_path = work_dir / f"{stem}-{digest}.net.xml"
    if not net_path.exists():
        work_dir.mkdir(parents=True, exist_ok=True)
        osm_xml = to_osm_xml(osm_path, work_dir / f"{stem}-{digest}.osm.xml")
        tmp = net_path.with_suffix(".tmp.xml")
        cmd = [str(sumo_binary("netconvert")), "--osm-files", str(osm_xml), "-o", str(tmp), "--no-warnings"]
        run_tool([*cmd, *NETCONVERT_OPTIONS], f"netconvert of {osm_path}", work_dir)
        tmp.rename(net_path)
        osm_xml.unlink()
        logger.info("built %s from %s", net_path, osm_path)
    return load_network(osm_path, net_path)


def load_network(osm_path: Path, net_path: Path) -> Network:
    """Read a SUMO net with sumolib, keeping internal lanes (needed to follow a junction passage)."""
    net = sumolib.net.readNet(str(net_path), withInternal=True)
    if not net.hasGeoProj():
        raise SimError(f"{net_path}: network has no geo-reference (netconvert <location> projection)")
    return Network(osm_path=osm_path, net_path=net_path, net=net)
