"""The estimator names the labelled maneuvers of drives it was never trained on (issue 5).

The bundled recordings (``recordings/short_city``, ``short_highway``, ``demo_helsinki``) are made by
``sim.corpus.RECORDINGS`` from seeds 1 + k (k < 40 attempts), and the shipped models' training
corpora from ``sim.corpus.CORPUS_PLANS["fleet-train"]`` with ``--seed`` 1, 30 and 40 (Helsinki
101-104, 130-133, 140-143; E18 201-202, 230-231, 240-241; generated motorway 301-303, 330-332,
340-342; Braunschweig 401-402, 430-431, 440-441; A10 451-452, 480-481, 490-491 — see
docs/ESTIMATOR.md): no recording was seen in training (checked below from the sources of truth).

Each drive runs through the real replay pipeline (CSS filter, RC from the OSM map beside it, DSS
graft/prune, features, the shipped models, the default DSS mode and window). Two checks:

* every labelled event is detected: at some frame inside its interval the estimate names it;
* per maneuver, the share of its labelled frames estimated right (frame accuracy = recall) is at
  least ``FRAME_ACCURACY_FLOOR``.

The floors sit ~0.2 below what the shipped models reach (issue 13's models: carry, 3 s: lowest
maneuvers RightTurn 0.84, ExitHighway 0.85, Straight 0.88; every one of the 30 events detected; the
second round's models reached RightTurn and EnterHighway 0.83), a margin for retraining noise, and
far above chance (1/8 with every metastate in the DSS, 1/7 on a ramp, 1/6 in the Intersection set).
The figures are printed
(``pytest -s``) and recorded as test properties (``pytest -rA``, junit XML).
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path
from typing import Any

import pytest

from estimator.dss_config import DssConfiguration
from estimator.models import MetastateModels
from estimator.vocabulary import STRAIGHT
from replay.can import CanDecoder
from replay.evaluation import DriveEvaluation, DriveEvaluator
from replay.pipeline import DrivePipeline
from replay.setup import EstimatorSetup, map_source, shipped_models_path, truth_for
from replay.sources import open_drive
from sim.corpus import CORPUS_PLANS, RECORDINGS

RECORDINGS_DIR = Path(__file__).resolve().parents[1] / "recordings"
DRIVES = ("short_city", "short_highway", "demo_helsinki")
#: Lowest accepted frame accuracy of a maneuver pooled over the three drives (see module docstring).
FRAME_ACCURACY_FLOOR = 0.6
#: Straight is most of every drive (false alarms land in its frames).
STRAIGHT_FLOOR = 0.7

#: per drive: the truth and the estimate of every frame, and the drive's evaluation
Recognised = dict[str, tuple[list[str], list[str], DriveEvaluation]]


#: ``--seed`` of each training corpus the shipped models are trained on (docs/ESTIMATOR.md).
TRAINING_BASE_SEEDS = (1, 30, 40)


def _training_seeds() -> set[tuple[str, int]]:
    plan = CORPUS_PLANS["fleet-train"]
    return {(s.map_name, s.seed) for base in TRAINING_BASE_SEEDS for s in plan.scenarios(base)}


def test_recordings_were_not_in_the_training_corpus() -> None:
    trained = _training_seeds()
    attempts = 40  # make_recording's default search range
    for rec in RECORDINGS:
        tried = {(rec.scenario.map_name, rec.scenario.seed + k) for k in range(attempts)}
        assert not tried & trained, f"{rec.stem} may share a seed with the training corpus"


@pytest.fixture(scope="module")
def recognised() -> Recognised:
    settings = EstimatorSetup(
        decoder=CanDecoder.from_files(),
        models=MetastateModels.load(shipped_models_path()),
        dss_config=DssConfiguration.load(),
    )
    out: Recognised = {}
    for stem in DRIVES:
        path = RECORDINGS_DIR / f"{stem}.mcap"
        truth = truth_for(None, path, required=True)
        assert truth is not None
        evaluator = DriveEvaluator(truth.intervals)
        truths: list[str] = []
        estimates: list[str] = []
        with open_drive(path) as drive:
            pipeline = DrivePipeline(drive, settings, road_map=map_source(None, path), truth=truth)
            for result in pipeline.frames():
                assert result.truth is not None
                truths.append(result.truth)
                estimates.append(result.dss.estimate)
                evaluator.add(result.t_ns, result.frame, result.truth, result.dss.estimate)
        out[stem] = (truths, estimates, evaluator.finish())
    return out


def test_every_labelled_event_is_detected(recognised: Recognised, record_property: Any) -> None:
    for stem, (_, _, evaluation) in recognised.items():
        counts = evaluation.counts
        record_property(f"{stem}_events", f"{counts.events_detected}/{counts.events_total}")
        print(f"{stem}: {counts.events_detected}/{counts.events_total} events detected, "
              f"{counts.events_false} false")
        assert counts.events_total > 0
        assert counts.events_detected == counts.events_total, f"{stem}: an event was missed"


def test_frame_accuracy_per_maneuver(recognised: Recognised, record_property: Any) -> None:
    support: Counter[str] = Counter()
    correct: Counter[str] = Counter()
    for stem, (truths, estimates, _) in recognised.items():
        drive_support = Counter(truths)
        drive_correct = Counter(t for t, e in zip(truths, estimates, strict=True) if t == e)
        line = ", ".join(f"{m} {drive_correct[m] / n:.2f} ({n})" for m, n in sorted(drive_support.items()))
        print(f"{stem} frame accuracy per maneuver: {line}")
        support.update(drive_support)
        correct.update(drive_correct)
    accuracy = {m: correct[m] / n for m, n in support.items()}
    for m, value in sorted(accuracy.items()):
        record_property(f"frame_accuracy_{m}", round(value, 3))
    print("all three drives: " + ", ".join(f"{m} {v:.2f}" for m, v in sorted(accuracy.items())))
    assert len(accuracy) >= 6, f"the drives should show most maneuvers, got {sorted(accuracy)}"
    for m, value in accuracy.items():
        floor = STRAIGHT_FLOOR if m == STRAIGHT else FRAME_ACCURACY_FLOOR
        assert value >= floor, f"{m}: frame accuracy {value:.2f} below {floor}"
