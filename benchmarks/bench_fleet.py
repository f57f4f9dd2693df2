"""Benchmark of the fleet engine: throughput with 1 and 2 workers, overhead per drive, two nodes.

    python benchmarks/bench_fleet.py [--drives 24 --minutes 2] [--short 500 --short-seconds 6]
                                     [--work-dir /tmp/bench_fleet] [--rounds 3] [--skip-two-node]

Four measurements, each with its baseline in the same run:

1. **Throughput**: ``replay batch`` over ``--drives`` drives of ``--minutes`` each (GPS 10 Hz, CAN
   100 Hz on six IDs, camera 10 Hz: ``make_hour_drive.write_drive``), recordings and tables, as a
   child process: ``--workers 1`` (in-process, no Ray) against ``--workers 2`` (a local Ray
   cluster, its ~4 s start included). Drive-hours per wall-clock hour, and the ratio. Then the
   same per-drive function over the same drives with the engine already started and its workers
   warm (what a long fleet run sees): in this process against a two-worker Ray engine.
2. **Peak memory per worker**: the largest resident set of any Ray worker process during (1),
   sampled every 50 ms.
3. **Engine overhead per drive** on ``--short`` drives of ``--short-seconds`` (tables only): the
   same per-drive function over the same drives, in this process and as Ray tasks on a one-worker
   Ray cluster (started before the clock runs), ``--rounds`` times alternated; overhead = (Ray -
   in-process) / in-process per round, the median and the range, and per drive in ms.
4. **Two nodes**: a ``ray.cluster_utils.Cluster`` of two nodes on this machine (one CPU each);
   the drives' tasks report the node they ran on.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
os.environ.setdefault("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0")  # loopback only
os.environ.setdefault("RERUN_ANALYTICS", "0")

import argparse  # noqa: E402
import shutil  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import threading  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from make_hour_drive import write_drive  # noqa: E402

from replay.fleet.batch import BatchOptions, BatchShared, batch_drive, run_digest  # noqa: E402
from replay.fleet.inputs import DriveRef, expand_drives  # noqa: E402
from replay.setup import build_setup  # noqa: E402


def make_fleet(folder: Path, count: int, minutes: float) -> list[Path]:
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    template = folder / "drive_000.mcap"
    if not template.exists():
        write_drive(template, minutes)
    for i in range(count):
        path = folder / f"drive_{i:03d}.mcap"
        if not path.exists():
            shutil.copyfile(template, path)
        paths.append(path)
    return paths


class WorkerMemory:
    """Samples the resident set of every Ray worker process (``ray::`` in its command line)."""

    def __init__(self) -> None:
        import psutil

        self._psutil = psutil
        self.peak_bytes = 0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def __enter__(self) -> WorkerMemory:
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join()

    def _run(self) -> None:
        while not self._stop.wait(0.05):
            for proc in self._psutil.process_iter(["cmdline", "memory_info"]):
                cmdline = proc.info.get("cmdline") or []
                if cmdline and cmdline[0].startswith("ray::") and "Agent" not in cmdline[0]:
                    memory = proc.info.get("memory_info")
                    if memory is not None:
                        self.peak_bytes = max(self.peak_bytes, memory.rss)


def batch_wall(drives: Path, out: Path, workers: int) -> float:
    shutil.rmtree(out, ignore_errors=True)
    command = [sys.executable, "-m", "replay.cli", "batch", str(drives), "--out-dir", str(out),
               "--workers", str(workers), "-q"]
    start = time.perf_counter()
    subprocess.run(command, check=True)
    return time.perf_counter() - start


def node_and_result(ref: DriveRef, shared: BatchShared) -> tuple[str, Any]:
    import ray

    return ray.get_runtime_context().get_node_id(), batch_drive(ref, shared)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--drives", type=int, default=24)
    parser.add_argument("--minutes", type=float, default=2.0)
    parser.add_argument("--short", type=int, default=500)
    parser.add_argument("--short-seconds", type=float, default=6.0)
    parser.add_argument("--work-dir", type=Path, default=Path("/tmp/bench_fleet"))
    parser.add_argument("--rounds", type=int, default=3,
                        help="alternated in-process / Ray rounds of the overhead measurement")
    parser.add_argument("--skip-two-node", action="store_true")
    args = parser.parse_args()
    work = args.work_dir
    print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")

    # 1 + 2: throughput and worker memory
    make_fleet(work / "fleet", args.drives, args.minutes)
    hours = args.drives * args.minutes / 60
    one = batch_wall(work / "fleet", work / "out1", 1)
    with WorkerMemory() as memory:
        two = batch_wall(work / "fleet", work / "out2", 2)
    print(f"throughput, {args.drives} drives x {args.minutes:g} min ({hours:.2f} drive-hours), recordings + "
          f"tables: 1 worker (in-process) {one:.1f} s = {hours / one * 3600:.0f} drive-hours/hour; "
          f"2 workers (Ray, start included) {two:.1f} s = {hours / two * 3600:.0f} drive-hours/hour; "
          f"ratio {one / two:.2f}x")
    print(f"peak resident memory of a Ray worker: {memory.peak_bytes / 2**20:.0f} MiB")
    from replay.fleet.engine import RayEngine

    refs = expand_drives([work / "fleet"])
    setup = build_setup()
    options = BatchOptions(out_dir=str(work / "out_warm"), recordings=True)
    shared = BatchShared(setup, options, run_digest(setup, options))
    shutil.rmtree(work / "out_warm", ignore_errors=True)
    batch_drive(refs[0], shared)  # this process warm, as a worker keeps its caches
    start = time.perf_counter()
    for ref in refs:
        batch_drive(ref, shared)
    warm_one = time.perf_counter() - start
    shutil.rmtree(work / "out_warm", ignore_errors=True)
    engine = RayEngine(workers=2)
    list(engine.map(batch_drive, refs[:4], shared))  # both workers started and warm
    start = time.perf_counter()
    list(engine.map(batch_drive, refs, shared))
    warm_two = time.perf_counter() - start
    engine.close()
    print(f"throughput, engine started and warm: in-process {warm_one:.1f} s = "
          f"{hours / warm_one * 3600:.0f} drive-hours/hour; 2 Ray workers {warm_two:.1f} s = "
          f"{hours / warm_two * 3600:.0f} drive-hours/hour; ratio {warm_one / warm_two:.2f}x")

    # 3: overhead per drive
    import ray

    make_fleet(work / "short", args.short, args.short_seconds / 60)
    refs = expand_drives([work / "short"])
    setup = build_setup()
    options = BatchOptions(out_dir=str(work / "out_short"), recordings=False)
    shared = BatchShared(setup, options, run_digest(setup, options))
    batch_drive(refs[0], shared)  # warm the caches of this process (map, decoder), as a worker keeps them
    engine = RayEngine(workers=1)
    list(engine.map(batch_drive, refs[:1], shared))  # the worker started and warm

    def in_process() -> float:
        shutil.rmtree(work / "out_short", ignore_errors=True)
        start = time.perf_counter()
        for ref in refs:
            batch_drive(ref, shared)
        return time.perf_counter() - start

    def on_ray() -> float:
        shutil.rmtree(work / "out_short", ignore_errors=True)
        start = time.perf_counter()
        results = list(engine.map(batch_drive, refs, shared))
        assert len(results) == len(refs)
        return time.perf_counter() - start

    # Alternated rounds: the machine's load drifts by more than the overhead over a minute, so
    # each Ray round is compared with the in-process round just before it.
    rounds = [(in_process(), on_ray()) for _ in range(args.rounds)]
    engine.close()
    overheads = sorted((ray_s - local_s) / local_s for local_s, ray_s in rounds)
    median = overheads[len(overheads) // 2]
    local = sorted(local_s for local_s, _ in rounds)[len(rounds) // 2]
    print(f"engine overhead, {len(refs)} drives of {args.short_seconds:g} s (tables only), one worker, "
          f"{args.rounds} alternated rounds: in-process "
          + ", ".join(f"{a:.1f}" for a, _ in rounds) + " s; Ray " + ", ".join(f"{b:.1f}" for _, b in rounds)
          + f" s; median {median * 100:+.1f} % of the work ({median * local / len(refs) * 1e3:+.1f} ms per "
          f"drive), range {overheads[0] * 100:+.1f} .. {overheads[-1] * 100:+.1f} %")

    # 4: two nodes
    if not args.skip_two_node:
        from ray.cluster_utils import Cluster

        cluster = Cluster(initialize_head=True, head_node_args={"num_cpus": 1})
        cluster.add_node(num_cpus=1)
        cluster.wait_for_nodes()
        ray.init(address=cluster.address, include_dashboard=False, log_to_driver=False)
        engine = RayEngine(address=cluster.address)
        few = refs[:16]
        shutil.rmtree(work / "out_short", ignore_errors=True)
        nodes = [node for _, (node, _) in engine.map(node_and_result, few, shared)]
        engine.close()
        ray.shutdown()
        cluster.shutdown()
        counts = {n[:8]: nodes.count(n) for n in set(nodes)}
        print(f"two-node cluster ({len(ray_nodes := set(nodes))} nodes used): drives per node {counts}")
        assert len(ray_nodes) == 2, "the drives should run on both nodes"


if __name__ == "__main__":
    main()
