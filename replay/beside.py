"""Files that travel with drives: the OpenStreetMap files in a drive's folder, and a lookup of
the files named after a drive (``<stem>.labels.csv``) that never fails.

A fleet keeps thousands of drives in one folder, and every drive asks which maps lie beside it (its
fingerprint for resuming, the map it is estimated with). Listing the folder once per drive made that
quadratic: 500 drives in a folder cost 250,000 ``stat`` calls. The listing is kept per folder and
its modification time (which changes when an entry is added, removed or renamed), and entries are
told apart by their name before any ``stat``. A folder modified in the last two seconds is listed
afresh every time: the time stamp is coarser than the changes it could then miss.
"""

from __future__ import annotations

import functools
import time
from pathlib import Path

MAP_SUFFIXES = (".osm.pbf", ".osm", ".pbf", ".osm.xml")
RECENT_NS = 2_000_000_000


def is_map_name(name: str) -> bool:
    return name.endswith(MAP_SUFFIXES)


def maps_in(folder: Path) -> tuple[Path, ...]:
    """The map files in *folder*, sorted by name; () when it is not a readable folder."""
    try:
        stamp = folder.stat().st_mtime_ns
    except OSError:
        return ()
    if time.time_ns() - stamp < RECENT_NS:
        return _maps_in.__wrapped__(folder, stamp)
    return _maps_in(folder, stamp)


@functools.lru_cache(maxsize=256)
def _maps_in(folder: Path, mtime_ns: int) -> tuple[Path, ...]:
    try:
        names = sorted(entry.name for entry in folder.iterdir() if is_map_name(entry.name))
    except OSError:  # not a folder, or not readable
        return ()
    return tuple(path for path in (folder / name for name in names) if path.is_file())


def is_file(path: Path) -> bool:
    """``path.is_file()``, False where the file system cannot even hold the name: a drive named
    with 245 characters or more has no ``<stem>.labels.csv`` (256 or more), and ``Path.is_file``
    raises on such a name (ENAMETOOLONG) instead of answering."""
    try:
        return path.is_file()
    except OSError:
        return False
