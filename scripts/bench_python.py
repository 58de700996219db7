#!/usr/bin/env python3
"""The Python package's benchmark (issue 15): the overhead of a Python call of Problem.plan over the C++ planner,
and MinimumJerkPrimitive.position on 10^6 times against the C++ loop (tests/perf BM_PositionAt1e6Times).

Usage: bench_python.py CIRRT_PERF [--calls N]   (make bench-python runs it with the venv's package)

Overhead = the mean wall time of a Python call of plan() (a 50-iteration CIRRTstar plan of the tunnel, seeds 1-100 in
turn) minus the mean time of the same work in C++ (BM_PlanTunnel50Iterations: the planner's entry, set-up and
solvePlanner, the same seeds). Targets: overhead <= 1 ms; position within 2x of C++."""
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


def benchmark(perf, name, statistic):
    """The real time (ms) of the Google Benchmark `name` of cirrt_perf: the `statistic` over its repetitions."""
    run = subprocess.run([perf, f"--benchmark_filter={name}(/|$)", "--benchmark_repetitions=3" if statistic == "mean"
                          else "--benchmark_repetitions=10", "--benchmark_format=json"],
                         capture_output=True, text=True, check=True)
    runs = [b["real_time"] for b in json.loads(run.stdout)["benchmarks"] if b.get("run_type") == "iteration"]
    return float(np.mean(runs)) if statistic == "mean" else min(runs)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("perf", help="the cirrt_perf executable (build/release/tests/perf/cirrt_perf)")
    parser.add_argument("--calls", type=int, default=1000)
    args = parser.parse_args()

    problem = cirrt.Problem.load(str(CONFIGS / "tunnel.cfg"))
    problem.plan(seed=1, time=60.0, iterations=50)  # warm-up (imports, first allocations)
    walls = []
    for k in range(args.calls):
        begin = time.perf_counter()
        problem.plan(seed=k % 100 + 1, time=60.0, iterations=50)
        walls.append(time.perf_counter() - begin)
    python_plan_ms = 1e3 * float(np.mean(walls))
    cpp_plan_ms = benchmark(args.perf, "BM_PlanTunnel50Iterations", "mean")

    primitive = cirrt.MinimumJerkPrimitive(cirrt.State((0, 0, 0), (1, 0, 0)), cirrt.State((2, 1, 0)), 2.0)
    t = np.linspace(0.0, 2.0, 1_000_000)
    python_ms = min(timeit.repeat(lambda: primitive.position(t), number=1, repeat=30)) * 1e3
    cpp_ms = benchmark(args.perf, "BM_PositionAt1e6Times", "min")

    overhead = python_plan_ms - cpp_plan_ms
    print("| measure | value | target |")
    print("|---|---|---|")
    print(f"| plan(), 50 iterations of the tunnel: Python call / C++ (mean of {args.calls} / 3x1000) | "
          f"{python_plan_ms:.3f} / {cpp_plan_ms:.3f} ms: overhead {overhead:.3f} ms | <= 1 ms "
          f"({'met' if overhead <= 1.0 else 'MISSED'}) |")
    print(f"| position() on 10^6 times: Python / C++ loop (fastest of 30 / 10) | {python_ms:.2f} / {cpp_ms:.2f} ms "
          f"= {python_ms / cpp_ms:.2f}x | <= 2x ({'met' if python_ms <= 2 * cpp_ms else 'MISSED'}) |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
