"""Closed surfaces as (V, F) arrays for the parts the ring-lofting Builder cannot make:
icospheres and star-shaped displaced blobs, superquadrics, rounded boxes, prisms over
non-convex polygons, swept tubes (open with caps, or closed into rings) and mild global
deformations.  Faces are counter-clockwise seen from outside unless noted; Builder.add
flips a part whose signed volume comes out negative anyway.

Everything here is deterministic given its arguments (random fields take the caller's
Generator), so classes built from these stay reproducible per seed."""

import math

import numpy as np

# --------------------------------------------------------------------------------------
# Rotations and exact small products
# --------------------------------------------------------------------------------------


def matmul(A, B):
    """A @ B for a small inner dimension as explicit element-wise multiply-adds.  BLAS
    (what @ and np.dot call) may round differently depending on memory alignment, which
    made identical seeds give different meshes; element-wise arithmetic is exact per
    element, so objects stay bit-identical across calls, processes and --jobs."""
    A, B = np.asarray(A, float), np.asarray(B, float)
    if B.ndim == 1:
        return sum(A[..., k] * B[k] for k in range(B.shape[0]))
    return sum(A[..., k, None] * B[k] for k in range(B.shape[0]))


def power(x, p):
    """x ** p element-wise, reproducibly: repeated products for whole exponents, libm pow
    per element otherwise (numpy's vectorised pow also varied with memory alignment)."""
    x = np.asarray(x, float)
    if float(p).is_integer() and p >= 0:
        out = np.ones_like(x)
        for _ in range(int(p)):
            out = out * x
        return out
    return np.array([math.pow(v, p) for v in x.ravel().tolist()]).reshape(x.shape)


def rotate(V, R):
    """Rows of V rotated by R (V @ R.T, exactly reproducible)."""
    return matmul(V, np.asarray(R, float).T)


def dot3(a, b):
    return float(a[0] * b[0] + a[1] * b[1] + a[2] * b[2])


def rotation_matrix(axis, angle):
    """Rotation by `angle` (radians) about `axis` (Rodrigues)."""
    a = np.asarray(axis, float)
    a = a / np.linalg.norm(a)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * matmul(K, K)


def frame_from_z(direction, roll=0.0):
    """Rotation whose third column is `direction` (maps local +z onto it), turned by `roll`
    about it; used to lay elongated parts (limbs, pipes) along a segment."""
    w = np.asarray(direction, float)
    w = w / np.linalg.norm(w)
    ref = np.array([0.0, 0.0, 1.0]) if abs(w[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    u = np.cross(ref, w)
    u /= np.linalg.norm(u)
    v = np.cross(w, u)
    R = np.stack([u, v, w], 1)
    return matmul(R, rotation_matrix([0, 0, 1], roll)) if roll else R


def random_rotation(rng):
    """Uniform random rotation (from a random unit quaternion)."""
    q = rng.normal(size=4)
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


# --------------------------------------------------------------------------------------
# Spheres and star-shaped blobs
# --------------------------------------------------------------------------------------

_ICOSPHERES = {}


def icosphere(subdiv):
    """Unit icosphere, 20 * 4**subdiv faces (cached; callers get copies)."""
    if subdiv not in _ICOSPHERES:
        t = (1 + math.sqrt(5)) / 2
        V = np.array([[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t],
                      [0, -1, -t], [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]],
                     float)
        V /= np.linalg.norm(V, axis=1)[:, None]
        F = np.array([[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9],
                      [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2],
                      [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10],
                      [8, 6, 7], [9, 8, 1]], np.int64)
        for _ in range(subdiv):
            # split every edge at its (re-normalised) midpoint, each face into four
            E = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
            uniq, inv = np.unique(E, axis=0, return_inverse=True)
            M = V[uniq].mean(1)
            M /= np.linalg.norm(M, axis=1)[:, None]
            ab, bc, ca = (len(V) + inv.reshape(3, -1))
            a, b, c = F.T
            F = np.concatenate([np.stack(t, 1) for t in
                                ((a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca))])
            V = np.concatenate([V, M])
        _ICOSPHERES[subdiv] = (V, F)
    V, F = _ICOSPHERES[subdiv]
    return V.copy(), F.copy()


def _monomials(D, order):
    """All monomials x^i y^j z^k, 1 <= i+j+k <= order, of unit directions D: on the sphere
    their span is exactly the spherical harmonics of degree <= order (minus the constant)."""
    # powers by repeated multiplication: np.power on strided columns rounded differently
    # from call to call (memory alignment), plain products are exact per element
    pw = []
    for a in range(3):
        x = np.ascontiguousarray(D[:, a])
        p = [np.ones_like(x)]
        for _ in range(order):
            p.append(p[-1] * x)
        pw.append(p)
    cols, degs = [], []
    for i in range(order + 1):
        for j in range(order + 1 - i):
            for k in range(order + 1 - i - j):
                if i + j + k:
                    cols.append(pw[0][i] * pw[1][j] * pw[2][k])
                    degs.append(i + j + k)
    return np.stack(cols, 1), np.array(degs)


def radial_field(rng, D, amp=0.2, order=3, bumps=0, bump_amp=0.25, bump_width=0.5,
                 min_radius=0.35):
    """Smooth random radius per unit direction D (Nx3), around 1.

    A random polynomial of degree <= order (low-order spherical harmonics, higher degrees
    damped) scaled to +-amp, plus `bumps` smooth knobs / dents exp((cos - 1) / width^2).
    The result is rescaled towards 1 if it would drop below min_radius, so the displaced
    sphere stays star-shaped about its centre: closed and free of self-intersections."""
    basis, degs = _monomials(D, order)
    coef = rng.normal(size=len(degs)) / power(degs, 1.2)
    field = matmul(basis, coef)
    field -= field.mean()
    peak = float(np.abs(field).max()) or 1.0
    r = 1.0 + amp * field / peak
    for _ in range(bumps):
        c = rng.normal(size=3)
        c /= np.linalg.norm(c)
        h = bump_amp * rng.uniform(-0.6, 1.0)
        r = r + h * np.exp((matmul(D, c) - 1.0) / bump_width ** 2)
    lo = float(r.min())
    if lo < min_radius:
        r = 1.0 + (r - 1.0) * (1.0 - min_radius) / (1.0 - lo)
    return r


def blob(rng, subdiv=3, **field_args):
    """Icosphere displaced radially by radial_field: a smooth, bumpy, closed unit blob."""
    V, F = icosphere(subdiv)
    return V * radial_field(rng, V, **field_args)[:, None], F


def superquadric(e1, e2, subdiv=3):
    """Unit superquadric |x|^(2/e2)+|y|^(2/e2))^(e2/e1) + |z|^(2/e1) = 1 sampled along the
    icosphere directions (radially, so it is star-shaped for any exponents).  e -> 0 boxy,
    1 ellipsoid, 2 octahedron-like."""
    D, F = icosphere(subdiv)
    a = np.abs(D)
    g = power(power(a[:, 0], 2 / e2) + power(a[:, 1], 2 / e2), e2 / e1) + power(a[:, 2], 2 / e1)
    return D * power(g, -e1 / 2)[:, None], F


def clip_radial(V, normals, offsets):
    """Cut a star-shaped surface (about the origin) by half-spaces n.x <= d (d > 0) by
    pulling each vertex in along its ray: facets of rocks and cut gems, still star-shaped."""
    r = np.linalg.norm(V, axis=1)
    D = V / r[:, None]
    for n, d in zip(normals, offsets):
        c = matmul(D, np.asarray(n, float))
        with np.errstate(divide="ignore"):
            lim = np.where(c > 1e-9, d / np.maximum(c, 1e-9), np.inf)
        r = np.minimum(r, lim)
    return D * r[:, None]


# --------------------------------------------------------------------------------------
# Rounded boxes
# --------------------------------------------------------------------------------------


def _box_axis_coords(h, r, n_flat, n_band):
    """Grid coordinates on [-h, h]: n_flat cells on the flat part, n_band cells per
    rounded band, spaced so that the bands sample the fillet arc evenly."""
    inner = h - r
    band = [inner + r * math.tan(math.pi / 4 * k / n_band) for k in range(1, n_band)] + [h]
    pos = list(np.linspace(-inner, inner, n_flat + 1)) + band
    return np.array([-p for p in pos[::-1][:n_band]] + pos)


def rounded_box(size, radius, n_flat=(3, 3, 3), n_band=3):
    """Box of full size (sx, sy, sz) with all edges and corners rounded by `radius`,
    centred at the origin: a welded cube grid mapped onto inner box + radius * normal."""
    half = np.asarray(size, float) / 2
    r = min(float(radius), 0.95 * float(half.min()))
    coords = [_box_axis_coords(half[a], r, max(1, int(n_flat[a])), n_band) for a in range(3)]
    Vs, Fs, off = [], [], 0
    for a in range(3):
        b, c = (a + 1) % 3, (a + 2) % 3
        U, W = np.meshgrid(coords[b], coords[c], indexing="ij")
        nu, nw = U.shape
        idx = np.arange(nu * nw).reshape(nu, nw)
        q00, q10 = idx[:-1, :-1].ravel(), idx[1:, :-1].ravel()
        q11, q01 = idx[1:, 1:].ravel(), idx[:-1, 1:].ravel()
        quad_f = np.concatenate([np.stack([q00, q10, q11], 1), np.stack([q00, q11, q01], 1)])
        for s in (1.0, -1.0):
            P = np.zeros((nu * nw, 3))
            P[:, a] = s * half[a]
            P[:, b] = U.ravel()
            P[:, c] = W.ravel()
            Vs.append(P)
            # (b, c) grid order makes quads face +a; the -a face is reversed
            Fs.append((quad_f if s > 0 else quad_f[:, ::-1]) + off)
            off += len(P)
    V = np.concatenate(Vs)
    F = np.concatenate(Fs)
    V, inv = np.unique(V, axis=0, return_inverse=True)  # face borders coincide exactly
    F = inv.reshape(-1)[F]
    inner = np.clip(V, -(half - r), half - r)
    d = V - inner
    n = np.linalg.norm(d, axis=1)
    return inner + r * d / np.maximum(n, 1e-300)[:, None], F


# --------------------------------------------------------------------------------------
# Prisms over simple polygons
# --------------------------------------------------------------------------------------


def polygon_area(P):
    """Signed area of a 2-D polygon (positive when counter-clockwise)."""
    P = np.asarray(P, float)
    x, y = P[:, 0], P[:, 1]
    return 0.5 * float((x * np.roll(y, -1)).sum() - (y * np.roll(x, -1)).sum())


def clean_polygon(P, eps=1e-9):
    """Counter-clockwise copy of P without repeated or collinear vertices."""
    P = np.asarray(P, float)
    if polygon_area(P) < 0:
        P = P[::-1]
    keep = []
    n = len(P)
    for i in range(n):
        a, b, c = P[i - 1], P[i], P[(i + 1) % n]
        cr = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])
        if np.linalg.norm(b - a) > eps and abs(cr) > eps * eps:
            keep.append(i)
    return P[keep]


def triangulate_polygon(P):
    """Ear clipping of a simple counter-clockwise polygon without collinear vertices;
    returns (n-2)x3 counter-clockwise index triples."""
    P = np.asarray(P, float)
    nxt, prv = np.roll(P, -1, 0), np.roll(P, 1, 0)
    turn = (P[:, 0] - prv[:, 0]) * (nxt[:, 1] - P[:, 1]) - (P[:, 1] - prv[:, 1]) * (nxt[:, 0] - P[:, 0])
    if (turn > 0).all():  # convex: a fan is enough (and much cheaper)
        k = np.arange(1, len(P) - 1)
        return np.stack([np.zeros_like(k), k, k + 1], 1)
    idx = list(range(len(P)))
    tris = []
    while len(idx) > 3:
        m = len(idx)
        Q = P[idx]
        a, b, c = np.roll(Q, 1, 0), Q, np.roll(Q, -1, 0)

        def cross(o, p, q):
            return (p[..., 0] - o[..., 0]) * (q[..., 1] - o[..., 1]) - \
                (p[..., 1] - o[..., 1]) * (q[..., 0] - o[..., 0])

        convex = cross(a, b, c) > 1e-14  # reflex corners are never ears
        for k in np.flatnonzero(convex):
            others = np.delete(Q, [(k - 1) % m, k, (k + 1) % m], axis=0)
            inside = ((cross(a[k], b[k], others) >= 0) & (cross(b[k], c[k], others) >= 0)
                      & (cross(c[k], a[k], others) >= 0))
            if not inside.any():
                tris.append((idx[(k - 1) % m], idx[k], idx[(k + 1) % m]))
                del idx[k]
                break
        else:
            raise ValueError("polygon is not simple")
    tris.append(tuple(idx))
    return np.array(tris, np.int64)


def offset_polygon(P, d):
    """Move every edge of a counter-clockwise polygon inwards by d (outwards if d < 0),
    mitring the corners; valid while d is small against the edges."""
    P = np.asarray(P, float)
    e = np.roll(P, -1, axis=0) - P
    e /= np.linalg.norm(e, axis=1)[:, None]
    n = np.stack([-e[:, 1], e[:, 0]], 1)  # inward normals of a CCW polygon
    n_prev = np.roll(n, 1, axis=0)
    m = n + n_prev
    return P + d * m / (1 + (n * n_prev).sum(1))[:, None]


def prism(bottom, z0, z1, top=None):
    """Closed prism over a simple polygon `bottom` (Kx2) from z0 to z1; `top` (Kx2, same
    corner order) makes tapered or sheared walls (setbacks, mansards, plinths)."""
    bottom = np.asarray(bottom, float)
    top = bottom if top is None else np.asarray(top, float)
    if polygon_area(bottom) < 0:
        bottom, top = bottom[::-1], top[::-1]
    K = len(bottom)
    V = np.concatenate([np.c_[bottom, np.full(K, z0)], np.c_[top, np.full(K, z1)]])
    j = np.arange(K)
    jn = (j + 1) % K
    F = [np.stack([j, jn, K + jn], 1), np.stack([j, K + jn, K + j], 1),
         triangulate_polygon(bottom)[:, ::-1], triangulate_polygon(top) + K]
    return V, np.concatenate(F)


# --------------------------------------------------------------------------------------
# Swept tubes and rings
# --------------------------------------------------------------------------------------


def smooth_path(points, n=4, closed=False):
    """Catmull-Rom spline through `points`, n samples per segment (limbs, pipes, handles)."""
    P = np.asarray(points, float)
    if closed:
        Q = np.concatenate([P[-1:], P, P[:2]])
    else:
        Q = np.concatenate([2 * P[:1] - P[1:2], P, 2 * P[-1:] - P[-2:-1]])
    out = []
    for i in range(1, len(Q) - 2):
        p0, p1, p2, p3 = Q[i - 1], Q[i], Q[i + 1], Q[i + 2]
        for t in np.arange(n) / n:
            out.append(0.5 * (2 * p1 + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t * t
                              + (-p0 + 3 * p1 - 3 * p2 + p3) * t ** 3))
    if not closed:
        out.append(P[-1])
    return np.array(out)


def safe_tube_radii(path, radii):
    """Radii shrunk where a tube of that radius would fold (radius above the local radius of
    curvature) or touch itself (two far-apart parts of the path closer than their radii)."""
    P = np.asarray(path, float)
    r = np.array(radii, float)
    a, c = P[:-2] - P[1:-1], P[2:] - P[1:-1]
    cr = np.linalg.norm(np.cross(a, c), axis=1)
    la, lc, lac = np.linalg.norm(a, axis=1), np.linalg.norm(c, axis=1), np.linalg.norm(P[2:] - P[:-2], axis=1)
    with np.errstate(divide="ignore"):
        curv_r = np.where(cr > 1e-12, la * lc * lac / (2 * np.maximum(cr, 1e-300)), np.inf)
    r[1:-1] = np.minimum(r[1:-1], 0.8 * curv_r)
    arc = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))]
    d = np.linalg.norm(P[:, None] - P[None], axis=2)
    far = np.abs(arc[:, None] - arc[None]) > 3.0 * (r[:, None] + r[None])
    ratio = np.where(far, d / (1.2 * (r[:, None] + r[None])), np.inf).min(1)
    return r * np.minimum(ratio, 1.0)


def tube_rings(path, radii, K=12, closed=False):
    """Rings of K points around a polyline with rotation-minimising (parallel transport)
    frames, so the tube does not twist; radii: one per path point, or (n, K) for
    non-circular, bumpy sections.  A closed path spreads the frame mismatch evenly."""
    P = np.asarray(path, float)
    n = len(P)
    if closed:
        T = np.roll(P, -1, 0) - np.roll(P, 1, 0)
    else:
        T = np.empty_like(P)
        T[1:-1] = P[2:] - P[:-2]
        T[0], T[-1] = P[1] - P[0], P[-1] - P[-2]
    T /= np.linalg.norm(T, axis=1)[:, None]
    ref = np.array([0.0, 0.0, 1.0]) if abs(T[0, 2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    N = [np.cross(ref, T[0])]
    N[0] /= np.linalg.norm(N[0])
    for i in range(1, n + (1 if closed else 0)):
        t1 = T[i % n]
        v = N[-1] - dot3(N[-1], t1) * t1  # previous normal projected onto the new plane
        N.append(v / np.linalg.norm(v))
    twist = 0.0
    if closed:
        end, start = N.pop(), N[0]
        twist = math.atan2(dot3(np.cross(end, start), T[0]), dot3(end, start))
    R = np.asarray(radii, float)
    R = np.repeat(R[:, None], K, 1) if R.ndim == 1 else R
    th = 2 * np.pi * np.arange(K) / K
    rings = []
    for i in range(n):
        a = th + twist * i / n
        Bi = np.cross(T[i], N[i])
        rings.append(P[i] + R[i][:, None] * (np.cos(a)[:, None] * N[i] + np.sin(a)[:, None] * Bi))
    return rings


def ring_grid_faces(n, K, closed):
    """Quad-strip faces between n rings of K points; closed also joins the last ring to the
    first (a torus-like surface without caps)."""
    j = np.arange(K)
    jn = (j + 1) % K
    F = []
    for i in range(n if closed else n - 1):
        i1 = (i + 1) % n
        F.append(np.stack([i * K + j, i * K + jn, i1 * K + jn], 1))
        F.append(np.stack([i * K + j, i1 * K + jn, i1 * K + j], 1))
    return np.concatenate(F)


def torus(R, r, K=12, M=32, r_out=None):
    """Ring about +z: centre-line radius R, tube radius r (r_out: (M, K) radii instead)."""
    t = 2 * np.pi * np.arange(M) / M
    path = np.stack([R * np.cos(t), R * np.sin(t), np.zeros(M)], 1)
    radii = np.full(M, r) if r_out is None else r_out
    rings = tube_rings(path, radii, K, closed=True)
    return np.concatenate(rings), ring_grid_faces(M, K, True)


# --------------------------------------------------------------------------------------
# Global deformations (mild, so they stay injective)
# --------------------------------------------------------------------------------------


def deform(V, taper=0.0, twist=0.0, bend=0.0, height=None):
    """Taper (x, y scale 1 + taper * s), twist (radians over the height) and bend (radians
    over the height, in the x-z plane) along z; s runs -1..1 over the z extent."""
    V = np.array(V, float)
    lo, hi = float(V[:, 2].min()), float(V[:, 2].max())
    h = (hi - lo) if height is None else height
    s = (V[:, 2] - (lo + hi) / 2) / (h / 2)
    if taper:
        V[:, :2] *= (1 + taper * s)[:, None]
    if twist:
        a = twist * s / 2
        c, sn = np.cos(a), np.sin(a)
        V[:, 0], V[:, 1] = c * V[:, 0] - sn * V[:, 1], sn * V[:, 0] + c * V[:, 1]
    if bend:
        Rb = h / bend  # bending radius: the centre line becomes an arc of angle `bend`
        rho = Rb - V[:, 0]
        a = (V[:, 2] - (lo + hi) / 2) / Rb
        V[:, 0] = Rb - rho * np.cos(a)
        V[:, 2] = (lo + hi) / 2 + rho * np.sin(a)
    return V
