#!/usr/bin/python3
"""Calibrates the per-capture latency to the paper's images per trial (Table I draft, MNI).

The paper's RS took 7.65 images per 2-minute trial. With the robot at the paper author's joint
limits (data/robots/joint_limits.yaml), this script runs RS on calibration scenes of its own
seeds (never the experiment presets' scenes) with no capture latency and a long budget, then
replays each session's run.csv: with latency L every capture costs L more, and a session at
budget B stops before the first move it cannot pay for, so the images it takes within B follow
from the charged seconds of each step. It prints the mean images per trial for each L and the
L that brings the mean closest to the target.
  scripts/calibrate-latency.py OUT [--tools build/release/tools] [--seeds 9001-9006]
                               [--planner rs] [--budget 120] [--target 7.65] [--jobs 2]
The sessions go to OUT/<topology>-<seed>/; existing ones are reused.
"""
import argparse
import csv
import os
import subprocess
from concurrent.futures import ThreadPoolExecutor

TOPOLOGIES = ["spindle", "central-leader", "bi-axis"]
FOLIAGE = ["low", "medium", "high"]


def seeds(text):
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi or lo) + 1))


def session(args, index, seed):
    topology = TOPOLOGIES[index % 3]
    foliage = FOLIAGE[(index // 3 + index) % 3]
    folder = os.path.join(args.out, f"{topology}-{seed}")
    if os.path.exists(os.path.join(folder, "session.yaml")):
        return folder
    os.makedirs(args.out, exist_ok=True)
    scene = folder + ".scene.yaml"
    subprocess.run([os.path.join(args.tools, "fvp-sim-scene"), "--topology", topology,
                    "--foliage", foliage, "--seed", str(seed), "-o", scene], check=True)
    subprocess.run([os.path.join(args.tools, "fvp-run"), "--scene", scene, "--planner",
                    args.planner, "--budget", str(args.long_budget), "--capture-latency", "0",
                    "--seed", str(seed), "--quiet", "-o", folder], check=True)
    return folder


def images_within(folder, latency, budget):
    """Images a session at `budget` with `latency` per capture takes, replayed from run.csv."""
    with open(os.path.join(folder, "run.csv")) as f:
        steps = list(csv.DictReader(f))
    used, images = 0.0, 0
    for step in steps:
        if int(step["frame"]) < 0:
            break
        cost = float(step["charged_s"]) + latency
        if images > 0 and used + cost > budget:
            break
        used += cost
        images += 1
    return images


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out")
    parser.add_argument("--tools", default="build/release/tools")
    parser.add_argument("--seeds", default="9001-9006", type=seeds)
    parser.add_argument("--planner", default="rs")
    parser.add_argument("--budget", default=120.0, type=float)
    parser.add_argument("--long-budget", default=480.0, type=float)
    parser.add_argument("--target", default=7.65, type=float)
    parser.add_argument("--jobs", default=2, type=int)
    args = parser.parse_args()
    with ThreadPoolExecutor(args.jobs) as pool:
        folders = list(pool.map(lambda p: session(args, *p), enumerate(args.seeds)))
    print(f"{args.planner} on {len(folders)} calibration scenes, budget {args.budget:g} s")
    print("latency_s  mean_images  per_trial")
    best = None
    for tenths in range(0, 301, 5):
        latency = tenths / 10
        counts = [images_within(f, latency, args.budget) for f in folders]
        mean = sum(counts) / len(counts)
        print(f"{latency:9.1f}  {mean:11.2f}  {' '.join(map(str, counts))}")
        if best is None or abs(mean - args.target) < abs(best[1] - args.target):
            best = (latency, mean)
    print(f"closest to {args.target:g} images: latency {best[0]:.1f} s ({best[1]:.2f} images)")


if __name__ == "__main__":
    main()
