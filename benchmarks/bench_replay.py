"""End-to-end benchmark of `replay DRIVE` (issue 6): wall time against Rerun's own MCAP converter,
and peak memory, on a long synthetic drive and a shorter one of the same kind.

The drives come from ``make_hour_drive.write_drive`` (GPS 10 Hz, CAN 100 Hz on the six reference
IDs, one 10 Hz camera). For each drive, in the same run and one after the other (two cores are
shared: nothing runs in parallel),

* ``replay DRIVE -o out.rrd -q`` and
* ``rerun mcap convert DRIVE -o x.rrd``

run as child processes; their wall time is measured here and their peak resident memory is the
child's own ``ru_maxrss`` from ``os.wait4``. The short drive shows whether memory is flat in the
drive's length: a streaming replay needs about the same peak for 15 minutes as for 60.

    python benchmarks/bench_replay.py                     # 60 and 15 minutes, shipped models
    python benchmarks/bench_replay.py --minutes 10 --short-minutes 2 --models my.npz --keep
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

BENCH_DIR = Path(__file__).resolve().parent
REPO = BENCH_DIR.parent
sys.path.insert(0, str(BENCH_DIR))
sys.path.insert(0, str(REPO))

from make_hour_drive import write_drive  # noqa: E402

SHIPPED_MODELS = REPO / "estimator" / "data" / "models.npz"


@dataclass(frozen=True)
class ChildRun:
    """One command run as a child process."""

    wall_s: float
    peak_rss_mb: float
    returncode: int
    stderr_tail: str


@dataclass(frozen=True)
class DriveBench:
    """Both tools on one drive."""

    minutes: float
    drive_mb: float
    replay: ChildRun
    convert: ChildRun
    replay_rrd_mb: float
    convert_rrd_mb: float

    @property
    def ratio(self) -> float:
        return self.replay.wall_s / self.convert.wall_s if self.convert.wall_s > 0 else float("inf")


def run_child(argv: list[str], env: dict[str, str]) -> ChildRun:
    """Run *argv*; wall time and the child's own peak RSS (``ru_maxrss``, KiB on Linux)."""
    with tempfile.TemporaryFile() as stderr:
        started = time.perf_counter()
        proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=stderr, env=env, cwd=REPO)
        # wait4 reports this child's resources alone (RUSAGE_CHILDREN would be the max over all of them)
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.perf_counter() - started
        proc.returncode = os.waitstatus_to_exitcode(status)
        stderr.seek(0)
        tail = stderr.read().decode(errors="replace").strip().splitlines()[-3:]
    return ChildRun(wall, usage.ru_maxrss / 1024, proc.returncode, "\n".join(tail))


def compile_bytecode() -> None:
    """Write the project's bytecode (``__pycache__``) before anything is timed.

    An installed tool has it (pip compiles a wheel; a source checkout writes it on its first run),
    but an environment with ``PYTHONDONTWRITEBYTECODE=1`` (this machine's shell has it) never
    writes it, and each timed run would compile every module of ours again: 0.13 s of a 10-minute
    drive's 1.3 s, measured. Rerun's and the other libraries' bytecode was written by pip.
    """
    subprocess.run([sys.executable, "-m", "compileall", "-q", *(str(REPO / p) for p in PACKAGES)],
                   check=True, stdout=subprocess.DEVNULL)


#: The project's packages a replay imports.
PACKAGES = ("replay", "estimator", "geo")


def rerun_cli() -> str:
    found = shutil.which("rerun", path=str(Path(sys.executable).parent)) or shutil.which("rerun")
    if not found:
        raise SystemExit("bench_replay: the `rerun` CLI (from rerun-sdk) is not on PATH")
    return found


def bench_drive(minutes: float, work: Path, models: Path, env: dict[str, str]) -> DriveBench:
    drive = work / f"drive_{minutes:g}min.mcap"
    if not drive.exists():  # kept from an earlier run with --keep
        started = time.perf_counter()
        write_drive(drive, minutes)
        elapsed = time.perf_counter() - started
        print(f"wrote {drive.name} ({drive.stat().st_size / 1e6:.0f} MB) in {elapsed:.0f} s", file=sys.stderr)
    out = work / f"replay_{minutes:g}min.rrd"
    native = work / f"convert_{minutes:g}min.rrd"
    for stale in (out, native):
        stale.unlink(missing_ok=True)
    replay = run_child([sys.executable, "-m", "replay.cli", str(drive), "-o", str(out), "-q",
                        "--models", str(models)], env)
    if replay.returncode != 0:
        raise SystemExit(f"bench_replay: replay failed on {drive}:\n{replay.stderr_tail}")
    convert = run_child([rerun_cli(), "mcap", "convert", str(drive), "-o", str(native)], env)
    if convert.returncode != 0:
        raise SystemExit(f"bench_replay: rerun mcap convert failed on {drive}:\n{convert.stderr_tail}")
    return DriveBench(minutes, drive.stat().st_size / 1e6, replay, convert,
                      out.stat().st_size / 1e6, native.stat().st_size / 1e6)


def table(rows: list[DriveBench]) -> str:
    lines = [
        "| drive | drive MB | replay s | convert s | ratio | replay peak MB | convert peak MB | "
        "replay frames/s | replay .rrd MB | convert .rrd MB |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        fps = r.minutes * 60 * 10 / r.replay.wall_s
        lines.append(
            f"| {r.minutes:g} min | {r.drive_mb:.0f} | {r.replay.wall_s:.1f} | {r.convert.wall_s:.1f} | "
            f"{r.ratio:.2f}x | {r.replay.peak_rss_mb:.0f} | {r.convert.peak_rss_mb:.0f} | {fps:.0f} | "
            f"{r.replay_rrd_mb:.0f} | {r.convert_rrd_mb:.0f} |"
        )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--minutes", type=float, default=60.0, help="length of the long drive (default 60)")
    parser.add_argument("--short-minutes", type=float, default=15.0,
                        help="length of the second drive, for memory against length (default 15; 0 = none)")
    parser.add_argument("--models", type=Path, default=SHIPPED_MODELS, help="model file (default: shipped)")
    parser.add_argument("--work-dir", type=Path, help="where drives and outputs go (default: a temp dir)")
    parser.add_argument("--keep", action="store_true",
                        help="keep the drives and recordings (a kept drive is reused by the next run)")
    args = parser.parse_args(argv)
    if not args.models.is_file():
        parser.error(f"{args.models}: model file not found (train one with `replay train`, or --models)")
    env = {**os.environ, "RERUN_ANALYTICS": "0", "PYTHONPATH": str(REPO)}
    work = args.work_dir or Path(tempfile.mkdtemp(prefix="bench_replay_"))
    work.mkdir(parents=True, exist_ok=True)
    compile_bytecode()
    try:
        lengths = [args.minutes] + ([args.short_minutes] if args.short_minutes > 0 else [])
        rows = [bench_drive(minutes, work, args.models, env) for minutes in lengths]
    finally:
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)
    print(table(rows))
    if args.keep:
        print(f"kept in {work}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
