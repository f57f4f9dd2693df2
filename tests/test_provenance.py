"""What produced an output: recording and tables carry the models' SHA-256 and every setting; a
settings file names its bad line; eval warns on training drives; train names every maneuver it
cannot train; every option's help shows its default."""

from __future__ import annotations

import argparse
import os
from pathlib import Path

import numpy as np
import pytest
from rrd_helpers import read_recording, trained_models

from estimator.errors import TrainingError
from estimator.training import TrainingConfig, train_metastates
from replay import entities as ep
from replay.cli import (
    build_batch_parser,
    build_compare_parser,
    build_eval_parser,
    build_replay_parser,
    build_train_parser,
    main,
)
from replay.provenance import file_sha256
from replay.settings import Settings
from replay.tables import PROVENANCE_KEY

os.environ["RERUN_ANALYTICS"] = "0"
REPO = Path(__file__).resolve().parents[1]
SHIPPED = REPO / "estimator" / "data" / "models.npz"
SHORT = REPO / "recordings" / "short_city.mcap"


def test_the_recording_carries_the_models_sha256_and_every_setting(tmp_path: Path) -> None:
    out = tmp_path / "short.rrd"
    assert main([str(SHORT), "--set", "dss.switch_margin=4.5", "-o", str(out), "-q"]) == 0
    document = read_recording(out)[ep.PROVENANCE].static[0]["TextDocument:text"][0]
    assert file_sha256(SHIPPED) in document
    assert "switch_margin = 4.5" in document
    settings = Settings().with_overrides({"dss.switch_margin": 4.5})
    for section, values in settings.to_dict().items():
        assert f"[{section}]" in document
        for key in values:
            assert f"\n{key} = " in document, (section, key)
    assert settings.digest() in document


def test_the_tables_carry_the_models_sha256_and_the_settings() -> None:
    import json

    from replay.pipeline import DrivePipeline
    from replay.run import run_drive
    from replay.setup import build_setup, map_source, truth_for
    from replay.sources import open_drive
    from replay.tables import TableSink

    setup = build_setup()
    assert setup.provenance is not None
    with open_drive(SHORT) as drive:
        pipeline = DrivePipeline(drive, setup, road_map=map_source(None, SHORT), truth=truth_for(None, SHORT))
        sink = TableSink(
            SHORT.stem, setup.models.maneuvers, pipeline.features.names, setup.provenance.to_json()
        )
        run_drive(pipeline, sink)
    for table in (sink.frames_table(), sink.events_table(), sink.mismatches_table()):
        metadata = table.schema.metadata or {}
        if PROVENANCE_KEY not in metadata:
            continue  # the per-frame table is the one that must carry it (below)
        provenance = json.loads(metadata[PROVENANCE_KEY])
        assert any(
            f["role"] == "models" and f["sha256"] == file_sha256(SHIPPED) for f in provenance["inputs"]
        )
        assert provenance["settings"] == Settings().to_dict()
    assert PROVENANCE_KEY in (sink.frames_table().schema.metadata or {})


def test_a_config_with_an_unknown_key_names_the_file_line_and_key(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    config = tmp_path / "run.toml"
    config.write_text('[dss]\nmode = "carry"\nswitch_margn = 4\n', encoding="utf-8")
    assert main(["eval", str(SHORT), "--config", str(config), "--workers", "1"]) == 2
    err = capsys.readouterr().err
    assert f"{config}:3" in err and "switch_margn" in err and "[dss]" in err
    assert main([str(SHORT), "--config", str(config), "-o", str(tmp_path / "x.rrd")]) == 2
    assert f"{config}:3" in capsys.readouterr().err


def test_eval_warns_when_a_drive_was_among_the_training_drives(
    tmp_path_factory: pytest.TempPathFactory, caplog: pytest.LogCaptureFixture
) -> None:
    models = trained_models(tmp_path_factory)
    training = tmp_path_factory.getbasetemp() / "labelled_drives" / "train.mcap"
    with caplog.at_level("WARNING", logger="replay.provenance"):
        assert main(["eval", str(training), "--models", str(models), "--workers", "1", "--json"]) == 0
    assert f"{training}: this drive was among the models' training drives" in caplog.text
    caplog.clear()
    held_out = tmp_path_factory.getbasetemp() / "labelled_drives" / "short.mcap"
    with caplog.at_level("WARNING", logger="replay.provenance"):
        assert main(["eval", str(held_out), "--models", str(models), "--workers", "1", "--json"]) == 0
    assert "training drives" not in caplog.text


def _segments(rng: np.random.Generator, counts: dict[str, int]) -> dict[str, list[np.ndarray]]:
    return {m: [rng.normal(size=(12, 2)) for _ in range(n)] for m, n in counts.items()}


def test_train_names_every_maneuver_with_too_few_examples_at_once(rng: np.random.Generator) -> None:
    segments = _segments(rng, {"Straight": 8, "Stop": 2, "LeftTurn": 6, "RightTurn": 1})
    with pytest.raises(TrainingError) as caught:
        train_metastates(segments, ("a", "b"), ("1", "1"), TrainingConfig(n_mix=1, restarts=1))
    message = str(caught.value)
    assert "Stop: 2 training segment(s), need at least 5" in message
    assert "RightTurn: 1 training segment(s), need at least 5" in message
    assert "LeftTurn" not in message and "Straight" not in message


def test_a_degenerate_fit_names_its_maneuver(
    rng: np.random.Generator, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A Baum-Welch run that raises (hmmlearn's own check failing) comes back as the run's error and
    the training error names the maneuver; the LeftTurn segments are told apart by their length."""
    import estimator.training as training

    class Failing(training.FlooredGMMHMM):  # type: ignore[misc, name-defined]
        def fit(self, X: np.ndarray, lengths: object = None) -> object:
            if len(X) == 6 * 13:
                raise ValueError("rows of transmat_ must sum to 1.0")
            return super().fit(X, lengths)

    monkeypatch.setattr(training, "FlooredGMMHMM", Failing)
    segments = _segments(rng, {"Straight": 6, "LeftTurn": 6})
    segments["LeftTurn"] = [rng.normal(size=(13, 2)) for _ in range(6)]
    with pytest.raises(TrainingError, match=r"^LeftTurn: degenerate Baum-Welch fit on 6 segment\(s\): rows"):
        train_metastates(segments, ("a", "b"), ("1", "1"), TrainingConfig(n_mix=1, restarts=1, n_iter=3))


@pytest.mark.parametrize(
    "build",
    [build_replay_parser, build_train_parser, build_eval_parser, build_batch_parser, build_compare_parser],
)
def test_help_shows_every_default(build: object) -> None:
    parser: argparse.ArgumentParser = build()  # type: ignore[operator]
    formatter = parser._get_formatter()
    for action in parser._actions:
        if (
            not action.option_strings
            or action.required
            or isinstance(action, argparse._HelpAction | argparse._VersionAction)
        ):
            continue
        text = formatter._expand_help(action) if action.help else ""
        assert "default" in text.lower(), f"{parser.prog} {action.option_strings[0]}: {text!r}"
