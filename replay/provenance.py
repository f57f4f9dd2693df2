"""What produced an output: the tool's version, the SHA-256 of every input file, every setting.

Every recording holds it as a static text document at ``/provenance`` (contract), the tables carry
it in their metadata, and the recording id includes the drive and a hash of the settings and the
models, so two runs with different models or settings never merge in the viewer.
"""

from __future__ import annotations

import hashlib
import json
import logging
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path
from typing import Any

_log = logging.getLogger(__name__)

#: The distribution name in pyproject.toml.
DISTRIBUTION = "maneuver-replay"


def tool_version() -> str:
    """The installed version of this tool ("unknown" when run from a tree that is not installed)."""
    try:
        return metadata.version(DISTRIBUTION)
    except metadata.PackageNotFoundError:
        return "unknown"


def file_sha256(path: str | Path) -> str:
    """Hex SHA-256 of a file's bytes, read in 1 MiB pieces."""
    digest = hashlib.sha256()
    with Path(path).open("rb") as handle:
        for piece in iter(lambda: handle.read(1 << 20), b""):
            digest.update(piece)
    return digest.hexdigest()


@dataclass(frozen=True)
class InputFile:
    """One input file of the estimator (models, DSS configuration, DBC, signal map)."""

    role: str
    path: str
    sha256: str

    @classmethod
    def of(cls, role: str, path: str | Path) -> InputFile:
        return cls(role, str(path), file_sha256(path))


@dataclass(frozen=True)
class Provenance:
    """The tool version, the estimator's input files with their hashes, and the settings tree."""

    version: str
    inputs: tuple[InputFile, ...]
    settings: Mapping[str, Mapping[str, Any]]
    settings_digest: str
    extra: Mapping[str, Any] = field(default_factory=dict)

    def sha256_of(self, role: str) -> str | None:
        return next((f.sha256 for f in self.inputs if f.role == role), None)

    @property
    def run_digest(self) -> str:
        """One hash of everything that shapes the estimate: the settings and every input file."""
        text = json.dumps(
            {"settings": self.settings_digest, "inputs": [(f.role, f.sha256) for f in self.inputs]},
            sort_keys=True,
        )
        return hashlib.sha256(text.encode()).hexdigest()

    def recording_id(self, drive: str | Path) -> str:
        """The recording id of *drive* under this provenance: the drive's name and the run digest."""
        return f"replay-{Path(drive).name}-{self.run_digest[:12]}"

    def to_dict(self) -> dict[str, Any]:
        return {
            "tool": "replay",
            "version": self.version,
            "inputs": [{"role": f.role, "path": f.path, "sha256": f.sha256} for f in self.inputs],
            "settings": {k: dict(v) for k, v in self.settings.items()},
            "settings_sha256": self.settings_digest,
            **dict(self.extra),
        }

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), sort_keys=True)

    def markdown(self, drive: str | Path | None = None) -> str:
        """The ``/provenance`` document: what made this recording, readable in the viewer."""
        lines = ["# Provenance", ""]
        if drive is not None:
            lines += [f"Drive: `{drive}`", ""]
        lines += [f"Tool: replay {self.version}", "", "| input | file | SHA-256 |", "|---|---|---|"]
        lines += [f"| {f.role} | `{f.path}` | `{f.sha256}` |" for f in self.inputs]
        lines += ["", f"Settings (SHA-256 `{self.settings_digest}`):", "", "```toml"]
        for section, values in self.settings.items():
            lines.append(f"[{section}]")
            lines += [f"{key} = {json.dumps(value)}" for key, value in values.items()]
        lines += ["```"]
        return "\n".join(lines)


def _same_file_key(path: str) -> str:
    """A drive's identity for the training-overlap check: its resolved path (URLs as they are)."""
    if "://" in path:
        return path
    try:
        return str(Path(path).resolve())
    except OSError:
        return path


def warn_training_drives(models: Any, drives: Sequence[str], side: str | None = None) -> list[str]:
    """Warn (and return the warnings) for each drive among the models' training drives
    (``models.provenance["drives"]``): its figures are not those of a drive the models never saw.

    The same resolved path is an overlap; the same file name elsewhere is named as a likely one.
    """
    trained = [str(d) for d in (getattr(models, "provenance", {}) or {}).get("drives", [])]
    by_key = {_same_file_key(d): d for d in trained}
    by_name: dict[str, str] = {}
    for d in trained:
        by_name.setdefault(Path(d.rstrip("/")).name, d)
    who = f" ({side})" if side else ""
    messages = []
    for drive in drives:
        if _same_file_key(drive) in by_key:
            messages.append(f"{drive}: this drive was among the models' training drives{who}: its figures "
                            "are not held-out figures")
        elif Path(drive.rstrip("/")).name in by_name:
            same_name = by_name[Path(drive.rstrip("/")).name]
            messages.append(f"{drive}: a drive of this name ({same_name}) was among the models' training "
                            f"drives{who}: if it is the same drive, its figures are not held-out figures")
    for message in messages:
        _log.warning("%s", message)
    return messages
