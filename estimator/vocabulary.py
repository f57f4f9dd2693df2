"""The contract's vocabulary: maneuver (metastate) names and external-state defaults.

Spellings here are the ones used in files, CLI output and recordings (see the README's contract
section). Everything else in the project refers to these constants instead of repeating strings.
"""

from __future__ import annotations

from typing import Final

STRAIGHT: Final = "Straight"

#: The metastates of the DSS, in a fixed order used for colours, array indices and tables.
MANEUVERS: Final[tuple[str, ...]] = (
    "Straight",
    "Stop",
    "LeftTurn",
    "RightTurn",
    "LeftLaneChange",
    "RightLaneChange",
    "EnterHighway",
    "ExitHighway",
)

#: Roadway-condition states every configuration must know; a DSS file may define more.
#: ``OnRamp`` is a link that leads onto a motorway (and the motorway just after its merge),
#: ``OffRamp`` a link that leaves it (and the motorway just before its diverge); they replace the
#: first release's single ``Ramp``.
CORE_RC_STATES: Final[tuple[str, ...]] = ("Intersection", "Road", "Highway", "OnRamp", "OffRamp")
RC_ON_RAMP: Final = "OnRamp"
RC_OFF_RAMP: Final = "OffRamp"
#: The first release's ramp state, no longer known (a DSS file naming it gets an error saying so).
RC_RAMP_REMOVED: Final = "Ramp"

#: RC when there is no map: the paper's original HSS+HMM with every metastate in the DSS.
RC_UNKNOWN: Final = "Unknown"

DEFAULT_ECS: Final = "Dry"
DEFAULT_TCS: Final = "FreeFlow"

#: One RGB colour per maneuver, the same in every view of the recording.
MANEUVER_COLORS: Final[dict[str, tuple[int, int, int]]] = {
    "Straight": (160, 160, 160),
    "Stop": (220, 40, 40),
    "LeftTurn": (40, 110, 230),
    "RightTurn": (240, 150, 20),
    "LeftLaneChange": (120, 190, 255),
    "RightLaneChange": (255, 210, 90),
    "EnterHighway": (60, 180, 90),
    "ExitHighway": (170, 80, 200),
}

RC_COLORS: Final[dict[str, tuple[int, int, int]]] = {
    "Intersection": (230, 90, 60),
    "Road": (120, 120, 120),
    "Highway": (50, 120, 220),
    "OnRamp": (60, 180, 90),
    "OffRamp": (170, 80, 200),
    "Unknown": (200, 200, 200),
}


def check_maneuver(name: str) -> str:
    """Return *name* if it is a maneuver of the vocabulary, else raise ``ValueError`` naming it."""
    if name not in MANEUVERS:
        raise ValueError(f"unknown maneuver {name!r}; expected one of {', '.join(MANEUVERS)}")
    return name
