"""Tests of the reference optimiser (scripts/reference_optimizer.py).

Run with the venv of scripts/refopt-venv.sh:  build/refopt/bin/python -m pytest tests/reference
Skipped when casadi is missing. About 30 s.
"""
import json
import math
import os
import csv
import subprocess
import sys

import numpy as np
import pytest

ca = pytest.importorskip('casadi')

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, 'scripts', 'reference_optimizer.py')
sys.path.insert(0, os.path.join(ROOT, 'scripts'))
import reference_optimizer as ro  # noqa: E402

EMPTY_WORLD = 'bounds: {min: [-1, -1, -1], max: [12, 2, 1]}\nobstacles: []\n'


def write_problem(tmp_path, extra='', goal_x=6.0, world=EMPTY_WORLD):
    (tmp_path / 'w.yaml').write_text(world)
    cfg = tmp_path / 'p.cfg'
    cfg.write_text('''# a 1-axis rest-to-rest move
[problem]
world = w.yaml   # comment after a value
dimension = 2
start.x = 0
start.y = 0
goal.x = %r
goal.y = 0
velocity.max = 3
acceleration.max = 5
%s
[planner]
cirrtstar =
''' % (goal_x, extra))
    return str(cfg)


def di_time(D, vmax, amax):
    """Closed-form rest-to-rest minimum time of a double integrator with |v| <= vmax, |a| <= amax."""
    if D <= vmax ** 2 / amax:
        return 2 * math.sqrt(D / amax)
    return D / vmax + vmax / amax


@pytest.mark.parametrize('D', [1.0, 6.0])   # bang-bang (D <= vmax^2/amax = 1.8) and bang-coast-bang
def test_double_integrator_closed_form(tmp_path, D):
    P = ro.load_problem(write_problem(tmp_path, goal_x=D))
    out, _ = ro.optimise(P, [], N=20, order=2, refine=True)
    assert out['success']
    exact = di_time(D, 3.0, 5.0)
    tol = max(out['tolerance'], 1e-5 * exact)
    # the free mesh places the switches on knots: the discrete optimum is the continuous one
    assert abs(out['best_time'] - exact) <= tol + 1e-4 * exact, (out['best_time'], exact, out['tolerance'])


def test_triple_integrator_approaches_double_integrator(tmp_path):
    D = 6.0
    cfg = write_problem(tmp_path, 'vehicle.thrust.min = 0\nvehicle.thrust.max = inf\nvehicle.rate.max = inf\n', D)
    P = ro.load_problem(cfg)
    out, _ = ro.optimise(P, [], N=30, order=3, refine=False)
    assert out['success']
    exact = di_time(D, 3.0, 5.0)
    # any triple-integrator trajectory is a double-integrator one: never faster; jerk is free (cap 1e4), so
    # the acceleration can switch almost instantly and the time comes close
    assert out['best_time'] >= exact - 1e-6
    assert out['best_time'] <= 1.03 * exact


# A collision record written by the planner (build/release/tools/cirrt_plan benchmark_configs/tunnel.cfg,
# --json): velocity_before -> velocity_after on top_wall's +x face, e = 0.43, kappa = 0.2.
PLANNER_RECORD = {
    'normal': [1.0, 0.0, 0.0],
    'velocity_before': [-0.11548580339892088, 2.6532361241377247, 0.0],
    'velocity_after': [0.04965889546153598, 2.6027911106869497, 0.0],
}


def paper_reset(v, n, e, kappa):
    """The seed paper's collision model (Sec. V-A), written out again independently of the module."""
    v, n = np.asarray(v, float), np.asarray(n, float)
    vn = v @ n
    vt = v - vn * n
    st = np.linalg.norm(vt)
    theta = math.atan(st / abs(vn))
    vt_new = vt - kappa * (1 + e) * theta * abs(vn) * (vt / st if st > 0 else 0 * vt)
    return -e * vn * n + vt_new


def check_record(rec, e=0.43, kappa=0.2):
    before, after = rec['velocity_before'], rec['velocity_after']
    assert np.allclose(paper_reset(before, rec['normal'], e, kappa), after, atol=1e-9)
    assert np.allclose(ro.reset_velocity(before, rec['normal'], e, kappa), after, atol=1e-9)
    # and the symbolic (CasADi) reset the NLP uses, for this axis-aligned normal
    n = np.asarray(rec['normal'])
    ax = int(np.argmax(np.abs(n)))
    for d in (2, 3):
        if d == 2 and ax == 2:
            continue
        v = ca.MX.sym('v', d)
        f = ca.Function('f', [v], [ro._reset_casadi(ca, v, ax, float(np.sign(n[ax])), d, e, kappa)])
        got = np.asarray(f(np.asarray(before[:d]))).ravel()
        assert np.allclose(got, after[:d], atol=1e-6), (d, got, after)


def test_reset_matches_planner_record():
    check_record(PLANNER_RECORD)


def test_reset_matches_fresh_planner_json(tmp_path):
    tools = os.environ.get('CIRRT_TOOLS', os.path.join(ROOT, 'build', 'release', 'tools'))
    plan = os.path.join(tools, 'cirrt_plan')
    if not os.access(plan, os.X_OK):
        pytest.skip(f'no planner build ({plan})')
    records = []
    # (seeds whose plans bounce within these iteration budgets)
    for cfg, seed in (('gap.cfg', '1'), ('gap.cfg', '10')):
        out = tmp_path / (cfg + seed + '.json')
        subprocess.run([plan, os.path.join(ROOT, 'benchmark_configs', cfg), '--seed', seed, '--iterations', '3000',
                        '--time', '60', '--json', str(out), '--quiet'], check=False, capture_output=True, timeout=120)
        if out.exists():
            records += json.loads(out.read_text()).get('collisions', [])
    assert records, 'the planner\'s plans of the gap (seeds 1 and 10) have no contact'
    for rec in records:
        check_record(rec)


def test_kappa_never_reverses():
    v = ro.reset_velocity([-1.0, 0.1, 0.0], [1, 0, 0], 0.9, 5.0)
    assert v[1] == pytest.approx(0.0) and v[0] == pytest.approx(0.9)


def run(args):
    return subprocess.run([sys.executable, SCRIPT] + args, capture_output=True, text=True, timeout=60)


def test_bad_value_exits_2_naming_key(tmp_path):
    cfg = write_problem(tmp_path, 'vehicle.radius = wide\n')
    r = run([cfg])
    assert r.returncode == 2
    assert 'vehicle.radius' in r.stderr and 'wide' in r.stderr and 'p.cfg' in r.stderr


def test_missing_key_unknown_key_and_bad_contact_exit_2(tmp_path):
    cfg = write_problem(tmp_path, 'velocity.maximum = 3\n')
    r = run([cfg])
    assert r.returncode == 2 and 'velocity.maximum' in r.stderr
    cfg = write_problem(tmp_path)
    r = run([cfg, '--contacts', 'nowhere:+x'])
    assert r.returncode == 2 and 'nowhere' in r.stderr
    r = run([cfg, '--set', 'goal.velocity=sometimes'])
    assert r.returncode == 2 and 'goal.velocity' in r.stderr


def test_non_box_obstacle_exits_2(tmp_path):
    world = 'bounds: {min: [-1, -1, -1], max: [12, 2, 1]}\nobstacles:\n  - name: ball\n    sphere: {center: [1, 1, 0], radius: 0.5}\n'
    cfg = write_problem(tmp_path, world=world)
    r = run([cfg])
    assert r.returncode == 2 and 'ball' in r.stderr and 'box' in r.stderr


def test_single_bounce_satisfies_contact_conditions(tmp_path):
    # a wall at x in [3, 3.5]: go from x = 0 to x = 0 via a bounce off its -x face (a U-turn in 1 axis)
    world = ('bounds: {min: [-1, -1, -1], max: [5, 2, 1]}\nobstacles:\n'
             '  - name: wall\n    box: {center: [3.25, 0.5, 0], size: [0.5, 3, 2]}\n')
    P = ro.load_problem(write_problem(tmp_path, 'vehicle.radius = 0.1\n', goal_x=1.0, world=world))
    out, (sol, dense) = ro.optimise(P, ro.parse_contacts('wall:-x', P), N=16, order=3, refine=False)
    assert out['success']
    c = out['contact_details'][0]
    assert c['normal_speed'] >= 0.5 - 1e-6 and c['normal_speed'] <= 6.5 + 1e-6
    X0, X1 = sol['phases'][0]['X'], sol['phases'][1]['X']
    assert X0[0, -1] == pytest.approx(3.0 - 0.1, abs=1e-6)
    assert np.allclose(X1[2:4, 0], ro.reset_velocity(X0[2:4, -1], [-1, 0], 0.43, 0.2), atol=1e-6)
    assert np.allclose(X1[4:6, 0], 0, atol=1e-8)
    assert out['verification']['collision_depth'] < 1e-6


def best_known():
    with open(os.path.join(ROOT, 'benchmark_configs', 'best_known.csv')) as f:
        return {row['problem']: float(row['best_time']) for row in csv.DictReader(f)}


# The reference at 20 knots a phase lies above the optimum of its route by at most about 1.5 % (20 against 40 and 80
# knots on these problems): a trajectory more than 2 % faster than the reference of its own route would be faster
# than physics allows, i.e. one the planner's checks should have refused. The reference finds the local optimum
# of the route its guess takes, so each comparison starts it from the route of the trajectory it is compared with.
REFERENCE_TOLERANCE = 0.02


def planner_plan(tmp_path, name, planner, seed):
    """A plan of benchmark_configs/NAME.cfg (seeded, on an iteration budget): its CSV path and its duration."""
    tools = os.environ.get('CIRRT_TOOLS', os.path.join(ROOT, 'build', 'release', 'tools'))
    plan = os.path.join(tools, 'cirrt_plan')
    if not os.access(plan, os.X_OK):
        pytest.skip(f'no planner build ({plan})')
    out, doc = tmp_path / f'{name}-{planner}.csv', tmp_path / f'{name}-{planner}.json'
    subprocess.run([plan, os.path.join(ROOT, 'benchmark_configs', name + '.cfg'), '--planner', planner, '--seed',
                    str(seed), '--iterations', '3000', '--time', '60', '--csv', str(out), '--json', str(doc),
                    '--quiet'], check=False, capture_output=True, timeout=120)
    assert out.exists() and doc.exists(), f'cirrt_plan wrote no trajectory of {name}'
    return str(out), json.loads(doc.read_text())['duration']


@pytest.mark.parametrize('name', ['tunnel', 'gap'])
def test_the_planner_is_never_faster_than_the_reference_of_its_route(tmp_path, name):
    guess, duration = planner_plan(tmp_path, name, 'cerrtstar', 1)
    P = ro.load_problem(os.path.join(ROOT, 'benchmark_configs', name + '.cfg'))
    out, _ = ro.optimise(P, [], N=20, order=3, refine=False, guess_file=guess)
    assert out['success'], out['status']
    assert duration >= out['best_time'] * (1 - REFERENCE_TOLERANCE), (name, duration, out['best_time'])
    # (and the reference improves on the planner's trajectory, or nearly: it optimises the same route)
    assert out['best_time'] <= duration * (1 + REFERENCE_TOLERANCE), (name, duration, out['best_time'])


# the best known times and the routes they take: a collision-exclusive planner's (its plan the guess) or a bounce
@pytest.mark.parametrize('name, contacts', [('tunnel', None), ('gap', 'back_wall:-x'), ('hairpin', 'end_wall:-x')])
def test_best_known_is_not_below_the_reference(tmp_path, name, contacts):
    P = ro.load_problem(os.path.join(ROOT, 'benchmark_configs', name + '.cfg'))
    sequence = ro.parse_contacts(contacts, P) if contacts else []
    guess = planner_plan(tmp_path, name, 'cerrtstar', 2)[0] if not contacts else None
    out, _ = ro.optimise(P, sequence, N=20, order=3, refine=False, guess_file=guess)
    assert out['success'], out['status']
    assert best_known()[name] >= out['best_time'] * (1 - REFERENCE_TOLERANCE), (name, contacts, out['best_time'])
