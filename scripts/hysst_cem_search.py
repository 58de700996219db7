#!/usr/bin/python3
"""A reference trajectory time for benchmark_configs/hysst_tunnel.cfg, independent of the planners: the
cross-entropy method over piecewise-constant jerk.

The jerk is constant on each of N equal pieces of [0, T_MAX] and within the problem's box (x in [-0.5, 1],
y in [-1, 1] m/s^3). Trajectories are integrated exactly per step of DT from (1, 2) at rest; a step that enters a
tunnel wall from one side is a contact with the seed paper's model (normal velocity times -e, tangential speed
reduced by kappa (1 + e) atan(|v_t| / |v_n|) |v_n|, acceleration zero; e = 0.43, kappa = 0.2, fatal above
6.5 m/s); leaving x in [0.5, 6], y in [0, 7] is fatal. The cost is the first time within 0.2 m of (5, 4). Every
trajectory it reports is feasible for the problem (to the step DT), so the best time is an upper bound on the
problem's optimum; it is not a planner and not tuned for speed.

Usage: hysst_cem_search.py [--seed S] [--population P] [--iterations K] [--pieces N]
Defaults (seed 2, 1000 x 80, 16 pieces) took 4 minutes here and found 4.22 s."""
import argparse
import sys

import numpy as np

T_MAX, DT = 7.0, 0.004
JERK_LOW, JERK_HIGH = np.array([-0.5, -1.0]), np.array([1.0, 1.0])
WALLS = [(0.0, 0.5, 1.0, 3.0), (0.5, 4.5, 1.0, 1.5), (0.5, 4.5, 2.5, 3.0)]  # x0, x1, y0, y1
E, KAPPA, MAX_NORMAL_SPEED = 0.43, 0.2, 6.5
GOAL, TOLERANCE = np.array([5.0, 4.0]), 0.2


def arrival_times(jerks):
    """jerks: (P, N, 2). The first time each trajectory is in the goal ball, or 100 + its closest distance."""
    count, pieces = jerks.shape[0], jerks.shape[1]
    p = np.tile([1.0, 2.0], (count, 1))
    v = np.zeros((count, 2))
    a = np.zeros((count, 2))
    alive = np.ones(count, bool)
    arrival = np.full(count, np.inf)
    closest = np.full(count, np.inf)
    for k in range(int(T_MAX / DT)):
        j = jerks[:, min(int(k * DT / T_MAX * pieces), pieces - 1), :]
        pn = p + DT * (v + DT * (a / 2 + DT * j / 6))
        vn = v + DT * (a + DT * j / 2)
        an = a + DT * j
        outside = (pn[:, 0] < 0.5) | (pn[:, 0] > 6) | (pn[:, 1] < 0) | (pn[:, 1] > 7)
        for x0, x1, y0, y1 in WALLS:
            inside = (pn[:, 0] > x0) & (pn[:, 0] < x1) & (pn[:, 1] > y0) & (pn[:, 1] < y1) & alive
            for i in np.where(inside)[0]:
                px, py = p[i]
                if py >= y1:
                    normal, pn[i, 1] = np.array([0.0, 1.0]), y1
                elif py <= y0:
                    normal, pn[i, 1] = np.array([0.0, -1.0]), y0
                elif px <= x0:
                    normal, pn[i, 0] = np.array([-1.0, 0.0]), x0
                else:
                    normal, pn[i, 0] = np.array([1.0, 0.0]), x1
                vnormal = vn[i] @ normal
                if vnormal >= 0:
                    continue
                if -vnormal > MAX_NORMAL_SPEED:
                    alive[i] = False
                    continue
                vt = vn[i] - vnormal * normal
                speed = np.linalg.norm(vt)
                reduced = max(0.0, speed - KAPPA * (1 + E) * np.arctan2(speed, -vnormal) * (-vnormal))
                vn[i] = -E * vnormal * normal + (vt * (reduced / speed) if speed > 0 else 0.0)
                an[i] = 0.0
        alive &= ~outside
        p, v, a = pn, vn, an
        d = np.hypot(p[:, 0] - GOAL[0], p[:, 1] - GOAL[1])
        closest = np.minimum(closest, np.where(alive, d, np.inf))
        reached = alive & (d <= TOLERANCE) & np.isinf(arrival)
        arrival[reached] = (k + 1) * DT
        if np.all(~np.isinf(arrival) | ~alive):
            break
    return np.where(np.isinf(arrival), 100 + closest, arrival)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seed", type=int, default=2)
    parser.add_argument("--population", type=int, default=1000)
    parser.add_argument("--iterations", type=int, default=80)
    parser.add_argument("--pieces", type=int, default=16)
    args = parser.parse_args(argv[1:])
    if args.population < 20 or args.iterations < 1 or args.pieces < 1:
        parser.error("need --population >= 20, --iterations >= 1, --pieces >= 1")
    rng = np.random.default_rng(args.seed)
    mean = np.zeros((args.pieces, 2))
    spread = np.tile((JERK_HIGH - JERK_LOW) / 2, (args.pieces, 1))
    elite = max(20, args.population // 20)
    best = np.inf
    for it in range(args.iterations):
        jerks = np.clip(mean + spread * rng.standard_normal((args.population, args.pieces, 2)), JERK_LOW, JERK_HIGH)
        cost = arrival_times(jerks)
        order = np.argsort(cost)
        mean = jerks[order[:elite]].mean(0)
        spread = jerks[order[:elite]].std(0) + 0.02
        best = min(best, cost[order[0]])
        print("iteration %d: best of this population %.3f s, best so far %.3f s" % (it, cost[order[0]], best),
              flush=True)
    print("best arrival time: %.3f s" % best if best < 100 else "no trajectory reached the goal")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
