"""cirrt.plot draws what cirrt_plan --plot draws (the same module, cirrt.plotting)."""
import json

import numpy as np
import pytest

import cirrt

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


@pytest.fixture(scope="module")
def gap_plan(configs):
    return cirrt.Problem.load(str(configs / "gap.cfg")).plan(seed=2, time=600, iterations=1500)


def test_plot_draws_world_tree_and_trajectory(gap_plan, tmp_path):
    ax = cirrt.plot(gap_plan)
    assert len(ax.patches) >= len(gap_plan.problem.world)  # one patch per obstacle (and the bounds)
    assert ax.collections, "the tree's edges"
    assert "CIRRTstar" in ax.get_title()
    ax.figure.savefig(tmp_path / "gap.png")
    assert (tmp_path / "gap.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    plt.close(ax.figure)


def test_plot_onto_given_axes_and_from_a_plan_file(gap_plan, tmp_path):
    fig, axes = plt.subplots(1, 2)
    assert cirrt.plot(gap_plan, ax=axes[0], title="mine") is axes[0]
    assert axes[0].get_title() == "mine"
    gap_plan.save(str(tmp_path / "plan.json"))
    cirrt.plot(json.loads((tmp_path / "plan.json").read_text()), ax=axes[1])
    assert len(axes[1].patches) == len(axes[0].patches)
    plt.close(fig)


def test_plot_refuses_a_bad_document():
    from cirrt import plotting

    with pytest.raises(plotting.PlanError, match="format"):
        cirrt.plot({"format": "other"})


@pytest.fixture(scope="module")
def corridor_plan(configs):
    """A 3D plan: corridor3d, whose duct has a floor, a ceiling and side walls around the trajectory."""
    return cirrt.Problem.load(str(configs / "corridor3d.cfg")).plan(seed=1, time=600, iterations=3000)


def _names_drawn(world, path, view):
    from cirrt import plotting

    return {o[1] for o in plotting.cut_obstacles(world, path, view, 0.1)}


def test_3d_plot_has_a_top_and_a_side_view(corridor_plan, tmp_path):
    top, side = cirrt.plot(corridor_plan)
    assert (top.get_xlabel(), top.get_ylabel()) == ("x (m)", "y (m)")
    # corridor3d's trajectory runs 3.5 m along x and 0.5 m in y: the side view is the x-z plane, sharing x
    assert (side.get_xlabel(), side.get_ylabel()) == ("x (m)", "z (m)")
    assert top.get_shared_x_axes().joined(top, side)
    # coloured by speed: the line's values are the speeds, checked against finite differences of the samples
    samples = corridor_plan.trajectory.sample(0.001)
    speed = np.linalg.norm(np.gradient(samples["p"], samples["t"], axis=0), axis=1)
    lines = [c for c in side.collections if c.get_array() is not None and len(c.get_array()) > 100]
    assert len(lines) == 1
    values = np.asarray(lines[0].get_array())
    assert values.min() >= 0 and abs(values.max() - speed.max()) < 0.02 * speed.max()
    side.figure.canvas.draw()  # (the colours are mapped when drawn)
    assert len(np.unique(lines[0].get_colors(), axis=0)) > 20  # many colours along the path
    # each contact's normal: an arrow per contact in each view
    arrows = [c for c in side.collections if type(c).__name__ == "Quiver"]
    assert len(arrows) == 1 and len(arrows[0].U) == len(corridor_plan.trajectory.contacts) > 0
    top.figure.savefig(tmp_path / "corridor3d.png")
    assert (tmp_path / "corridor3d.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    plt.close(top.figure)


def test_3d_views_leave_out_what_would_cover_the_path(corridor_plan):
    from cirrt import plotting

    plan = plotting.check_plan(json.loads(corridor_plan.to_json()))
    path = plotting.sample_states(plan["segments"])[0]
    top = _names_drawn(plan["world"], path, plotting.TOP_VIEW)
    side = _names_drawn(plan["world"], path, (0, 2, 1))
    # from above: the floor and ceiling of the first leg lie under and over the whole path there (it touches the
    # ceiling: the side view shows that), and so does the inner wall of the second leg, which the path passes
    # under; the walls it flies between are drawn (the world file's names and extents, corridor3d.yaml)
    assert {"floor", "ceiling", "inner_wall"}.isdisjoint(top)
    assert {"side_low_leg1", "side_high_leg1", "side_low_leg2", "side_high_leg2", "bend_wall"} <= top
    # from the side: the side walls lie beside the whole path; the floor, ceiling and bend wall are drawn
    assert {"side_low_leg1", "side_high_leg1", "side_low_leg2", "side_high_leg2"}.isdisjoint(side)
    assert {"floor", "ceiling", "bend_wall", "inner_wall", "top_cap"} <= side


def test_3d_side_view_follows_the_longer_horizontal_extent():
    from cirrt import plotting

    def plan_along(direction):
        c = np.zeros((3, 6))
        c[:, 1] = direction  # p(t) = direction t for 2 s
        return {"segments": [(0.0, 2.0, c)], "problem": {}, "tree": None}

    assert plotting.side_view([plan_along([1.0, 0.2, 0.0])]) == (0, 2, 1)
    assert plotting.side_view([plan_along([0.2, 1.0, 0.5])]) == (1, 2, 0)


def test_planar_plots_stay_one_top_view(gap_plan):
    ax = cirrt.plot(gap_plan)
    assert len(ax.figure.axes) == 1 and (ax.get_xlabel(), ax.get_ylabel()) == ("x (m)", "y (m)")
    plt.close(ax.figure)


def test_a_map_plan_names_its_map_and_is_drawn_from_it(configs, tmp_path):
    """A plan of a world above inline_obstacles names the map (file, size, CRC-32); plotting reads the map back:
    with the package, the planner's own merged boxes; with worldfile.py's standalone reader (what plot_plan.py
    uses without the package), the map's occupied leaves, the same space. Another map is refused."""
    import zlib

    from cirrt import plotting, worldfile
    problem = cirrt.Problem.load(str(configs / "room.cfg"))
    plan = problem.plan(seed=12, time=600, iterations=300)
    full, light = tmp_path / "full.json", tmp_path / "light.json"
    plan.save(str(full))
    plan.save(str(light), inline_obstacles=100)
    doc = json.loads(light.read_text())
    assert doc["world"]["obstacles"] is None
    assert doc["world"]["obstacle_count"] == len(problem.world) == 976
    room = (configs / "room.bt").read_bytes()
    assert doc["world"]["file"]["bytes"] == len(room)
    assert doc["world"]["file"]["crc32"] == zlib.crc32(room)
    assert json.loads(plan.to_json(inline_obstacles=100)) == doc
    assert light.stat().st_size < full.stat().st_size
    merged = plotting.load_plan(str(full))["world"]["obstacles"]
    assert len(plotting.load_plan(str(light))["world"]["obstacles"]) == len(merged)
    # the standalone reader: 36 308 occupied leaves (make_room_map's count), the merged boxes' volume, each leaf's
    # centre inside a merged box
    lows, edges, res = worldfile.occupied_leaves(str(configs / "room.bt"))
    assert len(lows) == 36308 and res == 0.05
    boxes = [o for o in problem.world.obstacles]
    low = np.array([b["center"] - b["size"] / 2 for b in boxes])
    high = np.array([b["center"] + b["size"] / 2 for b in boxes])
    assert np.isclose(np.prod(high - low, axis=1).sum(), (edges.astype(float) ** 3).sum() * res ** 3)
    centres = (lows + edges[:, None] / 2.0) * res
    for first in range(0, len(centres), 4000):
        c = centres[first:first + 4000, None, :]
        assert ((c > low[None]) & (c < high[None])).all(axis=2).any(axis=1).all()
    # another map (its CRC-32 changed in the plan): refused, naming the key and the file
    doc["world"]["file"]["crc32"] ^= 1
    (tmp_path / "other.json").write_text(json.dumps(doc))
    with pytest.raises(plotting.PlanError, match=r"world.file: the plan was made in room.bt of [0-9]+ bytes"):
        plotting.load_plan(str(tmp_path / "other.json"))
    doc["world"]["file"]["path"] = str(tmp_path / "nowhere.bt")
    (tmp_path / "gone.json").write_text(json.dumps(doc))
    with pytest.raises(plotting.PlanError, match=r"world file room.bt is neither at"):
        plotting.load_plan(str(tmp_path / "gone.json"))


def test_the_standalone_map_reader_refuses_a_corrupt_map(tmp_path):
    from cirrt import worldfile
    header = b"# Octomap OcTree binary file\nid OcTree\nsize 100000\nres 0.05\ndata\n"
    (tmp_path / "deep.bt").write_bytes(header + b"\xff" * 4000)
    with pytest.raises(worldfile.WorldFileError, match="deeper than octomap's 16 levels"):
        worldfile.occupied_leaves(str(tmp_path / "deep.bt"))
    (tmp_path / "cut.bt").write_bytes(header + b"\xff\x00")
    with pytest.raises(worldfile.WorldFileError, match="truncated or corrupt data"):
        worldfile.occupied_leaves(str(tmp_path / "cut.bt"))


def _chain(binary, depth, kind="OcTree", log_odds=1.0):
    """A map of one cell at the end of a chain of inner nodes (as tests/test_octomap.cpp's): .bt, `depth` records
    of child 0 inner and one of child 0 an occupied leaf; .ot, `depth` records with child 0 and a leaf's."""
    import struct
    payload = struct.pack("<f", log_odds) + (b"abc" if kind == "ColorOcTree" else b"")
    data = (b"\x03\x00" * depth + b"\x02\x00") if binary else (payload + b"\x01") * depth + payload + b"\x00"
    nodes = depth + (2 if binary else 1)
    first = b"# Octomap OcTree binary file\n" if binary else b"# Octomap OcTree file\n"
    return first + b"id " + kind.encode() + b"\nsize %d\nres 0.1\ndata\n" % nodes + data


def test_the_standalone_map_reader_decodes_to_octomaps_depth_and_no_deeper(tmp_path):
    from cirrt import worldfile
    for kind in ("OcTree", "ColorOcTree", "OcTreeStamped"):
        for binary, depth in ((True, 15), (False, 16)):  # the leaf at depth 16, the finest cell: (-32768, ...)
            path = tmp_path / ("ok.bt" if binary else "ok.ot")
            path.write_bytes(_chain(binary, depth, kind))
            lows, edges, res = worldfile.occupied_leaves(str(path))
            assert lows.tolist() == [[-32768, -32768, -32768]] and edges.tolist() == [1] and res == 0.1, kind
        for binary, depth in ((True, 16), (False, 17)):
            path = tmp_path / ("deep.bt" if binary else "deep.ot")
            path.write_bytes(_chain(binary, depth, kind))
            with pytest.raises(worldfile.WorldFileError, match="deeper than octomap's 16 levels"):
                worldfile.occupied_leaves(str(path))
    # a free leaf (log-odds below octomap's threshold 0) is no obstacle; another tree type's .ot is refused
    (tmp_path / "free.ot").write_bytes(_chain(False, 16, "ColorOcTree", log_odds=-0.5))
    assert len(worldfile.occupied_leaves(str(tmp_path / "free.ot"))[0]) == 0
    (tmp_path / "count.ot").write_bytes(_chain(False, 16, "CountingOcTree"))
    with pytest.raises(worldfile.WorldFileError, match="files of type 'CountingOcTree' are not read"):
        worldfile.occupied_leaves(str(tmp_path / "count.ot"))
