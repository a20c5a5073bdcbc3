#!/usr/bin/env python3
"""Sizes several capture folders with fvp and plots predicted against true sizes.

    PYTHONPATH=<prefix>/lib/python3/dist-packages /usr/bin/python3 \\
        examples/python/size_and_plot.py CAPTURE... [-o sizes.png]

Each capture folder needs its ground_truth.yaml (fvp-run and fvp-sim-capture
write one). Prints each folder's metrics and writes the
scatter plot (matplotlib, Debian's python3-matplotlib).
"""

import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt

import fvp


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("captures", nargs="+", help="capture folders with ground_truth.yaml")
    parser.add_argument("-o", "--out", default="sizes.png", help="plot to write (default sizes.png)")
    parser.add_argument("--final", default="largest", help="fvp-size --final: largest or median")
    args = parser.parse_args()

    true_mm, predicted_mm = [], []
    for folder in args.captures:
        try:
            sizes = fvp.size_folder(folder, final=args.final)
            metrics = fvp.evaluate(sizes, os.path.join(folder, "ground_truth.yaml"))
        except fvp.Error as error:  # the tools' one line, naming the file
            print("size_and_plot.py:", error, file=sys.stderr)
            return 1
        print("%s: %d sized, MP %.1f%%, MAPE %.2f%%" % (folder, len(sizes), metrics["mp"],
                                                        metrics["mape"]))
        true_mm += [m["true_mm"] for m in metrics["matches"]]
        predicted_mm += [m["predicted_mm"] for m in metrics["matches"]]

    if not true_mm:
        print("size_and_plot.py: no sized fruitlet matched the ground truth", file=sys.stderr)
        return 1
    low, high = min(true_mm + predicted_mm) - 0.5, max(true_mm + predicted_mm) + 0.5
    figure, axes = plt.subplots(figsize=(4.5, 4.5))
    axes.plot([low, high], [low, high], color="0.6", linewidth=1, label="predicted = true")
    axes.scatter(true_mm, predicted_mm, s=14, label="%d fruitlets" % len(true_mm))
    axes.set(xlim=(low, high), ylim=(low, high), xlabel="true size (mm)",
             ylabel="predicted size (mm)", title="%d captures" % len(args.captures))
    axes.legend(loc="upper left")
    figure.tight_layout()
    figure.savefig(args.out, dpi=150)
    print("wrote", args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
