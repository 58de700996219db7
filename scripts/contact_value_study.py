#!/usr/bin/env python3
"""What are contacts worth? Reference optima (scripts/reference_optimizer.py) on gap and tunnel.

For a grid over velocity.max, acceleration.max, restitution and a jerk box, the best collision-free time and the
best time over a set of contact sequences (single contacts on every reachable face that can plausibly help, and
for the tunnel two-contact sequences), and for the best sequence also with --keep-acceleration (a+ = a-), which
measures the share of the free acceleration reset a+ = 0.

Pruning (compute budget): the restitution is varied without the jerk box, the jerk box only at e = 0.43; the
keep-acceleration solve only for the best sequence of each point; N = --knots intervals per phase (default 20,
free mesh) without the 2N refinement; one initial guess (grid shortest path, the straight polyline if that fails).
Clearance and minimum normal speed are the problem file's (defaults 0.05 m and 0.5 m/s) unless overridden.

Writes docs/contact_value.csv and docs/contact_value.png (saving = 1 - T_contact / T_free).
Usage: build/refopt/bin/python scripts/contact_value_study.py [--jobs 2] [--knots 20] [--quick]
"""

import argparse
import csv
import itertools
import os
import sys
import time
from multiprocessing import Pool

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'scripts'))
import reference_optimizer as ro  # noqa: E402

SCENES = {
    'gap': ['back_wall:-x', 'central_wall:+x'],
    # tunnel: the mouth's end face (the planner's usual bounce), the floor, and back wall then mouth; pruned
    # for the compute budget (not evaluated in docs/contact_value.csv): top_wall:-y, top_wall:+y,
    # bottom_wall:+x and the two-contact bottom_wall:+y,top_wall:+x
    'tunnel': ['top_wall:+x', 'bottom_wall:+y', 'back_wall:+x,top_wall:+x'],
}
FIELDS = ['scene', 'vmax', 'amax', 'restitution', 'jerk_box', 'contacts', 'keep_acceleration', 'time',
          'status', 'normal_speeds', 'cpu_s']


def task(args):
    scene, vmax, amax, e, jerk, contacts, keep, knots, extra = args
    over = {'velocity.max': vmax, 'acceleration.max': amax, 'collision.restitution': e}
    over.update(extra)
    if jerk:
        for m, s in (('min', -jerk), ('max', jerk)):
            for c in 'xy':
                over['vehicle.jerk.%s.%s' % (m, c)] = s
    t0 = time.process_time()
    P = ro.load_problem(os.path.join(ROOT, 'benchmark_configs', scene + '.cfg'), over)
    cs = ro.parse_contacts(contacts, P)
    try:
        out, _ = ro.optimise(P, cs, N=knots, order=3, keep_acc=keep, refine=False, rounds=4,
                             guesses=['grid'], ipopt_opts={'ipopt.max_iter': 500})
        if not out['success']:
            out, _ = ro.optimise(P, cs, N=knots, order=3, keep_acc=keep, refine=False, rounds=4,
                                 guesses=['line'], ipopt_opts={'ipopt.max_iter': 500})
    except Exception as err:  # a failed solve is a data point, not a crash of the study
        out = {'success': False, 'status': 'error: %s' % err, 'best_time': None}
    row = {'scene': scene, 'vmax': vmax, 'amax': amax, 'restitution': e, 'jerk_box': jerk or '',
           'contacts': contacts, 'keep_acceleration': int(keep),
           'time': '%.5f' % out['best_time'] if out.get('success') else '',
           'status': out.get('status'),
           'normal_speeds': ' '.join('%.3f' % c['normal_speed'] for c in out.get('contact_details', [])),
           'cpu_s': '%.1f' % (time.process_time() - t0)}
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--knots', type=int, default=20)
    ap.add_argument('--quick', action='store_true', help='vmax 3, 6 and amax 5 only')
    ap.add_argument('--scenes', default='gap,tunnel')
    ap.add_argument('--set', action='append', default=[], metavar='KEY=VALUE')
    ap.add_argument('--csv', default=os.path.join(ROOT, 'docs', 'contact_value.csv'))
    ap.add_argument('--png', default=os.path.join(ROOT, 'docs', 'contact_value.png'))
    ap.add_argument('--plot-only', action='store_true')
    args = ap.parse_args()
    extra = dict(s.split('=', 1) for s in args.set)
    vmaxs = [3, 6] if args.quick else [2, 3, 4, 6]
    amaxs = [5] if args.quick else [5, 10]
    points = [(v, a, e, 0) for v, a, e in itertools.product(vmaxs, amaxs, (0.2, 0.43, 0.7))]
    points += [(v, a, 0.43, 30) for v, a in itertools.product(vmaxs, amaxs)]
    scenes = args.scenes.split(',')
    if not args.plot_only:
        rows = []
        with Pool(args.jobs) as pool:
            # phase 1: collision-free (independent of e) and every contact sequence
            jobs = []
            for sc in scenes:
                for v, a, j in sorted({(v, a, j) for v, a, e, j in points}):
                    jobs.append((sc, v, a, 0.43, j, '', False, args.knots, extra))
                for v, a, e, j in points:
                    for seq in SCENES[sc]:
                        jobs.append((sc, v, a, e, j, seq, False, args.knots, extra))
            t0 = time.time()
            for i, row in enumerate(pool.imap_unordered(task, jobs)):
                rows.append(row)
                print('[%d/%d %.0fs] %s' % (i + 1, len(jobs), time.time() - t0, row), flush=True)
            # phase 2: keep-acceleration for the best sequence at each point with e = 0.43
            jobs = []
            for sc in scenes:
                for v, a, e, j in points:
                    if e != 0.43:
                        continue
                    cand = [r for r in rows if r['scene'] == sc and r['vmax'] == v and r['amax'] == a and
                            r['restitution'] == e and r['jerk_box'] == (j or '') and r['contacts'] and r['time']]
                    if cand:
                        best = min(cand, key=lambda r: float(r['time']))
                        jobs.append((sc, v, a, e, j, best['contacts'], True, args.knots, extra))
            for i, row in enumerate(pool.imap_unordered(task, jobs)):
                rows.append(row)
                print('[keep %d/%d] %s' % (i + 1, len(jobs), row), flush=True)
        rows.sort(key=lambda r: (r['scene'], r['vmax'], r['amax'], r['jerk_box'] != '', r['restitution'],
                                 r['contacts'], r['keep_acceleration']))
        os.makedirs(os.path.dirname(args.csv), exist_ok=True)
        with open(args.csv, 'w', newline='') as f:
            w = csv.DictWriter(f, FIELDS)
            w.writeheader()
            w.writerows(rows)
    summary = summarise(args.csv)
    plot(summary, args.png)


def summarise(path):
    """Per point: T_free, best contact time and sequence, keep-acceleration time, saving."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    free = {}
    for r in rows:
        if not r['contacts'] and r['time']:
            free[(r['scene'], r['vmax'], r['amax'], r['jerk_box'])] = float(r['time'])
    out = {}
    for r in rows:
        if not r['contacts'] or not r['time']:
            continue
        key = (r['scene'], r['vmax'], r['amax'], r['restitution'], r['jerk_box'])
        slot = out.setdefault(key, {'best': None, 'seq': None, 'keep': None})
        t = float(r['time'])
        if r['keep_acceleration'] == '1':
            slot['keep'] = t
        elif slot['best'] is None or t < slot['best']:
            slot['best'], slot['seq'] = t, r['contacts']
    table = []
    for key, s in sorted(out.items(), key=lambda kv: (kv[0][0], float(kv[0][1]), float(kv[0][2]),
                                                        kv[0][4], float(kv[0][3]))):
        tf = free.get((key[0], key[1], key[2], key[4]))
        if tf is None or s['best'] is None:
            continue
        table.append({'scene': key[0], 'vmax': float(key[1]), 'amax': float(key[2]), 'e': float(key[3]),
                      'jerk': key[4], 'T_free': tf, 'T_contact': s['best'], 'seq': s['seq'],
                      'T_keep': s['keep'], 'saving': 1 - s['best'] / tf})
    print('%-7s %4s %4s %5s %4s %8s %8s %7s %8s  %s' % ('scene', 'vmax', 'amax', 'e', 'jerk', 'T_free',
                                                       'T_cont', 'saving', 'T_keepa', 'sequence'))
    for t in table:
        print('%-7s %4g %4g %5g %4s %8.4f %8.4f %6.1f%% %8s  %s' % (
            t['scene'], t['vmax'], t['amax'], t['e'], t['jerk'] or '-', t['T_free'], t['T_contact'],
            100 * t['saving'], '%.4f' % t['T_keep'] if t['T_keep'] else '', t['seq']))
    return table


def plot(table, png):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    scenes = sorted({t['scene'] for t in table})
    fig, axes = plt.subplots(1, len(scenes), figsize=(6 * len(scenes), 4.5), squeeze=False)
    for ax, sc in zip(axes[0], scenes):
        series = {}
        for t in table:
            if t['scene'] != sc:
                continue
            lab = 'amax %g, e %g%s' % (t['amax'], t['e'], ', jerk box %s' % t['jerk'] if t['jerk'] else '')
            series.setdefault(lab, []).append((t['vmax'], 100 * t['saving']))
        for lab, pts in sorted(series.items()):
            pts.sort()
            ax.plot([p[0] for p in pts], [p[1] for p in pts], 'o-' if 'jerk' not in lab else 's--', label=lab)
        ax.axhline(5, color='k', lw=0.8, ls=':')
        ax.axhline(0, color='k', lw=0.5)
        ax.set_title('%s: best contact sequence vs collision-free' % sc)
        ax.set_xlabel('velocity.max (m/s)')
        ax.set_ylabel('saving 1 - T_contact / T_free (%)')
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print('wrote', png)


if __name__ == '__main__':
    main()
