#!/usr/bin/env python3
"""Pooled MP of one method against each other, with a paired bootstrap interval over scenes.

Every method of an fvp-experiment results folder ran on the same scenes, so the difference in
pooled MP (matched over true fruitlets, in points) is paired by scene. Scenes are resampled with
replacement (fixed seed, so the interval is reproducible) and the 2.5th and 97.5th percentiles
of the resampled differences give a 95 % interval. An interval that contains 0 means that these
scenes cannot tell the two methods apart. Several folders pool their scenes.

    scripts/mp-difference.py RESULTS [RESULTS ...] [--method fvp-whole] [--budgets 60,120]
                             [--resamples 10000]
"""
import argparse
import collections
import csv
import pathlib
import random


def load(folders):
    """(method, budget) -> {scene: (matched, gt)} from each folder's trials.csv."""
    table = collections.defaultdict(dict)
    for results in folders:
        with open(pathlib.Path(results) / "trials.csv") as f:
            for row in csv.DictReader(f):
                scene = (results, row["topology"], row["trial"])
                matched_gt = (int(row["matched"]), int(row["gt"]))
                table[(row["method"], row["budget_s"])][scene] = matched_gt
    return table


def pooled_mp(rows):
    gt = sum(g for _, g in rows)
    return 100.0 * sum(m for m, _ in rows) / gt if gt else float("nan")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", nargs="+")
    parser.add_argument("--method", default="fvp-whole")
    parser.add_argument("--budgets", default="60,120")
    parser.add_argument("--resamples", type=int, default=10000)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    table = load(args.results)
    methods = sorted({m for m, _ in table if m != args.method})
    print("budget | method | MP | MP of " + args.method + " | difference | 95 % interval | scenes")
    for budget in args.budgets.split(","):
        ours = table.get((args.method, budget))
        if not ours:
            raise SystemExit(f"{' '.join(args.results)}: no trials of {args.method} at {budget} s")
        for other_name in methods:
            other = table.get((other_name, budget), {})
            scenes = sorted(set(ours) & set(other))
            if not scenes:
                continue
            def diff(sample):
                return pooled_mp([ours[s] for s in sample]) - pooled_mp([other[s] for s in sample])
            rng = random.Random(args.seed)
            draws = sorted(diff(rng.choices(scenes, k=len(scenes))) for _ in range(args.resamples))
            low, high = draws[int(0.025 * len(draws))], draws[int(0.975 * len(draws)) - 1]
            print(f"{budget} | {other_name} | {pooled_mp([other[s] for s in scenes]):.1f} | "
                  f"{pooled_mp([ours[s] for s in scenes]):.1f} | {diff(scenes):+.1f} | "
                  f"[{low:+.1f}, {high:+.1f}] | {len(scenes)}")


if __name__ == "__main__":
    main()
