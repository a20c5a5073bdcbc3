#!/usr/bin/python3
"""Moves the sized positions of trials run before commit 2960c8a to fruitlet centres.

Before 2960c8a, sized positions sat on the visible surface (about 2r/3 toward the cameras) and
in the frame held fixed by registration (which carries that frame's wind displacement). This
script re-expresses each finished trial's sizes.csv the way main computes positions now, from
the tables the trial kept (centroids.csv, registration.csv, associations.csv, ellipses.csv,
poses/):
  - the mean frame: every position moves by minus the centroid-weighted mean of the frames'
    world shifts R_i t_i (exactly what registration's meanFrameOffsets does);
  - surface to centre: every position moves by the mean, over the fruitlet's sized views, of
    2r/3 along the view's ray, r half the view's ellipse size (main takes r from the mask's
    spread, which the trial did not keep: an approximation).
Sizes and associations are left as they are. Trials without those tables (compacted ones) are
skipped. Score the output with fvp-eval:
  scripts/rescore-centres.py RESULTS OUT
  build/release/tools/fvp-eval OUT/trials/fvp/*       # one variant, pooled
"""
import csv
import os
import shutil
import sys

import numpy as np
import yaml
from scipy.spatial.transform import Rotation

KEPT = ("centroids.csv", "registration.csv", "associations.csv", "ellipses.csv", "sizes.csv",
        "ground_truth.yaml", "metrics.json")


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def vector(row, keys):
    return np.array([float(row[k]) for k in keys])


def poses_of(trial):
    poses = {}
    for name in os.listdir(os.path.join(trial, "poses")):
        with open(os.path.join(trial, "poses", name)) as f:
            p = yaml.safe_load(f)
        q = p["quaternion"]
        rotation = Rotation.from_quat([q["x"], q["y"], q["z"], q["w"]]).as_matrix()
        poses[int(name.split(".")[0])] = (rotation, vector(p["translation"], "xyz"))
    return poses


def mean_world_shift(trial, poses):
    offsets = {int(r["frame"]): vector(r, ("dx", "dy", "dz"))
               for r in read_csv(os.path.join(trial, "registration.csv"))}
    shifts = [poses[int(c["frame"])][0] @ offsets.get(int(c["frame"]), np.zeros(3))
              for c in read_csv(os.path.join(trial, "centroids.csv"))]
    return np.mean(shifts, axis=0) if shifts else np.zeros(3)


def centre_corrections(trial, poses):
    """Per fruitlet: mean over its sized views of 2r/3 along the view's ray."""
    centroids = {(int(c["frame"]), int(c["detection"])): vector(c, "xyz")
                 for c in read_csv(os.path.join(trial, "centroids.csv"))}
    radius = {(int(e["frame"]), int(e["detection"])): float(e["size_mm"]) / 2000
              for e in read_csv(os.path.join(trial, "ellipses.csv"))}
    moves = {}
    for a in read_csv(os.path.join(trial, "associations.csv")):
        key = (int(a["frame"]), int(a["detection"]))
        if int(a["fruitlet"]) < 0 or key not in radius:
            continue
        ray = centroids[key] - poses[key[0]][1]
        moves.setdefault(int(a["fruitlet"]), []).append(
            ray / np.linalg.norm(ray) * 2 / 3 * radius[key])
    return {k: np.mean(v, axis=0) for k, v in moves.items()}


def rescore(trial, out):
    poses = poses_of(trial)
    shift = mean_world_shift(trial, poses)
    moves = centre_corrections(trial, poses)
    rows = read_csv(os.path.join(trial, "sizes.csv"))
    os.makedirs(out, exist_ok=True)
    shutil.copy(os.path.join(trial, "ground_truth.yaml"), out)
    fields = ["fruitlet", "size_mm", "views", "frame", "detection", "x", "y", "z"]
    with open(os.path.join(out, "sizes.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        for r in rows:
            p = vector(r, "xyz") - shift + moves.get(int(r["fruitlet"]), np.zeros(3))
            r["x"], r["y"], r["z"] = (repr(float(c)) for c in p)
            writer.writerow(r)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: scripts/rescore-centres.py RESULTS OUT")
    results, out = sys.argv[1], sys.argv[2]
    trials_dir = os.path.join(results, "trials")
    if not os.path.isdir(trials_dir):
        sys.exit(f"rescore-centres: {results}: no trials/ folder (not an fvp-experiment output)")
    done = skipped = 0
    for method in sorted(os.listdir(trials_dir)):
        for scene in sorted(os.listdir(os.path.join(trials_dir, method))):
            trial = os.path.join(trials_dir, method, scene)
            if not all(os.path.exists(os.path.join(trial, f)) for f in KEPT + ("poses",)):
                skipped += 1
                continue
            rescore(trial, os.path.join(out, "trials", method, scene))
            done += 1
    print(f"rescore-centres: {done} trials re-expressed into {out}, {skipped} skipped "
          "(unfinished or compacted)")


if __name__ == "__main__":
    main()
