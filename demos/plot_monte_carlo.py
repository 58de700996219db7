#!/usr/bin/python3
"""Draws the seed paper's Fig. 6 from the summary CSV of demos/monte_carlo: (a) the median of the best trajectory
time found against computation time, (b) the median number of nodes in the tree.

Usage: plot_monte_carlo.py SUMMARY.csv OUT.png [--title TEXT]
Exit status 2 on bad input (the message names the file and what is wrong)."""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLUMNS = ["planner", "time", "runs", "solved_fraction", "median_best_trajectory_time", "median_nodes"]


def fail(message):
    print("plot_monte_carlo.py: " + message, file=sys.stderr)
    sys.exit(2)


def read(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail("%s: cannot read: %s" % (path, e.strerror))
    if not rows or any(c not in rows[0] for c in COLUMNS):
        fail("%s: expected the columns %s" % (path, ", ".join(COLUMNS)))
    series = {}
    for i, row in enumerate(rows):
        try:
            best = float(row["median_best_trajectory_time"]) if row["median_best_trajectory_time"] else math.nan
            entry = (float(row["time"]), best, float(row["median_nodes"]), int(row["runs"]))
        except ValueError:
            fail("%s: row %d: not a number" % (path, i + 2))
        series.setdefault(row["planner"], []).append(entry)
    return series


def main(argv):
    args = [a for a in argv[1:]]
    title = None
    if "--title" in args:
        k = args.index("--title")
        if k + 1 >= len(args):
            fail("--title: missing value")
        title = args[k + 1]
        del args[k:k + 2]
    if len(args) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    series = read(args[0])
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    styles = {"CIRRTstar": ("tab:red", "collision-inclusive (CIRRTstar)"),
              "CERRTstar": ("tab:blue", "collision-exclusive (CERRTstar)")}
    runs = 0
    for name, rows in series.items():
        colour, label = styles.get(name, (None, name))
        t = [r[0] for r in rows]
        a.plot(t, [r[1] for r in rows], color=colour, label=label, marker=".")
        b.plot(t, [r[2] for r in rows], color=colour, label=label, marker=".")
        runs = max(runs, rows[0][3])
    for ax in (a, b):
        ax.set_xscale("log")
        ax.set_xlabel("computation time (s)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    a.set_ylabel("median best trajectory time (s)")
    a.set_title("(a) best trajectory time")
    b.set_ylabel("median number of nodes")
    b.set_title("(b) nodes in the tree")
    fig.suptitle(title or "%d runs per planner" % runs)
    fig.tight_layout()
    try:
        fig.savefig(args[1], dpi=120)
    except OSError as e:
        print("plot_monte_carlo.py: %s: cannot write: %s" % (args[1], e.strerror), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
