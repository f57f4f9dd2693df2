"""ECS and TCS take part in choosing the DSS exactly as RC does (issue 4, item 3).

A drive whose ``/ecs`` and ``/tcs`` topics change over time runs through the real pipeline with a
user's DSS configuration that changes the metastates when it snows or traffic is congested; the
DSS must graft and prune at exactly those frames, each event carrying the states before and after.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from conftest import random_small_drive

from estimator.dss_config import DssConfiguration
from estimator.models import MetastateModels
from estimator.vocabulary import MANEUVERS
from replay.can import CanDecoder
from replay.pipeline import DrivePipeline
from replay.setup import EstimatorSetup, shipped_models_path
from replay.sources import open_drive

OVERRIDES = """
[[override]]
ecs = "Snow"
remove = ["LeftLaneChange", "RightLaneChange"]

[[override]]
tcs = "Congested"
remove = ["EnterHighway", "ExitHighway"]
"""


@pytest.fixture
def settings(tmp_path: Path) -> EstimatorSetup:
    config = tmp_path / "dss.toml"
    config.write_text(OVERRIDES)
    return EstimatorSetup(
        decoder=CanDecoder.from_files(),
        models=MetastateModels.load(shipped_models_path()),
        dss_config=DssConfiguration.load(config),
    )


def test_ecs_and_tcs_from_topics_graft_and_prune(
    tmp_path: Path, rng: np.random.Generator, settings: EstimatorSetup
) -> None:
    path = random_small_drive(rng, seconds=6.0).write(tmp_path / "weather.mcap")
    with open_drive(path) as drive:
        pipeline = DrivePipeline(drive, settings)  # no map: RC Unknown, every metastate by default
        results = list(pipeline.frames())

    config = settings.dss_config
    previous: dict[str, str] | None = None
    changes = 0
    for result in results:
        external = dict(result.external)
        expected = tuple(m for m in config.members_for(**external) if m in settings.models.maneuvers)
        assert tuple(result.dss.members) == expected, (result.frame, external)
        if previous is not None and external != previous:
            before, after = set(config.members_for(**previous)), set(expected)
            ops = {(e.kind, e.maneuver) for e in result.events if e.kind in ("graft", "prune")}
            assert ops == {("graft", m) for m in after - before} | {("prune", m) for m in before - after}
            for event in result.events:
                assert dict(event.external_before) == previous and dict(event.external_after) == external
            changes += 1
        else:
            assert not result.events, result.frame
        previous = external
    assert changes >= 4  # Dry -> Wet -> Snow -> Dry ... and FreeFlow <-> Congested once a second
    # Where both overrides match, the later one in the file wins (docs/GEO.md): only snow with
    # free-flowing traffic drops the lane changes.
    snow = [r for r in results if r.external == {"rc": "Unknown", "ecs": "Snow", "tcs": "FreeFlow"}]
    assert snow and all(set(r.dss.members) == set(MANEUVERS) - {"LeftLaneChange", "RightLaneChange"}
                        for r in snow)


def test_ecs_for_the_whole_drive_overrides_the_topic(
    tmp_path: Path, rng: np.random.Generator, settings: EstimatorSetup
) -> None:
    path = random_small_drive(rng, seconds=4.0).write(tmp_path / "weather.mcap")
    with open_drive(path) as drive:
        pipeline = DrivePipeline(drive, settings, ecs="Snow", tcs="FreeFlow")
        results = list(pipeline.frames())
    assert {r.external["ecs"] for r in results} == {"Snow"}
    assert all("RightLaneChange" not in r.dss.members for r in results)
    assert all("EnterHighway" in r.dss.members for r in results)
