"""Resolving a command's inputs: defaults beside the drive, shipped files, and their validation.

Shared by `replay`, `replay eval` and `replay train` so the three commands find maps, labels,
models and the vehicle description the same way.
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import logging
from collections.abc import Callable
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any, Protocol

from estimator.dss_config import DssConfiguration
from estimator.models import MetastateModels
from geo.errors import MapError
from geo.osm_map import Bounds, MapWays, RoadMap, declared_bounds, read_ways
from replay.beside import is_file, maps_in
from replay.can import DEFAULT_DBC, DEFAULT_SIGNALS, CanDecoder
from replay.errors import DriveError, UsageError
from replay.labels import Labels, load_labels
from replay.provenance import InputFile, Provenance, tool_version
from replay.settings import Settings

log = logging.getLogger(__name__)


class MapResolver(Protocol):
    """Finds the map for a drive once its first GPS fix is known: (lat, lon) -> map or None.

    *warn* hears of maps beside the drive that could not be read but were not needed (another one
    covers the drive): they become the drive's warnings.
    """

    def __call__(self, lat: float, lon: float, warn: Callable[[str], None] = ...) -> RoadMap | None: ...


@dataclass(frozen=True)
class EstimatorSetup:
    """Everything loaded once and shared by every drive of a run (replay, eval, train, batch).

    Immutable and picklable: a fleet run ships one to each worker, which keeps it for every
    drive it processes. Per-drive state (CAN statistics, filters, the DSS) lives in the pipeline.
    """

    decoder: CanDecoder
    models: MetastateModels
    dss_config: DssConfiguration
    settings: Settings = field(default_factory=Settings)
    provenance: Provenance | None = None
    #: --dbc / --signals were given: every drive uses them (else a vehicle.dbc beside a drive wins)
    explicit_vehicle: bool = False
    #: the shipped models for drives without a map (no map-relative features): used instead of
    #: ``models`` for a drive with no map at all (``--models`` not given; see :meth:`for_drive`)
    models_without_map: MetastateModels | None = None

    @property
    def rate_hz(self) -> float:
        return self.settings.align.rate_hz

    @property
    def window_frames(self) -> int | None:
        return self.settings.dss.window_frames(self.settings.align.rate_hz)

    @property
    def arbitrated(self) -> bool:
        """The estimate follows the model file's arbiter (estimator/arbiter.py): it has one, the
        DSS runs in carry mode and ``dss.arbiter`` is on."""
        dss = self.settings.dss
        return self.models.arbiter is not None and dss.arbiter and dss.mode == "carry"

    def for_drive(self, road_map: object) -> EstimatorSetup:
        """The setup of one drive: with no map at all (*road_map* None) and shipped models for
        that case, those; else this one. Models trained with map features lose most of their
        accuracy without a map (docs/ESTIMATOR.md, fifth round)."""
        if road_map is not None or self.models_without_map is None:
            return self
        return dataclasses.replace(self, models=self.models_without_map, models_without_map=None)

    def with_provenance(self, inputs: tuple[InputFile, ...]) -> EstimatorSetup:
        provenance = Provenance(tool_version(), inputs, self.settings.to_dict(), self.settings.digest())
        return dataclasses.replace(self, provenance=provenance)


def shipped_models_path() -> Path:
    """The default metastate models, trained on the simulator's training corpus."""
    return Path(str(resources.files("estimator") / "data" / "models.npz"))


def shipped_models_without_map_path() -> Path:
    """The default models for drives without a map: the same training, without the map features."""
    return Path(str(resources.files("estimator") / "data" / "models_without_map.npz"))


def settings_from_args(args: argparse.Namespace) -> Settings:
    """``--config`` laid over the defaults, then the command line's options over that."""
    settings = Settings.load(getattr(args, "config", None))
    overrides: dict[str, Any] = dict(getattr(args, "set", None) or [])
    for option, dotted in CLI_SETTINGS.items():
        value = getattr(args, option, None)
        if value is not None:
            overrides[dotted] = value
    return settings.with_overrides(overrides)


#: Command-line options that set a field of the settings tree (argparse dest -> section.key).
CLI_SETTINGS: dict[str, str] = {
    "rate": "align.rate_hz",
    "dss_mode": "dss.mode",
    "window": "dss.window_s",
}


def load_setup(args: argparse.Namespace) -> EstimatorSetup:
    """Decoder, models, DSS configuration and settings from a parsed command line, with provenance."""
    setup = build_setup(
        settings=settings_from_args(args), models=args.models, dss_config=getattr(args, "dss_config", None),
        dbc=args.dbc, signals=args.signals,
    )
    check_external_states(args, setup.dss_config)
    return setup


def build_setup(
    *,
    settings: Settings | None = None,
    models: str | Path | None = None,
    dss_config: str | Path | None = None,
    dbc: str | Path | None = None,
    signals: str | Path | None = None,
) -> EstimatorSetup:
    """Load everything a run shares (None: the shipped or default file), with its provenance."""
    decoder = CanDecoder.from_files(dbc, signals)
    models_path = Path(models) if models is not None else shipped_models_path()
    if not models_path.exists():
        raise UsageError(f"{models_path}: model file not found (train one with `replay train`)")
    loaded = MetastateModels.load(models_path)
    no_map_path = shipped_models_without_map_path()
    # the shipped models come with their twin for drives without a map; --models replaces both
    without_map = MetastateModels.load(no_map_path) if models is None and no_map_path.exists() else None
    dss = DssConfiguration.load(dss_config)
    inputs = [
        InputFile.of("models", models_path),
        *([InputFile.of("models-without-map", no_map_path)] if without_map is not None else []),
        *(InputFile.of("dss", p) for p in dss.paths),
        InputFile.of("dbc", dbc if dbc is not None else DEFAULT_DBC),
        InputFile.of("signals", signals if signals is not None else DEFAULT_SIGNALS),
    ]
    setup = EstimatorSetup(decoder, loaded, dss, settings if settings is not None else Settings(),
                           explicit_vehicle=dbc is not None or signals is not None,
                           models_without_map=without_map)
    return setup.with_provenance(tuple(inputs))


#: A vehicle description beside drives (used when --dbc / --signals are not given): a fleet of
#: several cars keeps each car's drives in a folder with its DBC and signal map.
VEHICLE_DBC = "vehicle.dbc"
VEHICLE_SIGNALS = "vehicle.signals.toml"


def vehicle_beside(drive_path: Path) -> tuple[Path, Path] | None:
    """``vehicle.dbc`` + ``vehicle.signals.toml`` in the drive's folder, if both are there."""
    folder = drive_path.parent
    dbc, signals = folder / VEHICLE_DBC, folder / VEHICLE_SIGNALS
    return (dbc, signals) if dbc.is_file() and signals.is_file() else None


@functools.lru_cache(maxsize=8)
def _decoder_from(dbc: Path, signals: Path, mtimes: tuple[int, int]) -> CanDecoder:
    return CanDecoder.from_files(dbc, signals)


def decoder_for(drive_path: Path, setup: EstimatorSetup) -> CanDecoder:
    """The drive's CAN decoder: the run's when ``--dbc``/``--signals`` were given, else the vehicle
    description beside the drive (:func:`vehicle_beside`), else the run's default."""
    return setup.decoder if setup.explicit_vehicle else vehicle_decoder(drive_path, setup.decoder)


def vehicle_decoder(drive_path: Path, default: CanDecoder) -> CanDecoder:
    """The decoder of the vehicle description beside *drive_path*, else *default*."""
    beside = vehicle_beside(drive_path)
    if beside is None:
        return default
    log.info("%s: CAN decoded with %s and %s beside it", drive_path, *beside)
    dbc, signals = (p.resolve() for p in beside)
    return _decoder_from(dbc, signals, (dbc.stat().st_mtime_ns, signals.stat().st_mtime_ns))


def check_external_states(args: argparse.Namespace, dss_config: DssConfiguration) -> None:
    """``--ecs`` / ``--tcs`` must name a state of the DSS configuration (an unknown one would run
    the whole drive on the configuration's fallback without a word)."""
    for option, known in (("ecs", dss_config.ecs_states), ("tcs", dss_config.tcs_states)):
        value = getattr(args, option, None)
        if value is not None and value not in known:
            files = ", ".join(str(p) for p in dss_config.paths)
            raise UsageError(f"--{option} {value!r} is not one of the {option.upper()} states of the DSS "
                             f"configuration ({files}: {', '.join(known)})")


def labels_beside(drive_path: Path) -> Path | None:
    """``<drive stem>.labels.csv`` next to the drive, if present (contract: ground truth)."""
    stem = drive_path.name[: -len(drive_path.suffix)] if drive_path.suffix else drive_path.name
    candidate = drive_path.with_name(f"{stem}.labels.csv")
    return candidate if is_file(candidate) else None


#: A map whose header declares an area this far (degrees, ~5 km and more) from the first fix is not
#: read at all: a declared box may be a little smaller than the data it holds (an extract's
#: complete ways reach beyond its cut); the margin keeps such a map.
DECLARED_AREA_MARGIN_DEG = 0.05


@functools.lru_cache(maxsize=64)
def _declared_bounds(path: Path, mtime_ns: int) -> Bounds | None:
    return declared_bounds(path)


@functools.lru_cache(maxsize=8)
def _read_ways(path: Path, mtime_ns: int) -> MapWays:
    """A map file's ways read once per run (``replay eval`` resolves one per drive, mostly the
    same files); the modification time in the key reloads a file that changed."""
    return read_ways(path)


@functools.lru_cache(maxsize=8)
def _load_map(path: Path, mtime_ns: int) -> RoadMap:
    """The map of a file (its intersections found), once per run."""
    return RoadMap.from_ways(_read_ways(path, mtime_ns))


def map_source(map_arg: Path | None, drive_path: Path) -> RoadMap | MapResolver | None:
    """``--map`` when given (loaded now: a bad map fails before any work), else a resolver.

    The resolver looks beside the drive for OpenStreetMap files and, once the drive's first GPS
    fix is known, uses the one whose area contains it. None of them containing it means no map:
    the paper's original HSS+HMM with every metastate in the DSS (and a warning). A map that cannot
    be read is skipped with a warning when another one covers the drive; when none does, its
    :class:`MapError` fails the drive (it may have been the drive's own map).
    """
    if map_arg is not None:
        if not map_arg.is_file():
            raise UsageError(f"{map_arg}: map file not found")
        return _load_map(map_arg.resolve(), map_arg.stat().st_mtime_ns)
    folder = drive_path.parent  # a bag file's folder, or the folder holding a rosbag2 directory
    candidates = maps_in(folder)
    if not candidates:
        return None

    def resolve(lat: float, lon: float, warn: Callable[[str], None] = log.warning) -> RoadMap | None:
        unreadable: list[MapError] = []
        for path in candidates:
            key = path.resolve(), path.stat().st_mtime_ns
            declared = _declared_bounds(*key)  # the header: a map of another city is not even read
            if declared is not None and not declared.contains(lat, lon, margin_deg=DECLARED_AREA_MARGIN_DEG):
                continue
            try:  # the bounds first: the intersections only of the map that is used
                covers = _read_ways(*key).bounds.contains(lat, lon, margin_deg=0.002)
            except MapError as exc:  # one broken map in a folder of many must not cost every drive
                unreadable.append(exc)
                continue
            if covers:
                log.info("using map %s (contains the first fix %.5f, %.5f)", path, lat, lon)
                for skipped in unreadable:
                    warn(f"{skipped} (skipped: {path.name} beside the drive covers it)")
                return _load_map(*key)
        if unreadable:
            # it may have been the drive's own map: the user learns it is broken rather than getting
            # a run without a map
            raise unreadable[0]
        return None  # LocateStage says so, as one of the drive's warnings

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
    """The .rrd to write: ``-o`` or the drive's path with suffix .rrd (checked by
    :class:`replay.outputs.OutputGuard`: never an input, a directory or a device)."""
    if output is not None:
        return output
    if drive_path.suffix:
        return drive_path.with_suffix(".rrd")
    return drive_path.with_name(drive_path.name + ".rrd")
