"""Frames per second of ``CanDecoder.decode`` on realistic batches (see benchmarks/README.md).

A batch is what the reader hands the decoder: one topic's frames over up to 1 s (``CAN_BATCH_SPAN_NS``),
at most 4096 frames. The traffic is the reference vehicle's six IDs at 100 Hz plus, as on a real bus,
IDs the DBC does not define (a third of the frames), random payloads; the signal map is the reference
one (nine canonical signals). A second case decodes a CAN FD batch (64-byte payloads) of the test
DBC ``tests/data/can/mux_ranges_floats.dbc``: four mapped signals, multiplexed (one nested two deep),
past byte 8, an IEEE double.

    python benchmarks/bench_can.py            # frames/s for 600- and 4096-frame batches
"""

from __future__ import annotations

import argparse
import inspect
import tempfile
import time
from pathlib import Path

import numpy as np

from replay.can import CanDecoder, CanStats
from replay.records import CanBatch

KNOWN_IDS = (344, 401, 402, 342, 380, 660)
FD_DBC = Path(__file__).resolve().parents[1] / "tests" / "data" / "can" / "mux_ranges_floats.dbc"
FD_IDS = (512, 514, 515, 520)
FD_MAP = """
[signals.speed]
message = "MUX_FD"
signal = "FD_HIGH_1"
[signals.yaw_rate]
message = "MUX_SIMPLE"
signal = "SPEED_1"
[signals.lat_accel]
message = "MUX_NESTED"
signal = "LEAF_C"
[signals.long_accel]
message = "FLOATS_FD"
signal = "DOUBLE_FD"
"""


def make_batch(
    rng: np.random.Generator, n: int, width: int = 8, known: tuple[int, ...] = KNOWN_IDS
) -> CanBatch:
    unknown = rng.integers(0x100, 0x7FF, size=12)
    ids = np.concatenate([np.repeat(known, 2), unknown[: len(known)]]).astype(np.uint32)
    can_id = ids[rng.integers(0, len(ids), size=n)]
    return CanBatch(
        topic="/can/rx",
        t_ns=np.sort(rng.integers(0, 1_000_000_000, size=n)).astype(np.int64),
        can_id=can_id,
        is_extended=np.zeros(n, bool),
        dlc=np.full(n, width, np.uint8),
        data=rng.integers(0, 256, size=(n, width), dtype=np.uint8),
        is_rtr=np.zeros(n, bool),
        is_error=np.zeros(n, bool),
    )


def frames_per_second(decoder: CanDecoder, batch: CanBatch, seconds: float = 2.0) -> float:
    takes_stats = len(inspect.signature(decoder.decode).parameters) > 1
    stats = CanStats()
    decode = (lambda: decoder.decode(batch, stats)) if takes_stats else (lambda: decoder.decode(batch))
    decode()
    best = float("inf")
    end = time.perf_counter() + seconds
    while time.perf_counter() < end:
        t0 = time.perf_counter()
        for _ in range(20):
            decode()
        best = min(best, (time.perf_counter() - t0) / 20)
    return len(batch.t_ns) / best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=2.0, help="time per measurement")
    args = parser.parse_args()
    rng = np.random.default_rng(20261212)
    decoder = CanDecoder.from_files()
    for n in (600, 4096):
        fps = frames_per_second(decoder, make_batch(rng, n), args.seconds)
        print(f"reference vehicle, {n:5d}-frame batches: {fps / 1e6:6.2f} M frames/s")
    with tempfile.TemporaryDirectory() as tmp:
        signals = Path(tmp) / "fd.toml"
        signals.write_text(FD_MAP)
        fd_decoder = CanDecoder.from_files(FD_DBC, signals)
    for n in (600, 4096):
        fps = frames_per_second(fd_decoder, make_batch(rng, n, 64, FD_IDS), args.seconds)
        print(f"CAN FD + multiplexed, {n:5d}-frame batches: {fps / 1e6:6.2f} M frames/s")


if __name__ == "__main__":
    main()
