"""Damage sweep: random damage to real drives, through the real CLI, and what each run recovered.

Each case takes one source drive (the bundled ``short_city`` and ``short_highway`` MCAP files, a
ROS 1 bag and a rosbag2 directory that ``replay simulate`` writes once into ``--work``, and that
rosbag2 bag rewritten with sqlite3 storage), damages
it one way, seeded (below), and runs ``replay DRIVE -o OUT --no-tiles`` in its own process. A run
must end with exit 0 and a recording that ``rerun rrd verify`` accepts, or with exit 2 and one
error line naming the file; a traceback, another exit code, a hang (``--timeout``) or a recording
that does not verify is a failure. For exit 0 the frames written are divided by the frames of the
undamaged drive: what the damage cost.

Damage (one per case): ``truncate`` (cut at a random byte), ``burst`` (1 B-4 KiB overwritten with
random bytes), ``zero`` (up to 64 KiB zeroed), ``delete`` / ``insert`` (up to 64 KiB removed or
duplicated: every later offset moves), ``flip`` (1-20 bits), ``tail`` (cut, then up to 5 KB of
garbage appended: a recorder that died and a disk that was not cleared), ``head`` (the first 1-64
bytes overwritten). A rosbag2 directory is damaged in its storage file.

``--replay`` runs another build on the same cases, seed for seed: e.g. a worktree of an earlier
commit with its own compiled kernels (built in place as below), ``--replay "env
PYTHONPATH=/tmp/old python -P -m replay.cli"`` (``-P``: the working directory must not shadow it).

    python benchmarks/damage_sweep.py --cases 160 --seed 1
    git worktree add /tmp/old 6c7ca04
    (cd /tmp/old && python -c "from setuptools import setup; setup()" -q build_ext --inplace)
    python benchmarks/damage_sweep.py --cases 160 --seed 1 --json old.json \
        --replay "env PYTHONPATH=/tmp/old python -P -m replay.cli"
"""

from __future__ import annotations

import argparse
import json
import os
import random
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
from collections import Counter, defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
KINDS = ("truncate", "burst", "zero", "delete", "insert", "flip", "tail", "head")
WROTE = re.compile(r"wrote .*?: ([0-9,]+) frames")


def damage(data: bytes, kind: str, rng: random.Random) -> bytes:
    """``data`` damaged one way (see the module docstring)."""
    b = bytearray(data)
    n = len(b)
    at = rng.randrange(n)
    if kind == "truncate":
        return bytes(b[: max(8, at)])
    if kind == "burst":
        size = rng.randint(1, 4096)
        b[at : at + size] = rng.randbytes(min(size, n - at))
        return bytes(b)
    if kind == "zero":
        size = rng.randint(1, 65536)
        b[at : at + size] = bytes(min(size, n - at))
        return bytes(b)
    if kind == "delete":
        return bytes(b[:at] + b[at + rng.randint(1, 65536) :])
    if kind == "insert":
        size = rng.randint(1, 65536)
        return bytes(b[: at + size] + b[at : at + size] + b[at + size :])
    if kind == "flip":
        for _ in range(rng.randint(1, 20)):
            b[rng.randrange(n)] ^= 1 << rng.randrange(8)
        return bytes(b)
    if kind == "tail":
        return bytes(b[:at]) + rng.randbytes(rng.randint(1, 5000))
    size = rng.randint(1, 64)  # head
    b[:size] = rng.randbytes(size)
    return bytes(b)


def sources(work: Path) -> list[Path]:
    """The drives damaged: the two bundled MCAP files, a simulated ROS 1 bag and rosbag2 bag (MCAP
    storage), and the same rosbag2 bag rewritten with sqlite3 storage."""
    out = [ROOT / "recordings" / "short_city.mcap", ROOT / "recordings" / "short_highway.mcap"]
    for fmt, seed in (("ros1", 5), ("rosbag2", 4)):
        folder = work / f"sim-{fmt}"
        if not folder.is_dir():
            command = [sys.executable, "-m", "replay.cli", "simulate", "--format", fmt, "--seed", str(seed)]
            command += ["--duration", "150", "--out-dir", str(folder)]
            subprocess.run(command, check=True, capture_output=True)
        found = sorted(p for p in folder.iterdir() if p.suffix == ".bag" or p.is_dir())
        out.append(found[0])
    out.append(as_sqlite3(out[-1], work / "sim-sqlite3"))
    return out


def as_sqlite3(bag: Path, folder: Path) -> Path:
    """``bag`` (a rosbag2 directory) rewritten with sqlite3 storage, with its labels beside it."""
    sys.path.insert(0, str(ROOT))
    from replay.drive_writer import DriveWriter
    from replay.records import CameraImage, CanBatch, GpsFix
    from replay.sources import open_drive

    target = folder / bag.name
    if target.is_dir():
        return target
    folder.mkdir(parents=True, exist_ok=True)
    labels = bag.with_name(bag.name + ".labels.csv")
    if labels.is_file():
        shutil.copy(labels, folder / labels.name)
    with open_drive(bag) as drive, DriveWriter(target, "rosbag2", storage="sqlite3") as writer:
        for record in drive.records():
            if isinstance(record, GpsFix):
                writer.write_gps(record)
            elif isinstance(record, CanBatch):
                writer.write_can_batch(
                    record.t_ns,
                    record.can_id,
                    record.data,
                    record.is_extended,
                    record.dlc,
                    record.is_rtr,
                    record.is_error,
                )
            elif isinstance(record, CameraImage):
                writer.write_image(record)
    return target


def label(source: Path) -> str:
    """A source's name in the tables: the rosbag2 bag and its sqlite3 rewrite share a file name,
    so the folder it is in (``sim-rosbag2``, ``sim-sqlite3``) names the simulated ones."""
    return source.name if source.parent.name == "recordings" else f"{source.parent.name}/{source.name}"


def place(source: Path, case_dir: Path, kind: str, rng: random.Random) -> Path:
    """A damaged copy of ``source`` (and its labels) in ``case_dir``."""
    case_dir.mkdir(parents=True)
    labels = source.with_name(source.name.removesuffix(source.suffix) + ".labels.csv")
    if labels.is_file():
        shutil.copy(labels, case_dir / labels.name)
    drive = case_dir / source.name
    if source.is_dir():
        shutil.copytree(source, drive)
        target = next(p for p in sorted(drive.iterdir()) if p.suffix in (".mcap", ".db3"))
    else:
        shutil.copy(source, drive)
        target = drive
    target.write_bytes(damage(target.read_bytes(), kind, rng))
    return drive


def run(replay: list[str], drive: Path, out: Path, timeout: float) -> dict[str, object]:
    """One replay of ``drive``: its outcome (see the module docstring)."""
    env = dict(os.environ, RERUN_ANALYTICS="0")
    started = time.perf_counter()
    try:
        done = subprocess.run(
            [*replay, str(drive), "-o", str(out), "--no-tiles"],
            capture_output=True,
            text=True,
            timeout=timeout,
            env=env,
        )
    except subprocess.TimeoutExpired:
        return {"outcome": "hang", "seconds": timeout}
    seconds = round(time.perf_counter() - started, 2)
    errors = [line for line in done.stderr.splitlines() if line.startswith("replay: error:")]
    if "Traceback" in done.stderr:
        outcome = "traceback"
    elif done.returncode == 2:
        outcome = "refused" if len(errors) == 1 and str(drive) in errors[0] else "bad error"
    elif done.returncode == 0:
        verified = subprocess.run(["rerun", "rrd", "verify", str(out)], capture_output=True, env=env)
        outcome = "recorded" if verified.returncode == 0 and out.is_file() else "bad recording"
    else:
        outcome = f"exit {done.returncode}"
    match = WROTE.search(done.stdout)
    frames = int(match.group(1).replace(",", "")) if match and outcome == "recorded" else 0
    return {
        "outcome": outcome,
        "frames": frames,
        "seconds": seconds,
        "error": errors[-1][:300] if errors else "",
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cases", type=int, default=160)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument(
        "--replay", default="", help="the command that runs replay (default: this checkout's)"
    )
    parser.add_argument("--work", type=Path, default=Path(tempfile.gettempdir()) / "damage_sweep")
    parser.add_argument("--timeout", type=float, default=120.0)
    parser.add_argument("--json", type=Path, help="every case's outcome")
    args = parser.parse_args(argv)
    replay = shlex.split(args.replay) if args.replay else [sys.executable, "-m", "replay.cli"]
    args.work.mkdir(parents=True, exist_ok=True)
    drives = sources(args.work)
    baseline = {}
    for source in drives:  # frames of each undamaged drive
        result = run(replay, source, args.work / "baseline.rrd", args.timeout)
        baseline[label(source)] = result["frames"]
    cases = []
    for i in range(args.cases):
        rng = random.Random(args.seed * 1_000_003 + i)
        source, kind = drives[i % len(drives)], KINDS[(i // len(drives)) % len(KINDS)]
        case_dir = args.work / f"case{i}"
        shutil.rmtree(case_dir, ignore_errors=True)
        drive = place(source, case_dir, kind, rng)
        result = run(replay, drive, case_dir / "out.rrd", args.timeout)
        share = result["frames"] / baseline[label(source)] if baseline[label(source)] else 0.0
        cases.append(
            {"case": i, "source": label(source), "damage": kind, **result, "recovered": round(share, 3)}
        )
        shutil.rmtree(case_dir, ignore_errors=True)
    table: dict[str, Counter[str]] = defaultdict(Counter)
    shares: dict[str, list[float]] = defaultdict(list)
    for case in cases:
        for key in (case["damage"], "all"):
            table[key][case["outcome"]] += 1
            shares[key].append(case["recovered"])
    head = ("damage", "cases", "recorded", "refused", "failed", "frames kept (mean)")
    print(f"{head[0]:10s} {head[1]:>5s} {head[2]:>8s} {head[3]:>7s} {head[4]:>6s} {head[5]:>19s}")
    for key in (*KINDS, "all"):
        counts = table[key]
        failed = sum(v for k, v in counts.items() if k not in ("recorded", "refused"))
        mean = sum(shares[key]) / len(shares[key]) if shares[key] else 0.0
        print(
            f"{key:10s} {sum(counts.values()):5d} {counts['recorded']:8d} {counts['refused']:7d} {failed:6d} "
            f"{mean:19.3f}"
        )
    for case in cases:
        if case["outcome"] not in ("recorded", "refused"):
            where = f"case {case['case']} ({case['source']}, {case['damage']})"
            print(f"FAILED {where}: {case['outcome']} {case['error']}")
    if args.json:
        args.json.write_text(json.dumps({"baseline_frames": baseline, "cases": cases}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
