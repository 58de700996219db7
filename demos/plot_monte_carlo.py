#!/usr/bin/python3
"""Draws the seed paper's Fig. 6 from demos/monte_carlo's output: (a) the median of the best trajectory time found
against computation time, (b) the median number of nodes in the tree.

Usage: plot_monte_carlo.py SUMMARY.csv OUT.png [--title TEXT]
       plot_monte_carlo.py --runs RUNS.csv [RUNS.csv ...] OUT.png [--summary SUMMARY.csv] [--title TEXT]
The first form reads the summary (--summary of monte_carlo); the second the per-run files (--csv of monte_carlo,
e.g. one per shard), computes the medians over all their runs and can write the summary.
Exit status 2 on bad input (the message names the file and what is wrong)."""
import csv
import math
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLUMNS = ["planner", "time", "runs", "solved_fraction", "median_best_trajectory_time", "median_nodes"]
RUN_COLUMNS = ["planner", "run", "seed", "time", "best_trajectory_time", "nodes"]


def median(values):
    """The median (Python's statistics.median), NaN of nothing."""
    values = list(values)
    return statistics.median(values) if values else math.nan


def summarise(paths):
    """Medians per planner and checkpoint over the runs of all files (unsolved runs count as infinitely long);
    a run seen twice (overlapping shards) is an error."""
    samples = {}
    seen = set()
    for path in paths:
        rows = read_rows(path, RUN_COLUMNS)
        for i, row in enumerate(rows):
            key = (row["planner"], row["run"], row["time"])
            if key in seen:
                fail("%s: row %d: run %s of %s at %s s appears twice" % (path, i + 2, row["run"], row["planner"],
                                                                        row["time"]))
            seen.add(key)
            try:
                best = float(row["best_trajectory_time"]) if row["best_trajectory_time"] else math.inf
                entry = samples.setdefault((row["planner"], float(row["time"])), ([], []))
                entry[0].append(best)
                entry[1].append(float(row["nodes"]))
            except ValueError:
                fail("%s: row %d: not a number" % (path, i + 2))
    series = {}
    for (planner, t), (best, nodes) in sorted(samples.items(), key=lambda kv: (kv[0][0], kv[0][1])):
        m = median(best)
        series.setdefault(planner, []).append((t, m if math.isfinite(m) else math.nan, median(nodes), len(best),
                                               sum(math.isfinite(b) for b in best) / len(best)))
    return series


def fail(message):
    print("plot_monte_carlo.py: " + message, file=sys.stderr)
    sys.exit(2)


def read_rows(path, columns):
    """The rows of the CSV file at `path`, which must have `columns`; exits 2 otherwise."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail("%s: cannot read: %s" % (path, e.strerror))
    if not rows or any(c not in rows[0] for c in columns):
        fail("%s: expected the columns %s" % (path, ", ".join(columns)))
    return rows


def read(path):
    rows = read_rows(path, COLUMNS)
    series = {}
    for i, row in enumerate(rows):
        try:
            best = float(row["median_best_trajectory_time"]) if row["median_best_trajectory_time"] else math.nan
            entry = (float(row["time"]), best, float(row["median_nodes"]), int(row["runs"]))
        except ValueError:
            fail("%s: row %d: not a number" % (path, i + 2))
        series.setdefault(row["planner"], []).append(entry)
    return series


def write_summary(series, path):
    with open(path, "w") as out:
        out.write(",".join(COLUMNS) + "\n")
        for planner, rows in series.items():
            for t, best, nodes, runs, solved in rows:
                out.write("%s,%.4g,%d,%.4f,%s,%.1f\n" % (planner, t, runs, solved,
                                                         "" if math.isnan(best) else "%.6f" % best, nodes))


def main(argv):
    args = [a for a in argv[1:]]
    title = None
    if "--title" in args:
        k = args.index("--title")
        if k + 1 >= len(args):
            fail("--title: missing value")
        title = args[k + 1]
        del args[k:k + 2]
    summary = None
    if "--summary" in args:
        k = args.index("--summary")
        if k + 1 >= len(args):
            fail("--summary: missing value")
        summary = args[k + 1]
        del args[k:k + 2]
    if args and args[0] == "--runs":
        if len(args) < 3:
            print(__doc__, file=sys.stderr)
            return 2
        series = summarise(args[1:-1])
        if summary:
            write_summary(series, summary)
        args = [None, args[-1]]
    elif len(args) != 2 or summary:
        print(__doc__, file=sys.stderr)
        return 2
    else:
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
