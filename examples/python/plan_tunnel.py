#!/usr/bin/env python3
"""Plan the seed paper's tunnel (Zha and Mueller, ICRA 2021, Fig. 5) from Python: print what cirrt_plan prints,
a few numbers of the trajectory from its samples, its contacts, and draw the plan.

    pip install .                       # from the repository (make python does it into build/venv)
    python examples/python/plan_tunnel.py --output tunnel.png
"""
import argparse
import pathlib

import numpy as np

import cirrt

CONFIGS = pathlib.Path(__file__).resolve().parents[2] / "benchmark_configs"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--problem", default=str(CONFIGS / "tunnel.cfg"), help="problem file (default: the tunnel)")
    parser.add_argument("--time", type=float, default=1.0, help="planning time in seconds (default 1)")
    parser.add_argument("--iterations", type=int, help="stop after this many iterations as well")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--output", default="tunnel.png", help="the picture (default tunnel.png)")
    args = parser.parse_args()

    problem = cirrt.Problem.load(args.problem)
    plan = problem.plan("cirrtstar", time=args.time, seed=args.seed, iterations=args.iterations)
    print(plan.summary)
    if plan.trajectory is None:
        return 1

    samples = plan.trajectory.sample(0.01)
    speed = np.linalg.norm(samples["v"], axis=1)
    print(f"{len(samples['t'])} samples: top speed {speed.max():.2f} m/s, "
          f"thrust {samples['thrust'].min():.1f}..{samples['thrust'].max():.1f} m/s^2 "
          f"(limits {problem.thrust_min:g}..{problem.thrust_max:g})")
    for contact in plan.trajectory.contacts:
        v_n = contact.velocity_before @ contact.normal
        print(f"contact with {contact.obstacle} at t = {contact.time:.3f} s, {-v_n:.2f} m/s into the wall, "
              f"{np.linalg.norm(contact.velocity_after):.2f} m/s after")
    tree = plan.tree
    print(f"tree: {len(tree)} nodes, {np.count_nonzero(tree.tags == cirrt.Tree.COLLISION)} collision nodes")

    import matplotlib

    matplotlib.use("Agg")
    ax = cirrt.plot(plan)
    ax.figure.savefig(args.output, dpi=120, bbox_inches="tight")
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
