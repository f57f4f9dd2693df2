"""The block pipeline equals itself at every block size, and each vectorised stage its per-frame form.

Block sizes 1, 7 and 600 on every bundled drive: the same estimates, log-likelihoods within 1e-9,
the same grafts, prunes and resets at the same frames. Then stage by stage against the per-frame
references: the CSS filter's ``run_block`` against ``step``, the project's EKF step against
filterpy's own ``ExtendedKalmanFilter``, the forward bank's and the DSS's block steps against
their per-frame steps. Last, the segments: a gap in the data ends one and restarts the estimator.
"""

from __future__ import annotations

import functools
import math
from pathlib import Path

import numpy as np
import pytest
from conftest import T0_NS
from filterpy.kalman import ExtendedKalmanFilter

from estimator.css import CssFilter, CtraEkf, ctra_jacobian, ctra_process_noise, ctra_transition
from estimator.dss import Dss
from estimator.dss_config import DssConfiguration
from estimator.forward import ForwardBank
from estimator.models import MetastateModels
from estimator.observation import CssState
from replay.align import Aligner
from replay.can import CanDecoder
from replay.pipeline import DrivePipeline, ResultBlock
from replay.records import Gap, GpsFix, SignalSamples
from replay.settings import Settings
from replay.setup import EstimatorSetup, map_source, shipped_models_path, truth_for
from replay.sources import open_drive

RECORDINGS = Path(__file__).resolve().parents[1] / "recordings"
DRIVES = ("short_city", "short_highway", "demo_helsinki")
BLOCK_SIZES = (1, 7, 600)
MS = 1_000_000


@functools.cache
def setup() -> EstimatorSetup:
    return EstimatorSetup(CanDecoder.from_files(), MetastateModels.load(shipped_models_path()),
                          DssConfiguration.load(), Settings())


def run_blocks(stem: str, block_frames: int) -> list[ResultBlock]:
    path = RECORDINGS / f"{stem}.mcap"
    with open_drive(path) as drive:
        pipeline = DrivePipeline(drive, setup(), road_map=map_source(None, path),
                                 truth=truth_for(None, path), block_frames=block_frames)
        return list(pipeline.blocks())


@pytest.mark.parametrize("stem", DRIVES)
def test_every_block_size_gives_the_same_estimate(stem: str) -> None:
    runs = {size: run_blocks(stem, size) for size in BLOCK_SIZES}
    reference = runs[BLOCK_SIZES[0]]
    ref_estimate = [e for b in reference for e in b.dss.estimate]
    ref_loglik = np.vstack([b.dss.loglik for b in reference])
    ref_events = [(e.frame, e.kind, e.maneuver) for b in reference for e in b.events]
    ref_frames = np.concatenate([b.observations.index for b in reference])
    assert len(ref_estimate) > 400 and ref_events, "the drive should exercise grafts and prunes"
    for size, blocks in runs.items():
        assert max(len(b) for b in blocks) <= size
        assert np.array_equal(np.concatenate([b.observations.index for b in blocks]), ref_frames)
        assert [e for b in blocks for e in b.dss.estimate] == ref_estimate, size
        loglik = np.vstack([b.dss.loglik for b in blocks])
        assert np.array_equal(np.isnan(loglik), np.isnan(ref_loglik)), size  # same members everywhere
        np.testing.assert_allclose(loglik, ref_loglik, rtol=0, atol=1e-9, equal_nan=True)
        assert [(e.frame, e.kind, e.maneuver) for b in blocks for e in b.events] == ref_events, size
        css = np.concatenate([b.css.x for b in blocks])
        np.testing.assert_array_equal(css, np.concatenate([b.css.x for b in reference]))


def test_css_block_equals_per_frame_steps() -> None:
    path = RECORDINGS / "short_city.mcap"
    with open_drive(path) as drive:
        aligned = list(Aligner(CanDecoder.from_files(), 10.0, 37).blocks(drive.records()))
    per_frame, block = CssFilter(), CssFilter()
    states: list[CssState] = []
    for a in aligned:
        for i in range(len(a)):
            states.append(per_frame.step(a.observations.frame(i), a.projection))
    rows = [block.run_block(a.observations, a.projection, compiled=False) for a in aligned]
    got = [r.frame(i) for r in rows for i in range(len(r))]
    assert len(got) == len(states) > 400
    for g, s in zip(got, states, strict=True):
        for name in ("x", "y", "lat", "lon", "heading", "speed", "accel", "yaw_rate"):
            a, b = getattr(g, name), getattr(s, name)
            assert (math.isnan(a) and math.isnan(b)) or a == b, name
        assert g.initialised == s.initialised and g.gps_used == s.gps_used
    assert per_frame.stats == block.stats


class _FilterpyCtra(ExtendedKalmanFilter):  # type: ignore[misc]
    """The reference: filterpy's own EKF, with the CTRA transition as its state prediction."""

    def predict_x(self, u: object = 0) -> None:
        self.x = ctra_transition(self.x, self.dt)


def test_own_ekf_step_equals_filterpys(rng: np.random.Generator) -> None:
    ours, theirs = CtraEkf(), _FilterpyCtra(dim_x=6, dim_z=3)
    x0 = np.array([[0.0], [0.0], [0.3], [12.0], [0.5], [0.05]])
    ours.x, theirs.x = x0.copy(), x0.copy()
    ours.P = theirs.P = np.diag([4.0, 4.0, 0.1, 1.0, 1.0, 0.01])
    from estimator.css import CssConfig

    config = CssConfig()
    for step in range(200):
        dt = 0.1
        F = ctra_jacobian(ours.x, dt)
        Q = ctra_process_noise(float(ours.x[2, 0]), dt, config)
        ours.F, ours.Q, ours.dt = F, Q, dt
        theirs.F, theirs.Q, theirs.dt = F, Q, dt
        ours.predict()
        theirs.predict()
        H = np.zeros((3, 6))
        H[0, 0] = H[1, 1] = H[2, 3] = 1.0
        R = np.diag([4.0, 4.0, 0.04])
        truth = ours.x[[0, 1, 3], 0]
        z = (truth + rng.normal(0, [2.0, 2.0, 0.2])).reshape(3, 1)
        ours.update_linearised(z, H, H @ ours.x, R)
        theirs.update(z, lambda _x, H=H: H, lambda x, H=H: H @ x, R=R)
        np.testing.assert_allclose(ours.x, theirs.x, rtol=1e-10, atol=1e-10, err_msg=f"step {step}")
        np.testing.assert_allclose(ours.P, theirs.P, rtol=1e-10, atol=1e-12, err_msg=f"step {step}")


@pytest.mark.parametrize("window", [None, 30])
def test_forward_block_equals_per_frame(rng: np.random.Generator, window: int | None) -> None:
    models = setup().models
    x = models.feature_mean + models.feature_std * rng.normal(size=(700, models.n_features))
    per_frame, block = ForwardBank(models, window_frames=window), ForwardBank(models, window_frames=window)
    expected = np.array([per_frame.step(row).copy() for row in x])
    got = np.vstack([block.step_block(x[i:i + 64])[0] for i in range(0, len(x), 64)])
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-9)


@pytest.mark.parametrize("mode", ["reset", "carry"])
def test_dss_block_equals_per_frame(rng: np.random.Generator, mode: str) -> None:
    models = setup().models
    x = models.feature_mean + 0.6 * models.feature_std * rng.normal(size=(900, models.n_features))
    x[[50, 51, 400]] = np.nan  # held frames inside the blocks
    per_frame = Dss(models, mode=mode, window_frames=30)  # type: ignore[arg-type]
    block = Dss(models, mode=mode, window_frames=30)  # type: ignore[arg-type]
    steps = [per_frame.step(row) for row in x]
    blocks = [block.step_block(x[i:i + 7]) for i in range(0, len(x), 7)]
    assert [e for b in blocks for e in b.estimate] == [s.estimate for s in steps]
    got = np.vstack([b.loglik for b in blocks])
    np.testing.assert_allclose(got, [list(s.loglik.values()) for s in steps], rtol=0, atol=1e-9)
    post = np.vstack([b.posterior for b in blocks])
    np.testing.assert_allclose(post, [list(s.posterior.values()) for s in steps], rtol=0, atol=1e-9)


# ---- segments: a gap in the data --------------------------------------------------------------


def fix(t_ns: int, i: int) -> GpsFix:
    return GpsFix(t_ns, "/gps", 60.17 + i * 1e-5, 24.94, 0.0, 0, None)


def test_a_gap_ends_the_segment_without_synthetic_frames() -> None:
    hour = 3600 * 1_000_000_000
    first = [fix(T0_NS + k * 100 * MS, k) for k in range(50)]
    second = [fix(T0_NS + hour + k * 100 * MS, 50 + k) for k in range(30)]
    records = [*first, Gap(first[-1].t_ns, second[0].t_ns), *second]
    blocks = list(Aligner(CanDecoder.from_files(), 10.0, 16).blocks(records))
    index = np.concatenate([b.observations.index for b in blocks])
    t_ns = np.concatenate([b.observations.t_ns for b in blocks])
    assert len(index) == 50 + 30  # no frame across the hour
    assert np.array_equal(index, np.arange(80))  # the frame index continues
    assert t_ns[50] == second[0].t_ns  # the second segment's ticks start at its first record
    starts = [b for b in blocks if b.observations.segment_start]
    assert [b.observations.segment for b in starts] == [0, 1]
    assert starts[1].gap is not None and starts[0].gap is None


def test_imu_fills_the_signals_the_can_map_lacks(tmp_path: Path) -> None:
    signals = tmp_path / "speed_only.toml"
    signals.write_text('[signals.speed]\nmessage = "ENGINE_DATA"\nsignal = "XMISSION_SPEED"\nscale = 1.0\n'
                       "offset = 0.0\n")
    t = T0_NS + np.arange(20, dtype=np.int64) * 50 * MS
    imu = SignalSamples("/imu", "imu", t, {"yaw_rate": np.full(20, 3.0), "lat_accel": np.full(20, 0.5)})
    records = [imu, fix(T0_NS + 990 * MS, 0)]
    without_can_yaw = list(Aligner(CanDecoder.from_files(signals_path=signals), 10.0).frames(records))
    assert without_can_yaw[5].observation.signals["yaw_rate"] == 3.0
    assert without_can_yaw[5].observation.signals["lat_accel"] == 0.5
    aligner = Aligner(CanDecoder.from_files(), 10.0)  # the reference map has CAN yaw rate: it wins
    with_can_yaw = list(aligner.frames(records))
    assert math.isnan(with_can_yaw[5].observation.signals["yaw_rate"])
    assert aligner.stats.imu_overridden == 40


# ---- the compiled kernels against their numpy references -----------------------------------------


@pytest.mark.skipif(__import__("estimator.accel").accel.kernels is None, reason="kernels not built")
@pytest.mark.parametrize("mode, window", [("reset", None), ("reset", 30), ("carry", None), ("carry", 30)])
def test_compiled_kernels_equal_the_numpy_reference(rng: np.random.Generator, mode: str,
                                                    window: int | None) -> None:
    models = setup().models
    x = models.feature_mean + 0.6 * models.feature_std * rng.normal(size=(2500, models.n_features))
    x[100:104] *= 40.0  # frames every state explains ~1000 nats worse: the log-space fallback
    x[[7, 8, 900]] = np.nan
    reference = Dss(models, mode=mode, window_frames=window)  # type: ignore[arg-type]
    compiled = Dss(models, mode=mode, window_frames=window)  # type: ignore[arg-type]
    sizes = [1, 7, 600, 33]
    start = 0
    ref_blocks, blocks = [], []
    while start < len(x):
        size = sizes[len(blocks) % len(sizes)]
        ref_blocks.append(reference.step_block(x[start:start + size], compiled=False))
        blocks.append(compiled.step_block(x[start:start + size], compiled=True))
        if start == 1000:  # a graft and a prune in between, as the pipeline does
            for dss in (reference, compiled):
                dss.configure(("Straight", "Stop", "LeftTurn"), 0, start, {}, {})
        start += size
    assert [e for b in blocks for e in b.estimate] == [e for b in ref_blocks for e in b.estimate]
    for got, want in zip(blocks, ref_blocks, strict=True):
        np.testing.assert_allclose(got.loglik, want.loglik, rtol=1e-13, atol=1e-9)
        np.testing.assert_allclose(got.posterior, want.posterior, rtol=0, atol=1e-9)


@pytest.mark.skipif(__import__("estimator.accel").accel.kernels is None, reason="kernels not built")
@pytest.mark.parametrize("window", [None, 30])
def test_padded_states_are_inert_in_the_compiled_forward_kernel(rng: np.random.Generator,
                                                               window: int | None) -> None:
    """The shipped models have one 5-state metastate (Straight) and seven of 4, stored padded to 5.
    The kernel runs each over its own states only; run over the padded 5 as well it gives the very
    same numbers (the padded states are never entered), with the log-space fallback included."""
    from estimator import accel

    models = setup().models
    bank = ForwardBank(models, window_frames=window)
    assert sorted(set(bank._sizes.tolist())) == [4, 5]
    x = models.feature_mean + 0.6 * models.feature_std * rng.normal(size=(1500, models.n_features))
    x[100:104] *= 40.0
    logb = bank.emission_block(x)

    def run(sizes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        p, cum, mant = np.zeros_like(bank._p), np.zeros_like(bank._cum), np.ones_like(bank._mant)
        loglik, increment = np.empty((len(logb), bank._k)), np.empty((len(logb), bank._k))
        fresh = np.ones(bank._k, np.uint8)
        accel.kernels.forward_block(logb, p, cum, bank._trans3, bank._startprob, sizes, fresh, 0,
                                    bool(window), mant, loglik, increment)
        return loglik, increment

    own = run(bank._sizes)
    padded = run(np.full_like(bank._sizes, bank._n))
    assert np.array_equal(own[0], padded[0]) and np.array_equal(own[1], padded[1])
    with pytest.raises(ValueError, match="states"):
        run(np.full_like(bank._sizes, bank._n + 1))


@pytest.mark.skipif(__import__("estimator.accel").accel.css_kernel is None, reason="kernels not built")
@pytest.mark.parametrize("stem", DRIVES)
def test_compiled_css_equals_the_python_filter(stem: str) -> None:
    """The same initialisation, gating and re-acquisition frames; states equal to rounding."""
    with open_drive(RECORDINGS / f"{stem}.mcap") as drive:
        aligned = list(Aligner(CanDecoder.from_files(), 10.0, 37).blocks(drive.records()))
    reference, compiled = CssFilter(), CssFilter()
    want = [reference.run_block(a.observations, a.projection, compiled=False) for a in aligned]
    got = [compiled.run_block(a.observations, a.projection, compiled=True) for a in aligned]

    def column(blocks: list, name: str) -> np.ndarray:
        return np.concatenate([getattr(b, name) for b in blocks])

    for name in ("initialised", "gps_used", "gps_rejected"):
        assert np.array_equal(column(got, name), column(want, name)), name
    for name, tolerance in (("x", 1e-6), ("y", 1e-6), ("heading", 1e-9), ("speed", 1e-9), ("accel", 1e-8),
                            ("yaw_rate", 1e-9), ("lat", 1e-11), ("lon", 1e-11)):
        np.testing.assert_allclose(column(got, name), column(want, name), rtol=0, atol=tolerance,
                                   equal_nan=True, err_msg=name)
    np.testing.assert_allclose(column(got, "variances"), column(want, "variances"), rtol=1e-7, equal_nan=True)
    assert compiled.stats == reference.stats
    with pytest.raises(Exception, match="runs compiled"):
        compiled.run_block(aligned[0].observations, aligned[0].projection, compiled=False)


def test_a_drive_with_an_hour_gap_restarts_the_estimator(tmp_path: Path) -> None:
    """A real MCAP with an hour of silence in every stream: no frames across it, one reset after it,
    the recording's warning says so, and memory stays bounded by the frames that have data."""
    from replay.drive_writer import DriveWriter

    hour = 3600 * 1_000_000_000
    path = tmp_path / "gap.mcap"
    with DriveWriter(path) as writer:
        for part, start in enumerate((T0_NS, T0_NS + hour)):
            for k in range(100):
                lat = 60.17 + (part * 100 + k) * 2e-5
                writer.write_gps(GpsFix(start + k * 100 * MS, "", lat, 24.94, 0.0, 0, None))
    with open_drive(path) as drive:
        pipeline = DrivePipeline(drive, setup())
        blocks = list(pipeline.blocks())
        warnings = drive.warnings + pipeline.warnings()
    frames = sum(len(b) for b in blocks)
    assert 195 <= frames <= 202, frames  # two 10 s segments, not 36,000 synthetic frames
    resets = [e for b in blocks for e in b.events if e.kind == "reset"]
    assert (len(resets) == 1 and "3590" in resets[0].detail) or "3589" in resets[0].detail
    assert [b.observations.segment for b in blocks if b.observations.segment_start] == [0, 1]
    assert any("gap" in w for w in warnings), warnings


@pytest.mark.skipif(__import__("estimator.accel").accel.kernels is None, reason="kernels not built")
@pytest.mark.parametrize("window", [None, 30])
def test_compiled_attribution_equals_the_numpy_reference(rng: np.random.Generator,
                                                         window: int | None) -> None:
    """The compiled attribution (a linear posterior, log space where a double cannot hold it) gives
    the parts of the exact log-space reference, across blocks, restarts, held rows and frames every
    state explains thousands of nats worse."""
    from estimator.attribution import AttributionBank

    models = setup().models
    x = models.feature_mean + 0.7 * models.feature_std * rng.normal(size=(1500, models.n_features))
    x[50:54] *= 30.0
    x[900:910] *= 60.0
    restart = np.zeros((len(x), len(models.maneuvers)), dtype=bool)
    restart[700, 2] = restart[701, 5] = True
    scored = np.ones(len(x), dtype=bool)
    scored[[7, 8, 99, 100, 600]] = False
    reference, compiled = AttributionBank(models, window), AttributionBank(models, window)
    sizes = [100, 7, 1, 333]
    want, got = [], []
    start = 0
    while start < len(x):
        end = start + sizes[len(want) % len(sizes)]
        want.append(reference.run(x[start:end], restart[start:end], scored[start:end], compiled=False).parts)
        got.append(compiled.run(x[start:end], restart[start:end], scored[start:end], compiled=True).parts)
        start = end
    a, b = np.concatenate(want), np.concatenate(got)
    assert np.array_equal(np.isnan(a), np.isnan(b))
    np.testing.assert_allclose(b, a, rtol=1e-10, atol=1e-6)


def test_a_drive_without_any_map_gets_the_shipped_models_without_map_features(tmp_path: Path) -> None:
    """Models trained with map features lose most of their accuracy without a map (measured:
    docs/ESTIMATOR.md, fifth round), so the shipped models come with a twin trained without them:
    a drive with no map at all runs on it; a drive with a map, or a run given --models, does not."""
    import shutil

    from estimator.features import FEATURE_SET_1
    from replay.setup import build_setup

    setup = build_setup()
    assert setup.models_without_map is not None
    assert setup.models_without_map.feature_names == FEATURE_SET_1
    assert setup.models.maneuvers == setup.models_without_map.maneuvers
    assert setup.provenance is not None
    assert {"models", "models-without-map"} <= {f.role for f in setup.provenance.inputs}
    alone = tmp_path / "short_city.mcap"  # no map beside it
    shutil.copy(RECORDINGS / "short_city.mcap", alone)
    with open_drive(alone) as drive:
        pipeline = DrivePipeline(drive, setup, road_map=map_source(None, alone))
        assert pipeline.features.names == FEATURE_SET_1 and pipeline.setup.models is setup.models_without_map
        estimates = [e for block in pipeline.blocks() for e in block.dss.estimate]
    assert estimates and set(estimates) <= set(setup.models.maneuvers)
    with open_drive(RECORDINGS / "short_city.mcap") as drive:  # the map beside it in recordings/
        with_map = DrivePipeline(drive, setup, road_map=map_source(None, RECORDINGS / "short_city.mcap"))
        assert with_map.setup.models is setup.models and "on_ramp_link" in with_map.features.names
    given = build_setup(models=shipped_models_path())  # --models: that file for every drive
    assert given.models_without_map is None and given.for_drive(None) is given
