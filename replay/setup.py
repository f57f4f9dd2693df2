"""Resolving a command's inputs: defaults beside the drive, shipped files, and their validation.

Shared by `replay`, `replay eval` and `replay train` so the three commands find maps, labels,
models and the vehicle description the same way.
"""

from __future__ import annotations

import argparse
import functools
import logging
from importlib import resources
from pathlib import Path
from typing import Literal

from estimator.dss_config import DssConfiguration
from estimator.models import MetastateModels
from geo.osm_map import RoadMap
from replay.can import CanDecoder
from replay.errors import DriveError, UsageError
from replay.labels import Labels, load_labels
from replay.pipeline import EstimatorSettings, MapResolver, labels_beside

log = logging.getLogger(__name__)

MAP_SUFFIXES = (".osm.pbf", ".osm", ".pbf", ".osm.xml")

#: The tuned defaults (README, "Choosing the defaults"): chosen from the held-out table.
DEFAULT_MODE: Literal["reset", "carry"] = "carry"
DEFAULT_WINDOW_S = 3.0


def shipped_models_path() -> Path:
    """The default metastate models, trained on the simulator's training corpus."""
    return Path(str(resources.files("estimator") / "data" / "models.npz"))


#: A vehicle description beside drives (used when --dbc / --signals are not given).
VEHICLE_DBC = "vehicle.dbc"
VEHICLE_SIGNALS = "vehicle.signals.toml"


def vehicle_beside(drive_path: Path) -> tuple[Path, Path] | None:
    """``vehicle.dbc`` + ``vehicle.signals.toml`` in the drive's folder, if both are there."""
    folder = drive_path.parent
    dbc, signals = folder / VEHICLE_DBC, folder / VEHICLE_SIGNALS
    return (dbc, signals) if dbc.is_file() and signals.is_file() else None


@functools.lru_cache(maxsize=8)
def _decoder_from(dbc: Path, signals: Path) -> CanDecoder:
    return CanDecoder.from_files(dbc, signals)


def decoder_for(args: argparse.Namespace, drive_path: Path, default: CanDecoder) -> CanDecoder:
    """The drive's CAN decoder: ``--dbc``/``--signals`` when given (*default*), else the vehicle
    description beside the drive (:func:`vehicle_beside`), else *default* (the reference vehicle)."""
    if getattr(args, "dbc", None) is not None or getattr(args, "signals", None) is not None:
        return default
    beside = vehicle_beside(drive_path)
    if beside is None:
        return default
    log.info("%s: CAN decoded with %s and %s beside it", drive_path, *beside)
    return _decoder_from(beside[0].resolve(), beside[1].resolve())


def load_settings(args: argparse.Namespace) -> EstimatorSettings:
    """Decoder, models, DSS configuration and estimator options from a parsed command line."""
    decoder = CanDecoder.from_files(args.dbc, args.signals)
    drive = getattr(args, "drive", None)
    if isinstance(drive, Path):
        decoder = decoder_for(args, drive, decoder)
    models_path = args.models if args.models is not None else shipped_models_path()
    if not models_path.exists():
        raise UsageError(f"{models_path}: model file not found (train one with `replay train`)")
    models = MetastateModels.load(models_path)
    dss_config = DssConfiguration.load(getattr(args, "dss_config", None))
    window = DEFAULT_WINDOW_S if getattr(args, "window", None) is None else args.window
    mode: Literal["reset", "carry"] = getattr(args, "dss_mode", None) or DEFAULT_MODE
    return EstimatorSettings(
        decoder=decoder,
        models=models,
        dss_config=dss_config,
        mode=mode,
        window_s=window if window > 0 else None,
        rate_hz=args.rate,
    )


def _is_map_file(path: Path) -> bool:
    return path.is_file() and any(path.name.endswith(suffix) for suffix in MAP_SUFFIXES)


@functools.lru_cache(maxsize=8)
def _load_map(path: Path, mtime_ns: int) -> RoadMap:
    """A map file read once per run (``replay eval`` resolves one per drive, mostly the same files);
    the modification time in the key reloads a file that changed."""
    return RoadMap.load(path)


def map_source(map_arg: Path | None, drive_path: Path) -> RoadMap | MapResolver | None:
    """``--map`` when given (loaded now: a bad map fails before any work), else a resolver.

    The resolver looks beside the drive for OpenStreetMap files and, once the drive's first GPS
    fix is known, uses the one whose area contains it. None of them containing it means no map:
    the paper's original HSS+HMM with every metastate in the DSS (and a warning).
    """
    if map_arg is not None:
        if not map_arg.exists():
            raise UsageError(f"{map_arg}: map file not found")
        return RoadMap.load(map_arg)
    folder = drive_path.parent  # a bag file's folder, or the folder holding a rosbag2 directory
    candidates = sorted(p for p in folder.iterdir() if _is_map_file(p)) if folder.is_dir() else []
    if not candidates:
        return None

    def resolve(lat: float, lon: float) -> RoadMap | None:
        for path in candidates:
            road_map = _load_map(path.resolve(), path.stat().st_mtime_ns)
            if road_map.bounds.contains(lat, lon, margin_deg=0.002):
                log.info("using map %s (contains the first fix %.5f, %.5f)", path, lat, lon)
                return road_map
        log.warning("no map beside the drive contains its first fix (%.5f, %.5f): running without a "
                    "map (every metastate in the DSS)", lat, lon)
        return None

    return resolve


def truth_for(labels_arg: Path | None, drive_path: Path, *, required: bool = False) -> Labels | None:
    """``--labels`` when given, else ``<drive stem>.labels.csv`` beside the drive."""
    path = labels_arg if labels_arg is not None else labels_beside(drive_path)
    if path is None:
        if required:
            raise DriveError(f"{drive_path}: no ground truth ({drive_path.stem}.labels.csv beside it)")
        return None
    if not path.exists():
        raise UsageError(f"{path}: labels file not found")
    return load_labels(path)


def output_path(drive_path: Path, output: Path | None) -> Path:
    """The .rrd to write: ``-o`` or the drive's path with suffix .rrd; never the input itself."""
    if output is None:
        output = drive_path.with_suffix(".rrd") if drive_path.suffix else drive_path.with_name(
            drive_path.name + ".rrd"
        )
    if output.resolve() == drive_path.resolve():
        raise UsageError(f"{output}: the output would overwrite the input drive; choose another -o")
    if output.is_dir():
        raise UsageError(f"{output}: is a directory; give a file name ending in .rrd")
    return output
