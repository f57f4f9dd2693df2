"""The replay loop: one drive through the extended HSS+HMM estimator, frame by frame.

Each frame goes through the same named steps (the paper's architecture, figure 2):

1. ``estimate_css``       Kalman filter: GPS + CAN -> continuous state (CSS)
2. ``classify_roadway``   map matching -> roadway condition (RCS), with the basis of the decision
3. ``external_states``    RC + ECS + TCS of this frame
4. ``reconfigure_dss``    graft and prune metastates when the external states ask for another DSS
5. ``extract_features``   the observation vector the metastate HMMs score
6. ``estimate_metastate`` forward step of every metastate, eq. 1's argmax, the predicted next one

The pipeline yields one :class:`FrameResult` per frame and keeps no history of its own, so memory
stays flat in the drive's length; sinks (Rerun, or none) and the evaluation consume the results.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np

from estimator.css import CssFilter
from estimator.dss import Dss, DssEvent, DssStep
from estimator.dss_config import DssConfiguration
from estimator.errors import ModelFileError
from estimator.features import FeatureExtractor
from estimator.models import MetastateModels
from estimator.observation import CssState, Observation
from estimator.vocabulary import RC_UNKNOWN
from geo.external import ExternalStates
from geo.osm_map import RoadMap
from geo.projection import LocalProjection
from geo.rcs import RcDecision, RcsConfig, RoadwayClassifier
from replay.align import Aligner, FrameBundle
from replay.can import CanDecoder, CanStats
from replay.labels import Labels
from replay.sources import Drive

log = logging.getLogger(__name__)

#: Finds the map for a drive once its first GPS fix is known (lat, lon) -> map or None.
MapResolver = Callable[[float, float], RoadMap | None]


@dataclass(frozen=True)
class EstimatorSettings:
    """Everything loaded once and shared by every drive of a run (replay, eval, train)."""

    decoder: CanDecoder
    models: MetastateModels
    dss_config: DssConfiguration
    mode: Literal["reset", "carry"] = "carry"
    #: Sliding window of the scored sequence in seconds; None = since the last reset (the paper).
    window_s: float | None = None
    rate_hz: float = 10.0
    rcs_config: RcsConfig = field(default_factory=RcsConfig)

    @property
    def window_frames(self) -> int | None:
        if self.window_s is None or self.window_s <= 0:
            return None
        return max(1, round(self.window_s * self.rate_hz))


@dataclass(frozen=True, slots=True)
class FrameResult:
    """What the estimator made of one frame; the sinks and the evaluation read only this."""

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


class ContinuousFront:
    """Alignment and steps 1 and 5 (CSS and features): all that `replay train` needs.

    The replay and the training share this one object, so the models are trained on exactly the
    features the estimator sees.
    """

    def __init__(
        self, decoder: CanDecoder, rate_hz: float, feature_names: tuple[str, ...] | None = None
    ) -> None:
        self.aligner = Aligner(decoder, rate_hz=rate_hz)
        self.css_filter = CssFilter()
        # the models' features, selected by name (ModelFileError for one this version cannot compute)
        self.feature_extractor = FeatureExtractor(rate_hz=rate_hz, names=feature_names)

    def estimate_css(self, obs: Observation) -> CssState:
        return self.css_filter.step(obs, self.aligner.projection)

    def extract_features(self, obs: Observation, css: CssState, road: RcDecision | None = None) -> np.ndarray:
        return self.feature_extractor.step(obs, css, road)


class DrivePipeline:
    """Runs one drive through the estimator; iterate :meth:`frames` to drive it."""

    def __init__(
        self,
        drive: Drive,
        settings: EstimatorSettings,
        *,
        road_map: RoadMap | MapResolver | None = None,
        truth: Labels | None = None,
        ecs: str | None = None,
        tcs: str | None = None,
    ) -> None:
        self.drive = drive
        self.settings = settings
        self.truth = truth
        settings.decoder.stats = CanStats()  # counted per drive (the decoder is shared by a run)
        self.front = ContinuousFront(settings.decoder, settings.rate_hz, tuple(settings.models.feature_names))
        self.aligner = self.front.aligner
        self.feature_extractor = self.front.feature_extractor
        self._check_feature_names()
        self.externals = ExternalStates.create(ecs=ecs, tcs=tcs)
        self.dss = Dss(
            settings.models,
            settings.models.fsm,
            mode=settings.mode,
            window_frames=settings.window_frames,
            # Only metastates the model file has: a user's models may lack some maneuvers.
            initial_members=tuple(
                m
                for m in settings.dss_config.members_for(
                    RC_UNKNOWN, self.externals.at(0)["ecs"], self.externals.at(0)["tcs"]
                )
                if m in settings.models.maneuvers
            ),
        )
        self._map_source = road_map
        self.road_map: RoadMap | None = road_map if isinstance(road_map, RoadMap) else None
        self._classifier: RoadwayClassifier | None = None
        self._external: dict[str, str] = {"rc": RC_UNKNOWN, **self.externals.at(0)}

    # -- the loop -------------------------------------------------------------------------------
    def frames(self) -> Iterator[FrameResult]:
        """Yield one :class:`FrameResult` per observation frame of the drive, in time order."""
        for bundle in self.aligner.frames(self.drive.records()):
            yield self.process(bundle)

    def process(self, bundle: FrameBundle) -> FrameResult:
        """The six named steps for one frame."""
        obs = bundle.observation
        css = self.estimate_css(obs)
        rc = self.classify_roadway(css)
        external = self.external_states(bundle, rc)
        events = self.reconfigure_dss(obs, external)
        features = self.extract_features(obs, css, rc)
        step = self.estimate_metastate(features)
        truth = self.truth.truth_at([obs.t_ns])[0] if self.truth is not None else None
        return FrameResult(
            bundle=bundle,
            css=css,
            feature_names=self.feature_extractor.names,
            features=features,
            rc=rc,
            external=external,
            events=tuple(events),
            dss=step,
            truth=truth,
        )

    # -- the steps ------------------------------------------------------------------------------
    def estimate_css(self, obs: Observation) -> CssState:
        return self.front.estimate_css(obs)

    def classify_roadway(self, css: CssState) -> RcDecision | None:
        classifier = self._roadway_classifier()
        if classifier is None or not css.initialised or not (math.isfinite(css.x) and math.isfinite(css.y)):
            return None
        return classifier.update(css.t_ns, css.x, css.y, css.heading)

    def external_states(self, bundle: FrameBundle, rc: RcDecision | None) -> dict[str, str]:
        for text in bundle.texts:
            self.externals.observe(text)
        now = self.externals.at(bundle.observation.t_ns)
        state = rc.state if rc is not None else (self._external["rc"] if self._classifier else RC_UNKNOWN)
        return {"rc": state, "ecs": now["ecs"], "tcs": now["tcs"]}

    def reconfigure_dss(self, obs: Observation, external: dict[str, str]) -> list[DssEvent]:
        """Graft and prune towards the DSS configuration of this frame's external states."""
        before = self._external
        self._external = external
        target = self.settings.dss_config.members_for(external["rc"], external["ecs"], external["tcs"])
        if set(target) == set(self.dss.members) and before == external:
            return []
        return self.dss.configure(target, obs.t_ns, obs.index, dict(before), dict(external))

    def extract_features(self, obs: Observation, css: CssState, road: RcDecision | None = None) -> np.ndarray:
        return self.front.extract_features(obs, css, road)

    def estimate_metastate(self, features: np.ndarray) -> DssStep:
        return self.dss.step(features)

    def data_warnings(self) -> list[str]:
        """What the drive's data lacked or held that could not be used, one line each."""
        path = self.drive.path
        stats = self.settings.decoder.stats
        lines: list[str] = []
        if stats.unknown_frames:
            ids = ", ".join(f"0x{i:X}" for i, _ in stats.unknown_ids.most_common(8))
            lines.append(f"{path}: {stats.unknown_frames} CAN frames with IDs not in the DBC skipped ({ids})")
        for signal, count in sorted(stats.out_of_range.items()):
            lines.append(f"{path}: CAN signal {signal}: {count} values outside the DBC range dropped")
        for signal, count in sorted(stats.short.items()):
            lines.append(f"{path}: CAN signal {signal}: {count} frames too short to carry it dropped")
        if self.drive.undecodable_can:
            skipped = self.drive.undecodable_can
            lines.append(f"{path}: {skipped} CAN frames could not be decoded and were skipped")
        for topic, count in sorted(self.drive.undecodable.items()):
            if count > 1:
                lines.append(f"{path}: {count} undecodable messages on {topic} skipped in all")
        missing = [name for name in self.settings.decoder.signals if stats.decoded[name] == 0]
        if self.drive.streams.get("can") and missing:
            names = ", ".join(missing)
            lines.append(f"{path}: no values of CAN signal(s) {names}; the estimator runs without them")
        return lines

    # -- helpers --------------------------------------------------------------------------------
    def _roadway_classifier(self) -> RoadwayClassifier | None:
        """Build the classifier once the drive's projection (origin = first valid fix) is known."""
        if self._classifier is not None:
            return self._classifier
        projection: LocalProjection | None = self.aligner.projection
        if projection is None or self._map_source is None:
            return None
        if self.road_map is None and callable(self._map_source):
            self.road_map = self._map_source(projection.origin_lat, projection.origin_lon)
            self._map_source = self.road_map
            if self.road_map is None:
                return None
        assert self.road_map is not None
        self._classifier = RoadwayClassifier(self.road_map, projection, self.settings.rcs_config)
        return self._classifier

    def _check_feature_names(self) -> None:
        expected = tuple(self.settings.models.feature_names)
        actual = tuple(self.feature_extractor.names)
        if expected != actual:
            raise ModelFileError(
                f"the models were trained on features {list(expected)} but this version extracts "
                f"{list(actual)}; retrain with `replay train`"
            )


def labels_beside(drive_path: Path) -> Path | None:
    """``<drive stem>.labels.csv`` next to the drive, if present (contract: ground truth)."""
    stem = drive_path.name[: -len(drive_path.suffix)] if drive_path.suffix else drive_path.name
    candidate = drive_path.with_name(f"{stem}.labels.csv")
    return candidate if candidate.is_file() else None
