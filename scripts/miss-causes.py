#!/usr/bin/env python3
"""Why each true fruitlet went unmatched, per method, from an fvp-experiment results folder.

For each finished trial of the method(s), fvp-eval --list (its own matching, into a scratch
folder) names the true fruitlets that the budget prefix's sizes.csv missed, and each is put in
one class by the planner's online tracks (fruitlets.csv, written by fvp-whole at the end of the
run, so they are the full run's):
  no-track     no track centre within 1.5 cm: never found
  few-frames   its track has fewer than 3 detections (sizing's association needs 3)
  size-off     a size lies within 2 cm, but not within the gate: merged with a neighbour, or off
  no-size      tracked in 3 frames or more, no size near it
Methods without fruitlets.csv (every Table I variant) only get no-track.

    scripts/miss-causes.py RESULTS --methods fvp-whole [--budget 120] [--list]
                           [--eval build/release/tools/fvp-eval]
"""
import argparse
import csv
import math
import pathlib
import subprocess
import sys
import tempfile

import yaml

TRACK_GATE = 0.015
NEAR_SIZE = 0.02
MIN_FRAMES = 3


def points(rows):
    return [(float(r["x"]), float(r["y"]), float(r["z"])) for r in rows]


def missed(fvp_eval, prefix, scratch):
    """Indices of the true fruitlets fvp-eval leaves unmatched in `prefix`."""
    listing = subprocess.run([fvp_eval, str(prefix), "--list", "--out", scratch], check=True,
                             capture_output=True, text=True).stdout
    # Rows "fruitlet  true mm  missed" of the --list table.
    rows = (line.split() for line in listing.splitlines())
    return {int(r[0]) for r in rows if len(r) == 3 and r[0].isdigit() and r[2] == "missed"}


def classify(t, sizes, tracks):
    near = min(tracks, key=lambda k: math.dist(t, k[0]), default=None)
    if near is None or math.dist(t, near[0]) > TRACK_GATE:
        return "no-track", near
    if near[1]["views"] < MIN_FRAMES:
        return "few-frames", near
    if any(math.dist(t, s) < NEAR_SIZE for s in sizes):
        return "size-off", near
    return "no-size", near


def read_tracks(trial):
    """(centre, {views, best_visible}) of the planner's tracks; none without fruitlets.csv."""
    if not (trial / "fruitlets.csv").exists():
        return []
    with open(trial / "fruitlets.csv") as f:
        return [(points([r])[0], {"views": int(r["views"]), "best_visible": float(r["best_visible"])})
                for r in csv.DictReader(f)]


def trial_misses(trial, budget, fvp_eval):
    """(fruitlet id, cause, nearest track) of each true fruitlet the trial missed at `budget`."""
    prefix = trial / f"budget-{budget}"
    if not (prefix / "sizes.csv").exists():
        prefix = trial  # the run's own budget
    truth = yaml.safe_load((prefix / "ground_truth.yaml").read_text())["fruitlets"]
    with open(prefix / "sizes.csv") as f:
        sizes = points(list(csv.DictReader(f)))
    tracks = read_tracks(trial)
    with tempfile.TemporaryDirectory() as scratch:
        ids = missed(fvp_eval, prefix, scratch)
    centre = lambda f: (f["center"]["x"], f["center"]["y"], f["center"]["z"])
    return [(f["id"], *classify(centre(f), sizes, tracks)) for f in truth if f["id"] in ids]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results")
    parser.add_argument("--methods", required=True)
    parser.add_argument("--budget", default="120")
    parser.add_argument("--list", action="store_true", help="print every miss")
    parser.add_argument("--eval", default="build/release/tools/fvp-eval",
                        help="the fvp-eval that matches sizes to the truth")
    args = parser.parse_args()
    for method in args.methods.split(","):
        folder = pathlib.Path(args.results) / "trials" / method
        if not folder.is_dir():
            sys.exit(f"{folder}: no such method folder")
        counts, lines = {}, []
        for trial in sorted(t for t in folder.iterdir() if (t / "metrics.json").exists()):
            for fruitlet, cause, near in trial_misses(trial, args.budget, args.eval):
                counts[cause] = counts.get(cause, 0) + 1
                seen = f"track: {near[1]['views']} frames, v* {near[1]['best_visible']:.2f}" if near else ""
                lines.append(f"  {trial.name} fruitlet {fruitlet}: {cause} {seen}")
        print(f"{method}: " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())))
        if args.list:
            print("\n".join(lines))


if __name__ == "__main__":
    main()
