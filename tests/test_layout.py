"""The default layout: estimate, predicted next and truth adjacent at the top of the state lanes,
DSS members below; posterior and margin first, the raw log-likelihoods a tab away; no map tiles
asked for with ``--no-tiles``; map intersections in colours no maneuver uses."""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import rerun.blueprint as rrb
from rrd_helpers import read_recording

from estimator.vocabulary import MANEUVER_COLORS, MANEUVERS
from replay import entities as ep
from replay.blueprint import compare_blueprint, default_blueprint
from replay.cli import main
from replay.sink.style import INTERSECTION_COLORS

os.environ["RERUN_ANALYTICS"] = "0"
SHORT = Path(__file__).resolve().parents[1] / "recordings" / "short_city.mcap"


def _views(item: Any) -> Iterator[Any]:
    if isinstance(item, rrb.Container):
        for child in item.contents:
            yield from _views(child)
    else:
        yield item


def _state_views(blueprint: rrb.Blueprint) -> list[list[str]]:
    """The contents of each state timeline view, in the order the viewer shows lanes (entity path)."""
    out = []
    for view in _views(blueprint.root_container):
        if isinstance(view, rrb.StateTimelineView):
            out.append(sorted(str(c) for c in _contents(view)))
    return out


def _contents(view: Any) -> list[str]:
    query = view.contents
    return [q.lstrip("+ ").strip() for q in (query if isinstance(query, list | tuple) else [query])]


def test_estimate_predicted_and_truth_are_adjacent_at_the_top_members_below() -> None:
    lanes = _state_views(default_blueprint(MANEUVERS, ["front"], True))
    assert lanes[0] == [ep.DSS_ESTIMATE, ep.DSS_PREDICTED, ep.TRUTH_MANEUVER]
    assert lanes[1][0] == ep.DSS_MEMBERS and ep.RCS_STATE in lanes[1]


def test_posterior_and_margin_come_first_and_the_raw_traces_a_tab_away() -> None:
    blueprint = default_blueprint(MANEUVERS, ["front"], True)
    tabs = [c for c in _containers(blueprint.root_container) if isinstance(c, rrb.Tabs)]
    why = next(t for t in tabs if any(getattr(v, "name", "") == "Log-likelihood (raw)" for v in t.contents))
    first = why.contents[why.active_tab or 0]
    names = [getattr(v, "name", "") for v in _views(first)]
    assert names == [
        "Posterior of each DSS member",
        "Margin over the runner-up (nats) and each feature's part",
    ]


def _containers(item: Any) -> Iterator[Any]:
    if isinstance(item, rrb.Container):
        yield item
        for child in item.contents:
            yield from _containers(child)


def test_no_tiles_asks_for_no_map_view(tmp_path: Path) -> None:
    for blueprint in (
        default_blueprint(MANEUVERS, [], True, tiles=False),
        compare_blueprint(["a", "b"], MANEUVERS, [], True, tiles=False),
    ):
        assert not any(isinstance(v, rrb.MapView) for v in _views(blueprint.root_container))
    assert any(
        isinstance(v, rrb.MapView) for v in _views(default_blueprint(MANEUVERS, [], True).root_container)
    )
    out = tmp_path / "offline.rrd"
    assert main([str(SHORT), "--no-tiles", "-o", str(out), "-q"]) == 0
    entities = read_recording(out)
    assert entities[ep.LOCAL_ROADS].static and entities[ep.LOCAL_TRACK].rows


def _lab(rgb: tuple[int, int, int]) -> np.ndarray:
    c = np.asarray(rgb, float) / 255.0
    c = np.where(c > 0.04045, ((c + 0.055) / 1.055) ** 2.4, c / 12.92)
    m = np.array([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]])
    xyz = m @ c / np.array([0.95047, 1.0, 1.08883])
    f = np.where(xyz > 0.008856, np.cbrt(xyz), 7.787 * xyz + 16 / 116)
    return np.array([116 * f[1] - 16, 500 * (f[0] - f[1]), 200 * (f[1] - f[2])])


def test_intersections_use_colours_no_maneuver_uses() -> None:
    """CIE76 distance >= 20 from every maneuver's colour (a just-noticeable difference is ~2.3)."""
    for kind, color in INTERSECTION_COLORS.items():
        for maneuver, other in MANEUVER_COLORS.items():
            assert np.linalg.norm(_lab(color) - _lab(other)) >= 20, (kind, maneuver)
