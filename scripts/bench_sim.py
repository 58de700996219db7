#!/usr/bin/python3
"""The flight benchmark of issue 13 (make bench-sim): plans of tunnel.cfg and gap.cfg flown in MuJoCo.

Usage: bench_sim.py BUILD_DIR OUT_DIR [--seeds N] [--runs N] [--plan-time SEC] [--perturbed-seeds K]

For each problem and planner (cirrtstar, cerrtstar) and each seed 1..N: cirrt_plan for --plan-time seconds, then
cirrt_simulate nominally (does it reach the goal; is the first executed contact within 30 ms and 5 cm of the
planned one), then --runs perturbed flights without and with replanning (for the first K seeds' plans). Prints a Markdown table and writes
OUT_DIR/bench_sim.json with every figure. Exit status 0 (the figures are the result; targets are reported, not
enforced), 2 on bad usage."""
import argparse
import json
import os
import subprocess
import sys

PROBLEMS = ["tunnel", "gap"]
PLANNERS = ["cirrtstar", "cerrtstar"]


def run(command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode not in (0, 1):
        sys.exit(f"bench_sim.py: {' '.join(command)} failed ({result.returncode}): {result.stderr.strip()}")
    return result


def first_contact_match(sim, plan):
    """(time error s, distance m) of the first executed contact to the first planned one, or None."""
    planned = plan.get("collisions", [])
    contacts = sim["runs"][0]["contacts"]
    if not planned or not contacts:
        return None
    c, p = contacts[0], planned[0]
    distance = sum((a - b) ** 2 for a, b in zip(c["point"], p["point"])) ** 0.5
    return abs(c["time"] - p["t"]), distance


def percent(row, key):
    return f"{row[key] * 100:.0f} %" if key in row else "-"


def main(argv):
    parser = argparse.ArgumentParser(prog="bench_sim.py")
    parser.add_argument("build")
    parser.add_argument("out")
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--runs", type=int, default=100)
    parser.add_argument("--plan-time", type=float, default=1.0)
    parser.add_argument("--perturbed-seeds", type=int, default=None,
                        help="fly the perturbed runs for the plans of the first K seeds only (default: all)")
    args = parser.parse_args(argv)
    if args.seeds < 1 or args.runs < 1:
        parser.error("--seeds and --runs must be at least 1")
    tools = os.path.join(args.build, "tools")
    configs = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "benchmark_configs")
    os.makedirs(args.out, exist_ok=True)
    results = []
    for problem in PROBLEMS:
        cfg = os.path.join(configs, problem + ".cfg")
        for planner in PLANNERS:
            for seed in range(1, args.seeds + 1):
                stem = os.path.join(args.out, f"{problem}-{planner}-{seed}")
                planned = run([os.path.join(tools, "cirrt_plan"), cfg, "--planner", planner, "--time",
                               str(args.plan_time), "--seed", str(seed), "--json", stem + ".plan.json", "--quiet"])
                if planned.returncode != 0:
                    print(f"bench_sim.py: {problem} {planner} seed {seed}: not solved, skipped", file=sys.stderr)
                    continue
                with open(stem + ".plan.json") as f:
                    plan = json.load(f)
                row = {"problem": problem, "planner": planner, "seed": seed, "plan_duration": plan["duration"],
                       "planned_contacts": len(plan.get("collisions", []))}
                simulate = [os.path.join(tools, "cirrt_simulate"), cfg, stem + ".plan.json", "--planner", planner,
                            "--quiet"]
                run(simulate + ["--json", stem + ".nominal.json"])
                with open(stem + ".nominal.json") as f:
                    nominal = json.load(f)
                r0 = nominal["runs"][0]
                row["nominal_reached_goal"] = r0["reached_goal"]
                row["nominal_rms"] = r0["rms_tracking_error"]
                row["nominal_max"] = r0["max_tracking_error"]
                row["first_contact"] = first_contact_match(nominal, plan)
                for replan in (False, True) if seed <= (args.perturbed_seeds or args.seeds) else ():
                    name = "replan" if replan else "perturbed"
                    extra = ["--replan"] if replan else []
                    out = run(simulate + ["--runs", str(args.runs), "--perturb", "--seed", str(1000 * seed),
                                          "--json", stem + f".{name}.json"] + extra)
                    with open(stem + f".{name}.json") as f:
                        summary = json.load(f)["summary"]
                    row[name] = summary["success_rate"]
                    row[name + "_rms_median"] = summary["rms_tracking_error"]["median"]
                    row[name + "_speed"] = out.stdout.strip().split("real_time_factor=")[-1]
                results.append(row)
                print(json.dumps(row), file=sys.stderr)
    with open(os.path.join(args.out, "bench_sim.json"), "w") as f:
        json.dump(results, f, indent=2)
    print("| problem | planner | seed | plan (s) | contacts | nominal goal | first contact dt (ms), dist (cm) |"
          " nominal RMS (cm) | perturbed success | with replanning | real-time factor |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in results:
        fc = r["first_contact"]
        fc_text = f"{fc[0] * 1e3:.1f}, {fc[1] * 1e2:.1f}" if fc else "-"
        print(f"| {r['problem']} | {r['planner']} | {r['seed']} | {r['plan_duration']:.2f} | {r['planned_contacts']}"
              f" | {'yes' if r['nominal_reached_goal'] else 'no'} | {fc_text} | {r['nominal_rms'] * 100:.1f}"
              f" | {percent(r, 'perturbed')} | {percent(r, 'replan')} | {r.get('perturbed_speed', '-')} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
