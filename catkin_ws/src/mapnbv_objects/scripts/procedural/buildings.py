"""Building class: houses, office blocks with setbacks on L / U / T footprints, towers on
podiums, hangars, warehouses, domed halls, churches and castles.

Buildings are what real scenes are full of and what view planning finds hard: large flat
roofs and courtyards that only high views see, facades with shallow relief (windows, bands,
fins) and small rooftop clutter.  Dimensions are metres before normalisation."""

import math

import numpy as np

from . import surfaces
from .builder import Builder, draw_kind, uniform

BUILDING_KINDS = ("house", "block", "podium_tower", "hangar", "warehouse", "domed", "church",
                  "castle")
_BUILDING_KIND_P = (0.2, 0.17, 0.12, 0.1, 0.12, 0.1, 0.1, 0.09)


# --------------------------------------------------------------------------------------
# Footprints and generic parts
# --------------------------------------------------------------------------------------


def footprint(rng, w, d, shape=None):
    """Counter-clockwise orthogonal polygon (rect, L, U or T) of overall size w x d,
    centred on the origin."""
    shape = shape or rng.choice(["rect", "L", "U", "T"], p=[0.35, 0.3, 0.2, 0.15])
    if shape == "L":
        w1, d1 = w * uniform(rng, 0.35, 0.6), d * uniform(rng, 0.35, 0.6)
        P = [(0, 0), (w, 0), (w, d1), (w1, d1), (w1, d), (0, d)]
    elif shape == "U":
        a, c = w * uniform(rng, 0.22, 0.35), d * uniform(rng, 0.3, 0.6)
        P = [(0, 0), (w, 0), (w, d), (w - a, d), (w - a, c), (a, c), (a, d), (0, d)]
    elif shape == "T":
        a, c = w * uniform(rng, 0.2, 0.35), d * uniform(rng, 0.4, 0.65)
        P = [(a, 0), (w - a, 0), (w - a, c), (w, c), (w, d), (0, d), (0, c), (a, c)]
    else:
        P = [(0, 0), (w, 0), (w, d), (0, d)]
    P = np.array(P, float) - [w / 2, d / 2]
    if rng.random() < 0.5:  # mirror in x (keeps the polygon simple; re-orient CCW)
        P = surfaces.clean_polygon(P * [-1, 1])
    return surfaces.clean_polygon(P)


def min_arm(P):
    """Smallest edge length: an upper bound for safe inward offsets of the polygon."""
    return float(np.linalg.norm(np.roll(P, -1, 0) - P, axis=1).min())


def hip_roof(b, x0, x1, y0, y1, z, h, inset, name="roof"):
    """Roof over the rectangle [x0, x1] x [y0, y1] from z: ridge along the longer side,
    `inset` 0 -> gable (vertical end triangles), up to ~half the short side -> hip."""
    if (x1 - x0) < (y1 - y0):  # build along x, then swap axes (a mirror: add() re-orients)
        P = _hip_points(y0, y1, x0, x1, z, h, inset)[:, [1, 0, 2]]
    else:
        P = _hip_points(x0, x1, y0, y1, z, h, inset)
    F = np.array([[0, 2, 1], [0, 3, 2], [0, 1, 5], [0, 5, 4], [2, 3, 4], [2, 4, 5],
                  [1, 2, 5], [3, 0, 4]])
    if (x1 - x0) < (y1 - y0):
        F = F[:, ::-1]
    return b.add(P, F, name)


def _hip_points(x0, x1, y0, y1, z, h, inset):
    inset = min(inset, 0.49 * (x1 - x0))
    yc = (y0 + y1) / 2
    return np.array([[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y1, z],
                     [x0 + inset, yc, z + h], [x1 - inset, yc, z + h]], float)


def pyramid_roof(b, cx, cy, sx, sy, z, h, name="roof"):
    r2 = math.sqrt(2.0) / 2
    return b.revolve([cx, cy, z], [0, 0, 1], [(0, sx * r2, sy * r2), (h, 0, 0)], 4, name,
                     phase=np.pi / 4)


def dome(b, cx, cy, z, r, h, K=32, name="dome", point=0.0):
    """Half-ellipsoid dome on a flat base; point > 0 adds an onion / ogee tip."""
    prof = [(0, r, r)]
    for t in np.linspace(0.15, 0.95, 6):
        a = t * np.pi / 2
        rr = r * math.cos(a) * (1 + point * math.sin(2 * a))
        prof.append((h * math.sin(a), rr, rr))
    prof.append((h * (1 + 0.3 * point), 0, 0))
    return b.revolve([cx, cy, z], [0, 0, 1], prof, K, name)


def along_edges(P, z, height, thickness, b, name="parapet", outside=0.0):
    """Thin walls along every polygon edge (parapets, castle walls, cornices)."""
    Q = np.roll(P, -1, 0)
    e = (Q - P) / np.linalg.norm(Q - P, axis=1)[:, None]
    out = np.c_[e[:, 1], -e[:, 0]] * outside  # outward for a CCW polygon
    zc = np.full((len(P), 1), z + height / 2)
    b.boxes(np.c_[P - e * thickness / 2 + out, zc], np.c_[Q + e * thickness / 2 + out, zc],
            thickness, height, name=name)


def facade_windows(b, rng, P, z0, floors, floor_h, spacing, style, max_windows=400):
    """Relief on the facades: punched windows with sills (thin boxes proud of the wall),
    horizontal floor bands (outward offset slabs) or vertical fins; at most about
    max_windows windows, sampled evenly when a facade would have more."""
    fin = (0.25, 0.4)
    if style == "bands":  # curtain wall: a slab edge at every floor, slim mullions between
        Q = surfaces.offset_polygon(P, -0.15)
        for k in range(1, floors + 1, max(1, int(math.ceil(floors / 40)))):
            b.prism(Q, z0 + k * floor_h - 0.35, z0 + k * floor_h, name="floor_band")
        style, fin, spacing = "fins", (0.12, 0.2), spacing * 0.6
    n = len(P)
    lengths = [float(np.linalg.norm(P[(i + 1) % n] - P[i])) for i in range(n)]
    total = sum(int(L / spacing) for L in lengths) * (floors if style == "punched" else 1)
    step = max(1, int(math.ceil(total / max_windows)))
    a, c, sa, sc, ups = [], [], [], [], []
    for i in range(n):
        p, L = P[i], lengths[i]
        e = (P[(i + 1) % n] - p) / L
        out = np.array([e[1], -e[0]])
        m = int(L / spacing)
        for j in range(0, m, step if style == "fins" else 1):
            q = p + e * (j + 0.5) * L / m
            if style == "fins":
                a.append(np.r_[q + out * 0.2, z0])
                c.append(np.r_[q + out * 0.2, z0 + floors * floor_h])
                ups.append(np.r_[out, 0])  # fin depth along the wall normal
                continue
            for k in range(j % step, floors, step):
                zc = z0 + (k + 0.55) * floor_h
                half = e * spacing * 0.28
                a.append(np.r_[q + out * 0.04 - half, zc])
                c.append(np.r_[q + out * 0.04 + half, zc])
                sa.append(np.r_[q + out * 0.1 - half * 1.15, zc - floor_h * 0.27])
                sc.append(np.r_[q + out * 0.1 + half * 1.15, zc - floor_h * 0.27])
    if style == "fins":
        b.boxes(a, c, fin[0], fin[1], up=np.array(ups).reshape(-1, 3), name="fin")
    else:
        b.boxes(a, c, 0.12, floor_h * 0.5, name="window")
        b.boxes(sa, sc, 0.25, 0.12, name="sill")


def rooftop_clutter(b, rng, P, z, n=None):
    """HVAC boxes, a water tank, an antenna: small, randomly placed roof objects."""
    lo, hi = P.min(0), P.max(0)
    n = int(rng.integers(0, 5)) if n is None else n
    for _ in range(n):
        for _try in range(6):  # inside the footprint (bounding box samples, rejected outside)
            c = rng.uniform(lo + 1.5, np.maximum(hi - 1.5, lo + 1.6))
            if _inside(P, c):
                break
        else:
            continue
        kind = rng.choice(["hvac", "tank", "mast", "core"], p=[0.5, 0.2, 0.15, 0.15])
        if kind == "hvac":
            s = rng.uniform([1.0, 1.0, 0.6], [3.5, 2.5, 1.6])
            b.box([c[0], c[1], z + s[2] / 2], s, "hvac")
        elif kind == "tank":
            r = uniform(rng, 0.8, 1.6)
            b.cylinder([c[0], c[1], z], [c[0], c[1], z + 2.2 * r], r, K=16, name="water_tank")
            pyramid_roof(b, c[0], c[1], 2 * r, 2 * r, z + 2.2 * r, 0.6 * r, "tank_roof")
        elif kind == "mast":
            b.cylinder([c[0], c[1], z], [c[0], c[1], z + uniform(rng, 3, 9)], 0.12, 0.05, K=8,
                       name="antenna")
        else:
            s = rng.uniform([2.5, 2.5, 2.0], [5.0, 4.0, 3.5])
            b.box([c[0], c[1], z + s[2] / 2], s, "roof_core")


def _inside(P, c):
    """Point in polygon (even-odd rule)."""
    x, y = c
    inside = False
    n = len(P)
    for i in range(n):
        (x0, y0), (x1, y1) = P[i], P[(i + 1) % n]
        if (y0 > y) != (y1 > y) and x < x0 + (y - y0) * (x1 - x0) / (y1 - y0):
            inside = not inside
    return inside


def _rect_parts(P):
    """Axis-aligned rectangles covering an orthogonal polygon (cut at every x of a vertex),
    used to put a separate pitched roof on each wing of an L / U / T house."""
    xs = np.unique(P[:, 0])
    rects = []
    for xa, xb in zip(xs[:-1], xs[1:]):
        xm = (xa + xb) / 2
        ys = []
        n = len(P)
        for i in range(n):
            (x0, y0), (x1, y1) = P[i], P[(i + 1) % n]
            if x0 != x1 and min(x0, x1) < xm < max(x0, x1):
                ys.append(y0)
        ys.sort()
        for ya, yb in zip(ys[0::2], ys[1::2]):
            rects.append([xa, xb, ya, yb])
    # merge vertically stacked pieces with equal y span into longer wings
    merged = []
    for r in rects:
        if merged and abs(merged[-1][1] - r[0]) < 1e-9 and merged[-1][2:] == r[2:]:
            merged[-1][1] = r[1]
        else:
            merged.append(list(r))
    return merged


# --------------------------------------------------------------------------------------
# Kinds
# --------------------------------------------------------------------------------------


def _house(b, rng):
    w, d = uniform(rng, 8, 16), uniform(rng, 7, 11)
    P = footprint(rng, w, d, rng.choice(["rect", "L", "T"], p=[0.5, 0.35, 0.15]))
    floors = int(rng.integers(1, 4))
    fh = uniform(rng, 2.7, 3.2)
    H = floors * fh
    b.prism(P, 0, H, name="walls")
    b.prism(surfaces.offset_polygon(P, -0.25), -0.01, 0.5, name="plinth")
    roof = rng.choice(["gable", "hip", "flat", "mansard"], p=[0.45, 0.3, 0.12, 0.13])
    pitch = uniform(rng, 0.35, 0.9)
    over = uniform(rng, 0.2, 0.6)
    rects = _rect_parts(P)
    if roof == "flat":
        along_edges(P, H, 0.8, 0.3, b)
    elif roof == "mansard":
        for x0, x1, y0, y1 in rects:
            s = min(x1 - x0, y1 - y0)
            b.box([(x0 + x1) / 2, (y0 + y1) / 2, H + 1.1], [x1 - x0 + 0.2, y1 - y0 + 0.2, 2.2],
                  "mansard", top_scale=(1 - 0.5 * s / (x1 - x0), 1 - 0.5 * s / (y1 - y0)))
    else:
        for x0, x1, y0, y1 in rects:
            s = min(x1 - x0, y1 - y0) + 2 * over
            inset = 0.0 if roof == "gable" else s * uniform(rng, 0.3, 0.5)
            hip_roof(b, x0 - over, x1 + over, y0 - over, y1 + over, H - 0.05, pitch * s / 2, inset)
    facade_windows(b, rng, P, 0.3, floors, fh, uniform(rng, 2.2, 3.5), "punched")
    # door and porch on one facade (asymmetric)
    i = int(rng.integers(len(P)))
    p, q = P[i], P[(i + 1) % len(P)]
    e = (q - p) / np.linalg.norm(q - p)
    out = np.array([e[1], -e[0]])
    c = p + (q - p) * uniform(rng, 0.25, 0.75)
    b.oriented_box(np.r_[c - e * 0.5 + out * 0.05, 1.1], np.r_[c + e * 0.5 + out * 0.05, 1.1], 0.15, 2.2,
                   name="door")
    if rng.random() < 0.5:
        pc = c + out * 1.0
        b.box([pc[0], pc[1], 2.6], [2.6 if abs(e[0]) > 0.5 else 2.2, 2.6 if abs(e[1]) > 0.5 else 2.2, 0.25],
              "porch_roof")
        for s in (-1, 1):
            pp = pc + out * 0.8 + e * s * 1.0
            b.cylinder([pp[0], pp[1], 0], [pp[0], pp[1], 2.5], 0.1, K=8, name="porch_post")
    for _ in range(int(rng.integers(0, 3))):  # chimneys somewhere on the roof
        r = rects[int(rng.integers(len(rects)))]
        cx, cy = uniform(rng, r[0] + 0.8, r[1] - 0.8), uniform(rng, r[2] + 0.8, r[3] - 0.8)
        top = H + (pitch * min(r[1] - r[0], r[3] - r[2]) / 2 + over if roof in ("gable", "hip") else 2.2) + 0.8
        b.box([cx, cy, (H + top) / 2], [uniform(rng, 0.5, 1.0), uniform(rng, 0.5, 1.0), top - H], "chimney")
    if rng.random() < 0.35:  # garage / annex with a flat roof
        j = int(rng.integers(len(P)))
        p, q = P[j], P[(j + 1) % len(P)]
        L = float(np.linalg.norm(q - p))
        e = (q - p) / L
        out = np.array([e[1], -e[0]])
        aw, ad, ah = min(L * 0.8, uniform(rng, 3, 6)), uniform(rng, 3, 6), uniform(rng, 2.4, 3.0)
        c = p + e * L / 2 + out * (ad / 2 - 0.1)
        b.oriented_box(np.r_[c - e * aw / 2, ah / 2], np.r_[c + e * aw / 2, ah / 2], ad, ah, name="annex")


def _block(b, rng, tiers=None):
    w, d = uniform(rng, 18, 60), uniform(rng, 14, 40)
    P = footprint(rng, w, d)
    fh = uniform(rng, 3.0, 3.8)
    tiers = tiers or int(rng.integers(1, 4))
    z = 0.0
    style = rng.choice(["punched", "bands", "fins"], p=[0.5, 0.3, 0.2])
    for t in range(tiers):
        floors = int(rng.integers(2, 9)) if t == 0 else int(rng.integers(1, 6))
        h = floors * fh
        b.prism(P, z, z + h, name="tier")
        facade_windows(b, rng, P, z, floors, fh, uniform(rng, 2.5, 4.0), style, max_windows=180)
        z += h
        setback = uniform(rng, 1.5, 4.0)
        if min_arm(P) < 4 * setback + 2 or t == tiers - 1:
            break
        P = surfaces.clean_polygon(surfaces.offset_polygon(P, setback))
    if rng.random() < 0.7:
        along_edges(P, z, 1.0, 0.3, b)
    rooftop_clutter(b, rng, P, z)
    return z


def _podium_tower(b, rng):
    w, d = uniform(rng, 30, 60), uniform(rng, 25, 45)
    P = footprint(rng, w, d, rng.choice(["rect", "L", "U"]))
    ph = uniform(rng, 6, 16)
    b.prism(P, 0, ph, name="podium")
    facade_windows(b, rng, P, 0, 2, ph / 2, uniform(rng, 3.0, 5.0), rng.choice(["bands", "punched"]))
    tw, td = uniform(rng, 14, 30), uniform(rng, 14, 30)
    H = uniform(rng, 40, 110)
    shape = rng.choice(["box", "round", "chamfer"])
    cx, cy = uniform(rng, -0.15, 0.15) * w, uniform(rng, -0.15, 0.15) * d
    if shape == "round":
        t = np.linspace(0, 2 * np.pi, 24, endpoint=False)
        Q = np.c_[tw / 2 * np.cos(t), td / 2 * np.sin(t)]
    elif shape == "chamfer":
        c = min(tw, td) * 0.2
        Q = np.array([(-tw / 2 + c, -td / 2), (tw / 2 - c, -td / 2), (tw / 2, -td / 2 + c), (tw / 2, td / 2 - c),
                      (tw / 2 - c, td / 2), (-tw / 2 + c, td / 2), (-tw / 2, td / 2 - c), (-tw / 2, -td / 2 + c)])
    else:
        Q = np.array([(-tw / 2, -td / 2), (tw / 2, -td / 2), (tw / 2, td / 2), (-tw / 2, td / 2)])
    Q = Q + [cx, cy]
    taper = uniform(rng, 0.75, 1.0)
    top = (Q - [cx, cy]) * taper + [cx, cy]
    b.prism(Q, ph - 0.1, H, top=top, name="tower")
    fh = 3.6
    floors = int((H - ph) / fh)
    for k in range(4, floors, max(3, floors // 14)):  # floor bands following the taper
        f = k * fh / (H - ph)
        s = 1 + (taper - 1) * f
        R = surfaces.offset_polygon((Q - [cx, cy]) * s + [cx, cy], -0.2)
        b.prism(R, ph + k * fh - 0.4, ph + k * fh, name="floor_band")
    spacing = max(uniform(rng, 1.5, 3.0), float(np.linalg.norm(np.roll(Q, -1, 0) - Q, axis=1).sum()) / 160)
    a, c, ups = [], [], []
    for i in range(len(Q)):  # mullions from the foot to the top of each (tapered) facade
        j = (i + 1) % len(Q)
        e = Q[j] - Q[i]
        out = np.array([e[1], -e[0]]) / np.linalg.norm(e)
        m = int(np.linalg.norm(e) / spacing)
        for f in (np.arange(m) + 0.5) / max(m, 1):
            a.append(np.r_[Q[i] + f * e + out * 0.12, ph])
            c.append(np.r_[top[i] + f * (top[j] - top[i]) + out * 0.12, H - 0.2])
            ups.append(np.r_[out, 0.0])
    if a:
        b.boxes(a, c, 0.2, 0.3, up=np.array(ups), name="mullion")
    crown = rng.choice(["flat", "spire", "crown", "helipad"])
    if crown == "spire":
        b.cylinder([cx, cy, H - 1], [cx, cy, H + uniform(rng, 0.15, 0.4) * H], 1.0, 0.15, K=12, name="spire")
    elif crown == "crown":
        ch = uniform(rng, 6, 15)
        b.prism(top, H, H + ch, top=(top - [cx, cy]) * 0.5 + [cx, cy], name="crown")
    elif crown == "helipad":
        b.cylinder([cx, cy, H], [cx, cy, H + 0.6], min(tw, td) * taper * 0.45, K=24, name="helipad")
    else:
        rooftop_clutter(b, rng, top, H, n=int(rng.integers(1, 4)))


def _hangar(b, rng):
    L, W = uniform(rng, 30, 80), uniform(rng, 25, 60)
    H = W / 2 * uniform(rng, 0.5, 1.0)
    wall = uniform(rng, 0, 0.3) * H
    pointed = uniform(rng, 0.0, 0.4)  # > 0: gothic / pointed arch section
    t = np.linspace(0, np.pi, 17)
    y = W / 2 * np.cos(t)
    z = wall + (H - wall) * surfaces.power(np.sin(t), 1 - pointed)
    sec = np.c_[y, z]
    sec = np.concatenate([[[W / 2, 0.0]], sec, [[-W / 2, 0.0]]]) if wall > 0.1 else sec

    def ring(x):
        return np.c_[np.full(len(sec), x), sec]

    b.loft([ring(-L / 2), ring(L / 2)], name="hangar")
    arch = np.c_[np.cos(t) * W / 2 * 1.01, z * 1.0 + 0.15]
    for x in np.linspace(-L / 2, L / 2, int(rng.integers(3, 8))):  # arch ribs on the outside
        b.tube(np.c_[np.full(len(arch), x), arch], np.full(len(arch), 0.35), K=8, name="rib")
    side = rng.choice([-1, 1])  # doors on one end, an annex on one side
    dw, dh = W * uniform(rng, 0.5, 0.8), min(H * 0.8, wall + (H - wall) * 0.7)
    b.box([side * L / 2, 0, dh / 2], [0.4, dw, dh], "door")
    if rng.random() < 0.6:
        aw, al, ah = uniform(rng, 5, 10), L * uniform(rng, 0.3, 0.7), uniform(rng, 3, 7)
        s2 = rng.choice([-1, 1])
        b.box([uniform(rng, -0.2, 0.2) * L, s2 * (W / 2 + aw / 2 - 0.5), ah / 2], [al, aw, ah], "annex")
    if rng.random() < 0.5:
        b.box([0, 0, H + 0.3], [L * 0.8, 1.5, 0.8], "roof_vent")


def _warehouse(b, rng):
    L, W, H = uniform(rng, 40, 120), uniform(rng, 25, 60), uniform(rng, 6, 14)
    b.box([0, 0, H / 2], [L, W, H], "hall")
    roof = rng.choice(["gable", "sawtooth", "flat"])
    if roof == "gable":
        hip_roof(b, -L / 2 - 0.3, L / 2 + 0.3, -W / 2 - 0.3, W / 2 + 0.3, H - 0.05, W * uniform(rng, 0.05, 0.12), 0.0)
    elif roof == "sawtooth":
        n = int(rng.integers(4, 10))
        tw, th = L / n, uniform(rng, 2.5, 5)
        for i in range(n):
            x0 = -L / 2 + i * tw
            tri = np.array([[x0, H - 0.05], [x0 + tw, H - 0.05], [x0 + tw, H + th]])
            b.loft([np.c_[tri[:, 0], np.full(3, y), tri[:, 1]] for y in (-W / 2, W / 2)], name="sawtooth")
    else:
        along_edges(np.array([[-L / 2, -W / 2], [L / 2, -W / 2], [L / 2, W / 2], [-L / 2, W / 2]]), H, 1.0,
                    0.3, b)
        rooftop_clutter(b, rng, np.array([[-L / 2, -W / 2], [L / 2, -W / 2], [L / 2, W / 2], [-L / 2, W / 2]]),
                        H, n=int(rng.integers(2, 7)))
    n_rib = int(L / uniform(rng, 3, 6))  # cladding ribs and a high window strip on the long walls
    xs = np.linspace(-L / 2 + 1, L / 2 - 1, n_rib)
    for s in (-1, 1):
        y = s * (W / 2 + 0.08)
        b.boxes(np.c_[xs, np.full(n_rib, y), np.zeros(n_rib)], np.c_[xs, np.full(n_rib, y), np.full(n_rib, H)],
                0.3, 0.2, up=(0, 1, 0), name="cladding_rib")
        if rng.random() < 0.7:
            xw = (xs[:-1] + xs[1:]) / 2
            zw = np.full(len(xw), H * uniform(rng, 0.65, 0.8))
            half = (xs[1] - xs[0]) * 0.4
            b.boxes(np.c_[xw - half, np.full(len(xw), y), zw], np.c_[xw + half, np.full(len(xw), y), zw],
                    0.15, uniform(rng, 0.8, 1.8), name="window")
    side = rng.choice([-1, 1])  # loading docks with a canopy along one side
    n_dock = int(rng.integers(2, 8))
    for i in range(n_dock):
        x = -L / 2 + (i + 0.5 + uniform(rng, -0.2, 0.2)) * L / n_dock * uniform(rng, 0.6, 1.0)
        b.box([x, side * (W / 2 + 0.05), 2.2], [3.2, 0.3, 3.8], "dock_door")
    b.box([0, side * (W / 2 + 1.2), 1.0], [L * 0.6, 2.4, 2.0], "dock_platform")
    if rng.random() < 0.6:
        b.box([0, side * (W / 2 + 2.0), 5.0], [L * 0.6, 4.0, 0.3], "canopy")
    if rng.random() < 0.5:  # office block at one end
        ox = rng.choice([-1, 1]) * (L / 2 + 4)
        b.box([ox, uniform(rng, -0.3, 0.3) * W, H * 0.4], [8.5, W * uniform(rng, 0.3, 0.6), H * 0.8], "office")
    if rng.random() < 0.5:  # silos
        sx = uniform(rng, -0.4, 0.4) * L
        for k in range(int(rng.integers(1, 4))):
            r = uniform(rng, 2.5, 4.0)
            c = [sx + k * 2.2 * r, -side * (W / 2 + r + 1), 0]
            h = uniform(rng, 1.0, 2.0) * H
            b.cylinder(c, [c[0], c[1], h], r, K=24, name="silo")
            b.cylinder([c[0], c[1], h - 0.01], [c[0], c[1], h + r * 0.6], r, 0.0, K=24, name="silo_roof")


def _domed(b, rng):
    w, d = uniform(rng, 25, 60), uniform(rng, 20, 45)
    H = uniform(rng, 10, 20)
    P = footprint(rng, w, d, rng.choice(["rect", "T", "U"], p=[0.5, 0.3, 0.2]))
    b.prism(P, 0, H, name="hall")
    along_edges(P, H, 1.2, 0.6, b, name="cornice", outside=0.2)
    r = min(w, d) * uniform(rng, 0.2, 0.32)
    z = H
    if rng.random() < 0.7:  # drum
        dh = uniform(rng, 0.3, 0.8) * r
        b.cylinder([0, 0, z - 0.1], [0, 0, z + dh], r * 1.05, K=32, name="drum")
        z += dh
    point = uniform(rng, 0.0, 0.35) if rng.random() < 0.3 else 0.0
    dh = r * uniform(rng, 0.7, 1.3)
    dome(b, 0, 0, z - 0.05, r, dh, point=point)
    top = z + dh * (1 + 0.3 * point)
    if rng.random() < 0.6:  # lantern
        b.cylinder([0, 0, top - 0.5], [0, 0, top + r * 0.3], r * 0.15, K=12, name="lantern")
        dome(b, 0, 0, top + r * 0.3, r * 0.18, r * 0.2, K=12, name="lantern_dome")
    if rng.random() < 0.45:  # minarets / corner towers
        n = int(rng.choice([1, 2, 4]))
        corners = P[rng.permutation(len(P))[:n]]
        mh = uniform(rng, 1.2, 2.5) * (top)
        for c in corners:
            b.cylinder([c[0], c[1], 0], [c[0], c[1], mh], 1.4, 1.1, K=12, name="minaret")
            b.cylinder([c[0], c[1], mh * 0.8], [c[0], c[1], mh * 0.83], 2.0, K=12, name="balcony")
            b.cylinder([c[0], c[1], mh - 0.05], [c[0], c[1], mh + 4.0], 1.2, 0.0, K=12, name="minaret_cap")
    # portico with columns on one facade (asymmetric)
    i = int(rng.integers(len(P)))
    p, q = P[i], P[(i + 1) % len(P)]
    L = float(np.linalg.norm(q - p))
    e = (q - p) / L
    out = np.array([e[1], -e[0]])
    pw = min(L * 0.7, uniform(rng, 10, 20))
    c = p + (q - p) / 2
    n_col = int(rng.integers(4, 9))
    for k in range(n_col):
        cc = c + e * (k / (n_col - 1) - 0.5) * pw + out * 3.0
        b.cylinder(np.r_[cc, 0], np.r_[cc, H * 0.8], 0.5, K=10, name="column")
    a = c + out * 1.8
    b.oriented_box(np.r_[a - e * pw / 2, H * 0.84], np.r_[a + e * pw / 2, H * 0.84], 4.0, H * 0.08, name="entablature")


def _church(b, rng):
    L, W = uniform(rng, 25, 50), uniform(rng, 10, 18)
    H = uniform(rng, 8, 16)
    b.box([0, 0, H / 2], [L, W, H], "nave")
    hip_roof(b, -L / 2 - 0.3, L / 2 + 0.3, -W / 2 - 0.5, W / 2 + 0.5, H - 0.05, W * uniform(rng, 0.35, 0.6), 0.0)
    if rng.random() < 0.6:  # transept
        tl, tx = uniform(rng, 1.8, 2.6) * W, uniform(rng, -0.1, 0.2) * L
        tw = W * uniform(rng, 0.8, 1.0)
        b.box([tx, 0, H * 0.95 / 2], [tw, tl, H * 0.95], "transept")
        hip_roof(b, tx - tw / 2 - 0.3, tx + tw / 2 + 0.3, -tl / 2 - 0.3, tl / 2 + 0.3, H * 0.95 - 0.05,
                 tw * 0.45, 0.0, "transept_roof")
    b.cylinder([-L / 2, 0, 0], [-L / 2, 0, H * 0.85], W * 0.42, K=24, name="apse")
    dome(b, -L / 2, 0, H * 0.85 - 0.05, W * 0.42, W * 0.3, K=24, name="apse_roof")
    tw = W * uniform(rng, 0.5, 0.8)
    th = H * uniform(rng, 1.8, 3.0)
    ty = uniform(rng, -0.3, 0.3) * W if rng.random() < 0.4 else 0.0  # tower often off axis
    tx = L / 2 + tw / 2 - 0.5
    b.box([tx, ty, th / 2], [tw, tw, th], "tower")
    if rng.random() < 0.6:
        pyramid_roof(b, tx, ty, tw * 1.05, tw * 1.05, th, tw * uniform(rng, 1.5, 3.5), "spire")
    else:
        b.cylinder([tx, ty, th], [tx, ty, th + tw * 0.3], tw * 0.35, K=8, name="belfry")
        dome(b, tx, ty, th + tw * 0.3, tw * 0.4, tw * 0.5, K=16, name="tower_dome", point=0.3)
    for x in np.linspace(-L / 2 + 3, L / 2 - 3, int(rng.integers(3, 7))):  # buttresses
        for s in (-1, 1):
            b.box([x, s * (W / 2 + 0.6), H * 0.35], [1.0, 1.2, H * 0.7], "buttress", top_scale=(1.0, 0.4))


def _castle(b, rng):
    w, d = uniform(rng, 30, 70), uniform(rng, 25, 55)
    P = footprint(rng, w, d, rng.choice(["rect", "L"], p=[0.7, 0.3]))
    wh = uniform(rng, 6, 12)
    along_edges(P, 0, wh, uniform(rng, 2.0, 3.5), b, name="curtain_wall")
    for c in P:  # round or square corner towers with cone or flat tops
        r = uniform(rng, 3.0, 5.0)
        h = wh * uniform(rng, 1.3, 1.9)
        if rng.random() < 0.6:
            b.cylinder([c[0], c[1], 0], [c[0], c[1], h], r, K=20, name="tower")
            if rng.random() < 0.6:
                b.cylinder([c[0], c[1], h - 0.05], [c[0], c[1], h + r * uniform(rng, 1.0, 2.2)], r * 1.15, 0.0,
                           K=20, name="tower_roof")
        else:
            b.box([c[0], c[1], h / 2], [2 * r, 2 * r, h], "tower")
    keep = rng.uniform(0.25, 0.45, 2) * [w, d]
    kc = rng.uniform(-0.15, 0.15, 2) * [w, d]
    kh = wh * uniform(rng, 1.8, 3.0)
    b.box([kc[0], kc[1], kh / 2], [keep[0], keep[1], kh], "keep")
    Q = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) * keep / 2 + kc
    merlon = 1.2
    a, c = [], []
    for i in range(4):  # crenellations on the keep
        p, q = Q[i], Q[(i + 1) % 4]
        L = float(np.linalg.norm(q - p))
        e = (q - p) / L
        for k in range(int(L / (2 * merlon))):
            a.append(np.r_[p + e * (2 * k + 0.5) * merlon, kh + 0.7])
            c.append(np.r_[p + e * (2 * k + 1.5) * merlon, kh + 0.7])
    b.boxes(a, c, 0.8, 1.6, name="merlon")
    i = int(rng.integers(len(P)))  # gatehouse on one wall
    p, q = P[i], P[(i + 1) % len(P)]
    c = p + (q - p) * uniform(rng, 0.3, 0.7)
    b.box([c[0], c[1], wh * 0.65], [8, 8, wh * 1.3], "gatehouse")


def build_building(rng, kind=None):
    """One building; see BUILDING_KINDS."""
    b = Builder()
    if kind is None:  # the variant: forced by the caller, else the first draw from rng
        kind = draw_kind(rng, BUILDING_KINDS, _BUILDING_KIND_P)
    {"house": _house, "block": _block, "podium_tower": _podium_tower, "hangar": _hangar,
     "warehouse": _warehouse, "domed": _domed, "church": _church, "castle": _castle}[kind](b, rng)
    return b
