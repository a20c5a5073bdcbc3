#!/usr/bin/python3
"""Minor / major axis ratio of the views that set fruitlet sizes, by how well they sized.

For every sized fruitlet within 1 cm of a true one: the ratio of the view that set its size
(ellipses.csv) and its size error. This is how `fvp-size --min-aspect 0.8` was checked: over the
views that sized within 5 %, the lowest ratio. RESULTS is an fvp-experiment results folder with
its trials' tables; POSITIONS (optional) a folder of the same trials' sizes.csv with positions on
fruitlet centres (scripts/rescore-centres.py), for trials run before commit 2960c8a.
  scripts/view-aspects.py RESULTS [POSITIONS]
"""
import csv
import os
import sys

import numpy as np
import yaml


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit("usage: scripts/view-aspects.py RESULTS [POSITIONS]")
    results = sys.argv[1]
    positions = sys.argv[2] if len(sys.argv) == 3 else results
    good, bad = [], []
    trials = os.path.join(positions, "trials")
    for method in sorted(os.listdir(trials)):
        for scene in sorted(os.listdir(os.path.join(trials, method))):
            trial = os.path.join(results, "trials", method, scene)
            sized = os.path.join(trials, method, scene, "sizes.csv")
            if not (os.path.exists(os.path.join(trial, "ellipses.csv")) and os.path.exists(sized)):
                continue
            with open(os.path.join(trial, "ground_truth.yaml")) as f:
                truth = yaml.safe_load(f)["fruitlets"]
            centres = np.array([[t["center"][k] for k in "xyz"] for t in truth])
            ellipses = {(e["frame"], e["detection"]): e for e in rows(os.path.join(trial, "ellipses.csv"))}
            for r in rows(sized):
                distance = np.linalg.norm(centres - np.array([float(r[k]) for k in "xyz"]), axis=1)
                j = int(distance.argmin())
                if distance[j] > 0.01:
                    continue
                e = ellipses[(r["frame"], r["detection"])]
                ratio = float(e["minor_px"]) / float(e["major_px"])
                error = 100 * (float(r["size_mm"]) / truth[j]["diameter_mm"] - 1)
                (good if abs(error) < 5 else bad).append((ratio, error, method, scene))
    ratios = np.array([g[0] for g in good])
    print(f"{len(good)} views sized within 5 %: ratio min {ratios.min():.3f}, "
          f"1st percentile {np.percentile(ratios, 1):.3f}, median {np.median(ratios):.3f}")
    print(f"{len(bad)} views off by 5 % or more:")
    for ratio, error, method, scene in sorted(bad):
        print(f"  ratio {ratio:.3f}  error {error:+.1f} %  {method} {scene}")


if __name__ == "__main__":
    main()
