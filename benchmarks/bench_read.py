"""Reading benchmark: replay's read + CAN decode + align against ``rerun mcap convert``.

Times, in the same run and on the same file,
  (a) ``rerun mcap convert DRIVE -o /tmp/bench_read.rrd`` (Rerun's own MCAP reader, in Rust), and
  (b) ``replay.iter_frames(DRIVE)`` consumed to the end (read, decode every CAN frame, align
      10 Hz frames), each in its own process so its peak RSS (``ru_maxrss``) is its own;
then reports the ratio (b)/(a) and the peak memory. With ``--flat DRIVE2`` it also reads a
second (shorter) drive: peak memory that does not grow with drive length means reading is flat.

    python benchmarks/make_hour_drive.py /tmp/hour.mcap --minutes 60
    python benchmarks/make_hour_drive.py /tmp/quarter.mcap --minutes 15
    python benchmarks/bench_read.py /tmp/hour.mcap --flat /tmp/quarter.mcap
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


def read_in_this_process(drive: Path) -> dict[str, float]:
    sys.path.insert(0, str(ROOT))
    from replay.api import iter_frames

    started = time.perf_counter()
    frames = 0
    for _ in iter_frames(drive):
        frames += 1
    seconds = time.perf_counter() - started
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    return {"seconds": seconds, "frames": frames, "peak_mb": peak_mb}


def read_in_child(drive: Path) -> dict[str, float]:
    out = subprocess.run(
        [sys.executable, __file__, "--child", str(drive)], check=True, capture_output=True, text=True
    )
    result: dict[str, float] = json.loads(out.stdout.strip().splitlines()[-1])
    return result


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


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("drive", type=Path)
    parser.add_argument("--flat", type=Path, help="a shorter drive, to check peak memory is flat")
    parser.add_argument("--rerun", default=str(Path(sys.executable).with_name("rerun")))
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        print(json.dumps(read_in_this_process(args.drive)))
        return
    size_mb = args.drive.stat().st_size / 1e6
    convert_s = rerun_convert(args.drive, args.rerun)
    replay = read_in_child(args.drive)
    print(f"drive: {args.drive} ({size_mb:.0f} MB)")
    print(f"(a) rerun mcap convert:      {convert_s:7.2f} s")
    print(
        f"(b) replay read+decode+align: {replay['seconds']:7.2f} s  ({replay['frames']:.0f} frames, "
        f"peak RSS {replay['peak_mb']:.0f} MB)"
    )
    print(f"ratio (b)/(a): {replay['seconds'] / convert_s:.2f}x  (aim: <= 3x)")
    if args.flat:
        short = read_in_child(args.flat)
        print(
            f"flatness: {args.flat} ({args.flat.stat().st_size / 1e6:.0f} MB): {short['seconds']:.2f} s, "
            f"peak RSS {short['peak_mb']:.0f} MB vs {replay['peak_mb']:.0f} MB for the longer drive"
        )


if __name__ == "__main__":
    main()
