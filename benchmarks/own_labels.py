"""Retraining on a small own-labelled set in another label convention (issue 13, item 4).

Trains the shipped recipe on the drives of ``--own`` (default ``corpus/own``: ``replay simulate
--corpus fleet-heldout --seed 20``, 34 drives, 170 min) with the labels of ``--convention``
(default ``standing-link``: ``<stem>.labels.standing-link.csv``) and evaluates it on the held-out
drives labelled the same way, both DSS modes (3 s window)::

    python benchmarks/tune.py cache corpus/own corpus/heldout
    python benchmarks/own_labels.py [-o own.npz]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from tune import evaluate, load_all, summary, train

from estimator.features import ALL_NAMES
from estimator.training import TrainingConfig


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--own", type=Path, default=Path("corpus/own"))
    parser.add_argument("--heldout", type=Path, default=Path("corpus/heldout"))
    parser.add_argument("--convention", default="standing-link")
    parser.add_argument("-o", type=Path, default=Path("corpus/own_models.npz"))
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    started = time.perf_counter()
    models = train(load_all([args.own]), ALL_NAMES, TrainingConfig(), 1, convention=args.convention)
    models.save(args.o)
    print(f"trained on {args.own} ({args.convention}) in {time.perf_counter() - started:.0f} s", flush=True)
    held = load_all([args.heldout])
    res = {}
    for mode in ("carry", "reset"):
        res[mode] = evaluate(models, held, mode, 3.0, convention=args.convention)
        print(mode, "3 s", args.convention, summary(res[mode]), flush=True)
    if args.json:
        args.json.write_text(json.dumps(res, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
