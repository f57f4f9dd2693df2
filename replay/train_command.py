"""`replay train DRIVES... -o models.npz`: Baum-Welch metastate HMMs from labelled drives.

Steps: read each drive's frames through the Kalman filter and the feature extractor (the same code
the replay uses, so training and estimation see identical features), take each frame's label from
the ground truth, cut the labelled runs into segments, train one GMM-HMM per maneuver, learn the
metastate FSM from the label sequences, and write the model file.
"""

from __future__ import annotations

import argparse
import dataclasses
import logging
import math
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from estimator.features import FEATURE_SET_VERSION, FeatureExtractor
from estimator.fsm import learn_fsm
from estimator.training import (
    TrainingConfig,
    cut_segments,
    merge_segments,
    segment_maneuvers,
    train_metastates,
)
from geo.osm_map import RoadMap
from geo.rcs import RcsConfig, RoadwayClassifier
from replay.can import CanDecoder
from replay.errors import DriveError
from replay.labels import Labels
from replay.pipeline import ContinuousFront, MapResolver
from replay.setup import decoder_for, map_source, truth_for
from replay.sources import open_drive

log = logging.getLogger(__name__)


@dataclasses.dataclass(frozen=True)
class LabelledDrive:
    """One drive's feature matrix and the label of each frame."""

    path: Path
    features: np.ndarray  # (T, F)
    labels: tuple[str, ...]


def feature_frames(
    drive_path: Path, decoder: CanDecoder, rate_hz: float, topics: dict[str, str] | None = None,
    road_map: RoadMap | MapResolver | None = None,
) -> Iterator[tuple[int, np.ndarray]]:
    """(t_ns, feature vector) per frame: the replay's CSS, RC (with the map beside the drive, for
    the map-relative features) and feature steps, without the DSS."""
    with open_drive(drive_path, topics) as drive:
        front = ContinuousFront(decoder, rate_hz)
        classifier: RoadwayClassifier | None = None
        source = road_map
        for bundle in front.aligner.frames(drive.records()):
            obs = bundle.observation
            css = front.estimate_css(obs)
            projection = front.aligner.projection
            if classifier is None and projection is not None and source is not None:
                found = source(projection.origin_lat, projection.origin_lon) if callable(source) else source
                source = found
                if found is not None:
                    classifier = RoadwayClassifier(found, projection, RcsConfig())
            road = None
            if classifier is not None and css.initialised and math.isfinite(css.x) and math.isfinite(css.y):
                road = classifier.update(css.t_ns, css.x, css.y, css.heading)
            yield obs.t_ns, front.extract_features(obs, css, road)


def labelled_drive(drive_path: Path, truth: Labels, decoder: CanDecoder, rate_hz: float,
                   topics: dict[str, str] | None = None,
                   road_map: RoadMap | MapResolver | None = None) -> LabelledDrive:
    times: list[int] = []
    rows: list[np.ndarray] = []
    for t_ns, features in feature_frames(drive_path, decoder, rate_hz, topics, road_map):
        times.append(t_ns)
        rows.append(features)
    if not rows:
        raise DriveError(f"{drive_path}: no observation frames could be formed")
    return LabelledDrive(drive_path, np.vstack(rows), tuple(truth.truth_at(times)))


def train_command(args: argparse.Namespace) -> int:
    decoder = CanDecoder.from_files(args.dbc, args.signals)
    hyper = TrainingConfig()
    overrides = {"n_states": args.states, "n_mix": args.mix, "min_examples": args.min_examples}
    hyper = dataclasses.replace(hyper, **{k: v for k, v in overrides.items() if v is not None})
    drives = [
        labelled_drive(path, truth_for(None, path, required=True), decoder_for(args, path, decoder),  # type: ignore[arg-type]
                       args.rate, dict(args.topic), map_source(getattr(args, "map", None), path))
        for path in args.drives
    ]
    speed = FeatureExtractor(rate_hz=args.rate).names.index("speed")
    segments = merge_segments(*(cut_segments(d.features, d.labels, config=hyper.segments,
                                             speed=d.features[:, speed]) for d in drives))
    if not args.quiet:
        counts = ", ".join(f"{m} {len(v)}" for m, v in segments.items())
        frames = sum(len(d.labels) for d in drives)
        minutes = frames / args.rate / 60
        print(f"{len(drives)} drives, {frames} frames ({minutes:.1f} min); segments: {counts}")
    fsm = learn_fsm([d.labels for d in drives], segment_maneuvers(segments))
    extractor = FeatureExtractor(rate_hz=args.rate)
    models = train_metastates(
        segments, extractor.names, extractor.units, hyper, random_state=args.seed,
        drives=[str(d.path) for d in drives], fsm=fsm, feature_set=FEATURE_SET_VERSION,
    )
    args.output.parent.mkdir(parents=True, exist_ok=True)
    models.save(args.output)
    if not args.quiet:
        print(f"wrote {args.output}: {len(models.maneuvers)} metastates ({', '.join(models.maneuvers)})")
    return 0
