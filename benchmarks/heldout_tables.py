"""The held-out figures of issue 13 for one model file, from the cached drives of benchmarks/tune.py.

Both DSS modes at every scored-sequence limit (0 = since reset, 2, 3, 5, 8 s), the default without
its arbiter (when the model file has one), the default with every metastate always in the DSS (the
map's features kept) and without a map (the drives replayed without it: ``tune.py cache
--no-map``), both modes in the other label convention (``standing-link``), and the default per map
area and per car; printed and written as JSON::

    python benchmarks/tune.py cache corpus/heldout && python benchmarks/tune.py cache --no-map corpus/heldout
    python benchmarks/heldout_tables.py estimator/data/models.npz heldout.json [--folder corpus/heldout]

Run it once per final configuration: the held-out set is not for tuning.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from tune import AREAS, NO_MAP_CACHE, drive_counts, load_all, summary

from estimator.models import MetastateModels
from replay.evaluation import combine, report


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("models", type=Path)
    parser.add_argument("out", type=Path)
    parser.add_argument("--folder", type=Path, default=Path("corpus/heldout"))
    args = parser.parse_args()
    m = MetastateModels.load(args.models)
    held = load_all([args.folder])
    res = {}

    def add(key: str, counts: list) -> None:
        res[key] = report(combine(counts))
        print(key, len(counts), summary(res[key]), flush=True)

    def run(key: str, drives: list, *a: object, **k: object) -> list:
        counts = drive_counts(m, drives, *a, **k)  # type: ignore[arg-type]
        add(key, counts)
        return counts

    per_drive = {}
    for mode in ("reset", "carry"):
        for w in (0.0, 2.0, 3.0, 5.0, 8.0):
            per_drive[mode, w] = run(f"{mode} {w:g}", held, mode, w)
    run("carry 3 every metastate", held, "carry", 3.0, every_metastate=True)  # the DSS's part of the map
    if m.arbiter is not None:  # what the arbiter adds over the posterior's argmax
        run("carry 3 no arbiter", held, "carry", 3.0, use_arbiter=False)
    run("carry 3 no map", load_all([args.folder], NO_MAP_CACHE), "carry", 3.0)  # its RC is Unknown
    for mode in ("reset", "carry"):
        run(f"{mode} 3 standing-link", held, mode, 3.0, convention="standing-link")
    default = list(zip(held, per_drive["carry", 3.0], strict=True))  # the default, per area and car
    for area in AREAS:
        add(f"area {area}", [c for d, c in default if d.area == area])
    for vehicle in ("reference", "vehicle_b"):
        add(f"vehicle {vehicle}", [c for d, c in default if d.vehicle == vehicle])
    args.out.write_text(json.dumps(res, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
