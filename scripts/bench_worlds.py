#!/usr/bin/python3
"""The load benchmark of large worlds (issue 23; make bench): how long a world takes to be ready to plan, and its
peak memory, against the floor, what reading its file costs anyway, measured in the same run.

Usage: bench_worlds.py BUILD_DIR OUT_DIR [--rounds N] [--hall MAP.bt]

The worlds (made into OUT_DIR on first use):
  isolated  an OctoMap of 10^6 voxels at 5 cm of which no two touch (no merging possible)
  hall      the noisy sensor map of benchmark_configs/hall.cfg (about 10^6 occupied leaves; --hall, default
            benchmark_configs/hall.bt, made by the build)
  yaml      a YAML world of 2 x 10^5 boxes of 5 cm
Each round runs, for every world, the floor (OctoMap's readBinary plus one pass over the occupied leaves; libyaml's
event parser over the whole file) and the load (World::load until the broad phase is built), each in a process of
its own (tests/perf/cirrt_world_load) so that its peak resident set is its own. The machine's speed drifts, so the
ratio is taken per round, floor and load back to back, and the medians over the rounds are reported. Then the memory
of each obstacle kind (the resident set's growth for 2 x 10^5 obstacles). Prints a Markdown table; writes
OUT_DIR/bench_worlds.json. Exit status 0 (the figures are the result; the targets are printed beside them), 1 when
a run fails, 2 on bad usage."""
import argparse
import json
import os
import statistics
import subprocess
import sys

# target ratio to the floor and peak memory (MB) per world, from issue 23
TARGETS = {"isolated": (3.0, 300), "hall": (3.0, 250), "yaml": (1.5, 250)}


def run(command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"bench_worlds.py: {' '.join(command)} failed ({result.returncode}): {result.stderr.strip()}")
    return result.stdout


def measure(tool, mode, path):
    words = run([tool, mode, path]).split()
    values = dict(zip(words[0::2], words[1::2]))
    return {"seconds": float(values["seconds"]), "peak_mb": int(values["peak_kb"]) / 1024.0,
            "count": int(values["obstacles"]), "world_bytes": int(values["world_bytes"])}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("build_dir")
    parser.add_argument("out_dir")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--hall", default=os.path.join(os.path.dirname(__file__), "..", "benchmark_configs", "hall.bt"))
    args = parser.parse_args()
    if args.rounds < 1:
        parser.error("--rounds: expected an integer >= 1")
    tool = os.path.join(args.build_dir, "tests", "perf", "cirrt_world_load")
    if not os.path.exists(args.hall):
        sys.exit(f"bench_worlds.py: {args.hall}: no such map (the build makes benchmark_configs/hall.bt)")
    os.makedirs(args.out_dir, exist_ok=True)
    worlds = {"isolated": os.path.join(args.out_dir, "isolated.bt"), "hall": args.hall,
              "yaml": os.path.join(args.out_dir, "boxes.yaml")}
    if not os.path.exists(worlds["isolated"]):
        run([tool, "isolated", worlds["isolated"], "1000000"])
    if not os.path.exists(worlds["yaml"]):
        run([tool, "boxes", worlds["yaml"], "200000"])

    rounds = {name: [] for name in worlds}
    for r in range(args.rounds):
        for name, path in worlds.items():
            floor = measure(tool, "floor", path)
            load = measure(tool, "load", path)
            rounds[name].append({"floor": floor, "load": load, "ratio": load["seconds"] / floor["seconds"]})
    kinds = {}
    for kind in ["box", "convex-box", "sphere", "hull"]:
        kinds[kind] = float(run([tool, "kind", kind, "200000"]).split()[1])

    print(f"| world | obstacles | floor (s) | ready to plan (s) | ratio | target | peak (MB) | target | "
          f"floor peak (MB) | world bytes per obstacle |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    summary = {}
    for name, runs in rounds.items():
        med = lambda f: statistics.median(f(x) for x in runs)
        s = {"floor_s": med(lambda x: x["floor"]["seconds"]), "load_s": med(lambda x: x["load"]["seconds"]),
             "ratio": med(lambda x: x["ratio"]), "ratio_min": min(x["ratio"] for x in runs),
             "ratio_max": max(x["ratio"] for x in runs), "peak_mb": max(x["load"]["peak_mb"] for x in runs),
             "floor_peak_mb": max(x["floor"]["peak_mb"] for x in runs), "obstacles": runs[0]["load"]["count"],
             "floor_count": runs[0]["floor"]["count"]}
        s["bytes_per_obstacle"] = runs[0]["load"]["world_bytes"] / max(1, s["obstacles"])
        summary[name] = s
        ratio_target, peak_target = TARGETS[name]
        print(f"| {name} | {s['obstacles']} | {s['floor_s']:.3f} | {s['load_s']:.3f} | {s['ratio']:.2f} "
              f"({s['ratio_min']:.2f}-{s['ratio_max']:.2f}) | <= {ratio_target} | {s['peak_mb']:.0f} | "
              f"<= {peak_target} | {s['floor_peak_mb']:.0f} | {s['bytes_per_obstacle']:.0f} |")
    print()
    print("| obstacle kind | bytes each (resident set growth, 2 x 10^5 in one world, with the broad phase) |")
    print("|---|---|")
    for kind, b in kinds.items():
        print(f"| {kind} | {b:.0f} |")
    with open(os.path.join(args.out_dir, "bench_worlds.json"), "w") as out:
        json.dump({"rounds": rounds, "summary": summary, "kinds": kinds}, out, indent=1)


if __name__ == "__main__":
    main()
