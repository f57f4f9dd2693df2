"""`replay eval --report DIR`: the HTML and its figures exist, and the figures equal `replay eval --json`."""

from __future__ import annotations

import json
import os
import re
from pathlib import Path

import pytest
from PIL import Image
from rrd_helpers import trained_models

from replay.cli import main

os.environ["RERUN_ANALYTICS"] = "0"
os.environ.setdefault("MPLBACKEND", "Agg")
REPO = Path(__file__).resolve().parents[1]
SHIPPED = REPO / "estimator" / "data" / "models.npz"
DRIVES = [str(REPO / "recordings" / "short_city.mcap"), str(REPO / "recordings" / "short_highway.mcap")]


def _embedded(index: Path) -> dict:
    text = index.read_text(encoding="utf-8")
    found = re.search(r"<script type='application/json' id='figures'>(.*?)</script>", text, re.S)
    assert found, "the figures' data is embedded in the page"
    return json.loads(found.group(1).replace("<\\/", "</"))


def _assert_offline(index: Path) -> None:
    text = index.read_text(encoding="utf-8")
    assert not re.search(r"(src|href)=['\"]?(https?:)?//", text), "nothing is fetched from the network"
    for src in re.findall(r"src='([^']+)'", text):
        image = index.parent / src
        assert image.is_file(), src
        with Image.open(image) as opened:
            assert opened.format == "PNG" and opened.size[0] > 200


def test_the_report_and_its_figures_equal_eval_json(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["eval", *DRIVES, "--json", "--workers", "1"]) == 0
    expected = json.loads(capsys.readouterr().out)
    out = tmp_path / "report"
    assert main(["eval", *DRIVES, "--json", "--workers", "1", "--report", str(out)]) == 0
    assert json.loads(capsys.readouterr().out) == expected, "--report changes nothing printed"
    index = out / "index.html"
    assert index.is_file()
    _assert_offline(index)
    for name in ("confusion-estimate.png", "precision-recall.png", "latency.png"):
        assert (out / "figures" / name).is_file()
    assert json.loads((out / "report.json").read_text()) == expected
    data = _embedded(index)
    assert data["report"] == expected
    figures = data["figures"]["estimate"]
    labels = figures["labels"]
    for i, truth in enumerate(labels):
        for j, estimate in enumerate(labels):
            assert figures["confusion"][i][j] == expected["confusion"].get(truth, {}).get(estimate, 0)
        row = sum(figures["confusion"][i])
        if row:
            assert sum(figures["confusion_row_normalised"][i]) == pytest.approx(1.0, abs=1e-5)
        per = expected["per_maneuver"][truth]
        assert figures["precision"][i] == pytest.approx(per["precision"], abs=1e-6)
        assert figures["recall"][i] == pytest.approx(per["recall"], abs=1e-6)
        assert figures["f1"][i] == pytest.approx(per["f1"], abs=1e-6)
    assert figures["macro_f1"] == pytest.approx(expected["macro_f1"], abs=1e-6)
    latency = figures["latency_s"]
    assert len(latency) == expected["events"]["detected"]
    assert sum(latency) / len(latency) == pytest.approx(expected["events"]["mean_latency_s"], abs=1e-6)
    text = index.read_text(encoding="utf-8")
    assert "Worst mismatch stretches" in text and " nats: " in text, "each stretch says why"
    assert "rerun " in text and ".rbl" in text
    blueprints = sorted((out / "stretches").glob("*.rbl"))
    assert blueprints and all(p.stat().st_size > 0 for p in blueprints)


def test_a_compare_report_shows_both_estimators(
    tmp_path: Path, tmp_path_factory: pytest.TempPathFactory, capsys: pytest.CaptureFixture[str]
) -> None:
    other = trained_models(tmp_path_factory)
    out = tmp_path / "compare"
    assert (
        main(
            [
                "eval",
                *DRIVES,
                "--models",
                str(SHIPPED),
                "--models",
                str(other),
                "--name",
                "shipped",
                "--name",
                "kinematic",
                "--json",
                "--workers",
                "1",
                "--report",
                str(out),
            ]
        )
        == 0
    )
    expected = json.loads(capsys.readouterr().out)
    index = out / "index.html"
    _assert_offline(index)
    data = _embedded(index)
    assert data["report"] == expected and data["sides"] == ["shipped", "kinematic"]
    for name in ("shipped", "kinematic"):
        assert (out / "figures" / f"confusion-{name}.png").is_file()
        figures = data["figures"][name]
        report = expected["estimators"][name]
        for i, truth in enumerate(figures["labels"]):
            assert figures["recall"][i] == pytest.approx(report["per_maneuver"][truth]["recall"], abs=1e-6)
    text = index.read_text(encoding="utf-8")
    assert "Comparison: shipped vs kinematic" in text and "Events fixed by kinematic" in text
