"""Maps beside drives: the folder listing kept per folder and modification time (replay.beside)."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

from replay.beside import maps_in


def _age(path: Path, seconds: float) -> None:
    stamp = path.stat().st_mtime - seconds
    os.utime(path, (stamp, stamp))


def test_maps_in_lists_map_files_only_sorted(tmp_path: Path) -> None:
    for name in ("b.osm.pbf", "a.osm", "c.osm.xml", "d.pbf", "drive.mcap", "drive.labels.csv", "x.osm.txt"):
        (tmp_path / name).write_bytes(b"")
    (tmp_path / "folder.osm").mkdir()  # a directory is not a map
    assert [p.name for p in maps_in(tmp_path)] == ["a.osm", "b.osm.pbf", "c.osm.xml", "d.pbf"]
    assert maps_in(tmp_path / "missing") == ()
    assert maps_in(tmp_path / "drive.mcap") == ()


def test_a_map_added_or_removed_is_seen(tmp_path: Path) -> None:
    (tmp_path / "a.osm").write_bytes(b"")
    _age(tmp_path, 60)  # an old folder: its listing is kept
    assert [p.name for p in maps_in(tmp_path)] == ["a.osm"]
    (tmp_path / "b.osm").write_bytes(b"")  # changes the folder's modification time
    assert [p.name for p in maps_in(tmp_path)] == ["a.osm", "b.osm"]
    _age(tmp_path, 60)
    (tmp_path / "a.osm").unlink()
    assert [p.name for p in maps_in(tmp_path)] == ["b.osm"]


def test_the_listing_of_an_unchanged_folder_is_kept(tmp_path: Path) -> None:
    (tmp_path / "a.osm").write_bytes(b"")
    _age(tmp_path, 60)
    first = maps_in(tmp_path)
    # a file written and the folder's time stamp put back: the kept listing is used (the cache is
    # keyed by the folder's modification time, the only thing that tells it changed)
    stamp = tmp_path.stat().st_mtime_ns
    (tmp_path / "b.osm").write_bytes(b"")
    os.utime(tmp_path, ns=(stamp, stamp))
    assert maps_in(tmp_path) is first


def test_only_the_map_that_covers_the_drive_is_built(tmp_path: Path) -> None:
    """Every map beside a drive is read for its bounds; only the one containing the first fix has
    its intersections found (the costly part), and it is the one the resolver gives."""
    from replay import setup as setup_module

    recordings = Path(__file__).resolve().parents[1] / "recordings"
    for name in ("braunschweig.osm", "e18_motorway.osm", "helsinki_centre.osm.pbf"):
        shutil.copy(recordings / name, tmp_path / name)
    drive = tmp_path / "drive.mcap"
    resolve = setup_module.map_source(None, drive)
    assert callable(resolve)
    setup_module._load_map.cache_clear()
    road_map = resolve(60.1699, 24.9384)  # central Helsinki
    assert road_map is not None and road_map.path.name == "helsinki_centre.osm.pbf"
    assert road_map.intersections
    assert setup_module._load_map.cache_info().currsize == 1  # the other two: bounds only
    assert resolve(0.5, 0.5) is None  # nowhere near any of them
    assert setup_module._load_map.cache_info().currsize == 1
