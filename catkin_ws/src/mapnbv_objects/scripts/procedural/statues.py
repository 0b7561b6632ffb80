"""Statue class: a pedestal and an organic figure made of overlapping smooth blobs
(displaced icospheres and superquadrics): standing (optionally robed) figures with random
poses and attributes, busts, equestrian statues, animals and abstract sculptures.

Organic, asymmetric, smoothly curved surfaces are what the mechanical classes lack; a
completion network trained only on boxes, tubes and wings would not know them."""

import numpy as np

from . import surfaces
from .builder import Builder, draw_kind, uniform

STATUE_KINDS = ("standing", "bust", "equestrian", "animal", "abstract")
_STATUE_KIND_P = (0.32, 0.14, 0.12, 0.16, 0.26)


def limb(b, rng, p0, p1, r0, r1=None, subdiv=2, name="limb", amp=0.06, bulk=1.2):
    """Elongated blob from p0 to p1 (radius r0 at p0 tapering to r1): one limb segment;
    its ends overlap the neighbouring segments like joints."""
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    r1 = r0 if r1 is None else r1
    L = float(np.linalg.norm(p1 - p0))
    r0, r1 = r0 * bulk, r1 * bulk
    r = (r0 + r1) / 2
    taper = (r1 - r0) / max(r0 + r1, 1e-9)
    return b.blob((p0 + p1) / 2, [r, r * uniform(rng, 0.85, 1.0), L / 2 + 0.6 * r], rng, subdiv,
                  rotation=surfaces.frame_from_z(p1 - p0, uniform(rng, 0, np.pi)), name=name,
                  deform=dict(taper=taper) if abs(taper) > 1e-3 else None, amp=amp, order=3)


def _pedestal(b, rng, w, d, h):
    """Plinth, die and cornice (boxes, rounded boxes or drums); returns the top height."""
    kind = rng.choice(["block", "drum", "stepped", "rock"], p=[0.4, 0.25, 0.2, 0.15])
    if kind == "drum":
        r = max(w, d) / 2
        b.cylinder([0, 0, 0], [0, 0, 0.15 * h], r * 1.15, K=32, name="plinth")
        b.cylinder([0, 0, 0.1 * h], [0, 0, 0.9 * h], r, K=32, name="drum")
        b.cylinder([0, 0, 0.88 * h], [0, 0, h], r * 1.1, K=32, name="cornice")
    elif kind == "stepped":
        n = int(rng.integers(2, 4))
        for k in range(n):
            f = 1 + 0.25 * (n - 1 - k)
            b.box([0, 0, h * (k + 0.5) / n], [w * f, d * f, h / n + 0.002], "step")
    elif kind == "rock":
        V, F = surfaces.blob(rng, 3, amp=0.2, bumps=3, bump_amp=0.15)
        V = surfaces.clip_radial(V, [[0, 0, -1], [0, 0, 1]], [0.6, 0.7])  # flat bottom and top
        b.place(V, F, [0, 0, 0.6 * h / 1.3], [w * 0.7, d * 0.7, h / 1.3], name="rock")
    else:
        b.box([0, 0, 0.08 * h], [w * 1.2, d * 1.2, 0.16 * h], "plinth")
        rb = min(w, d) * uniform(rng, 0.0, 0.08)
        if rb > 0.01 * min(w, d):
            b.rounded_box([0, 0, 0.5 * h], [w, d, 0.72 * h], rb, n_flat=(2, 2, 2), n_band=2, name="die")
        else:
            b.box([0, 0, 0.5 * h], [w, d, 0.72 * h], "die", top_scale=(uniform(rng, 0.85, 1.0),) * 2)
        b.box([0, 0, 0.93 * h], [w * 1.12, d * 1.12, 0.14 * h], "cornice")
    return h


def _figure(b, rng, z0, h, robed=None, seated=False):
    """Human figure of height h standing on z0 (facing +x) with a random pose."""
    u = lambda a, c: uniform(rng, a, c)  # noqa: E731
    robed = rng.random() < 0.35 if robed is None else robed
    lean = u(-0.04, 0.04) * h
    pelvis = np.array([lean * 0.3, u(-0.02, 0.02) * h, z0 + 0.52 * h])
    chest = pelvis + [lean, u(-0.02, 0.02) * h, 0.22 * h]
    twist = u(-0.4, 0.4)
    R = surfaces.matmul(surfaces.rotation_matrix([0, 0, 1], twist), surfaces.rotation_matrix([1, 0, 0], u(-0.12, 0.12)))
    b.blob((pelvis + chest) / 2 + [0, 0, 0.03 * h], [0.095 * h, 0.14 * h, 0.17 * h], rng, 3, rotation=R,
           name="torso", amp=0.07, deform=dict(taper=u(0.05, 0.2)))
    b.blob(pelvis, [0.085 * h, 0.12 * h, 0.08 * h], rng, 2, name="pelvis", amp=0.06)
    neck = chest + surfaces.matmul(R, [0, 0, 0.12 * h])
    head_c = neck + [u(-0.01, 0.02) * h, 0, 0.07 * h]
    limb(b, rng, chest + [0, 0, 0.08 * h], neck + [0, 0, 0.02 * h], 0.03 * h, name="neck")
    Rh = surfaces.matmul(surfaces.rotation_matrix([0, 0, 1], twist + u(-0.6, 0.6)),
                         surfaces.rotation_matrix([0, 1, 0], u(-0.3, 0.2)))
    b.blob(head_c, [0.062 * h, 0.052 * h, 0.072 * h], rng, 3, rotation=Rh, name="head", amp=0.08,
           bumps=int(rng.integers(1, 4)), bump_amp=0.12, bump_width=0.4)
    # arms: shoulder -> elbow -> hand, each arm its own pose (asymmetric)
    hands = []
    for side in (1, -1):
        sh = chest + surfaces.matmul(R, [0, side * 0.15 * h, 0.07 * h])
        pose = rng.choice(["down", "forward", "raised", "akimbo", "bent"], p=[0.3, 0.2, 0.15, 0.15, 0.2])
        if pose == "down":
            el = sh + [u(-0.03, 0.05) * h, side * 0.03 * h, -0.19 * h]
            ha = el + [u(0.0, 0.06) * h, side * u(0.0, 0.03) * h, -0.16 * h]
        elif pose == "forward":
            el = sh + [0.12 * h, side * 0.03 * h, -0.14 * h]
            ha = el + [0.15 * h, -side * u(0.0, 0.05) * h, u(-0.02, 0.08) * h]
        elif pose == "raised":
            el = sh + [u(-0.03, 0.06) * h, side * 0.06 * h, 0.17 * h]
            ha = el + [u(-0.03, 0.06) * h, side * u(-0.04, 0.04) * h, 0.15 * h]
        elif pose == "akimbo":
            el = sh + [-0.04 * h, side * 0.12 * h, -0.15 * h]
            ha = pelvis + [0.02 * h, side * 0.13 * h, 0.06 * h]
        else:
            el = sh + [0.0, side * 0.04 * h, -0.19 * h]
            ha = el + [0.12 * h, -side * 0.06 * h, 0.09 * h]
        limb(b, rng, sh, el, 0.045 * h, 0.036 * h, name="upper_arm")
        limb(b, rng, el, ha, 0.036 * h, 0.028 * h, name="forearm")
        b.blob(ha + (ha - el) / np.linalg.norm(ha - el) * 0.035 * h, [0.03 * h, 0.02 * h, 0.045 * h], rng, 1,
               rotation=surfaces.frame_from_z(ha - el), name="hand", amp=0.1)
        hands.append((ha, pose))
    # legs (contrapposto: one straight weight leg, one relaxed) or a robe down to the base
    if robed:
        b.blob([pelvis[0], pelvis[1], z0 + 0.27 * h], [0.16 * h, 0.17 * h, 0.29 * h], rng, 3, name="robe",
               amp=0.06, order=3, bumps=int(rng.integers(2, 6)), bump_amp=0.08, bump_width=0.25,
               deform=dict(taper=-u(0.15, 0.35)))
        b.box([pelvis[0], pelvis[1], z0 + 0.01 * h], [0.3 * h, 0.32 * h, 0.02 * h], "robe_hem")
    else:
        relaxed = rng.choice([-1, 1])
        for side in (1, -1):
            hip = pelvis + [0, side * 0.07 * h, -0.03 * h]
            if seated:
                knee = hip + [0.24 * h, side * 0.02 * h, 0.0]
                ankle = knee + [0.03 * h, 0, -0.22 * h]
            elif side == relaxed:
                knee = hip + [0.05 * h, side * 0.03 * h, -0.23 * h]
                ankle = np.array([hip[0] - u(0.0, 0.06) * h, hip[1] + side * 0.05 * h, z0 + 0.045 * h])
            else:
                knee = hip + [0.01 * h, side * 0.01 * h, -0.245 * h]
                ankle = np.array([hip[0], hip[1] + side * 0.01 * h, z0 + 0.045 * h])
            limb(b, rng, hip, knee, 0.07 * h, 0.05 * h, name="thigh")
            limb(b, rng, knee, ankle, 0.05 * h, 0.035 * h, name="shin")
            b.blob([ankle[0] + 0.04 * h, ankle[1], z0 + 0.02 * h], [0.07 * h, 0.035 * h, 0.025 * h], rng, 1,
                   name="foot", amp=0.08)
    # attribute in one hand: staff, torch, book, sword or shield
    ha, pose = hands[int(rng.integers(2))]
    attr = rng.choice(["none", "staff", "torch", "book", "shield"], p=[0.35, 0.2, 0.15, 0.15, 0.15])
    if attr == "staff":
        b.cylinder([ha[0], ha[1], z0 + 0.01 * h], [ha[0], ha[1], max(ha[2] + 0.25 * h, z0 + 1.05 * h)], 0.015 * h,
                   K=10, name="staff")
    elif attr == "torch":
        b.cylinder(ha - [0, 0, 0.06 * h], ha + [0, 0, 0.08 * h], 0.018 * h, 0.03 * h, K=10, name="torch")
        b.blob(ha + [0, 0, 0.13 * h], [0.04 * h, 0.04 * h, 0.07 * h], rng, 2, name="flame", amp=0.3, bumps=3)
    elif attr == "book":
        b.box(ha + [0.02 * h, 0, 0.0], [0.03 * h, 0.12 * h, 0.15 * h], "book")
    elif attr == "shield":
        b.superquadric(ha + [0.0, 0, -0.02 * h], [0.12 * h, 0.02 * h, 0.15 * h], uniform(rng, 0.3, 1.0), 1.0, 2,
                       rotation=surfaces.rotation_matrix([0, 0, 1], u(-0.5, 0.5)), name="shield")


def _quadruped(b, rng, z0, L, horse=False):
    """Four-legged animal along +x standing (or lying) on z0; returns its back height."""
    u = lambda a, c: uniform(rng, a, c)  # noqa: E731
    leg = L * (u(0.45, 0.6) if horse else u(0.25, 0.45))
    lying = (not horse) and rng.random() < 0.3
    if lying:
        leg = L * 0.06
    br = L * u(0.16, 0.22)
    zb = z0 + leg + br * 0.8
    b.blob([0, 0, zb], [L * 0.42, br * u(0.8, 1.0), br], rng, 3, name="body", amp=0.08,
           bumps=int(rng.integers(0, 3)), bump_amp=0.1)
    head_up = u(0.15, 0.45) * L if horse else u(0.03, 0.25) * L
    neck0 = np.array([L * 0.33, 0, zb + br * 0.3])
    neck1 = neck0 + [L * u(0.1, 0.2), u(-0.08, 0.08) * L, head_up]
    limb(b, rng, neck0, neck1, br * 0.65, br * 0.42, subdiv=3, name="neck")
    hd = np.array([u(0.12, 0.22) * L, u(-0.05, 0.05) * L, -u(0.0, 0.1) * L])
    limb(b, rng, neck1, neck1 + hd, br * 0.45, br * 0.25, subdiv=3, name="head", amp=0.1)
    for (sx, sy) in ((1, 1), (1, -1), (-1, 1), (-1, -1)):
        hip = np.array([sx * L * 0.3, sy * br * 0.55, zb - br * 0.3])
        if lying:
            paw = hip + [sx * 0.05 * L + 0.18 * L, 0, z0 + 0.04 * L - hip[2]]
            limb(b, rng, hip, paw, br * 0.35, br * 0.2, name="leg")
            continue
        raised = horse and sx > 0 and rng.random() < 0.35
        knee = hip + [u(-0.04, 0.04) * L + (0.12 * L if raised else 0), 0, -(zb - z0 - br * 0.3) * 0.5]
        foot = np.array([knee[0] + u(-0.03, 0.03) * L, hip[1], z0 + 0.02 * L])
        if raised:
            foot = knee + [0.02 * L, 0, -0.15 * L]
        limb(b, rng, hip, knee, br * 0.36, br * 0.22, name="leg")
        limb(b, rng, knee, foot, br * 0.22, br * 0.14, name="leg")
        if not raised:
            b.blob(foot + [0.01 * L, 0, 0.0], [0.05 * L, 0.04 * L, 0.025 * L], rng, 1, name="hoof", amp=0.05)
    tail = [[-L * 0.4, 0, zb + br * 0.2], [-L * 0.55, u(-0.1, 0.1) * L, zb - br * 0.2],
            [-L * 0.6, u(-0.2, 0.2) * L, max(zb - br * 1.5, z0 + 0.05 * L)]]
    b.tube(tail, [br * 0.15, br * 0.12, br * 0.05], K=8, name="tail", smooth=4)
    return zb + br


def _abstract(b, rng, z0, s):
    kind = rng.choice(["stack", "ring", "twist", "ribbon", "reclining"])
    u = lambda a, c: uniform(rng, a, c)  # noqa: E731
    first = len(b.parts)
    if kind == "stack":
        z = z0
        for k in range(int(rng.integers(3, 7))):
            r = s * u(0.12, 0.3)
            hz = r * u(0.5, 1.0)
            c = [u(-0.1, 0.1) * s, u(-0.1, 0.1) * s, z + hz * 0.9]
            if rng.random() < 0.5:
                b.blob(c, [r, r * u(0.6, 1.0), hz], rng, 3, name="stone", amp=0.15,
                       rotation=surfaces.rotation_matrix([0, 0, 1], u(0, np.pi)))
            else:
                b.superquadric(c, [r, r * u(0.6, 1.0), hz], u(0.3, 1.2), u(0.3, 1.2), 3, name="stone",
                               rotation=surfaces.rotation_matrix([0, 0, 1], u(0, np.pi)))
            z += 1.5 * hz
    elif kind == "ring":
        R, r = s * u(0.3, 0.45), s * u(0.07, 0.15)
        M, K = 48, 16
        t = np.arange(M) / M * 2 * np.pi
        rr = r * (1 + 0.5 * np.sin(t * int(rng.integers(1, 4)) + u(0, 6)) * u(0.3, 1.0))
        r_out = np.repeat(rr[:, None], K, 1) * (1 + 0.15 * np.cos(np.arange(K) / K * 2 * np.pi)[None])
        axis = [u(-0.3, 0.3), 1, u(-0.2, 0.2)] if rng.random() < 0.7 else [0.2, 0.1, 1.0]
        b.torus([0, 0, z0 + R + r * 1.4], R, 1.0, axis=axis, K=K, M=M, r_out=r_out, name="ring")
    elif kind == "twist":
        hgt = s * u(0.8, 1.3)
        V, F = surfaces.superquadric(u(0.4, 1.0), u(0.15, 0.5), 4)
        V = V * [s * u(0.12, 0.25), s * u(0.08, 0.18), hgt / 2]
        V = surfaces.deform(V, taper=u(-0.4, 0.3), twist=u(1.5, 4.0) * rng.choice([-1, 1]), bend=u(-0.4, 0.4))
        b.place(V, F, [0, 0, z0 + hgt / 2 - 0.02 * hgt], name="twisted_column")
    elif kind == "ribbon":
        pts = [[u(-0.3, 0.3) * s, u(-0.3, 0.3) * s, z0 + 0.02 * s]]
        for k in range(int(rng.integers(3, 6))):
            pts.append([u(-0.4, 0.4) * s, u(-0.4, 0.4) * s, z0 + u(0.3, 1.0) * s])
        pts.append([u(-0.3, 0.3) * s, u(-0.3, 0.3) * s, z0 + 0.02 * s])
        n = len(pts)
        radii = s * u(0.04, 0.08) * (1 + 0.4 * np.sin(np.linspace(0, np.pi * u(1, 3), n)))
        b.tube(pts, radii, K=12, name="ribbon", smooth=8)
    else:  # reclining figure: merging masses along x, resting on (sunk into) the base
        masses, x = [], 0.0
        for k in range(int(rng.integers(3, 6))):
            r = s * u(0.07, 0.14)
            rad = np.array([r * u(1.0, 1.8), r, r * u(0.6, 1.2)])
            masses.append((x, rad, u(0.0, 1.2) if k else 0.0))
            x += r * u(1.0, 1.6)
        for x, rad, lift in masses:
            b.blob([x - masses[-1][0] / 2, u(-0.06, 0.06) * s, z0 + rad[2] * (0.85 + lift)], rad, rng, 3,
                   name="mass", amp=0.2, bumps=2, rotation=surfaces.rotation_matrix([0, 1, 0], u(-0.6, 0.6)))
    # rest the sculpture on the base (sunk in slightly): rotations and noise move its bottom
    lowest = min(float(V[:, 2].min()) for V, _, _ in b.parts[first:])
    b.translate(first, [0.0, 0.0, z0 - 0.01 * s - lowest])


def build_statue(rng, kind=None):
    """Pedestal plus figure; see STATUE_KINDS."""
    b = Builder()
    if kind is None:  # the variant: forced by the caller, else the first draw from rng
        kind = draw_kind(rng, STATUE_KINDS, _STATUE_KIND_P)
    u = lambda a, c: uniform(rng, a, c)  # noqa: E731
    if kind == "standing":
        h = 1.0
        top = _pedestal(b, rng, h * u(0.35, 0.6), h * u(0.35, 0.6), h * u(0.15, 0.7))
        _figure(b, rng, top - 0.002, h)
    elif kind == "bust":
        hh = 1.0  # head+shoulders scale: the figure height it belongs to
        top = _pedestal(b, rng, hh * u(0.18, 0.26), hh * u(0.18, 0.26), hh * u(0.4, 0.9))
        V, F = surfaces.blob(rng, 3, amp=0.06)
        V = surfaces.clip_radial(V, [[0, 0, -1]], [0.35])  # flat base under the chest
        c = np.array([0, 0, top + 0.35 * 0.13 * hh - 0.003])
        b.place(V, F, c, [0.11 * hh, 0.21 * hh, 0.15 * hh], name="chest")
        limb(b, rng, c + [0, 0, 0.08 * hh], c + [0.005, 0, 0.18 * hh], 0.035 * hh, name="neck")
        b.blob(c + [0.01 * hh, 0, 0.25 * hh], [0.065 * hh, 0.055 * hh, 0.075 * hh], rng, 3, name="head",
               amp=0.1, bumps=int(rng.integers(2, 5)), bump_amp=0.12, bump_width=0.4,
               rotation=surfaces.rotation_matrix([0, 0, 1], u(-0.5, 0.5)))
    elif kind == "equestrian":
        L = 1.0
        top = _pedestal(b, rng, L * u(1.0, 1.3), L * u(0.4, 0.6), L * u(0.3, 0.9))
        back = _quadruped(b, rng, top - 0.002, L, horse=True)
        zr = back - 0.05 * L
        # rider: torso, head, arms; legs astride the horse
        b.blob([-0.02 * L, 0, zr + 0.2 * L], [0.08 * L, 0.11 * L, 0.17 * L], rng, 3, name="rider_torso", amp=0.07)
        b.blob([0.0, 0, zr + 0.44 * L], [0.055 * L, 0.05 * L, 0.065 * L], rng, 3, name="rider_head", amp=0.08)
        for side in (1, -1):
            hip = np.array([-0.02 * L, side * 0.08 * L, zr + 0.03 * L])
            knee = hip + [0.16 * L, side * 0.1 * L, -0.06 * L]
            limb(b, rng, hip, knee, 0.05 * L, 0.04 * L, name="rider_thigh")
            limb(b, rng, knee, knee + [-0.03 * L, 0, -0.2 * L], 0.04 * L, 0.03 * L, name="rider_shin")
            sh = np.array([0.0, side * 0.12 * L, zr + 0.32 * L])
            salute = 0.25 * L if side > 0 and rng.random() < 0.4 else 0.0  # one arm raised
            el = sh + [u(0.02, 0.12) * L, side * 0.03 * L, -0.12 * L + salute]
            limb(b, rng, sh, el, 0.035 * L, 0.03 * L, name="rider_arm")
            limb(b, rng, el, el + [0.13 * L, -side * 0.04 * L, 0.02 * L], 0.03 * L, 0.025 * L, name="rider_arm")
    elif kind == "animal":
        L = 1.0
        top = _pedestal(b, rng, L * u(0.9, 1.2), L * u(0.4, 0.6), L * u(0.2, 0.6))
        _quadruped(b, rng, top - 0.002, L)
    else:
        s = 1.0
        top = _pedestal(b, rng, s * u(0.4, 0.8), s * u(0.4, 0.8), s * u(0.05, 0.5))
        _abstract(b, rng, top - 0.002, s)
    return b
