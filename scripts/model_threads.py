#!/usr/bin/python3
"""The model of CIRRTstar's threads on more cores than this machine has (issue 22): with independent trees (the
default, exchange_iterations = 0) the result of N threads after t seconds is the earliest of N one-thread runs
after t seconds, each run s(N) times as fast, where s(N) is one thread's iteration rate among N against alone. The
script takes cirrt_scaling's CSV (make bench-convergence: build/convergence.csv) with one-thread runs (parameters
"-") and two-thread runs (parameters "threads=2"), and prints per problem and planner, at --time t:

  - the measured one-thread median at t and at 2t, and the two-thread median at t;
  - s(2): the two threads' iterations at t over twice one thread's (medians);
  - the model's median for N = 2, 4, 8 and 16 threads: the median over 20000 resamples of the earliest of N
    one-thread runs at t' = s t (t' read from each run's snapshots, the last one at or before it), with s = s(2)
    for every N (no more contention than on two cores: an upper bound on the quality).

Its N = 2 column against the measured two-thread median is the model's check. Runs without a trajectory at t count
as infinitely slow. Usage: model_threads.py CONVERGENCE.csv [--time T] [--seed S]. Exit status 2 on bad input."""
import csv
import math
import random
import statistics
import sys
from collections import defaultdict


def fail(message):
    print("model_threads.py: " + message, file=sys.stderr)
    sys.exit(2)


def parse(argv):
    path, t, seed = None, 1.0, 1
    k = 0
    while k < len(argv):
        if argv[k] in ("--time", "--seed") and k + 1 < len(argv):
            try:
                if argv[k] == "--time":
                    t = float(argv[k + 1])
                else:
                    seed = int(argv[k + 1])
            except ValueError:
                fail(f"{argv[k]}: expected a number, got {argv[k + 1]!r}")
            k += 2
        elif path is None and not argv[k].startswith("--"):
            path = argv[k]
            k += 1
        else:
            fail(f"unexpected argument {argv[k]!r}\n" + __doc__.split("Usage: ")[1])
    if path is None or not t > 0:
        fail("usage: model_threads.py CONVERGENCE.csv [--time T] [--seed S]")
    return path, t, seed


def read(path):
    """(problem, planner, threads) -> seed -> sorted [(time, iterations, best_time)]."""
    runs = defaultdict(lambda: defaultdict(list))
    try:
        with open(path, newline="") as f:
            for line, row in enumerate(csv.DictReader(f), start=2):
                parameters = row.get("parameters")
                if parameters == "-":
                    threads = 1
                elif parameters is not None and parameters.startswith("threads=") and ";" not in parameters:
                    threads = int(parameters.split("=")[1])
                else:
                    continue  # (paper = 1 and other settings are not this model's)
                try:
                    runs[(row["problem"], row["planner"], threads)][int(row["seed"])].append(
                        (float(row["time"]), int(row["iterations"]), float(row["best_time"])))
                except (KeyError, TypeError, ValueError):
                    fail(f"{path}: line {line}: expected the columns of cirrt_scaling's CSV, got {row}")
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    for seeds in runs.values():
        for snapshots in seeds.values():
            snapshots.sort()
    return runs


def at(snapshots, t):
    """The last snapshot at or before t (iterations, best time); None if the run has none."""
    last = None
    for s in snapshots:
        if s[0] > t * 1.02:  # (the snapshots fall a little after their nominal times)
            break
        last = s
    return None if last is None else (last[1], last[2])


def median(values):
    return statistics.median(values) if values else math.nan


def main():
    path, t, seed = parse(sys.argv[1:])
    runs = read(path)
    rng = random.Random(seed)
    print(f"| problem | planner | 1 thread, {t:g} s | 1 thread, {2 * t:g} s | 2 threads, {t:g} s | s(2) | "
          "model N = 2 | N = 4 | N = 8 | N = 16 |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for (problem, planner, threads) in sorted(k for k in runs if k[2] == 1):
        one = runs[(problem, planner, 1)]
        two = runs.get((problem, planner, 2), {})
        single = [at(s, t) for s in one.values()]
        double = [at(s, 2 * t) for s in one.values()]
        pair = [at(s, t) for s in two.values()]
        if any(x is None for x in single + double + pair) or not two:
            continue
        speed = median([p[0] for p in pair]) / (2 * median([x[0] for x in single]))
        # the one-thread runs at t' = speed * t, resampled
        scaled = [at(s, speed * t) for s in one.values()]
        scaled = [x[1] if x is not None else math.inf for x in scaled]
        model = []
        for n in (2, 4, 8, 16):
            model.append(median([min(rng.choice(scaled) for _ in range(n)) for _ in range(20000)]))
        print(f"| {problem} | {planner} | {median([x[1] for x in single]):.3f} | {median([x[1] for x in double]):.3f} "
              f"| {median([p[1] for p in pair]):.3f} | {speed:.2f} | " + " | ".join(f"{m:.3f}" for m in model) + " |")


if __name__ == "__main__":
    main()
