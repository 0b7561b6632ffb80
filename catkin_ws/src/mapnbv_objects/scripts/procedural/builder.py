"""Part builder: closed, outward-oriented triangle parts (tubes, surfaces of revolution,
spheroids, boxes, wings, ...) that are concatenated into one mesh without booleans, and the
normalisation shared by all classes."""

import numpy as np

from . import surfaces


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

    def boxes(self, p0, p1, width, height, up=(0, 0, 1), name="box"):
        """Many oriented boxes (like oriented_box, 12 triangles each) in one vectorised
        call, for windows, merlons, ribs and other repeated relief; added as one entry of
        `parts` although every box is its own closed component."""
        p0 = np.atleast_2d(np.asarray(p0, float))
        p1 = np.atleast_2d(np.asarray(p1, float))
        n = len(p0)
        if n == 0:
            return None
        hw = np.broadcast_to(np.asarray(width, float), (n,))[:, None] / 2
        hh = np.broadcast_to(np.asarray(height, float), (n,))[:, None] / 2
        w = p1 - p0
        w /= np.linalg.norm(w, axis=1)[:, None]
        upv = np.broadcast_to(np.asarray(up, float), (n, 3)).copy()
        par = np.abs((upv / np.linalg.norm(upv, axis=1)[:, None] * w).sum(1)) > 0.95
        upv[par] = np.where(np.abs(w[par, :1]) < 0.9, [1.0, 0.0, 0.0], [0.0, 1.0, 0.0])
        v = upv - (upv * w).sum(1)[:, None] * w
        v /= np.linalg.norm(v, axis=1)[:, None]
        u = np.cross(v, w)  # (u, v, w) right handed: rings below are CCW about w
        corners = []
        for p in (p0, p1):
            for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                corners.append(p + su * hw * u + sv * hh * v)
        V = np.stack(corners, 1).reshape(-1, 3)
        F = np.array([[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4],
                      [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7]])
        F = (F[None] + 8 * np.arange(n)[:, None, None]).reshape(-1, 3)
        return self.add(V, F, name)

    # -- closed surfaces from procedural.surfaces ----------------------------------------
    def place(self, V, F, center=(0.0, 0.0, 0.0), scale=1.0, rotation=None, name="part"):
        """Add a local-frame surface scaled (scalar or per axis), rotated, then moved."""
        V = np.asarray(V, float) * np.asarray(scale, float)
        if rotation is not None:
            V = surfaces.rotate(V, rotation)
        return self.add(V + np.asarray(center, float), F, name)

    def blob(self, center, radii, rng, subdiv=3, rotation=None, name="blob", deform=None,
             **field_args):
        """Displaced icosphere (star-shaped, so closed and self-intersection free) with
        semi-axes `radii`; field_args go to surfaces.radial_field (amp, order, bumps...),
        deform to surfaces.deform (taper, twist, bend along local z)."""
        V, F = surfaces.blob(rng, subdiv, **field_args)
        V = V * np.asarray(radii, float)
        if deform:
            V = surfaces.deform(V, **deform)
        return self.place(V, F, center, 1.0, rotation, name)

    def superquadric(self, center, radii, e1, e2, subdiv=3, rotation=None, name="superquadric"):
        V, F = surfaces.superquadric(e1, e2, subdiv)
        return self.place(V, F, center, radii, rotation, name)

    def rounded_box(self, center, size, radius, n_flat=(3, 3, 3), n_band=3, rotation=None,
                    name="rounded_box"):
        V, F = surfaces.rounded_box(size, radius, n_flat, n_band)
        return self.place(V, F, center, 1.0, rotation, name)

    def prism(self, polygon, z0, z1, top=None, name="prism"):
        """Vertical prism over a simple (possibly non-convex) polygon in x/y, e.g. L / U
        building footprints; `top` gives a different top polygon (tapered walls)."""
        poly = surfaces.clean_polygon(polygon)
        if top is not None:
            top = np.asarray(top, float)
            if surfaces.polygon_area(np.asarray(polygon, float)) < 0:
                top = top[::-1]
            if len(top) != len(poly):
                raise ValueError("top polygon must match the cleaned bottom polygon")
        V, F = surfaces.prism(poly, z0, z1, top)
        return self.add(V, F, name)

    def tube(self, path, radii, K=12, name="tube", smooth=0):
        """Capped tube along a polyline (limbs, pipes, handles, rails); smooth > 0 first
        runs a Catmull-Rom spline with that many samples per segment through the points.
        Radii are shrunk where the tube would otherwise fold or touch itself."""
        path = np.asarray(path, float)
        radii = np.asarray(radii, float)
        if smooth:
            s = np.linspace(0, 1, len(path))
            path = surfaces.smooth_path(path, smooth)
            radii = np.interp(np.linspace(0, 1, len(path)), s, radii)
        radii = surfaces.safe_tube_radii(path, radii)
        return self.loft(surfaces.tube_rings(path, radii, K), name=name)

    def torus(self, center, R, r, axis=(0, 0, 1), K=12, M=32, r_out=None, name="torus"):
        V, F = surfaces.torus(R, r, K, M, r_out)
        rot = None if abs(_unit(axis)[2] - 1) < 1e-12 else surfaces.frame_from_z(axis)
        return self.place(V, F, center, 1.0, rot, name)

    def translate(self, start, offset):
        """Move parts start.. (a finished group, e.g. a sculpture onto its base) by offset."""
        offset = np.asarray(offset, float)
        self.parts[start:] = [(V + offset, F, n) for V, F, n in self.parts[start:]]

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


def uniform(rng, a, b):
    """One float from U(a, b); every class draws its proportions with this."""
    return float(rng.uniform(a, b))


def draw_kind(rng, kinds, p):
    """A variant of `kinds` drawn with probabilities `p`: each builder's first draw (and
    catalog.drawn_kind's, which tells it without building)."""
    return kinds[int(rng.choice(len(kinds), p=p))]
