"""`replay eval ... --report DIR`: an HTML report with figures, viewable offline.

``DIR/index.html`` (no script, style sheet or font from the network; figures are PNG files beside
it) holds, for one estimator or two side by side:

* the pooled figures and the per-drive figures (tables; with two estimators their differences);
* the per-maneuver precision / recall / F1 (table and bars);
* the confusion matrix, counts and row-normalised (one figure per estimator);
* the distribution of the detection latency of the labelled events;
* the worst mismatch stretches (longest first) with why the estimate won and the commands that make
  the recording and open it at the stretch (a blueprint file per stretch with the time panel's
  selection on it, ``rerun REC.rrd STRETCH.rbl``).

``DIR/report.json`` is exactly what ``replay eval --json`` prints (the comparison's JSON for two
estimators), and the data behind every figure is embedded in the page
(``<script type="application/json" id="figures">``): the tests check both against ``--json``.
The confusion matrix and the per-maneuver figures are computed with scikit-learn's metrics from the
pooled counts and checked against the hand-written ones (:func:`sklearn_figures`).
"""

from __future__ import annotations

import html
import json
import os
import shlex
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from replay.errors import ReplayError

if TYPE_CHECKING:
    from replay.compare import SideResult
    from replay.evaluation import DriveCounts, MismatchSegment

#: Stretches listed (longest first, over every drive of a side).
WORST_STRETCHES = 15
#: Seconds shown before and after a stretch when a blueprint opens the recording at it.
CONTEXT_S = 3.0
_TOL = 1e-6


# ---- figures (numbers) ---------------------------------------------------------------------------


def sklearn_figures(counts: DriveCounts) -> dict[str, Any]:
    """The confusion matrix (counts and row-normalised) and per-maneuver precision / recall / F1
    from scikit-learn's metrics on the pooled counts (one weighted sample per (truth, estimate) pair),
    checked against :func:`replay.evaluation.report`: a difference is an error, not a figure."""
    from sklearn.metrics import confusion_matrix, f1_score, precision_recall_fscore_support

    from replay.evaluation import _vocabulary_order, report

    pairs = [(t, e, n) for (t, e), n in counts.confusion.items() if n]
    labels = _vocabulary_order({t for t, _, _ in pairs} | {e for _, e, _ in pairs})
    y_true = [t for t, _, _ in pairs]
    y_pred = [e for _, e, _ in pairs]
    weight = [n for _, _, n in pairs]
    matrix = confusion_matrix(y_true, y_pred, labels=labels, sample_weight=weight)
    with np.errstate(invalid="ignore", divide="ignore"):
        row_sums = matrix.sum(axis=1, keepdims=True)
        normalised = np.where(row_sums > 0, matrix / np.where(row_sums > 0, row_sums, 1), 0.0)
    precision, recall, f1, _ = precision_recall_fscore_support(
        y_true, y_pred, labels=labels, sample_weight=weight, zero_division=0
    )
    supported = [m for m in labels if m in set(y_true)]
    macro = f1_score(y_true, y_pred, labels=supported, sample_weight=weight, average="macro", zero_division=0)
    rep = report(counts)
    per = rep["per_maneuver"]
    for i, m in enumerate(labels):
        for name, value in (("precision", precision[i]), ("recall", recall[i]), ("f1", f1[i])):
            if abs(per[m][name] - value) > _TOL:
                raise ReplayError(
                    f"report: scikit-learn's {name} of {m} ({value:.6f}) differs from the "
                    f"evaluation's ({per[m][name]:.6f})"
                )
        for j, e in enumerate(labels):
            if int(matrix[i, j]) != rep["confusion"].get(m, {}).get(e, 0):
                raise ReplayError(f"report: scikit-learn's confusion count ({m}, {e}) differs")
    if abs(macro - rep["macro_f1"]) > _TOL:
        raise ReplayError(f"report: scikit-learn's macro F1 ({macro:.6f}) differs ({rep['macro_f1']:.6f})")
    return {
        "labels": labels,
        "confusion": matrix.astype(int).tolist(),
        "confusion_row_normalised": np.round(normalised, 6).tolist(),
        "precision": [round(float(v), 6) for v in precision],
        "recall": [round(float(v), 6) for v in recall],
        "f1": [round(float(v), 6) for v in f1],
        "macro_f1": round(float(macro), 6),
    }


def _pooled(side: SideResult) -> DriveCounts | None:
    from replay.evaluation import combine

    counts = [o.evaluation.counts for o in side.outcomes if o.evaluation is not None]
    return combine(counts) if counts else None


def latencies_s(side: SideResult) -> list[float]:
    """Detection latency (s) of every detected labelled event of the side's drives."""
    return [
        e.latency_ns / 1e9
        for o in side.outcomes
        if o.evaluation is not None
        for e in o.evaluation.events
        if e.detected and e.latency_ns is not None
    ]


# ---- figures (pictures) --------------------------------------------------------------------------


def check_dependencies() -> None:
    """Fail before any drive runs when the report's plotting library is missing."""
    try:
        import matplotlib  # noqa: F401
    except ImportError as err:
        raise ReplayError(f"--report needs matplotlib: pip install 'maneuver-replay[report]' "
                          f"({err})") from err


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg")  # files only, no display
    import matplotlib.pyplot as plt

    return plt


def plot_confusion(path: Path, figures: Mapping[str, Any], title: str) -> None:
    plt = _pyplot()
    labels = figures["labels"]
    counts = np.array(figures["confusion"])
    normalised = np.array(figures["confusion_row_normalised"])
    size = 1.0 + 0.75 * len(labels)
    fig, axes = plt.subplots(1, 2, figsize=(2 * size + 2, size + 1), constrained_layout=True)
    for ax, data, name, fmt in (
        (axes[0], counts, "counts (frames)", "d"),
        (axes[1], normalised, "row-normalised (share of each true maneuver)", ".2f"),
    ):
        image = ax.imshow(data, cmap="Blues", vmin=0)
        ax.set_xticks(range(len(labels)), labels, rotation=45, ha="right")
        ax.set_yticks(range(len(labels)), labels)
        ax.set_xlabel("estimate")
        ax.set_ylabel("truth")
        ax.set_title(name)
        top = data.max() if data.size else 1
        for i in range(len(labels)):
            for j in range(len(labels)):
                value = data[i, j]
                ax.text(
                    j,
                    i,
                    format(value, fmt),
                    ha="center",
                    va="center",
                    fontsize=7,
                    color="white" if value > 0.6 * top else "black",
                )
        fig.colorbar(image, ax=ax, shrink=0.8)
    fig.suptitle(title)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_precision_recall(path: Path, sides: Sequence[tuple[str, Mapping[str, Any]]]) -> None:
    plt = _pyplot()
    labels = list(dict.fromkeys(m for _, f in sides for m in f["labels"]))
    fig, ax = plt.subplots(figsize=(max(6.0, 1.2 * len(labels) * len(sides)), 4), constrained_layout=True)
    width = 0.8 / (2 * len(sides))
    x = np.arange(len(labels))
    colors = (("#1f77b4", "#aec7e8"), ("#ff7f0e", "#ffbb78"))
    for s, (name, f) in enumerate(sides):
        index = {m: i for i, m in enumerate(f["labels"])}
        for k, metric in enumerate(("precision", "recall")):
            values = [f[metric][index[m]] if m in index else 0.0 for m in labels]
            offset = (2 * s + k - (2 * len(sides) - 1) / 2) * width
            ax.bar(
                x + offset,
                values,
                width,
                label=f"{name} {metric}" if len(sides) > 1 else metric,
                color=colors[s % 2][k],
            )
    ax.set_xticks(x, labels, rotation=30, ha="right")
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("per-frame precision / recall")
    ax.legend(fontsize=8, ncols=2)
    ax.grid(axis="y", alpha=0.3)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_latency(path: Path, sides: Sequence[tuple[str, list[float]]]) -> None:
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6.5, 3.5), constrained_layout=True)
    every = [v for _, values in sides for v in values]
    top = max(every, default=1.0)
    bins = np.arange(0.0, max(top, 0.5) + 0.25, 0.25)
    for name, values in sides:
        mean = f", mean {np.mean(values):.2f} s" if values else ""
        ax.hist(
            values,
            bins=bins,
            alpha=0.6 if len(sides) > 1 else 0.9,
            label=f"{name} ({len(values)} events{mean})",
        )
    ax.set_xlabel("detection latency (s): event start to the first frame naming it")
    ax.set_ylabel("events")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.savefig(path, dpi=110)
    plt.close(fig)


# ---- the page --------------------------------------------------------------------------------------

_STYLE = """
body { font-family: sans-serif; margin: 2em; color: #222; max-width: 1400px; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: right; }
th { background: #f0f0f0; }
td.text, th.text { text-align: left; }
td.why { text-align: left; max-width: 42em; }
code, pre { background: #f6f6f6; font-size: 0.85em; }
pre { padding: 0.4em; white-space: pre-wrap; }
.better { color: #1a7f37; } .worse { color: #b3261e; }
img { max-width: 100%; border: 1px solid #ddd; margin: 0.3em 0; }
.sides { display: flex; gap: 1em; flex-wrap: wrap; } .sides > div { flex: 1 1 45%; }
"""


def _e(value: Any) -> str:
    return html.escape(str(value))


def _num(value: Any, digits: int = 3) -> str:
    if value is None:
        return "n/a"
    if isinstance(value, int) and not isinstance(value, bool):
        return str(value)
    return f"{value:.{digits}f}"


def _delta_cell(value: Any, digits: int = 3, higher_is_better: bool = True) -> str:
    if value is None:
        return "<td>n/a</td>"
    cls = ""
    if value:
        cls = "better" if (value > 0) == higher_is_better else "worse"
    return f'<td class="{cls}">{value:+.{digits}f}</td>'


def _table(header: Sequence[str], rows: Sequence[Sequence[str]], text_columns: int = 1) -> str:
    head = "".join(
        f'<th class="text">{_e(h)}</th>' if i < text_columns else f"<th>{_e(h)}</th>"
        for i, h in enumerate(header)
    )
    body = "".join(
        "<tr>"
        + "".join(rows_cell if rows_cell.startswith("<td") else f"<td>{rows_cell}</td>" for rows_cell in row)
        + "</tr>"
        for row in rows
    )
    return f"<table><tr>{head}</tr>{body}</table>"


def _pooled_table(
    reports: Sequence[tuple[str, Mapping[str, Any]]], difference: Mapping[str, Any] | None
) -> str:
    header = ["figure", *(name for name, _ in reports)] + (["difference"] if difference else [])
    rows = []
    for label, key, digits, better in (
        ("frame accuracy", "frame_accuracy", 3, True),
        ("macro F1", "macro_f1", 3, True),
    ):
        row = [_e(label), *(_num(r[key], digits) for _, r in reports)]
        if difference:
            row.append(_delta_cell(difference[key], digits, better))
        rows.append(row)
    for label, key, digits, better in (
        ("events detected", "detected", 0, True),
        ("false events", "false", 0, False),
        ("mean detection latency (s)", "mean_latency_s", 2, False),
    ):
        row = [_e(label), *(_num(r["events"][key], digits) for _, r in reports)]
        if difference:
            row.append(_delta_cell(difference["events"][key], digits, better))
        rows.append(row)
    rows.append(
        ["events (labelled)", *(str(r["events"]["total"]) for _, r in reports)] + ([""] if difference else [])
    )
    rows.append(
        ["drives / frames", *(f"{r['drives']} / {r['frames']}" for _, r in reports)]
        + ([""] if difference else [])
    )
    return _table(header, rows)


def _maneuver_table(
    reports: Sequence[tuple[str, Mapping[str, Any]]], difference: Mapping[str, Any] | None
) -> str:
    maneuvers = list(dict.fromkeys(m for _, r in reports for m in r["per_maneuver"]))
    header = ["maneuver"]
    for name, _ in reports:
        header += [f"{name} precision", f"{name} recall", f"{name} F1", f"{name} support"]
    if difference:
        header += ["Δ precision", "Δ recall", "Δ F1"]
    rows = []
    for m in maneuvers:
        row = [_e(m)]
        for _, r in reports:
            f = r["per_maneuver"].get(m)
            row += (
                [_num(f["precision"]), _num(f["recall"]), _num(f["f1"]), str(f["support"])]
                if f
                else ["-"] * 4
            )
        if difference:
            d = difference["per_maneuver"].get(m, {})
            row += [_delta_cell(d.get(k)) for k in ("precision", "recall", "f1")]
        rows.append(row)
    return _table(header, rows)


def _drive_table(sides: Sequence[SideResult]) -> str:
    from replay.evaluation import report

    header = ["drive"]
    for side in sides:
        header += [
            f"{side.name} frames",
            f"{side.name} accuracy",
            f"{side.name} macro F1",
            f"{side.name} events",
            f"{side.name} false",
            f"{side.name} latency (s)",
        ]
    if len(sides) == 2:
        header += ["Δ accuracy", "Δ macro F1", "Δ events"]
    rows = []
    for outcomes in zip(*(s.outcomes for s in sides), strict=True):
        row = [f'<td class="text">{_e(outcomes[0].path)}</td>']
        reps: list[dict[str, Any] | None] = []
        for o in outcomes:
            if o.evaluation is None:
                row += [f'<td class="why" colspan="6">failed: {_e(o.error)}</td>']
                reps.append(None)
                continue
            r = report(o.evaluation.counts)
            reps.append(r)
            ev = r["events"]
            row += [
                str(r["frames"]),
                _num(r["frame_accuracy"]),
                _num(r["macro_f1"]),
                f"{ev['detected']}/{ev['total']}",
                str(ev["false"]),
                _num(ev["mean_latency_s"], 2),
            ]
        if len(sides) == 2:
            a, b = reps
            if a is not None and b is not None:
                row += [
                    _delta_cell(b["frame_accuracy"] - a["frame_accuracy"]),
                    _delta_cell(b["macro_f1"] - a["macro_f1"]),
                    _delta_cell(b["events"]["detected"] - a["events"]["detected"], 0),
                ]
            else:
                row += ["", "", ""]
        rows.append(row)
    return _table(header, rows)


def _side_command(side: SideResult, out_dir: Path) -> list[str]:
    """The options that rebuild this side's estimator (models, DSS file, vehicle, settings file)."""
    options: list[str] = []
    provenance = side.setup.provenance
    if provenance is not None:
        for f in provenance.inputs:
            if f.role == "models":
                options += ["--models", f.path]
            elif f.role == "dss" and not _shipped(f.path):
                options += ["--dss-config", f.path]
            elif f.role in ("dbc", "signals") and not _shipped(f.path):
                options += [f"--{f.role}", f.path]
    from replay.settings import Settings

    if side.setup.settings != Settings():
        settings_file = out_dir / f"settings-{side.name}.toml"
        settings_file.write_text(side.setup.settings.to_toml(), encoding="utf-8")
        options += ["--config", str(settings_file)]
    return options


def _shipped(path: str) -> bool:
    here = Path(__file__).resolve().parents[1]
    try:
        Path(path).resolve().relative_to(here)
    except ValueError:
        return False
    return "/data/" in Path(path).resolve().as_posix()


def _stretch_blueprint(path: Path, segment: MismatchSegment, drive: str, maneuvers: Sequence[str]) -> None:
    """A blueprint file that opens the recording with the time panel's selection on the stretch."""
    from replay.blueprint import default_blueprint
    from replay.sources import camera_name, open_drive

    cameras: list[str] = []
    if "://" not in drive:
        try:
            with open_drive(Path(drive)) as opened:
                cameras = [camera_name(t) for t in opened.streams.get("camera", [])]
        except Exception:  # a drive that cannot be opened only loses the camera view of the layout
            cameras = []
    focus = (segment.start_ns - int(CONTEXT_S * 1e9), segment.end_ns + int(CONTEXT_S * 1e9))
    blueprint = default_blueprint(maneuvers, cameras, True, focus_ns=focus)
    path.parent.mkdir(parents=True, exist_ok=True)
    blueprint.save("replay", str(path))


def _worst_stretches(side: SideResult, others: Sequence[SideResult], out_dir: Path, index: int) -> str:
    rows = []
    found: list[tuple[str, MismatchSegment]] = [
        (o.path, s) for o in side.outcomes if o.evaluation is not None for s in o.evaluation.segments
    ]
    found.sort(key=lambda item: item[1].end_ns - item[1].start_ns, reverse=True)
    rate = side.setup.settings.align.rate_hz
    options = _side_command(side, out_dir)
    for number, (drive, segment) in enumerate(found[:WORST_STRETCHES]):
        stem = Path(drive.rstrip("/")).name.rsplit(".", 1)[0]
        recording = out_dir / "recordings" / f"{stem}.{side.name}.rrd"
        blueprint = out_dir / "stretches" / f"{stem}.{side.name}.{number:02d}.rbl"
        _stretch_blueprint(blueprint, segment, drive, side.setup.models.maneuvers)
        make = shlex.join(["replay", drive, *options, "-o", str(recording), "-q"])
        open_it = shlex.join(["rerun", str(recording), str(blueprint)])
        rows.append(
            [
                f'<td class="text">{_e(drive)}</td>',
                str(segment.start_frame),
                f"{segment.start_frame / rate:.1f}",
                f"{segment.duration_s:.1f}",
                f'<td class="text">{_e(segment.truth)}</td>',
                f'<td class="text">{_e(segment.estimate)}</td>',
                f'<td class="text">{_e(segment.rc)}</td>',
                "yes" if segment.truth_in_dss else "<b>no</b>",
                f'<td class="why">{_e(segment.explanation or "-")}</td>',
                f'<td class="why"><pre>{_e(make)}\n{_e(open_it)}</pre></td>',
            ]
        )
    header = [
        "drive",
        "frame",
        "at (s)",
        "duration (s)",
        "truth",
        "shown as",
        "RC",
        "truth in DSS",
        "why (mean margin over the stretch and each feature's part, nats)",
        "make the recording, then open it at the stretch",
    ]
    return _table(header, rows, text_columns=1) if rows else "<p>No mismatch stretch.</p>"


def write_report(out_dir: str | Path, sides: Sequence[SideResult], *, command: Sequence[str] = ()) -> Path:
    """Write ``out_dir/index.html`` with its figures for one estimator or two; returns its path."""
    from replay.compare import comparison_json
    from replay.evaluation import report

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    (out / "figures").mkdir(exist_ok=True)
    pooled = [(_pooled(s), s) for s in sides]
    if any(c is None for c, _ in pooled):
        raise ReplayError(f"{out}: no drive could be evaluated, no report written")
    reports = [(s.name, report(c)) for c, s in pooled if c is not None]
    figures: dict[str, Any] = {"sides": [s.name for s in sides], "figures": {}}
    if len(sides) == 1:  # exactly what `replay eval --json` prints (replay.eval_command.report_outcomes)
        from replay.eval_command import per_drive_figures

        data: dict[str, Any] = dict(reports[0][1])
        data["per_drive"] = [per_drive_figures(o) for o in sides[0].outcomes if o.evaluation is not None]
        failed = [{"drive": o.path, "error": o.error} for o in sides[0].outcomes if o.evaluation is None]
        if failed:
            data["failed"] = failed
        difference = None
    else:
        data = comparison_json(sides)
        difference = data.get("difference")
    for counts, side in pooled:
        assert counts is not None
        f = sklearn_figures(counts)
        f["latency_s"] = latencies_s(side)
        figures["figures"][side.name] = f
        plot_confusion(out / "figures" / f"confusion-{side.name}.png", f, f"Confusion matrix: {side.name}")
    plot_precision_recall(
        out / "figures" / "precision-recall.png", [(s.name, figures["figures"][s.name]) for s in sides]
    )
    plot_latency(
        out / "figures" / "latency.png", [(s.name, figures["figures"][s.name]["latency_s"]) for s in sides]
    )
    (out / "report.json").write_text(json.dumps(data) + "\n", encoding="utf-8")

    title = "Evaluation" if len(sides) == 1 else f"Comparison: {sides[0].name} vs {sides[1].name}"
    parts = [
        f"<!doctype html><html><head><meta charset='utf-8'><title>{_e(title)}</title>"
        f"<style>{_STYLE}</style></head><body>",
        f"<h1>{_e(title)}</h1>",
    ]
    if command:
        parts.append(f"<p>Made by <code>{_e(shlex.join(['replay', *list(command)[1:]]))}</code>.</p>")
    for side in sides:
        provenance = side.setup.provenance
        if provenance is not None:
            inputs = ", ".join(
                f"{f.role} <code>{_e(f.path)}</code> (SHA-256 <code>{f.sha256[:12]}…</code>)"
                for f in provenance.inputs
            )
            parts.append(
                f"<p><b>{_e(side.name)}</b>: replay {_e(provenance.version)}; {inputs}; settings "
                f"SHA-256 <code>{provenance.settings_digest[:12]}…</code></p>"
            )
    parts += [
        "<h2>Pooled figures</h2>",
        _pooled_table(reports, difference),
        "<h2>Per maneuver</h2>",
        _maneuver_table(reports, difference),
        "<img src='figures/precision-recall.png' alt='per-maneuver precision and recall'>",
        "<h2>Per drive</h2>",
        _drive_table(sides),
    ]
    if len(sides) == 2:
        for kind in ("fixed", "broken"):
            changes = data[f"events_{kind}"]
            parts.append(f"<h3>Events {kind} by {_e(sides[1].name)}: {len(changes)}</h3>")
            if changes:
                parts.append(
                    _table(
                        ["drive", "maneuver", "start (ns)", "length (s)", "latency (s)"],
                        [
                            [
                                f'<td class="text">{_e(c["drive"])}</td>',
                                f'<td class="text">{_e(c["maneuver"])}</td>',
                                str(c["start_ns"]),
                                f"{(c['end_ns'] - c['start_ns']) / 1e9:.1f}",
                                _num(c["latency_s"], 2),
                            ]
                            for c in changes
                        ],
                        text_columns=2,
                    )
                )
    parts.append("<h2>Confusion matrices</h2><div class='sides'>")
    for side in sides:
        parts.append(
            f"<div><img src='figures/confusion-{_e(side.name)}.png' alt='confusion matrix of "
            f"{_e(side.name)}'></div>"
        )
    parts += [
        "</div>",
        "<h2>Detection latency</h2>",
        "<img src='figures/latency.png' alt='distribution of the detection latency'>",
    ]
    for i, side in enumerate(sides):
        parts += [
            f"<h2>Worst mismatch stretches: {_e(side.name)}</h2>",
            "<p>Longest first. <i>Why</i> is the mean, over the stretch's frames, of the estimate's "
            "log-likelihood margin over the true maneuver (or the runner-up when the truth was not "
            "in the DSS) on the scored window, split into each feature's part and the hidden-state "
            "term (docs/ESTIMATOR.md, Attribution). The blueprint file selects the stretch on the "
            "time panel and zooms the plots to it.</p>",
            _worst_stretches(side, [s for s in sides if s is not side], out, i),
        ]
    payload = json.dumps({"report": data, **figures}).replace("</", "<\\/")
    parts += [f"<script type='application/json' id='figures'>{payload}</script>", "</body></html>"]
    index = out / "index.html"
    partial = out / f".index.html.partial-{os.getpid()}"
    partial.write_text("\n".join(parts), encoding="utf-8")
    partial.replace(index)
    return index
