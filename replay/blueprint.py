"""The recording's default blueprint: what a user sees on opening the file, without clicking.

Layout (left to right, top to bottom)::

    +-------------------+-------------------------------+
    |  map (track,      |  log-likelihoods (one line    |
    |  roads, GPS)      |  per DSS member)              |
    +-------------------+-------------------------------+
    |  camera(s)        |  state lanes: estimate, truth,|
    |                   |  predicted, RC, DSS members   |
    +-------------------+-------------------------------+
    |  event log: grafts/prunes/resets, RC basis,       |
    |  mismatches  |  evaluation summary (with truth)   |
    +---------------------------------------------------+
"""

from __future__ import annotations

from collections.abc import Sequence

import rerun.blueprint as rrb

from replay import entities as ep


def default_blueprint(maneuvers: Sequence[str], cameras: Sequence[str], have_truth: bool) -> rrb.Blueprint:
    """Build the default blueprint for a drive with *cameras* (names) and, if *have_truth*, labels.

    Send it with the recording: ``stream.send_blueprint(default_blueprint(...))``.
    """
    map_view = rrb.MapView(
        origin="/",
        contents=["/map/**", "/vehicle/**"],
        name="Map",
        background=rrb.MapProvider.OpenStreetMap,
    )
    likelihoods = rrb.TimeSeriesView(
        origin=ep.DSS_LOGLIK_ROOT,
        contents=[ep.loglik_path(m) for m in maneuvers],
        name="Metastate log-likelihood (DSS members)",
        plot_legend=rrb.PlotLegend(corner=rrb.Corner2D.LeftTop),
    )
    # Lanes in the order a reader compares them: estimate against truth, then why (RC, DSS).
    lanes = [ep.DSS_ESTIMATE]
    if have_truth:
        lanes += [ep.TRUTH_MANEUVER, ep.EVAL_MISMATCH]
    lanes += [ep.DSS_PREDICTED, ep.RCS_STATE, ep.DSS_MEMBERS, ep.ECS_STATE, ep.TCS_STATE]
    states = rrb.StateTimelineView(origin="/", contents=lanes, name="States: estimate, truth, RC, DSS")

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
    event_log = rrb.TextLogView(origin="/", contents=log_contents, name="Events: DSS, RC, mismatches")
    bottom: rrb.Container | rrb.View = event_log
    if have_truth:
        summary = rrb.TextDocumentView(origin=ep.EVAL_SUMMARY, name="Evaluation summary")
        bottom = rrb.Horizontal(event_log, summary, column_shares=[2, 1])

    signals = rrb.TimeSeriesView(origin=ep.CSS_ROOT, name="Continuous state and features")
    right_top = rrb.Tabs(likelihoods, signals) if camera_views else likelihoods
    return rrb.Blueprint(
        rrb.Vertical(
            rrb.Horizontal(map_view, right_top, column_shares=[1, 1]),
            rrb.Horizontal(left_bottom, states, column_shares=[1, 1]),
            bottom,
            row_shares=[3, 2, 1],
        ),
        # The time panel stays open (it is how a user scrubs and sees the timelines); the
        # blueprint and selection panels start collapsed to give the views the room.
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        rrb.TimePanel(state="expanded", timeline=ep.TIMELINE_TIME),
    )
