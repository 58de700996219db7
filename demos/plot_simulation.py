#!/usr/bin/python3
"""Plots planned against executed flights of a multicopter simulated in MuJoCo (the seed paper's Fig. 9).

Usage: plot_simulation.py OUT.png --case LABEL PLAN.json SIM.json SIM.csv [--case ...] [--title TEXT] [--runs K]

PLAN.json is the plan the simulator flew (the format "cirrt.trajectory.v1" of plot_plan.py); SIM.json the
simulator's summary in the format "cirrt.simulation.v1": "runs" (per run "reached_goal", "max_tracking_error",
"rms_tracking_error" and "contacts", each with its "time" and "position", the vehicle's centre at the contact, as the plan's collisions) and, with more than one run,
"summary.success_rate"; SIM.csv one row per controller step of each run, with at least the columns
run,t,x,y,z,tracking_error (run is the index into the runs, t the time in s, x..z the executed position).

Each case is a row of two panels (a 3D problem's: three, a top view and a side view as plot_plan.py draws them,
obstacles cut there as well, then the tracking error). Left, the x-y plane: the plan's obstacles and
bounds, the planned trajectory (blue, dashed), the executed paths of the first K runs (default 1: the first in
orange, the others thin and translucent), the planned contacts (black open circles), the executed contacts of the
drawn runs (red crosses), start and goal. Right: the tracking error against time of the drawn runs, with dotted
lines at the executed (red) and planned (grey) contact times. The row's title: LABEL, whether run 0 reached the
goal, its maximum and RMS tracking error, and the success rate when the file holds more than one run.
Exit status 2 on bad input or usage (the message names the file and the key or column), 1 if the image cannot
be written."""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

import plot_plan  # noqa: E402  (demos/plot_plan.py, beside this script)

FORMAT = "cirrt.simulation.v1"
PROG = "plot_simulation.py"
CSV_COLUMNS = ["run", "t", "x", "y", "z", "tracking_error"]
PLANNED_STYLE = dict(color="tab:blue", linestyle="--", linewidth=2.0)
PLANNED_CONTACT_STYLE = dict(linestyle="none", marker="o", markersize=10, markerfacecolor="none",
                             markeredgecolor="black", markeredgewidth=1.8)
EXECUTED_CONTACT_STYLE = dict(linestyle="none", marker="x", markersize=9, markeredgewidth=2.2, color="red")
PLANNED_TIME_STYLE = dict(color="black", linestyle=":", linewidth=2.6, alpha=0.45)  # under the executed times
EXECUTED_TIME_STYLE = dict(color="red", linestyle=":", linewidth=1.4)
LEFT_WIDTH, RIGHT_WIDTH = 4.6, 5.0  # inches of the panels


def executed_style(k):
    """Run 0 solid orange, the others thin and translucent."""
    return dict(color="tab:orange", linewidth=2.0, zorder=5) if k == 0 else \
        dict(color="tab:orange", linewidth=0.8, alpha=0.35, zorder=4)


# ---- reading and checking -------------------------------------------------------------------------------------


def _boolean(value, key):
    if not isinstance(value, bool):
        raise plot_plan.PlanError(f"{key}: must be true or false, got {json.dumps(value)[:40]}")
    return value


def _read_run(run, key):
    """The keys of one run that the plot shows."""
    member = plot_plan._member
    contacts = []
    for j, c in enumerate(plot_plan._array(member(run, "contacts", key), key + ".contacts")):
        ckey = f"{key}.contacts[{j}]"
        contacts.append((plot_plan._number(member(c, "time", ckey), ckey + ".time"),
                         plot_plan._vector(member(c, "position", ckey), ckey + ".position")))
    return {"reached_goal": _boolean(member(run, "reached_goal", key), key + ".reached_goal"),
            "max_tracking_error": plot_plan._number(member(run, "max_tracking_error", key),
                                                    key + ".max_tracking_error"),
            "rms_tracking_error": plot_plan._number(member(run, "rms_tracking_error", key),
                                                    key + ".rms_tracking_error"),
            "contacts": contacts}


def load_simulation(path, drawn):
    """The simulator's summary in `path`: the first `drawn` runs read (all runs when there are fewer), the number of
    runs, and the success rate when there is more than one run. Raises PlanError naming the file and the key."""
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except OSError as e:
        raise plot_plan.PlanError(f"cannot read '{path}': {e.strerror or e}") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise plot_plan.PlanError(f"'{path}' is not JSON: {e}") from None
    try:
        if not isinstance(doc, dict):
            raise plot_plan.PlanError("document: must be an object")
        fmt = plot_plan._member(doc, "format", "")
        if fmt != FORMAT:
            raise plot_plan.PlanError(f"format: must be \"{FORMAT}\", got {json.dumps(fmt)[:40]}")
        runs = plot_plan._array(plot_plan._member(doc, "runs", ""), "runs")
        if not runs:
            raise plot_plan.PlanError("runs: must hold at least one run")
        sim = {"path": path, "count": len(runs), "success_rate": None,
               "runs": [_read_run(r, f"runs[{i}]") for i, r in enumerate(runs[:drawn])]}
        if len(runs) > 1:
            summary = plot_plan._member(doc, "summary", "")
            rate = plot_plan._number(plot_plan._member(summary, "success_rate", "summary"), "summary.success_rate")
            if not 0 <= rate <= 1:
                raise plot_plan.PlanError(f"summary.success_rate: must be in [0, 1], got {rate}")
            sim["success_rate"] = rate
        return sim
    except plot_plan.PlanError as e:
        raise plot_plan.PlanError(f"'{path}': {e}") from None


def load_steps(path, sim):
    """Per drawn run of `sim`, its steps from the CSV in `path`, sorted by time: arrays t, x, y, tracking_error.
    Raises PlanError naming the file and the column (or the line)."""
    drawn, count = len(sim["runs"]), sim["count"]
    rows = [[] for _ in range(drawn)]
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            if header is None:
                raise plot_plan.PlanError("empty: no header line")
            header = [h.strip() for h in header]
            for name in CSV_COLUMNS:
                if name not in header:
                    raise plot_plan.PlanError(f"column '{name}': missing from the header")
            index = [header.index(name) for name in CSV_COLUMNS]
            for row in reader:
                if not row:
                    continue
                line = reader.line_num
                if len(row) != len(header):
                    raise plot_plan.PlanError(f"line {line}: {len(row)} fields, the header has {len(header)}")
                values = []
                for name, i in zip(CSV_COLUMNS, index):
                    try:
                        values.append(float(row[i]))
                    except ValueError:
                        raise plot_plan.PlanError(f"line {line}: column '{name}': '{row[i][:20]}' is not a number") \
                            from None
                run = values[0]
                if not math.isfinite(values[1]):
                    raise plot_plan.PlanError(f"line {line}: column 't': '{row[index[1]][:20]}' is not finite")
                if not (run.is_integer() and 0 <= run < count):
                    raise plot_plan.PlanError(f"line {line}: column 'run': {row[index[0]]} is not the index of one "
                                              f"of the {count} runs of '{sim['path']}'")
                if run < drawn:
                    rows[int(run)].append(values[1:])
    except OSError as e:
        raise plot_plan.PlanError(f"cannot read '{path}': {e.strerror or e}") from None
    except (UnicodeDecodeError, csv.Error) as e:
        raise plot_plan.PlanError(f"'{path}' is not CSV: {e}") from None
    except plot_plan.PlanError as e:
        raise plot_plan.PlanError(f"'{path}': {e}") from None
    steps = []
    for k, r in enumerate(rows):
        if not r:
            raise plot_plan.PlanError(f"'{path}': column 'run': no rows of run {k}")
        a = np.array(r)
        a = a[np.argsort(a[:, 0], kind="stable")]
        steps.append({"t": a[:, 0], "x": a[:, 1], "y": a[:, 2], "z": a[:, 3], "tracking_error": a[:, 4]})
    return steps


def load_case(label, plan_path, sim_path, csv_path, runs):
    plan = plot_plan.load_plan(plan_path)
    for k, t in enumerate(plan["contact_times"]):
        if t is None:
            raise plot_plan.PlanError(f"'{plan_path}': collisions[{k}].t: missing or not a number")
    sim = load_simulation(sim_path, runs)
    return {"label": label, "plan": plan, "sim": sim, "steps": load_steps(csv_path, sim)}


# ---- drawing --------------------------------------------------------------------------------------------------


def row_title(case):
    run = case["sim"]["runs"][0]
    text = (f"{case['label']}: run 0 reached the goal: {'yes' if run['reached_goal'] else 'no'}, tracking error "
            f"max {100 * run['max_tracking_error']:.1f} cm, RMS {100 * run['rms_tracking_error']:.1f} cm")
    if case["sim"]["success_rate"] is not None:
        text += f"; success {100 * case['sim']['success_rate']:.0f}% of {case['sim']['count']} runs"
    return text


def draw_plane(ax, case, view=None):
    """Planned and executed paths in the x-y plane (a planar case), or in one of the 3D views of plot_plan.py
    (`view`: the (horizontal, vertical, depth) axes; obstacles cut as there)."""
    plan, sim = case["plan"], case["sim"]
    a, b = (0, 1) if view is None else view[:2]
    planned = plot_plan.sample_trajectory(plan["segments"])
    if view is None:
        plot_plan.draw_world(ax, plan["world"])
    else:
        plot_plan.plotting.draw_world_view(ax, plan["world"], planned, view,
                                           plan["problem"].get("vehicle_radius", 0.0) or 0.0)
    if len(planned):
        ax.plot(planned[:, a], planned[:, b], zorder=6, **PLANNED_STYLE)  # dashed over the executed paths
    for k, steps in reversed(list(enumerate(case["steps"]))):  # run 0 on top
        ax.plot(steps["xyz"[a]], steps["xyz"[b]], **executed_style(k))
    if plan["contacts"]:
        c = np.array(plan["contacts"])
        ax.plot(c[:, a], c[:, b], zorder=7, **PLANNED_CONTACT_STYLE)
    executed = [point for run in sim["runs"] for _, point in run["contacts"]]
    if executed:
        c = np.array(executed)
        ax.plot(c[:, a], c[:, b], zorder=8, **EXECUTED_CONTACT_STYLE)
    if view is None:
        plot_plan.draw_start_goal(ax, plan)
        plot_plan.finish_axes(ax, plan["world"])
    else:
        plot_plan.plotting.draw_start_goal_view(ax, plan, view)
        plot_plan.plotting.finish_view(ax, plan["world"], view, "top view" if view == plot_plan.plotting.TOP_VIEW
                                       else "side view")


def draw_tracking(ax, case):
    for k, steps in reversed(list(enumerate(case["steps"]))):
        ax.plot(steps["t"], steps["tracking_error"], **executed_style(k))
    for t in case["plan"]["contact_times"]:
        ax.axvline(t, zorder=3, **PLANNED_TIME_STYLE)
    for run in case["sim"]["runs"]:
        for t, _ in run["contacts"]:
            ax.axvline(t, zorder=4, **EXECUTED_TIME_STYLE)
    end = max(float(s["t"][-1]) for s in case["steps"])
    start = min(0.0, min(float(s["t"][0]) for s in case["steps"]))
    ax.set_xlim(start, end if end > start else start + 1.0)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("tracking error (m)")
    ax.grid(True, linewidth=0.4, alpha=0.5)


def legend_handles(cases):
    handles = [Line2D([], [], label="planned", **PLANNED_STYLE),
               Line2D([], [], label="executed (run 0)", **executed_style(0))]
    others = max(len(c["steps"]) for c in cases) - 1
    if others > 0:
        handles.append(Line2D([], [], label=f"executed (runs 1-{others})" if others > 1 else "executed (run 1)",
                              **dict(executed_style(1), alpha=0.6)))
    handles += [Line2D([], [], label="planned contact", **PLANNED_CONTACT_STYLE),
                Line2D([], [], label="executed contact", **EXECUTED_CONTACT_STYLE),
                Line2D([], [], label="planned contact time", **PLANNED_TIME_STYLE),
                Line2D([], [], label="executed contact time", **EXECUTED_TIME_STYLE)]
    handles += [h for h in plot_plan.legend_handles(False) if h.get_label() in ("start", "goal")]
    return handles


def plot_cases(cases, title):
    heights = [plot_plan.axes_size(c["plan"]["world"], LEFT_WIDTH)[1] + 0.9 for c in cases]
    width = LEFT_WIDTH * (2 if any(plot_plan.plotting.is_spatial(c["plan"]) for c in cases) else 1) + RIGHT_WIDTH
    fig = plt.figure(figsize=(width + 1.6, sum(heights) + (0.5 if title else 0) + 0.9),
                     layout="constrained")
    rows = fig.subfigures(len(cases), 1, height_ratios=heights, squeeze=False)[:, 0]
    for row, case in zip(rows, cases):
        if plot_plan.plotting.is_spatial(case["plan"]):  # 3D: a top view and a side view, then the error
            views = (plot_plan.plotting.TOP_VIEW, plot_plan.plotting.side_view([case["plan"]]))
            top, side, right = row.subplots(1, 3, width_ratios=[LEFT_WIDTH, LEFT_WIDTH, RIGHT_WIDTH])
            draw_plane(top, case, views[0])
            draw_plane(side, case, views[1])
        else:
            left, right = row.subplots(1, 2, width_ratios=[LEFT_WIDTH, RIGHT_WIDTH])
            draw_plane(left, case)
        draw_tracking(right, case)
        row.suptitle(row_title(case), fontsize="medium")
    if title:
        fig.suptitle(title, fontsize="large")
    legend = plot_plan.fit_legend(fig, legend_handles(cases))
    bottom = (legend.get_window_extent(fig.canvas.get_renderer()).height + 6) / fig.bbox.height
    fig.get_layout_engine().set(rect=(0, bottom, 1, 1 - bottom))
    return fig


def main(argv):
    usage = "%(prog)s OUT.png --case LABEL PLAN.json SIM.json SIM.csv [--case ...] [--title TEXT] [--runs K]"
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0], usage=usage)
    parser.add_argument("output", metavar="OUT.png", help="image to write (format from the extension)")
    parser.add_argument("--case", nargs=4, action="append", required=True,
                        metavar=("LABEL", "PLAN.json", "SIM.json", "SIM.csv"),
                        help="one row of the figure: its label, the plan, the simulator's summary and its steps")
    parser.add_argument("--title", help="figure title (default: none)")
    parser.add_argument("--runs", default="1", metavar="K", help="runs drawn per case: the first K (default 1)")
    args = parser.parse_args(argv[1:])
    try:
        runs = int(args.runs)
    except ValueError:
        runs = 0
    if runs < 1:
        parser.error(f"--runs: expected an integer >= 1, got '{args.runs}'")
    try:
        cases = [load_case(*case, runs) for case in args.case]
    except plot_plan.PlanError as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return 2
    return plot_plan.save_figure(plot_cases(cases, args.title), args.output, 150, PROG)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
