"""Where the replay loop's results go: a Rerun recording (:class:`RerunSink`) or nowhere (:class:`NullSink`).

A :class:`Sink` takes the pipeline's blocks (:meth:`Sink.add`), warnings, and at the end the
drive's evaluation. :class:`RerunSink` hands every block to a list of views (:mod:`replay.sink.views`,
one small class per entity group), and every ``flush_every_frames`` frames lets each view send
what it buffered as ``send_columns`` blocks: memory stays flat in the drive's length and logging
costs a few calls per block, not per value. :class:`NullSink` is the Protocol's trivial
implementation, so the whole loop runs headless (``replay eval``, tests).

Everything is logged on the contract's two timelines (``time``: the drive's clock, ``frame``: the
estimator's observation index); the stream's automatic ``log_time``/``log_tick`` timelines are
switched off so a user sees only those two. Entity paths come from :mod:`replay.entities`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Protocol

import rerun as rr

from estimator.vocabulary import MANEUVERS, RC_COLORS
from replay import entities as ep
from replay.sink.style import maneuver_color, rgb_array
from replay.sink.views import (
    CameraView,
    CssView,
    EventView,
    ExplainView,
    FeatureView,
    GpsView,
    LocalMapView,
    LoglikView,
    MapView,
    PosteriorView,
    RcBasisView,
    StateLanesView,
    TrackView,
)

if TYPE_CHECKING:
    from replay.evaluation import DriveEvaluation
    from replay.pipeline import ResultBlock

__all__ = ["NullSink", "RerunSink", "Sink", "View", "default_views"]


class View(Protocol):
    """One entity group of the recording."""

    def add(self, block: ResultBlock) -> None:
        """Buffer what this view shows of *block*."""

    def flush(self, stream: rr.RecordingStream) -> None:
        """Send what is buffered."""


class Sink(Protocol):
    """What the replay loop writes to."""

    def add(self, block: ResultBlock) -> None:
        """One block of frames, in time order."""

    def warn(self, t_ns: int, frame: int, text: str) -> None:
        """A warning about the drive's data, into the event log at that time."""

    def finish(self, evaluation: DriveEvaluation | None, summary: str | None) -> None:
        """The drive's evaluation (mismatch stretches, figures) once every block is in."""

    def close(self) -> None:
        """Send everything and wait until it is written."""


class NullSink:
    """The sink that keeps nothing (headless runs): :class:`Sink` done trivially."""

    def __init__(self) -> None:
        self.frames = 0

    def add(self, block: ResultBlock) -> None:
        self.frames += len(block)

    def warn(self, t_ns: int, frame: int, text: str) -> None:
        pass

    def finish(self, evaluation: DriveEvaluation | None, summary: str | None) -> None:
        pass

    def close(self) -> None:
        pass


def part_names_of(feature_names: Sequence[str]) -> tuple[str, ...]:
    """The attribution's parts: the features and the hidden-state term (estimator.attribution)."""
    from estimator.attribution import HIDDEN_STATE

    return (*feature_names, HIDDEN_STATE)


def default_views(maneuvers: Sequence[str], feature_names: Sequence[str], *,
                  tiles: bool = True) -> list[View]:
    """The views of the default recording, in the order they are flushed (``tiles=False``: the map
    also in local metres, for a viewer without online map tiles)."""
    return [
        MapView(),
        *([] if tiles else [LocalMapView()]),
        GpsView(),
        TrackView(),
        CssView(),
        FeatureView(feature_names),
        LoglikView(maneuvers),
        PosteriorView(maneuvers),
        ExplainView(part_names_of(feature_names)),
        StateLanesView(maneuvers),
        RcBasisView(),
        CameraView(),
        EventView(),
    ]


class RerunSink:
    """Log a replayed drive into an explicit :class:`rerun.RecordingStream` through its views.

    Parameters
    ----------
    stream : rr.RecordingStream
        Already connected to its sink (a file, a viewer, ...); the sink owns the stream's time
        state while it runs and switches its ``log_time``/``log_tick`` timelines off.
    maneuvers : tuple of str
        The metastates of the models, in the order of their lanes in ``/dss/members``.
    feature_names : tuple of str
        The features of the models (``/css/features/<name>``).
    views : list of View, optional
        Default: :func:`default_views`.
    flush_every_frames : int
        Frames buffered before the views send (600 = one minute at 10 Hz).
    provenance_markdown : str, optional
        The ``/provenance`` document.
    """

    def __init__(
        self,
        stream: rr.RecordingStream,
        *,
        maneuvers: Sequence[str] = MANEUVERS,
        feature_names: Sequence[str] = (),
        views: list[View] | None = None,
        flush_every_frames: int = 600,
        provenance_markdown: str | None = None,
    ) -> None:
        if flush_every_frames < 1:
            raise ValueError(f"flush_every_frames must be >= 1, got {flush_every_frames}")
        self.stream = stream
        self.maneuvers = tuple(maneuvers)
        self.views = views if views is not None else default_views(self.maneuvers, feature_names)
        self._events = next((v for v in self.views if isinstance(v, EventView)), None)
        self._flush_every = flush_every_frames
        self._pending_frames = 0
        self.frames = 0
        self._arbiter_styled = False
        stream.set_log_time_enabled(False)
        stream.set_log_tick_enabled(False)
        self._log_styles()
        if provenance_markdown is not None:
            stream.log(ep.PROVENANCE, rr.TextDocument(provenance_markdown, media_type="text/markdown"),
                       static=True)

    def _log_styles(self) -> None:
        """Static colours and names: state lanes and series in each maneuver's one colour."""
        maneuver_style = rr.StateConfiguration(
            values=list(self.maneuvers), colors=rgb_array([maneuver_color(m) for m in self.maneuvers])
        )
        for path in (ep.DSS_ESTIMATE, ep.DSS_PREDICTED, ep.DSS_MEMBERS, ep.TRUTH_MANEUVER):
            self.stream.log(path, maneuver_style, static=True)
        self.stream.log(
            ep.RCS_STATE,
            rr.StateConfiguration(values=list(RC_COLORS), colors=rgb_array(list(RC_COLORS.values()))),
            static=True,
        )
        for maneuver in self.maneuvers:
            style = rr.SeriesLines(colors=[maneuver_color(maneuver)], names=[maneuver])
            self.stream.log(ep.loglik_path(maneuver), style, static=True)
            self.stream.log(ep.posterior_path(maneuver), style, static=True)
        margin_style = rr.SeriesLines(colors=[(230, 230, 230)], names=["margin"])
        self.stream.log(ep.DSS_MARGIN, margin_style, static=True)

    # -- the Sink protocol ---------------------------------------------------------------------
    def add(self, block: ResultBlock) -> None:
        if self.frames == 0 and len(block):  # the drive's start: its first frame, not a declared time
            self.stream.send_recording_start_time_nanos(int(block.observations.t_ns[0]))
        if block.dss.arbiter is not None and not self._arbiter_styled:  # models with an arbiter
            self._arbiter_styled = True
            for maneuver in self.maneuvers:
                style = rr.SeriesLines(colors=[maneuver_color(maneuver)], names=[maneuver])
                self.stream.log(ep.arbiter_path(maneuver), style, static=True)
        for view in self.views:
            view.add(block)
        self.frames += len(block)
        self._pending_frames += len(block)
        if self._pending_frames >= self._flush_every:
            self.flush()

    def warn(self, t_ns: int, frame: int, text: str) -> None:
        if self._events is not None:
            self._events.warn(t_ns, frame, text)

    def finish(self, evaluation: DriveEvaluation | None, summary: str | None) -> None:
        if evaluation is not None and evaluation.segments:
            self._log_mismatches(evaluation)
        if summary is not None:
            document = rr.TextDocument(summary, media_type="text/markdown")
            self.stream.log(ep.EVAL_SUMMARY, document, static=True)

    def flush(self) -> None:
        """Let every view send what it buffered (automatic every ``flush_every_frames``)."""
        for view in self.views:
            view.flush(self.stream)
        self._pending_frames = 0

    def close(self) -> None:
        self.flush()
        self.stream.flush()

    def _log_mismatches(self, evaluation: DriveEvaluation) -> None:
        """Each mismatch stretch as a TextLog entry at its start (click it to jump there) and as a
        ``truth→estimate`` lane on ``/eval/mismatch`` that ends where the stretch ends."""
        from replay.sink.columns import Rows

        text, lane = Rows(), Rows()
        for seg in evaluation.segments:
            level = "WARN" if seg.truth_in_dss else "ERROR"
            line = f"{seg.describe()}. Why: {seg.explanation}" if seg.explanation else seg.describe()
            text.add(seg.start_frame, seg.start_ns, (line, level))
            lane.add(seg.start_frame, seg.start_ns, f"{seg.truth}→{seg.estimate}")
            lane.add(seg.end_frame, seg.end_ns, "")
        self.stream.send_columns(
            ep.EVAL_MISMATCH, indexes=text.indexes(),
            columns=rr.TextLog.columns(text=[p[0] for p in text.payloads],
                                       level=[p[1] for p in text.payloads]),
        )
        self.stream.send_columns(ep.EVAL_MISMATCH, indexes=lane.indexes(),
                                 columns=rr.StateChange.columns(state=lane.payloads))

    def warnings(self, path: object) -> list[str]:
        """What the views could not show (unsupported images ...), one line each."""
        lines: list[str] = []
        for view in self.views:
            if isinstance(view, CameraView):
                lines += view.warnings(path)
        return lines
