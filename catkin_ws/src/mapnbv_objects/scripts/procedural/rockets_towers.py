"""Rocket and tower classes (vertical objects: Z is the long axis)."""

import math

import numpy as np

from .builder import Builder, draw_kind, uniform

TOWER_KINDS = ("lattice", "solid", "cooling", "clock", "water")
_TOWER_KIND_P = (0.2, 0.25, 0.2, 0.2, 0.15)


def build_rocket(rng, K=32):
    b = Builder()
    H = 1.0
    n_st = int(rng.integers(1, 4))
    R0 = uniform(rng, 0.035, 0.065) * H
    radii = [R0]
    for _ in range(n_st - 1):
        radii.append(radii[-1] * uniform(rng, 0.6, 1.0))
    nose_h = uniform(rng, 0.08, 0.16) * H
    bell_h = uniform(rng, 0.03, 0.05) * H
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
    fin_span = uniform(rng, 0.8, 1.8) * R0
    fin_cr = uniform(rng, 0.08, 0.16) * H
    rot = uniform(rng, 0, np.pi)
    for k in range(n_fin):
        a = rot + 2 * np.pi * k / n_fin
        d = np.array([np.cos(a), np.sin(a), 0.0])
        t = np.array([-np.sin(a), np.cos(a), 0.0])
        b.wing(np.array([0, 0, bell_h + fin_cr]) + 0.8 * R0 * d, d, t, fin_span + 0.2 * R0,
               fin_cr, fin_cr * uniform(rng, 0.3, 0.6), sweep_le=fin_cr * uniform(rng, 0.3, 0.7),
               chord_dir=[0, 0, -1], t_root=0.08, n_af=6, name="fin")
    # boosters
    if rng.random() < 0.45:
        nb = int(rng.choice([2, 3, 4]))
        br = R0 * uniform(rng, 0.3, 0.5)
        bh = uniform(rng, 0.3, 0.5) * H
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
    a = uniform(rng, 0, 2 * np.pi)
    d = np.array([np.cos(a), np.sin(a), 0])
    z0, z1 = bell_h + 0.05, bell_h + fr[0] * body_h * uniform(rng, 0.6, 0.95)
    b.oriented_box(d * R0 * 0.98 + [0, 0, z0], d * R0 * 0.98 + [0, 0, z1], 0.2 * R0, 0.15 * R0,
                   up=d, name="cable_tray")
    if rng.random() < 0.5:
        a2 = a + uniform(rng, 1.0, 2.5)
        d2 = np.array([np.cos(a2), np.sin(a2), 0])
        b.ellipsoid(d2 * R0 + [0, 0, z1 * 0.8], [0.12 * R0, 0.12 * R0, 0.35 * R0], K=10, rings=6,
                    name="camera_pod")
    return b


def build_tower(rng, kind=None, K=40):
    if kind is None:  # the variant: forced by the caller, else the first draw from rng
        kind = draw_kind(rng, TOWER_KINDS, _TOWER_KIND_P)
    b = Builder()
    if kind == "cooling":
        H = 1.0
        rb = uniform(rng, 0.33, 0.42)
        rw = rb * uniform(rng, 0.55, 0.7)
        zw = uniform(rng, 0.7, 0.8) * H
        rtop = rw * uniform(rng, 1.05, 1.2)
        # hyperbola r(z) = rw * sqrt(1 + ((z - zw)/c)^2), fitted to the base radius
        c = zw / math.sqrt((rb / rw) ** 2 - 1)
        ctop = (H - zw) / math.sqrt(max((rtop / rw) ** 2 - 1, 1e-3))

        def radius(zz):
            return rw * math.sqrt(1 + ((zz - zw) / (c if zz <= zw else ctop)) ** 2)
        # support columns ring at the base
        for k in range(12):
            a = 2 * np.pi * k / 12
            d = np.array([np.cos(a), np.sin(a), 0])
            b.cylinder(d * rb * 1.01, d * rb * 1.01 + [0, 0, 0.04], 0.012, K=8, name="column")
        if rng.random() < 0.7:  # asymmetric: pump house next to it
            a = uniform(rng, 0, 2 * np.pi)
            d = np.array([np.cos(a), np.sin(a), 0])
            w = uniform(rng, 0.08, 0.15)
            b.box(d * (rb + w * 0.6) + [0, 0, w * 0.3], [w, w * 0.8, w * 0.6], "pump_house")
        # An open shell, as real ones are: up the outside, over the rim, down the inside to the
        # basin floor (the profile's apex). A camera above sees the inner wall; a lid would teach
        # the network to predict one.
        t = uniform(rng, 0.01, 0.025)  # wall thickness, at least a fusion voxel (drawn last: the
        # pump house and columns stay those of the closed shell of before)
        floor = 0.02
        zs = np.linspace(0, H, 16)
        prof = [(zz, radius(zz), radius(zz)) for zz in zs]
        prof += [(zz, radius(zz) - t, radius(zz) - t) for zz in zs[::-1] if zz >= floor]
        prof += [(floor, radius(floor) - t, radius(floor) - t), (floor, 0.0, 0.0)]
        b.revolve([0, 0, 0], [0, 0, 1], prof, K + 16, "shell")
        return b
    if kind == "clock":
        H = 1.0
        w = uniform(rng, 0.12, 0.2) * H
        d = w * uniform(rng, 0.8, 1.0)
        shaft_h = uniform(rng, 0.55, 0.7) * H
        b.box([0, 0, shaft_h / 2], [w, d, shaft_h], "shaft", top_scale=(0.95, 0.95))
        top_h = uniform(rng, 0.12, 0.18) * H
        tw = w * uniform(rng, 1.05, 1.25)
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
            aw = uniform(rng, 0.2, 0.35)
            ah = uniform(rng, 0.15, 0.3)
            side = rng.choice([-1, 1])
            b.box([side * (w / 2 + aw / 2 - 0.01), 0, ah / 2], [aw, d * uniform(rng, 0.8, 1.3), ah], "annex")
            b.box([side * (w / 2 + aw / 2 - 0.01), 0, ah + 0.03], [aw, d * 0.9, 0.06], "annex_roof",
                  top_scale=(1.0, 0.1))
        return b
    if kind == "water":
        H = 1.0
        tank_r = uniform(rng, 0.15, 0.22)
        tank_h = uniform(rng, 0.18, 0.28)
        leg_h = H - tank_h - 0.08
        n_leg = int(rng.choice([4, 6, 8]))
        spread = tank_r * uniform(rng, 1.0, 1.3)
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
            a = uniform(rng, 0, 2 * np.pi)
            d = np.array([np.cos(a), np.sin(a), 0])
            b.oriented_box(d * spread * 0.95, d * tank_r * 1.02 + [0, 0, zt + tank_h], 0.02, 0.006,
                           up=d, name="ladder")
        return b
    # lattice or solid tapered shaft
    H = 1.0
    shaft_h = uniform(rng, 0.6, 0.85) * H
    rb = uniform(rng, 0.05, 0.12)
    rt = rb * uniform(rng, 0.3, 0.7)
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
        pr = r * uniform(rng, 1.4, 2.5) + 0.03
        ph = uniform(rng, 0.015, 0.05)
        b.revolve([0, 0, zz - ph], [0, 0, 1], [(0, pr * 0.8, pr * 0.8), (ph * 0.5, pr, pr),
                                                (ph, pr, pr)], K, "platform")
    top = shaft_h
    # pod / dome
    pr = rt * uniform(rng, 1.8, 3.0) + 0.04
    pod_h = uniform(rng, 0.05, 0.12)
    b.revolve([0, 0, top], [0, 0, 1], [(0, 0, 0), (0.001, pr * 0.7, pr * 0.7),
                                       (pod_h * 0.5, pr, pr), (pod_h, pr * 0.9, pr * 0.9),
                                       (pod_h + 0.02, 0, 0)], K, "pod")
    top += pod_h + 0.015
    if rng.random() < 0.7:
        ah = (H - top)
        b.cylinder([0, 0, top - 0.01], [0, 0, top + ah], 0.012, 0.004, K=8, name="antenna")
    # asymmetric: dishes / elevator shaft on one side
    for _ in range(int(rng.integers(1, 3))):
        a = uniform(rng, 0, 2 * np.pi)
        d = np.array([np.cos(a), np.sin(a), 0])
        zz = uniform(rng, 0.4, 0.9) * shaft_h
        r = rb + (rt - rb) * zz / shaft_h
        dr = uniform(rng, 0.02, 0.04)
        b.cylinder(d * r * 0.9 + [0, 0, zz], d * (r + 0.02) + [0, 0, zz], dr, dr * 0.3, K=12,
                   name="dish")
    if kind == "solid" and rng.random() < 0.5:
        a = uniform(rng, 0, 2 * np.pi)
        d = np.array([np.cos(a), np.sin(a), 0])
        b.oriented_box(d * rb * 0.95, d * rt * 0.95 + [0, 0, shaft_h * 0.95], 0.03, 0.03, up=d,
                       name="elevator_shaft")
    return b
