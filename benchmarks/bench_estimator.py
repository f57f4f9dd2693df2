"""Benchmark of the online estimator: frames/s per frame and in blocks, and the speed-up over eq. 1.

    python benchmarks/bench_estimator.py [--models models.npz] [--frames 1900] [--literal-samples 24]

Steady state of the DSS (emissions + forward recursions + DSS), three ways in the same run:
``Dss.step`` frame by frame (numpy; the baseline), ``Dss.step_block`` with the numpy reference of
the recursions (``compiled=False``), and ``Dss.step_block`` with the compiled kernels (the
pipeline's path), on blocks of ``--block`` frames; the ratios are against the first.

With ``--models`` the shipped/trained models are used; otherwise eight synthetic metastates of the
default training shape (Straight 3 states, others 4, 2 mixtures, diagonal) over ``--features``
features. Observations are sampled from the models themselves (a sequence of maneuvers).

Eq. 1 done literally = at every frame t, hmmlearn ``score`` of the whole prefix o_1..o_t for every
metastate. Its cost grows linearly with t, so we time it at ``--literal-samples`` evenly spaced
frames and extrapolate to all T frames (the mean over evenly spaced t estimates the mean cost per
frame); the output says so. Everything runs in one process on one core (BLAS threads pinned to 1).
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from estimator.dss import Dss  # noqa: E402
from estimator.fsm import MetastateFsm  # noqa: E402
from estimator.models import MetastateModels, MetastateParams  # noqa: E402
from estimator.vocabulary import MANEUVERS  # noqa: E402


def synthetic_models(n_features: int, seed: int) -> MetastateModels:
    rng = np.random.default_rng(seed)
    params = {}
    for maneuver in MANEUVERS:
        n = 3 if maneuver == "Straight" else 4
        trans = np.zeros((n, n))
        for i in range(n - 1):
            trans[i, i], trans[i, i + 1] = 0.9, 0.1
        trans[-1, -1] = 1.0
        start = np.full(n, 0.3 / (n - 1))
        start[0] = 0.7
        centre = rng.normal(size=n_features)
        params[maneuver] = MetastateParams(
            start, trans, np.full((n, 2), 0.5), centre + 0.5 * rng.normal(size=(n, 2, n_features)),
            rng.uniform(0.3, 1.0, size=(n, 2, n_features)))
    names = tuple(f"f{i}" for i in range(n_features))
    return MetastateModels(params, names, ("1",) * n_features, np.zeros(n_features), np.ones(n_features),
                           fsm=MetastateFsm.uniform(MANEUVERS, 50.0))


def sample_drive(models: MetastateModels, frames: int, seed: int) -> np.ndarray:
    """Raw observations: 100-frame stretches of each maneuver in turn."""
    out: list[np.ndarray] = []
    i = 0
    while sum(o.shape[0] for o in out) < frames:
        maneuver = models.maneuvers[i % len(models.maneuvers)]
        z = models.to_hmm(maneuver).sample(100, random_state=seed + i)[0]
        out.append(z * models.feature_std + models.feature_mean)
        i += 1
    return np.concatenate(out)[:frames]


def online_rate(models: MetastateModels, x: np.ndarray, mode: str, window: int | None, repeats: int,
                block: int | None = None, compiled: bool = True, use_arbiter: bool = True) -> float:
    """Frames/s, best of *repeats* runs (the machine is shared: the best run is the least disturbed).

    *block* None: ``Dss.step`` frame by frame; else ``Dss.step_block`` on blocks of that size.
    """
    best = np.inf
    for _ in range(repeats):
        dss = Dss(models, mode=mode, window_frames=window, use_arbiter=use_arbiter)  # type: ignore[arg-type]
        start = time.process_time()  # this process's CPU: other jobs on the machine do not count
        if block is None:
            for row in x:
                dss.step(row)
        else:
            for i in range(0, len(x), block):
                dss.step_block(x[i:i + block], compiled=compiled)
        best = min(best, time.process_time() - start)
    return len(x) / best


def literal_seconds(models: MetastateModels, x: np.ndarray, samples: int) -> tuple[float, float]:
    """(extrapolated total seconds for all frames, mean seconds per frame) of eq. 1 done literally."""
    hmms = [models.to_hmm(m) for m in models.maneuvers]
    z = models.normalise(x)
    frames = np.unique(np.linspace(0, len(x) - 1, samples).astype(int))
    per_frame = []
    for t in frames:
        start = time.perf_counter()
        scores = [hmm.score(z[: t + 1]) for hmm in hmms]
        per_frame.append(time.perf_counter() - start)
        int(np.argmax(scores))
    mean = float(np.mean(per_frame))
    return mean * len(x), mean


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--models", type=Path, help="a model file (default: synthetic models)")
    parser.add_argument("--features", type=int, default=20)
    parser.add_argument("--frames", type=int, default=1900)
    parser.add_argument("--window", type=int, default=30)
    parser.add_argument("--block", type=int, default=100, help="frames per block (the pipeline's default)")
    parser.add_argument("--repeats", type=int, default=15)
    parser.add_argument("--literal-samples", type=int, default=24)
    parser.add_argument("--seed", type=int, default=20261212)
    args = parser.parse_args()
    models = MetastateModels.load(args.models) if args.models else synthetic_models(args.features, args.seed)
    x = sample_drive(models, args.frames, args.seed)
    sizes = {m: models.params[m].n_states for m in models.maneuvers}
    print(f"{len(models.maneuvers)} metastates {sizes}, {models.n_features} features, T = {len(x)} frames;"
          f" load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    from estimator import accel

    rates = {}
    for mode in ("reset", "carry"):
        for window in (None, args.window):
            rates[(mode, window)] = online_rate(models, x, mode, window, args.repeats)
            label = "since reset" if window is None else f"window {window}"
            numpy_block = online_rate(models, x, mode, window, args.repeats, args.block, compiled=False)
            line = (f"{mode:5s} {label:12s}: Dss.step {rates[(mode, window)]:9.0f} frames/s; step_block "
                    f"({args.block}) numpy {numpy_block:9.0f} ({numpy_block / rates[(mode, window)]:.1f}x)")
            if accel.kernels is not None:
                compiled = online_rate(models, x, mode, window, args.repeats, args.block)
                line += f", compiled {compiled:9.0f} ({compiled / rates[(mode, window)]:.1f}x)"
                if mode == "carry" and models.arbiter is not None:  # the arbiter's cost, same run
                    plain = online_rate(models, x, mode, window, args.repeats, args.block, use_arbiter=False)
                    line += f"; without the arbiter {plain:9.0f} (the arbiter: {compiled / plain:.2f}x)"
            print(line)
    total, mean = literal_seconds(models, x, args.literal_samples)
    online = len(x) / rates[("reset", None)]
    print(f"eq. 1 literally (hmmlearn score of the whole prefix, every metastate, every frame):"
          f" {mean * 1e3:.2f} ms per frame on average, {total:.1f} s for T = {len(x)}"
          f" (timed at {args.literal_samples} evenly spaced frames, extrapolated)")
    print(f"online since-reset: {online * 1e3:.1f} ms for T = {len(x)}; speed-up {total / online:.0f}x")


if __name__ == "__main__":
    main()
