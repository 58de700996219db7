#!/usr/bin/python3
"""The plans of every benchmark problem against a recorded oracle: cirrt_plan with a seed and an iteration budget
writes, for each case of tests/data/plan_oracle.csv (a problem, a planner, a thread count, exchanges between the
threads or none), its plan file (--json); the SHA-256 of that file must be the recorded one, so that a change that
should not change any plan (a refactoring) changes none, byte for byte.

Usage: check_plan_oracle.py TOOLS_DIR CONFIG_DIR ORACLE.csv [--record] [--only NAME[,NAME...]]
  --record   write ORACLE.csv from this build's plans instead of checking them (the cases stay those listed below)
  --only     only the cases of these problems
Exit status: 0 every plan as recorded, 1 a plan differs or a run failed, 2 bad usage."""
import csv
import hashlib
import os
import subprocess
import sys
import tempfile

SEED = 1
ITERATIONS = {"pillars": 4000}  # the iteration budget of each problem (default 2000): each case has a trajectory
# (problem, planner, threads, exchange_iterations): both planners with 1 and 2 threads everywhere, and exchanges
# between the threads where refinement and restarts are busiest
PROBLEMS = ["tunnel", "gap", "corridor3d", "forest", "hysst_tunnel", "room", "pillars", "hall"]
CASES = [(p, pl, t, 0) for p in PROBLEMS for pl in ("cirrtstar", "cerrtstar") for t in (1, 2)] + [
    ("tunnel", "cirrtstar", 2, 100),
    ("hysst_tunnel", "cirrtstar", 2, 100),
    ("forest", "cirrtstar", 2, 100),
]


def problem_file(config_dir, problem, exchange, scratch):
    """The problem's file, or a copy of it whose planner entry exchanges every \\e exchange iterations."""
    path = os.path.join(config_dir, problem + ".cfg")
    if exchange == 0:
        return path
    lines = []
    with open(path) as f:
        for line in f:
            key = line.split("=", 1)[0].strip()
            if key in ("world",):
                line = "world = %s\n" % os.path.join(config_dir, line.split("=", 1)[1].strip())
            lines.append(line)
            if key == "cirrtstar" and line.strip().startswith("cirrtstar ="):
                lines.append("cirrtstar.exchange_iterations = %d\n" % exchange)
    copy = os.path.join(scratch, "%s-exchange%d.cfg" % (problem, exchange))
    with open(copy, "w") as f:
        f.writelines(lines)
    return copy


def iterations(problem):
    return ITERATIONS.get(problem, 2000)


def plan_hash(tools, config_dir, case, scratch):
    problem, planner, threads, exchange = case
    plan = os.path.join(scratch, "plan.json")
    command = [os.path.join(tools, "cirrt_plan"), problem_file(config_dir, problem, exchange, scratch),
               "--planner", planner, "--seed", str(SEED), "--iterations", str(iterations(problem)), "--time", "1000",
               "--threads", str(threads), "--json", plan, "--quiet"]
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if result.returncode != 0 or not os.path.exists(plan):
        raise RuntimeError("%s exited %d without a plan:\n%s" % (" ".join(command), result.returncode, result.stdout))
    # a plan of a map names the map's file by its absolute path ("world.file.path"): the checkout's folder is
    # hashed as <configs>, so that the record holds on any machine
    with open(plan, "rb") as f:
        data = f.read().replace(os.path.abspath(config_dir).encode() + b"/", b"<configs>/")
    os.remove(plan)
    return hashlib.sha256(data).hexdigest()


def main(argv):
    args = argv[1:]
    record = "--record" in args
    args = [a for a in args if a != "--record"]
    only = None
    if "--only" in args:
        i = args.index("--only")
        if i + 1 >= len(args):
            print(__doc__, file=sys.stderr)
            return 2
        only = set(args[i + 1].split(","))
        del args[i:i + 2]
    if len(args) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    tools, config_dir, oracle = args
    config_dir = os.path.abspath(config_dir)
    key = lambda case: "%s,%s,%d,%d" % case
    recorded = {}
    if not record:
        with open(oracle, newline="") as f:
            for row in csv.DictReader(f):
                recorded["%s,%s,%s,%s" % (row["problem"], row["planner"], row["threads"], row["exchange"])] = row
    rows, failed = [], 0
    with tempfile.TemporaryDirectory() as scratch:
        for case in CASES:
            if only is not None and case[0] not in only:
                continue
            try:
                digest = plan_hash(tools, config_dir, case, scratch)
            except RuntimeError as e:
                print("FAILED %s: %s" % (key(case), e))
                failed += 1
                continue
            rows.append(list(case) + [SEED, iterations(case[0]), digest])
            if record:
                print("recorded %s %s" % (key(case), digest))
                continue
            want = recorded.get(key(case))
            if want is None or int(want["seed"]) != SEED or int(want["iterations"]) != iterations(case[0]):
                print("FAILED %s: not in %s for seed %d and %d iterations" % (key(case), oracle, SEED,
                                                                               iterations(case[0])))
                failed += 1
            elif want["sha256"] != digest:
                print("FAILED %s: plan file %s, recorded %s" % (key(case), digest, want["sha256"]))
                failed += 1
            else:
                print("same   %s" % key(case))
    ran = len(rows)
    if record and only is not None and os.path.exists(oracle):
        # --only with --record: the other problems' rows are kept as recorded
        with open(oracle, newline="") as f:
            kept = [[r["problem"], r["planner"], r["threads"], r["exchange"], r["seed"], r["iterations"], r["sha256"]]
                    for r in csv.DictReader(f) if r["problem"] not in only]
        order = {key(case): k for k, case in enumerate(CASES)}
        rows = sorted(kept + rows, key=lambda r: order.get("%s,%s,%s,%s" % tuple(r[:4]), len(order)))
    if record:
        with open(oracle, "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(["problem", "planner", "threads", "exchange", "seed", "iterations", "sha256"])
            w.writerows(rows)
    print("%d passed, %d failed" % (ran - (0 if record else failed), failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
