#!/usr/bin/python3
"""The flight benchmark of every problem (make bench-flights): 1 s CIRRTstar plans flown in MuJoCo, nominally and
perturbed, against the flight targets.

Usage: bench_flights.py [TOOLS_DIR] OUT_DIR [--tools DIR] [--seeds N] [--runs N] [--plan-time SEC]
                        [--problems a,b] [--problem-seeds a=N,b=M] [--timeout SEC] [--jobs N] [--per-seed]

TOOLS_DIR (or --tools DIR; default build/release/tools) holds cirrt_plan and cirrt_simulate. The problems are
every benchmark_configs/*.cfg (--problems a,b: those only); a problem whose world file is missing (hall.bt is made
by the build) is skipped with a note; a tool call over --timeout s (default 900) is recorded as an error (hall's
flights, MuJoCo over 3.7 x 10^5 boxes, take over 10 min each: leave it out with --problems). For each problem and
each seed S = 1..N (--problem-seeds a=N: another N for problem a): cirrt_plan CFG --planner cirrtstar --seed S
--time PLAN_TIME, then cirrt_simulate CFG PLAN --seed S (the nominal flight, with its CSV for where the tracking
error peaks) and cirrt_simulate CFG PLAN --perturb --runs R --seed 1000 S (R perturbed flights, seeds 1000 S + i,
none shared between plans). --time plans depend on the machine's speed and load: the same seed may plan otherwise.

Per problem, over the solved seeds:
  planned contacts    the plans' contacts, and how many of them the nominal flights executed within 30 ms and 5 cm:
                      each planned contact (in time order) is paired with the nearest executed contact in time not
                      yet paired, on the same obstacle (the obstacle an executed contact is on: the one whose
                      surface is nearest its point; YAML worlds only: the merged voxel boxes of an OctoMap are no
                      obstacles to match by name), if that one is within the simulator's own window (150 ms, 30 cm)
  unplanned contacts  executed contacts of the nominal flights paired with no planned contact
  tracking error      the nominal flights' RMS (median and max over seeds) and max tracking error
  perturbed success   the perturbed flights' success rate, every seed's runs pooled
Targets (pass when all hold): every planned contact executed within 30 ms and 5 cm, no unplanned contact, every
nominal flight's RMS tracking error <= 5 cm, perturbed success >= 95 %. Prints a Markdown table (--per-seed: and
one row per plan) and writes OUT_DIR/bench_flights.json with every figure (per seed: the contacts, their pairing,
the failures, where the tracking error peaks). Exit status 0 (the figures are the result; the targets are reported,
not enforced), 2 on bad usage."""
import argparse
import concurrent.futures
import csv
import glob
import json
import math
import os
import statistics
import subprocess
import sys
import time

REPO = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
CONFIGS = os.path.join(REPO, "benchmark_configs")
PLANNER = "cirrtstar"

# targets
CONTACT_TIME, CONTACT_DISTANCE = 0.030, 0.05     # s, m: a planned contact executed this close
RMS_TARGET = 0.05                                # m: nominal RMS tracking error
SUCCESS_TARGET = 0.95                            # perturbed flights
# the simulator's own window to pair an executed contact with a planned one (SimulationSettings::contactWindow,
# matchDistance): a contact farther off than this is unplanned, and the planned one missed
PAIR_TIME, PAIR_DISTANCE = 0.15, 0.30
BOOST_WINDOW = 0.3                               # s after a planned contact (the simulator's boost time)


def note(text):
    print(f"bench_flights.py: {text}", file=sys.stderr, flush=True)


def run(command, timeout):
    """(return code, stdout, stderr, seconds); return code None on a timeout."""
    start = time.monotonic()
    try:
        result = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
        return result.returncode, result.stdout, result.stderr, time.monotonic() - start
    except subprocess.TimeoutExpired:
        return None, "", f"timed out after {timeout} s", time.monotonic() - start


def failed(tool, rc, err):
    """The error of a tool call: its exit status and the end of its message."""
    message = err.strip().removeprefix(tool.split()[0] + ": ")[-300:]
    return f"{tool} {'timed out' if rc is None else f'exit {rc}'}: {message}"


def world_path(cfg):
    """The world file a problem file loads (relative to the .cfg's folder), or None."""
    with open(cfg) as f:
        for line in f:
            key, _, value = line.split("#", 1)[0].partition("=")
            if key.strip() == "world":
                return os.path.join(os.path.dirname(cfg), value.strip())
    return None


def distance(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


def surface_distance(obstacle, p):
    """|signed distance| of p from an obstacle of a plan's world (cirrt.trajectory.v1 "world")."""
    kind = obstacle["type"]
    if kind == "box":
        d = [p[i] - obstacle["center"][i] for i in range(3)]
        r = obstacle["rotation"]  # rows of R; the box frame's coordinates are R^T d
        q = [abs(sum(r[i][j] * d[i] for i in range(3))) - obstacle["size"][j] / 2 for j in range(3)]
        outside = math.sqrt(sum(max(x, 0.0) ** 2 for x in q))
        return abs(outside + min(max(q), 0.0))
    if kind == "sphere":
        return abs(distance(p, obstacle["center"]) - obstacle["radius"])
    vertices = obstacle["vertices"]  # a convex hull: the largest signed distance from its faces' planes
    centre = [sum(v[i] for v in vertices) / len(vertices) for i in range(3)]
    best = -math.inf
    for a, b, c in obstacle["triangles"]:
        va, vb, vc = vertices[a], vertices[b], vertices[c]
        u = [vb[i] - va[i] for i in range(3)]
        w = [vc[i] - va[i] for i in range(3)]
        n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
        length = math.sqrt(sum(x * x for x in n)) or 1.0
        n = [x / length for x in n]
        if sum(n[i] * (va[i] - centre[i]) for i in range(3)) < 0:
            n = [-x for x in n]
        best = max(best, sum(n[i] * (p[i] - va[i]) for i in range(3)))
    return abs(best)


def obstacle_at(world, point):
    """The name of the obstacle whose surface is nearest point, and that distance."""
    best = min(((surface_distance(o, point), o.get("name")) for o in world["obstacles"]), default=(math.inf, None))
    return best[1], best[0]


def pair_contacts(planned, executed, by_name):
    """Pairs each planned contact (time order) with the nearest executed one in time not yet paired (same obstacle
    when by_name). Returns (pairs: one dict per planned contact, indices of the unpaired executed contacts)."""
    used = set()
    pairs = []
    for p in sorted(planned, key=lambda c: c["time"]):
        candidates = [k for k, e in enumerate(executed)
                      if k not in used and (not by_name or e.get("obstacle") == p.get("obstacle"))]
        pair = {"planned_time": p["time"], "obstacle": p.get("obstacle"), "executed": None, "dt": None,
                "distance": None, "on_target": False}
        if candidates:
            k = min(candidates, key=lambda k: abs(executed[k]["time"] - p["time"]))
            dt = executed[k]["time"] - p["time"]
            d = distance(executed[k]["point"], p["point"])
            pair.update(dt=dt, distance=d)
            if abs(dt) <= PAIR_TIME and d <= PAIR_DISTANCE:
                used.add(k)
                pair["executed"] = k
                pair["on_target"] = abs(dt) <= CONTACT_TIME and d <= CONTACT_DISTANCE
        pairs.append(pair)
    return pairs, [k for k in range(len(executed)) if k not in used]


def failure_of(r):
    if r.get("failure"):
        return r["failure"].split(" at t =")[0]
    if not r.get("survived", True):
        return "unsurvivable impact"
    if not r.get("reached_goal", True):
        return "did not reach the goal"
    return None


def tracking_profile(csv_path, contact_times):
    """Where the nominal flight's tracking error peaks (time, speed, time since the last planned contact) and the
    RMS within BOOST_WINDOW s after planned contacts against the rest, from cirrt_simulate --csv."""
    try:
        with open(csv_path) as f:
            rows = [(float(r["t"]), float(r["tracking_error"]),
                     math.sqrt(float(r["vx"]) ** 2 + float(r["vy"]) ** 2 + float(r["vz"]) ** 2))
                    for r in csv.DictReader(f) if r["run"] == "0"]
    except (OSError, KeyError, ValueError):
        return None
    if not rows:
        return None
    t, e, v = max(rows, key=lambda r: r[1])
    before = [c for c in contact_times if c <= t]
    after = [r[1] for r in rows if any(0.0 <= r[0] - c <= BOOST_WINDOW for c in contact_times)]
    rest = [r[1] for r in rows if not any(0.0 <= r[0] - c <= BOOST_WINDOW for c in contact_times)]
    rms = lambda values: math.sqrt(sum(x * x for x in values) / len(values)) if values else None
    return {"peak_time": t, "peak_error": e, "peak_speed": v, "max_speed": max(r[2] for r in rows),
            "since_contact": t - max(before) if before else None,
            "rms_after_contacts": rms(after), "rms_elsewhere": rms(rest)}


def load_plan(path, need_world):
    """A plan's JSON; without its tree and world (the last keys: nlohmann writes them sorted) when those are not
    needed and the file is large (an OctoMap world of 10^5 boxes is 200 MB of JSON)."""
    if not need_world and os.path.getsize(path) > 20e6:
        with open(path) as f:
            text = f.read()
        cut = text.rfind('"tree"', 0, text.rfind('"world"') + 1)
        if cut > 0:
            try:
                return json.loads(text[:cut].rstrip().rstrip(",") + "}")
            except ValueError:
                pass
        return json.loads(text)
    with open(path) as f:
        return json.load(f)


def one_seed(tools, problem, cfg, seed, args, by_name):
    """Plans and flies one seed; returns its record."""
    stem = os.path.join(args.out, f"{problem}-{seed}")
    row = {"seed": seed}
    rc, out, err, seconds = run([os.path.join(tools, "cirrt_plan"), cfg, "--planner", PLANNER, "--seed", str(seed),
                                 "--time", str(args.plan_time), "--json", stem + ".plan.json", "--quiet"],
                                args.timeout)
    row["plan_seconds"] = seconds
    if rc != 0 or not os.path.exists(stem + ".plan.json"):
        row.update(solved=False, error=None if rc == 1 else failed("cirrt_plan", rc, err))
        return row
    plan = load_plan(stem + ".plan.json", by_name)
    t0 = plan["segments"][0]["t0"] if plan.get("segments") else 0.0
    planned = [{"time": c["t"] - t0, "point": c["point"], "obstacle": c.get("obstacle"),
                "normal_speed": -sum(a * b for a, b in zip(c["velocity_before"], c["normal"]))}
               for c in plan.get("collisions", [])]
    row.update(solved=True, plan_duration=plan["duration"], jerk_cost=plan.get("jerk_cost"), planned=planned)
    world = plan.get("world") if by_name else None
    if world is not None and world.get("obstacles") is None:
        world = None  # a world of more than 10^4 obstacles is named, not held (its contacts are not matched by name)
    del plan

    simulate = [os.path.join(tools, "cirrt_simulate"), cfg, stem + ".plan.json", "--quiet"]

    def flights(kind, options):
        """The runs of cirrt_simulate with \e options (its JSON: STEM.KIND.json), or None with row["error"] set."""
        path = f"{stem}.{kind}.json"
        rc, out, err, seconds = run(simulate + options + ["--json", path], args.timeout)
        row[kind + "_seconds"] = seconds
        if rc not in (0, 1) or not os.path.exists(path):
            row["error"] = failed("cirrt_simulate" + (" --perturb" if "--perturb" in options else ""), rc, err)
            return None
        with open(path) as f:
            return json.load(f)["runs"]

    nominal = flights("nominal", ["--seed", str(seed), "--csv", stem + ".nominal.csv"])
    if nominal is None:
        return row
    r0 = nominal[0]
    executed = []
    for c in r0["contacts"]:
        e = {"time": c["time"], "point": c["point"], "normal_speed": c["normal_speed"],
             "survivable": c["survivable"], "sim_matched": c.get("planned_time") is not None}
        if world is not None:
            e["obstacle"], e["obstacle_distance"] = obstacle_at(world, c["point"])
        executed.append(e)
    pairs, unplanned = pair_contacts(planned, executed, by_name)
    row["nominal"] = {"success": r0["success"], "reached_goal": r0["reached_goal"], "failure": failure_of(r0),
                      "failure_text": r0.get("failure"), "rms": r0["rms_tracking_error"],
                      "max": r0["max_tracking_error"], "executed": executed, "pairs": pairs,
                      "unplanned": unplanned,
                      "profile": tracking_profile(stem + ".nominal.csv", [p["time"] for p in planned])}
    if not args.keep_csv:
        try:
            os.remove(stem + ".nominal.csv")
        except OSError:
            pass

    runs = flights("perturbed", ["--perturb", "--runs", str(args.runs), "--seed", str(1000 * seed)])
    if runs is None:
        return row
    failures = {}
    for r in runs:
        if not r["success"]:
            failures[failure_of(r) or "failed"] = failures.get(failure_of(r) or "failed", 0) + 1
    row["perturbed"] = {"runs": len(runs), "successes": sum(bool(r["success"]) for r in runs),
                        "failures": failures, "rms": [r["rms_tracking_error"] for r in runs],
                        "max": [r["max_tracking_error"] for r in runs],
                        "contacts": [len(r["contacts"]) for r in runs],
                        "sim_matched": [sum(c.get("planned_time") is not None for c in r["contacts"]) for r in runs]}
    return row


def summarise(problem, rows, seeds, runs):
    """The per-problem figures and targets from its seeds' records."""
    solved = [r for r in rows if r.get("solved")]
    flown = [r for r in solved if "nominal" in r]
    s = {"problem": problem, "seeds": seeds, "solved": len(solved), "flown": len(flown),
         "errors": [f"seed {r['seed']}: {r['error']}" for r in rows if r.get("error")]}
    s["planned_contacts"] = sum(len(r["planned"]) for r in flown)
    s["planned_contacts_all_plans"] = sum(len(r["planned"]) for r in solved)
    s["on_target"] = sum(p["on_target"] for r in flown for p in r["nominal"]["pairs"])
    s["paired"] = sum(p["executed"] is not None for r in flown for p in r["nominal"]["pairs"])
    s["executed_contacts"] = sum(len(r["nominal"]["executed"]) for r in flown)
    s["unplanned"] = sum(len(r["nominal"]["unplanned"]) for r in flown)
    dts = [abs(p["dt"]) for r in flown for p in r["nominal"]["pairs"] if p["executed"] is not None]
    ds = [p["distance"] for r in flown for p in r["nominal"]["pairs"] if p["executed"] is not None]
    s["contact_dt"] = {"median": statistics.median(dts), "max": max(dts)} if dts else None
    s["contact_distance"] = {"median": statistics.median(ds), "max": max(ds)} if ds else None
    s["nominal_success"] = sum(bool(r["nominal"]["success"]) for r in flown)
    s["nominal_failures"] = {f"seed {r['seed']}": r["nominal"]["failure_text"] or r["nominal"]["failure"]
                             for r in flown if not r["nominal"]["success"]}
    rms = [r["nominal"]["rms"] for r in flown]
    s["rms"] = {"median": statistics.median(rms), "max": max(rms)} if rms else None
    s["max_tracking_error"] = max(r["nominal"]["max"] for r in flown) if flown else None
    perturbed = [r["perturbed"] for r in flown if "perturbed" in r]
    total = sum(p["runs"] for p in perturbed)
    s["perturbed_runs"] = total
    s["perturbed_success"] = sum(p["successes"] for p in perturbed) / total if total else None
    failures = {}
    for p in perturbed:
        for k, v in p["failures"].items():
            failures[k] = failures.get(k, 0) + v
    s["perturbed_failures"] = failures
    prms = [x for p in perturbed for x in p["rms"]]
    s["perturbed_rms_median"] = statistics.median(prms) if prms else None
    s["plan_seconds"] = sum(r.get("plan_seconds", 0) for r in rows)
    s["sim_seconds"] = sum(r.get("nominal_seconds", 0) + r.get("perturbed_seconds", 0) for r in rows)
    targets = {"contacts_on_target": s["on_target"] == s["planned_contacts"],
               "no_unplanned_contact": s["unplanned"] == 0,
               "rms_tracking": s["rms"] is not None and s["rms"]["max"] <= RMS_TARGET,
               "perturbed_success": s["perturbed_success"] is not None and s["perturbed_success"] >= SUCCESS_TARGET}
    if not flown:
        targets = {k: False for k in targets}
    s["targets"] = targets
    s["pass"] = all(targets.values())
    return s


def cm(x):
    return f"{x * 100:.1f}" if x is not None else "-"


def print_tables(summaries, rows_by_problem, per_seed, skipped):
    short = {"contacts_on_target": "contacts", "no_unplanned_contact": "unplanned", "rms_tracking": "RMS",
             "perturbed_success": "perturbed"}
    print("| problem | solved / seeds | planned contacts | on target (30 ms, 5 cm) | unplanned | nominal success |"
          " RMS median / max (cm) | max error (cm) | perturbed success (runs) | result |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for s in summaries:
        rms = f"{cm(s['rms']['median'])} / {cm(s['rms']['max'])}" if s["rms"] else "-"
        ps = f"{s['perturbed_success'] * 100:.0f} % ({s['perturbed_runs']})" if s["perturbed_success"] is not None \
            else "-"
        failed = [short[k] for k, ok in s["targets"].items() if not ok]
        verdict = "pass" if s["pass"] else "FAIL: " + ", ".join(failed)
        if not s["flown"]:
            verdict = "not flown: " + (s["errors"][0].split(": ", 1)[-1][:160] if s["errors"] else "no plan")
        print(f"| {s['problem']} | {s['solved']} / {s['seeds']} | {s['planned_contacts_all_plans']} |"
              f" {s['on_target']} |"
              f" {s['unplanned']} | {s['nominal_success']} / {s['flown']} | {rms} | {cm(s['max_tracking_error'])} |"
              f" {ps} | {verdict} |")
    for problem, why in skipped.items():
        print(f"| {problem} | skipped: {why} | | | | | | | | |")
    if not per_seed:
        return
    print()
    print("| problem | seed | plan (s) | contacts planned / on target / unplanned | worst planned contact dt (ms),"
          " distance (cm) | nominal | RMS / max (cm) | peak at t (s), speed (m/s), since contact (s) |"
          " perturbed success | perturbed failures |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for s in summaries:
        for r in rows_by_problem[s["problem"]]:
            if "nominal" not in r:
                why = r.get("error") or "not solved"
                print(f"| {s['problem']} | {r['seed']} | {why} | | | | | | | |")
                continue
            n = r["nominal"]
            on = sum(p["on_target"] for p in n["pairs"])
            pr = n["profile"]
            peak = (f"{pr['peak_time']:.2f}, {pr['peak_speed']:.1f}, "
                    f"{pr['since_contact']:.2f}" if pr['since_contact'] is not None else
                    f"{pr['peak_time']:.2f}, {pr['peak_speed']:.1f}, -") if pr else "-"
            worst = max(n["pairs"], key=lambda p: (p["executed"] is None, abs(p["dt"] or 0) / CONTACT_TIME +
                                                   (p["distance"] or 0) / CONTACT_DISTANCE), default=None)
            if worst is None:
                worst_text = "-"
            elif worst["dt"] is None:
                worst_text = "no contact"
            else:
                worst_text = (f"{worst['dt'] * 1e3:.0f}, {worst['distance'] * 100:.1f}" +
                              ("" if worst["executed"] is not None else " (missed)"))
            p = r.get("perturbed")
            ps = f"{p['successes']} / {p['runs']}" if p else "-"
            pf = ", ".join(f"{k} x{v}" for k, v in p["failures"].items()) if p else "-"
            print(f"| {s['problem']} | {r['seed']} | {r['plan_duration']:.2f} | {len(r['planned'])} / {on} /"
                  f" {len(n['unplanned'])} | {worst_text} | {'ok' if n['success'] else n['failure']} | {cm(n['rms'])} /"
                  f" {cm(n['max'])} | {peak} | {ps} | {pf or '-'} |")


def main(argv):
    parser = argparse.ArgumentParser(prog="bench_flights.py", description=__doc__.split("\n")[0],
                                     usage="%(prog)s [TOOLS_DIR] OUT_DIR [options]")
    parser.add_argument("paths", nargs="+", metavar="PATH", help="[TOOLS_DIR] OUT_DIR")
    parser.add_argument("--tools", help="the folder of cirrt_plan and cirrt_simulate (default build/release/tools)")
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--runs", type=int, default=10, help="perturbed flights per plan")
    parser.add_argument("--plan-time", type=float, default=1.0)
    parser.add_argument("--problems", help="comma-separated problem names (default: every benchmark_configs/*.cfg)")
    parser.add_argument("--problem-seeds", default="", help="per-problem seed counts, e.g. hall=2,forest=5")
    parser.add_argument("--timeout", type=float, default=900, help="seconds per tool call (default 900)")
    parser.add_argument("--jobs", type=int, default=1, help="seeds flown at a time (default 1)")
    parser.add_argument("--per-seed", action="store_true", help="print a row per plan as well")
    parser.add_argument("--keep-csv", action="store_true", help="keep the nominal flights' CSV files")
    args = parser.parse_args(argv)
    if len(args.paths) > 2:
        parser.error("expected [TOOLS_DIR] OUT_DIR")
    if len(args.paths) == 2 and args.tools:
        parser.error("the tools folder given twice (TOOLS_DIR and --tools)")
    tools = args.paths[0] if len(args.paths) == 2 else args.tools or os.path.join(REPO, "build", "release", "tools")
    args.out = args.paths[-1]
    for tool in ("cirrt_plan", "cirrt_simulate"):
        if not os.access(os.path.join(tools, tool), os.X_OK):
            parser.error(f"{os.path.join(tools, tool)}: no such program (give the tools folder: TOOLS_DIR or --tools)")
    if args.seeds < 1 or args.runs < 1 or args.jobs < 1:
        parser.error("--seeds, --runs and --jobs must be at least 1")
    if not args.plan_time > 0 or not args.timeout > 0:
        parser.error("--plan-time and --timeout must be positive")
    available = {os.path.splitext(os.path.basename(p))[0]: p for p in sorted(glob.glob(os.path.join(CONFIGS, "*.cfg")))}
    problems = list(available)
    if args.problems:
        problems = [p.strip() for p in args.problems.split(",") if p.strip()]
        unknown = [p for p in problems if p not in available]
        if unknown or not problems:
            parser.error(f"--problems: unknown {', '.join(unknown) or '(none given)'}; "
                         f"the problems are {', '.join(available)}")
    seeds = {p: args.seeds for p in problems}
    for item in filter(None, (x.strip() for x in args.problem_seeds.split(","))):
        name, _, n = item.partition("=")
        if name not in seeds or not n.isdigit() or int(n) < 1:
            parser.error(f"--problem-seeds: expected NAME=N (N >= 1) for a chosen problem, got {item!r}")
        seeds[name] = int(n)
    os.makedirs(args.out, exist_ok=True)
    tools = os.path.abspath(tools)

    skipped = {}
    tasks = []
    for problem in problems:
        cfg = available[problem]
        world = world_path(cfg)
        if world is None or not os.path.exists(world):
            skipped[problem] = f"world {os.path.basename(world or '?')} missing (made by the build)"
            note(f"{problem}: {skipped[problem]}, skipped")
            continue
        by_name = not world.endswith((".bt", ".ot"))
        tasks += [(problem, cfg, seed, by_name) for seed in range(1, seeds[problem] + 1)]
    rows_by_problem = {p: [] for p in problems if p not in skipped}
    start = time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = {pool.submit(one_seed, tools, problem, cfg, seed, args, by_name): problem
                   for problem, cfg, seed, by_name in tasks}
        for future in concurrent.futures.as_completed(futures):
            problem = futures[future]
            row = future.result()
            rows_by_problem[problem].append(row)
            n = row.get("nominal")
            note(f"{problem} seed {row['seed']}: " + (
                f"contacts {len(row['planned'])}, on target {sum(p['on_target'] for p in n['pairs'])}, unplanned "
                f"{len(n['unplanned'])}, rms {n['rms'] * 100:.1f} cm, nominal {n['failure'] or 'ok'}, perturbed "
                f"{row['perturbed']['successes'] if 'perturbed' in row else '-'}/{args.runs}" if n else
                row.get("error") or "not solved") + f" ({time.monotonic() - start:.0f} s)")
    for rows in rows_by_problem.values():
        rows.sort(key=lambda r: r["seed"])
    summaries = [summarise(p, rows, seeds[p], args.runs) for p, rows in rows_by_problem.items()]
    result = {"settings": {"tools": tools, "planner": PLANNER, "plan_time": args.plan_time, "runs": args.runs,
                           "seeds": seeds, "perturbed_seeds": "1000 * seed + i",
                           "targets": {"contact_time": CONTACT_TIME, "contact_distance": CONTACT_DISTANCE,
                                       "rms_tracking_error": RMS_TARGET, "perturbed_success": SUCCESS_TARGET},
                           "pairing_window": {"time": PAIR_TIME, "distance": PAIR_DISTANCE}},
              "skipped": skipped, "problems": summaries, "seeds": rows_by_problem,
              "wall_seconds": time.monotonic() - start}
    with open(os.path.join(args.out, "bench_flights.json"), "w") as f:
        json.dump(result, f, indent=1)
    print_tables(summaries, rows_by_problem, args.per_seed, skipped)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
