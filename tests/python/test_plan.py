"""Problem, Plan, Trajectory and Tree: fields against the problem file, round trips, the trajectory against its own
polynomials, the tree's structure, parameters, the GIL and Ctrl+C."""
import configparser
import json
import math
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import cirrt


@pytest.fixture(scope="module")
def tunnel(configs):
    return cirrt.Problem.load(str(configs / "tunnel.cfg"))


@pytest.fixture(scope="module")
def tunnel_plan(tunnel):
    return tunnel.plan(seed=7, time=600, iterations=2500)  # (a plan with a contact: the tests below read it)


def test_problem_fields_are_the_files(tunnel, configs):
    ini = configparser.ConfigParser(inline_comment_prefixes=None)
    ini.read(configs / "tunnel.cfg")
    keys = ini["problem"]
    assert tunnel.name == keys["name"] and tunnel.dimension == int(keys["dimension"])
    np.testing.assert_array_equal(tunnel.start.position[:2], [float(keys["start.x"]), float(keys["start.y"])])
    np.testing.assert_array_equal(tunnel.goal.position[:2], [float(keys["goal.x"]), float(keys["goal.y"])])
    for attribute, key in (("velocity_max", "velocity.max"), ("acceleration_max", "acceleration.max"),
                           ("vehicle_radius", "vehicle.radius"), ("thrust_min", "vehicle.thrust.min"),
                           ("thrust_max", "vehicle.thrust.max"), ("rate_max", "vehicle.rate.max"),
                           ("restitution", "collision.restitution"), ("kappa", "collision.kappa"),
                           ("max_normal_speed", "collision.max_normal_speed")):
        assert getattr(tunnel, attribute) == float(keys[key]), attribute
    assert tunnel.planners[:2] == ["cirrtstar", "cerrtstar"]
    assert len(tunnel.world) == len(tunnel.world.obstacles) > 0
    assert tunnel.world_path.endswith("tunnel.yaml")


def test_parse_names_the_source(configs):
    text = (configs / "tunnel.cfg").read_text()
    problem = cirrt.Problem.parse(text, "mine.cfg", str(configs))
    assert problem.source == "mine.cfg" and problem.name == "tunnel"
    with pytest.raises(ValueError, match=r"mine\.cfg: line \d+: .*'start\.x'.*'one'"):
        cirrt.Problem.parse(text.replace("start.x = 1\n", "start.x = one\n"), "mine.cfg", str(configs))
    with pytest.raises(ValueError, match=r"mine\.cfg: .*world"):
        cirrt.Problem.parse(text, "mine.cfg", "/nonexistent")


def test_trajectory_follows_its_polynomials(tunnel, tunnel_plan):
    trajectory = tunnel_plan.trajectory
    assert tunnel_plan.solved and tunnel_plan.exact and trajectory is not None
    segments = trajectory.segments
    assert segments[0].t0 == 0.0 and segments[-1].t1 == pytest.approx(trajectory.duration)
    np.testing.assert_allclose(segments[0].start.position, tunnel.start.position, atol=1e-12)
    np.testing.assert_allclose(segments[-1].end.position, tunnel.goal.position, atol=1e-9)
    samples = trajectory.sample(0.005)
    for k, segment in enumerate(segments):
        inside = (samples["segment"] == k)
        tau = samples["t"][inside] - segment.t0
        powers = tau[:, None] ** np.arange(6)[None, :]
        np.testing.assert_allclose(samples["p"][inside], powers @ segment.coefficients.T, rtol=0, atol=1e-9)
        # velocity: the polynomial's derivative
        dpowers = np.arange(1, 6)[None, :] * tau[:, None] ** np.arange(5)[None, :]
        np.testing.assert_allclose(samples["v"][inside], dpowers @ segment.coefficients[:, 1:].T, atol=1e-9)
    # thrust: |a - g| with the problem's gravity
    g = np.array([0.0, 0.0, -tunnel.gravity])
    np.testing.assert_allclose(samples["thrust"], np.linalg.norm(samples["a"] - g, axis=1), rtol=1e-12)
    # each contact: its segment ends in it, the next starts from the post-collision velocity
    ends = [k for k, s in enumerate(segments) if s.ends_in_collision]
    assert len(ends) == len(trajectory.contacts) == tunnel_plan.figures["contacts"] >= 1
    for contact, k in zip(trajectory.contacts, ends):
        assert contact.time == pytest.approx(segments[k].t1)
        np.testing.assert_allclose(segments[k].end.velocity, contact.velocity_before, atol=1e-9)
        np.testing.assert_allclose(segments[k + 1].start.velocity, contact.velocity_after, atol=1e-9)
        v_n = contact.velocity_before @ contact.normal
        assert v_n < 0  # into the surface
        assert contact.velocity_after @ contact.normal == pytest.approx(-tunnel.restitution * v_n)  # Eq. 3
    assert samples["collision"].sum() == len(trajectory.contacts)


def test_json_round_trip(tunnel, tunnel_plan):
    text = tunnel_plan.trajectory.to_json()
    doc = json.loads(text)
    assert doc["format"] == "cirrt.trajectory.v1" and len(doc["segments"]) == len(tunnel_plan.trajectory.segments)
    again = cirrt.Trajectory.from_json(text, tunnel)
    # the segments are rebuilt from their end states: equal to rounding
    redone = json.loads(again.to_json())
    for a, b in zip(redone["segments"], doc["segments"]):
        assert a["ends_in_collision"] == b["ends_in_collision"]
        for key in ("t0", "t1", "p0", "v0", "a0", "p1", "v1", "a1", "coefficients"):
            np.testing.assert_allclose(a[key], b[key], rtol=1e-12, atol=1e-12, err_msg=key)
    assert redone["collisions"] == doc["collisions"]
    # a plan file holds the trajectory too
    from_plan = cirrt.Trajectory.from_json(tunnel_plan.to_json(), tunnel)
    assert from_plan.duration == tunnel_plan.trajectory.duration
    with pytest.raises(ValueError, match="segments"):
        bad = dict(doc)
        bad["segments"] = [dict(doc["segments"][0], t1=-1.0)] + doc["segments"][1:]
        cirrt.Trajectory.from_json(json.dumps(bad), tunnel)
    with pytest.raises(ValueError, match="gravity: .* is not the problem's"):
        cirrt.Trajectory.from_json(json.dumps(dict(doc, gravity=[0.0, 0.0, -1.62])), tunnel)
    with pytest.raises(ValueError, match="not JSON"):
        cirrt.Trajectory.from_json("{", tunnel)
    with pytest.raises(ValueError, match="format"):
        cirrt.Trajectory.from_json('{"format": "other"}', tunnel)
    with pytest.raises(ValueError, match="not JSON"):
        cirrt.Trajectory.from_json(text.replace('"duration": ', '"duration": 1e400, "x": ', 1), tunnel)
    with pytest.raises(ValueError, match="not JSON"):
        cirrt.Trajectory.from_json("\xff", tunnel)


def test_sample_and_state_refuse_bad_times(tunnel_plan):
    trajectory = tunnel_plan.trajectory
    for dt in (0.0, -0.01, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="step"):
            trajectory.sample(dt)
    with pytest.raises(ValueError, match="more than 10\\^7"):
        trajectory.sample(1e-7)
    with pytest.raises(ValueError, match="NaN"):
        trajectory.state(float("nan"))
    # one sample per step and the end, and the end exactly
    samples = trajectory.sample(0.5)
    assert len(samples["t"]) == math.floor(trajectory.duration / 0.5 - 1e-9) + 2
    assert samples["t"][-1] == trajectory.duration and samples["t"][0] == 0.0


def test_messages_keep_bytes_that_are_not_utf8(tmp_path):
    bad = tmp_path / "bytes.cfg"
    bad.write_bytes(b"[problem]\nst\xe9rt.x = 1\n")
    with pytest.raises(ValueError, match=r"line 2: unknown key 'st\\xe9rt\.x'"):
        cirrt.Problem.load(str(bad))


def test_save_writes_the_plan_file(tunnel_plan, tmp_path):
    tunnel_plan.save(str(tmp_path / "plan.json"))
    assert (tmp_path / "plan.json").read_text() == tunnel_plan.to_json()
    with pytest.raises(ValueError, match="cannot open"):
        tunnel_plan.save(str(tmp_path / "missing" / "plan.json"))


def test_tree_is_a_tree(tunnel_plan):
    tree = tunnel_plan.tree
    n = len(tree)
    assert tree.positions.shape == tree.velocities.shape == tree.accelerations.shape == (n, 3)
    assert tree.times.shape == tree.tags.shape == tree.parents.shape == (n,)
    assert set(np.unique(tree.tags)) <= {cirrt.Tree.REGULAR, cirrt.Tree.COLLISION, cirrt.Tree.POST_COLLISION}
    assert np.count_nonzero(tree.tags == cirrt.Tree.COLLISION) == tunnel_plan.figures["collision_nodes"]
    roots = np.flatnonzero(tree.parents == -1)
    assert len(roots) == 1 and tree.times[roots[0]] == 0.0
    # every node reaches the root, and time increases along every edge
    children = tree.parents >= 0
    assert np.all(tree.times[children] >= tree.times[tree.parents[children]])
    node = np.arange(n)
    for _ in range(n):
        moving = tree.parents[node] >= 0
        if not moving.any():
            break
        node[moving] = tree.parents[node[moving]]
    assert np.all(node == roots[0])
    # a post-collision node sits where its collision node is
    post = np.flatnonzero(tree.tags == cirrt.Tree.POST_COLLISION)
    np.testing.assert_array_equal(tree.tags[tree.parents[post]], cirrt.Tree.COLLISION)
    np.testing.assert_allclose(tree.positions[post], tree.positions[tree.parents[post]], atol=1e-12)


def test_parameters_reach_the_planner(tunnel):
    ce = tunnel.plan(seed=3, time=600, iterations=800, collision_inclusive=False, name="CE")
    assert ce.planner == "CE" and ce.figures["collision_nodes"] == 0 and ce.figures["contacts"] == 0
    with pytest.raises(ValueError, match=r"tunnel\.cfg: planner 'cirrtstar': parameter 'goal_bias' = '7': "
                                         r"CIRRTstar: goal_bias must be in \[0, 1\], got 7"):
        tunnel.plan(goal_bias=7)
    with pytest.raises(ValueError, match="unknown parameter"):
        tunnel.plan(bogus=1)
    with pytest.raises(ValueError, match="unknown planner 'nope'"):
        tunnel.plan("nope")
    for bad, message in ((dict(time=-1.0), "time"), (dict(time=float("nan")), "time"), (dict(time=0.0), "time"),
                         (dict(time=1e10), "time"), (dict(iterations=0), "iterations"), (dict(iterations=-5), "iterations"),
                         (dict(iterations=1.5), "iterations"), (dict(seed=-1), "seed"), (dict(seed=2**70), "seed"),
                         (dict(seed="1"), "seed"), (dict(name=None), "name"), (dict(name=""), "name"),
                         (dict(goal_bias=None), "goal_bias"),
                         (dict(neighbour_index_min_nodes=-1), "would read it as 4294967295"),
                         (dict(neighbour_index_min_nodes=1.5), "expected an integer")):
        with pytest.raises(ValueError, match=message):
            tunnel.plan(**bad)
    # NumPy numbers are numbers
    plan = tunnel.plan(seed=np.int64(3), iterations=np.int32(300), collision_inclusive=np.bool_(False),
                       goal_bias=np.float32(0.25))
    assert plan.figures["collision_nodes"] == 0


def test_threads_plan_reproducibly_and_the_tree_holds_every_thread(tunnel):
    # plan(threads=N) is CIRRTstar's parameter: with a seed and an iteration budget (counted over the threads) the
    # same plan on every run; the tree holds one tree per thread, each with its root at the start
    a = tunnel.plan(seed=5, time=600, iterations=900, threads=2)
    b = tunnel.plan(seed=5, time=600, iterations=900, threads=2)
    assert a.solved and a.to_json() == b.to_json()
    assert a.to_json() != tunnel.plan(seed=5, time=600, iterations=900).to_json()
    roots = np.flatnonzero(a.tree.parents == -1)
    assert len(roots) == 2 and np.all(a.tree.times[roots] == 0.0)
    assert a.figures["nodes"] == np.count_nonzero(a.tree.tags != cirrt.Tree.POST_COLLISION)
    assert a.figures["collision_nodes"] == np.count_nonzero(a.tree.tags == cirrt.Tree.COLLISION)
    with pytest.raises(ValueError, match=r"threads must be in \[0, 1024\]"):
        tunnel.plan(threads=5000)


def test_stock_planners_plan_too(tunnel):
    plan = tunnel.plan("geometric_rrt", seed=11, time=600, iterations=1000)
    assert plan.planner == "geometric_RRT" and len(plan.tree) >= 1
    assert plan.figures["collision_nodes"] == 0 and plan.figures["nodes"] == len(plan.tree)
    roots = plan.tree.positions[plan.tree.parents == -1]
    assert any(np.array_equal(r, tunnel.start.position) for r in roots)
    # each seeded call sets OMPL's global seed again: the same seed, the same plan, in one process
    assert tunnel.plan("geometric_rrt", seed=11, time=600, iterations=1000).to_json() == plan.to_json()


def test_control_planners_have_no_minimum_jerk_trajectory(tunnel):
    plan = tunnel.plan("control_rrt", seed=1, time=600, iterations=200)
    assert plan.planner == "control_RRT (jerk)" and plan.figures["nodes"] >= 1
    for call in (lambda: plan.trajectory, plan.to_json, lambda: cirrt.plot(plan)):
        with pytest.raises(ValueError, match="control planner 'control_rrt' returns piecewise-constant jerk"):
            call()


def test_problem_fields_are_copies_and_its_world_is_read_only(configs):
    problem = cirrt.Problem.load(str(configs / "tunnel.cfg"))
    start = problem.start
    start.position = (9, 9, 9)
    np.testing.assert_array_equal(problem.start.position, [1, 2, 0])
    with pytest.raises(ValueError, match="cannot change"):
        problem.world.add_box((0, 0, 0), (1, 1, 1))
    with pytest.raises(ValueError, match="cannot change"):
        problem.world.set_bounds((0, 0, 0), (1, 1, 1))
    assert len(problem.world) == 3
    world = cirrt.World()
    world.add_box((0, 0, 0), (1, 1, 1))
    cirrt.RapidCollisionDetector(world, 0.1)
    with pytest.raises(ValueError, match="cannot change"):
        world.add_sphere((3, 0, 0), 1.0)


def test_a_plan_in_a_daemon_thread_does_not_abort_the_exit(configs):
    script = textwrap.dedent(f"""
        import threading, time, cirrt
        problem = cirrt.Problem.load({str(configs / "tunnel.cfg")!r})
        threading.Thread(target=lambda: problem.plan(time=30.0), daemon=True).start()
        time.sleep(0.3)
        """)
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=100)
    assert run.returncode == 0, run.stderr


def test_the_gil_is_released_while_planning(tunnel):
    done = threading.Event()
    result = {}

    def work():
        result["plan"] = tunnel.plan(seed=1, time=600, iterations=4000)
        done.set()

    thread = threading.Thread(target=work)
    ticks = 0
    thread.start()
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    thread.join()
    assert result["plan"].solved
    assert ticks >= 10  # the main thread ran all along (the plan takes ~0.1-0.3 s)


@pytest.mark.parametrize("threads", [1, 2])
def test_ctrl_c_stops_the_planner_with_keyboard_interrupt(configs, threads):
    script = textwrap.dedent(f"""
        import os, signal, threading, time, cirrt
        # Python's handler, even when SIGINT came ignored (a shell's background job): then Python installs none
        signal.signal(signal.SIGINT, signal.default_int_handler)
        problem = cirrt.Problem.load({str(configs / "tunnel.cfg")!r})
        threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT)).start()
        begin = time.monotonic()
        try:
            problem.plan(time=120.0, threads={threads})
        except KeyboardInterrupt:
            print("interrupted after", time.monotonic() - begin)
        """)
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=100)
    assert run.returncode == 0, run.stderr
    assert run.stdout.startswith("interrupted after")
    assert float(run.stdout.split()[-1]) < 10.0
