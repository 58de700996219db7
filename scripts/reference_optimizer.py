#!/usr/bin/env python3
"""Reference optimiser for cirrt problems: minimum-time trajectories for a FIXED contact sequence (or none).

An independent truth for tests and studies, never linked into the library. Direct multiple-shooting /
collocation with CasADi + IPOPT of the planner's model (benchmark_configs/README.md, [problem]):

* triple integrator per axis (state p, v, a in R^d, d = `dimension`; input jerk j), piecewise-constant jerk on
  N equal intervals per phase, integrated exactly (p, v, a are exact polynomials between knots);
  `--order 2`: double integrator (input acceleration, piecewise constant; thrust and rate limits off);
* minimise the total time T = sum of the phase durations (one phase more than contacts);
* per-axis |v_i| <= velocity.max, |a_i| <= acceleration.max (knots and interval midpoints: a is linear on an
  interval, so its bound is exact; v is quadratic, its bound holds at knots and midpoints);
* position within the volume and within the world's bounds shrunk by vehicle.radius (the planner's
  MulticopterStateValidityChecker);
* thrust f = |a - g| in [thrust.min, thrust.max] (knots and midpoints; f is convex on an interval so the
  upper bound is exact), body rate |j - (j.z) z| / f <= rate.max in the squared polynomial form
  |j|^2 f^2 - (j.u)^2 <= wmax^2 f^4, u = a - g, at both ends of every interval (j constant on it);
* optional per-axis jerk box vehicle.jerk.min/max.*; otherwise |j_i| <= 1e4 m/s^3 (numerical cap, inactive);
* box obstacles inflated by vehicle.radius + clearance (vehicle.clearance, default 0.05 m, or --clearance);
  non-convex avoidance for a fixed homotopy by separating half-spaces: at every knot and midpoint, for every
  box, the plane through the box's closest point with the normal towards the point (tangent to the rounded
  inflated box, as the planner's AxisAlignedBox::contains), or, for a point inside the box, the face it is
  farthest outside of; the assignment is recomputed from the solution and the problem re-solved until it is
  stable (every iterate is feasible for the true obstacles at the sample points);
* contacts (--contacts NAME:+x,...): the phase before ends on the face's plane offset by vehicle.radius,
  within the face's extent, with normal speed v.n in [-max_normal_speed, -min_normal_speed]; reset of the
  seed paper Sec. V-A: x+ = x, v_n+ = -e v_n, v_t+ = v_t - kappa (1+e) atan(|v_t|/|v_n|) |v_n| v_t/|v_t|
  (never reversed), a+ = 0 (--keep-acceleration: a+ = a-). In the phases next to a contact the struck box
  needs vehicle.radius only (no clearance).

Accuracy: the time is reported with a tolerance = |T(N) - T(2N)| (the problem re-solved at 2N knots per
phase, warm-started; --no-refine skips it), and the solution is checked densely (exact polynomials, 16
samples per interval) for every constraint; `verification` in the JSON lists the largest violations.

Exit status: 0 solved, 1 IPOPT found no feasible solution, 2 bad input (message names file, key and value).
"""

import argparse
import heapq
import json
import math
import os
import sys

import numpy as np

try:
    import yaml
except ImportError:  # pragma: no cover
    yaml = None

JERK_CAP = 1e4          # m/s^3, numerical bound on the jerk when no jerk box is given
MIN_PHASE = 0.02        # s, shortest phase
MIN_NORMAL_FLOOR = 1e-3  # m/s: the reset needs |v_n| > 0
AXES = 'xyz'


class InputError(Exception):
    """Bad input: exit status 2."""


# --------------------------------------------------------------------------------------------- problem file

NUMBER_KEYS_INF = {'vehicle.thrust.max', 'vehicle.rate.max', 'collision.max_normal_speed'}


def _known_keys():
    keys = {'name', 'world', 'dimension', 'goal.tolerance', 'goal.velocity', 'goal.acceleration',
            'velocity.max', 'acceleration.max', 'vehicle.radius', 'vehicle.thrust.min', 'vehicle.thrust.max',
            'vehicle.rate.max', 'collision.restitution', 'collision.kappa', 'collision.max_normal_speed',
            'collision.time_tolerance', 'goal.threshold', 'time_horizon', 'gravity',
            # keys of the collision-value work (defaults here when absent)
            'vehicle.clearance', 'collision.min_normal_speed'}
    for w in ('start', 'goal'):
        for q in ('', 'v', 'a'):
            for c in AXES:
                keys.add('%s.%s%s' % (w, q, c))
    for w in ('volume', 'sampling', 'vehicle.jerk'):
        for m in ('min', 'max'):
            for c in AXES:
                keys.add('%s.%s.%s' % (w, m, c))
    return keys


KNOWN_KEYS = _known_keys()


def read_ini_problem(path):
    """The [problem] section as {key: (value, line)}; '#' starts a comment anywhere on a line."""
    try:
        with open(path) as f:
            lines = f.read().splitlines()
    except OSError as err:
        raise InputError('%s: cannot read the problem file: %s' % (path, err.strerror))
    section = None
    out = {}
    for no, raw in enumerate(lines, 1):
        line = raw.split('#', 1)[0].strip()
        if not line:
            continue
        if line.startswith('[') and line.endswith(']'):
            section = line[1:-1].strip()
            continue
        if '=' not in line:
            raise InputError('%s: line %d: expected key = value or [section], got %r' % (path, no, line))
        key, value = (s.strip() for s in line.split('=', 1))
        if section != 'problem':
            continue
        if key not in KNOWN_KEYS:
            raise InputError("%s: line %d: unknown key '%s' in [problem]" % (path, no, key))
        if key in out:
            raise InputError("%s: line %d: key '%s' in [problem] given twice" % (path, no, key))
        out[key] = (value, no)
    return out


def load_world(path):
    if yaml is None:
        raise InputError('python yaml is missing (install python3-yaml)')
    if not path.endswith(('.yaml', '.yml')):
        raise InputError("%s: only YAML worlds with box obstacles are supported (got an OctoMap or other file)" % path)
    try:
        with open(path) as f:
            doc = yaml.safe_load(f) or {}
    except OSError as err:
        raise InputError('%s: cannot read the world file: %s' % (path, err.strerror))
    except yaml.YAMLError as err:
        raise InputError('%s: not valid YAML: %s' % (path, err))
    bounds = None
    if 'bounds' in doc:
        b = doc['bounds']
        bounds = (np.array(b['min'], float), np.array(b['max'], float))
    if 'octomap' in doc:
        raise InputError("%s: key 'octomap': only box obstacles are supported" % path)
    boxes = []
    for i, ob in enumerate(doc.get('obstacles') or []):
        name = ob.get('name', 'obstacle_%d' % i)
        if 'box' not in ob:
            kinds = [k for k in ob if k != 'name']
            raise InputError("%s: obstacle '%s': only 'box' obstacles are supported, got %s" % (path, name, kinds))
        c = np.array(ob['box']['center'], float)
        s = np.array(ob['box']['size'], float)
        if c.shape != (3,) or s.shape != (3,) or np.any(s <= 0):
            raise InputError("%s: obstacle '%s': box needs center [x, y, z] and a positive size [x, y, z]" % (path, name))
        boxes.append({'name': str(name), 'lo': c - s / 2, 'hi': c + s / 2})
    return bounds, boxes


def load_problem(cfg, overrides=None):
    """Parse a problem file (and its world). overrides: {key: value string} applied on top (like --set)."""
    entries = read_ini_problem(cfg)
    for k, v in (overrides or {}).items():
        if k not in KNOWN_KEYS:
            raise InputError("--set: unknown key '%s' in [problem]" % k)
        if v is None:
            entries.pop(k, None)
        else:
            entries[k] = (str(v), 0)

    def where(key):
        line = entries[key][1]
        return '%s: line %d' % (cfg, line) if line else '%s (override)' % cfg

    def num(key, default=None, required=False, allow_inf=False):
        if key not in entries:
            if required:
                raise InputError("%s: key '%s' in [problem] is required" % (cfg, key))
            return default
        text = entries[key][0]
        try:
            val = float(text)
        except ValueError:
            raise InputError("%s: key '%s' in [problem]: expected a number, got '%s'" % (where(key), key, text))
        if math.isnan(val) or (math.isinf(val) and not (allow_inf and val > 0)):
            raise InputError("%s: key '%s' in [problem]: expected a finite number, got '%s'" % (where(key), key, text))
        return val

    def bad(key, rule):
        raise InputError("%s: key '%s' in [problem]: %s, got '%s'" % (where(key), key, rule, entries[key][0]))

    P = {'cfg': os.path.abspath(cfg)}
    P['name'] = entries['name'][0] if 'name' in entries else os.path.splitext(os.path.basename(cfg))[0]
    if 'world' not in entries:
        raise InputError("%s: key 'world' in [problem] is required" % cfg)
    wpath = entries['world'][0]
    if not os.path.isabs(wpath):
        wpath = os.path.join(os.path.dirname(os.path.abspath(cfg)), wpath)
    dim = num('dimension', 3)
    if dim not in (2, 3):
        bad('dimension', 'expected 2 or 3')
    d = int(dim)
    P['dim'] = d
    for w in ('start', 'goal'):
        p = [num('%s.%s' % (w, c), required=(c != 'z' or d == 3), default=0.0) for c in AXES]
        v = [num('%s.v%s' % (w, c), 0.0) for c in AXES]
        a = [num('%s.a%s' % (w, c), 0.0) for c in AXES]
        if d == 2:
            for key in ('%s.z' % w, '%s.vz' % w, '%s.az' % w):
                if key in entries and num(key) != 0:
                    bad(key, 'must be 0 or absent in 2D')
        P[w] = {'p': np.array(p[:d]), 'v': np.array(v[:d]), 'a': np.array(a[:d])}
    for key in ('goal.velocity', 'goal.acceleration'):
        val = entries.get(key, ('fixed', 0))[0]
        if val not in ('fixed', 'free'):
            bad(key, "expected 'fixed' or 'free'")
        P[key.split('.')[1] + '_free'] = (val == 'free')
    P['goal_tolerance'] = num('goal.tolerance', 0.0)
    if P['goal_tolerance'] < 0:
        bad('goal.tolerance', 'must be >= 0')
    P['vmax'] = num('velocity.max', 10.0)
    P['amax'] = num('acceleration.max', 20.0)
    for key, val in (('velocity.max', P['vmax']), ('acceleration.max', P['amax'])):
        if not val > 0:
            bad(key, 'must be positive')
    P['radius'] = num('vehicle.radius', 0.0)
    if P['radius'] < 0:
        bad('vehicle.radius', 'must be >= 0')
    P['fmin'] = num('vehicle.thrust.min', 5.0)
    P['fmax'] = num('vehicle.thrust.max', 30.0, allow_inf=True)
    if P['fmin'] < 0:
        bad('vehicle.thrust.min', 'must be >= 0')
    if not P['fmax'] > 0 or P['fmax'] < P['fmin']:
        raise InputError("%s: key 'vehicle.thrust.max' in [problem]: must be positive and >= vehicle.thrust.min, got '%s'"
                         % (cfg, P['fmax']))
    P['wmax'] = num('vehicle.rate.max', 20.0, allow_inf=True)
    if not P['wmax'] > 0:
        bad('vehicle.rate.max', 'must be positive')
    jlo, jhi = [], []
    for c in AXES[:d]:
        lo = num('vehicle.jerk.min.' + c, None)
        hi = num('vehicle.jerk.max.' + c, None)
        if lo is not None and not lo < 0:
            bad('vehicle.jerk.min.' + c, 'must be negative')
        if hi is not None and not hi > 0:
            bad('vehicle.jerk.max.' + c, 'must be positive')
        jlo.append(-JERK_CAP if lo is None else lo)
        jhi.append(JERK_CAP if hi is None else hi)
    P['jlo'], P['jhi'] = np.array(jlo), np.array(jhi)
    P['jerk_box'] = any(('vehicle.jerk.%s.%s' % (m, c)) in entries for m in ('min', 'max') for c in AXES)
    P['e'] = num('collision.restitution', 0.43)
    if not 0 <= P['e'] <= 1:
        bad('collision.restitution', 'must be in [0, 1]')
    P['kappa'] = num('collision.kappa', 0.2)
    if P['kappa'] < 0:
        bad('collision.kappa', 'must be >= 0')
    P['max_normal_speed'] = num('collision.max_normal_speed', 6.5, allow_inf=True)
    if not P['max_normal_speed'] > 0:
        bad('collision.max_normal_speed', 'must be positive')
    P['min_normal_speed'] = num('collision.min_normal_speed', 1.0)
    if P['min_normal_speed'] < 0:
        bad('collision.min_normal_speed', 'must be >= 0')
    P['clearance'] = num('vehicle.clearance', 0.05)
    if P['clearance'] < 0:
        bad('vehicle.clearance', 'must be >= 0')
    P['time_horizon'] = num('time_horizon', 10.0)
    if not P['time_horizon'] > 0:
        bad('time_horizon', 'must be positive')
    P['gravity'] = num('gravity', 9.81)
    if not P['gravity'] > 0:
        bad('gravity', 'must be positive')

    bounds, boxes = load_world(wpath)
    P['world'] = wpath
    r = P['radius']
    lo = np.full(3, -np.inf)
    hi = np.full(3, np.inf)
    if bounds is not None:
        lo, hi = bounds[0] + r, bounds[1] - r
    for i, c in enumerate(AXES):
        vlo = num('volume.min.' + c, None)
        vhi = num('volume.max.' + c, None)
        if (vlo is None or vhi is None) and bounds is None and (i < d):
            raise InputError("%s: key 'volume.%s.%s' in [problem] is required (the world has no bounds)"
                             % (cfg, 'min' if vlo is None else 'max', c))
        if vlo is not None:
            lo[i] = max(lo[i], vlo)
        if vhi is not None:
            hi[i] = min(hi[i], vhi)
    P['plo'], P['phi'] = lo[:d], hi[:d]
    if np.any(P['plo'] >= P['phi']):
        raise InputError('%s: the position bounds (volume and world bounds shrunk by vehicle.radius) are empty' % cfg)
    # in 2D a box matters only where it meets the plane z = 0 (inflated): treat it as a rectangle
    if d == 2:
        kept = []
        for b in boxes:
            if b['lo'][2] <= 0 <= b['hi'][2]:
                kept.append({'name': b['name'], 'lo': b['lo'][:2], 'hi': b['hi'][:2]})
            elif min(abs(b['lo'][2]), abs(b['hi'][2])) <= r + P['clearance']:
                raise InputError("%s: obstacle '%s' reaches within the vehicle's radius of z = 0 without "
                                 "containing it: not supported in 2D" % (wpath, b['name']))
        boxes = kept
    P['boxes'] = boxes
    P['gvec'] = np.array([0.0, 0.0, -P['gravity']])
    return P


def parse_contacts(text, P):
    """'name:+x,name:-y' -> [(box index, axis, sign)]."""
    out = []
    if not text:
        return out
    names = [b['name'] for b in P['boxes']]
    for item in text.split(','):
        item = item.strip()
        if ':' not in item:
            raise InputError("--contacts: expected OBSTACLE:+x|-x|+y|-y|+z|-z, got '%s'" % item)
        name, face = item.rsplit(':', 1)
        if name not in names:
            raise InputError("--contacts: no box obstacle named '%s' in %s (boxes: %s)"
                             % (name, P['world'], ', '.join(names)))
        if len(face) != 2 or face[0] not in '+-' or face[1] not in AXES[:P['dim']]:
            raise InputError("--contacts: face of '%s' must be one of %s, got '%s'"
                             % (name, ' '.join(s + c for c in AXES[:P['dim']] for s in '+-'), face))
        out.append((names.index(name), AXES.index(face[1]), 1.0 if face[0] == '+' else -1.0))
    return out


def contact_label(c, P):
    return '%s:%s%s' % (P['boxes'][c[0]]['name'], '+' if c[2] > 0 else '-', AXES[c[1]])


# --------------------------------------------------------------------------------------------- the reset

def reset_velocity(v, n, e, kappa):
    """The collision model of the seed paper (Sec. V-A), numpy: velocity after an impact on a surface with
    outward normal n (v.n < 0). Tangential speed reduced by kappa (1+e) theta |v_n|, never reversed."""
    v = np.asarray(v, float)
    n = np.asarray(n, float) / np.linalg.norm(n)
    vn = float(v @ n)
    if vn >= 0:
        return v.copy()
    vt = v - vn * n
    st = float(np.linalg.norm(vt))
    theta = math.atan2(st, -vn)
    out = -e * vn * n
    if st > 0:
        out = out + max(0.0, st - kappa * (1 + e) * theta * (-vn)) / st * vt
    return out


def _reset_casadi(ca, v, axis, sign, d, e, kappa):
    """Symbolic reset for an axis-aligned normal (axis, sign); v a d-vector (MX)."""
    w = -sign * v[axis]                     # |v_n| (positive into the wall)
    tang = [i for i in range(d) if i != axis]
    k = kappa * (1 + e)
    comps = [None] * d
    comps[axis] = sign * e * w
    if len(tang) == 1 and k <= 1:
        vt = v[tang[0]]
        comps[tang[0]] = vt - k * w * ca.atan(vt / w)   # smooth 1-D form
    else:
        s = ca.sqrt(sum(v[i] ** 2 for i in tang) + 1e-12)
        factor = ca.fmax(0, 1 - k * w * ca.atan(s / w) / s)
        for i in tang:
            comps[i] = factor * v[i]
    return ca.vertcat(*comps)


# --------------------------------------------------------------------------------------------- geometry

def face_point(P, c, ref=None):
    """A point on the contact face's plane offset by the radius, clamped into the face (near ref)."""
    b = P['boxes'][c[0]]
    ax, sg = c[1], c[2]
    mid = (b['lo'] + b['hi']) / 2 if ref is None else np.asarray(ref, float)
    pt = np.clip(mid, b['lo'], b['hi']).astype(float)
    # keep away from the face's edges a little
    margin = np.minimum(0.1, (b['hi'] - b['lo']) / 4)
    pt = np.clip(pt, b['lo'] + margin, b['hi'] - margin)
    pt = np.clip(pt, P['plo'], P['phi'])
    pt[ax] = (b['hi'][ax] if sg > 0 else b['lo'][ax]) + sg * P['radius']
    return pt


def face_reachable(P, c):
    """The face's offset plane lies within the position bounds and is not inside another inflated box."""
    b = P['boxes'][c[0]]
    ax = c[1]
    coord = (b['hi'][ax] if c[2] > 0 else b['lo'][ax]) + c[2] * P['radius']
    if not (P['plo'][ax] <= coord <= P['phi'][ax]):
        return False
    lo = np.maximum(b['lo'], P['plo'])
    hi = np.minimum(b['hi'], P['phi'])
    lo[ax] = hi[ax] = coord
    if np.any(lo > hi):
        return False
    # some point of the face (a grid of them) outside every other box inflated by the radius
    grids = [np.linspace(lo[i], hi[i], 7) for i in range(P['dim'])]
    pts = np.stack(np.meshgrid(*grids, indexing='ij'), -1).reshape(-1, P['dim'])
    ok = np.ones(len(pts), bool)
    for j, o in enumerate(P['boxes']):
        if j == c[0]:
            continue
        dist = np.linalg.norm(pts - np.clip(pts, o['lo'], o['hi']), axis=1)
        ok &= dist >= P['radius'] - 1e-9
    return bool(ok.any())


def all_faces(P):
    return [(i, ax, sg) for i in range(len(P['boxes'])) for ax in range(P['dim']) for sg in (1.0, -1.0)]


def halfspace(p, b, R):
    """Separating half-space n.x >= c for point p and box b (inflated by R, rounded)."""
    q = np.clip(p, b['lo'], b['hi'])
    dv = p - q
    dist = np.linalg.norm(dv)
    if dist > 1e-9:
        n = dv / dist
        return n, float(n @ q) + R
    # inside: the face it is farthest outside of (smallest penetration)
    depth = np.concatenate([b['hi'] - p, p - b['lo']])
    k = int(np.argmin(depth))
    d = len(p)
    n = np.zeros(d)
    if k < d:
        n[k] = 1.0
        return n, float(b['hi'][k]) + R
    n[k - d] = -1.0
    return n, -float(b['lo'][k - d]) + R


def box_distance(pts, b):
    return np.linalg.norm(pts - np.clip(pts, b['lo'], b['hi']), axis=1)


# --------------------------------------------------------------------------------------------- guesses

def grid_path(P, a, b, R):
    """Shortest grid path (A*) from a to b avoiding boxes inflated by R, simplified by line of sight."""
    d = P['dim']
    lo, hi = P['plo'], P['phi']
    ext = hi - lo
    cell = max(0.04, (np.prod(ext) / 120000.0) ** (1.0 / d))
    shape = np.maximum(2, np.ceil(ext / cell).astype(int) + 1)
    axes = [np.linspace(lo[i], hi[i], shape[i]) for i in range(d)]
    pts = np.stack(np.meshgrid(*axes, indexing='ij'), -1)
    free = np.ones(shape, bool)
    flat = pts.reshape(-1, d)
    for bx in P['boxes']:
        free &= (box_distance(flat, bx) >= R).reshape(shape)

    def idx(x):
        return tuple(int(round(v)) for v in np.clip((x - lo) / (ext / (shape - 1)), 0, shape - 1))

    s, g = idx(a), idx(b)
    free[s] = free[g] = True
    steps = [np.array(o) for o in np.ndindex(*([3] * d))]
    steps = [o - 1 for o in steps if np.any(o != 1)]
    spacing = ext / (shape - 1)
    cost = [float(np.linalg.norm(o * spacing)) for o in steps]
    gpos = pts[g]
    dist = {s: 0.0}
    parent = {s: None}
    heap = [(0.0, s)]
    while heap:
        f, u = heapq.heappop(heap)
        if u == g:
            break
        du = dist[u]
        for o, c in zip(steps, cost):
            v = tuple(int(x) for x in np.array(u) + o)
            if any(x < 0 or x >= m for x, m in zip(v, shape)) or not free[v]:
                continue
            nd = du + c
            if nd < dist.get(v, np.inf):
                dist[v] = nd
                parent[v] = u
                heapq.heappush(heap, (nd + float(np.linalg.norm(pts[v] - gpos)), v))
    if g not in parent:
        return None
    path = []
    u = g
    while u is not None:
        path.append(pts[u])
        u = parent[u]
    path = [np.asarray(a, float)] + path[::-1][1:-1] + [np.asarray(b, float)]

    def clear(p0, p1):
        n = max(2, int(np.linalg.norm(p1 - p0) / (cell / 3)) + 1)
        seg = np.linspace(p0, p1, n)
        return all(np.all(box_distance(seg, bx) >= R * 0.999) for bx in P['boxes'])

    out = [path[0]]
    i = 0
    while i < len(path) - 1:
        j = len(path) - 1
        while j > i + 1 and not clear(path[i], path[j]):
            j -= 1
        out.append(path[j])
        i = j
    return out


def polyline_guess(P, points_per_phase, N):
    """Guess arrays per phase from polylines: positions evenly along arc length, velocity from speed law."""
    phases = []
    for pts in points_per_phase:
        pts = np.array(pts, float)
        seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
        L = float(seg.sum())
        T = max(0.3, 1.3 * (L / P['vmax'] + P['vmax'] / P['amax']))
        s_cum = np.concatenate([[0], np.cumsum(seg)])
        tau = np.linspace(0, 1, N + 1)
        s = L * tau
        p = np.stack([np.interp(s, s_cum, pts[:, i]) if L > 0 else np.full(N + 1, pts[0, i])
                      for i in range(P['dim'])], 1)
        v = np.gradient(p, T / N, axis=0)
        phases.append({'T': T, 'p': p, 'v': v, 'a': np.zeros_like(p)})
    return phases


def csv_guess(path, P, contacts, N):
    """Guess from a planner CSV (t,x,y,z,vx,...,collision) or JSON (cirrt.trajectory.v1), split at contacts."""
    d = P['dim']
    if path.endswith('.json'):
        with open(path) as f:
            doc = json.load(f)
        tc = [c['t'] for c in doc.get('collisions', [])]
        ts = []
        rows = []
        for sg in doc['segments']:
            t0, t1 = sg['t0'], sg['t1']
            C = np.array(sg['coefficients'])
            for t in np.linspace(t0, t1, 40, endpoint=False):
                tt = t - t0
                pw = np.array([tt ** k for k in range(6)])
                dpw = np.array([k * tt ** (k - 1) if k else 0 for k in range(6)])
                ddpw = np.array([k * (k - 1) * tt ** (k - 2) if k > 1 else 0 for k in range(6)])
                rows.append(np.concatenate([C @ pw, C @ dpw, C @ ddpw]))
                ts.append(t)
        last = doc['segments'][-1]
        ts.append(last['t1'])
        rows.append(np.concatenate([last['p1'], last['v1'], last['a1']]))
        data = np.column_stack([ts, rows])
        cols = {'t': 0}
        cols.update({n: 1 + i for i, n in enumerate(['x', 'y', 'z', 'vx', 'vy', 'vz', 'ax', 'ay', 'az'])})
    else:
        try:
            with open(path) as f:
                header = f.readline().strip().split(',')
            data = np.loadtxt(path, delimiter=',', skiprows=1, ndmin=2)
        except (OSError, ValueError) as err:
            raise InputError('--guess %s: cannot read the CSV: %s' % (path, err))
        cols = {n: i for i, n in enumerate(header)}
        for n in ('t', 'x', 'y', 'vx', 'vy'):
            if n not in cols:
                raise InputError("--guess %s: column '%s' missing" % (path, n))
        tc = []
        if 'collision' in cols:
            hit = data[:, cols['collision']] != 0
            tc = list(data[hit, cols['t']])
    if len(tc) != len(contacts):
        raise InputError('--guess %s: it has %d collisions, --contacts gives %d' % (path, len(tc), len(contacts)))
    t = data[:, cols['t']]
    bounds = [t[0]] + list(tc) + [t[-1]]
    names = ['x', 'y', 'z'][:d]

    def col(prefix):
        return np.stack([data[:, cols[prefix + n]] if prefix + n in cols else np.zeros(len(t)) for n in names], 1)

    p, v, a = col(''), col('v'), col('a')
    phases = []
    for k in range(len(bounds) - 1):
        t0, t1 = bounds[k], bounds[k + 1]
        tk = np.linspace(t0, t1, N + 1)
        m = (t >= t0 - 1e-9) & (t <= t1 + 1e-9)
        if m.sum() < 2:
            m = np.ones(len(t), bool)
        interp = lambda X: np.stack([np.interp(tk, t[m], X[m, i]) for i in range(d)], 1)
        phases.append({'T': max(MIN_PHASE, t1 - t0), 'p': interp(p), 'v': interp(v), 'a': interp(a)})
    return phases


def default_guesses(P, contacts, N, vias=None):
    """Candidate guesses: grid shortest path through the contact points, and the straight polyline."""
    R = P['radius'] + P['clearance'] + 0.02
    start, goal = P['start']['p'], P['goal']['p']
    out = []
    if vias:
        pts = [start] + [np.asarray(v, float) for v in vias]
        out.append(('via', polyline_guess(P, [pts + [goal]] if not contacts else
                                           _split_polyline(P, pts + [goal], contacts), N)))
        return out
    # waypoints: start, contact points, goal
    refs = []
    prev = start
    for k, c in enumerate(contacts):
        nxt = P['goal']['p'] if k == len(contacts) - 1 else face_point(P, contacts[k + 1])
        refs.append(face_point(P, c, (prev + nxt) / 2))
        prev = refs[-1]
    way = [start] + refs + [goal]
    phases_pts = []
    ok = True
    for k in range(len(way) - 1):
        a, b = way[k], way[k + 1]
        # approach and leave a contact from outside the face
        a2 = a if k == 0 else a + _normal(contacts[k - 1], P) * 0.08
        b2 = b if k == len(way) - 2 else b + _normal(contacts[k], P) * 0.08
        path = grid_path(P, a2, b2, R)
        if path is None:
            ok = False
            break
        pts = ([a] if k > 0 else []) + path + ([b] if k < len(way) - 2 else [])
        phases_pts.append(pts)
    if ok:
        out.append(('grid', polyline_guess(P, phases_pts, N)))
    out.append(('line', polyline_guess(P, [[way[k], way[k + 1]] for k in range(len(way) - 1)], N)))
    return out


def _normal(c, P):
    n = np.zeros(P['dim'])
    n[c[1]] = c[2]
    return n


def _split_polyline(P, pts, contacts):
    """Vias with contacts: the polyline split at the contact points (inserted near the vias)."""
    refs = [face_point(P, c) for c in contacts]
    chunks, cur = [], [pts[0]]
    for r_ in refs:
        cur.append(r_)
        chunks.append(cur)
        cur = [r_]
    cur += list(pts[1:])
    chunks.append(cur)
    return chunks


# --------------------------------------------------------------------------------------------- the NLP

class Transcription:
    """The NLP for one contact sequence and N knots per phase, half-space assignments as parameters."""

    def __init__(self, P, contacts, N, order=3, keep_acc=False, ipopt_opts=None, mesh='free'):
        import casadi as ca
        self.mesh = mesh
        self.H = []
        self.ca = ca
        self.P, self.contacts, self.N, self.order, self.keep_acc = P, contacts, N, order, keep_acc
        d = P['dim']
        self.d = d
        K = len(contacts) + 1
        self.K = K
        opti = ca.Opti()
        self.opti = opti
        nb = len(P['boxes'])
        self.T, self.X, self.U, self.S, self.Np, self.Cp = [], [], [], [], [], []
        nx = 3 * d if order == 3 else 2 * d
        g2 = P['gravity']
        vmax, amax = P['vmax'], P['amax']
        reg = 0
        for k in range(K):
            X = opti.variable(nx, N + 1)
            U = opti.variable(d, N)
            if mesh == 'uniform':
                T = opti.variable()
                h = T / N
            else:
                # free mesh: every interval its own duration in [T/(4N), 4T/N], so that switches of a
                # bang-bang input can fall on knots (first-order error of a uniform mesh removed)
                H = opti.variable(1, N)
                T = ca.sum2(H)
                opti.subject_to(opti.bounded(0.25 * T / N, H, 4.0 * T / N))
                h = ca.repmat(H, d, 1)
                self.H.append(H)
            opti.subject_to(opti.bounded(MIN_PHASE, T, P['time_horizon']))
            p, v = X[0:d, :], X[d:2 * d, :]
            if order == 3:
                a = X[2 * d:3 * d, :]
                p0, v0, a0, j = p[:, :-1], v[:, :-1], a[:, :-1], U
                opti.subject_to(p[:, 1:] == p0 + h * v0 + h ** 2 / 2 * a0 + h ** 3 / 6 * j)
                opti.subject_to(v[:, 1:] == v0 + h * a0 + h ** 2 / 2 * j)
                opti.subject_to(a[:, 1:] == a0 + h * j)
                hm = h / 2
                pm = p0 + hm * v0 + hm ** 2 / 2 * a0 + hm ** 3 / 6 * j
                vm = v0 + hm * a0 + hm ** 2 / 2 * j
                # Bezier control points of the cubic p and the quadratic v on each interval: the curve lies
                # in their convex hull, so bounds and half-spaces kept by them hold on the whole interval
                ctrl_p = [p0, p0 + h / 3 * v0, p0 + 2 * h / 3 * v0 + h ** 2 / 6 * a0, p[:, 1:]]
                ctrl_v = [v0, v0 + h / 2 * a0, v[:, 1:]]
                am = a0 + hm * j
                opti.subject_to(opti.bounded(-amax, a, amax))
                for i in range(d):
                    opti.subject_to(opti.bounded(P['jlo'][i], U[i, :], P['jhi'][i]))
                # thrust at knots and midpoints
                aa = ca.horzcat(a, am)
                if d == 2:
                    f2 = aa[0, :] ** 2 + aa[1, :] ** 2 + g2 ** 2
                else:
                    f2 = aa[0, :] ** 2 + aa[1, :] ** 2 + (aa[2, :] + g2) ** 2
                if P['fmin'] > (g2 if d == 2 else 0):
                    opti.subject_to(f2 >= P['fmin'] ** 2)
                if math.isfinite(P['fmax']):
                    opti.subject_to(f2 <= P['fmax'] ** 2)
                if math.isfinite(P['wmax']):
                    # rate(t) = |j x u(0)| / |u(t)|^2 on an interval (j constant): |u(t)|^2 is a convex
                    # quadratic, so the rate peaks inside when |u| dips; checked at 0, h/4, h/2, 3h/4, h
                    for ends in (a[:, :-1], a[:, :-1] + h / 4 * j, am, a[:, :-1] + 3 * h / 4 * j, a[:, 1:]):
                        if d == 2:
                            ux, uy, uz = ends[0, :], ends[1, :], g2
                            jx, jy, jz = j[0, :], j[1, :], 0
                        else:
                            ux, uy, uz = ends[0, :], ends[1, :], ends[2, :] + g2
                            jx, jy, jz = j[0, :], j[1, :], j[2, :]
                        fu2 = ux ** 2 + uy ** 2 + uz ** 2
                        jj = jx ** 2 + jy ** 2 + jz ** 2
                        ju = jx * ux + jy * uy + jz * uz
                        # omega^2 / wmax^2 <= 1 (f > 0: thrust.min > 0 in 3D, f >= g in 2D)
                        opti.subject_to((jj - ju ** 2 / fu2) / fu2 <= P['wmax'] ** 2)
                reg = reg + ca.sum2(ca.sum1((U / 100.0) ** 2) * (h[0, :] if mesh != 'uniform' else h))
            else:
                p0, v0, u = p[:, :-1], v[:, :-1], U
                opti.subject_to(p[:, 1:] == p0 + h * v0 + h ** 2 / 2 * u)
                opti.subject_to(v[:, 1:] == v0 + h * u)
                hm = h / 2
                pm = p0 + hm * v0 + hm ** 2 / 2 * u
                vm = v0 + hm * u
                ctrl_p = [p0, p0 + h / 2 * v0, p[:, 1:]]
                ctrl_v = [v0, v[:, 1:]]
                opti.subject_to(opti.bounded(-amax, U, amax))
                reg = reg + ca.sum2(ca.sum1((U / 100.0) ** 2) * (h[0, :] if mesh != 'uniform' else h))
            opti.subject_to(opti.bounded(-vmax, ca.horzcat(*ctrl_v), vmax))
            # samples: knots and midpoints interleaved (2N+1)
            S = ca.MX.zeros(d, 2 * N + 1)
            cols = []
            for i in range(N):
                cols += [p[:, i], pm[:, i]]
            cols.append(p[:, N])
            S = ca.horzcat(*cols)
            CP = ca.horzcat(*ctrl_p)
            for i in range(d):
                opti.subject_to(opti.bounded(P['plo'][i], CP[i, :], P['phi'][i]))
            # one separating half-space per interval and box, kept by the interval's Bezier control points:
            # the whole arc lies in it (no corner cutting; conservative by O(h^2))
            Np = [opti.parameter(d, N) for _ in range(nb)]
            Cp = [opti.parameter(1, N) for _ in range(nb)]
            for b in range(nb):
                for pts in ctrl_p:
                    opti.subject_to(ca.sum1(Np[b] * pts) >= Cp[b])
            self.T.append(T)
            self.X.append(X)
            self.U.append(U)
            self.S.append(S)
            self.Np.append(Np)
            self.Cp.append(Cp)
        # boundary conditions
        st, go = P['start'], P['goal']
        X0, XN = self.X[0], self.X[-1]
        opti.subject_to(X0[0:d, 0] == st['p'])
        opti.subject_to(X0[d:2 * d, 0] == st['v'])
        if order == 3:
            opti.subject_to(X0[2 * d:3 * d, 0] == st['a'])
        if P['goal_tolerance'] > 0:
            opti.subject_to(ca.sumsqr(XN[0:d, N] - go['p']) <= P['goal_tolerance'] ** 2)
        else:
            opti.subject_to(XN[0:d, N] == go['p'])
        if not P['velocity_free']:
            opti.subject_to(XN[d:2 * d, N] == go['v'])
        if order == 3 and not P['acceleration_free']:
            opti.subject_to(XN[2 * d:3 * d, N] == go['a'])
        # contacts
        self.vn = []
        vmin_n = max(P['min_normal_speed'], MIN_NORMAL_FLOOR)
        for k, (bi, ax, sg) in enumerate(contacts):
            b = P['boxes'][bi]
            Xa, Xb = self.X[k][:, N], self.X[k + 1][:, 0]
            pa, va = Xa[0:d], Xa[d:2 * d]
            opti.subject_to(pa[ax] == (b['hi'][ax] if sg > 0 else b['lo'][ax]) + sg * P['radius'])
            for i in range(d):
                if i != ax:
                    opti.subject_to(opti.bounded(b['lo'][i], pa[i], b['hi'][i]))
            vn = sg * va[ax]
            self.vn.append(vn)
            hi_speed = P['max_normal_speed'] if math.isfinite(P['max_normal_speed']) else 1e3
            opti.subject_to(opti.bounded(-hi_speed, vn, -vmin_n))
            opti.subject_to(Xb[0:d] == pa)
            opti.subject_to(Xb[d:2 * d] == _reset_casadi(ca, va, ax, sg, d, P['e'], P['kappa']))
            if order == 3:
                if keep_acc:
                    opti.subject_to(Xb[2 * d:3 * d] == Xa[2 * d:3 * d])
                else:
                    opti.subject_to(Xb[2 * d:3 * d] == 0)
        self.total = sum(self.T)
        opti.minimize(self.total + 1e-6 * reg)
        opts = {'ipopt.print_level': 0, 'print_time': 0, 'ipopt.sb': 'yes', 'ipopt.max_iter': 1500,
                'ipopt.tol': 1e-8, 'ipopt.acceptable_tol': 1e-6, 'ipopt.mu_strategy': 'adaptive'}
        opts.update(ipopt_opts or {})
        self.opts = opts
        self.warm = False
        opti.solver('ipopt', opts)

    # ------------------------------------------------------------------ assignment, guesses, solution

    def inflation(self, k, b):
        """Inflation of box b in phase k: radius only next to a contact with it."""
        P = self.P
        near = [c[0] for j, c in enumerate(self.contacts) if j in (k - 1, k)]
        return P['radius'] + (0.0 if b in near else P['clearance'])

    def assign(self, samples):
        """Half-space parameters from sample positions (list per phase of (2N+1) x d arrays)."""
        P = self.P
        sig = []
        for k in range(self.K):
            for b, box in enumerate(P['boxes']):
                R = self.inflation(k, b)
                Nm = np.zeros((self.d, self.N))
                Cm = np.zeros((1, self.N))
                for s in range(self.N):
                    pt = samples[k][2 * s + 1]       # the interval's midpoint
                    forced = None
                    if s == self.N - 1 and k < self.K - 1 and self.contacts[k][0] == b:
                        forced = self.contacts[k]
                    if s == 0 and k > 0 and self.contacts[k - 1][0] == b:
                        forced = self.contacts[k - 1]
                    if forced is not None:
                        n = _normal(forced, P)
                        c = float(n @ (box['hi'] if forced[2] > 0 else box['lo'])) + R
                    else:
                        n, c = halfspace(pt, box, R)
                    Nm[:, s] = n
                    Cm[0, s] = c
                self.opti.set_value(self.Np[k][b], Nm)
                self.opti.set_value(self.Cp[k][b], Cm)
                sig.append(Nm.copy())
        return sig

    def set_guess(self, phases):
        d = self.d
        for k, g in enumerate(phases):
            if self.mesh == 'uniform':
                self.opti.set_initial(self.T[k], g['T'])
            else:
                self.opti.set_initial(self.H[k], np.full((1, self.N), g['T'] / self.N))
            X = [g['p'].T, g['v'].T] + ([g['a'].T] if self.order == 3 else [])
            self.opti.set_initial(self.X[k], np.vstack(X))
            U = np.zeros((d, self.N))
            if self.order == 3:
                U = np.diff(g['a'], axis=0).T / (g['T'] / self.N)
                U = np.clip(U, self.P['jlo'][:, None], self.P['jhi'][:, None])
            else:
                U = np.clip(np.diff(g['v'], axis=0).T / (g['T'] / self.N), -self.P['amax'], self.P['amax'])
            self.opti.set_initial(self.U[k], U)

    def guess_samples(self, phases):
        """Sample positions (knots and midpoints) of a guess."""
        out = []
        for g in phases:
            p = g['p']
            mids = (p[:-1] + p[1:]) / 2
            s = np.empty((2 * self.N + 1, self.d))
            s[0::2] = p
            s[1::2] = mids
            out.append(s)
        return out

    def solve(self, guess, rounds=8, verbose=False):
        """Solve with re-assignment of the half-spaces until stable. Returns a solution dict or None."""
        self.set_guess(guess)
        samples = self.guess_samples(guess)
        best = None
        prev_sig, prev_T = None, None
        history = []
        for r in range(rounds):
            sig = self.assign(samples)
            try:
                sol = self.opti.solve()
                stats = sol.stats()
                ok = True
            except RuntimeError:
                sol = self.opti.debug
                stats = self.opti.stats()
                ok = False
            status = stats.get('return_status', '?')
            if not ok:
                history.append((r, None, status))
                if verbose:
                    print('  round %d: %s' % (r, status), file=sys.stderr)
                break
            res = self.extract(sol)
            res['status'] = status
            res['rounds'] = r + 1
            history.append((r, res['T'], status))
            if verbose:
                print('  round %d: T = %.6f (%s, %d iterations, %.2f s)' % (r, res['T'], status,
                      stats.get('iter_count', -1), stats.get('t_wall_total', float('nan'))), file=sys.stderr)
            best = res
            samples = [np.asarray(sol.value(S)).reshape(self.d, -1).T for S in self.S]
            # warm start from this solution
            self.opti.set_initial(sol.value_variables())
            # stable: the assignment of the new solution gives (almost) the same optimum
            if prev_T is not None and abs(prev_T - res['T']) <= 1e-6 * res['T']:
                break
            prev_sig, prev_T = sig, res['T']
        if best is not None:
            best['history'] = history
        return best

    def extract(self, sol):
        d = self.d
        res = {'T': float(sol.value(self.total)), 'phases': []}
        for k in range(self.K):
            X = np.asarray(sol.value(self.X[k])).reshape(-1, self.N + 1)
            U = np.asarray(sol.value(self.U[k])).reshape(d, self.N)
            T = float(sol.value(self.T[k]))
            Hk = (np.full(self.N, T / self.N) if self.mesh == 'uniform'
                  else np.asarray(sol.value(self.H[k])).reshape(-1))
            res['phases'].append({'T': T, 'X': X, 'U': U, 'H': Hk})
        res['normal_speeds'] = [float(-sol.value(v)) for v in self.vn]
        return res


# --------------------------------------------------------------------------------------------- evaluation

def sample_solution(res, P, order, per_interval=16):
    """Dense samples of the exact polynomial solution: list of dicts of arrays t, p, v, a, j, phase."""
    d = P['dim']
    t0 = 0.0
    rows = {'t': [], 'p': [], 'v': [], 'a': [], 'j': [], 'phase': []}
    for k, ph in enumerate(res['phases']):
        X, U, T, H = ph['X'], ph['U'], ph['T'], ph['H']
        N = U.shape[1]
        tstart = np.concatenate([[0], np.cumsum(H)])
        for i in range(N):
            tau = np.linspace(0, H[i], per_interval, endpoint=False)
            p, v = X[0:d, i], X[d:2 * d, i]
            if order == 3:
                a, j = X[2 * d:3 * d, i], U[:, i]
            else:
                a, j = U[:, i], np.zeros(d)
            for s in tau:
                rows['t'].append(t0 + tstart[i] + s)
                if order == 3:
                    rows['p'].append(p + s * v + s ** 2 / 2 * a + s ** 3 / 6 * j)
                    rows['v'].append(v + s * a + s ** 2 / 2 * j)
                    rows['a'].append(a + s * j)
                else:
                    rows['p'].append(p + s * v + s ** 2 / 2 * a)
                    rows['v'].append(v + s * a)
                    rows['a'].append(a)
                rows['j'].append(j)
                rows['phase'].append(k)
        rows['t'].append(t0 + T)
        rows['p'].append(X[0:d, N])
        rows['v'].append(X[d:2 * d, N])
        rows['a'].append(X[2 * d:3 * d, N] if order == 3 else U[:, -1])
        rows['j'].append(U[:, -1] if order == 3 else np.zeros(d))
        rows['phase'].append(k)
        t0 += T
    return {k: np.array(v) for k, v in rows.items()}


def verify(res, P, contacts, order):
    """Largest constraint violations of the dense exact solution (0 = none)."""
    s = sample_solution(res, P, order)
    d = P['dim']
    out = {}
    out['velocity_excess'] = max(0.0, float(np.max(np.abs(s['v'])) - P['vmax']))
    out['acceleration_excess'] = max(0.0, float(np.max(np.abs(s['a'])) - P['amax']))
    pos = s['p']
    out['volume_excess'] = max(0.0, float(np.max(np.maximum(P['plo'] - pos, pos - P['phi']))))
    pen_clear, pen_radius = 0.0, 0.0
    K = len(contacts) + 1
    for k in range(K):
        m = s['phase'] == k
        near = [c[0] for j, c in enumerate(contacts) if j in (k - 1, k)]
        for b, box in enumerate(P['boxes']):
            dist = box_distance(pos[m], box)
            R = P['radius'] + (0.0 if b in near else P['clearance'])
            pen_clear = max(pen_clear, float(np.max(R - dist)))
            pen_radius = max(pen_radius, float(np.max(P['radius'] - dist)))
    out['obstacle_penetration'] = max(0.0, pen_clear)         # into the required inflation (radius + clearance)
    out['collision_depth'] = max(0.0, pen_radius)             # into the radius-inflated boxes (a real collision)
    if order == 3:
        a3 = np.zeros((len(s['t']), 3))
        a3[:, :d] = s['a']
        j3 = np.zeros((len(s['t']), 3))
        j3[:, :d] = s['j']
        u = a3 - P['gvec']
        f = np.linalg.norm(u, axis=1)
        out['thrust_range'] = [float(f.min()), float(f.max())]
        out['thrust_excess'] = max(0.0, float(f.max() - P['fmax']), float(P['fmin'] - f.min()))
        z = u / f[:, None]
        jp = j3 - (np.sum(j3 * z, axis=1))[:, None] * z
        rate = np.linalg.norm(jp, axis=1) / f
        out['rate_max'] = float(rate.max())
        out['rate_excess'] = max(0.0, float(rate.max() - P['wmax'])) if math.isfinite(P['wmax']) else 0.0
    return out, s


def interpolate_solution(res, P, order, N2):
    """A guess at N2 knots per phase from a solution (exact polynomial evaluation)."""
    d = P['dim']
    phases = []
    s = sample_solution(res, P, order, per_interval=32)
    t_all = s['t']
    t0 = 0.0
    for k, ph in enumerate(res['phases']):
        m = s['phase'] == k
        tk = np.linspace(t0, t0 + ph['T'], N2 + 1)
        f = lambda X: np.stack([np.interp(tk, t_all[m], X[m, i]) for i in range(d)], 1)
        phases.append({'T': ph['T'], 'p': f(s['p']), 'v': f(s['v']), 'a': f(s['a'])})
        t0 += ph['T']
    return phases


# --------------------------------------------------------------------------------------------- driver

def optimise(P, contacts, N=40, order=3, keep_acc=False, guess_file=None, vias=None, refine=True,
             rounds=8, verbose=False, ipopt_opts=None, guesses=None):
    """Best solution over the guesses (and its refinement at 2N). Returns a result dict (status 'failed'
    when no guess led to a feasible solution)."""
    if guess_file:
        cands = [('file', csv_guess(guess_file, P, contacts, N))]
    else:
        cands = default_guesses(P, contacts, N, vias)
    if guesses is not None:
        cands = [c for c in cands if c[0] in guesses] or cands[:1]
    tr = Transcription(P, contacts, N, order, keep_acc, ipopt_opts)
    best, tried = None, []
    for name, g in cands:
        res = tr.solve(g, rounds, verbose)
        tried.append({'guess': name, 'T': None if res is None else res['T'],
                      'status': None if res is None else res['status']})
        if verbose:
            print('guess %s: %s' % (name, tried[-1]), file=sys.stderr)
        if res is not None and (best is None or res['T'] < best['T']):
            best = res
            best['guess'] = name
    out = {'problem': P['name'], 'cfg': P['cfg'], 'contacts': [contact_label(c, P) for c in contacts],
           'order': order, 'keep_acceleration': keep_acc, 'knots_per_phase': N, 'guesses': tried,
           'clearance': P['clearance'], 'min_normal_speed': P['min_normal_speed']}
    if best is None:
        out.update({'status': 'failed', 'success': False, 'best_time': None})
        return out, None
    out['time_N'] = best['T']
    final = best
    if refine:
        tr2 = Transcription(P, contacts, 2 * N, order, keep_acc, ipopt_opts)
        res2 = tr2.solve(interpolate_solution(best, P, order, 2 * N), rounds, verbose)
        if res2 is not None:
            out['time_2N'] = res2['T']
            out['tolerance'] = abs(res2['T'] - best['T'])
            final = res2
            out['knots_per_phase'] = 2 * N
        else:
            out['tolerance'] = None
            out['refine_failed'] = True
    else:
        out['tolerance'] = None
    ver, dense = verify(final, P, contacts, order)
    out['status'] = final['status']
    out['success'] = final['status'] in ('Solve_Succeeded', 'Solved_To_Acceptable_Level')
    out['best_time'] = final['T']
    out['phase_durations'] = [ph['T'] for ph in final['phases']]
    out['guess'] = best['guess']
    out['assignment_rounds'] = final['rounds']
    tc = np.cumsum(out['phase_durations'])[:-1]
    out['contact_details'] = [{'contact': contact_label(c, P), 't': float(t), 'normal_speed': float(s)}
                              for c, t, s in zip(contacts, tc, final['normal_speeds'])]
    out['verification'] = ver
    return out, (final, dense)


def trajectory_json(dense, P):
    d = P['dim']
    pad = lambda X: [list(map(float, row)) + [0.0] * (3 - d) for row in X]
    return {'t': list(map(float, dense['t'])), 'position': pad(dense['p']), 'velocity': pad(dense['v']),
            'acceleration': pad(dense['a']), 'jerk': pad(dense['j']), 'phase': list(map(int, dense['phase']))}


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('cfg', help='problem file (benchmark_configs/*.cfg)')
    ap.add_argument('--contacts', default='', help="fixed contact sequence: NAME:+x,NAME:-y,... ('auto': the "
                    "collisions of a JSON --guess)")
    ap.add_argument('--guess', help='planner CSV (cirrt_plan --csv) or JSON (--json) as initial guess')
    ap.add_argument('--via', action='append', default=[], help='waypoint x,y[,z] of a polyline guess (repeatable)')
    ap.add_argument('--knots', type=int, default=40, help='intervals per phase (default 40)')
    ap.add_argument('--order', type=int, choices=(2, 3), default=3, help='3: triple integrator (default); '
                    '2: double integrator, no thrust/rate limits')
    ap.add_argument('--keep-acceleration', action='store_true', help='reset a+ = a- instead of a+ = 0')
    ap.add_argument('--clearance', type=float, help='override vehicle.clearance (m)')
    ap.add_argument('--min-normal-speed', type=float, help='override collision.min_normal_speed (m/s)')
    ap.add_argument('--set', action='append', default=[], metavar='KEY=VALUE', help='override a [problem] key')
    ap.add_argument('--no-refine', action='store_true', help='skip the 2N solve (no tolerance)')
    ap.add_argument('--rounds', type=int, default=8, help='half-space re-assignment rounds (default 8)')
    ap.add_argument('--json', help='write the result and the sampled trajectory here')
    ap.add_argument('--verbose', action='store_true')
    return ap.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    try:
        over = {}
        for item in args.set:
            if '=' not in item:
                raise InputError("--set: expected KEY=VALUE, got '%s'" % item)
            k, v = item.split('=', 1)
            over[k.strip()] = v.strip()
        if args.clearance is not None:
            over['vehicle.clearance'] = repr(args.clearance)
        if args.min_normal_speed is not None:
            over['collision.min_normal_speed'] = repr(args.min_normal_speed)
        P = load_problem(args.cfg, over)
        if args.knots < 4:
            raise InputError('--knots: at least 4, got %d' % args.knots)
        if args.contacts == 'auto':
            if not (args.guess and args.guess.endswith('.json')):
                raise InputError("--contacts auto needs a planner JSON as --guess")
            with open(args.guess) as f:
                cols = json.load(f).get('collisions', [])
            items = []
            for c in cols:
                n = np.array(c['normal'])
                ax = int(np.argmax(np.abs(n)))
                items.append('%s:%s%s' % (c['obstacle'], '+' if n[ax] > 0 else '-', AXES[ax]))
            args.contacts = ','.join(items)
        contacts = parse_contacts(args.contacts, P)
        for c in contacts:
            if not face_reachable(P, c):
                raise InputError("--contacts: face %s cannot be touched (its plane offset by the radius is outside "
                                 "the position bounds or inside another box)" % contact_label(c, P))
        vias = []
        for v in args.via:
            try:
                xs = [float(x) for x in v.split(',')]
            except ValueError:
                raise InputError("--via: expected x,y[,z], got '%s'" % v)
            if len(xs) != P['dim']:
                raise InputError("--via: expected %d coordinates, got '%s'" % (P['dim'], v))
            vias.append(xs)
        if args.guess and not os.path.exists(args.guess):
            raise InputError('--guess: no such file: %s' % args.guess)
    except InputError as err:
        print('reference_optimizer: %s' % err, file=sys.stderr)
        return 2
    try:
        import casadi  # noqa: F401
    except ImportError:
        print('reference_optimizer: casadi is missing (scripts/refopt-venv.sh makes a venv with it)', file=sys.stderr)
        return 2
    try:
        out, sol = optimise(P, contacts, args.knots, args.order, args.keep_acceleration, args.guess, vias,
                            not args.no_refine, args.rounds, args.verbose)
    except InputError as err:
        print('reference_optimizer: %s' % err, file=sys.stderr)
        return 2
    if args.json:
        doc = dict(out)
        if sol is not None:
            doc['trajectory'] = trajectory_json(sol[1], P)
        with open(args.json, 'w') as f:
            json.dump(doc, f, indent=1)
    if not out['success']:
        print('%s contacts=[%s] FAILED: IPOPT found no feasible solution (%s)'
              % (P['name'], ','.join(out['contacts']), out['guesses']))
        return 1
    tol = out.get('tolerance')
    v = out['verification']
    print('%s contacts=[%s] T=%.4f s tol=%s status=%s phases=%s vn=%s penetration=%.1e m'
          % (P['name'], ','.join(out['contacts']), out['best_time'], 'n/a' if tol is None else '%.1e' % tol,
             out['status'], '+'.join('%.3f' % t for t in out['phase_durations']),
             [round(c['normal_speed'], 3) for c in out['contact_details']], v['obstacle_penetration']))
    return 0


if __name__ == '__main__':
    sys.exit(main())
