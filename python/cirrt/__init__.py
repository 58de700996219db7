"""cirrt: collision-inclusive RRT* for multicopters (Zha and Mueller, ICRA 2021), on OMPL.

Plan a problem file and use the result as NumPy arrays::

    import cirrt
    problem = cirrt.Problem.load("benchmark_configs/tunnel.cfg")
    plan = problem.plan("cirrtstar", time=1.0, seed=1)
    print(plan.figures)                       # what cirrt_plan prints
    samples = plan.trajectory.sample(0.01)    # t, p, v, a, j, thrust, ... as arrays
    cirrt.plot(plan)                          # what cirrt_plan --plot draws

The classes come from the C++ library the command-line tools use (the module cirrt._cirrt): Problem, Plan,
Trajectory, Segment, TrajectoryContact, Tree, State, MinimumJerkPrimitive, InputFeasibilityChecker, World,
RapidCollisionDetector, Contact, RestitutionCollisionModel; OMPL_VERSION is the OMPL the module was compiled
against (and loads). Bad input raises ValueError with the message the command line prints (file, line, key,
value). cirrt.plot needs matplotlib: pip install 'cirrt[plot]'.
"""
import json as _json

from ._cirrt import (  # noqa: F401
    OMPL_VERSION,
    Contact,
    InputFeasibilityChecker,
    MinimumJerkPrimitive,
    Plan,
    Problem,
    RapidCollisionDetector,
    RestitutionCollisionModel,
    Segment,
    State,
    Trajectory,
    TrajectoryContact,
    Tree,
    World,
)

__all__ = [
    "OMPL_VERSION",
    "Contact",
    "InputFeasibilityChecker",
    "MinimumJerkPrimitive",
    "Plan",
    "Problem",
    "RapidCollisionDetector",
    "RestitutionCollisionModel",
    "Segment",
    "State",
    "Trajectory",
    "TrajectoryContact",
    "Tree",
    "World",
    "plot",
]


def plot(plan, ax=None, title=None):
    """Draw a plan as cirrt_plan --plot does (demos/plot_plan.py, the same code: cirrt.plotting): the world, the
    tree (regular nodes green, collision nodes red), the trajectory with its contacts, start and goal. A planar
    problem is drawn in the x-y plane; a 3D problem in a top view and a side view (x-z or y-z), the
    trajectory coloured by speed, the contacts with their normals, and in each view only the obstacles the
    trajectory passes at their depth. ``plan`` is a Plan or a plan file's parsed JSON (a dict); ``ax`` a matplotlib
    axes, for a 3D plan also a pair (top, side) (None: a new figure). Returns the axes drawn: a 3D plan's pair
    when it drew both views. Needs matplotlib."""
    try:
        from . import plotting
    except ImportError as e:
        if e.name is None or e.name.split(".")[0] != "matplotlib":
            raise
        raise ImportError("cirrt.plot needs matplotlib, which is not installed: pip install 'cirrt[plot]' (or "
                          "Debian's python3-matplotlib)", name="matplotlib") from None

    doc = _json.loads(plan.to_json()) if isinstance(plan, Plan) else plan
    return plotting.draw_plan(doc, ax=ax, title=title)
