#!/usr/bin/python3
"""Draws the scaling benchmark (make bench-scaling) from cirrt_scaling's CSV: per problem, the tree size and the
best trajectory time against computation time, and the iterations per second against the tree size, with the
neighbour index on, off and as by default (medians over the seeds); prints the table of the README.

Usage: plot_scaling.py SCALING.csv OUT.png
Exit status 2 on bad input (the message names the file and what is wrong)."""
import csv
import math
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLUMNS = ["problem", "index", "seed", "time", "nodes", "iterations", "primitives", "best_time", "planner", "parameters"]
CHECKPOINTS = [0.01, 0.1, 1.0, 10.0, 30.0]
MODES = {"on": ("-", "neighbour index"), "off": ("--", "linear scans"), "default": (":", "default (index from 10000 nodes)")}


def fail(message):
    print("plot_scaling.py: " + message, file=sys.stderr)
    sys.exit(2)


def median(values):
    """The median (Python's statistics.median), NaN of nothing."""
    values = list(values)
    return statistics.median(values) if values else math.nan


def read(path):
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            if reader.fieldnames != COLUMNS:
                fail(f"{path}: expected the columns {','.join(COLUMNS)}, got {reader.fieldnames}")
            runs = {}
            for line, row in enumerate(reader, start=2):
                try:
                    if row["index"] not in MODES:
                        fail(f"{path}: line {line}: index '{row['index']}' is not one of {', '.join(MODES)}")
                    key = (row["problem"], row["index"], int(row["seed"]))
                    runs.setdefault(key, []).append(
                        (float(row["time"]), int(row["nodes"]), int(row["iterations"]), int(row["primitives"]),
                         float(row["best_time"])))
                except (TypeError, ValueError):
                    fail(f"{path}: line {line}: not a number in {row}")
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    if not runs:
        fail(f"{path}: no rows")
    return runs


def at(samples, t):
    """The last sample at or before computation time t (None if there is none or the run ended before t)."""
    if samples[-1][0] < t * 0.98:
        return None
    best = None
    for s in samples:
        if s[0] <= t * 1.02:
            best = s
    return best


def rates(samples):
    """(tree size, iterations per second) between consecutive samples at least 0.1 s apart."""
    out = []
    last = None
    for s in samples:
        if last is not None and s[0] - last[0] >= 0.1:
            out.append((0.5 * (s[1] + last[1]), (s[2] - last[2]) / (s[0] - last[0])))
            last = s
        elif last is None:
            last = s
    return out


def main(argv):
    if len(argv) != 3:
        fail("usage: plot_scaling.py SCALING.csv OUT.png")
    runs = read(argv[1])
    problems = sorted({p for p, _, _ in runs})
    fig, axes = plt.subplots(3, len(problems), figsize=(5 * len(problems), 11), squeeze=False)
    print("| problem | index | " + " | ".join(f"nodes at {t:g} s" for t in CHECKPOINTS) + " | " +
          " | ".join(f"best at {t:g} s" for t in CHECKPOINTS) + " |")
    print("|---|---|" + "---|" * (2 * len(CHECKPOINTS)))
    for column, problem in enumerate(problems):
        for index, (style, label) in MODES.items():
            seeds = [runs[k] for k in runs if k[0] == problem and k[1] == index]
            if not seeds:
                continue
            times = sorted({round(s[0], 3) for r in seeds for s in r})
            grid = [t for t in times if t > 0]
            nodes, best = [], []
            for t in grid:
                ats = [at(r, t) for r in seeds]
                ats = [a for a in ats if a is not None]
                nodes.append(median([a[1] for a in ats]) if ats else math.nan)
                best.append(median([a[4] for a in ats]) if ats else math.nan)
            axes[0][column].plot(grid, nodes, style, label=label)
            axes[1][column].plot(grid, [b if math.isfinite(b) else math.nan for b in best], style, label=label)
            points = sorted(p for r in seeds for p in rates(r))
            axes[2][column].plot([p[0] for p in points], [p[1] for p in points], style, label=label, alpha=0.8)
            row = []
            for t in CHECKPOINTS:
                ats = [a for a in (at(r, t) for r in seeds) if a is not None]
                row.append((median([a[1] for a in ats]), median([a[4] for a in ats])) if ats else (math.nan, math.nan))
            print(f"| {problem} | {index} | " +
                  " | ".join("" if math.isnan(n) else f"{n:.0f}" for n, _ in row) + " | " +
                  " | ".join("" if not math.isfinite(b) else f"{b:.3f}" for _, b in row) + " |")
        axes[0][column].set_title(problem)
        for r, ylabel in ((0, "nodes"), (1, "best trajectory time (s)"), (2, "iterations per second")):
            axes[r][column].set_ylabel(ylabel)
            axes[r][column].grid(True, which="both", alpha=0.3)
            axes[r][column].legend()
        for r in (0, 1):
            axes[r][column].set_xscale("log")
            axes[r][column].set_xlabel("computation time (s)")
        axes[0][column].set_yscale("log")
        axes[2][column].set_xscale("log")
        axes[2][column].set_xlabel("nodes")
    fig.tight_layout()
    fig.savefig(argv[2], dpi=80)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
