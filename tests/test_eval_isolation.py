"""Multi-drive commands isolate failures (issue 10): one bad drive never loses the others' figures.

``replay eval good1 bad... good2`` reports the good drives' figures exactly as ``replay eval good1
good2`` does (the counts add up to each drive's own), names each bad drive with its one-line
reason and exits 3; ``--strict`` exits 2 and writes no mismatch file. The bad drives are real
damage: a copy of a real drive cut and then corrupted, a file that is not a drive, a drive whose
labels are on another clock, and a seeded set of random cuts and byte flips.
``replay train`` isolates the same way.
"""

from __future__ import annotations

import json
import shutil
from collections import Counter
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from cli_helpers import RECORDINGS, error_lines, run_cli, sha256


@pytest.fixture(scope="module")
def corpus(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The two bundled short drives with their labels and maps, and three bad drives beside them."""
    folder = tmp_path_factory.mktemp("corpus")
    for name in ("short_city.mcap", "short_city.labels.csv", "short_highway.mcap", "short_highway.labels.csv",
                 "helsinki_centre.osm.pbf", "e18_interchange.osm.pbf"):
        shutil.copyfile(RECORDINGS / name, folder / name)
    whole = (RECORDINGS / "demo_helsinki.mcap").read_bytes()
    rng = np.random.default_rng(7)
    damaged = bytearray(whole[: len(whole) * 6 // 10])  # cut at 60 %
    damaged[8:4096] = rng.integers(0, 256, 4088, dtype=np.uint8).tobytes()  # schemas and channels gone
    (folder / "cut_corrupt.mcap").write_bytes(bytes(damaged))
    shutil.copyfile(RECORDINGS / "demo_helsinki.labels.csv", folder / "cut_corrupt.labels.csv")
    (folder / "not_a_drive.mcap").write_text("this is a shopping list, not a drive\n")
    shutil.copyfile(RECORDINGS / "short_city.labels.csv", folder / "not_a_drive.labels.csv")
    shutil.copyfile(RECORDINGS / "short_city.mcap", folder / "other_clock.mcap")
    rows = (RECORDINGS / "short_city.labels.csv").read_text().splitlines()
    shifted = [rows[0]] + [",".join([str(int(a) - 10**15), str(int(b) - 10**15), m])
                           for a, b, m in (r.split(",") for r in rows[1:])]
    (folder / "other_clock.labels.csv").write_text("\n".join(shifted) + "\n")
    return folder


def _eval(capsys: pytest.CaptureFixture[str], *argv: str | Path) -> tuple[int, dict[str, Any], str]:
    code, out, err = run_cli(capsys, "eval", *argv, "--json")
    return code, json.loads(out) if out.strip() else {}, err


def _added(*reports: dict[str, Any]) -> dict[str, Any]:
    """The additive figures of several reports summed: frames, confusion counts, event totals."""
    confusion: Counter[tuple[str, str]] = Counter()
    for rep in reports:
        for truth, row in rep["confusion"].items():
            for estimate, n in row.items():
                confusion[truth, estimate] += n
    return {
        "drives": sum(r["drives"] for r in reports),
        "frames": sum(r["frames"] for r in reports),
        "confusion": dict(confusion),
        "events": {k: sum(r["events"][k] for r in reports) for k in ("total", "detected", "false")},
    }


def test_eval_reports_the_good_drives_exactly_and_names_the_bad(
    capsys: pytest.CaptureFixture[str], corpus: Path
) -> None:
    good1, good2 = corpus / "short_city.mcap", corpus / "short_highway.mcap"
    bad = [corpus / "cut_corrupt.mcap", corpus / "not_a_drive.mcap", corpus / "other_clock.mcap"]
    code, alone1, err = _eval(capsys, good1)
    assert code == 0, err
    code, alone2, err = _eval(capsys, good2)
    assert code == 0, err
    code, together, err = _eval(capsys, good1, good2)
    assert code == 0, err

    code, mixed, err = _eval(capsys, good1, bad[0], bad[1], good2, bad[2])
    assert code == 3, err
    assert "Traceback" not in err
    failed = mixed.pop("failed")
    assert [f["drive"] for f in failed] == [str(p) for p in bad]
    for entry, path in zip(failed, bad, strict=True):
        assert str(path) in entry["error"], entry
    assert "labels" in failed[2]["error"] and str(corpus / "other_clock.labels.csv") in failed[2]["error"]
    errors = error_lines(err)
    assert len(errors) == len(bad) and all(str(p) in line for p, line in zip(bad, errors, strict=True))
    assert mixed == together  # every figure, to the last digit
    summed = _added(alone1, alone2)
    assert _added(mixed) == summed


def test_eval_strict_exits_2_and_writes_no_mismatch_file(
    capsys: pytest.CaptureFixture[str], corpus: Path, tmp_path: Path
) -> None:
    mismatches = tmp_path / "mismatches.csv"
    code, report, err = _eval(capsys, corpus / "short_city.mcap", corpus / "not_a_drive.mcap", "--strict",
                              "--mismatches", mismatches)
    assert code == 2, err
    assert report["drives"] == 1
    assert [f["drive"] for f in report["failed"]] == [str(corpus / "not_a_drive.mcap")]
    assert not mismatches.exists()
    code, _, err = _eval(capsys, corpus / "short_city.mcap", corpus / "not_a_drive.mcap",
                         "--mismatches", mismatches)
    assert code == 3 and mismatches.is_file(), err


def test_eval_survives_seeded_damage_of_one_drive(
    capsys: pytest.CaptureFixture[str], corpus: Path, tmp_path: Path, rng: np.random.Generator
) -> None:
    """A drive cut at a seeded offset and with seeded byte flips, between two good ones: never a
    traceback; either it fails alone (exit 3, named, the others' figures exact) or it is read as far
    as it can be and scored with the others (exit 0)."""
    good1, good2 = corpus / "short_city.mcap", corpus / "short_highway.mcap"
    code, together, err = _eval(capsys, good1, good2)
    assert code == 0, err
    whole = (RECORDINGS / "short_city.mcap").read_bytes()
    for attempt in range(6):
        data = bytearray(whole[: int(rng.integers(len(whole) // 20, len(whole)))])
        for i in rng.integers(0, len(data), int(rng.integers(1, 64))):
            data[i] ^= int(rng.integers(1, 256))
        damaged = tmp_path / f"damaged_{attempt}.mcap"
        damaged.write_bytes(bytes(data))
        shutil.copyfile(RECORDINGS / "short_city.labels.csv", tmp_path / f"damaged_{attempt}.labels.csv")
        shutil.copyfile(RECORDINGS / "helsinki_centre.osm.pbf", tmp_path / "helsinki_centre.osm.pbf")
        code, report, err = _eval(capsys, good1, damaged, good2)
        assert "Traceback" not in err, err
        assert code in (0, 3), err
        if code == 3:
            assert [f["drive"] for f in report.pop("failed")] == [str(damaged)]
            assert report == together
        else:
            assert report["drives"] == 3


def test_train_isolates_a_bad_drive_and_strict_stops_at_it(
    capsys: pytest.CaptureFixture[str], corpus: Path, tmp_path: Path
) -> None:
    from estimator.models import MetastateModels

    good, bad = corpus / "short_city.mcap", corpus / "not_a_drive.mcap"
    small = ["--min-examples", "1", "--states", "2", "--mix", "1", "-q"]  # one short drive trains quickly
    out = tmp_path / "models.npz"
    out.write_bytes(b"the previous model file")
    before = sha256(out)
    code, _, err = run_cli(capsys, "train", bad, good, "-o", out, "--strict", *small)
    assert code == 2, err
    assert len(error_lines(err)) == 1 and str(bad) in err
    assert sha256(out) == before  # --strict: no model written over the old one
    code, _, err = run_cli(capsys, "train", bad, good, "-o", out, *small)
    assert code == 3, err
    assert str(bad) in error_lines(err)[0] and "Traceback" not in err
    assert MetastateModels.load(out).provenance["drives"] == [str(good)]
