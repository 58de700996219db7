#!/usr/bin/python3
"""Runs the Slurm commands of benchmark_configs/README.md ("Running on a cluster", (b)) on a one-node cluster.

Starts munged, slurmctld and slurmd (Debian's) as plain processes, without systemd, with a generated slurm.conf,
a fresh MUNGE key and free ports in a scratch directory. Takes the documented sbatch script and submit commands
from the README, scaled down: tests/data/tiny_benchmark.cfg instead of the tunnel, 4 array tasks instead of 100,
4 runs per planner instead of 1000. Submits them as documented (the array job, then the merge job that depends on
it), waits for both, and checks that every task and the merge completed with exit code 0 and that the merged
database holds every (planner, seed) run exactly once, one experiment per shard. Stops the daemons and removes
the scratch directory at the end, also on failure (their logs are printed then).

Usage: slurm_cluster_test.py CIRRT_BENCHMARK BENCHMARK_README TINY_CONFIG
Needs root (slurmd runs the jobs as their submitter; it has to be root for that)."""
import os
import re
import shutil
import socket
import sqlite3
import subprocess
import sys
import tempfile
import time

import daemons as servers

PLANNERS = {"CIRRTstar", "CE-RRT*", "control_SST (jerk)", "geometric_RRTstar"}  # tests/data/tiny_benchmark.cfg
TASKS = 4
RUNS = 4  # per planner: one per task
TIMEOUT = 100.0  # seconds, for the whole array and the merge


class Failure(Exception):
    pass


def documented_commands(readme):
    """The sbatch script and the submit commands: the two ```sh blocks after '**(b) Slurm'."""
    text = open(readme).read()
    blocks = re.findall(r"```sh\n(.*?)```", text[text.index("**(b) Slurm"):], re.S)
    if len(blocks) < 2 or "#SBATCH" not in blocks[0] or "sbatch" not in blocks[1]:
        raise Failure("%s: no sbatch script and submit block after '**(b) Slurm'" % readme)
    return blocks[0], blocks[1]


def scaled_down(text, replacements):
    """The documented text with each (old, new) replaced; every old must occur, or the docs have changed under us."""
    for old, new in replacements:
        if old not in text:
            raise Failure("the README's Slurm commands have no '%s' any more: update %s" % (old, __file__))
        text = text.replace(old, new)
    return text


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def slurm_conf(scratch, host):
    node = subprocess.run(["slurmd", "-C"], check=True, capture_output=True, text=True).stdout.splitlines()[0]
    node = re.sub(r"^NodeName=\S+", "NodeName=%s NodeAddr=127.0.0.1" % host, node)
    return "\n".join([
        "ClusterName=cirrt-test",
        "SlurmctldHost=%s(127.0.0.1)" % host,
        "SlurmctldPort=%d" % free_port(),
        "SlurmdPort=%d" % free_port(),
        "SlurmUser=root",
        "AuthType=auth/munge",
        "CredType=cred/munge",
        "AuthInfo=socket=%s/munge.socket" % scratch,
        "StateSaveLocation=%s/state" % scratch,
        "SlurmdSpoolDir=%s/spool" % scratch,
        "SlurmctldPidFile=%s/slurmctld.pid" % scratch,
        "SlurmdPidFile=%s/slurmd.pid" % scratch,
        "SlurmctldLogFile=%s/slurmctld.log" % scratch,
        "SlurmdLogFile=%s/slurmd.log" % scratch,
        "ProctrackType=proctrack/pgid",
        "TaskPlugin=task/none",
        "SwitchType=switch/none",
        "MpiDefault=none",
        "JobAcctGatherType=jobacct_gather/none",
        "AccountingStorageType=accounting_storage/none",
        "JobCompType=jobcomp/none",
        "SchedulerType=sched/builtin",
        "SelectType=select/cons_tres",
        "SelectTypeParameters=CR_CPU_Memory",  # so that the script's --mem-per-cpu is honoured
        "ReturnToService=2",
        "MailProg=/bin/true",
        node + " State=UNKNOWN",
        "PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP",
        ""])


def run(cmd, env, **kw):
    return subprocess.run(cmd, env=env, capture_output=True, text=True, **kw)


def wait_until(what, predicate, timeout):
    end = time.time() + timeout
    while time.time() < end:
        if predicate():
            return
        time.sleep(0.3)
    raise Failure("timed out after %g s waiting for %s" % (timeout, what))


def job_states(job, env):
    """{JobId: (JobState, ExitCode, Reason)} of a job or of every task of an array job."""
    out = run(["scontrol", "-o", "show", "job", job], env).stdout
    states = {}
    for line in out.splitlines():
        fields = dict(f.split("=", 1) for f in line.split() if "=" in f)
        if "JobId" in fields:
            key = (fields["ArrayJobId"] + "_" + fields["ArrayTaskId"]) if "ArrayTaskId" in fields else fields["JobId"]
            states[key] = (fields.get("JobState"), fields.get("ExitCode"), fields.get("Reason"))
    return states


FINAL = {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY", "BOOT_FAIL", "DEADLINE",
         "PREEMPTED"}


def check_database(db_path):
    db = sqlite3.connect(db_path)
    runs = db.execute("SELECT plannerConfigs.name, runs.seed FROM runs "
                      "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id").fetchall()
    expected = {(p, s) for p in PLANNERS for s in range(1, RUNS + 1)}
    seen = {}
    for key in runs:
        seen[key] = seen.get(key, 0) + 1
    twice = sorted(k for k, n in seen.items() if n > 1)
    missing = sorted(expected - set(seen))
    extra = sorted(set(seen) - expected)
    if twice or missing or extra or len(runs) != len(expected):
        raise Failure("merged database %s: %d runs, expected %d; twice: %s; missing: %s; unexpected: %s"
                      % (db_path, len(runs), len(expected), twice, missing, extra))
    (experiments,) = db.execute("SELECT COUNT(*) FROM experiments").fetchone()
    if experiments != TASKS:
        raise Failure("merged database %s: %d experiments, expected one per shard (%d)" % (db_path, experiments, TASKS))
    print("merged database: %d experiments, %d runs, planners %s, seeds 1-%d, each exactly once"
          % (experiments, len(runs), sorted(PLANNERS), RUNS))


def cluster_test(binary, readme, config, scratch, env, daemons):
    host = socket.gethostname().split(".")[0]
    os.makedirs(scratch + "/state")
    os.makedirs(scratch + "/spool")
    with open(env["SLURM_CONF"], "w") as f:
        f.write(slurm_conf(scratch, host))
    subprocess.run(["mungekey", "--create", "--keyfile=%s/munge.key" % scratch], check=True)
    daemons.append(servers.start(
        ["munged", "--foreground", "--force", "--socket=%s/munge.socket" % scratch,
         "--key-file=%s/munge.key" % scratch, "--pid-file=%s/munged.pid" % scratch,
         "--log-file=%s/munged.log" % scratch, "--seed-file=%s/munged.seed" % scratch], scratch + "/munged.err"))
    wait_until("munged's socket", lambda: os.path.exists(scratch + "/munge.socket"), 10)
    daemons.append(servers.start(["slurmctld", "-D"], scratch + "/slurmctld.err", env=env))
    daemons.append(servers.start(["slurmd", "-D"], scratch + "/slurmd.err", env=env))
    for d in daemons:
        time.sleep(0.1)
        if d.poll() is not None:
            raise Failure("%s exited with status %d at start" % (d.args[0], d.returncode))
    wait_until("the node to be idle",
               lambda: run(["sinfo", "-h", "-N", "-o", "%T"], env).stdout.strip() == "idle", 30)

    script, submit = documented_commands(readme)
    script = scaled_down(script, [("build/release/tools/cirrt_benchmark", binary),
                                  ("benchmark_configs/tunnel.cfg", config),
                                  ("--array=0-99", "--array=0-%d" % (TASKS - 1)),
                                  ("--runs 1000", "--runs %d" % RUNS),
                                  ("${SLURM_ARRAY_TASK_ID}/100", "${SLURM_ARRAY_TASK_ID}/%d" % TASKS)])
    submit = scaled_down(submit, [("tunnel.shard-*-of-100.log", "tiny.shard-*-of-%d.log" % TASKS),
                                  ("results/tunnel.db", "results/tiny.db")])
    work = scratch + "/submit"
    os.makedirs(work)
    with open(work + "/bench-tunnel.sbatch", "w") as f:
        f.write(script)
    with open(work + "/submit.sh", "w") as f:
        f.write("set -e\n" + submit + 'echo "array job $jobid"\n')
    start = time.time()
    out = run(["bash", "submit.sh"], env, cwd=work)
    print(out.stdout + out.stderr, end="")
    array = re.search(r"^array job (\d+)$", out.stdout, re.M)
    merge = re.search(r"^Submitted batch job (\d+)$", out.stdout, re.M)
    if out.returncode != 0 or not array or not merge:
        raise Failure("the README's submit commands failed (exit status %d)" % out.returncode)
    array, merge = array.group(1), merge.group(1)

    def merged():
        state = job_states(merge, env).get(merge)
        if state and state[2] == "DependencyNeverSatisfied":
            raise Failure("the merge job's dependency can never be satisfied: a task failed: %s"
                          % job_states(array, env))
        return state is not None and state[0] in FINAL
    wait_until("the array job and the merge job", merged, TIMEOUT)
    print("array job and merge job done in %.1f s" % (time.time() - start))
    tasks = job_states(array, env)
    print("tasks:", tasks)
    if len(tasks) != TASKS or any(s[:2] != ("COMPLETED", "0:0") for s in tasks.values()):
        raise Failure("expected %d array tasks COMPLETED with exit code 0:0, got %s" % (TASKS, tasks))
    state = job_states(merge, env)[merge]
    if state[:2] != ("COMPLETED", "0:0"):
        raise Failure("merge job %s: %s" % (merge, state))
    shards = sorted(os.listdir(work + "/results"))
    expected = ["tiny.db"] + ["tiny.shard-%d-of-%d.log" % (i, TASKS) for i in range(TASKS)]
    if shards != expected:
        raise Failure("results/ holds %s, expected %s" % (shards, expected))
    check_database(work + "/results/tiny.db")


def stop(daemons, env, scratch, failed):
    if os.path.exists(env["SLURM_CONF"]):
        run(["scancel", "--user", "root"], env, timeout=10)
    for d in reversed(daemons):
        servers.stop(d)
    if failed:
        for name in ("munged.log", "munged.err", "slurmctld.log", "slurmctld.err", "slurmd.log", "slurmd.err"):
            path = os.path.join(scratch, name)
            if os.path.exists(path):
                print("---- %s (last lines)" % name)
                print("".join(open(path, errors="replace").readlines()[-30:]), end="")
        for root, _, files in os.walk(scratch + "/submit"):
            for name in files:
                if name.endswith(".out"):
                    print("---- job output %s" % name)
                    print(open(os.path.join(root, name), errors="replace").read(), end="")
    shutil.rmtree(scratch, ignore_errors=True)


def main(argv):
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    if os.geteuid() != 0:
        print("FAIL: this test needs root: slurmd must be root to run jobs as their submitter", file=sys.stderr)
        return 1
    for tool in ("munged", "mungekey", "slurmctld", "slurmd", "sbatch", "scontrol", "ompl_benchmark_statistics"):
        if shutil.which(tool) is None:
            print("FAIL: no %s: scripts/install-deps.sh installs it" % tool, file=sys.stderr)
            return 1
    binary, readme, config = (os.path.abspath(a) for a in argv[1:])
    scratch = tempfile.mkdtemp(prefix="cirrt-slurm-")  # short: munged's socket path must fit in 108 bytes
    env = dict(os.environ, SLURM_CONF=scratch + "/slurm.conf")
    daemons = []
    failed = True
    servers.raise_on_sigterm(Failure)
    try:
        cluster_test(binary, readme, config, scratch, env, daemons)
        failed = False
    except (Failure, subprocess.SubprocessError, OSError, sqlite3.Error) as e:
        print("FAIL: %s" % e, file=sys.stderr)
    finally:
        stop(daemons, env, scratch, failed)
    if not failed:
        print("PASS: the README's Slurm array job and merge job")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
