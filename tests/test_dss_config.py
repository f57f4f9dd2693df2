"""The DSS configuration file: the shipped defaults, a user's override, and validation errors."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from estimator.dss_config import SHIPPED_PATH, DssConfiguration, impossible_frames
from estimator.errors import ConfigError
from estimator.vocabulary import CORE_RC_STATES, MANEUVERS, RC_UNKNOWN, STRAIGHT


def write(tmp_path: Path, text: str, name: str = "user.toml") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_shipped_file_validates_and_follows_the_paper() -> None:
    config = DssConfiguration.load()
    assert set(CORE_RC_STATES) | {RC_UNKNOWN} == set(config.rc_states)
    assert {"OnRamp", "OffRamp"} <= set(CORE_RC_STATES) and "Ramp" not in config.rc_states
    for rc in config.rc_states:
        members = config.members_for(rc)
        assert STRAIGHT in members
        assert list(members) == [m for m in MANEUVERS if m in members]  # vocabulary order
    assert config.members_for(RC_UNKNOWN) == MANEUVERS  # the paper's original HSS+HMM
    assert {"LeftTurn", "RightTurn", "Stop"} <= set(config.members_for("Intersection"))
    assert not {"LeftTurn", "RightTurn"} & set(config.members_for("Highway"))
    # ramp direction from the map decides which ramp maneuver is possible
    on, off = config.members_for("OnRamp"), config.members_for("OffRamp")
    assert "EnterHighway" in on and "ExitHighway" not in on
    assert "ExitHighway" in off and "EnterHighway" not in off
    assert not re.search(r"^\s*fsm\s*=|\.fsm\]", SHIPPED_PATH.read_text(), re.MULTILINE)
    assert not {"EnterHighway", "ExitHighway"} & set(config.members_for("Road"))
    assert config.ecs_states[0] == "Dry" and config.tcs_states[0] == "FreeFlow"


def test_user_file_replaces_tables_and_adds_overrides(tmp_path: Path) -> None:
    path = write(
        tmp_path,
        """
tcs_states = ["Congested"]

[rc.Road]
members = ["Straight", "RightTurn", "LeftTurn", "Stop"]

[[override]]
tcs = "Congested"
add = ["Stop"]

[[override]]
rc = "Road"
tcs = "Congested"
remove = ["LeftTurn"]
""",
    )
    config = DssConfiguration.load(path)
    assert config.members_for("Road") == ("Straight", "Stop", "LeftTurn", "RightTurn")
    assert config.members_for("Intersection") == DssConfiguration.load().members_for("Intersection")
    # The more specific override (rc + tcs) wins over the tcs-only one on Road.
    assert config.members_for("Road", tcs="Congested") == ("Straight", "Stop", "RightTurn")
    # Elsewhere the tcs-only override applies.
    assert "Stop" in config.members_for("OnRamp", tcs="Congested")
    assert config.members_for("Highway", ecs="Dry", tcs="Congested") == config.members_for("Highway")


def test_first_release_ramp_state_and_fsm_tables_are_errors_that_say_why(tmp_path: Path) -> None:
    message = error_of(tmp_path, '\n[rc.Ramp]\nmembers = ["Straight", "EnterHighway"]\n')
    assert "OnRamp" in message and "OffRamp" in message and line_of(message) == 2
    message = error_of(tmp_path, '[[override]]\nrc = "Ramp"\nadd = ["Stop"]\n')
    assert "replaced by 'OnRamp'" in message
    message = error_of(tmp_path, '[rc.Road]\nmembers = ["Straight"]\nfsm = "learned"\n')
    assert "removed" in message and "never used" in message and line_of(message) == 3
    text = '[rc.Road]\nmembers = ["Straight"]\n[rc.Road.fsm]\nStraight = { Straight = 1 }\n'
    message = error_of(tmp_path, text)
    assert "removed" in message
    message = error_of(tmp_path, '[[override]]\nrc = "Road"\nfsm = "learned"\n')
    assert "removed" in message


def error_of(tmp_path: Path, text: str) -> str:
    path = write(tmp_path, text, "broken.toml")
    with pytest.raises(ConfigError) as info:
        DssConfiguration.load(path)
    message = str(info.value)
    assert message.startswith(f"{path}:")
    return message


def line_of(message: str) -> int:
    match = re.search(r"broken\.toml:(\d+):", message)
    assert match, message
    return int(match.group(1))


def test_unknown_maneuver_names_file_and_line(tmp_path: Path) -> None:
    message = error_of(
        tmp_path,
        '[rc.Road]\n\n# naming UTurn in a comment is not the error\n'
        'members = ["Straight", "UTurn"]\n',
    )
    assert "UTurn" in message and line_of(message) == 4


def test_configuration_without_straight(tmp_path: Path) -> None:
    message = error_of(tmp_path, '\n\n[rc.Highway]\nmembers = ["LeftLaneChange", "RightLaneChange"]\n')
    assert "Straight" in message and line_of(message) == 4


def test_syntax_error_line(tmp_path: Path) -> None:
    message = error_of(tmp_path, '[rc.Road]\nmembers = ["Straight",\n\n[rc.Highway\n')
    assert "syntax" in message and line_of(message) >= 2


@pytest.mark.parametrize(
    ("text", "needle", "line"),
    [
        ('[rc.Road]\nmembers = ["Straight"]\ncolour = "red"\n', "colour", 3),
        ('[rc.Road]\nmembers = ["Straight", "Straight"]\n', "twice", 2),
        ('\n[[override]]\nmembers = ["Straight"]\n', "at least one", 2),
        ('[[override]]\nrc = "Road"\n[[override]]\nrc = "Road"\nremove = ["Straight"]\n', "remove", 5),
        ('[[override]]\nrc = "Road"\necs = "Lava"\n', "Lava", 1),
        ('[[override]]\nrc = "Parking"\n', "Parking", 1),
        ("version = 7\n", "version", 1),
    ],
)
def test_semantic_errors_name_the_line(tmp_path: Path, text: str, needle: str, line: int) -> None:
    message = error_of(tmp_path, text)
    assert needle in message
    assert line_of(message) == line


def test_missing_file_and_missing_rc_state(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match=r"nowhere\.toml"):
        DssConfiguration.load(tmp_path / "nowhere.toml")
    with pytest.raises(ConfigError, match="Parking"):
        DssConfiguration.load().members_for("Parking")
    assert SHIPPED_PATH.is_file()


def test_impossible_frames_counts_labels_outside_the_dss() -> None:
    config = DssConfiguration.load()
    rc = ["Road", "Road", "Intersection", "Intersection", "Highway", "Highway", "Unknown", "OnRamp"]
    truth = [
        "Straight",
        "RightTurn",
        "RightTurn",
        "LeftLaneChange",
        "Stop",
        "LeftTurn",
        "ExitHighway",
        "ExitHighway",
    ]
    counts = impossible_frames(config, rc, truth)
    expected = {m: 0 for m in MANEUVERS}
    for r, t in zip(rc, truth, strict=True):
        if t not in config.members_for(r):
            expected[t] += 1
    assert {m: counts[m] for m in MANEUVERS} == expected
    assert counts["RightTurn"] == 1  # on Road only; possible at the Intersection
    assert counts["LeftTurn"] == 1  # on the Highway
    assert counts["ExitHighway"] == 1  # Unknown holds everything, an on-ramp does not hold it
    assert counts["total"] == sum(expected.values())
    # With all eight everywhere nothing is impossible.
    assert impossible_frames(config, ["Unknown"] * len(truth), truth)["total"] == 0
    with pytest.raises(ValueError, match="frames"):
        impossible_frames(config, rc[:-1], truth)
