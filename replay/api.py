"""The notebook API: a drive's estimate as tables, or its aligned frames, in a few lines.

>>> import replay
>>> frames = replay.estimate("drive.mcap")            # pandas.DataFrame, one row per frame
>>> tables = replay.analyse("drive.mcap")             # frames, drive, events, mismatches
>>> for frame in replay.iter_frames("drive.mcap"):
...     print(frame.observation.t_ns, frame.observation.signals["speed"])

Nothing is written: the tables are the same ones ``replay batch`` stores as Parquet.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import pandas as pd

    from replay.settings import Settings
    from replay.tables import DriveTables

from replay.align import DEFAULT_BLOCK_FRAMES, AlignedBlock, Aligner, FrameBundle
from replay.can import CanDecoder
from replay.sources import Drive, open_drive

__all__ = ["AlignedBlock", "Drive", "FrameBundle", "analyse", "estimate", "iter_blocks", "iter_frames",
           "open_drive"]


def iter_frames(
    path: str | Path,
    dbc: str | Path | None = None,
    signals: str | Path | None = None,
    rate_hz: float = 10.0,
    topics: Mapping[str, str] | None = None,
) -> Iterator[FrameBundle]:
    """Frames of the drive at ``path`` (see :mod:`replay.align`), decoded with ``dbc``/``signals``
    (None = the reference vehicle). The drive is closed when the iterator is exhausted or closed.

    Raises :class:`~replay.errors.DriveError` / :class:`~replay.errors.CanConfigError` at the
    first ``next()``, naming the file.
    """
    decoder = CanDecoder.from_files(dbc, signals)
    with open_drive(path, topics) as drive:
        yield from Aligner(decoder, rate_hz).frames(drive.records())


def iter_blocks(
    path: str | Path,
    dbc: str | Path | None = None,
    signals: str | Path | None = None,
    rate_hz: float = 10.0,
    topics: Mapping[str, str] | None = None,
    block_frames: int = DEFAULT_BLOCK_FRAMES,
) -> Iterator[AlignedBlock]:
    """The same frames as :func:`iter_frames`, a block of arrays at a time (:class:`AlignedBlock`)."""
    decoder = CanDecoder.from_files(dbc, signals)
    with open_drive(path, topics) as drive:
        yield from Aligner(decoder, rate_hz, block_frames).blocks(drive.records())


def analyse(
    drive: str | Path,
    *,
    models: str | Path | None = None,
    map: str | Path | None = None,
    labels: str | Path | None = None,
    dbc: str | Path | None = None,
    signals: str | Path | None = None,
    dss_config: str | Path | None = None,
    settings: Settings | str | Path | None = None,
    topics: Mapping[str, str] | None = None,
) -> DriveTables:
    """Run one drive through the estimator and return its tables (nothing is written).

    The arguments are the CLI's (None: the shipped models, a map and labels found beside the drive,
    the reference vehicle, the default settings; *settings* may be a :class:`~replay.settings.Settings`
    or a TOML file). Raises the tool's errors (:class:`~replay.errors.ReplayError` ...) naming the file.
    """
    from replay.pipeline import DrivePipeline
    from replay.run import run_drive
    from replay.settings import Settings as SettingsTree
    from replay.setup import build_setup, decoder_for, map_source, truth_for
    from replay.tables import DriveSummary, DriveTables, TableSink, drives_table

    tree = settings if isinstance(settings, SettingsTree) else SettingsTree.load(settings)
    setup = build_setup(settings=tree, models=models, dss_config=dss_config, dbc=dbc, signals=signals)
    path = Path(drive)
    with open_drive(path, topics) as opened:
        truth = truth_for(Path(labels) if labels is not None else None, path)
        pipeline = DrivePipeline(opened, setup, road_map=map_source(Path(map) if map else None, path),
                                 truth=truth, decoder=decoder_for(path, setup))
        provenance = setup.provenance.to_json() if setup.provenance is not None else None
        sink = TableSink(path.stem, setup.models.maneuvers, pipeline.features.names, provenance)
        run = run_drive(pipeline, sink, quiet=True)
        road_map = pipeline.road_map
        summary = DriveSummary(
            drive=path.stem, path=str(path), duration_s=run.duration_s, frames=run.frames,
            segments=pipeline.front.aligner.stats.segments, streams=opened.streams,
            warnings=run.warnings, partial=bool(getattr(opened, "partial", False)),
            map=str(road_map.path) if road_map is not None else None, wall_s=run.wall_s,
            evaluation=run.evaluation,
        )
    return DriveTables(
        frames=sink.frames_table().to_pandas(),
        drive=drives_table([summary.row()]).to_pandas(),
        events=sink.events_table().to_pandas(),
        mismatches=sink.mismatches_table().to_pandas(),
    )


def estimate(drive: str | Path, **options: object) -> pd.DataFrame:
    """The per-frame table of one drive (see :func:`analyse` for the options), nothing written."""
    return analyse(drive, **options).frames  # type: ignore[arg-type]
