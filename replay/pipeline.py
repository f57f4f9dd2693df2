"""The replay loop: one drive through the extended HSS+HMM estimator, a block of frames at a time.

Each block of frames (``[align] block_frames``, 10 s by default) flows forward through named
stages, each taking the previous stage's block and returning its own (the paper's figure 2):

1. ``align``              records -> observation frames at a fixed rate (:mod:`replay.align`)
2. ``locate``             the drive's geographic context, created once: projection, map, classifier
3. ``estimate_css``       Kalman filter: GPS + CAN -> continuous state (CSS)
4. ``classify_roadway``   map matching -> roadway condition (RC), with the basis of each decision
5. ``external_states``    RC + ECS + TCS of every frame
6. ``extract_features``   the observation vectors the metastate HMMs score
7. ``estimate_metastate`` graft/prune where the external states ask for another DSS, the forward
                          step of every metastate, eq. 1's argmax, the predicted next metastate
8. ``label``              the ground truth of each frame, when there is one
9. ``explain``            (optional) each feature's part of every metastate's scored
                          log-likelihood (:mod:`estimator.attribution`): why one beat another

Sequential parts (the Kalman step, RC hysteresis, graft/prune, the recursions) stay exact and
causal inside the block; the estimate does not depend on the block size (tests pin sizes 1, 7 and
600 to each other). Context such as the projection and the map is a value created once and passed
on; every stage keeps its own statistics and warnings (:meth:`DrivePipeline.warnings`). The
pipeline keeps no history, so memory stays flat in the drive's length.

Steps 1-7 are :meth:`DrivePipeline.estimate` (an :class:`EstimatedBlock`), steps 8-9 its
``_finish``; with ``ahead=True`` the first run in a forked child process (:mod:`replay.ahead`) and
the second here, each on its own core, with the same results.
"""

from __future__ import annotations

import logging
from collections.abc import Generator, Iterator, Mapping
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from estimator.attribution import AttributionBank, AttributionFrames
from estimator.css import CssConfig, CssFilter
from estimator.dss import Dss, DssBlock, DssEvent, DssStep
from estimator.features import MAP_FEATURES, FeatureExtractor
from estimator.observation import CssBlock, CssState, Observation, ObservationBlock
from estimator.vocabulary import RC_UNKNOWN
from geo.external import ExternalStates
from geo.osm_map import RoadMap
from geo.projection import LocalProjection
from geo.rcs import RcDecision, RcsConfig, RoadBlock, RoadwayClassifier
from replay.ahead import Ahead
from replay.align import AlignedBlock, Aligner, AlignStats, FrameBundle
from replay.can import CanDecoder, CanStats
from replay.labels import Labels
from replay.records import Gap
from replay.settings import Settings
from replay.setup import EstimatorSetup, MapResolver
from replay.sources import Drive, open_drive

log = logging.getLogger(__name__)

#: Margin (degrees) around a map's bounds within which the drive's first fix counts as covered.
MAP_MARGIN_DEG = 0.002


# ---- the blocks the stages hand on ---------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class GeoContext:
    """The drive's place on the earth, created once its first valid fix is known."""

    projection: LocalProjection
    road_map: RoadMap | None
    classifier: RoadwayClassifier | None


@dataclass(frozen=True, slots=True, eq=False)
class ExternalBlock:
    """RC, ECS and TCS of each frame of a block."""

    rc: list[str]
    ecs: list[str]
    tcs: list[str]

    def at(self, i: int) -> dict[str, str]:
        return {"rc": self.rc[i], "ecs": self.ecs[i], "tcs": self.tcs[i]}


@dataclass(frozen=True, slots=True, eq=False)
class DssFrames:
    """The DSS's output for each frame of a block; columns of the arrays in ``maneuvers`` order.

    ``loglik``/``posterior`` hold NaN where a maneuver is not a DSS member at that frame.
    """

    maneuvers: tuple[str, ...]
    members: list[tuple[str, ...]]
    estimate: list[str]
    predicted_next: list[str | None]
    loglik: np.ndarray  # (n, K)
    posterior: np.ndarray  # (n, K)
    scored: np.ndarray  # (n,) bool: False where a non-finite feature held the frame unscored
    #: (n, K) length of each metastate's scored sequence (1 where it starts afresh)
    frames_scored: np.ndarray | None = None
    #: (n, K) the arbiter's probability of each member, normalised over the members (NaN for
    #: non-members; None without an arbiter)
    arbiter: np.ndarray | None = None
    #: (n, D) the arbiter's inputs (NaN on a held frame; None without an arbiter)
    arbiter_inputs: np.ndarray | None = None

    @property
    def arbitrated(self) -> bool:
        """The estimate is the arbiter's choice (estimator/arbiter.py), not the posterior's argmax."""
        return self.arbiter is not None

    def step(self, i: int) -> DssStep:
        members = self.members[i]
        column = {m: k for k, m in enumerate(self.maneuvers)}
        return DssStep(
            members,
            {m: float(self.loglik[i, column[m]]) for m in members},
            self.estimate[i],
            self.predicted_next[i],
            {m: float(self.posterior[i, column[m]]) for m in members},
        )


@dataclass(frozen=True, slots=True, eq=False)
class ResultBlock:
    """What the estimator made of one block of frames; the sinks, tables and evaluation read this."""

    aligned: AlignedBlock
    context: GeoContext | None
    css: CssBlock
    road: RoadBlock | None  # the classifier's decisions (None without a map)
    external: ExternalBlock
    feature_names: tuple[str, ...]
    features: np.ndarray  # (n, F) the models' features
    dss: DssFrames
    events: tuple[DssEvent, ...]  # grafts, prunes and resets, in order, with their frames
    truth: list[str] | None
    #: step 9, when the pipeline explains: each metastate's scored log-likelihood in parts
    explain: AttributionFrames | None = None

    def __len__(self) -> int:
        return len(self.aligned)

    @property
    def observations(self) -> ObservationBlock:
        return self.aligned.observations

    @property
    def gap(self) -> Gap | None:
        return self.aligned.gap

    def results(self) -> Iterator[FrameResult]:
        """The block frame by frame (the per-frame view tests and notebooks use)."""
        by_frame: dict[int, list[DssEvent]] = {}
        for event in self.events:
            by_frame.setdefault(event.frame, []).append(event)
        for i, bundle in enumerate(self.aligned.bundles()):
            yield FrameResult(
                bundle=bundle,
                css=self.css.frame(i),
                feature_names=self.feature_names,
                features=self.features[i],
                rc=self.road.decision(i) if self.road is not None else None,
                external=self.external.at(i),
                events=tuple(by_frame.get(bundle.observation.index, ())),
                dss=self.dss.step(i),
                truth=self.truth[i] if self.truth is not None else None,
            )


@dataclass(frozen=True, slots=True)
class FrameResult:
    """One frame of a :class:`ResultBlock`."""

    bundle: FrameBundle
    css: CssState
    feature_names: tuple[str, ...]
    features: np.ndarray
    rc: RcDecision | None
    external: Mapping[str, str]  # {"rc": ..., "ecs": ..., "tcs": ...}
    events: tuple[DssEvent, ...]
    dss: DssStep
    truth: str | None

    @property
    def observation(self) -> Observation:
        return self.bundle.observation

    @property
    def frame(self) -> int:
        return self.bundle.observation.index

    @property
    def t_ns(self) -> int:
        return self.bundle.observation.t_ns


# ---- the stages ------------------------------------------------------------------------------------


class LocateStage:
    """The drive's :class:`GeoContext`, made once, when the aligner has seen the first valid fix.

    With ``--map`` the map is checked against that fix: a map that does not cover the drive is
    not used (a warning says so); without it, the resolver looks for a map beside the drive.
    """

    def __init__(self, road_map: RoadMap | MapResolver | None, rcs: RcsConfig, path: str | Path,
                 map_features: tuple[str, ...] = ()) -> None:
        self._source = road_map
        self._rcs = rcs
        self._path = path
        self._map_features = map_features  # the models' map-relative features, if any
        self.context: GeoContext | None = None
        self.warnings: list[str] = []

    def run(self, projection: LocalProjection | None) -> GeoContext | None:
        if self.context is not None or projection is None:
            return self.context
        lat, lon = projection.origin_lat, projection.origin_lon
        road_map: RoadMap | None = None
        if isinstance(self._source, RoadMap):
            if self._source.bounds.contains(lat, lon, margin_deg=MAP_MARGIN_DEG):
                road_map = self._source
            else:
                self.warnings.append(
                    f"{self._path}: the map {self._source.path} does not cover the drive's first fix "
                    f"({lat:.5f}, {lon:.5f}): running without a map (every metastate in the DSS)"
                    + self._models_need_a_map()
                )
        elif self._source is not None:
            road_map = self._source(lat, lon, self.warnings.append)
            if road_map is None:
                self.warnings.append(
                    f"{self._path}: no map beside the drive contains its first fix ({lat:.5f}, {lon:.5f}): "
                    "running without a map (every metastate in the DSS)" + self._models_need_a_map()
                )
        classifier = None
        if road_map is not None:
            classifier = RoadwayClassifier(road_map, projection, self._rcs)
        self.context = GeoContext(projection, road_map, classifier)
        return self.context

    def _models_need_a_map(self) -> str:
        """The rest of a no-map warning when the models use map features: measured, models
        trained with a map lose most of their accuracy without one (docs/ESTIMATOR.md, fifth
        round: the shipped ones 0.77 frame accuracy, 0.40 macro F1)."""
        if not self._map_features:
            return ""
        return (f"; the models use map features ({', '.join(self._map_features[:3])}, ...) and were "
                "trained with a map: without one they see values never seen in training and lose much "
                "of their accuracy (for such drives train models without map features)")


class CssStage:
    """Step 3: the Kalman filter over each block (a new filter after a gap)."""

    def __init__(self, config: CssConfig) -> None:
        self._config = config
        self.filter = CssFilter(config)

    def restart(self) -> None:
        self.filter = CssFilter(self._config)

    def run(self, block: ObservationBlock, context: GeoContext | None) -> CssBlock:
        return self.filter.run_block(block, context.projection if context is not None else None)


class RoadStage:
    """Step 4: the RC decision of each frame that has a filtered position (the classifier keeps its
    state through the others), vectorised over the block (``RoadwayClassifier.update_many``)."""

    def run(self, css: CssBlock, context: GeoContext | None) -> RoadBlock | None:
        if context is None or context.classifier is None:
            return None
        usable = css.initialised & np.isfinite(css.x) & np.isfinite(css.y)
        x = np.where(usable, css.x, np.nan)  # NaN: no position, no update
        y = np.where(usable, css.y, np.nan)
        return context.classifier.update_many(css.t_ns, x, y, css.heading)


class ExternalStage:
    """Step 5: RC (from step 4, held while a frame has no decision), ECS and TCS of every frame."""

    def __init__(self, ecs: str | None, tcs: str | None) -> None:
        self.states = ExternalStates.create(ecs=ecs, tcs=tcs)
        self._rc = RC_UNKNOWN
        self._found: list[str] | None = None

    def run(self, block: AlignedBlock, road: RoadBlock | None) -> ExternalBlock:
        rcs, ecs, tcs = [], [], []
        t_ns = block.observations.t_ns.tolist()
        updated = road.updated.tolist() if road is not None else None
        states = road.state.tolist() if road is not None else None
        for i, texts in enumerate(block.texts):
            for text in texts:
                self.states.observe(text)
            now = self.states.at(t_ns[i])
            if updated is None or states is None:
                self._rc = RC_UNKNOWN
            elif updated[i]:
                self._rc = str(states[i])
            rcs.append(self._rc)
            ecs.append(now["ecs"])
            tcs.append(now["tcs"])
        return ExternalBlock(rcs, ecs, tcs)

    @property
    def warnings(self) -> list[str]:
        return self._found if self._found is not None else self.states.warnings

    def adopt_warnings(self, lines: list[str]) -> None:
        """What another process's stage found in this drive (:mod:`replay.ahead`)."""
        self._found = list(lines)


class FeatureStage:
    """Step 6: the feature vectors, in the order and subset the models were trained on (*wanted*;
    None: every feature this version computes, as training wants them). A model naming a feature
    this version cannot compute is a ModelFileError."""

    def __init__(self, rate_hz: float, wanted: tuple[str, ...] | None = None) -> None:
        self.extractor = FeatureExtractor(rate_hz=rate_hz, names=wanted)
        self.names = self.extractor.names
        self.units = self.extractor.units

    def restart(self) -> None:
        self.extractor.reset()

    def run(self, block: ObservationBlock, css: CssBlock, road: RoadBlock | None) -> np.ndarray:
        return self.extractor.extract_block(block, css, road)


class DssStage:
    """Step 7: graft and prune at the frames where the external states change, then score."""

    def __init__(self, setup: EstimatorSetup, external: ExternalStates) -> None:
        self.setup = setup
        dss = setup.settings.dss
        start = {"rc": RC_UNKNOWN, **external.at(0)}
        models = setup.models
        self.dss = Dss(
            models,
            models.fsm,
            mode=dss.mode,
            window_frames=setup.window_frames,
            # Only metastates the model file has: a user's models may lack some maneuvers.
            initial_members=tuple(
                m for m in setup.dss_config.members_for(start["rc"], start["ecs"], start["tcs"])
                if m in models.maneuvers
            ),
            rescore_frames=dss.rescore_frames,
            use_arbiter=dss.arbiter,
            **dss.carry_options(),
        )
        self._external = start
        self._maneuvers = models.maneuvers

    def restart(self, t_ns: int, frame: int, gap: Gap) -> DssEvent:
        """After a gap in the data: every recursion starts afresh (the estimate of the gap's end)."""
        self.dss.reset()
        return DssEvent(t_ns, frame, "reset", self.dss.estimate, dict(self._external), dict(self._external),
                        len(self.dss.members), len(self.dss.members),
                        f"no data for {(gap.end_ns - gap.start_ns) / 1e9:.1f} s: history reset")

    def run(self, block: ObservationBlock, features: np.ndarray, external: ExternalBlock,
            events: list[DssEvent]) -> DssFrames:
        n = len(block)
        t_ns, index = block.t_ns.tolist(), block.index.tolist()
        k = len(self._maneuvers)
        column = {m: i for i, m in enumerate(self._maneuvers)}
        loglik = np.full((n, k), np.nan)
        posterior = np.full((n, k), np.nan)
        arbiter = np.full((n, k), np.nan) if self.dss.arbiter is not None else None
        inputs = np.full((n, self.dss.arbiter.n_inputs), np.nan) if self.dss.arbiter is not None else None
        members: list[tuple[str, ...]] = []
        estimate: list[str] = []
        predicted: list[str | None] = []
        scored = np.ones(n, dtype=bool)
        frames_scored = np.zeros((n, k), dtype=np.int64)
        start = 0
        while start < n:
            now = external.at(start)
            if now != self._external:
                events.extend(self._reconfigure(now, t_ns[start], index[start]))
            end = start + 1
            while end < n and external.rc[end] == now["rc"] and external.ecs[end] == now["ecs"] \
                    and external.tcs[end] == now["tcs"]:
                end += 1
            run: DssBlock = self.dss.step_block(features[start:end])
            cols = np.array([column[m] for m in run.members], dtype=np.intp)
            loglik[start:end, cols] = run.loglik
            posterior[start:end, cols] = run.posterior
            if arbiter is not None and run.arbiter is not None:
                arbiter[start:end, cols] = run.arbiter
            if inputs is not None and run.arbiter_inputs is not None:
                inputs[start:end] = run.arbiter_inputs
            members.extend([run.members] * (end - start))
            estimate.extend(run.estimate)
            predicted.extend(run.predicted_next)
            scored[start:end] = run.scored
            if run.frames_scored is not None:
                frames_scored[start:end] = run.frames_scored
            start = end
        return DssFrames(self._maneuvers, members, estimate, predicted, loglik, posterior, scored,
                         frames_scored, arbiter=arbiter, arbiter_inputs=inputs)

    def _reconfigure(self, external: dict[str, str], t_ns: int, frame: int) -> list[DssEvent]:
        """Graft and prune towards the DSS configuration of these external states."""
        before = self._external
        self._external = external
        target = self.setup.dss_config.members_for(external["rc"], external["ecs"], external["tcs"])
        if set(target) == set(self.dss.members):
            return []
        return self.dss.configure(target, t_ns, frame, dict(before), dict(external))


class ExplainStage:
    """Step 9: every metastate's scored log-likelihood split into per-feature parts, over the same
    scored sequences as the DSS's forward bank (it follows ``DssFrames.frames_scored``)."""

    def __init__(self, setup: EstimatorSetup) -> None:
        self.bank = AttributionBank(setup.models, setup.window_frames)

    def run(self, features: np.ndarray, dss: DssFrames) -> AttributionFrames:
        assert dss.frames_scored is not None
        return self.bank.run(features, dss.frames_scored == 1, dss.scored)


# ---- the pipeline ----------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True, eq=False)
class FrontBlock:
    """Steps 1-6 of one block: everything but the DSS (what ``replay train`` needs)."""

    aligned: AlignedBlock
    context: GeoContext | None
    css: CssBlock
    road: RoadBlock | None
    external: ExternalBlock
    features: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class EstimatedBlock:
    """Steps 1-7 of one block: the continuous front and the DSS (what the child process sends)."""

    front: FrontBlock
    dss: DssFrames
    events: tuple[DssEvent, ...]  # grafts, prunes and resets, in order, with their frames

    def without_context(self) -> EstimatedBlock:
        """The block without the drive's context (sent once, not with every block)."""
        aligned = replace(self.front.aligned, projection=None)
        return replace(self, front=replace(self.front, aligned=aligned, context=None))

    def with_context(self, context: GeoContext | None) -> EstimatedBlock:
        """:meth:`without_context` undone (the projection is the context's from the first fix on)."""
        projection = context.projection if context is not None else None
        aligned = replace(self.front.aligned, projection=projection)
        return replace(self, front=replace(self.front, aligned=aligned, context=context))


@dataclass(frozen=True, slots=True)
class FrontFound:
    """What steps 1-7 found in a drive, for the process that did not run them."""

    drive: dict[str, object]  #: Drive.reading_state()
    aligner: tuple[AlignStats, CanStats, LocalProjection | None]  #: Aligner.reading_state()
    locate_warnings: list[str]
    external_warnings: list[str]


class ContinuousFront:
    """Steps 1-6: alignment, location, CSS, RC, external states and features.

    The replay and the training share this one object, so the models are trained on exactly the
    features the estimator sees.
    """

    def __init__(
        self,
        decoder: CanDecoder,
        settings: Settings,
        *,
        path: str | Path = "",
        road_map: RoadMap | MapResolver | None = None,
        ecs: str | None = None,
        tcs: str | None = None,
        feature_names: tuple[str, ...] | None = None,
        block_frames: int | None = None,
    ) -> None:
        self.path = path
        align = settings.align
        self.aligner = Aligner(decoder, align.rate_hz, block_frames or align.block_frames)
        self.features = FeatureStage(align.rate_hz, feature_names)
        map_features = tuple(n for n in self.features.names if n in MAP_FEATURES)
        self.locate = LocateStage(road_map, settings.rcs, path, map_features)
        self.css = CssStage(settings.css)
        self.road = RoadStage()
        self.external = ExternalStage(ecs, tcs)

    @property
    def context(self) -> GeoContext | None:
        return self.locate.context

    def blocks(self, drive: Drive) -> Iterator[FrontBlock]:
        for aligned in self.aligner.blocks(drive.records()):
            yield self.process(aligned)

    def process(self, aligned: AlignedBlock) -> FrontBlock:
        """Steps 2-6 for one aligned block."""
        obs = aligned.observations
        if aligned.gap is not None:
            self.restart()
        context = self.locate.run(aligned.projection)
        css = self.css.run(obs, context)
        road = self.road.run(css, context)
        external = self.external.run(aligned, road)
        features = self.features.run(obs, css, road)
        return FrontBlock(aligned, context, css, road, external, features)

    def restart(self) -> None:
        """A new segment after a gap: the filters start again."""
        self.css.restart()
        self.features.restart()
        context = self.locate.context
        if context is not None and context.classifier is not None:
            context.classifier.reset()

    def warnings(self) -> list[str]:
        lines = [*self.locate.warnings, *self.aligner.warnings(self.path), *self.external.warnings]
        return list(dict.fromkeys(lines))


class DrivePipeline:
    """Runs one drive through the estimator; iterate :meth:`blocks` (or :meth:`frames`) to drive it."""

    def __init__(
        self,
        drive: Drive,
        setup: EstimatorSetup,
        *,
        road_map: RoadMap | MapResolver | None = None,
        truth: Labels | None = None,
        ecs: str | None = None,
        tcs: str | None = None,
        block_frames: int | None = None,
        decoder: CanDecoder | None = None,
        explain: bool = False,
        ahead: bool = False,
    ) -> None:
        """*ahead*: steps 1-7 run in a child process, started now (:mod:`replay.ahead`)."""
        self.drive = drive
        setup = setup.for_drive(road_map)  # no map at all: the shipped models without map features
        self.setup = setup
        self.truth = truth
        self.front = ContinuousFront(
            decoder or setup.decoder, setup.settings, path=drive.path, road_map=road_map, ecs=ecs, tcs=tcs,
            feature_names=tuple(setup.models.feature_names), block_frames=block_frames,
        )
        self.features = self.front.features
        self.dss = DssStage(setup, self.front.external.states)
        self.explain = ExplainStage(setup) if explain else None
        # last: the child starts from the pipeline as it is now
        self._ahead: Ahead[tuple[EstimatedBlock, GeoContext | None], FrontFound] | None = None
        if ahead:
            try:
                self._ahead = Ahead(self._estimate_in_child, path=drive.path,
                                    name=f"replay {drive.path.name}")
            except OSError as err:  # no process to spare (a process limit, no memory to fork)
                log.info("%s: steps 1-7 run in this process (no child process: %s)", drive.path, err)

    @property
    def context(self) -> GeoContext | None:
        return self.front.context

    @property
    def road_map(self) -> RoadMap | None:
        context = self.front.context
        return context.road_map if context is not None else None

    def blocks(self) -> Iterator[ResultBlock]:
        """One :class:`ResultBlock` per block of frames of the drive, in time order."""
        estimated = self._from_child(self._ahead) if self._ahead is not None else self._estimated_here()
        for block in estimated:
            yield self._finish(block)

    def close(self) -> None:
        """Stop the child process, if there is one and it has not finished."""
        if self._ahead is not None:
            self._ahead.close()

    def frames(self) -> Iterator[FrameResult]:
        """The same frame by frame."""
        for block in self.blocks():
            yield from block.results()

    def process(self, aligned: AlignedBlock) -> ResultBlock:
        """The named steps for one block: the continuous front (1-6), the DSS (7), the truth (8),
        the attribution (9, when asked for)."""
        return self._finish(self.estimate(aligned))

    def estimate(self, aligned: AlignedBlock) -> EstimatedBlock:
        """Steps 1-7 for one block: the continuous front and the DSS."""
        front = self.front.process(aligned)
        obs = aligned.observations
        events: list[DssEvent] = []
        if aligned.gap is not None:
            events.append(self.dss.restart(int(obs.t_ns[0]), int(obs.index[0]), aligned.gap))
        dss = self.dss.run(obs, front.features, front.external, events)
        return EstimatedBlock(front, dss, tuple(events))

    def _finish(self, block: EstimatedBlock) -> ResultBlock:
        """Steps 8-9: the truth and the attribution."""
        front, dss = block.front, block.dss
        obs = front.aligned.observations
        truth = self.truth.truth_at(obs.t_ns) if self.truth is not None else None
        explain = self.explain.run(front.features, dss) if self.explain is not None else None
        return ResultBlock(front.aligned, front.context, front.css, front.road, front.external,
                           self.features.names, front.features, dss, block.events, truth, explain)

    # -- steps 1-7 here, or in the child process (replay.ahead) ------------------------------
    def _estimated_here(self) -> Iterator[EstimatedBlock]:
        for aligned in self.front.aligner.blocks(self.drive.records()):
            yield self.estimate(aligned)

    def _estimate_in_child(self) -> Generator[tuple[EstimatedBlock, GeoContext | None], None, FrontFound]:
        """In the child: the drive opened again (its own files), steps 1-7 on each block. The
        context crosses once, without its classifier (it stays with the roadway stage, here)."""
        drive = self.drive
        with open_drive(drive.path, drive.overrides, timeline=drive.config) as own:
            sent: GeoContext | None = None
            for aligned in self.front.aligner.blocks(own.records()):
                block = self.estimate(aligned)
                context = block.front.context
                new = None
                if context is not None and context is not sent:
                    new, sent = GeoContext(context.projection, context.road_map, None), context
                yield block.without_context(), new
            front = self.front
            return FrontFound(own.reading_state(), front.aligner.reading_state(), list(front.locate.warnings),
                              list(front.external.warnings))

    def _from_child(self, ahead: Ahead[tuple[EstimatedBlock, GeoContext | None], FrontFound]
                    ) -> Iterator[EstimatedBlock]:
        """The child's blocks with their context again; then what it found, taken over here."""
        context: GeoContext | None = None
        items = ahead.items()
        try:
            while True:
                try:
                    block, new = next(items)
                except StopIteration as stop:
                    found: FrontFound = stop.value
                    break
                if new is not None:
                    context = new
                yield block.with_context(context)
        finally:
            items.close()  # an early stop (an error in the sink, Ctrl-C) ends the child now
        front = self.front
        self.drive.adopt_reading(found.drive)
        front.aligner.adopt_reading(found.aligner)
        front.locate.warnings[:] = found.locate_warnings
        front.external.adopt_warnings(found.external_warnings)
        front.locate.context = context

    def warnings(self) -> list[str]:
        """What the drive's data lacked or held that could not be used, one line each (no repeats)."""
        return self.front.warnings()
