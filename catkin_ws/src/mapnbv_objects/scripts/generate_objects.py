#!/usr/bin/python3
"""Procedural triangle meshes for MAP-NBV test objects.

Five classes: airplane, rocket, tower, train, watercraft.  Every object is a union of
*parts* (lofted tubes, spheroids, boxes, cones, frustums, airfoil wings and fins).  Parts
may overlap (no booleans), but each part is a closed, outward oriented (counter-clockwise
seen from outside) triangle surface without degenerate triangles, and parts do not share
vertices, so a part is exactly one connected component of the mesh.

Conventions: Z up, X forward (long axis of airplane / train / ship along X), metres.  The
object is normalised so that its longest bounding-box side is 1.0, it is centred in X/Y
and rests on z = 0.  Callers rescale.

CLI:
    generate_objects.py --out DIR --per-class N --seed S \
        [--classes airplane,rocket,tower,train,watercraft] [--format obj|ply] [--check]

Module:
    import generate_objects as go
    V, F = go.make_object("airplane", np.random.default_rng(7))
    go.write_obj("a.obj", V, F); errors = go.check_mesh(V, F)

Only numpy is required.
"""

import argparse
import math
import os
import sys

import numpy as np

CLASSES = ("airplane", "rocket", "tower", "train", "watercraft")
LICENCE = "generated (BSD-3-Clause)"

# --------------------------------------------------------------------------------------
# Part builder
# --------------------------------------------------------------------------------------


def _unit(v):
    v = np.asarray(v, dtype=float)
    n = np.linalg.norm(v)
    if n == 0:
        raise ValueError("zero vector")
    return v / n


def _frame(axis):
    """Two unit vectors u, v with u x v = axis (right handed, so rings built with
    cos*u + sin*v run counter-clockwise about +axis)."""
    w = _unit(axis)
    ref = np.array([0.0, 0.0, 1.0]) if abs(w[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    u = _unit(np.cross(ref, w))
    v = np.cross(w, u)
    return u, v


def signed_volume(V, F):
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


class Builder:
    """Accumulates closed parts; each part gets its own vertices."""

    def __init__(self):
        self.parts = []  # list of (V, F, name)

    # -- generic ------------------------------------------------------------------------
    def add(self, V, F, name="part"):
        V = np.asarray(V, dtype=float)
        F = np.asarray(F, dtype=np.int64)
        if signed_volume(V, F) < 0:
            F = F[:, ::-1].copy()
        self.parts.append((V, F, name))
        return len(self.parts) - 1

    def mirror_y(self, idx, name=None):
        """Add a copy of part idx mirrored in the XZ plane (y -> -y)."""
        V, F, n = self.parts[idx]
        V2 = V * np.array([1.0, -1.0, 1.0])
        return self.add(V2, F[:, ::-1], name or n + "_mirror")

    def loft(self, rings, start=None, end=None, name="loft"):
        """Skin a list of rings (each Kx3, same K, consistently ordered).

        start / end: None -> flat fan cap around the ring centroid; a 3-vector -> apex
        point (cone tip)."""
        rings = [np.asarray(r, dtype=float) for r in rings]
        K = rings[0].shape[0]
        n = len(rings)
        V = [np.concatenate(rings, axis=0)]
        F = []
        j = np.arange(K)
        jn = (j + 1) % K
        for i in range(n - 1):
            a = i * K + j
            b = i * K + jn
            c = (i + 1) * K + jn
            d = (i + 1) * K + j
            F.append(np.stack([a, b, c], 1))
            F.append(np.stack([a, c, d], 1))
        nv = n * K
        # start cap (normal along -axis)
        ps = rings[0].mean(0) if start is None else np.asarray(start, dtype=float)
        V.append(ps[None])
        F.append(np.stack([np.full(K, nv), jn, j], 1))
        nv += 1
        pe = rings[-1].mean(0) if end is None else np.asarray(end, dtype=float)
        V.append(pe[None])
        base = (n - 1) * K
        F.append(np.stack([np.full(K, nv), base + j, base + jn], 1))
        return self.add(np.concatenate(V, 0), np.concatenate(F, 0), name)

    # -- primitives ---------------------------------------------------------------------
    def revolve(self, origin, axis, profile, K=24, name="revolve", up=None, phase=0.0):
        """Surface of revolution / lofted tube along `axis` from `origin`.

        profile: list of (s, ra, rb[, da, db]) stations: distance s along the axis, the
        two semi-axes of the elliptic section (ra along u, rb along v) and an optional
        offset of the section centre (da along u, db along v).  A station with
        ra == rb == 0 at either end becomes an apex.  `up` fixes v (e.g. world z); `phase`
        rotates the first ring vertex (e.g. pi/4 for an axis-aligned square pyramid)."""
        origin = np.asarray(origin, dtype=float)
        w = _unit(axis)
        if up is not None:
            v = _unit(np.asarray(up, float) - np.dot(up, w) * w)
            u = np.cross(v, w)
        else:
            u, v = _frame(w)
        th = np.linspace(0, 2 * np.pi, K, endpoint=False) + phase
        ct, st = np.cos(th)[:, None], np.sin(th)[:, None]
        prof = [tuple(p) + (0.0,) * (5 - len(p)) for p in profile]
        start = end = None
        if prof[0][1] == 0 and prof[0][2] == 0:
            s, _, _, da, db = prof[0]
            start = origin + s * w + da * u + db * v
            prof = prof[1:]
        if prof[-1][1] == 0 and prof[-1][2] == 0:
            s, _, _, da, db = prof[-1]
            end = origin + s * w + da * u + db * v
            prof = prof[:-1]
        rings = []
        for s, ra, rb, da, db in prof:
            c = origin + s * w + da * u + db * v
            rings.append(c + ra * ct * u + rb * st * v)
        return self.loft(rings, start, end, name)

    def cylinder(self, p0, p1, r0, r1=None, K=20, name="cylinder", rb0=None, rb1=None):
        """Capped frustum (r1 != r0), cylinder (r1 None) or cone (r1 == 0) from p0 to p1."""
        p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
        r1 = r0 if r1 is None else r1
        rb0 = r0 if rb0 is None else rb0
        rb1 = r1 if rb1 is None else rb1
        L = np.linalg.norm(p1 - p0)
        return self.revolve(p0, p1 - p0, [(0, r0, rb0), (L, r1, rb1)], K, name)

    def ellipsoid(self, center, radii, axis=(0, 0, 1), K=20, rings=10, name="ellipsoid",
                  up=None):
        """Spheroid / ellipsoid: semi-axis radii[2] along `axis`, radii[0], radii[1] across."""
        center = np.asarray(center, float)
        w = _unit(axis)
        a, b, c = radii
        t = np.linspace(0, np.pi, rings + 1)
        prof = [(-c * np.cos(tt), a * np.sin(tt), b * np.sin(tt)) for tt in t]
        prof[0] = (-c, 0.0, 0.0)
        prof[-1] = (c, 0.0, 0.0)
        return self.revolve(center - c * w, w, prof, K, name, up=up)

    def hexahedron(self, P, name="hexahedron"):
        """8 corners: bottom face 0-3, top face 4-7, both counter-clockwise seen from
        above (top i above bottom i).  Gives tapered boxes, wedges, frustums of pyramids."""
        P = np.asarray(P, float)
        F = np.array([
            [0, 2, 1], [0, 3, 2],  # bottom
            [4, 5, 6], [4, 6, 7],  # top
            [0, 1, 5], [0, 5, 4],
            [1, 2, 6], [1, 6, 5],
            [2, 3, 7], [2, 7, 6],
            [3, 0, 4], [3, 4, 7],
        ])
        return self.add(P, F, name)

    def box(self, center, size, name="box", top_scale=(1.0, 1.0), top_shift=(0.0, 0.0)):
        cx, cy, cz = center
        sx, sy, sz = np.asarray(size, float) / 2
        tx, ty = sx * top_scale[0], sy * top_scale[1]
        ox, oy = top_shift
        P = [[cx - sx, cy - sy, cz - sz], [cx + sx, cy - sy, cz - sz],
             [cx + sx, cy + sy, cz - sz], [cx - sx, cy + sy, cz - sz],
             [cx - tx + ox, cy - ty + oy, cz + sz], [cx + tx + ox, cy - ty + oy, cz + sz],
             [cx + tx + ox, cy + ty + oy, cz + sz], [cx - tx + ox, cy + ty + oy, cz + sz]]
        return self.hexahedron(P, name)

    def oriented_box(self, p0, p1, width, height, up=(0, 0, 1), name="strut"):
        """Box of cross-section width x height from p0 to p1 (beams, struts, pylons)."""
        p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
        w = _unit(p1 - p0)
        upv = np.asarray(up, float)
        if abs(np.dot(_unit(upv), w)) > 0.95:
            upv = np.array([1.0, 0.0, 0.0]) if abs(w[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        v = _unit(upv - np.dot(upv, w) * w)
        u = np.cross(v, w)
        hw, hh = width / 2, height / 2
        sq = np.array([[-hw, -hh], [hw, -hh], [hw, hh], [-hw, hh]])
        r0 = p0 + sq[:, :1] * u + sq[:, 1:] * v
        r1 = p1 + sq[:, :1] * u + sq[:, 1:] * v
        return self.loft([r0, r1], name=name)

    def wing(self, root_le, span_dir, thick_dir, span, c_root, c_tip, sweep_le=0.0,
             t_root=0.12, t_tip=None, n_af=9, chord_dir=(-1, 0, 0), tip_offset=0.0,
             sections=2, name="wing"):
        """Tapered, swept airfoil surface.

        root_le: leading edge point at the root; span_dir: unit spanwise direction;
        thick_dir: thickness direction; chord_dir: leading -> trailing edge direction.
        sweep_le: distance the tip leading edge is moved along chord_dir; tip_offset:
        extra displacement of the tip along thick_dir (dihedral)."""
        root_le = np.asarray(root_le, float)
        sd, td, cd = _unit(span_dir), _unit(thick_dir), _unit(chord_dir)
        t_tip = t_root if t_tip is None else t_tip
        x, yt = _airfoil(n_af)
        rings = []
        for k in range(sections):
            f = k / (sections - 1)
            c = c_root + f * (c_tip - c_root)
            t = t_root + f * (t_tip - t_root)
            le = root_le + f * span * sd + f * sweep_le * cd + f * tip_offset * td
            pts = le + (x * c)[:, None] * cd + (yt * c * t / 0.12)[:, None] * td
            rings.append(pts)
        return self.loft(rings, name=name)

    # -- output -------------------------------------------------------------------------
    def mesh(self):
        Vs, Fs, off = [], [], 0
        for V, F, _ in self.parts:
            Vs.append(V)
            Fs.append(F + off)
            off += len(V)
        return np.concatenate(Vs, 0), np.concatenate(Fs, 0).astype(np.int64)


def _airfoil(n):
    """Closed symmetric NACA-00xx-like section (12 % thick), chord 0..1.

    Returns x (2n-1,) and signed half thickness; upper surface TE->LE, lower LE->TE.
    The trailing edge is slightly blunt so no triangle degenerates."""
    b = 0.5 * (1 - np.cos(np.linspace(0, np.pi, n)))  # 0..1 cosine spacing
    yt = 5 * 0.12 * (0.2969 * np.sqrt(b) - 0.1260 * b - 0.3516 * b**2 + 0.2843 * b**3
                     - 0.1015 * b**4)
    yt[-1] = max(yt[-1], 0.004)
    xu, yu = b[::-1], yt[::-1]          # TE -> LE (includes LE once)
    xl, yl = b[1:], -yt[1:]             # after LE -> TE
    return np.concatenate([xu, xl]), np.concatenate([yu, yl])


def normalize(V, target=1.0):
    """Scale so the longest bbox side is `target`, centre X/Y, put the bottom at z = 0."""
    lo, hi = V.min(0), V.max(0)
    s = target / float((hi - lo).max())
    c = np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, lo[2]])
    return (V - c) * s


def _u(rng, a, b):
    return float(rng.uniform(a, b))


# --------------------------------------------------------------------------------------
# Classes
# --------------------------------------------------------------------------------------


def _build_airplane(rng, K=28):
    b = Builder()
    L = 1.0
    R = _u(rng, 0.035, 0.06)
    military = rng.random() < 0.3
    nose_len = _u(rng, 0.08, 0.15)
    tail_len = _u(rng, 0.22, 0.3)
    up_sweep = _u(rng, 0.3, 0.7) * R
    end_r = 0.2
    if military:  # fighter: long pointed nose, straight tail ending in a nozzle
        R = _u(rng, 0.05, 0.065)
        nose_len = _u(rng, 0.2, 0.28)
        tail_len = _u(rng, 0.1, 0.15)
        up_sweep = 0.0
        end_r = 0.7
    xn = L / 2  # nose tip at +x
    prof = [(0.0, 0.0, 0.0)]
    for t in np.linspace(0.1, 1.0, 6):  # nose: ellipse-like
        r = R * (math.sqrt(1 - (1 - t) ** 2) if not military else 1 - (1 - t) ** 1.7)
        prof.append((t * nose_len, r, r, 0.0, -(1 - t) * 0.25 * R))
    prof.append((L - tail_len, R, R))
    for t in np.linspace(0.2, 1.0, 5):  # tail cone sweeping up
        r = R * (1 - (1 - end_r) * t)
        prof.append((L - tail_len + t * tail_len, r, r * (1 - 0.1 * t), 0.0, up_sweep * t))
    # axis -x from the nose, v = +z
    b.revolve([xn, 0, 0], [-1, 0, 0], prof, K + 4, "fuselage", up=[0, 0, 1])

    # main wings
    semi = _u(rng, 0.38, 0.55) * L
    c_root = _u(rng, 0.14, 0.22) * L
    taper = _u(rng, 0.22, 0.5)
    sweep = math.radians(_u(rng, 0.0, 38.0) if not military else _u(rng, 30, 50))
    dihedral = math.radians(_u(rng, 0.0, 6.0))
    high_wing = rng.random() < 0.25
    wz = 0.6 * R if high_wing else -0.45 * R
    wx = _u(rng, 0.0, 0.12) * L + c_root / 2  # leading edge x at root
    if military:  # low aspect ratio, highly swept, mid-mounted, placed aft
        semi = _u(rng, 0.24, 0.33) * L
        c_root = _u(rng, 0.3, 0.4) * L
        taper = _u(rng, 0.12, 0.3)
        wz = 0.0
        dihedral = math.radians(_u(rng, -3.0, 0.0))
        wx = _u(rng, -0.35, -0.28) * L + c_root
    def main_wing(sign):
        return b.wing([wx, 0.0, wz], [0, sign, 0], [0, 0, 1], semi, c_root, c_root * taper,
                      sweep_le=semi * math.tan(sweep), t_root=0.13, t_tip=0.10,
                      tip_offset=semi * math.tan(dihedral), n_af=13, sections=4, name="wing")
    main_wing(1)
    main_wing(-1)

    # tail
    xt = xn - L + 0.02 * L  # tail end x
    t_tail = rng.random() < 0.25 and not military
    v_h = _u(rng, 0.11, 0.17) * L
    v_cr = _u(rng, 0.12, 0.18) * L
    v_ct = v_cr * _u(rng, 0.35, 0.6)
    v_sweep = v_h * math.tan(math.radians(_u(rng, 25, 45)))
    v_le = xt + v_cr + 0.02 * L
    z_top = up_sweep * 0.6
    if military and rng.random() < 0.6:  # twin canted fins
        cant = math.radians(_u(rng, 10, 25))
        v_h *= 0.8
        for sgn in (1, -1):
            b.wing([v_le, sgn * 0.6 * R, 0.6 * R], [0, sgn * math.sin(cant), math.cos(cant)],
                   [0, math.cos(cant), -sgn * math.sin(cant)], v_h, v_cr, v_ct, sweep_le=v_sweep,
                   t_root=0.08, name="fin")
    else:
        b.wing([v_le, 0, z_top], [0, 0, 1], [0, 1, 0], v_h, v_cr, v_ct, sweep_le=v_sweep,
               t_root=0.10, name="fin")
    h_semi = _u(rng, 0.11, 0.18) * L
    h_cr = _u(rng, 0.08, 0.12) * L
    h_sweep = h_semi * math.tan(math.radians(_u(rng, 15, 38)))
    if t_tail:
        h_le = np.array([v_le - v_sweep, 0, z_top + v_h * 0.97])
        h_cr = min(h_cr, v_ct * 1.05)
    else:
        h_le = np.array([xt + h_cr + 0.03 * L, 0, up_sweep * 0.8])
    if military:
        h_le = np.array([xt + h_cr + 0.01 * L, 0, 0.0])
    for sgn in (1, -1):
        b.wing(h_le, [0, sgn, 0], [0, 0, 1], h_semi, h_cr, h_cr * 0.5, sweep_le=h_sweep,
               t_root=0.09, tip_offset=h_semi * 0.05, name="stabiliser")

    # engines
    n_eng = int(rng.choice([0, 2, 2, 4])) if not military else 0
    e_r = _u(rng, 0.35, 0.55) * R
    e_len = _u(rng, 0.10, 0.15) * L
    stations = {0: [], 2: [_u(rng, 0.28, 0.38)], 4: [_u(rng, 0.25, 0.32), _u(rng, 0.55, 0.65)]}[n_eng]
    for f in stations:
        for sgn in (1, -1):
            y = sgn * f * semi
            le_x = wx - f * semi * math.tan(sweep)
            zw = wz + f * semi * math.tan(dihedral)
            ez = zw - 1.4 * e_r
            ex = le_x + 0.35 * e_len
            b.revolve([ex, y, ez], [-1, 0, 0],
                      [(0, e_r * 0.9, e_r * 0.9), (0.15 * e_len, e_r, e_r), (0.7 * e_len, e_r, e_r),
                       (e_len, e_r * 0.6, e_r * 0.6)], K, "nacelle")
            b.box([le_x - 0.1 * e_len, y, zw - 0.6 * e_r], [0.45 * e_len, 0.15 * e_r, 1.3 * e_r],
                  "pylon")
    if n_eng == 0 and not military and rng.random() < 0.6:
        # two engines on the rear fuselage (asymmetric: none; symmetric pair)
        ex = xt + 0.2 * L + e_len
        for sgn in (1, -1):
            y = sgn * (R + 1.3 * e_r)
            b.revolve([ex, y, 0.3 * R + up_sweep * 0.3], [-1, 0, 0],
                      [(0, e_r * 0.9, e_r * 0.9), (0.15 * e_len, e_r, e_r), (0.7 * e_len, e_r, e_r),
                       (e_len, e_r * 0.6, e_r * 0.6)], K, "nacelle")
            b.oriented_box([ex - 0.5 * e_len, 0, 0.3 * R + up_sweep * 0.3], [ex - 0.5 * e_len, y, 0.3 * R + up_sweep * 0.3],
                           0.4 * e_len, 0.3 * e_r, up=[1, 0, 0], name="pylon")
    elif n_eng == 0 and not military:
        # propeller spinner on the nose
        b.revolve([xn - 0.01, 0, -0.05 * R], [1, 0, 0],
                  [(0, 0.35 * R, 0.35 * R), (0.05, 0.0, 0.0)], K, "spinner")
    if military:
        # canopy and twin intakes
        b.ellipsoid([xn - nose_len - 0.05 * L, 0, 0.75 * R], [0.45 * R, 0.45 * R, 0.09 * L],
                    axis=[1, 0, 0], K=K, rings=8, name="canopy")
        for sgn in (1, -1):
            b.box([xn - nose_len - 0.2 * L, sgn * 1.05 * R, -0.2 * R], [0.2 * L, 0.7 * R, 1.1 * R],
                  "intake", top_scale=(0.8, 1.0))
    else:
        b.ellipsoid([xn - 0.65 * nose_len, 0, 0.45 * R], [0.55 * R, 0.6 * R, 0.5 * nose_len],
                    axis=[1, 0, 0], K=K, rings=6, name="cockpit")
    # asymmetric details
    if rng.random() < 0.5:  # sensor pod under one wing
        sgn = rng.choice([-1, 1])
        f = _u(rng, 0.7, 0.85)
        px = wx - f * semi * math.tan(sweep) - 0.02
        b.revolve([px + 0.02, sgn * f * semi, wz + f * semi * math.tan(dihedral) - 0.35 * R],
                  [-1, 0, 0], [(0, 0, 0), (0.02, 0.2 * R, 0.2 * R), (0.08, 0.2 * R, 0.2 * R),
                               (0.1, 0, 0)], K // 2, "pod")
    if rng.random() < 0.6:  # dorsal antenna / blade off centre
        ax = _u(rng, -0.2, 0.2)
        b.box([ax, _u(rng, -0.3, 0.3) * R, 0.95 * R + 0.015], [0.02, 0.004, 0.04], "antenna",
              top_scale=(0.5, 1.0), top_shift=(-0.006, 0))
    if military and rng.random() < 0.6:  # refuelling probe on one side
        sgn = rng.choice([-1, 1])
        b.cylinder([xn - 0.25 * L, sgn * 0.7 * R, 0.4 * R], [xn - 0.05, sgn * 0.7 * R, 0.4 * R],
                   0.08 * R, K=10, name="probe")
    return b


def _build_rocket(rng, K=32):
    b = Builder()
    H = 1.0
    n_st = int(rng.integers(1, 4))
    R0 = _u(rng, 0.035, 0.065) * H
    radii = [R0]
    for _ in range(n_st - 1):
        radii.append(radii[-1] * _u(rng, 0.6, 1.0))
    nose_h = _u(rng, 0.08, 0.16) * H
    bell_h = _u(rng, 0.03, 0.05) * H
    body_h = H - nose_h - bell_h
    fr = rng.dirichlet(np.full(n_st, 3.0)) * 0.7 + 0.3 / n_st
    fr = fr / fr.sum()
    z = bell_h
    prof = []
    for i, r in enumerate(radii):
        h = fr[i] * body_h
        if i > 0 and abs(radii[i - 1] - r) > 1e-6:  # interstage frustum
            prof.append((z + 0.06 * h, r, r))
        else:
            prof.append((z, r, r))
        z += h
        prof.append((z, r, r))
    # nose: tangent ogive
    rt = radii[-1]
    rho = (rt * rt + nose_h * nose_h) / (2 * rt)
    for t in np.linspace(0.1, 0.95, 9):
        xx = nose_h * (1 - t)  # distance from the tip
        rr = math.sqrt(rho * rho - (nose_h - xx) ** 2) + rt - rho
        prof.append((z + t * nose_h, rr, rr))
    prof.append((H, 0.0, 0.0))
    b.revolve([0, 0, 0], [0, 0, 1], prof, K, "stages")
    # engine bell(s)
    b.cylinder([0, 0, bell_h + 0.002], [0, 0, 0], 0.45 * R0, 0.8 * R0, K, "bell")
    # fins
    n_fin = int(rng.choice([3, 4]))
    fin_span = _u(rng, 0.8, 1.8) * R0
    fin_cr = _u(rng, 0.08, 0.16) * H
    rot = _u(rng, 0, np.pi)
    for k in range(n_fin):
        a = rot + 2 * np.pi * k / n_fin
        d = np.array([np.cos(a), np.sin(a), 0.0])
        t = np.array([-np.sin(a), np.cos(a), 0.0])
        b.wing(np.array([0, 0, bell_h + fin_cr]) + 0.8 * R0 * d, d, t, fin_span + 0.2 * R0,
               fin_cr, fin_cr * _u(rng, 0.3, 0.6), sweep_le=fin_cr * _u(rng, 0.3, 0.7),
               chord_dir=[0, 0, -1], t_root=0.08, n_af=6, name="fin")
    # boosters
    if rng.random() < 0.45:
        nb = int(rng.choice([2, 3, 4]))
        br = R0 * _u(rng, 0.3, 0.5)
        bh = _u(rng, 0.3, 0.5) * H
        for k in range(nb):
            a = rot + np.pi / n_fin + 2 * np.pi * k / nb
            c = (R0 + br * 0.9) * np.array([np.cos(a), np.sin(a), 0])
            b.revolve(c + [0, 0, bell_h * 0.6], [0, 0, 1],
                      [(0, br * 0.8, br * 0.8), (0.02 * H, br, br), (bh, br, br),
                       (bh + 0.4 * br, 0.75 * br, 0.75 * br), (bh + 2.5 * br, 0, 0)],
                      K // 2 + 4, "booster")
            b.cylinder(c + [0, 0, bell_h * 0.6 + 0.001], c + [0, 0, 0], 0.5 * br, 0.75 * br,
                       K // 2, "booster_bell")
    # escape tower on top (asymmetric: sometimes)
    if rng.random() < 0.4:
        b.cylinder([0, 0, H - 0.01], [0, 0, H + 0.06], 0.08 * rt, 0.03 * rt, 8, "escape_tower")
    # asymmetric: cable tray along one side and a camera pod
    a = _u(rng, 0, 2 * np.pi)
    d = np.array([np.cos(a), np.sin(a), 0])
    z0, z1 = bell_h + 0.05, bell_h + fr[0] * body_h * _u(rng, 0.6, 0.95)
    b.oriented_box(d * R0 * 0.98 + [0, 0, z0], d * R0 * 0.98 + [0, 0, z1], 0.2 * R0, 0.15 * R0,
                   up=d, name="cable_tray")
    if rng.random() < 0.5:
        a2 = a + _u(rng, 1.0, 2.5)
        d2 = np.array([np.cos(a2), np.sin(a2), 0])
        b.ellipsoid(d2 * R0 + [0, 0, z1 * 0.8], [0.12 * R0, 0.12 * R0, 0.35 * R0], K=10, rings=6,
                    name="camera_pod")
    return b


def _build_tower(rng, K=40):
    kind = rng.choice(["lattice", "solid", "cooling", "clock", "water"],
                      p=[0.2, 0.25, 0.2, 0.2, 0.15])
    b = Builder()
    if kind == "cooling":
        H = 1.0
        rb = _u(rng, 0.33, 0.42)
        rw = rb * _u(rng, 0.55, 0.7)
        zw = _u(rng, 0.7, 0.8) * H
        rtop = rw * _u(rng, 1.05, 1.2)
        prof = []
        # hyperbola r(z) = rw * sqrt(1 + ((z - zw)/c)^2), fitted to the base radius
        c = zw / math.sqrt((rb / rw) ** 2 - 1)
        ctop = (H - zw) / math.sqrt(max((rtop / rw) ** 2 - 1, 1e-3))
        for zz in np.linspace(0, H, 16):
            cc = c if zz <= zw else ctop
            prof.append((zz, rw * math.sqrt(1 + ((zz - zw) / cc) ** 2), rw * math.sqrt(1 + ((zz - zw) / cc) ** 2)))
        b.revolve([0, 0, 0], [0, 0, 1], prof, K + 16, "shell")
        # support columns ring at the base
        for k in range(12):
            a = 2 * np.pi * k / 12
            d = np.array([np.cos(a), np.sin(a), 0])
            b.cylinder(d * rb * 1.01, d * rb * 1.01 + [0, 0, 0.04], 0.012, K=8, name="column")
        if rng.random() < 0.7:  # asymmetric: pump house next to it
            a = _u(rng, 0, 2 * np.pi)
            d = np.array([np.cos(a), np.sin(a), 0])
            w = _u(rng, 0.08, 0.15)
            b.box(d * (rb + w * 0.6) + [0, 0, w * 0.3], [w, w * 0.8, w * 0.6], "pump_house")
        return b
    if kind == "clock":
        H = 1.0
        w = _u(rng, 0.12, 0.2) * H
        d = w * _u(rng, 0.8, 1.0)
        shaft_h = _u(rng, 0.55, 0.7) * H
        b.box([0, 0, shaft_h / 2], [w, d, shaft_h], "shaft", top_scale=(0.95, 0.95))
        top_h = _u(rng, 0.12, 0.18) * H
        tw = w * _u(rng, 1.05, 1.25)
        b.box([0, 0, shaft_h + top_h / 2], [tw, tw * d / w, top_h], "clock_room")
        # cornice
        b.box([0, 0, shaft_h + top_h + 0.01], [tw * 1.1, tw * d / w * 1.1, 0.02], "cornice")
        roof_h = H - shaft_h - top_h - 0.02
        r2 = math.sqrt(2.0) * 0.5 * 1.02
        b.revolve([0, 0, shaft_h + top_h + 0.02], [0, 0, 1],
                  [(0, tw * r2, tw * d / w * r2), (roof_h, 0, 0)], 4, "roof", phase=np.pi / 4)
        # corner pinnacles and belfry louvres
        for sx in (-1, 1):
            for sy in (-1, 1):
                c = np.array([sx * tw / 2, sy * tw * d / w / 2, shaft_h + top_h + 0.02])
                b.revolve(c, [0, 0, 1], [(0, 0.012, 0.012), (0.03, 0.012, 0.012), (0.08, 0, 0)], 8,
                          "pinnacle")
        n_win = int(rng.integers(2, 5))
        for k in range(n_win):
            zz = shaft_h * (0.25 + 0.65 * (k + 0.5) / n_win)
            for sx, sy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                half = (w if sx else d) / 2 * (1 - 0.05 * zz / shaft_h)
                c = np.array([sx * half, sy * half, zz])
                size = [0.006 if sx else 0.25 * w, 0.006 if sy else 0.25 * d, 0.06]
                b.box(c, size, "window")
        # clock faces on the four sides
        for sx, sy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            half = tw / 2 if sx else tw * d / w / 2
            c = np.array([sx * half, sy * half, shaft_h + top_h / 2])
            n = np.array([sx, sy, 0.0])
            b.cylinder(c - 0.002 * n, c + 0.01 * n, 0.32 * top_h, K=24, name="clock_face")
        # asymmetric: an annex / nave on one side
        if rng.random() < 0.8:
            aw = _u(rng, 0.2, 0.35)
            ah = _u(rng, 0.15, 0.3)
            side = rng.choice([-1, 1])
            b.box([side * (w / 2 + aw / 2 - 0.01), 0, ah / 2], [aw, d * _u(rng, 0.8, 1.3), ah], "annex")
            b.box([side * (w / 2 + aw / 2 - 0.01), 0, ah + 0.03], [aw, d * 0.9, 0.06], "annex_roof",
                  top_scale=(1.0, 0.1))
        return b
    if kind == "water":
        H = 1.0
        tank_r = _u(rng, 0.15, 0.22)
        tank_h = _u(rng, 0.18, 0.28)
        leg_h = H - tank_h - 0.08
        n_leg = int(rng.choice([4, 6, 8]))
        spread = tank_r * _u(rng, 1.0, 1.3)
        tops = []
        for k in range(n_leg):
            a = 2 * np.pi * k / n_leg
            p0 = np.array([np.cos(a), np.sin(a), 0]) * spread
            p1 = np.array([np.cos(a), np.sin(a), 0]) * tank_r * 0.85 + [0, 0, leg_h + 0.02]
            b.cylinder(p0, p1, 0.012, K=12, name="leg")
            tops.append((p0, p1))
        for k in range(n_leg):  # bracing rings
            for f in (0.35, 0.7):
                p0 = tops[k][0] + f * (tops[k][1] - tops[k][0])
                q = tops[(k + 1) % n_leg]
                p1 = q[0] + f * (q[1] - q[0])
                b.oriented_box(p0, p1, 0.008, 0.008, name="brace")
        b.cylinder([0, 0, 0], [0, 0, leg_h + 0.03], 0.025, K=20, name="riser")
        zt = leg_h
        b.revolve([0, 0, zt], [0, 0, 1],
                  [(0, 0, 0), (0.02, tank_r * 0.6, tank_r * 0.6), (0.05, tank_r, tank_r),
                   (tank_h, tank_r, tank_r), (tank_h + 0.05, tank_r * 0.45, tank_r * 0.45),
                   (tank_h + 0.08, 0, 0)], 2 * K, "tank")
        if rng.random() < 0.7:  # asymmetric ladder
            a = _u(rng, 0, 2 * np.pi)
            d = np.array([np.cos(a), np.sin(a), 0])
            b.oriented_box(d * spread * 0.95, d * tank_r * 1.02 + [0, 0, zt + tank_h], 0.02, 0.006,
                           up=d, name="ladder")
        return b
    # lattice or solid tapered shaft
    H = 1.0
    shaft_h = _u(rng, 0.6, 0.85) * H
    rb = _u(rng, 0.05, 0.12)
    rt = rb * _u(rng, 0.3, 0.7)
    if kind == "lattice":
        rb *= 1.6
        n_leg = int(rng.choice([3, 4]))
        legs = []
        for k in range(n_leg):
            a = 2 * np.pi * k / n_leg + np.pi / 4
            d = np.array([np.cos(a), np.sin(a), 0])
            p0, p1 = d * rb, d * rt + [0, 0, shaft_h]
            b.cylinder(p0, p1, 0.01, 0.007, K=12, name="leg")
            legs.append((p0, p1))
        n_lv = int(rng.integers(5, 9))
        for i in range(n_lv):
            f0, f1 = i / n_lv, (i + 1) / n_lv
            for k in range(n_leg):
                A, B = legs[k], legs[(k + 1) % n_leg]
                a0 = A[0] + f0 * (A[1] - A[0])
                b0 = B[0] + f0 * (B[1] - B[0])
                b1 = B[0] + f1 * (B[1] - B[0])
                b.oriented_box(a0, b0, 0.006, 0.006, name="girt")
                b.oriented_box(a0, b1, 0.004, 0.004, name="diagonal")
    else:
        prof = [(0, rb, rb), (shaft_h, rt, rt)]
        b.revolve([0, 0, 0], [0, 0, 1], prof, K, "shaft")
    # platforms / pods
    n_pl = int(rng.integers(1, 4))
    zs = sorted(rng.uniform(0.35, 0.95, n_pl) * shaft_h)
    zs[-1] = shaft_h
    for zz in zs:
        r = rb + (rt - rb) * zz / shaft_h
        pr = r * _u(rng, 1.4, 2.5) + 0.03
        ph = _u(rng, 0.015, 0.05)
        b.revolve([0, 0, zz - ph], [0, 0, 1], [(0, pr * 0.8, pr * 0.8), (ph * 0.5, pr, pr),
                                                (ph, pr, pr)], K, "platform")
    top = shaft_h
    # pod / dome
    pr = rt * _u(rng, 1.8, 3.0) + 0.04
    pod_h = _u(rng, 0.05, 0.12)
    b.revolve([0, 0, top], [0, 0, 1], [(0, 0, 0), (0.001, pr * 0.7, pr * 0.7),
                                       (pod_h * 0.5, pr, pr), (pod_h, pr * 0.9, pr * 0.9),
                                       (pod_h + 0.02, 0, 0)], K, "pod")
    top += pod_h + 0.015
    if rng.random() < 0.7:
        ah = (H - top)
        b.cylinder([0, 0, top - 0.01], [0, 0, top + ah], 0.012, 0.004, K=8, name="antenna")
    # asymmetric: dishes / elevator shaft on one side
    for _ in range(int(rng.integers(1, 3))):
        a = _u(rng, 0, 2 * np.pi)
        d = np.array([np.cos(a), np.sin(a), 0])
        zz = _u(rng, 0.4, 0.9) * shaft_h
        r = rb + (rt - rb) * zz / shaft_h
        dr = _u(rng, 0.02, 0.04)
        b.cylinder(d * r * 0.9 + [0, 0, zz], d * (r + 0.02) + [0, 0, zz], dr, dr * 0.3, K=12,
                   name="dish")
    if kind == "solid" and rng.random() < 0.5:
        a = _u(rng, 0, 2 * np.pi)
        d = np.array([np.cos(a), np.sin(a), 0])
        b.oriented_box(d * rb * 0.95, d * rt * 0.95 + [0, 0, shaft_h * 0.95], 0.03, 0.03, up=d,
                       name="elevator_shaft")
    return b


def _car_section(w, h, roof_h, n_arc=11, chamfer=0.08):
    """Cross-section of a rail car in (y, z): flat floor, vertical sides, arched roof.
    Counter-clockwise about +x (y right ... z up)."""
    c = chamfer * w
    pts = [(-w / 2 + c, 0.0), (w / 2 - c, 0.0), (w / 2, c)]
    pts.append((w / 2, h - roof_h))
    for t in np.linspace(0, np.pi, n_arc + 2)[1:-1]:
        pts.append((w / 2 * math.cos(t), h - roof_h + roof_h * math.sin(t)))
    pts.append((-w / 2, h - roof_h))
    pts.append((-w / 2, c))
    return np.array(pts)


def _build_train(rng, K=28):
    b = Builder()
    n_cars = int(rng.integers(1, 5))
    lens = rng.uniform(0.8, 1.2, n_cars)
    lens[0] *= _u(rng, 0.9, 1.15)
    gap = _u(rng, 0.015, 0.03)
    total = lens.sum() + gap * (n_cars - 1)
    lens = lens / total  # total length 1
    gap = gap / total
    W = float(np.mean(lens)) * _u(rng, 0.13, 0.17)  # car width ~3 m for ~20 m cars
    Hc = W * _u(rng, 1.15, 1.35)
    roof_h = W * _u(rng, 0.12, 0.25)
    wr = _u(rng, 0.10, 0.14) * Hc  # wheel radius
    floor = 2.0 * wr
    sec = _car_section(W, Hc, roof_h)
    streamlined = rng.random() < 0.5
    x = 0.5  # front of the train at +x
    for i in range(n_cars):
        Lc = lens[i]
        x0, x1 = x - Lc, x
        def ring(xx, sy=1.0, sz=1.0, dz=0.0):
            return np.stack([np.full(len(sec), xx), sec[:, 0] * sy, floor + sec[:, 1] * sz + dz], 1)
        if i == 0:
            # locomotive: nose at the front
            if streamlined:
                nl = _u(rng, 0.25, 0.4) * Lc
                rings = [ring(x0)]
                for t in np.linspace(0, 1, 7)[:-1]:
                    s = 1 - t ** 2.2
                    rings.append(ring(x1 - nl + t * nl, 0.25 + 0.75 * math.sqrt(s), 0.2 + 0.8 * s ** 0.7))
                rings.append(ring(x1, 0.22, 0.18))
                b.loft(rings, name="loco_body")
            else:
                nl = _u(rng, 0.08, 0.14) * Lc
                rings = [ring(x0), ring(x1 - nl), ring(x1 - nl * 0.3, 0.98, 0.85), ring(x1, 0.95, 0.75)]
                b.loft(rings, name="loco_body")
                # cab windscreen block
                b.box([x1 - nl - 0.02 * Lc, 0, floor + Hc + 0.02 * Hc], [0.12 * Lc, W * 0.8, 0.1 * Hc],
                      "cab_roof_unit", top_scale=(0.7, 0.9))
            if rng.random() < 0.6:  # pantograph (asymmetric: only one, off centre along x)
                px = x0 + Lc * _u(rng, 0.2, 0.5)
                top = floor + Hc
                b.box([px, 0, top + 0.01 * Hc], [0.08 * Lc, W * 0.5, 0.02 * Hc], "panto_base")
                b.oriented_box([px - 0.03 * Lc, 0, top + 0.02 * Hc], [px + 0.03 * Lc, 0, top + 0.25 * Hc],
                               0.004, W * 0.05, up=[0, 1, 0], name="panto_arm")
                b.box([px + 0.03 * Lc, 0, top + 0.26 * Hc], [0.015, W * 0.7, 0.01 * Hc], "panto_head")
        elif i == n_cars - 1 and streamlined and n_cars > 1:
            nl = _u(rng, 0.2, 0.3) * Lc
            rings = [ring(x0, 0.22, 0.18)]
            for t in np.linspace(0, 1, 7)[1:]:
                s = 1 - (1 - t) ** 2.2
                rings.append(ring(x0 + t * nl, 0.25 + 0.75 * math.sqrt(s), 0.2 + 0.8 * s ** 0.7))
            rings.append(ring(x1))
            b.loft(rings, name="tail_car_body")
        else:
            b.loft([ring(x0), ring(x1)], name="car_body")
            if rng.random() < 0.5:  # roof unit off centre (asymmetric)
                ux = x0 + Lc * _u(rng, 0.15, 0.85)
                b.box([ux, _u(rng, -0.15, 0.15) * W, floor + Hc + 0.02 * Hc],
                      [_u(rng, 0.08, 0.2) * Lc, 0.5 * W, 0.06 * Hc], "roof_unit", top_scale=(0.9, 0.9))
        # bogies with wheels
        for bx in (x0 + 0.17 * Lc, x1 - 0.17 * Lc):
            b.box([bx, 0, wr * 1.3], [0.16 * Lc + 2 * wr, 0.8 * W, 0.6 * wr], "bogie")
            for ax in (bx - 0.045 * Lc - 0.5 * wr, bx + 0.045 * Lc + 0.5 * wr):
                for sgn in (1, -1):
                    y0 = sgn * 0.38 * W
                    b.cylinder([ax, y0, wr], [ax, y0 + sgn * 0.08 * W, wr], wr, K=K, name="wheel")
        # coupler / gangway
        if i < n_cars - 1:
            b.box([x0 - gap / 2, 0, floor + 0.45 * Hc], [gap + 0.01, 0.6 * W, 0.8 * Hc], "gangway")
        x = x0 - gap
    # rails under the train (asymmetric: a short bit of track, optional)
    if rng.random() < 0.0:
        pass
    return b


def _hull_section(B, D, deadrise, bilge=0.25, n=5):
    """Hull cross-section in (y, z), z = 0 keel, z = D deck.  Convex."""
    pts = [(0.0, 0.0)]
    # starboard side: keel -> bilge -> deck (y > 0)
    for t in np.linspace(0, 1, n)[1:]:
        y = B / 2 * math.sin(t * math.pi / 2) ** (1 - bilge)
        z = deadrise * y / (B / 2) + (D - deadrise) * (1 - math.cos(t * math.pi / 2)) ** 1.5
        pts.append((y, z))
    pts.append((B / 2 * 1.02, D))
    pts = pts + [(-y, z) for y, z in pts[1:][::-1]]
    return np.array(pts)


def _build_watercraft(rng, K=20):
    b = Builder()
    kind = rng.choice(["cargo", "tanker", "warship", "passenger"], p=[0.35, 0.2, 0.25, 0.2])
    L = 1.0
    B = _u(rng, 0.12, 0.18) * L
    D = B * _u(rng, 0.45, 0.7)
    sec = _hull_section(B, D, deadrise=0.05 * D, n=9)
    x_st, x_bow = -L / 2, L / 2
    bow_len = _u(rng, 0.18, 0.3) * L
    stern_len = _u(rng, 0.08, 0.15) * L
    sheer = _u(rng, 0.0, 0.25) * D
    rings = []
    rake = _u(rng, 0.03, 0.08) * L  # stem rake: the bow top leans forward

    def ring(xx, sy, lift, raise_deck=0.0, rk=0.0):
        z = sec[:, 1]
        zz = lift + (z * (D + raise_deck - lift) / D)
        return np.stack([xx - rk * (1 - zz / (D + raise_deck)), sec[:, 0] * sy, zz], 1)
    # stern (transom): hull bottom lifted, width kept
    rings.append(ring(x_st, 0.85, 0.5 * D))
    for t in np.linspace(0, 1, 4)[1:]:
        rings.append(ring(x_st + t * stern_len, 0.85 + 0.15 * t, 0.5 * D * (1 - t) ** 2))
    for xx in np.linspace(x_st + stern_len, x_bow - bow_len, 8)[1:]:
        rings.append(ring(xx, 1.0, 0.0))
    for t in np.linspace(0, 1, 11)[1:]:
        s = max(1 - t ** 1.8, 0.02)
        rings.append(ring(x_bow - bow_len * (1 - t), s ** 0.8, 0.55 * D * t ** 2.5,
                          raise_deck=sheer * t ** 2, rk=rake * t ** 1.5))
    b.loft(rings, name="hull")
    deck = D
    # superstructure
    def block(xc, lx, wy, hz, z0, name="superstructure", taper=0.95):
        b.box([xc, 0, z0 + hz / 2], [lx, wy, hz], name, top_scale=(taper, taper))
        return z0 + hz
    if kind in ("cargo", "tanker"):
        bx = x_st + stern_len + _u(rng, 0.02, 0.08)
        z = deck
        lx = _u(rng, 0.07, 0.12)
        for lvl in range(int(rng.integers(4, 7))):
            z = block(bx, lx, B * (0.9 - 0.05 * lvl), 0.05 * B + 0.014, z, "deckhouse")
        b.box([bx + 0.01, 0, z + 0.005], [lx * 0.7, B * 1.05, 0.01], "bridge_wings")
        # funnel
        fx = bx - lx * 0.4
        b.revolve([fx, 0, z - 0.02], [0, 0, 1], [(0, 0.025, 0.018), (0.08 * B + 0.05, 0.022, 0.016)],
                  K, "funnel")
        if kind == "cargo":
            # container stacks: random heights per bay (asymmetric)
            x0 = bx + lx / 2 + 0.03
            x1 = x_bow - bow_len * 0.6
            nb = int((x1 - x0) / 0.06)
            cw = B * 0.85
            for i in range(max(nb, 1)):
                cx = x0 + (i + 0.5) * (x1 - x0) / max(nb, 1)
                nrow = int(rng.integers(2, 5))
                for j in range(nrow):
                    hh = int(rng.integers(0, 5))
                    if hh == 0:
                        continue
                    cy = -cw / 2 + (j + 0.5) * cw / nrow
                    b.box([cx, cy, deck + hh * 0.009], [0.052, cw / nrow * 0.95, hh * 0.018],
                          "containers")
            # cranes (asymmetric: on one side)
            if rng.random() < 0.5:
                for cx in rng.uniform(x0, x1, int(rng.integers(1, 3))):
                    sgn = rng.choice([-1, 1])
                    b.cylinder([cx, sgn * B * 0.45, deck], [cx, sgn * B * 0.45, deck + 0.12], 0.008,
                               K=8, name="crane_post")
                    b.oriented_box([cx, sgn * B * 0.45, deck + 0.1], [cx + 0.08, sgn * B * 0.1, deck + 0.15],
                                   0.006, 0.006, name="crane_jib")
        else:
            # tanker: pipe rack along deck and a forward mast
            b.box([0.05, 0, deck + 0.01], [0.6 * L, 0.05 * B, 0.02], "pipe_rack")
            for i in range(int(rng.integers(3, 7))):  # vents scattered (asymmetric)
                vx, vy = _u(rng, -0.2, 0.3), _u(rng, -0.35, 0.35) * B
                b.cylinder([vx, vy, deck - 0.002], [vx, vy, deck + 0.02], 0.006, K=8, name="vent")
            b.cylinder([x_bow - bow_len * 0.8, 0, deck], [x_bow - bow_len * 0.8, 0, deck + 0.12], 0.005,
                       K=8, name="fore_mast")
    elif kind == "warship":
        xc = _u(rng, -0.05, 0.08)
        z = deck
        z = block(xc, 0.22, B * 0.7, 0.05, z, "superstructure", taper=0.9)
        z2 = block(xc + 0.05, 0.09, B * 0.5, 0.045, z, "bridge", taper=0.8)
        b.revolve([xc + 0.03, 0, z2 - 0.005], [0, 0, 1],
                  [(0, 0.01, 0.01), (0.15, 0.004, 0.004), (0.16, 0, 0)], 10, "mast")
        b.oriented_box([xc + 0.03, -0.04, z2 + 0.1], [xc + 0.03, 0.04, z2 + 0.1], 0.006, 0.004,
                       name="yard")
        b.revolve([xc - 0.06, 0, z - 0.01], [0, 0, 1], [(0, 0.03, 0.02), (0.07, 0.025, 0.017)], K,
                  "funnel")
        # gun turret forward, and aft (asymmetric: radar dome / helicopter hangar)
        gx = x_bow - bow_len - 0.02
        b.revolve([gx, 0, deck], [0, 0, 1], [(0, 0.03, 0.03), (0.02, 0.026, 0.026), (0.03, 0, 0)], K,
                  "turret")
        b.cylinder([gx + 0.01, 0, deck + 0.018], [gx + 0.09, 0, deck + 0.022], 0.004, 0.003, K=8,
                   name="gun")
        if rng.random() < 0.5:
            b.box([x_st + stern_len + 0.1, 0, deck + 0.025], [0.1, B * 0.6, 0.05], "hangar")
        b.ellipsoid([xc + _u(rng, -0.08, 0.08), rng.choice([-1, 1]) * B * 0.2, z + 0.015],
                    [0.015, 0.015, 0.015], K=12, rings=6, name="radome")
    else:  # passenger
        z = deck
        n_lv = int(rng.integers(3, 7))
        xc = _u(rng, -0.05, 0.05)
        lx = 0.65 * L
        for lvl in range(n_lv):
            lx *= _u(rng, 0.85, 0.97)
            z = block(xc - 0.01 * lvl, lx, B * 0.92, 0.035, z, "deck_level", taper=0.98)
        for fx in ([xc - lx * 0.3] if rng.random() < 0.6 else [xc - lx * 0.35, xc - lx * 0.1]):
            b.revolve([fx, 0, z - 0.01], [0, 0, 1], [(0, 0.03, 0.02), (0.07, 0.028, 0.018)], K, "funnel")
        # lifeboats along the sides (asymmetric counts)
        for sgn in (1, -1):
            for i in range(int(rng.integers(3, 7))):
                lb_x = xc - lx / 2 + (i + 0.5) * lx / 6
                b.ellipsoid([lb_x, sgn * B * 0.5, deck + 0.05], [0.012, 0.03, 0.008],
                            axis=[1, 0, 0], K=10, rings=6, name="lifeboat")
    return b


_MAKERS = {
    "airplane": _build_airplane,
    "rocket": _build_rocket,
    "tower": _build_tower,
    "train": _build_train,
    "watercraft": _build_watercraft,
}


def _finish(builder):
    V, F = builder.mesh()
    return normalize(V), F


def make_airplane(rng):
    """Airliner / fighter / light aircraft: fuselage, nose, swept tapered wings, tail
    (optionally T-tail), 0/2/4 engines.  Returns (V, F)."""
    return _finish(_build_airplane(rng))


def make_rocket(rng):
    """Launcher: 1-3 stages, ogive nose, 3-4 fins, optional boosters.  Returns (V, F)."""
    return _finish(_build_rocket(rng))


def make_tower(rng):
    """Lattice / solid TV tower, cooling tower, clock tower or water tower.  Returns (V, F)."""
    return _finish(_build_tower(rng))


def make_train(rng):
    """1-4 rail cars with locomotive nose, wheels, bogies.  Returns (V, F)."""
    return _finish(_build_train(rng))


def make_watercraft(rng):
    """Cargo ship / tanker / warship / passenger ship.  Returns (V, F)."""
    return _finish(_build_watercraft(rng))


def make_object(cls, rng, return_parts=False):
    """Generate one object of class `cls` with numpy Generator `rng`.

    Returns (V, F) float Nx3 / int Mx3; with return_parts=True also a per-face part name list."""
    if cls not in _MAKERS:
        raise ValueError("unknown class %r (choose from %s)" % (cls, ", ".join(CLASSES)))
    bld = _MAKERS[cls](rng)
    V, F = _finish(bld)
    if return_parts:
        names = []
        for Vp, Fp, n in bld.parts:
            names.extend([n] * len(Fp))
        return V, F, names
    return V, F


# --------------------------------------------------------------------------------------
# Validation
# --------------------------------------------------------------------------------------


def connected_components(n_vertices, F):
    """Label per face: connected components through shared vertices."""
    parent = np.arange(n_vertices)

    def find(a):
        root = a
        while parent[root] != root:
            root = parent[root]
        while parent[a] != root:
            parent[a], a = root, parent[a]
        return root

    for f in F:
        r0 = find(f[0])
        for v in f[1:]:
            r = find(v)
            if r != r0:
                parent[r] = r0
    roots = np.array([find(v) for v in range(n_vertices)])
    _, lab = np.unique(roots[F[:, 0]], return_inverse=True)
    return lab


def check_mesh(V, F, area_eps=1e-12):
    """Validate a mesh made of disjoint closed parts.  Returns a list of error strings
    (empty when valid): indices in range, no repeated index in a face, no (near) zero
    area face, every part (connected component) is closed and consistently oriented
    (each directed edge once, its reverse once) and has positive signed volume."""
    errors = []
    V = np.asarray(V, float)
    F = np.asarray(F, np.int64)
    if F.ndim != 2 or F.shape[1] != 3 or len(F) == 0:
        return ["faces must be a non-empty Mx3 array"]
    if F.min() < 0 or F.max() >= len(V):
        return ["face index out of range"]
    if not np.all(np.isfinite(V)):
        errors.append("non-finite vertex")
    rep = (F[:, 0] == F[:, 1]) | (F[:, 1] == F[:, 2]) | (F[:, 0] == F[:, 2])
    if rep.any():
        errors.append("%d faces with a repeated vertex index" % int(rep.sum()))
    area = 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)
    scale = float((V.max(0) - V.min(0)).max()) or 1.0
    small = area <= area_eps * scale * scale
    if small.any():
        errors.append("%d zero-area faces (min area %.3g)" % (int(small.sum()), float(area.min())))
    lab = connected_components(len(V), F)
    for c in range(lab.max() + 1):
        Fc = F[lab == c]
        e = np.concatenate([Fc[:, [0, 1]], Fc[:, [1, 2]], Fc[:, [2, 0]]], 0)
        key = e[:, 0] * len(V) + e[:, 1]
        uniq, cnt = np.unique(key, return_counts=True)
        if (cnt != 1).any():
            errors.append("part %d: %d directed edges used more than once (non-manifold or "
                          "inconsistent orientation)" % (c, int((cnt != 1).sum())))
        rev = e[:, 1] * len(V) + e[:, 0]
        missing = ~np.isin(rev, uniq)
        if missing.any():
            errors.append("part %d: open, %d boundary edges" % (c, int(missing.sum())))
        vol = signed_volume(V, Fc)
        if not vol > 0:
            errors.append("part %d: signed volume %.3g <= 0 (inward oriented)" % (c, vol))
    return errors


# --------------------------------------------------------------------------------------
# IO
# --------------------------------------------------------------------------------------


def write_obj(path, V, F, comments=()):
    with open(path, "w") as f:
        for c in comments:
            f.write("# %s\n" % c)
        np.savetxt(f, np.asarray(V), fmt="v %.6f %.6f %.6f")
        np.savetxt(f, np.asarray(F) + 1, fmt="f %d %d %d")


def read_obj(path):
    """Minimal OBJ reader (v / f lines; polygons fan-triangulated)."""
    V, F = [], []
    with open(path) as f:
        for line in f:
            p = line.split()
            if not p:
                continue
            if p[0] == "v":
                V.append([float(x) for x in p[1:4]])
            elif p[0] == "f":
                idx = [int(t.split("/")[0]) for t in p[1:]]
                idx = [i - 1 if i > 0 else len(V) + i for i in idx]
                for k in range(1, len(idx) - 1):
                    F.append([idx[0], idx[k], idx[k + 1]])
    return np.array(V, float).reshape(-1, 3), np.array(F, np.int64).reshape(-1, 3)


def write_ply(path, V, F, comments=()):
    V, F = np.asarray(V), np.asarray(F)
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\n")
        for c in comments:
            f.write("comment %s\n" % c)
        f.write("element vertex %d\nproperty float x\nproperty float y\nproperty float z\n" % len(V))
        f.write("element face %d\nproperty list uchar int vertex_indices\nend_header\n" % len(F))
        np.savetxt(f, V, fmt="%.6f %.6f %.6f")
        np.savetxt(f, F, fmt="3 %d %d %d")


def _yaml_str(s):
    return '"' + str(s).replace("\\", "\\\\").replace('"', '\\"') + '"'


def generate(out, per_class, seed, classes=CLASSES, fmt="obj", check=False, verbose=True):
    """Write per_class objects of each class to `out` plus manifest.yaml.  Each object uses
    its own Generator seeded from (seed, class index, object index), so one object does not
    depend on which other classes were requested.  Returns (entries, n_failed)."""
    os.makedirs(out, exist_ok=True)
    entries, failed = [], 0
    for cls in classes:
        ci = CLASSES.index(cls)
        for i in range(per_class):
            rng = np.random.default_rng([seed, ci, i])
            V, F = make_object(cls, rng)
            name = "%s_%03d.%s" % (cls, i, fmt)
            cmt = ["generated by generate_objects.py --classes %s --seed %d --per-class %d --format %s "
                   "-> %s (class %s, index %d)" % (cls, seed, i + 1, fmt, name, cls, i),
                   "units: metres (normalised, longest side 1), Z up, X forward",
                   "licence: " + LICENCE]
            (write_obj if fmt == "obj" else write_ply)(os.path.join(out, name), V, F, cmt)
            status = ""
            if check:
                errs = check_mesh(V, F)
                status = "OK" if not errs else "FAIL: " + "; ".join(errs[:3])
                failed += bool(errs)
            ext = V.max(0) - V.min(0)
            if verbose:
                print("%-22s %6d triangles  extent %.3f x %.3f x %.3f  %s" %
                      (name, len(F), ext[0], ext[1], ext[2], status))
            entries.append(dict(file=name, cls=cls, seed=seed, index=i, triangles=len(F)))
    with open(os.path.join(out, "manifest.yaml"), "w") as f:
        f.write("# generated by generate_objects.py --per-class %d --seed %d --classes %s --format %s\n"
                % (per_class, seed, ",".join(classes), fmt))
        f.write("objects:\n")
        for e in entries:
            f.write("  - file: %s\n    class: %s\n    up_axis: z\n    units: metres\n"
                    "    licence: %s\n    seed: %d\n    index: %d\n    triangles: %d\n"
                    % (_yaml_str(e["file"]), e["cls"], _yaml_str(LICENCE), e["seed"], e["index"],
                       e["triangles"]))
    return entries, failed


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", required=True, help="output directory")
    ap.add_argument("--per-class", type=int, default=5)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--classes", default=",".join(CLASSES),
                    help="comma separated subset of: " + ",".join(CLASSES))
    ap.add_argument("--format", choices=["obj", "ply"], default="obj")
    ap.add_argument("--check", action="store_true",
                    help="validate every mesh (closed, outward, non-degenerate parts); exit 1 on failure")
    a = ap.parse_args(argv)
    classes = [c.strip() for c in a.classes.split(",") if c.strip()]
    bad = [c for c in classes if c not in CLASSES]
    if bad:
        ap.error("unknown class(es) %s; choose from %s" % (",".join(bad), ",".join(CLASSES)))
    _, failed = generate(a.out, a.per_class, a.seed, classes, a.format, a.check)
    if failed:
        print("%d mesh(es) failed the check" % failed, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
