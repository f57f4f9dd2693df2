"""Start-up of `replay DRIVE`: time from process start to the first frame, and where it goes.

    python benchmarks/bench_startup.py [DRIVE] [--runs 5]

Runs ``replay DRIVE -o tmp.rrd -v`` as a child process ``--runs`` times and reads the debug line
``first frame after S s (since the process started)`` (replay/run.py: /proc/self/stat against
/proc/uptime), reporting the best and the median run; then the ten modules that cost most to
import (``python -X importtime``, cumulative microseconds), which is where the rest goes.
"""

from __future__ import annotations

import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "benchmarks"))

from bench_replay import compile_bytecode  # noqa: E402  (the bytecode an installed tool has)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("drive", nargs="?", type=Path, default=REPO / "recordings" / "short_city.mcap")
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args()
    env = {**os.environ, "RERUN_ANALYTICS": "0"}
    compile_bytecode()
    times = []
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(args.runs):
            command = [sys.executable, "-m", "replay.cli", str(args.drive), "-o", f"{tmp}/x.rrd", "-v"]
            run = subprocess.run(command, capture_output=True, text=True, env=env, check=True)
            found = re.search(r"first frame after ([0-9.]+) s", run.stderr)
            assert found, run.stderr[-500:]
            times.append(float(found.group(1)))
    print(f"{args.drive.name}: first frame after {min(times):.2f} s (best of {args.runs}), median "
          f"{statistics.median(times):.2f} s; load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} "
          "cores")
    trace = subprocess.run([sys.executable, "-X", "importtime", "-c", "import replay.run, replay.cli"],
                           capture_output=True, text=True, env=env, check=True).stderr
    rows = []
    for line in trace.splitlines():
        parts = line.split("|")
        if len(parts) == 3 and parts[1].strip().isdigit():
            rows.append((int(parts[1]), parts[2].rstrip()))
    top_level = [(us, name) for us, name in rows if not name.startswith("  ")]
    print("imports, cumulative (top-level modules of `import replay.run`):")
    for us, name in sorted(top_level, reverse=True)[:10]:
        print(f"  {us / 1e3:7.1f} ms  {name.strip()}")


if __name__ == "__main__":
    main()
