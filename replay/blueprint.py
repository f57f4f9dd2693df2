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


def _axis(focus_ns: tuple[int, int] | None) -> rrb.TimeAxis | None:
    """A time axis showing only *focus_ns* (start, end) on the ``time`` timeline, or None."""
    if focus_ns is None:
        return None
    return rrb.TimeAxis(view_range=rrb.TimeRange(start=rrb.TimeRangeBoundary.absolute(nanos=focus_ns[0]),
                                                 end=rrb.TimeRangeBoundary.absolute(nanos=focus_ns[1])))


def likelihood_panels(maneuvers: Sequence[str], have_truth: bool, *, root: str = "", suffix: str = "",
                      focus_ns: tuple[int, int] | None = None,
                      arbiter: bool = False) -> list[rrb.Container | rrb.View]:
    """Why the estimate won: posterior (and the arbiter's probabilities, when the estimate follows
    an arbiter) and margin with its parts first; the raw traces after them.

    *root* prefixes every path (a compare recording's ``/compare/<name>``), *suffix* every name;
    *focus_ns* zooms the plots to that (start, end) time.
    """
    axis = _axis(focus_ns)
    posterior = rrb.TimeSeriesView(
        origin=root + ep.DSS_POSTERIOR_ROOT, contents=[root + ep.posterior_path(m) for m in maneuvers],
        name="Posterior of each DSS member" + suffix, plot_legend=rrb.PlotLegend(corner=rrb.Corner2D.LeftTop),
        axis_x=axis,
    )
    margin = rrb.TimeSeriesView(
        origin=root or "/", contents=[root + ep.DSS_MARGIN, root + ep.EXPLAIN_ROOT + "/**"],
        name="Margin over the runner-up (nats) and each feature's part" + suffix,
        plot_legend=rrb.PlotLegend(corner=rrb.Corner2D.LeftTop), axis_x=axis,
    )
    why: list[rrb.View] = [posterior]
    if arbiter:
        why.append(rrb.TimeSeriesView(
            origin=root + ep.DSS_ARBITER_ROOT, contents=[root + ep.arbiter_path(m) for m in maneuvers],
            name="Arbiter: what the estimate follows" + suffix,
            plot_legend=rrb.PlotLegend(corner=rrb.Corner2D.LeftTop), axis_x=axis,
        ))
    panels: list[rrb.Container | rrb.View] = [
        rrb.Vertical(*why, margin, name="Why" + suffix, row_shares=[1] * (len(why) + 1))]
    if have_truth:
        panels.append(rrb.TimeSeriesView(
            origin=root + "/truth", contents=[root + ep.TRUTH_MARGIN, root + ep.TRUTH_EXPLAIN_ROOT + "/**"],
            name="Why not the truth" + suffix,
            plot_legend=rrb.PlotLegend(corner=rrb.Corner2D.LeftTop), axis_x=axis,
        ))
    panels.append(rrb.TimeSeriesView(
        origin=root + ep.DSS_LOGLIK_ROOT, contents=[root + ep.loglik_path(m) for m in maneuvers],
        name="Log-likelihood (raw)" + suffix, plot_legend=rrb.PlotLegend(corner=rrb.Corner2D.LeftTop),
        axis_x=axis,
    ))
    return panels


def state_views(have_truth: bool, focus_ns: tuple[int, int] | None = None) -> rrb.Vertical:
    """Estimate, predicted next and truth adjacent at the top; DSS members and RC below."""
    axis = _axis(focus_ns)
    top = [ep.DSS_ESTIMATE, ep.DSS_PREDICTED] + ([ep.TRUTH_MANEUVER] if have_truth else [])
    below = [ep.DSS_MEMBERS, ep.RCS_STATE, ep.ECS_STATE, ep.TCS_STATE]
    if have_truth:
        below.append(ep.EVAL_MISMATCH)
    title = "Estimate · predicted next · truth" if have_truth else "Estimate · predicted next"
    return rrb.Vertical(
        rrb.StateTimelineView(origin="/", contents=top, name=title, time_view=axis),
        rrb.StateTimelineView(origin="/", contents=below, name="DSS members · RC · ECS · TCS · mismatches",
                              time_view=axis),
        row_shares=[1, 1],
    )


def default_blueprint(maneuvers: Sequence[str], cameras: Sequence[str], have_truth: bool, *,
                      tiles: bool = True, focus_ns: tuple[int, int] | None = None,
                      span_ns: tuple[int, int] | None = None, arbiter: bool = False) -> rrb.Blueprint:
    """Build the default blueprint for a drive with *cameras* (names) and, if *have_truth*, labels.

    Send it with the recording: ``stream.send_blueprint(default_blueprint(...))``. *focus_ns*
    (start, end): the time panel selects that span and the plots show only it (what a report's
    "open the recording at this stretch" blueprint file holds). *span_ns*: the drive's time span,
    which the state lanes show whole (a state timeline view shows a few seconds by default).
    *arbiter*: the estimate follows the model file's arbiter (its probabilities get a plot).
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
    # with a camera the signals get a tab of their own (without one they take the camera's place)
    signals = ([rrb.TimeSeriesView(origin=ep.CSS_ROOT, name="Continuous state and features")]
               if camera_views else [])

    return rrb.Blueprint(
        rrb.Vertical(
            rrb.Horizontal(map_view(tiles),
                           rrb.Tabs(*likelihood_panels(maneuvers, have_truth, focus_ns=focus_ns or span_ns,
                                                       arbiter=arbiter),
                                    *signals, active_tab=0),
                           column_shares=[1, 1]),
            rrb.Horizontal(left_bottom, state_views(have_truth, focus_ns or span_ns), column_shares=[2, 3]),
            bottom,
            row_shares=[5, 5, 2],
        ),
        # The time panel stays open (it is how a user scrubs and sees the timelines); the
        # blueprint and selection panels start collapsed to give the views the room.
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        _time_panel(focus_ns),
    )


def _time_panel(focus_ns: tuple[int, int] | None = None) -> rrb.TimePanel:
    """The time panel on the drive's clock; with *focus_ns*, that span selected and playback paused."""
    if focus_ns is None:
        return rrb.TimePanel(state="expanded", timeline=ep.TIMELINE_TIME)
    from rerun.blueprint.components import AbsoluteTimeRange

    return rrb.TimePanel(state="expanded", timeline=ep.TIMELINE_TIME, play_state="paused",
                         time_selection=AbsoluteTimeRange(focus_ns[0], focus_ns[1]))


def compare_blueprint(names: Sequence[str], maneuvers: Sequence[str], cameras: Sequence[str],
                      have_truth: bool, *, tiles: bool = True,
                      span_ns: tuple[int, int] | None = None,
                      arbiters: Sequence[bool] = (False, False)) -> rrb.Blueprint:
    """The layout of a compare recording: both estimates, where they differ and the truth on top;
    each side's why (posterior, the arbiter's probabilities where *arbiters* says that side's
    estimate follows one, margin and its parts) in a tab of its own."""
    axis = _axis(span_ns)
    roots = [f"{ep.COMPARE_ROOT}/{name}" for name in names]
    top = [root + ep.DSS_ESTIMATE for root in roots] + [ep.COMPARE_DIFFERS]
    if have_truth:
        top.append(ep.TRUTH_MANEUVER)
    lanes = rrb.StateTimelineView(origin="/", contents=top, name=f"{names[0]} · {names[1]} · where they "
                                  "differ" + (" · truth" if have_truth else ""), time_view=axis)
    members = rrb.StateTimelineView(
        origin="/", contents=[root + path for root in roots for path in (ep.RCS_STATE, ep.DSS_MEMBERS)],
        name="RC and DSS members of each side", time_view=axis)
    if tiles:
        maps: rrb.Container | rrb.View = rrb.Tabs(*(
            rrb.MapView(origin="/", contents=["/map/**", ep.VEHICLE_GPS, root + "/vehicle/**"],
                        name=f"Map: track coloured by {name}", background=rrb.MapProvider.OpenStreetMap)
            for name, root in zip(names, roots, strict=True)))
    else:
        maps = map_view(tiles=False)
    panels = [likelihood_panels(maneuvers, have_truth, root=root, suffix=f": {name}", focus_ns=span_ns,
                                arbiter=arbiter)
              for root, name, arbiter in zip(roots, names, arbiters, strict=True)]
    why = rrb.Tabs(*(panel for pair in zip(*panels, strict=True) for panel in pair), active_tab=0)
    camera: list[rrb.View] = [rrb.Spatial2DView(origin=ep.camera_path(c), name=f"Camera {c}")
                              for c in cameras]
    logs = rrb.TextLogView(origin="/", contents=[ep.COMPARE_EVENTS,
                                                 *(root + ep.EVAL_MISMATCH for root in roots),
                                                 *(root + ep.DSS_EVENTS for root in roots)],
                           name="Events fixed and broken; each side's mismatches and DSS events")
    documents = [rrb.TextDocumentView(origin=ep.COMPARE_SUMMARY, name="Comparison"),
                 *(rrb.TextDocumentView(origin=root + ep.EVAL_SUMMARY, name=f"Evaluation: {name}")
                   for name, root in zip(names, roots, strict=True)),
                 rrb.TextDocumentView(origin=ep.PROVENANCE, name="Provenance")]
    return rrb.Blueprint(
        rrb.Vertical(
            rrb.Horizontal(maps, why, column_shares=[1, 1]),
            rrb.Horizontal(rrb.Vertical(lanes, members, row_shares=[3, 2]),
                           *(camera[:1] or []), column_shares=[2, 1] if camera else [1]),
            rrb.Horizontal(logs, rrb.Tabs(*documents), column_shares=[2, 1]),
            row_shares=[3, 2, 1],
        ),
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        rrb.TimePanel(state="expanded", timeline=ep.TIMELINE_TIME),
    )
