"""The recording's default blueprint: what a user sees on opening the file, without clicking.

Layout (left to right, top to bottom)::

    +-------------------+-------------------------------------------+
    |  map (track,      |  tabs: Why (posterior of each member; the |
    |  roads, GPS)      |  margin over the runner-up and each       |
    |                   |  feature's part) | Why not the truth |    |
    |                   |  Log-likelihood (raw) | Signals           |
    +-------------------+-------------------------------------------+
    |  camera(s)        |  estimate / predicted / truth lanes       |
    |                   |  DSS members, RC, mismatches, ECS, TCS    |
    +-------------------+-------------------------------------------+
    |  event log: grafts/prunes/resets, RC basis, mismatches (why)  |
    |  | evaluation summary | provenance                             |
    +---------------------------------------------------------------+

A state timeline view orders its lanes by entity path, whatever the order of its contents: the
lanes a reader compares (``/dss/estimate``, ``/dss/predicted``, ``/truth/maneuver``, which sort in
that order) get a view of their own at the top, and the DSS members and external states a second
one below. ``tiles=False`` (``--no-tiles``) replaces the map view, which always fetches online map
tiles, by a 2D view of the same map and track in local metres (``/local/...``).
"""

from __future__ import annotations

from collections.abc import Sequence

import rerun.blueprint as rrb

from replay import entities as ep


def map_view(tiles: bool = True) -> rrb.View:
    """The map with the track: Rerun's map view (online tiles), or a 2D view in local metres."""
    if tiles:
        return rrb.MapView(origin="/", contents=["/map/**", "/vehicle/**"], name="Map",
                           background=rrb.MapProvider.OpenStreetMap)
    return rrb.Spatial2DView(origin=ep.LOCAL_ROOT, name="Map (local metres, no tiles)")


def likelihood_tabs(maneuvers: Sequence[str], have_truth: bool, *, root: str = "",
                    signals: bool = True) -> rrb.Tabs:
    """Why the estimate won: posterior and margin with its parts first; the raw traces a tab away.

    *root* prefixes every path (a compare recording's ``/compare/<name>``).
    """
    posterior = rrb.TimeSeriesView(
        origin=root + ep.DSS_POSTERIOR_ROOT, contents=[root + ep.posterior_path(m) for m in maneuvers],
        name="Posterior of each DSS member", plot_legend=rrb.PlotLegend(corner=rrb.Corner2D.LeftTop),
    )
    margin = rrb.TimeSeriesView(
        origin=root or "/", contents=[root + ep.DSS_MARGIN, root + ep.EXPLAIN_ROOT + "/**"],
        name="Margin over the runner-up (nats) and each feature's part",
        plot_legend=rrb.PlotLegend(corner=rrb.Corner2D.LeftTop),
    )
    tabs: list[rrb.Container | rrb.View] = [rrb.Vertical(posterior, margin, name="Why", row_shares=[1, 1])]
    if have_truth:
        tabs.append(rrb.TimeSeriesView(
            origin=root + "/truth" if root else "/truth",
            contents=[root + ep.TRUTH_MARGIN, root + ep.TRUTH_EXPLAIN_ROOT + "/**"],
            name="Why not the truth: margin over the true maneuver and each feature's part",
            plot_legend=rrb.PlotLegend(corner=rrb.Corner2D.LeftTop),
        ))
    tabs.append(rrb.TimeSeriesView(
        origin=root + ep.DSS_LOGLIK_ROOT, contents=[root + ep.loglik_path(m) for m in maneuvers],
        name="Log-likelihood (raw)", plot_legend=rrb.PlotLegend(corner=rrb.Corner2D.LeftTop),
    ))
    if signals:
        tabs.append(rrb.TimeSeriesView(origin=ep.CSS_ROOT, name="Continuous state and features"))
    return rrb.Tabs(*tabs, active_tab=0)


def state_views(have_truth: bool) -> rrb.Vertical:
    """Estimate, predicted next and truth adjacent at the top; DSS members and RC below."""
    top = [ep.DSS_ESTIMATE, ep.DSS_PREDICTED] + ([ep.TRUTH_MANEUVER] if have_truth else [])
    below = [ep.DSS_MEMBERS, ep.RCS_STATE, ep.ECS_STATE, ep.TCS_STATE]
    if have_truth:
        below.append(ep.EVAL_MISMATCH)
    title = "Estimate · predicted next · truth" if have_truth else "Estimate · predicted next"
    return rrb.Vertical(
        rrb.StateTimelineView(origin="/", contents=top, name=title),
        rrb.StateTimelineView(origin="/", contents=below, name="DSS members · RC · ECS · TCS · mismatches"),
        row_shares=[len(top) + 1, 8],
    )


def default_blueprint(maneuvers: Sequence[str], cameras: Sequence[str], have_truth: bool, *,
                      tiles: bool = True) -> rrb.Blueprint:
    """Build the default blueprint for a drive with *cameras* (names) and, if *have_truth*, labels.

    Send it with the recording: ``stream.send_blueprint(default_blueprint(...))``.
    """
    camera_views = [rrb.Spatial2DView(origin=ep.camera_path(name), name=f"Camera {name}") for name in cameras]
    left_bottom: rrb.Container | rrb.View
    if len(camera_views) == 1:
        left_bottom = camera_views[0]
    elif camera_views:
        left_bottom = rrb.Tabs(*camera_views)
    else:
        left_bottom = rrb.TimeSeriesView(origin=ep.CSS_ROOT, name="Continuous state and features")

    log_contents = [ep.DSS_EVENTS, ep.RCS_BASIS]
    if have_truth:
        log_contents.append(ep.EVAL_MISMATCH)
    event_log = rrb.TextLogView(origin="/", contents=log_contents, name="Events: DSS, RC, mismatches (why)")
    documents: list[rrb.View] = []
    if have_truth:
        documents.append(rrb.TextDocumentView(origin=ep.EVAL_SUMMARY, name="Evaluation summary"))
    documents.append(rrb.TextDocumentView(origin=ep.PROVENANCE, name="Provenance"))
    bottom = rrb.Horizontal(event_log, rrb.Tabs(*documents), column_shares=[2, 1])

    return rrb.Blueprint(
        rrb.Vertical(
            rrb.Horizontal(map_view(tiles),
                           likelihood_tabs(maneuvers, have_truth, signals=bool(camera_views)),
                           column_shares=[1, 1]),
            rrb.Horizontal(left_bottom, state_views(have_truth), column_shares=[1, 1]),
            bottom,
            row_shares=[3, 2, 1],
        ),
        # The time panel stays open (it is how a user scrubs and sees the timelines); the
        # blueprint and selection panels start collapsed to give the views the room.
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        rrb.TimePanel(state="expanded", timeline=ep.TIMELINE_TIME),
    )
