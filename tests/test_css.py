"""The CSS Kalman filter on simulated drives (tests/kinematics.py): accuracy, dropouts, gating, wrap."""

from __future__ import annotations

import itertools
import math
import time
from dataclasses import replace

import numpy as np
import pytest
from kinematics import SimulatedDrive, city_drive, left_turn, simulate_drive, straight

from estimator.css import CssConfig, CssFilter, ctra_transition, wrap_angle
from estimator.observation import CssState, Observation

SEED = 20261212


def run(drive: SimulatedDrive, config: CssConfig | None = None) -> tuple[list[CssState], CssFilter]:
    f = CssFilter(config)
    return [f.step(obs, drive.projection) for obs in drive.observations], f


def position_error(drive: SimulatedDrive, states: list[CssState]) -> np.ndarray:
    x = np.array([s.x for s in states])
    y = np.array([s.y for s in states])
    return np.hypot(x - drive.truth.x, y - drive.truth.y)


def raw_error(drive: SimulatedDrive) -> np.ndarray:
    return np.hypot(drive.gps_xy[:, 0] - drive.truth.x, drive.gps_xy[:, 1] - drive.truth.y)


def rms(values: np.ndarray) -> float:
    return float(np.sqrt(np.nanmean(values**2)))


@pytest.fixture(scope="module")
def city() -> SimulatedDrive:
    print(f"seed {SEED}")
    return simulate_drive(city_drive(), seed=SEED, gps_sigma_m=2.0)


def test_filtered_track_halves_the_raw_gps_error(city: SimulatedDrive) -> None:
    states, f = run(city)
    init = np.array([s.initialised for s in states])
    assert init[30:].all(), "the filter should be initialised within 3 s of moving"
    filtered, raw = rms(position_error(city, states)[init]), rms(raw_error(city)[init])
    print(f"RMS position error: filtered {filtered:.2f} m, raw fixes {raw:.2f} m")
    assert filtered <= 0.5 * raw
    heading_err = np.array(
        [wrap_angle(s.heading - h) for s, h in zip(states, city.truth.heading, strict=True)]
    )
    assert math.degrees(rms(heading_err[init])) < 5.0
    assert f.stats.fixes_used + f.stats.fixes_rejected <= f.stats.fixes_seen == len(states)


def test_fix_latency_is_compensated() -> None:
    """Fixes 90 ms old at 12 m/s lag the car by about 1 m; the filter compares them with where it was."""
    drive = simulate_drive(city_drive(), seed=SEED, gps_lag_s=0.09)
    states, _ = run(drive)
    err = position_error(drive, states)[30:]
    print(f"RMS position error with 90 ms fix latency: {rms(err):.2f} m")
    assert rms(err) < 0.7


def test_lat_lon_follow_the_filtered_position(city: SimulatedDrive) -> None:
    states, _ = run(city)
    last = states[-1]
    lat, lon = city.projection.point_to_geodetic(last.x, last.y)
    assert (last.lat, last.lon) == pytest.approx((lat, lon), abs=1e-9)
    no_projection = CssFilter()
    out = [no_projection.step(obs) for obs in city.observations]
    assert math.isnan(out[-1].lat) and out[-1].x == pytest.approx(last.x)


@pytest.mark.parametrize("can", [True, False], ids=["gps+can", "gps-only"])
def test_five_seconds_without_gps(can: bool) -> None:
    lo, hi = 40.0, 45.0  # covers the braking into the stop
    drive = simulate_drive(city_drive(), seed=SEED, gps_dropouts=[(lo, hi)], can=can)
    states, f = run(drive)
    t = (drive.truth.t_ns - drive.truth.t_ns[0]) * 1e-9
    var_x = np.array([s.variances["x"] for s in states])
    gap = (t >= lo) & (t < hi)
    err = position_error(drive, states)
    assert np.all(np.isfinite(err[t > 3.0]))
    assert np.all(np.diff(var_x[gap]) > 0.0), "position variance must grow while predicting"
    before, worst = var_x[np.searchsorted(t, lo) - 1], var_x[gap].max()
    after = var_x[np.searchsorted(t, hi + 3.0)]
    print(
        f"var_x before {before:.2f}, peak {worst:.2f}, 3 s after {after:.2f} m^2;",
        f"max error in the gap {err[gap].max():.1f} m",
    )
    assert worst > 2.0 * before and after < 0.5 * worst
    sigma = np.sqrt(var_x + np.array([s.variances["y"] for s in states]))
    assert np.all(err[gap] <= 3.0 * sigma[gap] + 0.5), "the filter's variance must cover its error"
    # with CAN it dead-reckons; GPS-only, this gap hides the braking to a stop (it extrapolates)
    assert err[gap].max() < (2.0 if can else 40.0)
    assert err[t > hi + 3.0].max() < 6.0
    assert f.stats.dropouts == 1 and f.stats.longest_gps_gap_s == pytest.approx(hi - lo + 0.1, abs=0.11)


def test_a_50m_outlier_is_rejected_and_counted(city: SimulatedDrive) -> None:
    frame = 300
    spoiled = simulate_drive(city_drive(), seed=SEED, gps_outliers={frame: (50.0, 0.0)})
    clean_states, clean = run(city)
    states, f = run(spoiled)
    assert states[frame].gps_rejected and not states[frame].gps_used
    assert f.stats.fixes_rejected == clean.stats.fixes_rejected + 1
    assert position_error(spoiled, states)[frame] < 3.0
    assert np.allclose(
        position_error(spoiled, states)[frame + 1 :],
        position_error(city, clean_states)[frame + 1 :],
        atol=0.5,
    )


def test_a_long_run_of_rejections_reacquires_the_pose() -> None:
    """A permanent 80 m shift of every fix (a wrong datum): the filter re-acquires instead of locking out."""
    drive = simulate_drive(
        [straight(30.0)], seed=SEED, gps_outliers={k: (80.0, 0.0) for k in range(100, 300)}
    )
    states, f = run(drive)
    assert f.stats.resets >= 1
    shifted = np.hypot(
        np.array([s.x for s in states]) - (drive.truth.x + 80.0),
        np.array([s.y for s in states]) - drive.truth.y,
    )
    assert shifted[200:290].max() < 6.0


def test_heading_wraps_and_stays_continuous() -> None:
    # start heading 170 deg and circle twice to the left: crosses +-pi twice
    drive = simulate_drive(
        [straight(4.0), left_turn(720.0, radius_m=25.0), straight(3.0)], seed=SEED, initial_heading_deg=170.0
    )
    states, _ = run(drive)
    init = np.array([s.initialised for s in states])
    heading = np.array([s.heading for s in states])[init]
    assert np.all((heading > -math.pi) & (heading <= math.pi))
    steps = np.array([wrap_angle(b - a) for a, b in itertools.pairwise(heading)])
    assert np.abs(steps).max() < 0.1, "no jumps beyond one frame's turn (0.04 rad)"
    assert np.sum(np.abs(np.diff(heading)) > math.pi) >= 2, "the raw value must actually cross +-pi"
    err = np.array([wrap_angle(h - t) for h, t in zip(heading, drive.truth.heading[init], strict=True)])
    assert math.degrees(rms(err)) < 3.0
    assert rms(position_error(drive, states)[init]) <= 0.5 * rms(raw_error(drive)[init])


def test_dead_reckoning_without_gps_is_relative() -> None:
    drive = simulate_drive(city_drive(), seed=SEED, gps=False)
    states, f = run(drive)
    assert not states[0].initialised and states[20].initialised
    assert all(math.isnan(s.lat) and math.isnan(s.lon) for s in states)
    # dead reckoning starts at its first initialised frame, at (0, 0) heading 0 (east); the simulated
    # drive heads east until then, so the truth relative to that frame is a shift along x
    start = next(i for i, s in enumerate(states) if s.initialised)
    assert (states[start].x, states[start].y, states[start].heading) == (0.0, 0.0, 0.0)
    x = np.array([s.x for s in states]) + drive.truth.x[start]
    y = np.array([s.y for s in states]) + drive.truth.y[start]
    err = np.hypot(x - drive.truth.x, y - drive.truth.y)
    travelled = np.sum(np.hypot(np.diff(drive.truth.x), np.diff(drive.truth.y)))
    print(f"dead reckoning over {travelled:.0f} m: final error {err[-1]:.1f} m")
    assert err[-1] < 0.01 * travelled
    assert f.stats.fixes_seen == 0 and f.stats.can_speed_used > 0


def test_gps_arriving_after_dead_reckoning_takes_over() -> None:
    drive = simulate_drive(city_drive(), seed=SEED, gps_dropouts=[(0.0, 12.0)])
    states, f = run(drive)
    assert f.stats.resets == 1
    assert math.isnan(states[100].lat) and math.isfinite(states[-1].lat)
    assert rms(position_error(drive, states)[200:]) <= 0.5 * rms(raw_error(drive)[200:])


def test_fix_covariance_sets_the_measurement_noise() -> None:
    tight = simulate_drive([straight(20.0)], seed=SEED, gps_sigma_m=2.0, gps_covariance=True)
    loose = [
        replace(o, gps=replace(o.gps, covariance=((100.0, 0.0), (0.0, 100.0))))
        for o in tight.observations
        if o.gps
    ]
    a, b = CssFilter(), CssFilter()
    var_tight = [a.step(o).variances["x"] for o in tight.observations][-1]
    var_loose = [b.step(o).variances["x"] for o in loose][-1]
    assert var_loose > 2.0 * var_tight


def test_stale_can_is_not_fused(city: SimulatedDrive) -> None:
    stale = [replace(o, ages_s=dict.fromkeys(o.ages_s, 1.0)) for o in city.observations]
    f = CssFilter()
    for obs in stale:
        f.step(obs)
    assert f.stats.can_speed_used == 0 and f.stats.can_yaw_rate_used == 0


def test_repeated_and_backward_frames_do_not_break_the_filter(city: SimulatedDrive) -> None:
    f = CssFilter()
    obs = city.observations
    sequence: list[Observation] = [*obs[:100], obs[99], obs[50], *obs[100:200]]
    states = [f.step(o) for o in sequence]
    assert all(math.isfinite(s.x) and s.variances["x"] >= 0.0 for s in states[20:])
    older = states[101]  # obs[50] after obs[99]: not fused, the state stays where it was
    assert not older.gps_used and (older.x, older.y) == (states[100].x, states[100].y)
    plain = CssFilter()
    reference = [plain.step(o) for o in obs[:200]]
    assert states[-1].x == pytest.approx(reference[-1].x, abs=0.5)


def test_ctra_transition_matches_a_circle() -> None:
    # v = 10 m/s, w = pi/10 rad/s for 10 s: a half circle of radius v/w from (0, 0) heading east
    state = np.array([[0.0], [0.0], [0.0], [10.0], [0.0], [math.pi / 10.0]])
    for _ in range(100):
        state = ctra_transition(state, 0.1)
    radius = 10.0 / (math.pi / 10.0)
    assert state[:3, 0] == pytest.approx([0.0, 2.0 * radius, math.pi], abs=1e-6)


def test_step_is_fast(city: SimulatedDrive) -> None:
    f = CssFilter()
    start = time.perf_counter()
    for obs in city.observations:
        f.step(obs, city.projection)
    per_step_us = (time.perf_counter() - start) / len(city.observations) * 1e6
    print(f"CssFilter.step: {per_step_us:.0f} us per frame")
    assert per_step_us < 1000.0  # the target is 100 us; the bound leaves room for a loaded CI machine
