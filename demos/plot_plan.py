#!/usr/bin/python3
"""Plots planner results in the x-y plane (3D problems seen from above).

Usage: plot_plan.py OUT.png PLAN.json [PLAN.json ...] [--overlay] [--title TEXT]

A plan file is a trajectory in the JSON format "cirrt.trajectory.v1" (cirrt::trajectoryToJson) with three
optional keys: "world" (cirrt::worldToJson), "tree" (cirrt::plannerDataToJson) and
"problem": {"name": .., "start": [x, y, z], "goal": [x, y, z], "goal_tolerance": r}.

By default each plan gets a panel, side by side (the seed paper's Fig. 5): obstacles, workspace bounds, the tree
(regular vertices as green triangles, collision nodes as red dots, edges in light grey), the trajectory in blue
with its contacts as black crosses, start and goal. With --overlay all trajectories share one axes with a legend
and the obstacles of the first plan (the seed paper's Fig. 7). Exit status 2 on bad input or usage, 1 if the
image cannot be written.

The reading, checking and drawing are python/cirrt/plotting.py's (the Python package's cirrt.plotting), loaded by
its file path: plotting.py beside this script (installed, both in share/cirrt/), else ../python/cirrt/plotting.py
(the source tree); neither there is exit status 2. Its names are this module's too, for plot_simulation.py."""
import argparse
import importlib.util
import os
import sys

import matplotlib

matplotlib.use("Agg")  # before plotting.py imports pyplot: a script writes files, it needs no display

PROG = "plot_plan.py"


def _load_plotting():
    """plotting.py, beside this script or in the source tree's python/cirrt/, loaded by its path (the compiled
    package cirrt is not needed); exits with status 2 when neither file exists."""
    here = os.path.dirname(os.path.realpath(__file__))
    candidates = [os.path.join(here, "plotting.py"),
                  os.path.normpath(os.path.join(here, "..", "python", "cirrt", "plotting.py"))]
    path = next((c for c in candidates if os.path.isfile(c)), None)
    if path is None:
        print(f"{PROG}: cannot find plotting.py: neither '{candidates[0]}' nor '{candidates[1]}' exists",
              file=sys.stderr)
        sys.exit(2)
    if "cirrt_plotting" in sys.modules:
        return sys.modules["cirrt_plotting"]
    spec = importlib.util.spec_from_file_location("cirrt_plotting", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules["cirrt_plotting"] = module
    spec.loader.exec_module(module)
    return module


plotting = _load_plotting()
# plotting.py's names, this module's too: plot_simulation.py (import plot_plan) uses them
FORMAT = plotting.FORMAT
PlanError = plotting.PlanError
_number, _vector, _member, _array = plotting._number, plotting._vector, plotting._member, plotting._array
load_plan, check_plan = plotting.load_plan, plotting.check_plan
sample_trajectory, start_and_goal, describe = plotting.sample_trajectory, plotting.start_and_goal, plotting.describe
draw_world, draw_tree, draw_trajectory = plotting.draw_world, plotting.draw_tree, plotting.draw_trajectory
draw_start_goal, draw_panel, draw_plan = plotting.draw_start_goal, plotting.draw_panel, plotting.draw_plan
finish_axes, legend_handles, axes_size, fit_legend = (plotting.finish_axes, plotting.legend_handles,
                                                      plotting.axes_size, plotting.fit_legend)
plot_panels, plot_overlay, save_figure = plotting.plot_panels, plotting.plot_overlay, plotting.save_figure


def main(argv):
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0],
                                     usage="%(prog)s OUT.png PLAN.json [PLAN.json ...] [--overlay] [--title TEXT]")
    parser.add_argument("output", metavar="OUT.png", help="image to write (format from the extension)")
    parser.add_argument("plans", metavar="PLAN.json", nargs="+", help="plan files")
    parser.add_argument("--overlay", action="store_true", help="all trajectories on one axes (Fig. 7)")
    parser.add_argument("--title", help="figure title (default: the problem name)")
    args = parser.parse_args(argv[1:])
    try:
        plans = [load_plan(p) for p in args.plans]
    except PlanError as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return 2
    fig = plot_overlay(plans, args.title) if args.overlay else plot_panels(plans, args.title)
    return save_figure(fig, args.output, 120, PROG)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
