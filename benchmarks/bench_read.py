"""Reading benchmark: replay's read + CAN decode + align against ``rerun mcap convert``, and
container against container.

Times, in the same run and on the same file,
  (a) ``rerun mcap convert DRIVE -o /tmp/bench_read.rrd`` (Rerun's own MCAP reader, in Rust; bare
      MCAP files only),
  (b) ``replay.iter_frames(DRIVE)`` consumed to the end (read, decode every CAN frame, align
      10 Hz frames), and
  (c) ``Drive.records()`` alone (the reader: container, decoders, time rules),
each in its own process so its peak RSS (``ru_maxrss``) is its own; wall-clock and CPU seconds
(CPU is the steadier figure on a shared machine). ``--compare OTHER`` reads a second drive (the
same drive in another container: a ROS 1 bag, a rosbag2 directory) the same way and prints the
ratios OTHER / DRIVE. ``--flat DRIVE2`` reads a shorter drive: peak memory that does not grow with
drive length means reading is flat. ``--repeat N`` keeps the fastest of N runs of each.

    python benchmarks/make_hour_drive.py /tmp/hour.mcap --minutes 60
    python benchmarks/make_hour_drive.py /tmp/hour.bag --minutes 60 --format ros1
    python benchmarks/make_hour_drive.py /tmp/quarter.mcap --minutes 15
    python benchmarks/bench_read.py /tmp/hour.mcap --compare /tmp/hour.bag --flat /tmp/quarter.mcap
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


def read_in_this_process(drive: Path, what: str) -> dict[str, float]:
    sys.path.insert(0, str(ROOT))
    if what == "frames":
        from replay.api import iter_frames

        started, cpu = time.perf_counter(), _cpu()
        count = sum(1 for _ in iter_frames(drive))
    else:
        from replay.sources import open_drive

        started, cpu = time.perf_counter(), _cpu()
        with open_drive(drive) as opened:
            count = sum(1 for _ in opened.records())
    seconds, cpu = time.perf_counter() - started, _cpu() - cpu
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    return {"seconds": seconds, "cpu": cpu, "count": count, "peak_mb": peak_mb}


def read_in_child(drive: Path, what: str, repeat: int) -> dict[str, float]:
    best: dict[str, float] | None = None
    for _ in range(repeat):
        out = subprocess.run(
            [sys.executable, __file__, "--child", what, str(drive)],
            check=True,
            capture_output=True,
            text=True,
        )
        result: dict[str, float] = json.loads(out.stdout.strip().splitlines()[-1])
        if best is None or result["cpu"] < best["cpu"]:
            best = result
    assert best is not None
    return best


def rerun_convert(drive: Path, rerun: str) -> float:
    target = Path("/tmp/bench_read.rrd")
    target.unlink(missing_ok=True)
    env = {**os.environ, "RERUN_ANALYTICS": "0"}
    started = time.perf_counter()
    subprocess.run(
        [rerun, "mcap", "convert", str(drive), "-o", str(target)], check=True, env=env, capture_output=True
    )
    seconds = time.perf_counter() - started
    target.unlink(missing_ok=True)
    return seconds


def size_mb(drive: Path) -> float:
    files = [drive] if drive.is_file() else [p for p in drive.iterdir() if p.is_file()]
    return sum(f.stat().st_size for f in files) / 1e6


def line(label: str, result: dict[str, float], unit: str) -> str:
    return (
        f"{label}: {result['seconds']:7.2f} s wall, {result['cpu']:6.2f} s CPU  "
        f"({result['count']:.0f} {unit}, peak RSS {result['peak_mb']:.0f} MB)"
    )


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("drive", type=Path)
    parser.add_argument("--compare", type=Path, help="the same drive in another container")
    parser.add_argument("--flat", type=Path, help="a shorter drive, to check peak memory is flat")
    parser.add_argument("--repeat", type=int, default=1, help="keep the fastest of N runs")
    parser.add_argument("--rerun", default=str(Path(sys.executable).with_name("rerun")))
    parser.add_argument("--child", choices=["frames", "records"], help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        print(json.dumps(read_in_this_process(args.drive, args.child)))
        return
    print(f"drive: {args.drive} ({size_mb(args.drive):.0f} MB)")
    convert_s = None
    if args.drive.is_file() and args.drive.suffix == ".mcap":
        convert_s = rerun_convert(args.drive, args.rerun)
        print(f"(a) rerun mcap convert:        {convert_s:7.2f} s wall")
    frames = read_in_child(args.drive, "frames", args.repeat)
    records = read_in_child(args.drive, "records", args.repeat)
    print(line("(b) replay read+decode+align", frames, "frames"))
    print(line("(c) replay reader alone     ", records, "records"))
    if convert_s:
        print(f"ratio (b)/(a): {frames['seconds'] / convert_s:.2f}x wall  (aim: <= 3x)")
    if args.compare:
        print(f"compare: {args.compare} ({size_mb(args.compare):.0f} MB)")
        other_frames = read_in_child(args.compare, "frames", args.repeat)
        other_records = read_in_child(args.compare, "records", args.repeat)
        print(line("(b) replay read+decode+align", other_frames, "frames"))
        print(line("(c) replay reader alone     ", other_records, "records"))
        for label, mine, other in (("(b)", frames, other_frames), ("(c)", records, other_records)):
            cpu, wall = other["cpu"] / mine["cpu"], other["seconds"] / mine["seconds"]
            print(f"ratio {label} {args.compare.name} / {args.drive.name}: {cpu:.2f}x CPU, {wall:.2f}x wall")
    if args.flat:
        short = read_in_child(args.flat, "frames", args.repeat)
        print(
            f"flatness: {args.flat} ({size_mb(args.flat):.0f} MB): {short['seconds']:.2f} s, "
            f"peak RSS {short['peak_mb']:.0f} MB vs {frames['peak_mb']:.0f} MB for the longer drive"
        )


if __name__ == "__main__":
    main()
