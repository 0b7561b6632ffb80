"""Machinery class: industrial objects: tank farms, skid-mounted pressure vessels with
pumps and piping, pipe racks, tower cranes, transformers, container stacks and wind
turbines.  Thin members (lattices, pipes, rails) next to large smooth volumes.
Dimensions are metres before normalisation."""

import math

import numpy as np

from . import surfaces
from .builder import Builder, draw_kind, uniform

MACHINERY_KINDS = ("tanks", "vessel_skid", "pipe_rack", "tower_crane", "transformer",
                   "containers", "wind_turbine")
_MACHINERY_KIND_P = (0.17, 0.17, 0.14, 0.14, 0.13, 0.12, 0.13)


def pipe(b, points, r, bend=None, flanges=True, name="pipe"):
    """Pipe through straight runs joined by rounded elbows (bend radius `bend`, default
    2 r), with flanges at both ends."""
    P = [np.asarray(points[0], float)]
    for p in points[1:-1]:  # runs shorter than 3 r would need elbows tighter than the pipe
        if np.linalg.norm(np.asarray(p, float) - P[-1]) >= 3 * r:
            P.append(np.asarray(p, float))
    if len(P) > 1 and np.linalg.norm(np.asarray(points[-1], float) - P[-1]) < 3 * r:
        P.pop()
    P.append(np.asarray(points[-1], float))
    bend = 2.0 * r if bend is None else bend
    path = [P[0]]
    for a, c, d in zip(P[:-2], P[1:-1], P[2:]):
        e0, e1 = (c - a) / np.linalg.norm(c - a), (d - c) / np.linalg.norm(d - c)
        k = min(bend, 0.45 * np.linalg.norm(c - a), 0.45 * np.linalg.norm(d - c))
        p0, p2 = c - e0 * k, c + e1 * k
        for t in np.linspace(0, 1, 5):  # quadratic Bezier elbow
            path.append((1 - t) ** 2 * p0 + 2 * t * (1 - t) * c + t * t * p2)
    path.append(P[-1])
    b.tube(path, np.full(len(path), r), K=10, name=name)
    if flanges:
        for p, q in ((P[0], P[1]), (P[-1], P[-2])):
            e = (q - p) / np.linalg.norm(q - p)
            b.cylinder(p - e * 0.02, p + e * 0.08, r * 1.5, K=12, name="flange")


def lattice(b, chords, n_panels, member, name="lattice"):
    """Lattice girder between parallel chord polylines (each a (p_start, p_end) pair):
    chords, horizontal girts and zig-zag diagonals, as one batch of thin boxes."""
    a, c = [], []
    m = len(chords)
    for k in range(m):
        a.append(chords[k][0])
        c.append(chords[k][1])
    for i in range(n_panels):
        f0, f1 = i / n_panels, (i + 1) / n_panels
        for k in range(m):
            A, B = chords[k], chords[(k + 1) % m]
            p0 = A[0] + f0 * (A[1] - A[0])
            q0 = B[0] + f0 * (B[1] - B[0])
            q1 = B[0] + f1 * (B[1] - B[0])
            a += [p0, p0]
            c += [q0, q1]
    a, c = np.array(a), np.array(c)
    d = c - a
    up = np.where(np.abs(d[:, 2:3]) < 0.9 * np.linalg.norm(d, axis=1)[:, None], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0])
    b.boxes(a, c, member, member, up=up, name=name)


def _tanks(b, rng):
    n = int(rng.integers(1, 5))
    centers, radii = [], []
    x = 0.0
    for _ in range(n):
        r = uniform(rng, 3, 9)
        h = r * uniform(rng, 0.8, 2.5)
        c = np.array([x + r, uniform(rng, -2, 2), 0.0])
        x += 2 * r + uniform(rng, 3, 8)
        b.cylinder(c, c + [0, 0, h], r, K=40, name="tank")
        if rng.random() < 0.5:
            b.cylinder(c + [0, 0, h - 0.01], c + [0, 0, h + r * 0.2], r * 1.01, 0.05 * r, K=40, name="cone_roof")
        else:
            b.revolve(c + [0, 0, h - 0.01], [0, 0, 1],
                      [(0, r, r)] + [(r * 0.35 * math.sin(a), r * math.cos(a), r * math.cos(a))
                                     for a in np.linspace(0.3, 1.3, 4)] + [(r * 0.35, 0, 0)], 40, "dome_roof")
        # spiral stair around the shell (one helix of the path, a thin band)
        turns = uniform(rng, 0.3, 0.8) * rng.choice([-1, 1])
        t = np.linspace(0, 1, 24)
        a0 = uniform(rng, 0, 2 * np.pi)
        helix = np.c_[c[0] + (r + 0.6) * np.cos(a0 + 2 * np.pi * turns * t),
                      c[1] + (r + 0.6) * np.sin(a0 + 2 * np.pi * turns * t), 0.3 + (h - 0.3) * t]
        b.tube(helix, np.full(len(helix), 0.35), K=6, name="stair")
        centers.append(c)
        radii.append(r)
    for c0, c1, r0, r1 in zip(centers[:-1], centers[1:], radii[:-1], radii[1:]):
        y, pr = uniform(rng, -1, 1), uniform(rng, 0.2, 0.4)
        p0, p1 = c0 + [r0 * 0.9, y, 1.0], c1 + [-r1 * 0.9, y, 1.0]
        pipe(b, [p0, p1], pr)  # straight link between neighbouring shells, with a valve
        b.cylinder((p0 + p1) / 2 - [0, 0, pr * 1.6], (p0 + p1) / 2 + [0, 0, pr * 2.5], pr * 1.3, K=10,
                   name="valve")
    lo = np.array(centers).min(0) - max(radii) - 3
    hi = np.array(centers).max(0) + max(radii) + 3
    if rng.random() < 0.6:  # bund wall around the farm
        Q = np.array([[lo[0], lo[1]], [hi[0], lo[1]], [hi[0], hi[1]], [lo[0], hi[1]]])
        E = np.roll(Q, -1, 0)
        zc = np.full((4, 1), 0.6)
        b.boxes(np.c_[Q, zc], np.c_[E, zc], 0.4, 1.2, name="bund_wall")


def _vessel_skid(b, rng):
    L, W = uniform(rng, 6, 12), uniform(rng, 2.5, 4)
    b.box([0, 0, 0.15], [L, W, 0.3], "skid")
    r = uniform(rng, 0.6, 1.2)
    lv = L * uniform(rng, 0.45, 0.7)
    x0 = -L / 2 + 0.5
    ends = [(r * (1 - math.cos(a)) * 0.5, r * math.sin(a), r * math.sin(a)) for a in np.linspace(0.4, np.pi / 2, 4)]
    prof = [(0, 0, 0)] + ends  # elliptic heads at both ends
    prof += [(lv - s, ra, rb) for s, ra, rb in prof[::-1]]
    zc = 0.3 + r + uniform(rng, 0.3, 0.8)
    b.revolve([x0, 0, zc], [1, 0, 0], prof, 28, "pressure_vessel", up=[0, 0, 1])
    for f in (0.2, 0.8):
        b.box([x0 + f * lv, 0, (0.3 + zc) / 2], [0.3, r * 1.4, zc - 0.3], "saddle", top_scale=(1.0, 0.8))
    # vertical vessel / column
    rv = uniform(rng, 0.4, 0.8)
    hv = uniform(rng, 3, 8)
    cv = np.array([L / 2 - rv - 0.4, uniform(rng, -0.5, 0.5) * (W / 2 - rv), 0.3])
    b.revolve(cv, [0, 0, 1], [(0, rv, rv), (hv, rv, rv), (hv + rv * 0.5, rv * 0.6, rv * 0.6), (hv + rv * 0.6, 0, 0)],
              28, "column")
    # pump + motor
    px = uniform(rng, -0.1, 0.3) * L
    py = -W / 2 + 0.6
    b.cylinder([px - 0.8, py, 0.7], [px + 0.4, py, 0.7], 0.35, K=16, name="motor")
    b.ellipsoid([px + 0.7, py, 0.7], [0.3, 0.3, 0.35], axis=[0, 1, 0], K=16, rings=8, name="pump")
    pipe(b, [[px + 0.7, py, 1.0], [px + 0.7, py, zc + r + 0.5], [x0 + lv * 0.6, 0, zc + r + 0.5],
             [x0 + lv * 0.6, 0, zc + r * 0.8]], 0.12)
    pipe(b, [[x0 + lv - 0.1, 0, zc], [cv[0] - rv - 0.6, 0, zc], [cv[0] - rv - 0.6, cv[1], zc + 0.01],
             [cv[0] - rv * 0.8, cv[1], zc + 0.01]], 0.15)
    if rng.random() < 0.7:  # control cabinet, off to one side
        b.box([uniform(rng, -0.4, 0.4) * L, W / 2 - 0.4, 1.3], [1.2, 0.5, 2.0], "cabinet")
    for _ in range(int(rng.integers(0, 4))):  # valves / instruments
        x = uniform(rng, -0.4, 0.4) * L
        b.cylinder([x, uniform(rng, -1, 1) * W / 3, zc + r - 0.1], [x, 0, zc + r + 0.4], 0.08, K=8, name="nozzle")


def _pipe_rack(b, rng):
    n = int(rng.integers(3, 8))
    span = uniform(rng, 5, 8)
    W, H = uniform(rng, 4, 8), uniform(rng, 4, 7)
    L = (n - 1) * span
    xs = np.linspace(-L / 2, L / 2, n)
    for x in xs:
        for s in (-1, 1):
            b.box([x, s * W / 2, H / 2], [0.4, 0.4, H], "column")
        b.box([x, 0, H], [0.35, W + 0.4, 0.35], "beam")
        if rng.random() < 0.5:
            b.box([x, 0, H * 0.55], [0.3, W + 0.4, 0.3], "beam")
    n_pipes = int(rng.integers(3, 9))
    ys = np.sort(rng.uniform(-W / 2 + 0.4, W / 2 - 0.4, n_pipes))
    for y in ys:
        r = uniform(rng, 0.1, 0.35)
        z = H + 0.18 + r
        pts = [[-L / 2 - 1, y, z], [L / 2 + 1, y, z]]
        if rng.random() < 0.4:  # runs past one end of the rack and drops to the ground
            end = rng.choice([-1, 1])
            xe = end * (L / 2 + 2.5)
            pts = [[-end * (L / 2 + 1), y, z], [xe, y, z], [xe, y, 0.5]]
        pipe(b, pts, r)
    if rng.random() < 0.6:
        b.box([0, uniform(rng, -0.3, 0.3) * W, H * 0.55 + 0.35], [L + 1, 0.6, 0.15], "cable_tray")


def _tower_crane(b, rng):
    H = uniform(rng, 25, 55)
    m = uniform(rng, 1.6, 2.4) / 2
    base = np.array([[-m, -m], [m, -m], [m, m], [-m, m]])
    chords = [(np.r_[p, 0.0], np.r_[p, H]) for p in base]
    b.box([0, 0, 0.6], [5 * m, 5 * m, 1.2], "foundation")
    lattice(b, chords, int(H / (2 * m)), 0.18, "mast")
    b.box([0, 0, H + 0.6], [2.6 * m, 2.6 * m, 1.2], "slewing_unit")
    jl, cl = uniform(rng, 30, 60), uniform(rng, 10, 18)
    zj = H + 1.2
    tri = [np.array([0.0, -0.8, zj]), np.array([0.0, 0.8, zj]), np.array([0.0, 0.0, zj + 1.6])]
    yaw = surfaces.rotation_matrix([0, 0, 1], uniform(rng, 0, 2 * np.pi))
    jib = [(p, p + [jl, 0, 0]) for p in tri]
    counter = [(p + [-cl, 0, 0], p) for p in tri]
    top = Builder()  # upper works, slewed about the mast afterwards
    lattice(top, jib, int(jl / 2.5), 0.14, "jib")
    lattice(top, counter, int(cl / 2.5), 0.14, "counter_jib")
    top.cylinder([0, 0, zj], [0, 0, zj + uniform(rng, 5, 9)], 0.6, 0.3, K=8, name="apex")
    for k in range(int(rng.integers(2, 5))):
        top.box([-cl + 1.0 + 1.1 * k, 0, zj - 0.8], [1.0, 2.2, 1.8], "counterweight")
    top.box([1.4, 1.6, zj - 0.6], [2.0, 1.6, 2.0], "cab")
    tx = uniform(rng, 0.2, 0.95) * jl
    hook = uniform(rng, 0.2, 0.9) * zj
    top.box([tx, 0, zj - 0.2], [1.2, 1.4, 0.4], "trolley")
    top.cylinder([tx, 0, zj - 0.3], [tx, 0, hook + 0.5], 0.06, K=6, name="cable")
    top.box([tx, 0, hook], [0.6, 0.6, 1.0], "hook_block")
    for V, F, name in top.parts:
        b.add(surfaces.rotate(V, yaw), F, name)


def _transformer(b, rng):
    L, W, H = uniform(rng, 3, 6), uniform(rng, 2, 3.5), uniform(rng, 2.5, 4)
    b.box([0, 0, 0.2], [L + 1, W + 1, 0.4], "plinth")
    b.box([0, 0, 0.4 + H / 2], [L, W, H], "tank")
    for s in (-1, 1):  # radiator banks: many thin fins
        nf = int(rng.integers(8, 20))
        xs = np.linspace(-L / 2 + 0.3, L / 2 - 0.3, nf)
        y = s * (W / 2 + 0.45)
        b.boxes(np.c_[xs, np.full(nf, y - 0.4), np.full(nf, 0.4 + H / 2)],
                np.c_[xs, np.full(nf, y + 0.4), np.full(nf, 0.4 + H / 2)], 0.05, H * 0.85, name="fin")
    cr = uniform(rng, 0.3, 0.5)
    b.cylinder([-L * 0.4, W * 0.25, 0.4 + H + 0.9], [L * 0.3, W * 0.25, 0.4 + H + 0.9], cr, K=16, name="conservator")
    b.box([-L * 0.3, W * 0.25, 0.4 + H + 0.4], [0.2, 0.2, 0.9], "conservator_leg")
    nb = int(rng.choice([3, 3, 6]))
    for k in range(nb):  # bushings: ribbed porcelain insulators
        x = -L * 0.35 + k * L * 0.7 / max(nb - 1, 1)
        y = -W * 0.2 if nb == 3 else (-W * 0.25 if k % 2 else W * 0.05)
        hb = uniform(rng, 1.2, 2.2)
        prof = [(0, 0.2, 0.2)] + [(hb * (j + 0.5) / 8, 0.2 if j % 2 else 0.3, 0.2 if j % 2 else 0.3) for j in range(8)]
        prof += [(hb, 0.12, 0.12), (hb + 0.15, 0, 0)]
        b.revolve([x, y, 0.4 + H - 0.05], [0, 0, 1], prof, 12, "bushing")


def _containers(b, rng):
    size = [(6.06, 2.44, 2.59), (12.19, 2.44, 2.59), (12.19, 2.44, 2.9)]
    n_rows, n_cols = int(rng.integers(1, 4)), int(rng.integers(1, 5))
    a, c = [], []
    for i in range(n_rows):
        for j in range(n_cols):
            L, W, H = size[int(rng.integers(3))]
            x = i * 12.6 + uniform(rng, -0.2, 0.2)
            y = j * 2.6
            for k in range(int(rng.integers(1, 4))):
                z = k * H
                b.box([x + L / 2, y, z + H / 2], [L, W, H], "container")
                xs = np.linspace(x + 0.3, x + L - 0.3, int(L / 0.6))  # corrugation ribs on the sides
                for s in (-1, 1):
                    a.append(np.c_[xs, np.full(len(xs), y + s * W / 2), np.full(len(xs), z + 0.1)])
                    c.append(np.c_[xs, np.full(len(xs), y + s * W / 2), np.full(len(xs), z + H - 0.1)])
    b.boxes(np.concatenate(a), np.concatenate(c), 0.12, 0.06, up=(0, 1, 0), name="rib")


def _wind_turbine(b, rng):
    H = uniform(rng, 60, 120)
    r0 = H * uniform(rng, 0.03, 0.045)
    b.revolve([0, 0, 0], [0, 0, 1], [(0, r0, r0), (H, r0 * 0.55, r0 * 0.55)], 32, "tower")
    yaw = uniform(rng, 0, 2 * np.pi)
    d = np.array([math.cos(yaw), math.sin(yaw), 0.0])
    side = np.array([-d[1], d[0], 0.0])
    nl = H * uniform(rng, 0.1, 0.16)
    b.rounded_box([0, 0, H + nl * 0.2], [nl, nl * 0.4, nl * 0.4], nl * 0.08, n_flat=(3, 2, 2), n_band=2,
                  rotation=surfaces.rotation_matrix([0, 0, 1], yaw), name="nacelle")
    hub = d * nl * 0.6 + [0, 0, H + nl * 0.2]
    b.ellipsoid(hub, [nl * 0.15, nl * 0.15, nl * 0.25], axis=d, K=16, rings=8, name="hub")
    R = H * uniform(rng, 0.45, 0.6)
    phase = uniform(rng, 0, 2 * np.pi / 3)
    for k in range(3):
        a = phase + 2 * np.pi * k / 3
        span = math.cos(a) * side + math.sin(a) * np.array([0, 0, 1.0])
        thick = d
        b.wing(hub + span * nl * 0.1, span, thick, R, R * 0.08, R * 0.025,
               t_root=0.25, t_tip=0.12, chord_dir=np.cross(span, thick), sections=4, n_af=7, name="blade")


def build_machinery(rng, kind=None):
    """One industrial object; see MACHINERY_KINDS."""
    b = Builder()
    if kind is None:  # the variant: forced by the caller, else the first draw from rng
        kind = draw_kind(rng, MACHINERY_KINDS, _MACHINERY_KIND_P)
    {"tanks": _tanks, "vessel_skid": _vessel_skid, "pipe_rack": _pipe_rack, "tower_crane": _tower_crane,
     "transformer": _transformer, "containers": _containers, "wind_turbine": _wind_turbine}[kind](b, rng)
    return b
