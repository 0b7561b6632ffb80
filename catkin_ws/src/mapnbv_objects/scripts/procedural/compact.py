"""Compact class: closed single-body shapes like 3-D scans of everyday objects: bumpy
blobs, faceted rocks, rounded boxes, superquadrics, rings, hollow vessels (cups, bowls,
pots, bells), vases and bottles, fruit, teapots and clusters of fused lumps.

One connected closed part or a few; the hollow vessels (a revolved wall profile that goes
up the outside, over the rim and down the inside) give real concavities."""

import math

import numpy as np

from . import surfaces
from .builder import Builder, draw_kind, uniform

COMPACT_KINDS = ("blob", "rock", "rounded_box", "superquadric", "ring", "vessel", "vase",
                 "fruit", "teapot", "cluster")
_COMPACT_KIND_P = (0.13, 0.12, 0.1, 0.1, 0.08, 0.14, 0.14, 0.06, 0.06, 0.07)


def _yaw(rng):
    return surfaces.rotation_matrix([0, 0, 1], uniform(rng, 0, 2 * np.pi))


def _radius_profile(rng, n_ctrl, lo, hi, n=16, iters=2):
    """Smooth random radius along the height: Chaikin-smoothed random control radii,
    resampled at n stations (0..1)."""
    ctrl = np.c_[np.linspace(0, 1, n_ctrl), rng.uniform(lo, hi, n_ctrl)]
    P = ctrl
    for _ in range(iters):
        Q = [P[0]]
        for a, c in zip(P[:-1], P[1:]):
            Q += [0.75 * a + 0.25 * c, 0.25 * a + 0.75 * c]
        Q.append(P[-1])
        P = np.array(Q)
    s = np.linspace(0, 1, n)
    return s, np.interp(s, P[:, 0], P[:, 1])


def _handle(b, rng, p_top, p_bot, out, reach, r, name="handle"):
    """Loop handle from p_top to p_bot bulging `reach` along `out`; ends sunk into the body."""
    out = np.asarray(out, float)
    pts = [p_top - out * r, p_top + out * reach * 0.8, (p_top + p_bot) / 2 + out * reach,
           p_bot + out * reach * 0.7, p_bot - out * r]
    b.tube(pts, np.full(len(pts), r), K=10, name=name, smooth=5)


def _vessel(b, rng):
    """Hollow cup / bowl / bucket / pot / bell with a wall of thickness t."""
    kind = rng.choice(["cup", "bowl", "bucket", "pot", "bell"])
    h = {"cup": uniform(rng, 0.8, 1.3), "bowl": uniform(rng, 0.3, 0.55), "bucket": uniform(rng, 0.8, 1.1),
         "pot": uniform(rng, 0.6, 1.0), "bell": uniform(rng, 0.8, 1.2)}[kind]
    if kind == "bowl":
        s = np.linspace(0, 1, 14)
        r = 0.5 * (0.45 + 0.55 * surfaces.power(np.sin(s * np.pi / 2), 0.7))
    elif kind == "bell":
        s = np.linspace(0, 1, 14)
        r = 0.5 * (1.0 - 0.55 * surfaces.power(s, 0.6))
    else:
        s, r = _radius_profile(rng, 4, 0.32, 0.5, 14)
        if kind == "bucket":
            r = np.linspace(0.36, 0.5, 14) * uniform(rng, 0.9, 1.05)
    t = uniform(rng, 0.025, 0.06)
    lip = t * uniform(rng, 0.3, 0.8)
    tb = max(t, 0.04 * h)
    prof = [(0.0, 0.0, 0.0)] + [(si * h, ri, ri) for si, ri in zip(s, r)]
    prof.append((h + lip, r[-1] - t / 2, r[-1] - t / 2))  # rounded rim
    # inner wall: the outer radius at the same height minus t, so it stays inside the outer
    z_in = s[::-1] * (h - tb) + tb
    r_in = np.interp(z_in / h, s, r) - t
    prof += [(z, ri, ri) for z, ri in zip(z_in, r_in)]
    prof.append((tb, 0.0, 0.0))
    K = 40
    if kind == "bell":  # upside down: the opening at the bottom, a crown loop on top
        V, F = _revolved(prof, K)
        b.place(V * [1, 1, -1] + [0, 0, h + lip], F[:, ::-1], name="bell")
        b.torus([0, 0, h + lip + 0.08], 0.07, 0.025, axis=[0, 1, 0], K=8, M=16, name="crown")
        return
    b.revolve([0, 0, 0], [0, 0, 1], prof, K, kind)
    if kind in ("cup", "pot") and rng.random() < 0.75:
        n_h = 1 if kind == "cup" else 2
        for k in range(n_h):
            a = uniform(rng, 0, 2 * np.pi) + k * np.pi
            out = np.array([math.cos(a), math.sin(a), 0.0])
            zt, zb = h * uniform(rng, 0.7, 0.88), h * uniform(rng, 0.2, 0.45)
            rt, rb_ = np.interp([zt / h, zb / h], s, r)
            _handle(b, rng, out * rt + [0, 0, zt], out * rb_ + [0, 0, zb], out,
                    h * uniform(rng, 0.2, 0.35), uniform(rng, 0.025, 0.045))
    if kind == "bucket":
        b.torus([0, 0, h + 0.2], 0.5, 0.015, axis=[1, 0, 0], K=6, M=40, name="bail")


def _revolved(prof, K):
    b = Builder()
    b.revolve([0, 0, 0], [0, 0, 1], prof, K)
    return b.parts[0][0], b.parts[0][1]


def _vase(b, rng):
    """Closed vase / bottle / jar: random profile, optionally lobed, with cap or handle."""
    kind = rng.choice(["vase", "bottle", "jar", "amphora"])
    h = uniform(rng, 1.0, 2.2) if kind != "jar" else uniform(rng, 0.7, 1.1)
    n = 24
    if kind == "bottle":
        s = np.linspace(0, 1, n)
        sh = uniform(rng, 0.5, 0.7)
        body = uniform(rng, 0.28, 0.42)
        neck = uniform(rng, 0.08, 0.14)
        r = np.where(s < sh, body, neck + (body - neck) * surfaces.power(np.clip(1 - (s - sh) / 0.2, 0, 1), 1.5))
        r = np.convolve(np.r_[r[0], r, r[-1]], [0.25, 0.5, 0.25], "valid")
    else:
        s, r = _radius_profile(rng, int(rng.integers(4, 7)), 0.12, 0.5, n, iters=3)
    lobes = int(rng.choice([0, 0, 0, 4, 5, 6, 8]))
    la = uniform(rng, 0.03, 0.1) if lobes else 0.0
    K = 48
    th = 2 * np.pi * np.arange(K) / K
    rings = []
    for si, ri in zip(s, r):
        rr = ri * (1 + la * np.cos(lobes * th))
        rings.append(np.c_[rr * np.cos(th), rr * np.sin(th), np.full(K, si * h)])
    b.loft(rings, name=kind)
    top = s[-1] * h
    if kind == "bottle" and rng.random() < 0.7:
        b.cylinder([0, 0, top - 0.05], [0, 0, top + 0.08], r[-1] * 1.15, K=24, name="cap")
    if kind == "amphora" or (kind == "vase" and rng.random() < 0.3):
        for k in range(1 if kind == "vase" else 2):
            a = uniform(rng, 0, 2 * np.pi) + k * np.pi
            out = np.array([math.cos(a), math.sin(a), 0.0])
            zt, zb = h * 0.9, h * uniform(rng, 0.45, 0.65)
            rt, rb_ = np.interp([0.9, zb / h], s, r)
            _handle(b, rng, out * rt + [0, 0, zt], out * rb_ + [0, 0, zb], out, 0.18, 0.035)


def _fruit(b, rng):
    """Apple / pear / gourd: revolved profile with dimples at both poles, and a stalk."""
    kind = rng.choice(["apple", "pear", "gourd"])
    n = 20
    t = np.linspace(0, np.pi, n)
    if kind == "apple":
        r = 0.5 * surfaces.power(np.sin(t), 0.8) * (1 + 0.1 * np.cos(t))
    elif kind == "pear":
        r = 0.5 * surfaces.power(np.sin(t), 0.8) * (1 - 0.45 * surfaces.power(t / np.pi, 1.5))
    else:
        r = 0.5 * surfaces.power(np.sin(t), 0.8) * (1 - 0.35 * surfaces.power(np.sin(2 * t + 0.4), 2) * (t > 1.3))
    z = 0.5 * (1 - np.cos(t)) * uniform(rng, 0.9, 1.6)
    dimple = uniform(rng, 0.02, 0.08)
    prof = [(dimple, 0.0, 0.0)] + [(zi, ri, ri * uniform(rng, 0.97, 1.0)) for zi, ri in zip(z[1:-1], r[1:-1])]
    prof.append((z[-1] - dimple, 0.0, 0.0))
    b.revolve([0, 0, 0], [0, 0, 1], prof, 40, kind)
    b.tube([[0, 0, z[-1] - dimple - 0.02], [0.02, 0, z[-1] + 0.05], [uniform(rng, 0.03, 0.1), 0, z[-1] + 0.12]],
           [0.02, 0.017, 0.014], K=8, name="stalk", smooth=3)
    if rng.random() < 0.5:
        b.superquadric([0.12, 0.03, z[-1] + 0.07], [0.12, 0.05, 0.006], 1.0, 1.0, 2,
                       rotation=surfaces.rotation_matrix([0, 1, 0], -0.4), name="leaf")


def _teapot(b, rng):
    h = uniform(rng, 0.6, 0.9)
    rb = uniform(rng, 0.4, 0.55)
    n = 16
    t = np.linspace(0, np.pi, n)
    prof = [(0.0, 0.0, 0.0)] + [(h * (0.5 - 0.5 * math.cos(a)), rb * (0.72 + 0.28 * math.sin(a)) * math.sin(a) ** 0.35,
                                 rb * (0.72 + 0.28 * math.sin(a)) * math.sin(a) ** 0.35) for a in t[1:-1]]
    prof.append((h, 0.0, 0.0))
    b.revolve([0, 0, 0], [0, 0, 1], prof, 40, "body")
    b.revolve([0, 0, h - 0.03], [0, 0, 1], [(0, rb * 0.45, rb * 0.45), (0.05, rb * 0.42, rb * 0.42),
                                             (0.09, rb * 0.2, rb * 0.2), (0.1, 0, 0)], 32, "lid")
    b.ellipsoid([0, 0, h + 0.1], [0.05, 0.05, 0.04], K=16, rings=8, name="knob")
    a = uniform(rng, 0, 2 * np.pi)
    out = np.array([math.cos(a), math.sin(a), 0.0])
    sp = [out * rb * 0.7 + [0, 0, h * 0.35], out * rb * 1.2 + [0, 0, h * 0.45], out * rb * 1.45 + [0, 0, h * 0.75],
          out * rb * 1.6 + [0, 0, h * uniform(rng, 0.85, 1.0)]]
    b.tube(sp, [0.09, 0.06, 0.045, 0.04], K=12, name="spout", smooth=4)
    _handle(b, rng, -out * rb * 0.85 + [0, 0, h * 0.8], -out * rb * 0.9 + [0, 0, h * 0.3], -out, 0.3, 0.04)


def build_compact(rng, kind=None):
    """One compact object; see COMPACT_KINDS."""
    b = Builder()
    if kind is None:  # the variant: forced by the caller, else the first draw from rng
        kind = draw_kind(rng, COMPACT_KINDS, _COMPACT_KIND_P)
    u = lambda a, c: uniform(rng, a, c)  # noqa: E731
    if kind == "blob":
        V, F = surfaces.blob(rng, int(rng.choice([3, 4])), amp=u(0.1, 0.35), order=int(rng.integers(2, 5)),
                             bumps=int(rng.integers(0, 4)), bump_amp=0.2, bump_width=u(0.3, 0.6))
        if rng.random() < 0.4:  # resting on a flat face, like a scanned object on a table
            V = surfaces.clip_radial(V, [[0, 0, -1]], [u(0.5, 0.8)])
        b.place(V, F, scale=[1.0, u(0.5, 1.0), u(0.4, 1.0)], rotation=_yaw(rng), name="blob")
    elif kind == "rock":
        V, F = surfaces.blob(rng, 4, amp=u(0.2, 0.4), order=4, bumps=int(rng.integers(1, 5)), bump_amp=0.15)
        n_cut = int(rng.integers(3, 9))
        N = rng.normal(size=(n_cut, 3))
        N /= np.linalg.norm(N, axis=1)[:, None]
        V = surfaces.clip_radial(V, np.r_[N, [[0, 0, -1]]], np.r_[rng.uniform(0.55, 0.9, n_cut), [u(0.4, 0.7)]])
        b.place(V, F, scale=[1.0, u(0.5, 0.9), u(0.35, 0.8)], rotation=_yaw(rng), name="rock")
    elif kind == "rounded_box":
        size = rng.uniform([0.4, 0.2, 0.05], [1.0, 0.9, 0.8])
        r = float(size.min()) * u(0.05, 0.45)
        nf = tuple(int(k) for k in np.clip(np.round(size / max(size) * 6), 1, 6))
        V, F = surfaces.rounded_box(size, r, nf, n_band=3)
        if rng.random() < 0.3:
            V = surfaces.deform(V, taper=u(-0.2, 0.2), twist=u(-0.3, 0.3))
        R = _yaw(rng)
        b.place(V, F, [0, 0, 0], rotation=R, name="rounded_box")
        if rng.random() < 0.3:  # lid of a box / tin: a slightly larger flat part on top
            b.rounded_box([0, 0, size[2] / 2], size * [1.03, 1.03, 0.2], r * 0.3,
                          n_flat=(3, 3, 1), n_band=2, name="lid", rotation=R)
    elif kind == "superquadric":
        V, F = surfaces.superquadric(u(0.2, 1.6), u(0.2, 1.6), 4)
        V = V * rng.uniform([0.5, 0.3, 0.3], [1.0, 1.0, 1.0])
        if rng.random() < 0.5:
            V = surfaces.deform(V, taper=u(-0.4, 0.4), bend=u(-0.5, 0.5))
        tilt = surfaces.rotation_matrix([1, 0, 0], u(0, 0.3))
        b.place(V, F, rotation=surfaces.matmul(_yaw(rng), tilt), name="superquadric")
    elif kind == "ring":
        R, r = 0.5, u(0.12, 0.25)  # r * bump * section stays below R: the hole stays open
        M, K = 48, 16
        tt = np.arange(M) / M * 2 * np.pi
        bump = 1 + u(0.0, 0.25) * np.sin(int(rng.integers(1, 4)) * tt + u(0, 6))
        sec = 1 + u(-0.3, 0.3) * np.cos(2 * np.arange(K) / K * 2 * np.pi)  # elliptic section
        axis = [0, 0, 1] if rng.random() < 0.6 else [u(-0.2, 0.2), 1, u(-0.2, 0.2)]
        b.torus([0, 0, 0], R, r, axis=axis, K=K, M=M, r_out=r * bump[:, None] * sec[None], name="ring")
    elif kind == "vessel":
        _vessel(b, rng)
    elif kind == "vase":
        _vase(b, rng)
    elif kind == "fruit":
        _fruit(b, rng)
    elif kind == "teapot":
        _teapot(b, rng)
    else:  # cluster: a few fused lumps (potatoes in a bag, a loaf, a pile of pebbles)
        for k in range(int(rng.integers(2, 6))):
            c = rng.normal(size=3) * [0.3, 0.3, 0.15]
            b.blob(c, rng.uniform([0.2, 0.15, 0.12], [0.45, 0.35, 0.3]), rng, 3, rotation=_yaw(rng),
                   name="lump", amp=u(0.1, 0.3), bumps=2)
    return b
