#!/usr/bin/env python3
"""Why each true fruitlet went unmatched, per method, from an fvp-experiment results folder.

For each finished trial of the method(s), the budget prefix's sizes.csv is matched to its
ground_truth.yaml within the 1 cm gate (closest pairs first; a trial whose count differs from
fvp-eval's metrics.json is flagged), and each unmatched true fruitlet is put in one class by the
planner's online tracks (fruitlets.csv, written by fvp-whole at the end of the run, so they are
the full run's):
  no-track     no track centre within 1.5 cm: never found
  few-frames   its track has fewer than 3 detections (sizing's association needs 3)
  size-off     a size lies within 2 cm, but not within the gate: merged with a neighbour, or off
  no-size      tracked in 3 frames or more, no size near it
Methods without fruitlets.csv (every Table I variant) only get no-track.

    scripts/miss-causes.py RESULTS --methods fvp-whole [--budget 120] [--list]
"""
import argparse
import csv
import json
import math
import pathlib
import sys

import yaml

GATE = 0.01
TRACK_GATE = 0.015
NEAR_SIZE = 0.02
MIN_FRAMES = 3


def points(rows):
    return [(float(r["x"]), float(r["y"]), float(r["z"])) for r in rows]


def match(truth, sizes):
    """Indices of the true fruitlets matched, closest pairs first."""
    pairs = sorted((math.dist(t, s), i, j) for i, t in enumerate(truth) for j, s in enumerate(sizes))
    used_t, used_s = set(), set()
    for d, i, j in pairs:
        if d <= GATE and i not in used_t and j not in used_s:
            used_t.add(i)
            used_s.add(j)
    return used_t


def classify(t, sizes, tracks):
    near = min(tracks, key=lambda k: math.dist(t, k[0]), default=None)
    if near is None or math.dist(t, near[0]) > TRACK_GATE:
        return "no-track", near
    if near[1]["views"] < MIN_FRAMES:
        return "few-frames", near
    if any(math.dist(t, s) < NEAR_SIZE for s in sizes):
        return "size-off", near
    return "no-size", near


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results")
    parser.add_argument("--methods", required=True)
    parser.add_argument("--budget", default="120")
    parser.add_argument("--list", action="store_true", help="print every miss")
    args = parser.parse_args()
    for method in args.methods.split(","):
        folder = pathlib.Path(args.results) / "trials" / method
        if not folder.is_dir():
            sys.exit(f"{folder}: no such method folder")
        counts, misses = {}, []
        for trial in sorted(t for t in folder.iterdir() if (t / "metrics.json").exists()):
            prefix = trial / f"budget-{args.budget}"
            if not (prefix / "sizes.csv").exists():
                prefix = trial  # the run's own budget
            truth_rows = yaml.safe_load((prefix / "ground_truth.yaml").read_text())["fruitlets"]
            truth = [(f["center"]["x"], f["center"]["y"], f["center"]["z"]) for f in truth_rows]
            with open(prefix / "sizes.csv") as f:
                sizes = points(list(csv.DictReader(f)))
            tracks = []
            if (trial / "fruitlets.csv").exists():
                with open(trial / "fruitlets.csv") as f:
                    for r in csv.DictReader(f):
                        tracks.append((points([r])[0], {"views": int(r["views"]),
                                                        "best_visible": float(r["best_visible"])}))
            matched = match(truth, sizes)
            if len(matched) != json.loads((prefix / "metrics.json").read_text())["matched"]:
                print(f"{trial.name}: closest-pairs matching differs from fvp-eval's", file=sys.stderr)
            for i, t in enumerate(truth):
                if i in matched:
                    continue
                cause, near = classify(t, sizes, tracks)
                counts[cause] = counts.get(cause, 0) + 1
                seen = f"track: {near[1]['views']} frames, v* {near[1]['best_visible']:.2f}" if near else ""
                misses.append(f"  {trial.name} fruitlet {i}: {cause} {seen}")
        print(f"{method}: " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())))
        if args.list:
            print("\n".join(misses))


if __name__ == "__main__":
    main()
