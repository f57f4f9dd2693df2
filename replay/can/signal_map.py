"""The signal map: a TOML file naming, for each canonical signal, the DBC message and signal that
carry it and the linear conversion ``canonical = decoded * scale + offset`` (the contract's format).

```toml
[signals.speed]
message = "ENGINE_DATA"
signal = "XMISSION_SPEED"
scale = 0.2777778   # km/h -> m/s
offset = 0.0
```

Everything is checked here, before a frame is read: the only top-level table is ``signals``; its
keys are canonical signal names; each entry is a table with the string keys ``message`` and
``signal`` and optionally the finite, non-zero number ``scale`` (default 1) and the finite number
``offset`` (default 0). Anything else (``scael = 0.27``, ``scale = nan``, ``scale = "1"``) is a
:class:`~replay.errors.SignalMapError` naming the file, the line and the key, so that a typo can
never silently read km/h as m/s.
"""

from __future__ import annotations

import difflib
import math
import re
import tomllib
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from estimator.observation import CANONICAL_SIGNALS
from replay.errors import SignalMapError

ENTRY_KEYS = ("message", "signal", "scale", "offset")


@dataclass(frozen=True, slots=True)
class MapEntry:
    """One canonical signal of the map."""

    canonical: str
    message: str
    signal: str
    scale: float
    offset: float
    where: str  # "file:line" of its table, for messages


def load_signal_map(path: str | Path) -> tuple[MapEntry, ...]:
    """The entries of a signal map, validated (module docstring); :class:`SignalMapError` otherwise."""
    path = Path(path)
    try:
        text = path.read_bytes().decode("utf-8-sig")
    except FileNotFoundError as err:
        raise SignalMapError(f"{path}: no such signal map") from err
    except IsADirectoryError as err:
        raise SignalMapError(f"{path}: is a directory, not a signal map") from err
    except OSError as err:
        raise SignalMapError(f"{path}: cannot read signal map: {err.strerror or err}") from err
    except UnicodeDecodeError as err:
        raise SignalMapError(f"{path}:{_line_of_offset(err.object, err.start)}: not UTF-8 text") from err
    try:
        document = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        match = re.search(r"line (\d+)", str(err))
        line = match.group(1) if match else max(1, len(text.splitlines()))  # "at end of document"
        raise SignalMapError(f"{path}:{line}: TOML syntax error: {err}") from err
    where = _KeyLines(path, text).where

    for key in document:
        if key != "signals":
            raise SignalMapError(f"{where(key)}: unknown top-level key {key!r}{_hint(key, ['signals'])}; "
                                 "a signal map has only [signals.<name>] tables")
    table = document.get("signals")
    if not isinstance(table, dict) or not table:
        raise SignalMapError(f"{where('signals')}: signal map has no [signals.<name>] tables")
    entries = []
    for name, entry in table.items():
        if name not in CANONICAL_SIGNALS:
            raise SignalMapError(
                f"{where('signals', name)}: unknown canonical signal {name!r}"
                f"{_hint(name, CANONICAL_SIGNALS)} (known: {', '.join(CANONICAL_SIGNALS)})"
            )
        if not isinstance(entry, dict):
            raise SignalMapError(f"{where('signals', name)}: signals.{name} must be a table with "
                                 f"'message' and 'signal', not {entry!r}")
        entries.append(_entry(name, entry, where))
    return tuple(entries)


def _entry(name: str, entry: dict[str, object], where: Callable[..., str]) -> MapEntry:
    for key in entry:
        if key not in ENTRY_KEYS:
            raise SignalMapError(f"{where('signals', name, key)}: [signals.{name}] unknown key {key!r}"
                                 f"{_hint(key, ENTRY_KEYS)} (known: {', '.join(ENTRY_KEYS)})")
    names = {}
    for key in ("message", "signal"):
        value = entry.get(key)
        if value is None:
            raise SignalMapError(f"{where('signals', name)}: [signals.{name}] lacks {key!r}")
        if not isinstance(value, str) or not value.strip():
            raise SignalMapError(f"{where('signals', name, key)}: [signals.{name}] {key} must be a "
                                 f"non-empty string, not {value!r}")
        names[key] = value.strip()
    numbers = {}
    for key, default in (("scale", 1.0), ("offset", 0.0)):
        value = entry.get(key, default)
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise SignalMapError(f"{where('signals', name, key)}: [signals.{name}] {key} must be a number, "
                                 f"not {value!r}")
        if not math.isfinite(value):
            raise SignalMapError(f"{where('signals', name, key)}: [signals.{name}] {key} must be finite, "
                                 f"not {value!r}")
        numbers[key] = float(value)
    if numbers["scale"] == 0:
        raise SignalMapError(f"{where('signals', name, 'scale')}: [signals.{name}] scale must not be 0 "
                             "(every value would be the offset)")
    return MapEntry(name, names["message"], names["signal"], numbers["scale"], numbers["offset"],
                    where("signals", name))


def _hint(word: str, choices: object) -> str:
    close = difflib.get_close_matches(word, list(choices), n=1)  # type: ignore[call-overload]
    return f" (did you mean {close[0]!r}?)" if close else ""


def _line_of_offset(data: bytes, offset: int) -> int:
    return data.count(b"\n", 0, offset) + 1


class _KeyLines:
    """The line of a key in the raw text (tomllib reports lines only for syntax errors).

    Understands ``[a.b]`` headers, ``key = ...`` lines (bare or quoted keys, dotted keys) and keys
    inside a one-line inline table; the line of the nearest enclosing table otherwise.
    """

    _HEADER = re.compile(r"^\s*\[\s*([^\[\]]+?)\s*\]\s*(#.*)?$")
    _PART = r"""(?:[A-Za-z0-9_-]+|"[^"]*"|'[^']*')"""
    _KEY = re.compile(rf"^\s*({_PART}(?:\s*\.\s*{_PART})*)\s*=")

    def __init__(self, path: Path, text: str) -> None:
        self.path = path
        self.lines: dict[tuple[str, ...], int] = {}
        table: tuple[str, ...] = ()
        for number, line in enumerate(text.splitlines(), start=1):
            header = self._HEADER.match(line)
            if header:
                table = self._split(header.group(1))
                self._remember(table, number)
                continue
            key = self._KEY.match(line)
            if key:
                keys = table + self._split(key.group(1))
                self._remember(keys, number)
                rest = line[key.end():]
                if rest.lstrip().startswith("{"):
                    for inner in re.finditer(r"[{,]\s*([A-Za-z0-9_-]+|\"[^\"]*\")\s*=", rest):
                        self._remember(keys + self._split(inner.group(1)), number)

    def _remember(self, path: tuple[str, ...], number: int) -> None:
        for i in range(1, len(path) + 1):
            self.lines.setdefault(path[:i], number)

    @staticmethod
    def _split(dotted: str) -> tuple[str, ...]:
        parts = re.findall(r"""[A-Za-z0-9_-]+|"[^"]*"|'[^']*'""", dotted)
        return tuple(part.strip("\"'") for part in parts)

    def where(self, *keys: str) -> str:
        """``file:line`` of the key path ``keys`` (or of its nearest enclosing table)."""
        for i in range(len(keys), 0, -1):
            if keys[:i] in self.lines:
                return f"{self.path}:{self.lines[keys[:i]]}"
        return f"{self.path}:1"
