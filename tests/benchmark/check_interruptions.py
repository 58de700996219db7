#!/usr/bin/python3
"""Checks how cirrt_benchmark survives a killed run and an interrupted parent:
1. a worker killed with SIGKILL: the run is recorded with OMPL's crash status, the log still parses into a
   database, and the exit status is 1;
2. SIGINT to the parent: exit status 130, every worker stopped, the scratch directory removed, no log.

Usage: check_interruptions.py CIRRT_BENCHMARK CONFIG.cfg OUTPUT_DIR"""
import glob
import os
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time


def children(pid):
    try:
        with open("/proc/%d/task/%d/children" % (pid, pid)) as f:
            return [int(c) for c in f.read().split()]
    except OSError:
        return []


def wait_for_children(pid, timeout=20.0):
    end = time.time() + timeout
    while time.time() < end:
        c = children(pid)
        if c:
            return c
        time.sleep(0.02)
    raise AssertionError("no worker started")


def runs_in_flight(pid, timeout=30.0):
    """The parent's children that have lived 0.4 s: run workers (each runs for 1 s or more), not the short child
    that checks the planner entries first."""
    end = time.time() + timeout
    while time.time() < end:
        first = set(wait_for_children(pid, timeout))
        time.sleep(0.4)
        alive = [c for c in children(pid) if c in first]
        if alive:
            return alive
    raise AssertionError("no run in flight")


def kill_a_run(pid, sig):
    end = time.time() + 30.0
    while time.time() < end:
        try:
            os.kill(runs_in_flight(pid)[0], sig)
            return
        except ProcessLookupError:
            continue  # it ended just before; take the next
    raise AssertionError("could not kill a run")


def main(argv):
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    tool, config, out = argv[1:]
    os.makedirs(out, exist_ok=True)
    # 1. a killed run: 3 runs of 1 s, one at a time; kill the first worker
    db = os.path.join(out, "killed.db")
    if os.path.exists(db):
        os.remove(db)
    p = subprocess.Popen([tool, config, "--runs", "3", "--time", "1", "--jobs", "1", "--output",
                          os.path.join(out, "killed"), "--db", db], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    kill_a_run(p.pid, signal.SIGKILL)
    stdout, stderr = p.communicate(timeout=120)
    assert p.returncode == 1, (p.returncode, stderr.decode()[-500:])
    assert b"failed" in stderr, stderr.decode()[-500:]
    con = sqlite3.connect(db)
    statuses = [s for (s,) in con.execute("SELECT status FROM runs")]
    crash = [v for (v,) in con.execute("SELECT value FROM enums WHERE name = 'status' AND description = 'Crash'")]
    assert len(statuses) == 3 and crash and statuses.count(crash[0]) >= 1, (statuses, crash)
    assert con.execute("SELECT COUNT(*) FROM progress").fetchone()[0] > 0
    print("killed run: recorded as a crash,", len(statuses), "runs in the database")

    # 2. SIGINT to the parent while runs are in flight
    p = subprocess.Popen([tool, config, "--runs", "4", "--time", "2", "--jobs", "2", "--output",
                          os.path.join(out, "interrupted")], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    workers = runs_in_flight(p.pid)
    os.kill(p.pid, signal.SIGINT)
    _, stderr = p.communicate(timeout=60)
    assert p.returncode == 130, (p.returncode, stderr.decode()[-500:])
    for w in workers:
        assert not os.path.exists("/proc/%d" % w) or open("/proc/%d/stat" % w).read().split()[2] == "Z", w
    left = glob.glob(os.path.join(tempfile.gettempdir(), "cirrt_benchmark.%d.*" % p.pid))
    assert not left, left
    assert not os.path.exists(os.path.join(out, "interrupted", "tiny.log"))
    print("interrupted: exit 130, workers stopped, scratch removed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
