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


def test_a_map_whose_header_declares_another_area_is_not_read(tmp_path: Path) -> None:
    """Maps that declare their area (``<bounds>``, as the bundled exports do) far from the first fix
    are ruled out from their header alone; a map without a declared area is read for its bounds."""
    from replay import setup as setup_module

    recordings = Path(__file__).resolve().parents[1] / "recordings"
    names = ("berlin_adlershof.osm", "braunschweig.osm", "curved_motorway.osm", "e18_motorway.osm",
             "helsinki_centre.osm.pbf")  # fmt: skip
    for name in names:
        shutil.copy(recordings / name, tmp_path / name)
    resolve = setup_module.map_source(None, tmp_path / "drive.mcap")
    assert callable(resolve)
    setup_module._read_ways.cache_clear()
    road_map = resolve(60.1699, 24.9384)  # central Helsinki: its PBF declares no area
    assert road_map is not None and road_map.path.name == "helsinki_centre.osm.pbf"
    read = setup_module._read_ways.cache_info()
    assert read.currsize == 1  # the four maps of other areas: their headers only
    road_map = resolve(52.43, 13.53)  # Berlin-Adlershof: the first map, found by its data
    assert road_map is not None and road_map.path.name == "berlin_adlershof.osm"


def test_a_declared_area_a_little_smaller_than_the_data_still_finds_the_map(tmp_path: Path) -> None:
    """A header box is what the writer said: an extract's complete ways reach beyond its cut. A fix
    outside the declared box but on the map's roads (within the ~5 km margin) still gets the map."""
    from conftest import write_hand_map

    from geo.osm_map import declared_bounds, read_ways
    from replay import setup as setup_module

    path = write_hand_map(tmp_path / "area.osm", {1: (0.0, 0.0), 2: (2000.0, 0.0)},
                          [(10, [1, 2], {"highway": "primary"})])  # fmt: skip
    data = read_ways(path).bounds
    text = path.read_text(encoding="utf-8")
    west_half = (data.min_lon + data.max_lon) / 2  # the declared box covers only the western half
    box = (f'<bounds minlat="{data.min_lat:.7f}" minlon="{data.min_lon:.7f}" '
           f'maxlat="{data.max_lat + 0.001:.7f}" maxlon="{west_half:.7f}"/>')
    path.write_text(text.replace('generator="tests">', 'generator="tests">\n  ' + box, 1), encoding="utf-8")
    declared = declared_bounds(path)
    assert declared is not None and declared.max_lon < data.max_lon
    assert declared_bounds(tmp_path / "missing.osm") is None
    resolve = setup_module.map_source(None, tmp_path / "drive.mcap")
    assert callable(resolve)
    east_end = resolve(data.max_lat, data.max_lon)  # outside the declared box, on the road
    assert east_end is not None and east_end.path.name == "area.osm"
    assert resolve(data.max_lat + 1.0, data.max_lon) is None  # a degree away: ruled out unread


def test_an_unreadable_map_is_skipped_when_another_covers_the_drive(tmp_path: Path) -> None:
    """A fleet folder with one broken map among good ones: drives the good ones cover keep their
    map (the broken one becomes a warning naming it); a drive only the broken one could cover
    fails with its error, naming it, rather than running without a map."""
    import pytest

    from geo.errors import MapError
    from replay import setup as setup_module

    recordings = Path(__file__).resolve().parents[1] / "recordings"
    shutil.copy(recordings / "helsinki_centre.osm.pbf", tmp_path / "helsinki_centre.osm.pbf")
    broken = tmp_path / "a_broken.osm.pbf"  # sorts first, declares no area: it has to be read
    broken.write_bytes(b"\x00\x00\x00\x0eOSMHeader" + os.urandom(64))
    resolve = setup_module.map_source(None, tmp_path / "drive.mcap")
    assert callable(resolve)
    warnings: list[str] = []
    road_map = resolve(60.1699, 24.9384, warnings.append)  # central Helsinki
    assert road_map is not None and road_map.path.name == "helsinki_centre.osm.pbf"
    assert len(warnings) == 1 and str(broken) in warnings[0] and "helsinki_centre.osm.pbf" in warnings[0]
    with pytest.raises(MapError, match=r"a_broken\.osm\.pbf"):
        resolve(0.5, 0.5, warnings.append)  # no readable map covers it: the broken one may be its map
