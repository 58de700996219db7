"""Reads, checks and draws cirrt plans: the drawing code of demos/plot_plan.py, shared with the Python package.

A plan is a trajectory in the JSON format "cirrt.trajectory.v1" (cirrt::trajectoryToJson, what
`cirrt_plan --json` writes) with three optional keys: "world" (cirrt::worldToJson), "tree"
(cirrt::plannerDataToJson) and "problem": {"name": .., "start": [x, y, z], "goal": [x, y, z], "goal_tolerance": r}.
Planar plans are drawn in the x-y plane; 3D plans (problem.dimension 3) in a top view and a side view (x-z,
sharing the top view's x axis, or y-z when the trajectory spans more in y), the trajectory coloured by speed, the contacts
with their normals, and in each view only the obstacles that the trajectory passes at their depth (so that a
floor or a ceiling does not cover a top view, nor a side wall a side view).

`load_plan(path)` reads and checks a plan file, `check_plan(doc)` checks a plan already parsed (both raise
PlanError naming the key); `plot_panels` (a panel per plan, the seed paper's Fig. 5) and `plot_overlay` (all
trajectories on one axes, Fig. 7) draw checked plans into a new figure, `save_figure` writes it, and
`draw_plan(doc, ax)` draws one parsed plan as a panel onto an axes of your own (a notebook's, say).

A plan of a sensor map names its world file instead of holding its boxes ("world.file", worldfile.py): it is
found, checked and read (the compiled package's World when it imports, else OctoMap's files by worldfile.py's own
reader). This module imports only the standard library, numpy, matplotlib and worldfile.py beside it, so that
demos/plot_plan.py can load it by its file path without the compiled package; it picks no matplotlib backend (plot_plan.py selects Agg before
loading it)."""
import importlib.util
import json
import os
import sys

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import LineCollection, PatchCollection, PolyCollection
from matplotlib.colors import Normalize
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Polygon, Rectangle
from matplotlib.transforms import offset_copy

try:
    from . import worldfile
except ImportError:  # loaded by its file path (demos/plot_plan.py): worldfile.py beside this file
    _spec = importlib.util.spec_from_file_location("cirrt_worldfile",
                                                   os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                                "worldfile.py"))
    worldfile = importlib.util.module_from_spec(_spec)
    _spec.loader.exec_module(worldfile)

FORMAT = "cirrt.trajectory.v1"
OBSTACLE_STYLE = dict(facecolor="0.55", edgecolor="0.25", linewidth=0.8, alpha=0.85, zorder=1)
PANEL_WIDTH = 4.6  # inches, a panel's axes in plot_panels and draw_plan
OVERLAY_COLORS = ["tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink", "tab:cyan"]


class PlanError(Exception):
    """A plan file that cannot be plotted; the message names the key."""


# ---- reading and checking -------------------------------------------------------------------------------------


def _number(value, key):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise PlanError(f"{key}: must be a number, got {json.dumps(value)[:40]}")
    return float(value)


def _vector(value, key, size=3):
    if not isinstance(value, list) or len(value) != size:
        raise PlanError(f"{key}: must be an array of {size} numbers, got {json.dumps(value)[:40]}")
    return np.array([_number(x, f"{key}[{i}]") for i, x in enumerate(value)])


def _member(obj, name, key):
    if not isinstance(obj, dict):
        raise PlanError(f"{key or 'document'}: must be an object")
    if name not in obj:
        raise PlanError(f"{key + '.' if key else ''}{name}: missing")
    return obj[name]


def _array(value, key):
    if not isinstance(value, list):
        raise PlanError(f"{key}: must be an array")
    return value


def _read_segments(doc):
    segments = []
    for k, s in enumerate(_array(_member(doc, "segments", ""), "segments")):
        key = f"segments[{k}]"
        t0 = _number(_member(s, "t0", key), key + ".t0")
        t1 = _number(_member(s, "t1", key), key + ".t1")
        if not t1 > t0:
            raise PlanError(f"{key}.t1: must be greater than t0 ({t0}), got {t1}")
        rows = _array(_member(s, "coefficients", key), key + ".coefficients")
        if len(rows) != 3:
            raise PlanError(f"{key}.coefficients: must be 3 arrays of 6 numbers")
        c = np.array([_vector(r, f"{key}.coefficients[{i}]", 6) for i, r in enumerate(rows)])
        segments.append((t0, t1, c))
    return segments


def _read_collisions(doc):
    points = []
    for k, c in enumerate(_array(_member(doc, "collisions", ""), "collisions")):
        points.append(_vector(_member(c, "position", f"collisions[{k}]"), f"collisions[{k}].position"))
    return points


def _read_contact_times(doc):
    """The collisions' times "t", None where one is not a number (read after _read_collisions checked the entries;
    plot_plan.py draws no times, plot_simulation.py marks them)."""
    times = [c.get("t") for c in doc["collisions"]]
    return [float(t) if isinstance(t, (int, float)) and not isinstance(t, bool) else None for t in times]


def _read_contact_details(doc):
    """Per collision its position, and the obstacle's surface point and normal where the entry has them (the 3D
    views draw the normals)."""
    details = []
    for k, c in enumerate(doc["collisions"]):
        key = f"collisions[{k}]"
        entry = {"position": _vector(c["position"], key + ".position")}
        if "point" in c and "normal" in c:
            entry["point"] = _vector(c["point"], key + ".point")
            entry["normal"] = _vector(c["normal"], key + ".normal")
        else:
            entry["point"], entry["normal"] = entry["position"], np.zeros(3)
        details.append(entry)
    return details


def _named_obstacles(world, source):
    """The obstacles of a plan whose world names its file (a sensor map: "world.file"), read from that file."""
    try:
        path = worldfile.locate(world["file"], source if source != "<plan>" else None)
        return worldfile.obstacles(path)
    except worldfile.WorldFileError as e:
        raise PlanError(str(e)) from None


def _read_world(doc, source="<plan>"):
    if doc.get("world") is None:
        return None
    world = doc["world"]
    bounds = _member(world, "bounds", "world")
    if bounds is not None:
        bounds = (_vector(_member(bounds, "min", "world.bounds"), "world.bounds.min"),
                  _vector(_member(bounds, "max", "world.bounds.max"), "world.bounds.max"))
    named = isinstance(world, dict) and world.get("obstacles") is None and "file" in world
    listed = _named_obstacles(world, source) if named else _member(world, "obstacles", "world")
    obstacles = []
    for k, o in enumerate(_array(listed, "world.obstacles")):
        key = f"world.obstacles[{k}]"
        kind = _member(o, "type", key)
        name = o.get("name", f"obstacle_{k}")
        if kind == "box":
            center = _vector(_member(o, "center", key), key + ".center")
            size = _vector(_member(o, "size", key), key + ".size")
            rotation = _array(_member(o, "rotation", key), key + ".rotation")
            if len(rotation) != 3:
                raise PlanError(f"{key}.rotation: must be 3 rows of 3 numbers")
            R = np.array([_vector(r, f"{key}.rotation[{i}]") for i, r in enumerate(rotation)])
            signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
            corners = center + (signs * (size / 2)) @ R.T
            obstacles.append(("polygon", name, _hull2d(corners[:, :2]), (corners[:, 2].min(), corners[:, 2].max()),
                              corners))
        elif kind == "sphere":
            center = _vector(_member(o, "center", key), key + ".center")
            radius = _number(_member(o, "radius", key), key + ".radius")
            obstacles.append(("circle", name, (center[:2], radius), (center[2] - radius, center[2] + radius),
                              (center, radius)))
        elif kind == "convex":
            vertices = _array(_member(o, "vertices", key), key + ".vertices")
            if len(vertices) < 3:
                raise PlanError(f"{key}.vertices: must hold at least 3 vertices")
            v = np.array([_vector(x, f"{key}.vertices[{i}]") for i, x in enumerate(vertices)])
            obstacles.append(("polygon", name, _hull2d(v[:, :2]), (v[:, 2].min(), v[:, 2].max()), v))
        else:
            raise PlanError(f"{key}.type: must be box, sphere or convex, got {json.dumps(kind)[:40]}")
    return {"bounds": bounds, "obstacles": obstacles}


def _read_tree(doc):
    if doc.get("tree") is None:
        return None
    tree = doc["tree"]
    positions, tags = [], []
    for k, v in enumerate(_array(_member(tree, "vertices", "tree"), "tree.vertices")):
        key = f"tree.vertices[{k}]"
        positions.append(_vector(_member(v, "position", key), key + ".position"))
        tags.append(int(_number(_member(v, "tag", key), key + ".tag")))
    edges = []
    for k, e in enumerate(_array(_member(tree, "edges", "tree"), "tree.edges")):
        if not isinstance(e, list) or len(e) < 2:
            raise PlanError(f"tree.edges[{k}]: must be [from, to, cost]")
        a, b = (int(_number(e[i], f"tree.edges[{k}][{i}]")) for i in (0, 1))
        if not (0 <= a < len(positions) and 0 <= b < len(positions)):
            raise PlanError(f"tree.edges[{k}]: vertex index out of range")
        edges.append((a, b))
    ends = {}
    for end in ("start", "goal"):
        indices = [int(_number(i, f"tree.{end}[{k}]")) for k, i in enumerate(_array(tree.get(end, []), "tree." + end))]
        if any(not 0 <= i < len(positions) for i in indices):
            raise PlanError(f"tree.{end}: vertex index out of range")
        ends[end] = indices
    return {"positions": np.array(positions).reshape(-1, 3), "tags": np.array(tags, dtype=int), "edges": edges,
            "start": ends["start"], "goal": ends["goal"]}


def _read_problem(doc):
    problem = doc.get("problem")
    if problem is None:
        return {}
    if not isinstance(problem, dict):
        raise PlanError("problem: must be an object")
    out = {"name": str(problem.get("name", ""))}
    if problem.get("dimension") in (2, 3):
        out["dimension"] = problem["dimension"]
    for end in ("start", "goal"):
        if problem.get(end) is not None:
            out[end] = _vector(problem[end], f"problem.{end}")
    for key in ("goal_tolerance", "clearance", "min_normal_speed"):
        if problem.get(key) is not None:
            out[key] = _number(problem[key], f"problem.{key}")
            if out[key] < 0:
                raise PlanError(f"problem.{key}: must not be negative")
    return out


def _slice(world, problem):
    """A planar problem flies at z = 0: only the obstacles that meet that plane are drawn (a mapped room's floor
    and ceiling would cover it). 3D problems are seen from above, every obstacle drawn."""
    if world is None or problem.get("dimension") != 2:
        return world
    return dict(world, obstacles=[o for o in world["obstacles"] if o[3][0] <= 0.0 <= o[3][1]])


def load_plan(path):
    """The plan in `path`, checked; raises PlanError with a message that names the file."""
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except OSError as e:
        raise PlanError(f"cannot read '{path}': {e.strerror or e}") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise PlanError(f"'{path}' is not JSON: {e}") from None
    return check_plan(doc, path)


def check_plan(doc, source="<plan>"):
    """The plan `doc` (a dict as parsed from a plan file), checked as load_plan checks a file: the plan object that
    plot_panels and plot_overlay take. Raises PlanError with a message that names `source` and the key."""
    try:
        if not isinstance(doc, dict):
            raise PlanError("document: must be an object")
        fmt = _member(doc, "format", "")
        if fmt != FORMAT:
            raise PlanError(f"format: must be \"{FORMAT}\", got {json.dumps(fmt)[:40]}")
        planner = _member(doc, "planner", "")
        if not isinstance(planner, str):
            raise PlanError("planner: must be a string")
        solved = _member(doc, "solved", "")
        if not isinstance(solved, bool):
            raise PlanError("solved: must be true or false")
        return {
            "path": source,
            "planner": planner,
            "solved": solved,
            "duration": _number(_member(doc, "duration", ""), "duration"),
            "segments": _read_segments(doc),
            "contacts": _read_collisions(doc),
            "contact_times": _read_contact_times(doc),
            "contact_details": _read_contact_details(doc),
            "world": _slice(_read_world(doc, source), _read_problem(doc)),
            "tree": _read_tree(doc),
            "problem": _read_problem(doc),
        }
    except PlanError as e:
        raise PlanError(f"'{source}': {e}") from None


# ---- geometry -------------------------------------------------------------------------------------------------


def _hull2d(points):
    """Convex hull of 2D points, counter-clockwise (Andrew's monotone chain)."""
    pts = sorted(set(map(tuple, np.round(np.asarray(points, dtype=float), 12))))
    if len(pts) <= 2:
        return np.array(pts)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def sample_trajectory(segments, per_second=400):
    """Positions along the trajectory, evaluated densely from each segment's coefficients."""
    pieces = []
    for t0, t1, c in segments:
        tau = np.linspace(0.0, t1 - t0, max(30, int(np.ceil((t1 - t0) * per_second))))
        pieces.append(np.stack([np.polyval(c[i, ::-1], tau) for i in range(3)], axis=1))
    return np.concatenate(pieces) if pieces else np.zeros((0, 3))


# ---- drawing --------------------------------------------------------------------------------------------------


def draw_world(ax, world):
    """The workspace bounds (dashed) and the obstacles, cut to the x-y plane; nothing for no world."""
    if world is None:
        return
    if world["bounds"] is not None:
        lo, hi = world["bounds"]
        ax.add_patch(Rectangle(lo[:2], *(hi - lo)[:2], fill=False, edgecolor="black", linestyle="--",
                               linewidth=1.0, zorder=0))
    for kind, _, shape, *_ in world["obstacles"]:
        if kind == "circle":
            ax.add_patch(Circle(shape[0], shape[1], **OBSTACLE_STYLE))
        elif len(shape) >= 3:
            ax.add_patch(Polygon(shape, closed=True, **OBSTACLE_STYLE))


def draw_tree(ax, tree):
    """The tree: edges in light grey, regular vertices as green triangles, collision nodes as red dots."""
    if tree is None or len(tree["positions"]) == 0:
        return
    xy = tree["positions"][:, :2]
    if tree["edges"]:
        ax.add_collection(LineCollection([(xy[a], xy[b]) for a, b in tree["edges"]], colors="0.6",
                                         linewidths=0.4, alpha=0.6, zorder=2))
    regular = tree["tags"] == 0
    collision = tree["tags"] == 1
    ax.plot(xy[regular, 0], xy[regular, 1], linestyle="none", marker="^", markersize=3.5, color="tab:green",
            alpha=0.8, zorder=3)
    ax.plot(xy[collision, 0], xy[collision, 1], linestyle="none", marker="o", markersize=3.5, color="red",
            zorder=4)


def start_and_goal(plan):
    """Start and goal positions: the problem's, else the trajectory's ends, else the tree's start and goal."""
    problem, segments, tree = plan["problem"], plan["segments"], plan["tree"]
    start, goal = problem.get("start"), problem.get("goal")
    if segments:
        ends = sample_trajectory([segments[0]], 1)[0], sample_trajectory([segments[-1]], 1)[-1]
        start = ends[0] if start is None else start
        goal = ends[1] if goal is None else goal
    if tree is not None:
        if start is None and tree["start"]:
            start = tree["positions"][tree["start"][0]]
        if goal is None and tree["goal"]:
            goal = tree["positions"][tree["goal"][0]]
    return start, goal


def draw_start_goal(ax, plan):
    """Start (white dot), goal (gold star) and the goal tolerance's circle."""
    start, goal = start_and_goal(plan)
    if start is not None:
        ax.plot(start[0], start[1], marker="o", markersize=9, markerfacecolor="white", markeredgecolor="black",
                markeredgewidth=1.5, linestyle="none", zorder=7)
    if goal is not None:
        ax.plot(goal[0], goal[1], marker="*", markersize=15, markerfacecolor="gold", markeredgecolor="black",
                linestyle="none", zorder=7)
        tolerance = plan.get("problem", {}).get("goal_tolerance", 0.0)
        if tolerance > 0:  # the goal region's position ball
            ax.add_patch(Circle((goal[0], goal[1]), tolerance, fill=False, edgecolor="goldenrod",
                                linestyle="--", linewidth=1.5, zorder=9))


def draw_trajectory(ax, plan, color, label=None):
    """The trajectory in `color` (dashed when unsolved) and its contacts as black crosses."""
    xy = sample_trajectory(plan["segments"])
    if len(xy):
        ax.plot(xy[:, 0], xy[:, 1], color=color, linewidth=2.0, linestyle="-" if plan["solved"] else "--",
                label=label, zorder=5)
    if plan["contacts"]:
        c = np.array(plan["contacts"])
        ax.plot(c[:, 0], c[:, 1], linestyle="none", marker="x", markersize=9, markeredgewidth=2.2,
                color="black", zorder=6)


def describe(plan):
    """One line on the plan: the planner, the duration and the contacts, or "no solution"."""
    contacts = len(plan["contacts"])
    if not plan["solved"] or not plan["segments"]:
        return f"{plan['planner']}: no solution"
    return f"{plan['planner']}: {plan['duration']:.3g} s, {contacts} contact{'' if contacts == 1 else 's'}"


def finish_axes(ax, world):
    """Equal aspect, limits at the world's bounds (padded) or the drawing's, axis labels."""
    ax.set_aspect("equal")
    if world is not None and world["bounds"] is not None:
        lo, hi = world["bounds"]
        pad = 0.03 * max(hi[0] - lo[0], hi[1] - lo[1])
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(lo[1] - pad, hi[1] + pad)
    else:
        ax.margins(0.08)
        ax.autoscale_view()
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def legend_handles(with_tree):
    """The legend entries of a panel; the tree's vertices and collision nodes `with_tree`."""
    handles = [Line2D([], [], color="tab:blue", linewidth=2, label="trajectory"),
               Line2D([], [], color="black", marker="x", markeredgewidth=2, linestyle="none", label="contact"),
               Line2D([], [], marker="o", markerfacecolor="white", markeredgecolor="black", linestyle="none",
                      label="start"),
               Line2D([], [], marker="*", markersize=12, markerfacecolor="gold", markeredgecolor="black",
                      linestyle="none", label="goal")]
    if with_tree:
        handles += [Line2D([], [], marker="^", color="tab:green", linestyle="none", label="tree vertex"),
                    Line2D([], [], marker="o", color="red", linestyle="none", label="collision node")]
    return handles


def axes_size(world, width):
    """Width and height (inches) of an axes showing the world's bounds at equal aspect."""
    if world is None or world["bounds"] is None:
        return width, width
    lo, hi = world["bounds"]
    ratio = (hi[1] - lo[1]) / (hi[0] - lo[0])
    return width, float(np.clip(width * ratio, 0.4 * width, 1.6 * width))


def draw_panel(ax, plan, title=None):
    """One panel of plot_panels onto `ax` (a checked plan): the world, the tree, the trajectory with its contacts,
    start and goal; the axes title is `title`, by default the plan's summary (describe). No legend: plot_panels
    puts one below all panels, draw_plan one of its own."""
    draw_world(ax, plan["world"])
    draw_tree(ax, plan["tree"])
    draw_trajectory(ax, plan, "tab:blue")
    draw_start_goal(ax, plan)
    ax.set_title(describe(plan) if title is None else title, fontsize="medium")
    finish_axes(ax, plan["world"])


def plot_panels(plans, title):
    """A new figure with a panel per checked plan, side by side (the seed paper's Fig. 5), the legend below them
    and `title` above (None: the problems' names)."""
    if any(is_spatial(p) for p in plans):
        return plot_views(plans, title)
    n = len(plans)
    width, height = axes_size(plans[0]["world"], PANEL_WIDTH)
    fig, axes = plt.subplots(1, n, figsize=((width + 0.6) * n, height + 1.6), squeeze=False)
    for ax, plan in zip(axes[0], plans):
        draw_panel(ax, plan)
    with_tree = any(p["tree"] is not None for p in plans)
    legend = fit_legend(fig, legend_handles(with_tree))
    if title is None:
        names = sorted({p["problem"].get("name", "") for p in plans} - {""})
        title = ", ".join(names) if names else None
    if title:
        fig.suptitle(title)
    _layout_above(fig, legend)
    return fig


def draw_plan(doc, ax=None, title=None):
    """Draws one plan, a dict as parsed from a plan file (what `cirrt_plan --json` writes), onto `ax` as
    plot_panels draws a panel: the world, the tree, the trajectory with its contacts, start and goal, and the
    legend; returns the axes. The plan is checked first (check_plan: PlanError names the key).

    A 3D plan is drawn in a top and a side view (plot_views): ax None makes a figure of both, a pair of axes gets
    them, a single axes the top view; the axes drawn are returned (a pair for two views).

    ax: None draws into a new figure, sized as a panel of plot_panels, with the legend below the axes (the figure
    is plot_panels' of this one plan without its title line); an axes of your own gets the legend below its x-axis
    label, as the axes' legend, and its figure's layout is left alone (fig.tight_layout() makes room for it).
    title: the axes title; None is the plan's summary (planner, duration, contacts), as on a panel."""
    plan = check_plan(doc)
    if is_spatial(plan):
        return _draw_spatial_plan(plan, ax, title)
    handles = legend_handles(plan["tree"] is not None)
    if ax is None:
        width, height = axes_size(plan["world"], PANEL_WIDTH)
        fig, ax = plt.subplots(figsize=(width + 0.6, height + 1.6))
        draw_panel(ax, plan, title)
        _layout_above(fig, fit_legend(fig, handles))
    else:
        draw_panel(ax, plan, title)
        _legend_below(ax, handles)
    return ax


def _legend_below(ax, handles):
    """The axes' legend under its tick labels and x-axis label (inside, it would hide a dense tree), in three
    columns; the offset is in points, so it holds when the figure is laid out again."""
    get_renderer = getattr(ax.figure.canvas, "get_renderer", None)
    if get_renderer is not None:
        tight = ax.get_tightbbox(get_renderer())  # first: it applies the equal aspect, which moves ax.bbox
        below = (ax.bbox.y0 - tight.y0) * 72.0 / ax.figure.dpi
    else:  # a canvas without a renderer to measure with: tick labels and label of the default fonts
        below = 30.0
    anchor = offset_copy(ax.transAxes, fig=ax.figure, y=-(below + 4.0), units="points")
    return ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 0.0), bbox_transform=anchor,
                     ncol=3, fontsize="small", frameon=False, borderaxespad=0.0)


def _layout_above(fig, legend):
    """tight_layout of the figure's axes in the space above its legend."""
    renderer = fig.canvas.get_renderer()
    bottom = (legend.get_window_extent(renderer).height + 6) / fig.bbox.height
    fig.tight_layout(rect=(0, bottom, 1, 1))


def fit_legend(fig, handles):
    """The figure's legend below the axes, in as many columns as fit the figure's width (one row for a wide figure,
    more rows for a narrow one): no entry is cut at the figure's edges."""
    renderer = fig.canvas.get_renderer()
    for ncol in range(len(handles), 1, -1):
        legend = fig.legend(handles=handles, loc="lower center", ncol=ncol, fontsize="small", frameon=False,
                            bbox_to_anchor=(0.5, 0.0))
        if legend.get_window_extent(renderer).width <= 0.98 * fig.bbox.width:
            return legend
        legend.remove()
    return fig.legend(handles=handles, loc="lower center", ncol=1, fontsize="small", frameon=False,
                      bbox_to_anchor=(0.5, 0.0))


def plot_overlay(plans, title):
    """A new figure with all checked plans' trajectories on one axes (the seed paper's Fig. 7), with a legend, the
    first world's obstacles and the first plan's start and goal; `title` None is the first problem's name."""
    if any(is_spatial(p) for p in plans):
        return plot_views(plans, title, overlay=True)
    world = next((p["world"] for p in plans if p["world"] is not None), None)
    width, height = axes_size(world, 6.0)
    fig, ax = plt.subplots(figsize=(width + 1.0, height + 1.2))
    draw_world(ax, world)
    for k, plan in enumerate(plans):
        draw_trajectory(ax, plan, OVERLAY_COLORS[k % len(OVERLAY_COLORS)], label=describe(plan))
        if not plan["segments"]:  # still in the legend
            ax.plot([], [], color=OVERLAY_COLORS[k % len(OVERLAY_COLORS)], linestyle="--", label=describe(plan))
    draw_start_goal(ax, plans[0])
    ax.plot([], [], color="black", marker="x", markeredgewidth=2, linestyle="none", label="contact")
    ax.legend(loc="best", fontsize="small")
    finish_axes(ax, world)
    if title is None:
        title = plans[0]["problem"].get("name") or None
    if title:
        ax.set_title(title)
    fig.tight_layout()
    return fig


def save_figure(fig, path, dpi, prog):
    """Writes the figure; 0, or 1 with the reason on stderr when it cannot be written."""
    try:
        fig.savefig(path, dpi=dpi)
    except (OSError, ValueError) as e:
        print(f"{prog}: cannot write '{path}': {e}", file=sys.stderr)
        return 1
    return 0


# ---- 3D problems: a top view and a side view --------------------------------------------------------------------

AXIS_NAMES = "xyz"
TOP_VIEW = (0, 1, 2)  # (horizontal, vertical, depth) axes of a view
SPEED_MAP = "plasma"


def is_spatial(plan):
    """True for a 3D problem's plan (problem.dimension 3)."""
    return plan["problem"].get("dimension") == 3


def sample_states(segments, per_second=400):
    """Positions and speeds along the trajectory, from each segment's coefficients (the derivative's too)."""
    points, speeds = [], []
    for t0, t1, c in segments:
        tau = np.linspace(0.0, t1 - t0, max(30, int(np.ceil((t1 - t0) * per_second))))
        points.append(np.stack([np.polyval(c[i, ::-1], tau) for i in range(3)], axis=1))
        derivative = c[:, 1:] * np.arange(1, 6)
        speeds.append(np.linalg.norm(np.stack([np.polyval(derivative[i, ::-1], tau) for i in range(3)], axis=1),
                                     axis=1))
    if not points:
        return np.zeros((0, 3)), np.zeros(0)
    return np.concatenate(points), np.concatenate(speeds)


def side_view(plans):
    """The side view that shows the trajectories best: x-z (0, 2, 1) when they span more in x than in y, else y-z
    (1, 2, 0); the start and goal count when there is no trajectory."""
    points = [sample_states(p["segments"], 50)[0] for p in plans]
    points += [np.array([x for x in start_and_goal(p) if x is not None]).reshape(-1, 3) for p in plans]
    points = np.concatenate(points)
    if len(points) == 0:
        return (0, 2, 1)
    extent = points.max(axis=0) - points.min(axis=0)
    return (0, 2, 1) if extent[0] >= extent[1] else (1, 2, 0)


def _obstacle_boxes(obstacles):
    """Per obstacle its axis-aligned bounds (M, 3) low and high, from its corners, vertices or centre and radius."""
    low = np.empty((len(obstacles), 3))
    high = np.empty((len(obstacles), 3))
    for k, o in enumerate(obstacles):
        if o[0] == "circle":
            center, radius = o[4]
            low[k], high[k] = center - radius, center + radius
        else:
            low[k], high[k] = o[4].min(axis=0), o[4].max(axis=0)
    return low, high


def cut_obstacles(world, path, view, margin):
    """The obstacles a view draws: those the path passes at their depth. An obstacle whose footprint in the view
    (widened by `margin`, the vehicle's radius) holds path points is drawn when one of them lies within its depth
    range: a floor or a ceiling under or over the whole path in a top view, or a side wall in a side view, would
    only cover the path, and is left out (also where the path touches it: the other view shows that contact). An
    obstacle off the path's footprint is drawn when its depth range meets the path's."""
    obstacles = world["obstacles"] if world is not None else []
    if not obstacles or len(path) == 0:
        return list(obstacles)
    a, b, d = view
    low, high = _obstacle_boxes(obstacles)
    points = path[:: max(1, len(path) // 300)]
    band = (points[:, d].min() - margin, points[:, d].max() + margin)
    keep = np.zeros(len(obstacles), dtype=bool)
    for first in range(0, len(obstacles), 2000):  # (obstacles x points) booleans a chunk at a time
        lo, hi = low[first:first + 2000, None, :] - margin, high[first:first + 2000, None, :] + margin
        p = points[None, :, :]
        over = (p[..., a] >= lo[..., a]) & (p[..., a] <= hi[..., a]) & (p[..., b] >= lo[..., b]) & \
            (p[..., b] <= hi[..., b])
        # at its depth: within the obstacle's own depth range (a contact touches it at the vehicle's radius)
        at_depth = (p[..., d] >= lo[..., d] + margin) & (p[..., d] <= hi[..., d] - margin)
        passed = (over & at_depth).any(axis=1)
        beside = ~over.any(axis=1) & (high[first:first + 2000, d] >= band[0]) & (low[first:first + 2000, d] <= band[1])
        keep[first:first + 2000] = passed | beside
    return [o for o, k in zip(obstacles, keep) if k]


def draw_world_view(ax, world, path, view, margin):
    """The workspace bounds (dashed) and the obstacles of cut_obstacles, projected onto the view's plane."""
    if world is None:
        return
    a, b, _ = view
    if world["bounds"] is not None:
        lo, hi = world["bounds"]
        ax.add_patch(Rectangle((lo[a], lo[b]), hi[a] - lo[a], hi[b] - lo[b], fill=False, edgecolor="black",
                               linestyle="--", linewidth=1.0, zorder=0))
    polygons, circles = [], []
    for o in cut_obstacles(world, path, view, margin):
        if o[0] == "circle":
            center, radius = o[4]
            circles.append(Circle((center[a], center[b]), radius))
        else:
            hull = _hull2d(o[4][:, [a, b]])
            if len(hull) >= 3:
                polygons.append(hull)
    style = {k: v for k, v in OBSTACLE_STYLE.items() if k != "zorder"}
    if polygons:
        ax.add_collection(PolyCollection(polygons, zorder=1, **style))
    if circles:
        ax.add_collection(PatchCollection(circles, zorder=1, **style))


def draw_tree_view(ax, tree, view):
    """The tree projected onto the view: edges in light grey, regular vertices green, collision nodes red."""
    if tree is None or len(tree["positions"]) == 0:
        return
    a, b, _ = view
    xy = tree["positions"][:, [a, b]]
    if tree["edges"]:
        ax.add_collection(LineCollection([(xy[i], xy[j]) for i, j in tree["edges"]], colors="0.6", linewidths=0.4,
                                         alpha=0.5, zorder=2))
    for tag, marker, color in ((0, "^", "tab:green"), (1, "o", "red")):
        chosen = tree["tags"] == tag
        ax.plot(xy[chosen, 0], xy[chosen, 1], linestyle="none", marker=marker, markersize=3, color=color, alpha=0.7,
                zorder=3)


def draw_trajectory_view(ax, plan, view, norm, color=None, label=None):
    """The trajectory projected onto the view, coloured by speed (`norm` of SPEED_MAP; or in one `color`, an
    overlay's), dashed when unsolved; its contacts as black crosses with their normals (red arrows) drawn from the
    obstacle's surface point."""
    a, b, _ = view
    points, speeds = sample_states(plan["segments"])
    if len(points) > 1:
        xy = points[:, [a, b]]
        lines = LineCollection(np.stack([xy[:-1], xy[1:]], axis=1), linewidths=2.4, zorder=5,
                               linestyles="solid" if plan["solved"] else "dashed", label=label)
        if color is None:
            lines.set_cmap(SPEED_MAP)
            lines.set_norm(norm)
            lines.set_array((speeds[:-1] + speeds[1:]) / 2)
        else:
            lines.set_color(color)
        ax.add_collection(lines)
    contacts = plan.get("contact_details") or []
    if contacts:
        position = np.array([c["position"] for c in contacts])
        ax.plot(position[:, a], position[:, b], linestyle="none", marker="x", markersize=9, markeredgewidth=2.2,
                color="black", zorder=7)
        point = np.array([c["point"] for c in contacts])
        normal = np.array([c["normal"] for c in contacts])
        ax.quiver(point[:, a], point[:, b], normal[:, a], normal[:, b], color="tab:red", angles="xy",
                  scale_units="inches", scale=3.0, width=0.006, zorder=8)


def draw_start_goal_view(ax, plan, view):
    """Start (white dot), goal (gold star) and the goal tolerance's circle, projected onto the view."""
    a, b, _ = view
    start, goal = start_and_goal(plan)
    if start is not None:
        ax.plot(start[a], start[b], marker="o", markersize=9, markerfacecolor="white", markeredgecolor="black",
                markeredgewidth=1.5, linestyle="none", zorder=9)
    if goal is not None:
        ax.plot(goal[a], goal[b], marker="*", markersize=15, markerfacecolor="gold", markeredgecolor="black",
                linestyle="none", zorder=9)
        tolerance = plan.get("problem", {}).get("goal_tolerance", 0.0)
        if tolerance > 0:
            ax.add_patch(Circle((goal[a], goal[b]), tolerance, fill=False, edgecolor="goldenrod", linestyle="--",
                                linewidth=1.5, zorder=9))


def finish_view(ax, world, view, name):
    """Equal aspect, limits at the world's bounds projected (padded) or the drawing's, labels and the view's name."""
    a, b, _ = view
    ax.set_aspect("equal")
    if world is not None and world["bounds"] is not None:
        lo, hi = world["bounds"]
        pad = 0.03 * max(hi[a] - lo[a], hi[b] - lo[b])
        ax.set_xlim(lo[a] - pad, hi[a] + pad)
        ax.set_ylim(lo[b] - pad, hi[b] + pad)
    else:
        ax.margins(0.08)
        ax.autoscale_view()
    ax.set_xlabel(f"{AXIS_NAMES[a]} (m)")
    ax.set_ylabel(f"{AXIS_NAMES[b]} (m)")
    ax.text(0.01, 0.99, name, transform=ax.transAxes, ha="left", va="top", fontsize="small", color="0.3",
            zorder=10)


def speed_norm(plans):
    """One colour scale of speed for every plan drawn."""
    speeds = np.concatenate([sample_states(p["segments"], 50)[1] for p in plans] + [np.zeros(1)])
    return Normalize(vmin=0.0, vmax=max(float(speeds.max()), 1e-9))


def draw_views(axes, plan, views, norm, title=None):
    """A plan in each of `views` (top, side) onto `axes`: world, tree, trajectory by speed, contacts, start, goal."""
    path = sample_states(plan["segments"], 100)[0]
    margin = plan["problem"].get("vehicle_radius", 0.0) or 0.0
    for ax, view, name in zip(axes, views, ("top view", "side view")):
        draw_world_view(ax, plan["world"], path, view, margin)
        draw_tree_view(ax, plan["tree"], view)
        draw_trajectory_view(ax, plan, view, norm)
        draw_start_goal_view(ax, plan, view)
        finish_view(ax, plan["world"], view, name)
    axes[0].set_title(describe(plan) if title is None else title, fontsize="medium")


def _views_size(world, views, width):
    """Heights (inches) of the top and side view's axes at `width` and equal aspect."""
    if world is None or world["bounds"] is None:
        return [width * 0.8, width * 0.5]
    lo, hi = world["bounds"]
    return [float(np.clip(width * (hi[b] - lo[b]) / (hi[a] - lo[a]), 0.25 * width, 1.6 * width))
            for a, b, _ in views]


def plot_views(plans, title, overlay=False):
    """A new figure of 3D plans: per plan a column of a top view over a side view (side_view(); an x-z side view
    shares the top view's x axis), the trajectories coloured by speed with a colour bar; `overlay` puts every
    trajectory onto one column in its own colour, with a legend, the first world and the first start and goal."""
    views = (TOP_VIEW, side_view(plans))
    world = next((p["world"] for p in plans if p["world"] is not None), None)
    heights = _views_size(world, views, PANEL_WIDTH)
    columns = 1 if overlay else len(plans)
    fig, axes = plt.subplots(2, columns, figsize=((PANEL_WIDTH + 0.9) * columns + 1.0, sum(heights) + 2.0),
                             squeeze=False, height_ratios=heights, sharex="col" if views[1][0] == 0 else False,
                             layout="constrained")
    norm = speed_norm(plans)
    if overlay:
        top, side = axes[0, 0], axes[1, 0]
        path = np.concatenate([sample_states(p["segments"], 100)[0] for p in plans])
        margin = plans[0]["problem"].get("vehicle_radius", 0.0) or 0.0
        for ax, view, name in zip((top, side), views, ("top view", "side view")):
            draw_world_view(ax, world, path, view, margin)
            for k, plan in enumerate(plans):
                draw_trajectory_view(ax, plan, view, norm, OVERLAY_COLORS[k % len(OVERLAY_COLORS)],
                                     label=describe(plan) if ax is top else None)
            draw_start_goal_view(ax, plans[0], view)
            finish_view(ax, world, view, name)
        top.legend(loc="best", fontsize="small")
        if title is None:
            title = plans[0]["problem"].get("name") or None
    else:
        for k, plan in enumerate(plans):
            draw_views(axes[:, k], plan, views, norm)
        fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=SPEED_MAP), ax=axes, label="speed (m/s)", shrink=0.8)
        handles = [h for h in legend_handles(any(p["tree"] is not None for p in plans))
                   if h.get_label() != "trajectory"]
        handles.insert(1, Line2D([], [], color="tab:red", marker=r"$\uparrow$", linestyle="none",
                                 label="contact normal"))
        legend = fit_legend(fig, handles)
        bottom = (legend.get_window_extent(fig.canvas.get_renderer()).height + 6) / fig.bbox.height
        fig.get_layout_engine().set(rect=(0, bottom, 1, 1 - bottom))
        if title is None:
            names = sorted({p["problem"].get("name", "") for p in plans} - {""})
            title = ", ".join(names) if names else None
    if title:
        fig.suptitle(title)
    return fig


def _draw_spatial_plan(plan, ax, title):
    """draw_plan of a 3D plan: both views into a new figure (ax None) or a pair of axes, the top view into one."""
    if ax is None:
        fig = plot_views([plan], None)
        top, side = fig.axes[0], fig.axes[1]
        if title is not None:
            top.set_title(title, fontsize="medium")
        return top, side
    pair = list(ax) if isinstance(ax, (list, tuple, np.ndarray)) else [ax]
    views = (TOP_VIEW, side_view([plan]))[: len(pair)]
    draw_views(pair, plan, views, speed_norm([plan]), title)
    _legend_below(pair[-1], legend_handles(plan["tree"] is not None))  # as a planar plan's axes of your own
    return tuple(pair) if len(pair) > 1 else pair[0]
