"""ECS / TCS state holders: defaults, whole-drive values, timed changes from text messages."""

from __future__ import annotations

import pytest

from estimator.vocabulary import DEFAULT_ECS, DEFAULT_TCS
from geo.external import ExternalState, ExternalStates
from replay.records import TextMessage

S = 1_000_000_000


def test_defaults_match_the_vocabulary() -> None:
    states = ExternalStates()
    assert states.at(0) == {"ecs": DEFAULT_ECS, "tcs": DEFAULT_TCS} == {"ecs": "Dry", "tcs": "FreeFlow"}


def test_timed_changes_from_topic_messages() -> None:
    states = ExternalStates.create()
    for t, role, text in [
        (10, "ecs", "Wet"),
        (20, "tcs", "Congested\n"),
        (30, "ecs", "Dry"),
        (25, "tcs", "FreeFlow"),
    ]:
        states.observe(TextMessage(t_ns=t * S, topic=f"/{role}", role=role, text=text))
    assert states.at(5 * S) == {"ecs": "Dry", "tcs": "FreeFlow"}
    assert states.at(10 * S) == {"ecs": "Wet", "tcs": "FreeFlow"}  # a change applies from its own time
    assert states.at(22 * S) == {"ecs": "Wet", "tcs": "Congested"}
    assert states.at(26 * S)["tcs"] == "FreeFlow"  # out-of-order message placed by its time
    assert states.at(99 * S) == {"ecs": "Dry", "tcs": "FreeFlow"}
    assert states.ecs.changes == ((10 * S, "Wet"), (30 * S, "Dry"))
    with pytest.raises(ValueError, match="role"):
        states.observe(TextMessage(0, "/x", "gps", "Wet"))


def test_whole_drive_value_wins_over_the_topic() -> None:
    states = ExternalStates.create(ecs="Snow")
    states.observe(TextMessage(1 * S, "/ecs", "ecs", "Wet"))
    assert states.at(0)["ecs"] == states.at(2 * S)["ecs"] == "Snow"
    assert states.ecs.changes == ()
    assert any("ignored" in w for w in states.warnings)
    state = ExternalState("tcs", DEFAULT_TCS)
    state.set_for_drive("Congested")
    assert state.value_at(0) == "Congested"


def test_allowed_states_reject_unknown_text() -> None:
    states = ExternalStates.create(ecs_allowed=["Dry", "Wet"], tcs_allowed=["FreeFlow"])
    states.observe(TextMessage(1 * S, "/ecs", "ecs", "Lava"))
    states.observe(TextMessage(2 * S, "/ecs", "ecs", ""))
    assert states.at(3 * S)["ecs"] == "Dry"
    assert len(states.warnings) == 2 and "Lava" in states.warnings[0]
    with pytest.raises(ValueError, match="Ice"):
        ExternalStates.create(ecs="Ice", ecs_allowed=["Dry", "Wet"])
