"""External state systems other than the map: ECS (environment) and TCS (traffic).

Each holds one string state over the drive's clock. The value at time t is, in order:

1. the value fixed for the whole drive (``--ecs Wet`` on the command line), if any; topic messages
   are then recorded as ignored, because the user's explicit choice wins;
2. else the last timed value at or before t (from ``std_msgs/msg/String`` messages on the ECS/TCS
   topic, fed in with :meth:`ExternalState.observe`);
3. else the default (``Dry`` / ``FreeFlow``).

Pure: no ROS, no I/O. ``ExternalStates.observe(record)`` takes anything with ``t_ns``, ``role``
("ecs" | "tcs") and ``text`` — the reader's ``TextMessage`` — without importing it.
"""

from __future__ import annotations

import bisect
import logging
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Protocol

logger = logging.getLogger(__name__)

DEFAULT_ECS = "Dry"  # the same spellings as estimator.vocabulary (geo depends on nothing of ours)
DEFAULT_TCS = "FreeFlow"


class TimedText(Protocol):
    """What :meth:`ExternalStates.observe` reads (the reader's ``TextMessage`` fits)."""

    @property
    def t_ns(self) -> int: ...

    @property
    def role(self) -> str: ...

    @property
    def text(self) -> str: ...


@dataclass
class ExternalState:
    """One external state over time (see the module docstring for the precedence)."""

    name: str  # "ecs" or "tcs", for messages
    default: str
    fixed: str | None = None  # set for the whole drive
    allowed: frozenset[str] | None = None  # when given, other values from a topic are ignored
    warnings: list[str] = field(default_factory=list)
    _times: list[int] = field(default_factory=list, repr=False)
    _values: list[str] = field(default_factory=list, repr=False)

    def __post_init__(self) -> None:
        for value in (self.default, self.fixed):
            if value is not None and not self._acceptable(value):
                raise ValueError(f"{self.name}: state {value!r} not among {sorted(self.allowed or ())}")

    def _acceptable(self, value: str) -> bool:
        return bool(value) and (self.allowed is None or value in self.allowed)

    def set_for_drive(self, value: str) -> None:
        """Fix the state for the whole drive (overrides any timed values)."""
        if not self._acceptable(value):
            raise ValueError(f"{self.name}: state {value!r} not among {sorted(self.allowed or ())}")
        self.fixed = value

    def observe(self, t_ns: int, text: str) -> None:
        """Record a timed value (from a topic); out-of-order times are placed where they belong."""
        value = text.strip()
        if self.fixed is not None:
            self._warn(
                f"{self.name}: {value!r} at t={t_ns} ignored, state fixed to {self.fixed!r} for the drive"
            )
            return
        if not self._acceptable(value):
            self._warn(f"{self.name}: unknown state {value!r} at t={t_ns} ignored")
            return
        at = bisect.bisect_right(self._times, t_ns)
        self._times.insert(at, int(t_ns))
        self._values.insert(at, value)

    def value_at(self, t_ns: int) -> str:
        if self.fixed is not None:
            return self.fixed
        at = bisect.bisect_right(self._times, t_ns)
        return self._values[at - 1] if at else self.default

    @property
    def changes(self) -> tuple[tuple[int, str], ...]:
        """The timed values seen, in time order (empty when fixed or never set)."""
        return tuple(zip(self._times, self._values, strict=True))

    def _warn(self, message: str) -> None:
        # One warning per kind keeps a chatty topic from flooding the log.
        if len(self.warnings) < 20:
            self.warnings.append(message)
            logger.warning(message)


@dataclass
class ExternalStates:
    """The ECS and TCS of one drive."""

    ecs: ExternalState = field(default_factory=lambda: ExternalState("ecs", DEFAULT_ECS))
    tcs: ExternalState = field(default_factory=lambda: ExternalState("tcs", DEFAULT_TCS))

    @classmethod
    def create(
        cls,
        ecs: str | None = None,
        tcs: str | None = None,
        ecs_allowed: Iterable[str] | None = None,
        tcs_allowed: Iterable[str] | None = None,
    ) -> ExternalStates:
        """Defaults Dry / FreeFlow, optionally fixed for the drive (*ecs*, *tcs*) and restricted."""
        return cls(
            ExternalState(
                "ecs", DEFAULT_ECS, ecs, frozenset(ecs_allowed) if ecs_allowed is not None else None
            ),
            ExternalState(
                "tcs", DEFAULT_TCS, tcs, frozenset(tcs_allowed) if tcs_allowed is not None else None
            ),
        )

    def observe(self, record: TimedText) -> None:
        """Feed one timed text (role "ecs" or "tcs"); other roles raise ValueError."""
        if record.role == "ecs":
            self.ecs.observe(record.t_ns, record.text)
        elif record.role == "tcs":
            self.tcs.observe(record.t_ns, record.text)
        else:
            raise ValueError(f"external state role must be 'ecs' or 'tcs', got {record.role!r}")

    def at(self, t_ns: int) -> dict[str, str]:
        """{"ecs": ..., "tcs": ...} at *t_ns* (the form DssEvent.external_before/after use)."""
        return {"ecs": self.ecs.value_at(t_ns), "tcs": self.tcs.value_at(t_ns)}

    @property
    def warnings(self) -> list[str]:
        return [*self.ecs.warnings, *self.tcs.warnings]
