"""`replay train DRIVES... -o models.npz`: Baum-Welch metastate HMMs from labelled drives.

Steps: read each drive's frames through the continuous front of the replay (alignment, Kalman
filter, RC, features: the same code the replay uses, so training and estimation see identical
features), take each frame's label from the ground truth, cut the labelled runs into segments,
train one GMM-HMM per maneuver (each restart of each one an engine task, run in parallel), learn
the metastate FSM from the label sequences, and write the model file with its provenance (tool
version, settings, the vehicle files' SHA-256, the drives). A drive that cannot be read is listed
with its reason and training goes on with the others (exit 3; with ``--strict`` the first failure
ends the run with exit 2 and no model is written).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import logging
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from estimator.arbiter import CLASS_WEIGHT_POWER, REGULARISATION_C, train_arbiter
from estimator.dss_config import DssConfiguration
from estimator.errors import TrainingError
from estimator.features import FEATURE_SET_1, FEATURE_SET_VERSION
from estimator.fsm import learn_fsm
from estimator.models import MetastateModels
from estimator.training import (
    FitJob,
    FitResult,
    TrainingConfig,
    cut_segments,
    fit_restart,
    merge_segments,
    segment_maneuvers,
    train_metastates,
)
from estimator.vocabulary import RC_UNKNOWN
from geo.osm_map import RoadMap
from replay.can import DEFAULT_DBC, DEFAULT_SIGNALS, CanDecoder
from replay.errors import DRIVE_ERRORS, EXIT_SOME_FAILED, DriveError
from replay.eval_command import internal_failure
from replay.fleet.engine import Engine, TaskFailure, make_engine
from replay.fleet.inputs import DriveRef, expand_drives, materialise
from replay.labels import Labels, require_overlap
from replay.outputs import atomic_write, check_drive, guard_run, scratch_folder
from replay.pipeline import ContinuousFront
from replay.provenance import InputFile, tool_version
from replay.settings import Settings
from replay.setup import MapResolver, map_source, settings_from_args, truth_for, vehicle_decoder
from replay.sources import open_drive

log = logging.getLogger(__name__)


@dataclasses.dataclass(frozen=True)
class LabelledDrive:
    """One drive's feature matrix and the label of each frame."""

    path: Path
    features: np.ndarray  # (T, F)
    labels: tuple[str, ...]
    feature_names: tuple[str, ...]
    feature_units: tuple[str, ...]
    #: each frame's external states (rc, ecs, tcs): the DSS members the arbiter is trained under
    external: tuple[tuple[str, str, str], ...] = ()


def labelled_drive(drive_path: Path, truth: Labels, decoder: CanDecoder, settings: Settings, *,
                   topics: dict[str, str] | None = None,
                   road_map: RoadMap | MapResolver | None = None) -> LabelledDrive:
    """Every frame's features (the replay's steps 1-6) and its label."""
    times: list[np.ndarray] = []
    rows: list[np.ndarray] = []
    external: list[tuple[str, str, str]] = []
    check_drive(drive_path)
    with open_drive(drive_path, topics, timeline=settings.timeline) as drive:
        require_overlap(truth, drive)
        front = ContinuousFront(decoder, settings, path=drive_path, road_map=road_map)
        for block in front.blocks(drive):
            times.append(block.aligned.observations.t_ns)
            rows.append(block.features)
            external.extend(zip(block.external.rc, block.external.ecs, block.external.tcs, strict=True))
    if not rows:
        raise DriveError(f"{drive_path}: no observation frames could be formed")
    extractor = front.features.extractor
    t_ns = np.concatenate(times)
    return LabelledDrive(drive_path, np.vstack(rows), tuple(truth.truth_at(t_ns)),
                         tuple(extractor.names), tuple(extractor.units), tuple(external))


def without_map_features(drive: LabelledDrive) -> LabelledDrive:
    """The drive's features of set 1 only (CAN and Kalman state; no map-relative feature), and RC
    Unknown at every frame: models for drives without a map run with every metastate in the DSS."""
    cols = [drive.feature_names.index(n) for n in FEATURE_SET_1]
    return dataclasses.replace(drive, features=drive.features[:, cols], feature_names=FEATURE_SET_1,
                               feature_units=tuple(drive.feature_units[i] for i in cols),
                               external=tuple((RC_UNKNOWN, ecs, tcs) for _, ecs, tcs in drive.external))


@dataclasses.dataclass(frozen=True)
class TrainShared:
    """What every drive of a training run shares (shipped once to each worker)."""

    decoder: CanDecoder
    settings: Settings
    topics: Mapping[str, str]
    map: Path | None
    storage_options: Mapping[str, Any]
    #: --dbc / --signals given: every drive uses them (else a vehicle description beside a drive wins)
    explicit_vehicle: bool = False


@dataclasses.dataclass(frozen=True)
class TrainOutcome:
    path: str
    drive: LabelledDrive | None = None
    error: str | None = None
    internal: bool = False  # the failure was a bug, not a bad drive (its traceback was logged): exit 1


def features_task(ref: DriveRef, shared: TrainShared) -> TrainOutcome:
    """One drive's features and labels (on a worker): the replay's steps 1-6."""
    with scratch_folder("replay-train-") as scratch:  # a killed worker's is removed by the next
        try:
            local = materialise(ref, scratch, shared.storage_options)
            truth = truth_for(None, local, required=True)
            assert truth is not None
            decoder = shared.decoder if shared.explicit_vehicle else vehicle_decoder(local, shared.decoder)
            drive = labelled_drive(local, truth, decoder, shared.settings, topics=dict(shared.topics),
                                   road_map=map_source(shared.map, local))
        except DRIVE_ERRORS as err:
            return TrainOutcome(ref.uri, error=str(err))
        except Exception as err:  # a bug met on one drive: the others still train; exit 1 at the end
            return TrainOutcome(ref.uri, error=internal_failure(Path(ref.uri), err).error, internal=True)
    return TrainOutcome(ref.uri, dataclasses.replace(drive, path=Path(ref.uri)))


def fit_task(job: FitJob, _shared: None) -> FitResult:
    """One Baum-Welch run (on a worker)."""
    return fit_restart(job)


def fits_on(engine: Engine, jobs: Sequence[FitJob]) -> list[FitResult]:
    """The metastates' Baum-Welch runs as engine tasks, in parallel; results in the jobs' order."""
    results: dict[int, FitResult] = {}
    for index, result in engine.map(fit_task, jobs, None):
        if isinstance(result, TaskFailure):
            job = jobs[index]
            raise TrainingError(f"{job.maneuver}: Baum-Welch run {job.restart} did not finish: "
                                f"{result.reason}")
        results[index] = result
    return [results[i] for i in range(len(jobs))]


def with_arbiter(models: MetastateModels, drives: Sequence[LabelledDrive], settings: Settings,
                 config: DssConfiguration, *, quiet: bool = False) -> MetastateModels:
    """*models* with the carry DSS's arbiter fitted on the training drives (estimator/arbiter.py):
    the DSS of these settings and this DSS configuration, as the replay runs it."""
    trained = set(models.maneuvers)
    runs = [(d.features, d.labels,
             [tuple(m for m in config.members_for(*states) if m in trained) for states in d.external])
            for d in drives]
    dss = settings.dss
    arbiter = train_arbiter(models, runs, window_frames=dss.window_frames(settings.align.rate_hz),
                            **dss.carry_options())
    frames = sum(len(d.labels) for d in drives)
    if not quiet:
        print(f"arbiter: {frames} frames, {len(arbiter.classes)} maneuvers")
    # how it was fitted, beside the HMMs' provenance: enough to fit it again the same way
    provenance = {**models.provenance, "arbiter": {
        "frames": frames, "classes": list(arbiter.classes), "margin": arbiter.margin,
        "regularisation_c": REGULARISATION_C, "class_weight_power": CLASS_WEIGHT_POWER,
        "window_frames": dss.window_frames(settings.align.rate_hz),
        "dss_config": [str(p) for p in config.paths]}}
    return dataclasses.replace(models, arbiter=arbiter, provenance=provenance)


def train_command(args: argparse.Namespace) -> int:
    storage_options = json.loads(args.storage_options) if args.storage_options else {}
    refs = expand_drives(args.drives, storage_options)
    # replay.outputs: -o is refused before any work when it is an input (a drive, labels, map ...)
    guard_run(args, [Path(r.uri) for r in refs if not r.remote]).check(args.output, "model file")
    settings = settings_from_args(args)
    DssConfiguration.load(getattr(args, "dss_config", None))  # a bad file fails before any work
    decoder = CanDecoder.from_files(args.dbc, args.signals)
    hyper = TrainingConfig()
    overrides = {"n_states": args.states, "n_mix": args.mix, "min_examples": args.min_examples}
    hyper = dataclasses.replace(hyper, **{k: v for k, v in overrides.items() if v is not None})
    shared = TrainShared(decoder, settings, dict(args.topic), args.map, storage_options,
                         explicit_vehicle=args.dbc is not None or args.signals is not None)
    # One engine for both phases: the drives' features, then the Baum-Welch runs. One drive trains
    # in this process unless --workers asks for more (a Ray start costs more than a small fit).
    engine = make_engine(args.workers, args.address, max(len(refs), args.workers or 1))
    try:
        return _train_on(engine, args, refs, shared, hyper)
    finally:
        engine.close()


def _train_on(engine: Engine, args: argparse.Namespace, refs: list[DriveRef], shared: TrainShared,
              hyper: TrainingConfig) -> int:
    settings = shared.settings
    outcomes: dict[int, TrainOutcome] = {}
    for index, result in engine.map(features_task, refs, shared):
        if isinstance(result, TaskFailure):
            result = TrainOutcome(refs[index].uri, error=f"{refs[index].uri}: {result.reason}")
        outcomes[index] = result
    ordered = [outcomes[i] for i in sorted(outcomes)]
    drives = [o.drive for o in ordered if o.drive is not None]
    failed = [str(o.error) for o in ordered if o.error is not None]
    internal = any(o.internal for o in ordered)
    if failed and (len(refs) == 1 or args.strict) and not internal:
        raise DriveError(failed[0])  # one drive, or --strict: the first failure ends the run, no model
    for error in failed:
        print(f"replay: error: {error}", file=sys.stderr)
    if not drives or (failed and args.strict):
        if internal:
            return 1
        raise DriveError(f"none of the {len(refs)} drives could be read for training (each listed above)")
    if getattr(args, "without_map_features", False):
        drives = [without_map_features(d) for d in drives]
    speed = drives[0].feature_names.index("speed")  # Stop is cut into its braking and standing phases
    segments = merge_segments(*(cut_segments(d.features, d.labels, config=hyper.segments,
                                             speed=d.features[:, speed]) for d in drives))
    rate = settings.align.rate_hz
    if not args.quiet:
        counts = ", ".join(f"{m} {len(v)}" for m, v in segments.items())
        frames = sum(len(d.labels) for d in drives)
        print(f"{len(drives)} drives, {frames} frames ({frames / rate / 60:.1f} min); segments: {counts}")
    fsm = learn_fsm([d.labels for d in drives], segment_maneuvers(segments))
    models = train_metastates(
        segments, drives[0].feature_names, drives[0].feature_units, hyper, random_state=args.seed,
        drives=[str(d.path) for d in drives], fsm=fsm, feature_set=FEATURE_SET_VERSION,
        map_fits=lambda jobs: fits_on(engine, jobs),
    )
    if not getattr(args, "no_arbiter", False):
        config = DssConfiguration.load(getattr(args, "dss_config", None))
        models = with_arbiter(models, drives, settings, config, quiet=args.quiet)
    inputs = [InputFile.of("dbc", args.dbc or DEFAULT_DBC),
              InputFile.of("signals", args.signals or DEFAULT_SIGNALS)]
    provenance = {
        **models.provenance,
        "tool_version": tool_version(),
        "feature_set": FEATURE_SET_VERSION,
        "settings": settings.to_dict(),
        "settings_sha256": settings.digest(),
        "inputs": [{"role": f.role, "path": f.path, "sha256": f.sha256} for f in inputs],
    }
    models = dataclasses.replace(models, provenance=provenance)
    with atomic_write(args.output, verify=MetastateModels.load, what="model file") as partial:
        models.save(partial)  # verified by loading it back before it takes the output's name
    if not args.quiet:
        print(f"wrote {args.output}: {len(models.maneuvers)} metastates ({', '.join(models.maneuvers)})")
    if failed:
        print(f"{len(failed)} of {len(refs)} drives could not be read (listed above); trained on the "
              f"other {len(drives)}", file=sys.stderr)
        if internal:
            return 1
        return 2 if getattr(args, "strict", False) else EXIT_SOME_FAILED
    return 0
