#!/usr/bin/python3
"""Markdown table of Planner Arena databases made by cirrt_benchmark --db, one database per time budget:
planner x budget -> runs solved (exactly), median and quartiles of the trajectory duration of the solved runs,
median time to the first solution of the solved runs, median node count.

Usage: benchmark_table.py BUDGET=DB [BUDGET=DB ...]     e.g. benchmark_table.py 0.1=t0.1.db 1=t1.db"""
import sqlite3
import sys


def quantile(values, q):
    """Linear interpolation between order statistics (numpy's default)."""
    if not values:
        return float("nan")
    v = sorted(values)
    x = q * (len(v) - 1)
    i = int(x)
    return v[i] if i + 1 >= len(v) else v[i] + (x - i) * (v[i + 1] - v[i])


def main(argv):
    pairs = []
    for arg in argv[1:]:
        if "=" not in arg:
            print(__doc__, file=sys.stderr)
            return 2
        budget, path = arg.split("=", 1)
        pairs.append((budget, path))
    if not pairs:
        print(__doc__, file=sys.stderr)
        return 2
    rows = {}
    order = []
    for budget, path in pairs:
        try:
            db = sqlite3.connect("file:%s?mode=ro" % path, uri=True)
            runs = db.execute(
                "SELECT experiments.name, plannerConfigs.name, runs.solved, runs.trajectory_duration, runs.nodes, "
                "runs.time_to_first_solution "
                "FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
                "JOIN experiments ON runs.experimentid = experiments.id").fetchall()
        except sqlite3.Error as e:
            print("benchmark_table.py: %s: %s" % (path, e), file=sys.stderr)
            return 2
        for problem, planner, solved, duration, nodes, first in runs:
            # one row per problem and planner (a database may hold several problems)
            name = planner if len({r[0] for r in runs}) == 1 else "%s: %s" % (problem, planner)
            if name not in order:
                order.append(name)
            r = rows.setdefault((name, budget), {"n": 0, "solved": 0, "durations": [], "nodes": [], "first": []})
            r["n"] += 1
            if solved:
                r["solved"] += 1
                if duration is not None:
                    r["durations"].append(float(duration))
                if first is not None:
                    r["first"].append(float(first))
            if nodes is not None:
                r["nodes"].append(float(nodes))
    print("| planner | budget (s) | solved | trajectory time: median [quartiles] (s) | first solution: median (s) "
          "| nodes (median) |")
    print("|---|---|---|---|---|---|")
    for name in order:
        for budget, _ in pairs:
            r = rows.get((name, budget))
            if r is None:
                continue
            d = r["durations"]
            times = ("%.2f [%.2f, %.2f]" % (quantile(d, 0.5), quantile(d, 0.25), quantile(d, 0.75))) if d else "-"
            first = ("%.3g" % quantile(r["first"], 0.5)) if r["first"] else "-"
            print("| %s | %s | %d %% (%d/%d) | %s | %s | %.0f |" % (name, budget, round(100.0 * r["solved"] / r["n"]),
                                                                   r["solved"], r["n"], times, first,
                                                                   quantile(r["nodes"], 0.5)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
