"""The building blocks from Python against independent truth: the vectorised primitive against per-element calls
and its boundary conditions, first contacts against dense sampling of the distance to the obstacles, the collision
model against the paper's equations, the feasibility verdicts against sampled thrust, and bad input."""
import math

import numpy as np
import pytest

import cirrt


def random_state(rng, spread=2.0):
    return cirrt.State(rng.uniform(-spread, spread, 3), rng.uniform(-1, 1, 3), rng.uniform(-1, 1, 3))


def test_vectorised_primitive_equals_per_element_calls():
    rng = np.random.default_rng(1)
    for _ in range(20):
        p = cirrt.MinimumJerkPrimitive(random_state(rng), random_state(rng), rng.uniform(0.3, 3.0))
        t = np.sort(rng.uniform(0.0, p.duration, 50))
        for name in ("position", "velocity", "acceleration", "jerk"):
            many = getattr(p, name)(t)
            assert many.shape == (50, 3)
            np.testing.assert_array_equal(many, np.array([getattr(p, name)(float(x)) for x in t]))
        np.testing.assert_array_equal(p.thrust(t), np.array([p.thrust(float(x)) for x in t]))
        assert p.position([0.0, p.duration]).shape == (2, 3)  # lists work too


def test_primitive_meets_its_boundary_conditions_and_derivatives():
    rng = np.random.default_rng(2)
    for _ in range(20):
        a, b, T = random_state(rng), random_state(rng), rng.uniform(0.5, 2.0)
        p = cirrt.MinimumJerkPrimitive(a, b, T)
        for x, y in ((p.start, a), (p.end, b)):
            np.testing.assert_allclose(x.position, y.position, atol=1e-9)
            np.testing.assert_allclose(x.velocity, y.velocity, atol=1e-9)
            np.testing.assert_allclose(x.acceleration, y.acceleration, atol=1e-9)
        # derivatives by central differences
        t, h = np.linspace(0.1, T - 0.1, 30), 1e-5
        np.testing.assert_allclose((p.position(t + h) - p.position(t - h)) / (2 * h), p.velocity(t), atol=1e-6)
        np.testing.assert_allclose((p.acceleration(t + h) - p.acceleration(t - h)) / (2 * h), p.jerk(t), atol=1e-5)
        # the cost: the integral of |j|^2 by Simpson's rule on 2001 points
        s = np.linspace(0.0, T, 2001)
        j2 = np.sum(p.jerk(s) ** 2, axis=1)
        simpson = (s[1] - s[0]) / 3 * (j2[0] + j2[-1] + 4 * j2[1:-1:2].sum() + 2 * j2[2:-1:2].sum())
        assert p.cost == pytest.approx(simpson, rel=1e-8)
        # coefficients: the polynomial
        powers = t[:, None] ** np.arange(6)[None, :]
        np.testing.assert_allclose(powers @ p.coefficients.T, p.position(t), atol=1e-9)


def box_distance(points, center, size):
    """Distance from each point to an axis-aligned box (0 inside)."""
    d = np.abs(points - center) - np.asarray(size) / 2
    return np.linalg.norm(np.maximum(d, 0.0), axis=1)


def test_first_contact_agrees_with_dense_sampling():
    world = cirrt.World()
    boxes = [((2.0, 0.0, 0.0), (0.4, 3.0, 3.0)), ((0.0, 2.0, 0.0), (3.0, 0.4, 3.0))]
    for center, size in boxes:
        world.add_box(center, size)
    world.add_sphere((-1.5, -1.5, 0.0), 0.5, name="ball")
    radius = 0.1
    detector = cirrt.RapidCollisionDetector(world, radius, 1e-3)
    rng = np.random.default_rng(3)
    contacts = 0
    for _ in range(300):
        start = cirrt.State(rng.uniform(-0.5, 0.5, 3), rng.uniform(-3, 3, 3), (0, 0, 0))
        end = cirrt.State(rng.uniform(-3, 3, 3), rng.uniform(-1, 1, 3), (0, 0, 0))
        p = cirrt.MinimumJerkPrimitive(start, end, rng.uniform(0.5, 2.0))
        t = np.linspace(0.0, p.duration, 20001)
        x = p.position(t)
        gap = np.minimum.reduce([box_distance(x, np.array(c), s) for c, s in boxes] +
                                [np.linalg.norm(x - np.array([-1.5, -1.5, 0.0]), axis=1) - 0.5]) - radius
        inside = np.flatnonzero(gap < 0.0)
        result = detector.first_contact(p)
        if result is None:
            assert inside.size == 0 or gap.min() > -1e-6
            continue
        if isinstance(result, str):
            assert result == "indeterminate"
            continue
        contacts += 1
        assert inside.size > 0
        first = t[inside[0]]
        # never after the true first contact, at most the tolerance (plus the sampling step) before it
        assert first - 1e-3 - (t[1] - t[0]) <= result.time <= first + (t[1] - t[0])
        assert np.linalg.norm(result.normal) == pytest.approx(1.0)
        assert world.obstacle_name(result.obstacle) in ("obstacle_0", "obstacle_1", "ball")
    assert contacts > 30


def test_first_contact_is_the_cpp_detectors(configs, first_contact_reference):
    """The same random primitives through the binding and through the C++ library's detector (a C++ program):
    the same status, time, obstacle, point and normal, to the last bit."""
    rng = np.random.default_rng(6)
    world = cirrt.World.load(str(configs / "tunnel.yaml"))
    detector = cirrt.RapidCollisionDetector(world, 0.1, 1e-3)
    rows = []
    for _ in range(500):
        start = np.concatenate([rng.uniform(0, 6, 2), [0.0], rng.uniform(-3, 3, 2), [0.0], rng.uniform(-2, 2, 2), [0.0]])
        end = np.concatenate([rng.uniform(0, 6, 2), [0.0], rng.uniform(-3, 3, 2), [0.0], [0.0, 0.0, 0.0]])
        rows.append(list(start) + list(end) + [rng.uniform(0.2, 3.0)])
    expected = first_contact_reference(configs / "tunnel.yaml", 0.1, 1e-3, rows)
    assert len(expected) == len(rows)
    contacts = 0
    for row, line in zip(rows, expected):
        r = row
        p = cirrt.MinimumJerkPrimitive(cirrt.State(r[0:3], r[3:6], r[6:9]), cirrt.State(r[9:12], r[12:15], r[15:18]),
                                       r[18])
        result = detector.first_contact(p)
        words = line.split()
        if words[0] == "free":
            assert result is None
        elif words[0] == "indeterminate":
            assert result == "indeterminate"
        else:
            contacts += 1
            assert result.time == float(words[1]) and result.obstacle == int(words[2])
            np.testing.assert_array_equal(result.point, [float(w) for w in words[3:6]])
            np.testing.assert_array_equal(result.normal, [float(w) for w in words[6:9]])
    assert contacts > 50


def test_restitution_model_is_the_papers_equations():
    model = cirrt.RestitutionCollisionModel(0.43, 0.2, 6.5)
    rng = np.random.default_rng(4)
    for _ in range(100):
        n = rng.normal(size=3)
        n /= np.linalg.norm(n)
        v = rng.normal(size=3) * 2
        if v @ n > 0:
            v = -v
        after = model.post_collision_state(cirrt.State((1, 2, 3), v, (1, 1, 1)), n)
        v_n = v @ n
        if abs(v_n) > 6.5:
            assert after is None
            continue
        v_t = v - v_n * n
        reduction = 0.2 * (1 + 0.43) * math.atan(np.linalg.norm(v_t) / abs(v_n)) * abs(v_n)
        expected_t = v_t * max(0.0, 1 - reduction / np.linalg.norm(v_t)) if np.linalg.norm(v_t) > 0 else v_t
        np.testing.assert_allclose(after.velocity, -0.43 * v_n * n + expected_t, atol=1e-12)
        np.testing.assert_array_equal(after.position, [1, 2, 3])
        np.testing.assert_array_equal(after.acceleration, [0, 0, 0])


def test_feasibility_verdicts_agree_with_sampled_inputs():
    checker = cirrt.InputFeasibilityChecker(5.0, 30.0, 20.0)
    rng = np.random.default_rng(5)
    verdicts = set()
    for _ in range(300):
        p = cirrt.MinimumJerkPrimitive(random_state(rng, 1.0), random_state(rng, 3.0), rng.uniform(0.3, 2.0))
        verdict = checker.check(p)
        verdicts.add(verdict)
        f = p.thrust(np.linspace(0.0, p.duration, 5001))
        if verdict == "feasible":
            assert checker.is_feasible(p)
            assert f.min() >= 5.0 - 1e-9 and f.max() <= 30.0 + 1e-9
        elif verdict == "thrust too high":
            assert f.max() > 30.0 - 1e-6
        elif verdict == "thrust too low":
            assert f.min() < 5.0 + 1e-6
    assert {"feasible", "thrust too high"} <= verdicts


def test_worlds_from_python_and_from_files(configs):
    world = cirrt.World.parse("obstacles:\n  - box: {center: [0, 0, 0], size: [1, 1, 1]}\n", "inline.yaml")
    assert len(world) == 1 and world.obstacles[0]["type"] == "box"
    np.testing.assert_array_equal(world.obstacles[0]["size"], [1, 1, 1])
    world.add_convex(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]]) + 5, name="tet")
    assert world.obstacle_name(1) == "tet" and world.obstacles[1]["vertices"].shape[1] == 3
    world.set_bounds((-10, -10, -10), (10, 10, 10))
    np.testing.assert_array_equal(world.bounds[1], [10, 10, 10])
    room = cirrt.World.load(str(configs / "room.bt"))
    assert len(room) > 100 and all(o["type"] == "box" for o in room.obstacles[:10])
    with pytest.raises(ValueError, match=r"inline\.yaml.*size"):
        cirrt.World.parse("obstacles:\n  - box: {center: [0, 0, 0], size: [1, -1, 1]}\n", "inline.yaml")
    with pytest.raises(ValueError, match="missing.bt"):
        cirrt.World.load("/nonexistent/missing.bt")
    with pytest.raises(IndexError):
        world.obstacle_name(99)
    with pytest.raises(IndexError):
        world.obstacle_name(-1)


@pytest.mark.parametrize("call,message", [
    (lambda: cirrt.State((1, 2, 3, 4)), r"position: expected 3 numbers .* shape \(4,\)"),
    (lambda: cirrt.State(velocity=[[1, 2, 3]]), r"velocity: expected 3 numbers .* shape \(1, 3\)"),
    (lambda: cirrt.State(("a", 2, 3)), r"position: expected numbers"),
    (lambda: cirrt.MinimumJerkPrimitive(cirrt.State(), cirrt.State((1, 0, 0)), -1.0), r"duration"),
    (lambda: cirrt.MinimumJerkPrimitive(cirrt.State(), cirrt.State((1, 0, 0)), float("nan")), r"duration"),
    (lambda: cirrt.MinimumJerkPrimitive(cirrt.State(), cirrt.State((1, 0, 0)), 1.0).position(-0.5), r"\[0, duration\]"),
    (lambda: cirrt.MinimumJerkPrimitive(cirrt.State(), cirrt.State((1, 0, 0)), 1.0).position(np.zeros((2, 2))),
     r"1-D array"),
    (lambda: cirrt.MinimumJerkPrimitive(cirrt.State(), cirrt.State((1, 0, 0)), 1.0).position([0.1, float("nan")]),
     r"NaN"),
    (lambda: cirrt.InputFeasibilityChecker(30.0, 5.0, 20.0), r"thrust"),
    (lambda: cirrt.InputFeasibilityChecker(5.0, 30.0, 20.0, 1e-300), r"min_section must be in \[1e-6, 1\]"),
    (lambda: cirrt.World().add_sphere((0, 0, 0), -1.0), r"radius"),
    (lambda: cirrt.World().add_box((0, 0, 0), (1, 1)), r"size"),
    (lambda: cirrt.World().add_convex(np.zeros((4, 2))), r"vertices: expected an \(N, 3\) array"),
    (lambda: cirrt.World().add_convex(np.zeros((2, 3))), r"4 vertices|at least"),
    (lambda: cirrt.RestitutionCollisionModel().post_collision_state(cirrt.State(), (0, 0, 0)), r"normal"),
])
def test_bad_input_raises_value_error_with_the_reason(call, message):
    with pytest.raises(ValueError, match=message):
        call()
