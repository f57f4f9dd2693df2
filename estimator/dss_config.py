"""The DSS configuration file: the metastate list per RC (and optionally ECS/TCS) state.

Format (the shipped ``estimator/data/dss.toml`` documents it in its header)::

    version = 1
    ecs_states = ["Dry", "Wet"]          # optional; the defaults Dry / FreeFlow are always known
    tcs_states = ["FreeFlow", "Congested"]

    [rc.Road]
    members = ["Straight", "Stop", "LeftLaneChange", "RightLaneChange"]

    [[override]]                         # rc / ecs / tcs each optional
    rc = "Highway"
    tcs = "Congested"
    add = ["Stop"]                       # or remove = [...], or members = [...]

``DssConfiguration.load(path)`` reads the shipped file, then (when *path* is given) the user's
file over it: an ``[rc.X]`` table of the user replaces the shipped one, the user's overrides are
appended after the shipped ones. Every error is a :class:`ConfigError` naming the file and line.

Required RC tables: Intersection, Road, Highway, OnRamp, OffRamp, Unknown. Two keys of the first
release are errors that say why: an ``[rc.Ramp]`` table (or an override naming ``Ramp``), since the
single ramp state became ``OnRamp`` and ``OffRamp``; and an ``fsm`` key (in an ``[rc.X]`` table or
an override), since those per-roadway FSM tables were parsed but never used by the DSS: the
metastate FSM is learned from labelled drives and stored in the model file (``replay train``).
"""

from __future__ import annotations

import re
import tomllib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from estimator.errors import ConfigError
from estimator.vocabulary import (
    CORE_RC_STATES,
    DEFAULT_ECS,
    DEFAULT_TCS,
    MANEUVERS,
    RC_RAMP_REMOVED,
    RC_UNKNOWN,
    STRAIGHT,
)

SHIPPED_PATH = Path(__file__).with_name("data") / "dss.toml"
FORMAT_VERSION = 1
FSM_REMOVED = (
    "the per-roadway 'fsm' setting was removed (the DSS never used it: the metastate FSM is learned "
    "from labelled drives by `replay train` and stored in the model file); delete this key"
)
RAMP_REMOVED = (
    f"RC state {RC_RAMP_REMOVED!r} was replaced by 'OnRamp' (a link that leads onto a motorway) and "
    "'OffRamp' (a link that leaves it); give [rc.OnRamp] and [rc.OffRamp] tables instead"
)


@dataclass(frozen=True)
class RcConfiguration:
    """The metastate list for one RC state."""

    members: tuple[str, ...]  # in MANEUVERS order
    source: str  # "file:line" of its table, for messages


@dataclass(frozen=True)
class Override:
    """An ECS/TCS (and optionally RC) refinement; None = any state."""

    rc: str | None
    ecs: str | None
    tcs: str | None
    members: tuple[str, ...] | None
    add: tuple[str, ...]
    remove: tuple[str, ...]
    source: str

    def matches(self, rc: str, ecs: str, tcs: str) -> bool:
        return all(
            want is None or want == got for want, got in ((self.rc, rc), (self.ecs, ecs), (self.tcs, tcs))
        )

    @property
    def specificity(self) -> int:
        return sum(v is not None for v in (self.rc, self.ecs, self.tcs))


@dataclass(frozen=True)
class DssConfiguration:
    """Validated DSS configurations; look them up with :meth:`members_for`."""

    rc: Mapping[str, RcConfiguration]
    overrides: tuple[Override, ...] = ()
    ecs_states: tuple[str, ...] = (DEFAULT_ECS,)
    tcs_states: tuple[str, ...] = (DEFAULT_TCS,)
    paths: tuple[Path, ...] = field(default=())

    @classmethod
    def load(cls, path: str | Path | None = None) -> DssConfiguration:
        """The shipped configuration, with the user's file at *path* (if any) over it."""
        shipped = _parse_file(SHIPPED_PATH)
        if path is None:
            return _build(shipped, [SHIPPED_PATH])
        user_path = Path(path)
        user = _parse_file(user_path)
        merged = _ParsedFile(
            rc={**shipped.rc, **user.rc},
            overrides=shipped.overrides + user.overrides,
            ecs_states=_union(shipped.ecs_states, user.ecs_states),
            tcs_states=_union(shipped.tcs_states, user.tcs_states),
        )
        return _build(merged, [SHIPPED_PATH, user_path])

    @property
    def rc_states(self) -> tuple[str, ...]:
        return tuple(self.rc)

    def _rc(self, rc: str) -> RcConfiguration:
        try:
            return self.rc[rc]
        except KeyError:
            files = ", ".join(str(p) for p in self.paths)
            raise ConfigError(
                f"{files}: no configuration for RC state {rc!r} (known: {', '.join(self.rc)})"
            ) from None

    def _override(self, rc: str, ecs: str, tcs: str) -> Override | None:
        matching = [o for o in self.overrides if o.matches(rc, ecs, tcs)]
        # max() keeps the first of equals; reversed so the last in the file wins a tie.
        return max(reversed(matching), key=lambda o: o.specificity) if matching else None

    def members_for(self, rc: str, ecs: str = DEFAULT_ECS, tcs: str = DEFAULT_TCS) -> tuple[str, ...]:
        """The metastates of the DSS for this external state, in MANEUVERS order."""
        base = self._rc(rc)
        override = self._override(rc, ecs, tcs)
        if override is None:
            return base.members
        members = set(override.members if override.members is not None else base.members)
        members = (members | set(override.add)) - set(override.remove)
        return _ordered(members)


def impossible_frames(
    config: DssConfiguration,
    rc_per_frame: Sequence[str],
    truth_per_frame: Sequence[str],
    ecs_per_frame: Sequence[str] | None = None,
    tcs_per_frame: Sequence[str] | None = None,
) -> dict[str, int]:
    """Per maneuver, the labelled frames whose true maneuver is not in the DSS at that frame.

    Those frames cannot be estimated right whatever the HMMs do: the measure for choosing the
    metastate sets. Every maneuver of the vocabulary is a key (0 when none), plus "total".
    """
    n = len(truth_per_frame)
    if len(rc_per_frame) != n:
        raise ValueError(f"rc_per_frame has {len(rc_per_frame)} frames, truth_per_frame {n}")
    ecs_seq = ecs_per_frame if ecs_per_frame is not None else [DEFAULT_ECS] * n
    tcs_seq = tcs_per_frame if tcs_per_frame is not None else [DEFAULT_TCS] * n
    counts = dict.fromkeys(MANEUVERS, 0)
    cache: dict[tuple[str, str, str], frozenset[str]] = {}
    for rc, truth, ecs, tcs in zip(rc_per_frame, truth_per_frame, ecs_seq, tcs_seq, strict=True):
        if truth not in counts:
            raise ValueError(f"unknown maneuver {truth!r} in truth_per_frame")
        key = (rc, ecs, tcs)
        if key not in cache:
            cache[key] = frozenset(config.members_for(rc, ecs, tcs))
        if truth not in cache[key]:
            counts[truth] += 1
    counts["total"] = sum(counts.values())
    return counts


# ---- parsing and validation ---------------------------------------------------------------------


@dataclass(frozen=True)
class _ParsedFile:
    rc: dict[str, RcConfiguration]
    overrides: tuple[Override, ...]
    ecs_states: tuple[str, ...]
    tcs_states: tuple[str, ...]


class _Locator:
    """Finds the line of a key in the raw text, for semantic errors (tomllib only knows syntax)."""

    def __init__(self, path: Path, text: str):
        self.path = path
        self.lines = text.splitlines()

    def table_line(self, table: str, occurrence: int = 0) -> int | None:
        """0-based index of the *occurrence*-th ``[table]`` / ``[[table]]`` header, or None."""
        header = re.compile(r"^\s*\[\[?\s*" + re.escape(table).replace(r"\.", r"\s*\.\s*") + r"\s*\]\]?")
        hits = [i for i, text in enumerate(self.lines) if header.match(text)]
        return hits[min(occurrence, len(hits) - 1)] if hits else None

    def line(
        self, table: str | None, needle: str | None = None, occurrence: int = 0, as_key: bool = False
    ) -> int:
        """1-based line of *needle* (a word, or a ``key =`` when *as_key*) at or after *table*'s header."""
        start = (self.table_line(table, occurrence) if table is not None else None) or 0
        if needle is not None:
            quoted = re.escape(needle)
            if as_key:
                word = re.compile(r"^\s*\"?" + quoted + r"\"?\s*=")
            else:
                word = re.compile(r"(?<![\w\"])" + quoted + r"(?![\w\"])|\"" + quoted + '"')
            for i in range(start, len(self.lines)):
                if word.search(self.lines[i].split("#", 1)[0]):
                    return i + 1
        return start + 1

    def error(
        self,
        message: str,
        table: str | None,
        needle: str | None = None,
        occurrence: int = 0,
        as_key: bool = False,
    ) -> ConfigError:
        return ConfigError(f"{self.path}:{self.line(table, needle, occurrence, as_key)}: {message}")


def _parse_file(path: Path) -> _ParsedFile:
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise ConfigError(f"{path}: cannot read DSS configuration: {err}") from err
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        match = re.search(r"line (\d+)", str(err))
        line = match.group(1) if match else "?"
        raise ConfigError(f"{path}:{line}: TOML syntax error: {err}") from err
    loc = _Locator(path, text)
    version = data.get("version", FORMAT_VERSION)
    if version != FORMAT_VERSION:
        raise loc.error(
            f"unsupported version {version!r} (this tool reads {FORMAT_VERSION})", None, "version"
        )
    unknown = set(data) - {"version", "ecs_states", "tcs_states", "rc", "override"}
    if unknown:
        key = sorted(unknown)[0]
        raise loc.error(
            f"unknown key {key!r} (expected version, ecs_states, tcs_states, rc, override)", None, key
        )
    ecs_states = _union((DEFAULT_ECS,), _string_list(data.get("ecs_states", []), loc, None, "ecs_states"))
    tcs_states = _union((DEFAULT_TCS,), _string_list(data.get("tcs_states", []), loc, None, "tcs_states"))
    rc_tables = data.get("rc", {})
    if not isinstance(rc_tables, dict):
        raise loc.error("'rc' must be a table of RC states ([rc.Road] ...)", None, "rc")
    if RC_RAMP_REMOVED in rc_tables:
        raise loc.error(f"[rc.{RC_RAMP_REMOVED}]: {RAMP_REMOVED}", f"rc.{RC_RAMP_REMOVED}")
    rc = {name: _parse_rc(name, table, loc) for name, table in rc_tables.items()}
    raw_overrides = data.get("override", [])
    if not isinstance(raw_overrides, list):
        raise loc.error("'override' must be an array of tables ([[override]])", None, "override")
    overrides = tuple(_parse_override(i, o, loc) for i, o in enumerate(raw_overrides))
    return _ParsedFile(rc, overrides, ecs_states, tcs_states)


def _parse_rc(name: str, table: Any, loc: _Locator) -> RcConfiguration:
    where = f"rc.{name}"
    if not isinstance(table, dict):
        raise loc.error(f"[{where}] must be a table", None, name)
    if "fsm" in table:
        raise loc.error(f"[{where}] fsm: {FSM_REMOVED}", where, "fsm")
    unknown = set(table) - {"members"}
    if unknown:
        raise loc.error(
            f"[{where}]: unknown key {sorted(unknown)[0]!r} (expected members)",
            where,
            sorted(unknown)[0],
        )
    if "members" not in table:
        raise loc.error(f"[{where}] has no 'members' list", where)
    members = _members(table["members"], loc, where, "members")
    if STRAIGHT not in members:
        raise loc.error(
            f"[{where}] members lack {STRAIGHT!r}, which every configuration must hold", where, "members"
        )
    return RcConfiguration(members, f"{loc.path}:{loc.line(where)}")


def _parse_override(index: int, table: Any, loc: _Locator) -> Override:
    if not isinstance(table, dict):
        raise loc.error("[[override]] must be a table", "override", occurrence=index)
    if "fsm" in table:
        raise loc.error(f"[[override]] fsm: {FSM_REMOVED}", "override", "fsm", index)
    allowed = {"rc", "ecs", "tcs", "members", "add", "remove"}
    unknown = set(table) - allowed
    if unknown:
        key = sorted(unknown)[0]
        raise loc.error(f"[[override]]: unknown key {key!r}", "override", key, index)
    selectors = {k: table.get(k) for k in ("rc", "ecs", "tcs")}
    for key, value in selectors.items():
        if value is not None and not isinstance(value, str):
            raise loc.error(f"[[override]] {key} must be a string", "override", key, index)
    if selectors["rc"] == RC_RAMP_REMOVED:
        raise loc.error(f"[[override]] rc: {RAMP_REMOVED}", "override", "rc", index)
    if all(v is None for v in selectors.values()):
        raise loc.error("[[override]] needs at least one of rc, ecs, tcs", "override", occurrence=index)
    members = _members(table["members"], loc, "override", "members", index) if "members" in table else None
    add = _members(table.get("add", []), loc, "override", "add", index)
    remove = _members(table.get("remove", []), loc, "override", "remove", index)
    if STRAIGHT in remove:
        raise loc.error(f"[[override]] cannot remove {STRAIGHT!r}", "override", "remove", index)
    if members is not None and STRAIGHT not in members:
        raise loc.error(f"[[override]] members lack {STRAIGHT!r}", "override", "members", index)
    return Override(
        selectors["rc"],
        selectors["ecs"],
        selectors["tcs"],
        members,
        add,
        remove,
        f"{loc.path}:{loc.line('override', occurrence=index)}",
    )


def _members(value: Any, loc: _Locator, where: str, key: str, occurrence: int = 0) -> tuple[str, ...]:
    names = _string_list(value, loc, where, key, occurrence)
    for name in names:
        _check_maneuver(name, loc, where, occurrence)
    if len(set(names)) != len(names):
        raise loc.error(f"[{where}] {key} lists a maneuver twice", where, key, occurrence)
    return _ordered(names)


def _string_list(
    value: Any, loc: _Locator, where: str | None, key: str, occurrence: int = 0
) -> tuple[str, ...]:
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise loc.error(f"{key} must be a list of strings", where, key, occurrence)
    return tuple(value)


def _check_maneuver(name: str, loc: _Locator, where: str, occurrence: int) -> None:
    if name not in MANEUVERS:
        raise loc.error(
            f"[{where}] unknown maneuver {name!r} (expected one of {', '.join(MANEUVERS)})",
            where,
            name,
            occurrence,
        )


def _ordered(names: set[str] | Sequence[str]) -> tuple[str, ...]:
    chosen = set(names)
    return tuple(m for m in MANEUVERS if m in chosen)


def _union(first: Sequence[str], second: Sequence[str]) -> tuple[str, ...]:
    return tuple(dict.fromkeys([*first, *second]))


def _build(parsed: _ParsedFile, paths: list[Path]) -> DssConfiguration:
    files = ", ".join(str(p) for p in paths)
    missing = [s for s in (*CORE_RC_STATES, RC_UNKNOWN) if s not in parsed.rc]
    if missing:
        raise ConfigError(f"{files}: no configuration for RC state {missing[0]!r} ([rc.{missing[0]}] table)")
    for o in parsed.overrides:
        if o.rc is not None and o.rc not in parsed.rc:
            raise ConfigError(
                f"{o.source}: [[override]] names RC state {o.rc!r}, which has no [rc.{o.rc}] table"
            )
        if o.ecs is not None and o.ecs not in parsed.ecs_states:
            raise ConfigError(f"{o.source}: [[override]] names ECS state {o.ecs!r}, not in ecs_states")
        if o.tcs is not None and o.tcs not in parsed.tcs_states:
            raise ConfigError(f"{o.source}: [[override]] names TCS state {o.tcs!r}, not in tcs_states")
    return DssConfiguration(parsed.rc, parsed.overrides, parsed.ecs_states, parsed.tcs_states, tuple(paths))
