#!/usr/bin/python3
"""Checks a Planner Arena database built by cirrt_benchmark --db from tests/data/tiny_benchmark.cfg: every planner,
the run count, cirrt's added run columns, and progress rows for every run (with best cost).

Usage: check_benchmark_db.py DB OMPL_VERSION [PLANNERARENA_PYTHON]
OMPL_VERSION is the version of the OMPL the build found (CMake's ompl_VERSION, e.g. 1.5.2): the log's.
With PLANNERARENA_PYTHON (the python of a virtual environment with plannerarena), the database is also loaded
with plannerarena.database.load_database, as Planner Arena does."""
import sqlite3
import subprocess
import sys

PLANNERS = {"CIRRTstar", "CE-RRT*", "control_SST (jerk)", "geometric_RRTstar"}
COLUMNS = {"trajectory_duration", "jerk_cost", "contacts", "nodes", "collision_nodes", "collision_checks",
           "primitives", "time_to_first_solution", "seed", "solved", "approximate_solution", "status", "time"}


def main(argv):
    if len(argv) not in (3, 4):
        print(__doc__, file=sys.stderr)
        return 2
    db = sqlite3.connect(argv[1])
    planners = {name for (name,) in db.execute("SELECT name FROM plannerConfigs")}
    assert planners == PLANNERS, planners
    columns = {row[1] for row in db.execute("PRAGMA table_info(runs)")}
    assert COLUMNS <= columns, COLUMNS - columns
    for (name, count) in db.execute(
            "SELECT plannerConfigs.name, COUNT(*) FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
            "GROUP BY plannerConfigs.name"):
        assert count == 2, (name, count)
    # our planners solve the tunnel in 0.2 s and report a duration; CE never touches a wall
    for (name, solved, duration, contacts) in db.execute(
            "SELECT plannerConfigs.name, solved, trajectory_duration, contacts FROM runs "
            "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id"):
        if name in ("CIRRTstar", "CE-RRT*"):
            assert solved == 1 and 2.0 < duration < 10.0, (name, solved, duration)
        if name != "CIRRTstar":
            assert contacts == 0, (name, contacts)
    progress_columns = {row[1] for row in db.execute("PRAGMA table_info(progress)")}
    assert {"time", "best_cost"} <= progress_columns, progress_columns
    rows = dict(db.execute("SELECT runid, COUNT(*) FROM progress GROUP BY runid").fetchall())
    runs = [r for (r,) in db.execute("SELECT id FROM runs")]
    assert all(rows.get(r, 0) >= 2 for r in runs), rows
    (version,) = db.execute("SELECT version FROM experiments").fetchone()
    assert version == "OMPL " + argv[2], (version, argv[2])
    if len(argv) == 4:
        code = ("from plannerarena.database import load_database\n"
                "d = load_database(%r)\n"
                "assert d['runs'].height == %d, d['runs'].height\n"
                "print('plannerarena loaded', d['runs'].height, 'runs of', sorted(d['planner_configs']['planner']))\n"
                % (argv[1], len(runs)))
        subprocess.run([argv[3], "-c", code], check=True)
    print("ok:", len(runs), "runs of", sorted(planners))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
