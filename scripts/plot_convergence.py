#!/usr/bin/python3
"""Draws the convergence benchmark (make bench-convergence) from cirrt_scaling's CSV: per problem, the median and
quartiles of the best trajectory time against computation time, for each planner and parameter set (CIRRTstar and
CERRTstar, defaults, paper = 1 and the defaults with threads = N); writes the aggregate as CSV and prints the README's table (the median time of the
first solution, as the snapshots resolve it, and the medians of the best time at 0.1, 1, 10 and 30 s where the runs
reach them, as ratios to the best known times).

Usage: plot_convergence.py CONVERGENCE.csv BEST_KNOWN.csv OUT.png [--aggregate OUT.csv]
A run that has no trajectory yet counts as infinitely slow (so the median is infinite while half the runs have
none). Exit status 2 on bad input (the message names the file and what is wrong)."""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLUMNS = ["problem", "index", "seed", "time", "nodes", "iterations", "primitives", "best_time", "planner", "parameters"]
# the snapshots of cirrt_scaling: 0.01 s * 10^(k/10)
CHECKPOINTS = [0.01 * 10 ** (k / 10) for k in range(0, 36)]
TABLE_TIMES = [0.1, 1.0, 10.0, 30.0]


def fail(message):
    print("plot_convergence.py: " + message, file=sys.stderr)
    sys.exit(2)


def read_runs(path):
    runs = {}
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            if reader.fieldnames != COLUMNS:
                fail(f"{path}: expected the columns {','.join(COLUMNS)}, got {reader.fieldnames}")
            for line, row in enumerate(reader, start=2):
                try:
                    key = (row["problem"], row["planner"], "defaults" if row["parameters"] == "-" else row["parameters"])
                    runs.setdefault(key, {}).setdefault(int(row["seed"]), []).append(
                        (float(row["time"]), float(row["best_time"])))
                except (TypeError, ValueError):
                    fail(f"{path}: line {line}: not a number in {row}")
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    if not runs:
        fail(f"{path}: no rows")
    return runs


def read_best_known(path):
    best = {}
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            if reader.fieldnames is None or "problem" not in reader.fieldnames or "best_time" not in reader.fieldnames:
                fail(f"{path}: expected the columns problem,best_time,...")
            for line, row in enumerate(reader, start=2):
                try:
                    best[row["problem"]] = float(row["best_time"])
                except (TypeError, ValueError):
                    fail(f"{path}: line {line}: best_time '{row['best_time']}' is not a number")
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    return best


def at(samples, t):
    """The best time of a run at computation time t (None if the run ended before t)."""
    if samples[-1][0] < t * 0.98:
        return None
    value = math.inf
    for time, best in samples:
        if time <= t * 1.02:
            value = best
    return value


def quantile(values, q):
    """The q-quantile of values (linear interpolation between order statistics; infinities sort last)."""
    values = sorted(values)
    if not values:
        return math.nan
    x = q * (len(values) - 1)
    lo, hi = math.floor(x), math.ceil(x)
    if values[hi] == math.inf:
        return math.inf if x > lo or values[lo] == math.inf else values[lo]
    return values[lo] + (values[hi] - values[lo]) * (x - lo)


def aggregate(runs):
    """{key: [(t, runs, solved, q1, median, q3)]} at every checkpoint that every run of the key reached."""
    out = {}
    for key, seeds in runs.items():
        rows = []
        for t in CHECKPOINTS:
            values = [at(samples, t) for samples in seeds.values()]
            if any(v is None for v in values):
                continue
            rows.append((t, len(values), sum(v < math.inf for v in values), quantile(values, 0.25),
                         quantile(values, 0.5), quantile(values, 0.75)))
        out[key] = rows
    return out


def style(planner, mode):
    """CI red, CE blue; the defaults solid, paper = 1 dashed, threads = N dotted (the defaults with N threads)."""
    colour = "tab:red" if planner.startswith("CI") else "tab:blue"
    if mode == "defaults":
        return colour, "-"
    return (("darkred" if planner.startswith("CI") else "navy"), ":") if mode.startswith("threads=") else (colour, "--")


def draw(stats, best, out_path):
    problems = sorted({key[0] for key in stats})
    columns = min(3, len(problems))
    rows = (len(problems) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(5 * columns, 3.6 * rows), squeeze=False)
    for ax, problem in zip(axes.flat, problems):
        for key in sorted(k for k in stats if k[0] == problem):
            data = [r for r in stats[key] if math.isfinite(r[4])]
            if not data:
                continue
            colour, line = style(key[1], key[2])
            ax.plot([r[0] for r in data], [r[4] for r in data], line, color=colour, label=f"{key[1]} ({key[2]})")
            band = [r for r in data if math.isfinite(r[5])]  # (the quartiles where three quarters have one)
            ax.fill_between([r[0] for r in band], [r[3] for r in band], [r[5] for r in band], color=colour,
                            alpha=0.12)
        if problem in best:
            ax.axhline(best[problem], color="grey", lw=0.8, ls=":", label="best known")
        ax.set_xscale("log")
        ax.set_title(problem)
        ax.set_xlabel("wall time (s)")
        ax.set_ylabel("best trajectory time (s)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    for ax in list(axes.flat)[len(problems):]:
        ax.axis("off")
    fig.suptitle("Convergence: median and quartiles of the best trajectory time (one thread per run unless threads = N)")
    fig.tight_layout()
    fig.savefig(out_path, dpi=110)


def first_solutions(runs):
    """{key: median over the runs of the first snapshot time with a trajectory (infinity for a run without one)}."""
    out = {}
    for key, seeds in runs.items():
        firsts = [next((t for t, b in samples if math.isfinite(b)), math.inf) for samples in seeds.values()]
        out[key] = quantile(firsts, 0.5)
    return out


def table(stats, best, firsts):
    times = sorted({round(r[0], 6) for rows in stats.values() for r in rows})
    shown = [t for t in TABLE_TIMES if any(abs(t - x) / t < 0.02 for x in times)]
    header = ("| problem | planner | mode | runs | first solution (median, s) | " +
              " | ".join(f"median at {t:g} s" for t in shown) + " |")
    lines = [header, "|" + "---|" * (5 + len(shown))]
    for key in sorted(stats):
        cells = []
        for t in shown:
            row = next((r for r in stats[key] if abs(r[0] - t) / t < 0.02), None)
            if row is None:
                cells.append("-")
                continue
            text = f"{row[4]:.3f}" if math.isfinite(row[4]) else "none"
            if key[0] in best and math.isfinite(row[4]):
                text += f" ({row[4] / best[key[0]]:.3f})"
            if row[2] < row[1]:
                text += f", {row[2]}/{row[1]} solved"
            cells.append(text)
        runs = stats[key][0][1] if stats[key] else 0
        first = f"{firsts[key]:.3g}" if math.isfinite(firsts[key]) else "none"
        lines.append(f"| {key[0]} | {key[1]} | {key[2]} | {runs} | {first} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main(argv):
    if len(argv) not in (3, 5) or (len(argv) == 5 and argv[3] != "--aggregate"):
        fail("usage: plot_convergence.py CONVERGENCE.csv BEST_KNOWN.csv OUT.png [--aggregate OUT.csv]")
    runs = read_runs(argv[0])
    best = read_best_known(argv[1])
    stats = aggregate(runs)
    draw(stats, best, argv[2])
    if len(argv) == 5:
        try:
            with open(argv[4], "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["problem", "planner", "mode", "time", "runs", "solved", "q1", "median", "q3"])
                for key in sorted(stats):
                    for r in stats[key]:
                        w.writerow([*key, f"{r[0]:.6g}", r[1], r[2], f"{r[3]:.6g}", f"{r[4]:.6g}", f"{r[5]:.6g}"])
        except OSError as e:
            fail(f"{argv[4]}: {e.strerror}")
    print(table(stats, best, first_solutions(runs)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
