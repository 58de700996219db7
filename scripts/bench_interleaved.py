#!/usr/bin/python3
"""Two builds of the planner on the same runs, interleaved: for each problem and seed, cirrt_scaling of build A and of
build B one after the other (the order alternating by seed), one run at a time, so that the machine's speed swings
reach both alike. Prints, per problem and planner, the medians of the best trajectory time at the end and of the
iterations per second, and B's ratios to A (a refactoring that changes no plan should show ratios within noise).

Usage: bench_interleaved.py TOOLS_A LIB_A TOOLS_B LIB_B [--time SEC] [--seeds N] [--problems a,b,...]
                            [--planners cirrtstar,cerrtstar] [--csv FILE]
  TOOLS_X  a build's tools folder (cirrt_scaling), LIB_X the folder of its libcirrt (LD_LIBRARY_PATH), or '-'
Exit status: 0 done, 1 a run failed, 2 bad usage."""
import argparse
import csv
import os
import statistics
import subprocess
import sys
import tempfile

CONFIGS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "benchmark_configs")
PROBLEMS = "tunnel,gap,corridor3d,forest,hysst_tunnel,room,pillars,hall"


def run(tools, lib, problem, planner, seed, seconds, scratch):
    out = os.path.join(scratch, "run.csv")
    if os.path.exists(out):
        os.remove(out)
    env = dict(os.environ)
    if lib != "-":
        env["LD_LIBRARY_PATH"] = lib
    command = [os.path.join(tools, "cirrt_scaling"), os.path.join(CONFIGS, problem + ".cfg"), "--planner", planner,
               "--index", "default", "--time", str(seconds), "--seed", str(seed), "--csv", out]
    result = subprocess.run(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if result.returncode != 0:
        raise RuntimeError("%s exited %d:\n%s" % (" ".join(command), result.returncode, result.stdout))
    with open(out, newline="") as f:
        last = list(csv.DictReader(f))[-1]
    return float(last["best_time"]), float(last["iterations"]) / float(last["time"])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("tools_a")
    parser.add_argument("lib_a")
    parser.add_argument("tools_b")
    parser.add_argument("lib_b")
    parser.add_argument("--time", type=float, default=1.0)
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--problems", default=PROBLEMS)
    parser.add_argument("--planners", default="cirrtstar,cerrtstar")
    parser.add_argument("--csv")
    a = parser.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as scratch:
        for problem in a.problems.split(","):
            for planner in a.planners.split(","):
                for seed in range(1, a.seeds + 1):
                    builds = [("A", a.tools_a, a.lib_a), ("B", a.tools_b, a.lib_b)]
                    for name, tools, lib in builds if seed % 2 else reversed(builds):
                        try:
                            best, rate = run(tools, lib, problem, planner, seed, a.time, scratch)
                        except RuntimeError as e:
                            print(e, file=sys.stderr)
                            return 1
                        rows.append((problem, planner, seed, name, best, rate))
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(["problem", "planner", "seed", "build", "best_time", "iterations_per_second"])
            w.writerows(rows)
    print("| problem | planner | A: median best (s) | B: median best (s) | ratio | A: iterations/s | B: iterations/s "
          "| ratio |")
    print("|---|---|---|---|---|---|---|---|")
    for problem in a.problems.split(","):
        for planner in a.planners.split(","):
            pick = lambda build, k: [r[k] for r in rows if r[0] == problem and r[1] == planner and r[3] == build]
            best_a, best_b = statistics.median(pick("A", 4)), statistics.median(pick("B", 4))
            rate_a, rate_b = statistics.median(pick("A", 5)), statistics.median(pick("B", 5))
            print("| %s | %s | %.3f | %.3f | %.3f | %.0f | %.0f | %.3f |" % (
                problem, planner, best_a, best_b, best_b / best_a, rate_a, rate_b, rate_b / rate_a))
    return 0


if __name__ == "__main__":
    sys.exit(main())
