"""One typed settings tree for a run, defined once: ``[timeline]``, ``[align]``, ``[css]``, ``[rcs]``,
``[dss]``.

Every tunable of the estimator lives here with its default, so a run's settings can be written
into its outputs (provenance), hashed into the recording id, loaded from a TOML file
(``--config run.toml``) and overridden field by field from the command line::

    [timeline]
    gap_s = 5.0             # silence in every stream this long ends a segment (replay.sources.timeline)
    [align]
    rate_hz = 10.0          # observation frames per second (the paper: 10 Hz)
    [css]
    gps_sigma_m = 2.0       # estimator.css.CssConfig
    [rcs]
    intersection_radius_m = 30.5   # geo.rcs.RcsConfig
    [dss]
    mode = "carry"
    window_s = 3.0

The sections are the components' own frozen dataclasses (``TimelineConfig`` in
:mod:`replay.sources.timeline`, ``CssConfig`` in :mod:`estimator.css`, ``RcsConfig`` in
:mod:`geo.rcs`) or the ones below; a file names only what it changes. An unknown
section or key, a value of the wrong type, a non-finite number or one out of its range is a
:class:`SettingsError` naming the file, the line and the key: a setting is never parsed and
ignored.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import re
import tomllib
import types
import typing
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from estimator.css import CssConfig
from estimator.dss import CARRY_ENTRY_MARGINS
from geo.rcs import RcsConfig
from replay.errors import ReplayError
from replay.sources.timeline import TimelineConfig


class SettingsError(ReplayError):
    """A settings file or override that names an unknown key or holds a bad value."""


@dataclass(frozen=True)
class AlignSettings:
    """Time alignment of the drive's records into fixed-rate observation frames."""

    #: Observation frames per second (the paper's 10 Hz).
    rate_hz: float = field(default=10.0, metadata={"range": (0.1, 1000.0)})
    #: Frames the pipeline processes together (100 = 10 s at 10 Hz): bounds memory and latency,
    #: amortises the vectorised stages; the estimate does not depend on it.
    block_frames: int = field(default=100, metadata={"range": (1, 100_000)})


@dataclass(frozen=True)
class DssSettings:
    """The discrete-state system (estimator.dss.Dss): mode, scored sequence and carry-mode tuning."""

    #: "reset": the paper's reset at every graft/prune; "carry": the evidence carried across them.
    mode: Literal["reset", "carry"] = "carry"
    #: Sliding window of the scored sequence in seconds; 0 = since the last reset (the paper).
    window_s: float = field(default=3.0, metadata={"range": (0.0, 3600.0)})
    #: carry: weight of each frame's windowed evidence against the FSM prior (tuned: 0.6).
    evidence_scale: float = field(default=0.6, metadata={"range": (1e-6, 100.0)})
    #: carry: nats another member must lead the current estimate by to take over (tuned: 6).
    switch_margin: float = field(default=6.0, metadata={"range": (0.0, 1e6)})
    #: carry: the FSM's mean metastate durations multiplied by this.
    duration_scale: float = field(default=1.0, metadata={"range": (1e-6, 1e6)})
    #: reset: how many of the latest observations are re-scored after a reset (0: the paper).
    rescore_frames: int = field(default=0, metadata={"range": (0, 100_000)})
    #: carry: per-maneuver margins to become the estimate, overriding ``switch_margin`` (tuned:
    #: Straight 0, estimator.dss.CARRY_ENTRY_MARGINS; a maneuver named here replaces its default).
    entry_margins: Mapping[str, float] = field(default_factory=lambda: dict(CARRY_ENTRY_MARGINS))
    #: carry: the estimate from the model file's arbiter when it has one (estimator/arbiter.py);
    #: false: the posterior's argmax with the margins above.
    arbiter: bool = True

    def carry_options(self) -> dict[str, Any]:
        """The carry-mode tuning as ``estimator.dss.Dss`` keyword arguments."""
        return {"duration_scale": self.duration_scale, "evidence_scale": self.evidence_scale,
                "switch_margin": self.switch_margin, "entry_margins": self.entry_margins}

    def window_frames(self, rate_hz: float) -> int | None:
        """The window in frames at *rate_hz*; None = since the last reset."""
        if self.window_s <= 0:
            return None
        return max(1, round(self.window_s * rate_hz))


@dataclass(frozen=True)
class Settings:
    """The whole tree; ``Settings()`` is the tuned default of every field."""

    timeline: TimelineConfig = field(default_factory=TimelineConfig)
    align: AlignSettings = field(default_factory=AlignSettings)
    css: CssConfig = field(default_factory=CssConfig)
    rcs: RcsConfig = field(default_factory=RcsConfig)
    dss: DssSettings = field(default_factory=DssSettings)

    # -- serialisation -------------------------------------------------------------------------
    def to_dict(self) -> dict[str, dict[str, Any]]:
        """Plain JSON-compatible values, section by section (what provenance records)."""
        return {name: _plain(dataclasses.asdict(getattr(self, name))) for name in SECTIONS}

    def digest(self) -> str:
        """SHA-256 (hex) of the canonical JSON of :meth:`to_dict`: equal settings, equal digest."""
        text = json.dumps(self.to_dict(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()

    def to_toml(self) -> str:
        """The tree as a TOML file :meth:`load` reads back to equal settings."""
        lines: list[str] = []
        for section, values in self.to_dict().items():
            lines.append(f"[{section}]")
            for key, value in values.items():
                lines.append(f"{key} = {_toml_value(value)}")
            lines.append("")
        return "\n".join(lines)

    # -- building ------------------------------------------------------------------------------
    @classmethod
    def load(cls, path: str | Path | None) -> Settings:
        """The defaults with the TOML file at *path* laid over them (None: the defaults)."""
        if path is None:
            return cls()
        path = Path(path)
        try:
            text = path.read_text(encoding="utf-8-sig")
        except (OSError, UnicodeDecodeError) as err:
            raise SettingsError(f"{path}: cannot read the settings file: {err}") from err
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as err:
            raise SettingsError(f"{path}: TOML syntax error: {err}") from err
        locate = _Locator(str(path), text)
        settings = cls()
        for section, table in data.items():
            if section not in SECTIONS:
                raise SettingsError(
                    f"{locate.where(None, section)}: unknown section [{section}] "
                    f"(expected {', '.join(f'[{s}]' for s in SECTIONS)})"
                )
            if not isinstance(table, dict):
                raise SettingsError(f"{locate.where(None, section)}: {section} must be a table [{section}]")
            for key, value in table.items():
                settings = settings._replaced(section, key, value, locate.where(section, key))
        return settings

    def with_overrides(self, overrides: Mapping[str, Any], source: str = "command line") -> Settings:
        """These settings with ``{"section.key": value}`` applied (the CLI's options)."""
        settings = self
        for dotted, value in overrides.items():
            section, _, key = dotted.partition(".")
            if section not in SECTIONS or not key:
                raise SettingsError(f"{source}: unknown setting {dotted!r} (sections: {', '.join(SECTIONS)})")
            settings = settings._replaced(section, key, value, f"{source}: {dotted}")
        return settings

    def _replaced(self, section: str, key: str, value: Any, where: str) -> Settings:
        current = getattr(self, section)
        fields = {f.name: f for f in dataclasses.fields(current)}
        if key not in fields:
            raise SettingsError(
                f"{where}: unknown key {key!r} in [{section}] (known: {', '.join(sorted(fields))})"
            )
        checked = _check_value(fields[key], type(current), value, f"{where}: [{section}] {key}")
        try:
            updated = dataclasses.replace(current, **{key: checked})
        except (ValueError, TypeError) as err:  # the component's own validation (__post_init__)
            raise SettingsError(f"{where}: [{section}] {key} = {value!r}: {err}") from err
        return dataclasses.replace(self, **{section: updated})


SECTIONS: tuple[str, ...] = ("timeline", "align", "css", "rcs", "dss")


def parse_assignment(text: str) -> tuple[str, Any]:
    """``section.key=value`` (``--set``): the value parsed as a TOML value, else taken as a string."""
    name, sep, raw = text.partition("=")
    if not sep or "." not in name:
        raise ValueError(f"expected SECTION.KEY=VALUE, got {text!r}")
    try:
        value = tomllib.loads(f"v = {raw.strip()}")["v"]
    except tomllib.TOMLDecodeError:
        value = raw.strip()
    return name.strip(), value


# ---- validation -----------------------------------------------------------------------------------

#: Ranges of the fields of components' own dataclasses that do not check themselves (the tree's
#: own fields carry theirs in ``field(metadata={"range": ...})``). Without them ``css.gps_sigma_m
#: = -1`` ran with a negative noise and ``css.max_predict_step_s = 0`` divided by zero.
FOREIGN_RANGES: dict[str, dict[str, tuple[float, float]]] = {
    "CssConfig": {
        "gps_sigma_m": (0.01, 1000.0),
        "gps_gate": (0.1, 1e6),
        "can_speed_sigma": (1e-4, 100.0),
        "can_yaw_rate_sigma_deg": (1e-4, 100.0),
        "can_max_age_s": (0.0, 60.0),
        "jerk_sigma": (1e-6, 1000.0),
        "yaw_accel_sigma": (1e-6, 1000.0),
        "position_noise": (0.0, 1000.0),
        "init_displacement_m": (0.1, 10_000.0),
        "standing_speed": (0.0, 100.0),
        "dead_reckoning_after_s": (0.0, 3600.0),
        "max_consecutive_rejections": (1, 1_000_000),
        "dropout_s": (0.001, 3600.0),
        "max_predict_step_s": (0.01, 10.0),
    },
}


def _check_value(f: dataclasses.Field[Any], owner: type, value: Any, where: str) -> Any:
    """*value* converted to field *f*'s type, or a SettingsError saying what is wrong."""
    hints = typing.get_type_hints(owner)
    expected = hints.get(f.name, type(f.default))
    converted = _convert(expected, value, where)
    bounds = f.metadata.get("range") if f.metadata else None
    if bounds is None:
        bounds = FOREIGN_RANGES.get(owner.__name__, {}).get(f.name)
    if bounds is not None and isinstance(converted, int | float) and not isinstance(converted, bool):
        lo, hi = bounds
        if not lo <= converted <= hi:
            raise SettingsError(f"{where} = {value!r} is out of range [{lo:g}, {hi:g}]")
    return converted


def _convert(expected: Any, value: Any, where: str) -> Any:
    origin = typing.get_origin(expected)
    args = typing.get_args(expected)
    if origin is Literal:
        if value not in args:
            raise SettingsError(f"{where} = {value!r}: expected one of {', '.join(map(repr, args))}")
        return value
    if origin in (types.UnionType, typing.Union):
        if value is None and type(None) in args:
            return None
        for option in args:
            if option is type(None):
                continue
            try:
                return _convert(option, value, where)
            except SettingsError:
                continue
        raise SettingsError(f"{where} = {value!r}: expected {expected}")
    if expected is bool:
        if not isinstance(value, bool):
            raise SettingsError(f"{where} = {value!r}: expected true or false")
        return value
    if expected is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise SettingsError(f"{where} = {value!r}: expected an integer")
        return value
    if expected is float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise SettingsError(f"{where} = {value!r}: expected a number")
        if not math.isfinite(value):
            raise SettingsError(f"{where} = {value!r}: expected a finite number")
        return float(value)
    if expected is str:
        if not isinstance(value, str):
            raise SettingsError(f"{where} = {value!r}: expected a string")
        return value
    if origin is tuple:
        if not isinstance(value, list | tuple):
            raise SettingsError(f"{where} = {value!r}: expected a list")
        item = args[0] if args else Any
        return tuple(_convert(item, v, where) for v in value)
    if origin in (Mapping, dict) or expected in (Mapping, dict):
        if not isinstance(value, dict):
            raise SettingsError(f"{where} = {value!r}: expected a table {{ key = value }}")
        item = args[1] if len(args) == 2 else Any
        return {str(k): _convert(item, v, f"{where}.{k}") for k, v in value.items()}
    return value


def _plain(value: Any) -> Any:
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, tuple | list):
        return [_plain(v) for v in value]
    return value


def _toml_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, list):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{ " + ", ".join(f"{k} = {_toml_value(v)}" for k, v in value.items()) + " }"
    if value is None:
        raise SettingsError("a setting without a value cannot be written as TOML")
    return repr(value)


class _Locator:
    """``file:line`` of a key in the raw text (tomllib reports only syntax errors with lines)."""

    def __init__(self, name: str, text: str) -> None:
        self.name = name
        self.lines = text.splitlines()

    def where(self, section: str | None, key: str) -> str:
        start = 0
        if section is not None:
            header = re.compile(r"^\s*\[\s*" + re.escape(section) + r"\s*\]")
            start = next((i for i, line in enumerate(self.lines) if header.match(line)), 0)
            pattern = re.compile(r"^\s*\"?" + re.escape(key) + r"\"?\s*=")
        else:
            pattern = re.compile(r"^\s*\[\s*" + re.escape(key) + r"\b|^\s*" + re.escape(key) + r"\s*[.=]")
        for i in range(start, len(self.lines)):
            if pattern.search(self.lines[i]):
                return f"{self.name}:{i + 1}"
        return f"{self.name}:{start + 1}"
