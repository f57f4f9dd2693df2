"""Running the real CLI from tests, and a workspace of real inputs to attack it with.

``run_cli`` calls :func:`replay.cli.main` in-process (fast; nothing mocked) and returns the exit
code, stdout and stderr; ``run_process`` runs ``python -m replay.cli`` as a subprocess (for signals
and hangs). ``Workspace`` copies a bundled drive with its labels and map into a folder, plus a copy
of every side file a command reads, so a test can aim an output at each of them.
"""

from __future__ import annotations

import hashlib
import logging
import os
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import pytest

from replay.cli import main

REPO = Path(__file__).resolve().parents[1]
RECORDINGS = REPO / "recordings"
SHIPPED_MODELS = REPO / "estimator" / "data" / "models.npz"
SHIPPED_DSS = REPO / "estimator" / "data" / "dss.toml"
REFERENCE_DBC = REPO / "replay" / "data" / "reference_vehicle.dbc"
REFERENCE_SIGNALS = REPO / "replay" / "data" / "reference_signals.toml"

Run = tuple[int, str, str]  # exit code, stdout, stderr


def run_cli(capsys: pytest.CaptureFixture[str], *argv: str | Path) -> Run:
    """``replay ARGV...`` in-process: (exit code, stdout, stderr)."""
    root = logging.getLogger()
    saved = (root.handlers[:], root.level)
    root.handlers.clear()  # the CLI binds its handler to this test's stderr
    try:
        code = main([str(a) for a in argv])
    except SystemExit as exit_:  # argparse: usage errors
        code = int(exit_.code or 0)
    finally:
        root.handlers[:], root.level = saved
    out, err = capsys.readouterr()
    return code, out, err


def run_process(
    *argv: str | Path, timeout: float = 120, cwd: Path | None = None
) -> subprocess.CompletedProcess[str]:
    """``python -m replay.cli ARGV...`` as a real process."""
    env = {**os.environ, "RERUN_ANALYTICS": "0", "PYTHONPATH": str(REPO)}
    return subprocess.run([sys.executable, "-m", "replay.cli", *map(str, argv)], capture_output=True,
                          text=True, timeout=timeout, env=env, cwd=cwd)


def error_lines(err: str) -> list[str]:
    """The lines that carry an error (``replay: error:`` and argparse's ``replay eval: error:``)."""
    return [line for line in err.splitlines() if line.startswith("replay") and ": error:" in line]


def warning_lines(err: str) -> list[str]:
    return [line for line in err.splitlines() if line.startswith("replay: WARNING:")]


def assert_bad_input(run: Run, *names: Path | str) -> str:
    """Exit 2, exactly one error line naming every one of *names*, no traceback; returns the line."""
    code, _, err = run
    errors = error_lines(err)
    assert code == 2, err
    assert len(errors) == 1, err
    for name in names:
        assert str(name) in errors[0], errors[0]
    assert "Traceback" not in err
    return errors[0]


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def leftovers(folder: Path) -> list[str]:
    """Temporary files an interrupted or failed write could leave in *folder* (recursively)."""
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*")
                  if "partial" in p.name or p.name.endswith(".tmp"))


@dataclass
class Workspace:
    """A folder holding a real drive with its labels and the map beside it, and a private copy of
    every side file (models, DSS configuration, DBC, signal map, settings, another map)."""

    root: Path
    drive: Path
    labels: Path
    map_beside: Path
    other_map: Path
    models: Path
    dss_config: Path
    dbc: Path
    signals: Path
    config: Path

    @classmethod
    def make(cls, root: Path, name: str = "short_city") -> Workspace:
        root.mkdir(parents=True, exist_ok=True)
        drive = _copy(RECORDINGS / f"{name}.mcap", root)
        labels = _copy(RECORDINGS / f"{name}.labels.csv", root)
        map_beside = _copy(RECORDINGS / "helsinki_centre.osm.pbf", root)
        side = root / "side"
        side.mkdir()
        config = side / "run.toml"
        config.write_text("[dss]\nwindow_s = 3.0\n")
        dss = side / "dss.toml"
        dss.write_text("version = 1\n")
        return cls(root, drive, labels, map_beside, _copy(RECORDINGS / "e18_interchange.osm.pbf", side),
                   _copy(SHIPPED_MODELS, side), dss, _copy(REFERENCE_DBC, side),
                   _copy(REFERENCE_SIGNALS, side), config)

    def side_options(self) -> list[str | Path]:
        """Every side file as its option (the map beside the drive is found without one)."""
        return ["--models", self.models, "--dss-config", self.dss_config, "--dbc", self.dbc,
                "--signals", self.signals, "--config", self.config]

    def inputs(self) -> dict[str, Path]:
        return {"drive": self.drive, "labels": self.labels, "map beside": self.map_beside,
                "models": self.models, "DSS configuration": self.dss_config, "DBC": self.dbc,
                "signal map": self.signals, "settings": self.config}

    def digests(self) -> dict[Path, str]:
        return {p: sha256(p) for p in self.root.rglob("*") if p.is_file()}


def _copy(source: Path, folder: Path) -> Path:
    target = folder / source.name
    shutil.copyfile(source, target)
    return target


class Stopwatch:
    """``with Stopwatch() as t: ...; t.seconds``"""

    def __enter__(self) -> Stopwatch:
        self.start = time.perf_counter()
        self.seconds = 0.0
        return self

    def __exit__(self, *_: object) -> None:
        self.seconds = time.perf_counter() - self.start
