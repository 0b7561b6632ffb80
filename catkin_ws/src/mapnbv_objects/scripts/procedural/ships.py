"""Watercraft class: cargo ship, tanker, warship, passenger ship."""

import math

import numpy as np

from .builder import Builder, uniform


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


def build_watercraft(rng, K=20):
    b = Builder()
    kind = rng.choice(["cargo", "tanker", "warship", "passenger"], p=[0.35, 0.2, 0.25, 0.2])
    L = 1.0
    B = uniform(rng, 0.12, 0.18) * L
    D = B * uniform(rng, 0.45, 0.7)
    sec = _hull_section(B, D, deadrise=0.05 * D, n=9)
    x_st, x_bow = -L / 2, L / 2
    bow_len = uniform(rng, 0.18, 0.3) * L
    stern_len = uniform(rng, 0.08, 0.15) * L
    sheer = uniform(rng, 0.0, 0.25) * D
    rings = []
    rake = uniform(rng, 0.03, 0.08) * L  # stem rake: the bow top leans forward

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
        bx = x_st + stern_len + uniform(rng, 0.02, 0.08)
        z = deck
        lx = uniform(rng, 0.07, 0.12)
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
                vx, vy = uniform(rng, -0.2, 0.3), uniform(rng, -0.35, 0.35) * B
                b.cylinder([vx, vy, deck - 0.002], [vx, vy, deck + 0.02], 0.006, K=8, name="vent")
            b.cylinder([x_bow - bow_len * 0.8, 0, deck], [x_bow - bow_len * 0.8, 0, deck + 0.12], 0.005,
                       K=8, name="fore_mast")
    elif kind == "warship":
        xc = uniform(rng, -0.05, 0.08)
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
        b.ellipsoid([xc + uniform(rng, -0.08, 0.08), rng.choice([-1, 1]) * B * 0.2, z + 0.015],
                    [0.015, 0.015, 0.015], K=12, rings=6, name="radome")
    else:  # passenger
        z = deck
        n_lv = int(rng.integers(3, 7))
        xc = uniform(rng, -0.05, 0.05)
        lx = 0.65 * L
        for lvl in range(n_lv):
            lx *= uniform(rng, 0.85, 0.97)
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
