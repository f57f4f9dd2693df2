"""Tuning and transfer harness: the replay's own steps with the per-drive work cached.

Every drive of a corpus is run once through the replay's aligner, Kalman filter, roadway
classifier (map beside the drive, ``update`` with hysteresis, exactly as ``DrivePipeline``) and
feature extractor (all features of this version); the per-frame features, RC state and truth (both
label conventions) are cached in ``<cache>/<drive>.npz``. Training (``train_metastates`` on
``cut_segments`` of the cached features) and evaluation (``Dss.configure`` per frame as
``DrivePipeline.reconfigure_dss``, ``Dss.step``, ``replay.evaluation.DriveEvaluator``) then take
seconds to minutes instead of re-reading drives. Same figures as ``replay eval`` (a test of the
harness: ``python benchmarks/tune.py check``).

    python benchmarks/tune.py cache corpus/train corpus/val ...        # once per corpus
    python benchmarks/tune.py train --train corpus/train -o m.npz       # like `replay train`
    python benchmarks/tune.py eval --models m.npz corpus/val            # like `replay eval`
    python benchmarks/tune.py loao --train corpus/train corpus/train2 --test corpus/heldout
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from estimator.dss import Dss  # noqa: E402
from estimator.dss_config import DssConfiguration  # noqa: E402
from estimator.features import ALL_NAMES, ALL_UNITS, FEATURE_SET_VERSION, FeatureExtractor  # noqa: E402
from estimator.fsm import learn_fsm  # noqa: E402
from estimator.models import MetastateModels  # noqa: E402
from estimator.training import (  # noqa: E402
    TrainingConfig,
    cut_segments,
    merge_segments,
    segment_maneuvers,
    train_metastates,
)
from estimator.vocabulary import MANEUVERS, RC_UNKNOWN  # noqa: E402
from geo.rcs import RcsConfig  # noqa: E402
from replay.evaluation import DriveEvaluator, combine, report  # noqa: E402
from replay.labels import load_labels  # noqa: E402
from replay.pipeline import ContinuousFront  # noqa: E402
from replay.settings import Settings  # noqa: E402
from replay.setup import map_source, vehicle_decoder  # noqa: E402
from replay.sources import open_drive  # noqa: E402
from replay.train_command import LabelledDrive, with_arbiter  # noqa: E402
from sim.corpus import AREAS  # noqa: E402  (the map areas of the corpora the harness reads)

#: One cache per feature-set version: features of another version are another cache, not stale rows.
CACHE = REPO / "corpus" / "cache" / FEATURE_SET_VERSION.replace("/", "-")
#: The same drives replayed without their maps (RC Unknown, the map features at "no information"):
#: what `replay` sees for a drive with no map, for the "no map" rows.
NO_MAP_CACHE = CACHE.with_name(CACHE.name + "-no-map")
CONVENTIONS = ("braking-merge", "standing-link")


def area_of(name: str) -> str:
    """The map area of a corpus drive from its file name (``<prefix>_<area>_s<seed>_<ego>``)."""
    for area in sorted(AREAS, key=len, reverse=True):  # e18-motorway before e18
        if f"_{area}_s" in name:
            return area
    return "other"


def drives_in(folders: Iterable[Path]) -> list[Path]:
    """The labelled drives of *folders* and of their ``vehicle_b`` subfolders, each once (naming a
    ``vehicle_b`` folder besides its parent used to count the second car's drives twice)."""
    out: dict[Path, None] = {}
    for folder in folders:
        for sub in (folder, folder / "vehicle_b"):
            if sub.is_dir():
                found = sorted(p for p in sub.glob("*.mcap") if p.with_name(p.stem + ".labels.csv").is_file())
                out.update((p.resolve(), None) for p in found)
    return list(out)


def cache_path(drive: Path, cache: Path = CACHE) -> Path:
    vb = drive.parent.name == "vehicle_b"
    folder = f"{drive.parent.parent.name}_vb" if vb else drive.parent.name
    return cache / folder / f"{drive.stem}.npz"


def build_cache(drive: Path, rcs: RcsConfig, cache: Path = CACHE, rate_hz: float = 10.0,
                use_map: bool = True) -> Path:
    """Run one drive through the replay's continuous steps and the RC; cache the per-frame results."""
    out = cache_path(drive, cache)
    if out.is_file():
        return out
    from replay.can import CanDecoder

    decoder = vehicle_decoder(drive, CanDecoder.from_files())  # the vehicle beside the drive, if any
    settings = replace(Settings(), align=replace(Settings().align, rate_hz=rate_hz),
                       rcs=rcs)
    rows, times, rc_states = [], [], []
    with open_drive(drive) as d:
        road_map = map_source(None, drive) if use_map else None
        front = ContinuousFront(decoder, settings, path=drive, road_map=road_map)
        for block in front.blocks(d):  # the replay's steps 1-6, every feature this version computes
            rows.append(block.features)
            times.append(block.aligned.observations.t_ns)
            rc_states.append(block.road.state if block.road is not None
                             else np.full(len(block.features), RC_UNKNOWN, dtype=object))
    times_ns = np.concatenate(times) if times else np.zeros(0, np.int64)
    truth = {}
    for conv in CONVENTIONS:
        name = f"{drive.stem}.labels.csv" if conv == CONVENTIONS[0] else f"{drive.stem}.labels.{conv}.csv"
        labels = load_labels(drive.with_name(name))
        truth[conv] = np.array(labels.truth_at(times_ns.tolist()), dtype="U16")
        rows_iv = [(iv.start_ns, iv.end_ns, MANEUVERS.index(iv.maneuver)) for iv in labels.intervals]
        truth[conv + "/intervals"] = np.array(rows_iv, dtype=np.int64).reshape(-1, 3)
    out.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(out, features=np.concatenate(rows) if rows else np.zeros((0, len(ALL_NAMES))),
                        t_ns=times_ns, rc=np.concatenate(rc_states).astype("U16") if rc_states else
                        np.zeros(0, "U16"), names=np.array(ALL_NAMES),
                        drive=np.array(str(drive)), **truth)
    return out


@dataclass
class Cached:
    path: Path
    drive: str
    area: str
    vehicle: str
    features: np.ndarray
    t_ns: np.ndarray
    rc: np.ndarray
    truth: dict[str, np.ndarray]
    intervals: dict[str, list]

    @classmethod
    def load(cls, path: Path) -> Cached:
        from replay.labels import LabelInterval

        z = np.load(path)
        drive = str(z["drive"])
        if tuple(z["names"].tolist()) != ALL_NAMES:
            raise SystemExit(f"{path}: cached with other features than this version's {FEATURE_SET_VERSION}: "
                             "remove it and run `tune.py cache` again")
        intervals = {c: [LabelInterval(int(a), int(b), MANEUVERS[int(m)])
                         for a, b, m in z[c + "/intervals"]]
                     for c in CONVENTIONS}
        vehicle = "vehicle_b" if "vehicle_b" in drive else "reference"
        return cls(path, drive, area_of(Path(drive).name), vehicle,
                   z["features"], z["t_ns"], z["rc"], {c: z[c] for c in CONVENTIONS}, intervals)


def load_all(folders: Sequence[Path], cache: Path = CACHE) -> list[Cached]:
    return [Cached.load(cache_path(d, cache)) for d in drives_in(folders)]


def train(drives: Sequence[Cached], names: Sequence[str], hyper: TrainingConfig, seed: int,
          convention: str = CONVENTIONS[0], arbiter: bool = True) -> MetastateModels:
    cols = [ALL_NAMES.index(n) for n in names]
    units = [ALL_UNITS[i] for i in cols]
    speed = ALL_NAMES.index("speed")
    segs = merge_segments(*(cut_segments(d.features[:, cols], list(d.truth[convention]),
                                         config=hyper.segments, speed=d.features[:, speed])
                            for d in drives))
    labels = [list(d.truth[convention]) for d in drives]
    fsm = learn_fsm(labels, segment_maneuvers(segs))
    models = train_metastates(segs, names, units, hyper, random_state=seed, drives=[d.drive for d in drives],
                              fsm=fsm, feature_set=FEATURE_SET_VERSION)
    if not arbiter:
        return models
    # the arbiter, fitted by `replay train`'s own step: the default settings, the shipped DSS
    # configuration (the cached RC of each frame; ECS and TCS the defaults the harness runs)
    labelled = [LabelledDrive(Path(d.drive), d.features[:, cols], tuple(d.truth[convention]), tuple(names),
                              tuple(units), tuple((str(rc), "Dry", "FreeFlow") for rc in d.rc))
                for d in drives]
    return with_arbiter(models, labelled, Settings(), DssConfiguration.load(), quiet=True)


def evaluate(models: MetastateModels, drives: Sequence[Cached], mode: str = "carry", window_s: float = 3.0,
             dss_config: DssConfiguration | None = None, convention: str = CONVENTIONS[0],
             every_metastate: bool = False, **dss_kwargs: Any) -> dict[str, Any]:
    """The evaluation report of *drives* (``replay eval``'s figures)."""
    return report(combine(drive_counts(models, drives, mode, window_s, dss_config, convention,
                                       every_metastate, **dss_kwargs)))


def drive_counts(models: MetastateModels, drives: Sequence[Cached], mode: str = "carry",
                 window_s: float = 3.0, dss_config: DssConfiguration | None = None,
                 convention: str = CONVENTIONS[0], every_metastate: bool = False,
                 **dss_kwargs: Any) -> list[Any]:
    """Each drive's evaluation counts, in order: ``report(combine(...))`` of any subset of them is
    that subset's report, so per-area rows need not run the drives again."""
    config = dss_config or DssConfiguration.load()
    cols = FeatureExtractor.select(models.feature_names)
    initial = tuple(m for m in config.members_for(RC_UNKNOWN) if m in models.maneuvers)
    window = None if window_s <= 0 else max(1, round(window_s * 10))
    counts = []
    for d in drives:
        dss = Dss(models, models.fsm, mode=mode, window_frames=window,  # type: ignore[arg-type]
                  initial_members=initial, **dss_kwargs)
        ev = DriveEvaluator(d.intervals[convention])
        before = {"rc": RC_UNKNOWN, "ecs": "Dry", "tcs": "FreeFlow"}
        x = d.features[:, cols]
        truth = d.truth[convention]
        for i in range(len(x)):
            rc = RC_UNKNOWN if every_metastate else str(d.rc[i])
            external = {"rc": rc, "ecs": "Dry", "tcs": "FreeFlow"}
            target = config.members_for(rc)
            if not (set(target) == set(dss.members) and before == external):
                dss.configure(target, int(d.t_ns[i]), i, dict(before), dict(external))
            before = external
            step = dss.step(x[i])
            ev.add(int(d.t_ns[i]), i, str(truth[i]), step.estimate, rc, step.members)
        counts.append(ev.finish().counts)
    return counts


def feature_names(spec: str) -> tuple[str, ...]:
    """``all`` | ``set1`` | comma-separated names."""
    from estimator.features import FEATURE_SET_1

    return {"all": ALL_NAMES, "set1": FEATURE_SET_1}.get(spec) or tuple(spec.split(","))


def summary(rep: dict[str, Any]) -> str:
    per = rep["per_maneuver"]
    present = [m for m in MANEUVERS if per.get(m, {}).get("support", 0) > 0]
    low = min(present, key=lambda m: per[m]["recall"])
    ev = rep["events"]
    lat = ev["mean_latency_s"]
    rec = " ".join(f"{m[:5]}={per[m]['recall']:.2f}/{per[m]['precision']:.2f}" for m in present)
    return (f"acc {rep['frame_accuracy']:.3f} F1 {rep['macro_f1']:.3f} "
            f"minrec {per[low]['recall']:.2f} ({low}) "
            f"ev {ev['detected']}/{ev['total']} false {ev['false']} "
            f"lat {lat if lat is None else round(lat, 2)}"
            f" | {rec}")


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("cache")
    c.add_argument("folders", type=Path, nargs="+")
    c.add_argument("--no-map", action="store_true", help=f"replay without the maps, into {NO_MAP_CACHE.name}")
    t = sub.add_parser("train")
    t.add_argument("--train", type=Path, nargs="+", required=True)
    t.add_argument("-o", type=Path, required=True)
    t.add_argument("--features", default="all", help="all | set1 | comma-separated names")
    t.add_argument("--seed", type=int, default=1)
    t.add_argument("--convention", default=CONVENTIONS[0])
    t.add_argument("--no-arbiter", action="store_true", help="the metastates and FSM only")
    e = sub.add_parser("eval")
    e.add_argument("folders", type=Path, nargs="+")
    e.add_argument("--models", type=Path, required=True)
    e.add_argument("--mode", default="carry")
    e.add_argument("--window", type=float, default=3.0)
    e.add_argument("--convention", default=CONVENTIONS[0])
    e.add_argument("--json", type=Path)
    e.add_argument("--no-map", action="store_true",
                   help=f"the drives replayed without their maps (cache --no-map first: {NO_MAP_CACHE.name})")
    e.add_argument("--every-metastate", action="store_true",
                   help="RC Unknown in the DSS (every metastate always), the map features kept")
    e.add_argument("--by-area", action="store_true", help="also a row per map area")
    e.add_argument("--no-arbiter", action="store_true", help="the posterior's argmax, not the arbiter")
    lo = sub.add_parser("loao", help="leave-one-map-area-out: train without an area, test on it")
    lo.add_argument("--train", type=Path, nargs="+", required=True)
    lo.add_argument("--test", type=Path, nargs="+", required=True)
    lo.add_argument("--features", default="all")
    lo.add_argument("--seed", type=int, default=1)
    lo.add_argument("--areas", default=",".join(AREAS))
    lo.add_argument("--json", type=Path)
    lo.add_argument("--restarts", type=int, default=TrainingConfig().restarts,
                    help="Baum-Welch restarts per model (default: the shipped recipe's)")
    lo.add_argument("--no-stop-phases", action="store_true", help="Stop as one windowed metastate")
    lo.add_argument("--no-arbiter", action="store_true", help="train no arbiter")
    args = parser.parse_args(argv)
    if args.cmd == "cache":
        for drive in drives_in(args.folders):
            started = time.perf_counter()
            build_cache(drive, RcsConfig(), NO_MAP_CACHE if args.no_map else CACHE, use_map=not args.no_map)
            print(f"{drive}: {time.perf_counter() - started:.1f} s", flush=True)
    elif args.cmd == "train":
        names = feature_names(args.features)
        models = train(load_all(args.train), names, TrainingConfig(), args.seed, args.convention,
                       arbiter=not args.no_arbiter)
        models.save(args.o)
        print(f"wrote {args.o}")
    elif args.cmd == "eval":
        models = MetastateModels.load(args.models)
        drives = load_all(args.folders, NO_MAP_CACHE if args.no_map else CACHE)  # no map: RC Unknown
        counts = drive_counts(models, drives, args.mode, args.window, convention=args.convention,
                              every_metastate=args.every_metastate, use_arbiter=not args.no_arbiter)
        rep = report(combine(counts))
        print(summary(rep))
        for area in AREAS if args.by_area else ():
            if in_area := [c for d, c in zip(drives, counts, strict=True) if d.area == area]:
                print(f"{area} ({len(in_area)} drives): {summary(report(combine(in_area)))}")
        if args.json:
            args.json.write_text(json.dumps(rep, indent=1))
    elif args.cmd == "loao":
        names = feature_names(args.features)
        train_drives, test_drives = load_all(args.train), load_all(args.test)
        results = {}
        for area in args.areas.split(","):
            kept = [d for d in train_drives if d.area != area]
            tested = [d for d in test_drives if d.area == area]
            started = time.perf_counter()
            hyper = TrainingConfig(restarts=args.restarts,
                                   segments=replace(TrainingConfig().segments,
                                                    stop_phases=not args.no_stop_phases))
            models = train(kept, names, hyper, args.seed, arbiter=not args.no_arbiter)
            rep = evaluate(models, tested)
            results[area] = {"train_drives": len(kept), "test_drives": len(tested), **rep}
            print(f"{area}: train {len(kept)} drives, test {len(tested)} drives, {rep['frames']} frames "
                  f"({time.perf_counter() - started:.0f} s): {summary(rep)}", flush=True)
        if args.json:
            args.json.write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())


__all__ = ["Cached", "build_cache", "evaluate", "load_all", "replace", "train"]
