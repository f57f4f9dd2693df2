"""Write a synthetic drive for the reading benchmark (default: one hour, bare MCAP).

GPS at 10 Hz, CAN at 100 Hz on the six frame IDs of the reference DBC (2.16 M frames an hour),
one camera at 10 Hz carrying one small pre-encoded JPEG. Signal values are smooth functions of
time encoded with numpy straight into the frames' 8 data bytes (no per-frame cantools call).

    python benchmarks/make_hour_drive.py /tmp/hour.mcap --minutes 60
    python benchmarks/make_hour_drive.py /tmp/hour.bag --format ros1            # the same drive, ROS 1
    python benchmarks/make_hour_drive.py /tmp/hour_msg --format rosbag2 --compression zstd \
        --compression-mode message                                              # zstd per message
"""

from __future__ import annotations

import argparse
import io
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from replay.drive_writer import DriveWriter
from replay.records import CameraImage, GpsFix

T0_NS = 1_767_225_600_000_000_000
CAN_PERIOD_NS = 10_000_000
#: (frame id, the frame's offset in the 10 ms cycle) for the six reference DBC messages
FRAMES = {
    "ENGINE_DATA": 344,
    "YAW_RATE_SENSOR": 401,
    "ACCEL_SENSOR": 402,
    "STEERING_SENSORS": 342,
    "PEDALS": 380,
    "SCM_FEEDBACK": 660,
}


def little_endian(*fields: tuple[np.ndarray, int, int]) -> np.ndarray:
    """(N, 8) bytes of a frame whose Intel signals are (raw integer values, start bit, length)."""
    word = np.zeros(len(fields[0][0]), np.uint64)
    for raw, start, length in fields:
        bits = np.asarray(raw, np.int64).astype(np.uint64) & np.uint64((1 << length) - 1)
        word |= bits << np.uint64(start)
    return word.astype("<u8").view(np.uint8).reshape(-1, 8)


def can_payloads(t_s: np.ndarray) -> dict[int, np.ndarray]:
    """Data bytes per frame id for cycle times ``t_s`` (reference DBC scalings)."""
    counter = (np.arange(len(t_s)) % 16, 56, 4)
    speed_kmh = 60 + 40 * np.sin(t_s / 120)
    yaw = 10 * np.sin(t_s / 7)
    steer = 90 * np.sin(t_s / 7)
    left = (np.sin(t_s / 30) > 0.95).astype(int)
    right = (np.sin(t_s / 30) < -0.95).astype(int)
    return {
        344: little_endian((np.round(speed_kmh / 0.01), 0, 16), (np.full_like(t_s, 8000), 16, 16), counter),
        401: little_endian((np.round(yaw / 0.01), 0, 16), counter),
        402: little_endian(
            (np.round(0.5 * np.cos(t_s / 7) / 0.001), 0, 16),
            (np.round(0.3 * np.cos(t_s / 120) / 0.001), 16, 16),
            counter,
        ),
        342: little_endian((np.round(steer / 0.1), 0, 16), (np.round(steer / 7), 16, 16), counter),
        380: little_endian(
            (np.round(np.clip(-np.cos(t_s / 120), 0, 1) * 50 / 0.01), 0, 16),
            (np.round(np.clip(np.cos(t_s / 120), 0, 1) * 40 / 0.5), 16, 8),
            counter,
        ),
        660: little_endian((left, 0, 1), (right, 1, 1), counter),
    }


def small_jpeg() -> bytes:
    from PIL import Image

    y, x = np.mgrid[0:48, 0:64]
    pixels = np.stack([x * 4, y * 5, (x + y) * 2], axis=-1).astype(np.uint8)
    out = io.BytesIO()
    Image.fromarray(pixels).save(out, format="JPEG", quality=80)
    return out.getvalue()


def write_drive(path: Path, minutes: float, fmt: str = "mcap", **options: str) -> None:
    seconds = minutes * 60
    cycles = int(seconds * 100)
    jpeg = small_jpeg()
    ids = np.array(list(FRAMES.values()), np.uint32)
    with DriveWriter(path, fmt, **options) as writer:  # type: ignore[arg-type]
        for start in range(0, cycles, 1000):  # 10 s of CAN, then that span's GPS and camera
            n = min(1000, cycles - start)
            cycle_t = T0_NS + (start + np.arange(n, dtype=np.int64)) * CAN_PERIOD_NS
            payloads = can_payloads((cycle_t - T0_NS) / 1e9)
            # the six frames of a cycle, 1 ms apart
            t_ns = (cycle_t[:, None] + np.arange(len(ids)) * 1_000_000).ravel()
            data = np.stack([payloads[int(i)] for i in ids], axis=1).reshape(-1, 8)
            can_id = np.tile(ids, n)
            fixes = range(start // 10, (start + n) // 10)
            # interleave in time order: CAN first 100 ms at a time, then that window's fix and image
            for k, fix_index in enumerate(fixes):
                lo, hi = k * 10 * len(ids), (k + 1) * 10 * len(ids)
                writer.write_can_batch(t_ns[lo:hi], can_id[lo:hi], data[lo:hi])
                t_fix = T0_NS + fix_index * 100_000_000 + 99_500_000
                s = fix_index / 10
                lat = 48.1 + 0.01 * np.sin(s / 300)
                lon = 11.5 + 0.01 * np.cos(s / 300)
                cov = (2.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 5.0)
                writer.write_gps(GpsFix(t_fix, "", float(lat), float(lon), 520.0, 0, cov))
                writer.write_image(CameraImage(t_fix + 100_000, "", "front", jpeg, "jpeg"))


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("output", type=Path)
    parser.add_argument("--minutes", type=float, default=60.0)
    parser.add_argument("--format", default="mcap", choices=["mcap", "rosbag2", "ros1"])
    parser.add_argument("--storage", default="mcap", choices=["mcap", "sqlite3"], help="rosbag2 storage")
    parser.add_argument("--compression", default="none", choices=["none", "zstd", "lz4", "bz2"])
    parser.add_argument(
        "--compression-mode",
        default="storage",
        choices=["storage", "message", "file"],
        help="rosbag2: compress MCAP chunks (storage), each message, or each file",
    )
    args = parser.parse_args()
    started = time.perf_counter()
    options = {"compression": args.compression, "compression_mode": args.compression_mode}
    if args.format == "rosbag2":
        options["storage"] = args.storage
    write_drive(args.output, args.minutes, args.format, **options)
    elapsed = time.perf_counter() - started
    files = [args.output] if args.output.is_file() else list(args.output.iterdir())
    size = sum(f.stat().st_size for f in files)
    print(f"wrote {args.output} ({args.minutes:g} min, {size / 1e6:.1f} MB) in {elapsed:.1f} s")


if __name__ == "__main__":
    main()
