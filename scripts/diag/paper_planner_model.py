"""An independent, noise-free kinematic model of the paper's planner on the Merimbula grid.

A cross-check of the C++ behavior's path limit (docs/MISSIONS.md "Floors"), written apart from
it: a unicycle at 1 m/s with a 5 m turning radius and a proportional heading controller, a point
altimeter (bilinear depth of the 16-bit PNG), detection = the sampled depth crossing 7 m, the
visitation and feature maps on the mission's 10 m grid, candidates = unvisited cells within 2
cells (Chebyshev) of a feature cell, ranked by eq. (1) (alpha 1/m, beta 10/rad) whenever a
candidate is added or visited, follow = hold course 10 m past a new feature cell, and an
Archimedean spiral (laps 2 pi x 15.75 m) from the start. When C empties: a spiral from where
the vehicle is (a simplification of the paper's largest-unmapped-region rule), or with
recover=1 the open-end re-acquisition of search.seek: ends_first first. Contour cells and
coverage follow docs/METRICS.md (cell centre within half a cell of the 7 m line).

usage: python3 scripts/diag/paper_planner_model.py [key=value ...]
  keys: startx starty (start, m), hours, dt, beta, alpha, radius (turning, m), passm (follow
        pass, m), gain, recover (0/1), rlap rmaxr ahead (end spiral lap, radius, lead, m)
needs python3-numpy and python3-matplotlib (to read the PNG). Prints coverage by hour.
"""
import sys, math
import numpy as np
import matplotlib.image as mpimg

P = dict(beta=10.0, alpha=1.0, radius=5.0, passm=10.0, dt=0.2, hours=10.0, startx=650.0, starty=800.0,
         adj=2, anyvisit=1, recover=0, rlap=20.0, rmaxr=60.0, ahead=20.0, endr=3, endv=0.5, cs=10.0, W=30.0, S=30.0, E=1970.0, N=1570.0, gain=1.0)
for a in sys.argv[1:]:
    k, v = a.split('=')
    P[k] = type(P[k])(float(v)) if not isinstance(P[k], int) else int(float(v))

import os
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
img = mpimg.imread(ROOT + '/data/bathymetry/merimbula_anuga_10m_crop2000x1600/'
                   'merimbula_anuga_10m_crop2000x1600_depth_u16.png')
raw = np.rint(img * 65535.0)
depth = np.where(raw == 65535, np.nan, raw * 0.01 - 10.0)
R, C = depth.shape


def depth_at(x, y):
    fc = x / 10.0 - 0.5
    fr = (1600.0 - y) / 10.0 - 0.5
    c0 = int(math.floor(fc)); r0 = int(math.floor(fr))
    tc = fc - c0; tr = fr - r0
    c0 = min(max(c0, 0), C - 2); r0 = min(max(r0, 0), R - 2)
    d = depth[r0:r0 + 2, c0:c0 + 2]
    return ((1 - tr) * ((1 - tc) * d[0, 0] + tc * d[0, 1]) + tr * ((1 - tc) * d[1, 0] + tc * d[1, 1]))


cs = P['cs']; W = P['W']; S = P['S']
NC = int(round((P['E'] - W) / cs)); NR = int(round((P['N'] - S) / cs))


def cell(x, y):
    k = int(math.floor((x - W) / cs)); r = int(math.floor((y - S) / cs))
    if 0 <= k < NC and 0 <= r < NR:
        return (k, r)
    return None


def centre(c):
    return (W + (c[0] + 0.5) * cs, S + (c[1] + 0.5) * cs)


# Fine sampling of the line: 0.5 m grid, sign changes along x and y.
def line_points():
    xs = np.arange(W, P['E'], 0.5); ys = np.arange(S, P['N'], 0.5)
    fc = xs / 10.0 - 0.5; fr = (1600.0 - ys) / 10.0 - 0.5
    c0 = np.clip(np.floor(fc).astype(int), 0, C - 2); tc = fc - c0
    r0 = np.clip(np.floor(fr).astype(int), 0, R - 2); tr = fr - r0
    D = ((1 - tr)[:, None] * ((1 - tc)[None, :] * depth[r0][:, c0] + tc[None, :] * depth[r0][:, c0 + 1]) +
         tr[:, None] * ((1 - tc)[None, :] * depth[r0 + 1][:, c0] + tc[None, :] * depth[r0 + 1][:, c0 + 1]))
    s = D - 7.0
    pts = []
    h = (s[:, :-1] * s[:, 1:] < 0)
    iy, ix = np.nonzero(h)
    for a, b in zip(iy, ix):
        t = s[a, b] / (s[a, b] - s[a, b + 1]); pts.append((xs[b] + t * 0.5, ys[a]))
    v = (s[:-1, :] * s[1:, :] < 0)
    iy, ix = np.nonzero(v)
    for a, b in zip(iy, ix):
        t = s[a, b] / (s[a, b] - s[a + 1, b]); pts.append((xs[b], ys[a] + t * 0.5))
    return np.array(pts)


LP = line_points()
target = set()
for k in range(NC):
    for r in range(NR):
        cx, cy = centre((k, r))
        m = (np.abs(LP[:, 0] - cx) <= 5.0) & (np.abs(LP[:, 1] - cy) <= 5.0)
        if m.any():
            d = np.min(np.hypot(LP[m, 0] - cx, LP[m, 1] - cy))
            if d <= 5.0:
                target.add((k, r))

visited = set(); feature = set(); cand = set(); tried = set()


def find_end(x, y):
    best = None
    R_ = P['endr']
    for f in feature:
        if f in tried:
            continue
        vx = vy = 0.0; n = 0
        for dk in range(-R_, R_ + 1):
            for dr in range(-R_, R_ + 1):
                if (dk or dr) and (f[0] + dk, f[1] + dr) in feature:
                    d = math.hypot(dk, dr); vx += dk / d; vy += dr / d; n += 1
        if n == 0:
            continue
        m = math.hypot(vx, vy) / n
        if m < P['endv']:
            continue
        fx, fy = centre(f)
        p = (fx - vx / math.hypot(vx, vy) * P['ahead'], fy - vy / math.hypot(vx, vy) * P['ahead'])
        d = math.hypot(fx - x, fy - y)
        if best is None or d < best[0]:
            best = (d, f, p)
    if best is None:
        return None
    # mark the neighbourhood of the chosen end as tried too (one attempt per end)
    for dk in range(-2, 3):
        for dr in range(-2, 3):
            tried.add((best[1][0] + dk, best[1][1] + dr))
    return (best[1], best[2])


def add_feature(c):
    feature.add(c)
    a = P['adj']
    for dk in range(-a, a + 1):
        for dr in range(-a, a + 1):
            n = (c[0] + dk, c[1] + dr)
            if 0 <= n[0] < NC and 0 <= n[1] < NR and n not in visited:
                cand.add(n)


def visit(c):
    if c not in visited:
        visited.add(c)
        if c in cand:
            cand.discard(c)
            return True
        return P['anyvisit'] == 1
    return False


def spiral_carrot(centre, theta, lap, x, y, ahead):
    """Archimedean spiral r = lap * theta / (2 pi) about `centre`: advances theta until the
    point on it is `ahead` metres from (x, y); returns that point and the new theta."""
    while True:
        rr = lap * theta / (2 * math.pi)
        p = (centre[0] + rr * math.cos(theta), centre[1] + rr * math.sin(theta))
        if math.hypot(p[0] - x, p[1] - y) >= ahead:
            return p, theta
        theta += 0.5 / max(rr, 5.0)


x, y, psi = P['startx'], P['starty'], 0.0  # psi: math angle (0 = east)
u = 1.0; rmax = u / P['radius']
state = 'search'; follow_from = None; target_cell = None
spiral_c = (x, y); spiral_t = 0.0
lap = P_lap = 15.75 * 2 * math.pi
prev_s = depth_at(x, y) - 7.0
dt = P['dt']; T = P['hours'] * 3600.0
t = 0.0; crossed = set(); first = None; cov_t = {}
feature_true = set()
steps = int(T / dt)
changed = True
for i in range(steps):
    t = (i + 1) * dt
    # steer
    if state == 'search':
        goal, spiral_t = spiral_carrot(spiral_c, spiral_t, lap, x, y, 15.0)
    elif state == 'follow':
        goal = None
        if math.hypot(x - follow_from[0], y - follow_from[1]) >= P['passm']:
            state = 'waypoint'; changed = True
    if state == 'waypoint':
        if changed or target_cell is None:

            best = None
            for c in cand:
                cx, cy = centre(c)
                d = math.hypot(cx - x, cy - y)
                dth = abs((math.atan2(cy - y, cx - x) - psi + math.pi) % (2 * math.pi) - math.pi)
                w = P['alpha'] * d + P['beta'] * dth
                if best is None or w < best[0] or (w == best[0] and c < best[1]):
                    best = (w, c)
            target_cell = best[1] if best else None
            changed = False
        if target_cell is None:
            goal = None
            end = find_end(x, y) if P['recover'] else None
            if end is not None:
                tried.add(end[0]); state = 'rgoto'; rpt = end[1]
            else:
                state = 'search'; spiral_c = (x, y); spiral_t = 0.0; lap = P_lap
        else:
            goal = centre(target_cell)
    if state == 'rgoto':
        goal = rpt
        if math.hypot(rpt[0]-x, rpt[1]-y) < 5.0:
            state = 'rspiral'; spiral_c = rpt; spiral_t = 0.0; lap = P['rlap']
    if state == 'rspiral':
        if lap * spiral_t / (2 * math.pi) > P['rmaxr']:
            state = 'waypoint'; target_cell = None; changed = True; lap = P_lap
            goal = None
        else:
            goal, spiral_t = spiral_carrot(spiral_c, spiral_t, lap, x, y, 10.0)
    if goal is not None:
        err = (math.atan2(goal[1] - y, goal[0] - x) - psi + math.pi) % (2 * math.pi) - math.pi
        r = max(-rmax, min(rmax, P['gain'] * err))
        psi += r * dt
    x += u * math.cos(psi) * dt; y += u * math.sin(psi) * dt
    s = depth_at(x, y) - 7.0
    c = cell(x, y)
    if c and visit(c):
        changed = True
    if c is None and state != 'search':
        pass
    if not np.isnan(s) and not np.isnan(prev_s) and (s < 0) != (prev_s < 0):
        f = prev_s / (prev_s - s)
        px = x - u * math.cos(psi) * dt * (1 - f); py = y - u * math.sin(psi) * dt * (1 - f)
        cc = cell(px, py)
        if cc:
            crossed.add(cc)
            visit(cc)
            if cc not in feature:
                add_feature(cc); changed = True
                if first is None:
                    first = t
                state = 'follow'; follow_from = (px, py); lap = P_lap
    prev_s = s
    if abs(t / 3600.0 - round(t / 3600.0)) < dt / 7200.0:
        h = round(t / 3600.0)
        cov_t[h] = len(feature & target) / len(target)

print('targets %d first %.0f s  cov %s  crossed-ceiling %.3f feature %d prec %.3f' % (
    len(target), first or -1, ' '.join('%dh:%.3f' % (k, v) for k, v in sorted(cov_t.items())),
    len(crossed & target) / len(target), len(feature),
    sum(1 for f in feature if any((f[0] + a, f[1] + b) in target for a in (-1, 0, 1) for b in (-1, 0, 1))) / max(1, len(feature))))
