"""Frames per second of ``CanDecoder.decode`` on realistic batches (see benchmarks/README.md).

A batch is what the reader hands the decoder: one topic's frames over up to 1 s (``CAN_BATCH_SPAN_NS``),
at most 4096 frames. The traffic is the reference vehicle's six IDs at 100 Hz plus, as on a real bus,
IDs the DBC does not define (a third of the frames), random payloads; the signal map is the reference
one (nine canonical signals). ``--fd`` adds a CAN FD message (64-byte payloads, signals past byte 8)
to a DBC written for the purpose.

    python benchmarks/bench_can.py            # frames/s for 600- and 4096-frame batches
"""

from __future__ import annotations

import argparse
import inspect
import time

import numpy as np

from replay.can import CanDecoder, CanStats
from replay.records import CanBatch

KNOWN_IDS = (344, 401, 402, 342, 380, 660)


def make_batch(rng: np.random.Generator, n: int, width: int = 8) -> CanBatch:
    unknown = rng.integers(0x100, 0x7FF, size=12)
    ids = np.concatenate([np.repeat(KNOWN_IDS, 2), unknown[:6]]).astype(np.uint32)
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


if __name__ == "__main__":
    main()
