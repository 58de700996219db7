#!/usr/bin/env python3
"""Checks that two Monte Carlo shards partition the runs of the unsharded run: every (planner, seed) of
ALL.csv is in exactly one of A.csv and B.csv, none is in both, and each planner has the unsharded run's seeds
(4 runs of CIRRTstar and of CERRTstar in the test). Usage: check_monte_carlo.py ALL.csv A.csv B.csv"""
import csv
import sys


def runs(path):
    with open(path, newline="") as f:
        return {(row["planner"], int(row["seed"])) for row in csv.DictReader(f)}


def main():
    if len(sys.argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    everything, a, b = (runs(p) for p in sys.argv[1:])
    problems = []
    if a & b:
        problems.append("in both shards: %s" % sorted(a & b))
    if a | b != everything:
        problems.append("the shards' runs %s are not the unsharded run's %s" % (sorted(a | b), sorted(everything)))
    for planner in ("CIRRTstar", "CERRTstar"):
        seeds = sorted(s for p, s in everything if p == planner)
        if len(seeds) != 4:
            problems.append("%s: %d seeds in the unsharded run, expected 4: %s" % (planner, len(seeds), seeds))
    for p in problems:
        print("check_monte_carlo.py: FAILED: " + p, file=sys.stderr)
    if not problems:
        print("check_monte_carlo.py: the shards partition %d runs" % len(everything))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
