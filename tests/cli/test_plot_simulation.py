#!/usr/bin/python3
"""Checks demos/plot_simulation.py on synthetic simulator output: a plan of the gap problem (written by cirrt_plan),
a SIM.json of three runs and a SIM.csv whose executed paths are the planned one offset by a few centimetres. The
script must draw one case and two cases of three runs each (exit status 0, a PNG of a plausible size in pixels
with the paths and the executed contacts drawn), and refuse bad input with exit status 2 and a message naming the file
and the key or column, writing no image; an image it cannot write is exit status 1.

Usage: test_plot_simulation.py PLOT_SCRIPT CIRRT_PLAN_BINARY PROBLEM_DIR
Exit status: 0 every check passed, 1 a check failed (each failure on stderr), 2 bad usage."""
import copy
import csv
import json
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
import numpy as np  # noqa: E402

PROG = "test_plot_simulation.py"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
HEADER = ("run,t,x,y,z,vx,vy,vz,ref_x,ref_y,ref_z,plan_x,plan_y,plan_z,tracking_error,roll,pitch,yaw,wx,wy,wz,"
          "thrust,contact,boost").split(",")
STEP = 0.002  # s, the controller's step
OFFSETS = [0.03, 0.05, -0.04]  # m, the executed paths' offset from the plan, per run


def planned_position(plan, t):
    for s in plan["segments"]:
        if t <= s["t1"] or s is plan["segments"][-1]:
            tau = min(max(t, s["t0"]), s["t1"]) - s["t0"]
            return np.array([np.polynomial.polynomial.polyval(tau, c) for c in s["coefficients"]])


def synthetic_simulation(plan, plan_path):
    """SIM.json and the rows of SIM.csv: three runs along the plan, offset by OFFSETS; run 1 misses the goal."""
    duration = plan["duration"] + 0.5
    times = np.arange(0.0, duration, STEP)
    rows, runs = [], []
    for k, offset in enumerate(OFFSETS):
        errors = []
        for t in times:
            ref = planned_position(plan, t)
            wobble = np.array([offset, offset * np.sin(3 * t), 0.0])
            p = ref + wobble
            errors.append(float(np.linalg.norm(wobble)))
            rows.append([k, round(t, 6), *p, 0, 0, 0, *ref, *ref, errors[-1], 0, 0, 0, 0, 0, 0, 9.81, 0, 0])
        contacts = [{"time": c["t"] + 0.004 * (k + 1), "position": list(np.array(c["position"]) + [offset, 0, 0]),
                     "point": c["point"],
                     "normal": c["normal"], "normal_speed": 2.0, "planned_time": c["t"], "survivable": True,
                     "sensed_time": c["t"] + 0.006} for c in plan["collisions"]]
        rms = float(np.sqrt(np.mean(np.square(errors))))
        runs.append({"seed": k + 1, "reached_goal": k != 1, "survived": True, "success": k != 1,
                     "failure": "did not reach the goal" if k == 1 else None, "final_position_error": abs(offset),
                     "final_speed": 0.02, "duration": duration, "goal_time": plan["duration"] if k != 1 else None,
                     "max_tracking_error": max(errors), "rms_tracking_error": rms,
                     "restitution": 0.43, "kappa": 0.2, "contacts": contacts,
                     "replans": [{"time": contacts[0]["time"] + 0.05, "solved": True, "duration": 2.1}]})
    sim = {"format": "cirrt.simulation.v1", "problem": "gap.cfg", "problem_name": "gap", "plan": plan_path,
           "settings": {"step": STEP}, "runs": runs,
           "summary": {"runs": len(runs), "success_rate": 2 / 3, "reached_goal_rate": 2 / 3,
                       "max_tracking_error": {"median": 0.05, "p95": 0.06},
                       "rms_tracking_error": {"median": 0.04, "p95": 0.05}}}
    return sim, rows


def write_json(path, doc):
    with open(path, "w") as f:
        json.dump(doc, f)
    return path


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    return path


class Checker:
    def __init__(self, script, directory):
        self.script, self.dir, self.failures = script, directory, []

    def fail(self, what):
        self.failures.append(what)
        print(f"{PROG}: FAILED: {what}", file=sys.stderr)

    def run(self, name, args, status, message=None):
        """Runs the script on `args` writing NAME.png; checks the exit status and the message; the image's path."""
        out = os.path.join(self.dir, name + ".png")
        result = subprocess.run([sys.executable, self.script, out, *args], capture_output=True, text=True,
                                timeout=300)
        text = result.stdout + result.stderr
        if result.returncode != status:
            self.fail(f"{name}: exit status {result.returncode}, expected {status}: {text.strip()[-600:]}")
        elif message is not None and message not in text:
            self.fail(f"{name}: the message does not name {message!r}: {text.strip()[-600:]}")
        elif status != 0 and os.path.exists(out):
            self.fail(f"{name}: wrote {out} though it failed")
        else:
            print(f"{PROG}: ok: {name}")
        return out

    def png(self, name, path, min_size, max_size):
        """`path` is a PNG of min_size..max_size (width, height) pixels whose x-y panels show the planned and the
        executed paths and the executed contacts; the image's size (height, width)."""
        try:
            with open(path, "rb") as f:
                signature = f.read(8)
            if signature != PNG_SIGNATURE:
                self.fail(f"{name}: {path} does not start with the PNG signature")
                return None
            image = matplotlib.image.imread(path)
        except (OSError, ValueError) as e:
            self.fail(f"{name}: cannot read {path}: {e}")
            return None
        height, width = image.shape[:2]
        if not (min_size[0] <= width <= max_size[0] and min_size[1] <= height <= max_size[1]):
            self.fail(f"{name}: {width} x {height} pixels, expected {min_size} to {max_size}")
        plane = image[:int(0.8 * height), :int(0.45 * width), :3]  # the x-y panels, not the legend

        def pixels(color):
            return int(np.all(np.abs(plane - color) < 0.08, axis=2).sum())

        found = {"planned blue": pixels([0.122, 0.467, 0.706]), "executed orange": pixels([1.0, 0.498, 0.055]),
                 "executed contacts' red": pixels([1.0, 0.0, 0.0])}
        if min(found.values()) < 50:
            self.fail(f"{name}: too few pixels in the x-y panels: {found}")
        return height, width


def main(argv):
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    script, binary, problems = argv[1:]
    with tempfile.TemporaryDirectory(prefix="plot_simulation_test.") as d:
        plan_path = os.path.join(d, "plan.json")
        made = subprocess.run([binary, os.path.join(problems, "gap.cfg"), "--seed", "1", "--iterations", "3000",
                               "--json", plan_path], capture_output=True, text=True, timeout=300)
        if made.returncode != 0:
            print(f"{PROG}: FAILED: cirrt_plan exit status {made.returncode}: {made.stderr.strip()}", file=sys.stderr)
            return 1
        with open(plan_path) as f:
            plan = json.load(f)
        if not plan["solved"] or not plan["collisions"]:
            print(f"{PROG}: FAILED: the gap plan is unsolved or has no contact", file=sys.stderr)
            return 1
        sim, rows = synthetic_simulation(plan, plan_path)
        sim_path = write_json(os.path.join(d, "sim.json"), sim)
        csv_path = write_csv(os.path.join(d, "sim.csv"), HEADER, rows)
        case = ["--case", "gap", plan_path, sim_path, csv_path]
        check = Checker(script, d)

        # one case of one run (the gap's world is 6 m x 4 m: about 1700 x 730 pixels at 150 dpi)
        one = check.png("one_case", check.run("one_case", case, 0), (1200, 500), (2400, 1200))
        # two cases of three runs, with a title: twice as tall
        two = check.png("two_cases", check.run("two_cases", case + ["--case", "again", plan_path, sim_path,
                                                                    csv_path, "--runs", "3", "--title", "gap"], 0),
                        (1200, 1000), (2400, 2400))
        if one and two and not 1.6 * one[0] < two[0] < 2.6 * one[0]:
            check.fail(f"two cases are {two[0]} pixels tall, one case {one[0]}")

        # bad input: exit status 2, the file and the key or column named
        def bad_sim(name, change):
            doc = copy.deepcopy(sim)
            change(doc)
            return write_json(os.path.join(d, name + ".json"), doc)

        wrong_format = bad_sim("wrong_format", lambda doc: doc.update(format="cirrt.simulation.v0"))
        no_contacts = bad_sim("no_contacts", lambda doc: doc["runs"][0].pop("contacts"))
        no_point = bad_sim("no_position", lambda doc: doc["runs"][0]["contacts"][0].pop("position"))
        no_summary = bad_sim("no_summary", lambda doc: doc.pop("summary"))
        no_column = write_csv(os.path.join(d, "no_column.csv"), HEADER[:14] + HEADER[15:],
                              [r[:14] + r[15:] for r in rows[:50]])
        not_number = write_csv(os.path.join(d, "not_number.csv"), HEADER,
                               [rows[0], rows[1][:2] + ["abc"] + rows[1][3:]])
        no_rows = write_csv(os.path.join(d, "no_rows.csv"), HEADER, [])
        bad_plan = write_json(os.path.join(d, "bad_plan.json"), dict(plan, format="cirrt.trajectory.v0"))
        missing = os.path.join(d, "missing.json")
        for name, args, message in [
                ("missing_sim", ["--case", "gap", plan_path, missing, csv_path], "missing.json"),
                ("missing_csv", ["--case", "gap", plan_path, sim_path, missing], "missing.json"),
                ("wrong_format", ["--case", "gap", plan_path, wrong_format, csv_path], "wrong_format.json': format"),
                ("missing_key", ["--case", "gap", plan_path, no_contacts, csv_path],
                 "no_contacts.json': runs[0].contacts: missing"),
                ("missing_position", ["--case", "gap", plan_path, no_point, csv_path],
                 "no_position.json': runs[0].contacts[0].position: missing"),
                ("missing_summary", ["--case", "gap", plan_path, no_summary, csv_path, "--runs", "2"],
                 "no_summary.json': summary: missing"),
                ("missing_column", ["--case", "gap", plan_path, sim_path, no_column],
                 "no_column.csv': column 'tracking_error': missing"),
                ("not_a_number", ["--case", "gap", plan_path, sim_path, not_number],
                 "not_number.csv': line 3: column 'x'"),
                ("no_rows", ["--case", "gap", plan_path, sim_path, no_rows], "no_rows.csv': column 'run': no rows"),
                ("plan_format", ["--case", "gap", bad_plan, sim_path, csv_path], "bad_plan.json': format"),
                ("short_case", ["--case", "gap", plan_path, sim_path], "--case"),
                ("no_case", [], "--case"),
                ("zero_runs", case + ["--runs", "0"], "--runs: expected an integer >= 1, got '0'"),
                ("bad_runs", case + ["--runs", "x"], "--runs: expected an integer >= 1, got 'x'")]:
            check.run(name, args, 2, message)
        # an image that cannot be written: exit status 1
        check.run(os.path.join("no_such_directory", "unwritable"), case, 1, "cannot write")
    if not check.failures:
        print(f"{PROG}: plot_simulation.py passed every check")
    return 1 if check.failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
