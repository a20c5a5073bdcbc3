#!/usr/bin/env python3
"""How far each planner's views spread around the cluster, and how many of its sizes are partial.

For every trial of an fvp-experiment results folder (full or compacted), the captured views of
run.csv are expressed as azimuth and elevation about the Attention Region centre
(attention.yaml); a trial's spread is the range of each over its views. Printed per method:
mean views, mean azimuth and elevation spread (degrees), sizes and partial sizes (sizes.csv,
partial = 1), at the full budget of the run.

    scripts/view-spread.py RESULTS [--methods fvp,eds,...] [--trials N]
"""
import argparse
import csv
import math
import pathlib
import sys

import yaml


def trial_spread(trial):
    centre = yaml.safe_load((trial / "attention.yaml").read_text())["center"]
    c = [centre["x"], centre["y"], centre["z"]]
    az, el = [], []
    with open(trial / "run.csv") as f:
        for row in csv.DictReader(f):
            if int(row["frame"]) < 0:
                continue
            d = [float(row[k]) - c[i] for i, k in enumerate("xyz")]
            az.append(math.degrees(math.atan2(d[1], d[0])))
            el.append(math.degrees(math.atan2(d[2], math.hypot(d[0], d[1]))))
    # Azimuth about the mean direction, so that a spread across +-180 degrees is not a wrap.
    mean = math.atan2(sum(math.sin(math.radians(a)) for a in az),
                      sum(math.cos(math.radians(a)) for a in az))
    rel = [(a - math.degrees(mean) + 180) % 360 - 180 for a in az]
    return len(az), max(rel) - min(rel), max(el) - min(el)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=pathlib.Path)
    parser.add_argument("--methods", help="comma-separated (default: every method folder)")
    parser.add_argument("--trials", type=int, help="only the first N scenes of each topology")
    args = parser.parse_args()
    trials_dir = args.results / "trials"
    if not trials_dir.is_dir():
        sys.exit(f"view-spread: {args.results}: no trials/ folder")
    methods = args.methods.split(",") if args.methods else sorted(
        p.name for p in trials_dir.iterdir() if p.is_dir())
    print("| method | trials | views | azimuth spread (deg) | elevation spread (deg) | sizes | partial |")
    print("|---|---|---|---|---|---|---|")
    for method in methods:
        rows, sizes, partial = [], 0, 0
        for trial in sorted((trials_dir / method).glob("*")):
            if not (trial / "metrics.json").exists() or not (trial / "run.csv").exists():
                continue
            if args.trials is not None and int(trial.name.rsplit("-", 1)[1]) >= args.trials:
                continue
            rows.append(trial_spread(trial))
            with open(trial / "sizes.csv") as f:
                for s in csv.DictReader(f):
                    sizes += 1
                    partial += s.get("partial") == "1"
        if not rows:
            continue
        n = len(rows)
        print(f"| {method} | {n} | {sum(r[0] for r in rows) / n:.2f} | "
              f"{sum(r[1] for r in rows) / n:.0f} | {sum(r[2] for r in rows) / n:.0f} | "
              f"{sizes} | {partial} |")


if __name__ == "__main__":
    main()
