#!/usr/bin/env python3
"""The Python package's benchmark (issue 15): the overhead of a Python call of Problem.plan over the C++ planner,
and MinimumJerkPrimitive.position on 10^6 times against the C++ loop (tests/perf BM_PositionAt1e6Times).

Usage: bench_python.py CIRRT_PERF [--calls N]   (make bench-python runs it with the venv's package)

Overhead = wall time of plan() minus Plan.planning_time (the C++ part: the planner's set-up and solve), over N calls
of a 50-iteration CIRRTstar plan of the tunnel. Targets: overhead <= 1 ms; position within 2x of C++."""
import argparse
import json
import pathlib
import subprocess
import sys
import time
import timeit

import numpy as np

import cirrt

CONFIGS = pathlib.Path(__file__).resolve().parents[1] / "benchmark_configs"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("perf", help="the cirrt_perf executable (build/release/tests/perf/cirrt_perf)")
    parser.add_argument("--calls", type=int, default=200)
    args = parser.parse_args()

    problem = cirrt.Problem.load(str(CONFIGS / "tunnel.cfg"))
    overhead, inside = [], []
    for k in range(args.calls):
        begin = time.perf_counter()
        plan = problem.plan(seed=k + 1, time=60.0, iterations=50)
        wall = time.perf_counter() - begin
        overhead.append(wall - plan.planning_time)
        inside.append(plan.planning_time)
    overhead, inside = np.array(overhead) * 1e3, np.array(inside) * 1e3

    primitive = cirrt.MinimumJerkPrimitive(cirrt.State((0, 0, 0), (1, 0, 0)), cirrt.State((2, 1, 0)), 2.0)
    t = np.linspace(0.0, 2.0, 1_000_000)
    python_ms = min(timeit.repeat(lambda: primitive.position(t), number=1, repeat=30)) * 1e3
    run = subprocess.run([args.perf, "--benchmark_filter=BM_PositionAt1e6Times$", "--benchmark_repetitions=10",
                          "--benchmark_format=json"], capture_output=True, text=True, check=True)
    runs = [b for b in json.loads(run.stdout)["benchmarks"] if b.get("run_type") == "iteration"]
    cpp_ms = min(b["real_time"] for b in runs)  # reported in ms (the benchmark's unit)

    print("| measure | value | target |")
    print("|---|---|---|")
    print(f"| plan() overhead over C++, {args.calls} calls: median / p95 / max | {np.median(overhead):.3f} / "
          f"{np.percentile(overhead, 95):.3f} / {overhead.max():.3f} ms | <= 1 ms "
          f"({'met' if np.percentile(overhead, 95) <= 1.0 else 'MISSED'}) |")
    print(f"| the C++ part of those calls (set-up + 50 iterations), median | {np.median(inside):.3f} ms | |")
    print(f"| position() on 10^6 times: Python / C++ loop (fastest of 30 / 10) | {python_ms:.2f} / {cpp_ms:.2f} ms "
          f"= {python_ms / cpp_ms:.2f}x | <= 2x ({'met' if python_ms <= 2 * cpp_ms else 'MISSED'}) |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
