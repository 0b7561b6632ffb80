"""Ground vehicles: the train class (rail cars on bogies) and the car class (sedans,
hatchbacks, SUVs, vans, pickups, sports cars, buses, lorries)."""

import math

import numpy as np

from . import surfaces
from .builder import Builder, draw_kind, uniform


def _rail_car_section(w, h, roof_h, n_arc=11, chamfer=0.08):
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


def build_train(rng, K=28):
    b = Builder()
    n_cars = int(rng.integers(1, 5))
    lens = rng.uniform(0.8, 1.2, n_cars)
    lens[0] *= uniform(rng, 0.9, 1.15)
    gap = uniform(rng, 0.015, 0.03)
    total = lens.sum() + gap * (n_cars - 1)
    lens = lens / total  # total length 1
    gap = gap / total
    W = float(np.mean(lens)) * uniform(rng, 0.13, 0.17)  # car width ~3 m for ~20 m cars
    Hc = W * uniform(rng, 1.15, 1.35)
    roof_h = W * uniform(rng, 0.12, 0.25)
    wr = uniform(rng, 0.10, 0.14) * Hc  # wheel radius
    floor = 2.0 * wr
    sec = _rail_car_section(W, Hc, roof_h)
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
                nl = uniform(rng, 0.25, 0.4) * Lc
                rings = [ring(x0)]
                for t in np.linspace(0, 1, 7)[:-1]:
                    s = 1 - t ** 2.2
                    rings.append(ring(x1 - nl + t * nl, 0.25 + 0.75 * math.sqrt(s), 0.2 + 0.8 * s ** 0.7))
                rings.append(ring(x1, 0.22, 0.18))
                b.loft(rings, name="loco_body")
            else:
                nl = uniform(rng, 0.08, 0.14) * Lc
                rings = [ring(x0), ring(x1 - nl), ring(x1 - nl * 0.3, 0.98, 0.85), ring(x1, 0.95, 0.75)]
                b.loft(rings, name="loco_body")
                # cab windscreen block
                b.box([x1 - nl - 0.02 * Lc, 0, floor + Hc + 0.02 * Hc], [0.12 * Lc, W * 0.8, 0.1 * Hc],
                      "cab_roof_unit", top_scale=(0.7, 0.9))
            if rng.random() < 0.6:  # pantograph (asymmetric: only one, off centre along x)
                px = x0 + Lc * uniform(rng, 0.2, 0.5)
                top = floor + Hc
                b.box([px, 0, top + 0.01 * Hc], [0.08 * Lc, W * 0.5, 0.02 * Hc], "panto_base")
                b.oriented_box([px - 0.03 * Lc, 0, top + 0.02 * Hc], [px + 0.03 * Lc, 0, top + 0.25 * Hc],
                               0.004, W * 0.05, up=[0, 1, 0], name="panto_arm")
                b.box([px + 0.03 * Lc, 0, top + 0.26 * Hc], [0.015, W * 0.7, 0.01 * Hc], "panto_head")
        elif i == n_cars - 1 and streamlined and n_cars > 1:
            nl = uniform(rng, 0.2, 0.3) * Lc
            rings = [ring(x0, 0.22, 0.18)]
            for t in np.linspace(0, 1, 7)[1:]:
                s = 1 - (1 - t) ** 2.2
                rings.append(ring(x0 + t * nl, 0.25 + 0.75 * math.sqrt(s), 0.2 + 0.8 * s ** 0.7))
            rings.append(ring(x1))
            b.loft(rings, name="tail_car_body")
        else:
            b.loft([ring(x0), ring(x1)], name="car_body")
            if rng.random() < 0.5:  # roof unit off centre (asymmetric)
                ux = x0 + Lc * uniform(rng, 0.15, 0.85)
                b.box([ux, uniform(rng, -0.15, 0.15) * W, floor + Hc + 0.02 * Hc],
                      [uniform(rng, 0.08, 0.2) * Lc, 0.5 * W, 0.06 * Hc], "roof_unit", top_scale=(0.9, 0.9))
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


# --------------------------------------------------------------------------------------
# Cars
# --------------------------------------------------------------------------------------

CAR_KINDS = ("sedan", "hatchback", "suv", "van", "pickup", "sports", "bus", "lorry")
_CAR_KIND_P = (0.17, 0.14, 0.16, 0.12, 0.12, 0.1, 0.09, 0.1)


def _rounded_section(w, z0, z1, r_bot, r_top, top_scale=1.0, nc=4):
    """(y, z) section of a body: rectangle w x (z1 - z0) with rounded corners, the top
    narrowed by top_scale (tumblehome); counter-clockwise about +x, 4 * nc points."""
    h = z1 - z0
    r_top = min(r_top, 0.45 * w, 0.6 * h)
    r_bot = max(min(r_bot, 0.45 * w, 0.9 * h - r_top), 1e-3 * h)
    pts = []
    for (cy, cz, r), a0 in (((w / 2 - r_bot, z0 + r_bot, r_bot), -90), ((w / 2 - r_top, z1 - r_top, r_top), 0),
                            ((-w / 2 + r_top, z1 - r_top, r_top), 90), ((-w / 2 + r_bot, z0 + r_bot, r_bot), 180)):
        for a in np.radians(np.linspace(a0, a0 + 90, nc)):
            pts.append((cy + r * math.cos(a), cz + r * math.sin(a)))
    P = np.array(pts)
    P[:, 0] *= 1 + (top_scale - 1) * (P[:, 1] - z0) / h
    return P


def _chaikin(P, iters=2):
    """Corner-cutting smoothing of an open polyline (keeps both end points)."""
    P = np.asarray(P, float)
    for _ in range(iters):
        Q = [P[0]]
        for a, c in zip(P[:-1], P[1:]):
            Q += [0.75 * a + 0.25 * c, 0.25 * a + 0.75 * c]
        Q.append(P[-1])
        P = np.array(Q)
    return P


def _profile(ctrl, x, iters=2):
    """Height at x of the smoothed polyline through control points (x_i, z_i)."""
    P = _chaikin(sorted(ctrl), iters)
    return np.interp(x, P[:, 0], P[:, 1])


def _wheel(b, x, y, z, r, width, side, K=20, hub=True):
    """Tyre with rounded shoulders (revolved along y) and a hub cap on the outer face."""
    prof = [(0, 0.86 * r, 0.86 * r), (0.12 * width, 0.97 * r, 0.97 * r), (0.3 * width, r, r),
            (0.7 * width, r, r), (0.88 * width, 0.97 * r, 0.97 * r), (width, 0.86 * r, 0.86 * r)]
    b.revolve([x, y - side * width / 2, z], [0, side, 0], prof, K, "tyre")
    if hub:
        b.cylinder([x, y + side * (width / 2 - 0.01 * r), z], [x, y + side * (width / 2 + 0.04 * r), z],
                   0.55 * r, 0.45 * r, K=K, name="hub")


def _car_body(b, xs, width, z_bot, z_top, r_bot, r_top, top_scale, name):
    """Loft of rounded sections along x (rear to front)."""
    rings = []
    for x, w, z0, z1 in zip(xs, width, z_bot, z_top):
        sec = _rounded_section(w, z0, z1, r_bot, r_top, top_scale)
        rings.append(np.c_[np.full(len(sec), x), sec])
    return b.loft(rings, name=name)


def _stations(x0, x1, extra, n=28, min_gap=0.01):
    xs = np.unique(np.concatenate([np.linspace(x0, x1, n), np.clip(extra, x0, x1)]))
    keep = [xs[0]]
    for x in xs[1:]:
        if x - keep[-1] >= min_gap:
            keep.append(x)
    keep[-1] = x1
    return np.array(keep)


def _car_params(kind, rng):
    """Dimensions in metres; x from 0 (rear bumper) to L (front bumper)."""
    u = lambda a, c: uniform(rng, a, c)  # noqa: E731
    if kind == "bus":
        L, W = u(9, 13), u(2.4, 2.55)
        p = dict(L=L, W=W, rw=u(0.48, 0.54), clear=u(0.3, 0.4), belt=u(1.1, 1.4), roof=u(2.9, 3.4),
                 nose=u(1.0, 1.4), deck=None, ws=L - u(0.02, 0.3), roof_front=L - u(0.25, 0.6),
                 roof_rear=u(0.1, 0.4), rear=0.0, axles=[L - u(2.3, 2.8), u(2.5, 3.4)],
                 r_top=u(0.1, 0.35), r_bot=0.08, tumble=u(0.95, 0.99), end_round=u(0.1, 0.25),
                 gh_width=0.995)
        if L > 11.5 and rng.random() < 0.6:
            p["axles"].append(p["axles"][1] + 1.4)
        return p
    if kind in ("sedan", "sports", "hatchback"):
        L = {"sedan": u(4.3, 5.1), "sports": u(4.2, 4.7), "hatchback": u(3.6, 4.3)}[kind]
        W = u(1.7, 1.95)
        roof = {"sedan": u(1.38, 1.5), "sports": u(1.1, 1.27), "hatchback": u(1.42, 1.56)}[kind]
        belt = roof * u(0.6, 0.68)
        wb = L * u(0.58, 0.64)
        xf = L - u(0.75, 1.0) * L / 4.6
        p = dict(L=L, W=W, rw=u(0.3, 0.35), clear=u(0.11, 0.17), belt=belt, roof=roof,
                 nose=belt * u(0.7, 0.85), axles=[xf, xf - wb], r_top=u(0.08, 0.18), r_bot=0.06,
                 tumble=u(0.76, 0.88), end_round=u(0.25, 0.45), gh_width=u(0.92, 0.96))
        hood = L * (u(0.26, 0.32) if kind != "hatchback" else u(0.2, 0.26))
        if kind == "sports":
            hood = L * u(0.33, 0.4)
        p["ws"] = L - hood
        p["roof_front"] = p["ws"] - u(0.65, 0.9) * (1.2 if kind == "sports" else 1.0)
        if kind == "hatchback":
            p.update(deck=None, rear=u(0.0, 0.1), roof_rear=u(0.35, 0.6))
        else:
            trunk = L * u(0.18, 0.24)
            p.update(deck=belt * u(1.0, 1.06), rear=trunk, roof_rear=trunk + u(0.5, 0.8))
            if kind == "sports" and rng.random() < 0.5:  # fastback
                p.update(rear=trunk * 0.4, roof_rear=p["roof_front"] - u(0.4, 0.7))
        return p
    # suv, van, pickup, lorry cab
    L = {"suv": u(4.3, 5.0), "van": u(4.6, 6.0), "pickup": u(5.0, 5.9), "lorry": u(2.1, 2.6)}[kind]
    W = u(1.8, 2.0) if kind != "lorry" else u(2.35, 2.55)
    roof = {"suv": u(1.62, 1.85), "van": u(1.9, 2.6), "pickup": u(1.75, 1.95), "lorry": u(2.9, 3.6)}[kind]
    rw = {"suv": u(0.35, 0.41), "van": u(0.32, 0.37), "pickup": u(0.37, 0.42), "lorry": u(0.5, 0.55)}[kind]
    belt = roof * (u(0.55, 0.62) if kind != "van" else u(0.45, 0.52))
    hood = {"suv": u(0.85, 1.15), "van": u(0.3, 0.8), "pickup": u(1.2, 1.5), "lorry": u(0.0, 0.1)}[kind]
    p = dict(L=L, W=W, rw=rw, clear=u(0.18, 0.26) if kind != "lorry" else 0.9, belt=belt, roof=roof,
             nose=belt * u(0.8, 0.95), ws=L - hood, r_top=u(0.05, 0.14), r_bot=0.06,
             tumble=u(0.84, 0.92) if kind != "lorry" else u(0.92, 0.97), end_round=u(0.1, 0.3),
             deck=None, gh_width=u(0.94, 0.98))
    p["roof_front"] = p["ws"] - (u(0.5, 0.8) if kind != "van" else u(0.6, 1.1))
    p["rear"] = 0.0
    p["roof_rear"] = u(0.05, 0.25)
    p["axles"] = [L - hood - u(0.1, 0.3), u(0.8, 1.05)] if kind != "lorry" else [L * 0.55]
    if kind == "van":
        p["axles"] = [L - u(0.8, 1.0), u(0.8, 1.2)]
    if kind == "pickup":
        p["cab_rear"] = L * u(0.4, 0.5)
        p["roof_rear"] = p["cab_rear"] + u(0.1, 0.2)
        p["rear"] = p["cab_rear"]
        p["axles"] = [L - u(0.9, 1.1), u(0.9, 1.3)]
    return p


def _car_lower_body(b, rng, p, x_off, bed_floor=None):
    """Lower body from rear to front with wheel arches cut into the floor line."""
    L, W, rw = p["L"], p["W"], p["rw"]
    ra = rw * 1.1
    extra = []
    for xa in p["axles"]:
        extra += list(xa + ra * np.linspace(-1, 1, 11))
    extra += list(np.linspace(0, 0.4, 4)) + list(L - np.linspace(0, 0.4, 4))
    xs = _stations(0.0, L, extra, n=int(max(20, L * 5)) if L < 7 else 36)
    front = p["ws"]
    top_ctrl = [(0.0, (p["deck"] or p["belt"]) * 0.93), (0.25, p["deck"] or p["belt"]),
                (front, p["belt"]), (L - 0.15, p["nose"]), (L, p["nose"] * 0.93)]
    if p["deck"]:
        top_ctrl.append((p["rear"], p["deck"]))
    if bed_floor is not None:
        top_ctrl = [(0.0, bed_floor), (p["cab_rear"] - 0.05, bed_floor), (p["cab_rear"] + 0.05, p["belt"]),
                    (front, p["belt"]), (L - 0.15, p["nose"]), (L, p["nose"] * 0.93)]
    z_top = _profile(top_ctrl, xs, iters=2 if bed_floor is None else 1)
    z_bot = p["clear"] + 0.12 * np.clip(1 - xs / 0.6, 0, 1) + 0.15 * np.clip((xs - (L - 0.7)) / 0.7, 0, 1)
    for xa in p["axles"]:
        d = np.abs(xs - xa)
        arch = rw + np.sqrt(np.clip(ra * ra - d * d, 0, None))
        z_bot = np.where(d < ra, np.maximum(z_bot, arch), z_bot)
    z_bot = np.minimum(z_bot, z_top - 0.12 * p["belt"])
    s = np.abs(xs - L / 2) / (L / 2)
    e = 6 if L < 7 else 14
    width = W * (1 - p["end_round"] * surfaces.power(s, e))
    _car_body(b, xs + x_off, width, z_bot, z_top, p["r_bot"], min(p["r_top"], 0.1), 0.98,
              "body")
    # floor pan between the wheels: the arches only cut the outer parts of the body
    b.box([x_off + L / 2, 0, p["clear"] + 0.1 * p["belt"]], [L * 0.9, W * 0.5, 0.2 * p["belt"]],
          "floor_pan")


def _car_greenhouse(b, p, x_off, x_back):
    """Cabin / window band above the belt, from the windscreen base back to x_back."""
    front, belt, roof = p["ws"], p["belt"], p["roof"]
    crown = 0.02 * roof
    ctrl = [(x_back, belt + 0.04), (p["roof_rear"], roof), ((p["roof_rear"] + p["roof_front"]) / 2, roof + crown),
            (p["roof_front"], roof), (front, belt + 0.04)]
    if p["rear"] <= 0.05:  # hatch / van / bus: near vertical rear
        ctrl[0] = (x_back, roof * 0.85 if p["roof_rear"] < 0.35 else belt + 0.04)
    xs = np.linspace(x_back, front, 16)
    z1 = _profile(ctrl, xs, iters=2)
    z0 = np.full_like(xs, belt - 0.05)
    s = np.abs(xs - (x_back + front) / 2) / ((front - x_back) / 2)
    width = p["W"] * p["gh_width"] * (1 - 0.06 * surfaces.power(s, 4))
    _car_body(b, xs + x_off, width, z0, np.maximum(z1, belt + 0.02), 0.01, p["r_top"],
              p["tumble"], "cabin")


def _car_details(b, rng, p, kind, x_off):
    L, W, rw = p["L"], p["W"], p["rw"]
    yw = W / 2 - 0.14 * W if kind not in ("bus", "lorry") else W / 2 - 0.2 * W
    tw = 0.12 * W if kind not in ("bus", "lorry") else 0.14 * W
    for i, xa in enumerate(p["axles"]):
        for side in (1, -1):
            _wheel(b, xa + x_off, side * (yw + tw / 2), rw, rw, tw, side,
                   hub=not (kind == "lorry" and i > 0))
            if kind == "lorry" and i > 0:  # twin tyres on driven axles
                _wheel(b, xa + x_off, side * (yw - tw / 2 - 0.01), rw, rw, tw, side, hub=False)
    # mirrors at the A pillars
    mx = p["ws"] - 0.1 + x_off
    for side in (1, -1):
        b.box([mx, side * (W / 2 + 0.03), p["belt"] + 0.06], [0.1, 0.14, 0.12], "mirror",
              top_scale=(0.8, 1.0))
    # head and tail lamps, slightly proud of the body ends
    for side in (1, -1):
        b.box([L + x_off - 0.02, side * W * 0.33, p["nose"] * 0.82], [0.06, W * 0.2, 0.1], "headlamp")
        zt = (p["deck"] or p["belt"]) * 0.88 if kind != "lorry" else 1.0
        xt = x_off + 0.02 if kind != "lorry" else 0.0  # a lorry's rear is at x = 0
        b.box([xt, side * W * 0.36, zt], [0.06, W * 0.14, 0.12], "tail_lamp")


def _car_extras(b, rng, p, kind, x_off):
    """Optional spoiler, roof rack, roof box, spare wheel, antenna, exhaust, tow bar."""
    L, W, roof = p["L"], p["W"], p["roof"]
    if kind in ("sedan", "sports", "hatchback") and rng.random() < (0.7 if kind == "sports" else 0.3):
        if p["deck"]:
            xs, zs = x_off + 0.2, p["deck"]
        else:
            xs, zs = x_off + p["roof_rear"] - 0.05, roof - 0.03
        h = uniform(rng, 0.06, 0.2)
        for side in (1, -1):
            b.box([xs + 0.05, side * W * 0.3, zs + h / 2], [0.1, 0.04, h + 0.04], "spoiler_strut")
        b.wing([xs + 0.2, -W * 0.45, zs + h], [0, 1, 0], [0, 0, 1], W * 0.9, 0.25, 0.25,
               t_root=0.1, sweep_le=0.0, name="spoiler")
    roofed = kind in ("suv", "van", "hatchback", "sedan") and rng.random() < 0.4
    if roofed:
        x0, x1 = x_off + p["roof_rear"] + 0.1, x_off + p["roof_front"] - 0.1
        for side in (1, -1):
            b.oriented_box([x0, side * W * 0.36, roof + 0.05], [x1, side * W * 0.36, roof + 0.05], 0.04, 0.04,
                           name="roof_rail")
        for f in np.linspace(0.2, 0.8, int(rng.integers(2, 4))):
            xc = x0 + f * (x1 - x0)
            b.oriented_box([xc, -W * 0.4, roof + 0.09], [xc, W * 0.4, roof + 0.09], 0.04, 0.03,
                           up=[0, 0, 1], name="cross_bar")
        if rng.random() < 0.6:  # roof box, often off centre
            bl = uniform(rng, 0.4, 0.75) * (x1 - x0)
            bx = x0 + bl / 2 + rng.random() * (x1 - x0 - bl)
            b.rounded_box([bx, uniform(rng, -0.1, 0.1) * W, roof + 0.24],
                          [bl, W * uniform(rng, 0.45, 0.65), 0.28], 0.08, n_flat=(3, 2, 1), n_band=2, name="roof_box")
    if kind == "suv" and rng.random() < 0.5:  # spare wheel on the tailgate, often off centre
        r = p["rw"]
        b.revolve([x_off + 0.02, uniform(rng, -0.15, 0.15), p["belt"] * 1.05], [-1, 0, 0],
                  [(0, 0.8 * r, 0.8 * r), (0.05, r, r), (0.17, r, r), (0.22, 0.8 * r, 0.8 * r)], 20,
                  "spare_wheel")
    if rng.random() < 0.5:  # antenna on one side
        ax = x_off + uniform(rng, 0.1, 0.9) * L
        side = rng.choice([-1, 1])
        base = roof if p["roof_rear"] < ax - x_off < p["roof_front"] else p["belt"]
        b.cylinder([ax, side * W * 0.3, base - 0.02], [ax, side * W * 0.3, base + uniform(rng, 0.2, 0.6)],
                   0.008, 0.004, K=6, name="antenna")
    side = rng.choice([-1, 1])  # exhaust on one side
    b.cylinder([x_off + 0.25, side * W * 0.3, p["clear"] + 0.05], [x_off - 0.05, side * W * 0.3, p["clear"] + 0.05],
               0.04, K=10, name="exhaust")
    if kind in ("suv", "pickup", "van") and rng.random() < 0.4:
        b.box([x_off - 0.08, 0, p["clear"] + 0.12], [0.2, 0.08, 0.08], "tow_bar")


def _pickup_bed(b, rng, p, x_off, floor):
    W, belt = p["W"], p["belt"]
    x1 = p["cab_rear"]
    t = 0.06
    for side in (1, -1):
        b.box([x_off + x1 / 2, side * (W / 2 - t / 2 - 0.02), (floor + belt) / 2 + 0.01],
              [x1 - 0.02, t, belt - floor + 0.02], "bed_side")
    b.box([x_off + t / 2 + 0.01, 0, (floor + belt) / 2 + 0.01], [t, W - 0.06, belt - floor + 0.02], "tailgate")
    if rng.random() < 0.3:
        b.box([x_off + x1 / 2, 0, belt + 0.02], [x1 - 0.02, W - 0.04, 0.04], "tonneau_cover")
    else:
        for _ in range(int(rng.integers(0, 4))):  # load: a few crates, anywhere in the bed
            s = rng.uniform(0.3, 0.7, 3)
            cx = x_off + uniform(rng, 0.1 + s[0] / 2, x1 - 0.1 - s[0] / 2)
            cy = uniform(rng, -1, 1) * max(W / 2 - 0.12 - s[1] / 2, 0)
            b.box([cx, cy, floor + s[2] / 2], s, "cargo")
        if rng.random() < 0.3:  # roll bar
            for side in (1, -1):
                b.cylinder([x_off + x1 - 0.12, side * W * 0.42, belt - 0.02],
                           [x_off + x1 - 0.12, side * W * 0.36, p["roof"] - 0.05], 0.035, K=10, name="roll_bar")
            b.cylinder([x_off + x1 - 0.12, -W * 0.38, p["roof"] - 0.07],
                       [x_off + x1 - 0.12, W * 0.38, p["roof"] - 0.07], 0.035, K=10, name="roll_bar")


def _bus_details(b, rng, p, x_off):
    """Window band, doors on the kerb side (+y: asymmetric), roof units."""
    L, W, belt, roof = p["L"], p["W"], p["belt"], p["roof"]
    n_win = int(L / uniform(rng, 1.1, 1.6))
    wl = (L - 1.5) / n_win
    for side in (1, -1):
        for i in range(n_win):
            xc = x_off + 0.6 + (i + 0.5) * wl
            b.box([xc, side * W / 2 * 0.985, (belt + roof) / 2 + 0.05], [wl * 0.85, 0.03, (roof - belt) * 0.55],
                  "window")
    for xd in sorted({L - 1.0, L * uniform(rng, 0.4, 0.55)}):
        b.box([x_off + xd, W / 2 * 0.99, (p["clear"] + roof) / 2 - 0.1], [1.1, 0.04, roof - p["clear"] - 0.5],
              "door")
    for _ in range(int(rng.integers(1, 4))):
        ul = uniform(rng, 0.8, 2.5)
        b.rounded_box([x_off + uniform(rng, 0.2, 0.8) * L, uniform(rng, -0.1, 0.1), roof + 0.12],
                      [ul, W * uniform(rng, 0.4, 0.7), 0.26], 0.08, n_flat=(3, 2, 1), n_band=2,
                      name="roof_unit")


def _lorry(b, rng, p):
    """Cab (car-like body with a flat nose) on a chassis, 1-3 rear axles, a cargo body."""
    L_total = uniform(rng, 7.0, 12.0)
    cab = p["L"]
    x_off = L_total - cab  # cab at the front
    rw = p["rw"]
    W = p["W"]
    n_rear = int(rng.integers(1, 4))
    x_r = uniform(rng, 1.2, 2.2)
    p["axles"] = [x_off + cab * 0.55 - x_off] + [x_r + 1.35 * k - x_off for k in range(n_rear)]
    _car_lower_body(b, rng, p, x_off)
    _car_greenhouse(b, p, x_off, 0.0)
    for side in (1, -1):  # chassis rails
        b.box([L_total / 2, side * W * 0.3, rw * 1.6], [L_total - 0.2, 0.15, 0.3], "chassis_rail")
    cargo = rng.choice(["box", "tank", "flatbed", "tipper"], p=[0.45, 0.2, 0.2, 0.15])
    c0, c1 = 0.1, x_off - uniform(rng, 0.2, 0.6)
    z0 = rw * 1.6 + 0.15
    cw = W * uniform(rng, 0.98, 1.02)
    if cargo == "box":
        ch = uniform(rng, 2.4, 3.0)
        b.rounded_box([(c0 + c1) / 2, 0, z0 + ch / 2], [c1 - c0, cw, ch], 0.06, n_flat=(6, 3, 3),
                      n_band=2, name="cargo_box")
        if rng.random() < 0.5:  # refrigeration unit on the front wall
            b.rounded_box([c1 + 0.15, 0, z0 + ch - 0.5], [0.3, cw * 0.7, 0.8], 0.05, n_flat=(1, 2, 2),
                          n_band=2, name="reefer_unit")
    elif cargo == "tank":
        r = uniform(rng, 0.9, 1.15)
        ln = c1 - c0
        prof = [(0, 0, 0)] + [(r * 0.5 * (1 - math.cos(t)), r * math.sin(t), r * math.sin(t) * 0.9)
                              for t in np.linspace(0.35, np.pi / 2, 4)]
        prof += [(ln - a, rr, rb) for a, rr, rb in prof[::-1]]
        b.revolve([c0, 0, z0 + r * 0.9], [1, 0, 0], prof, 28, "tank", up=[0, 0, 1])
        for f in np.linspace(0.15, 0.85, 3):
            b.box([c0 + f * ln, 0, z0 + 0.2], [0.3, cw * 0.6, 0.4], "tank_saddle")
        b.box([c0 + ln * uniform(rng, 0.3, 0.7), 0, z0 + 2 * r * 0.9 + 0.05], [ln * 0.4, 0.5, 0.1], "walkway")
    else:
        b.box([(c0 + c1) / 2, 0, z0 + 0.1], [c1 - c0, cw, 0.2], "deck")
        if cargo == "tipper":
            h = uniform(rng, 1.0, 1.6)
            b.box([(c0 + c1) / 2, 0, z0 + 0.2 + h / 2], [c1 - c0, cw, h], "tipper_body",
                  top_scale=(1.03, 1.08))
        else:
            x = c0 + 0.1
            while x < c1 - 0.8:  # crates / pallets of random sizes
                s = rng.uniform([0.8, 0.8, 0.5], [2.2, cw - 0.1, 1.8])
                s[0] = min(s[0], c1 - 0.05 - x)
                b.box([x + s[0] / 2, uniform(rng, -1, 1) * (cw - s[1]) / 2, z0 + 0.2 + s[2] / 2], s, "crate")
                x += s[0] + uniform(rng, 0.05, 0.4)
    side = rng.choice([-1, 1])  # fuel tank and exhaust stack on one side
    b.cylinder([x_off + 0.2, side * W * 0.42, rw * 1.3], [x_off + 1.2, side * W * 0.42, rw * 1.3], 0.3,
               K=16, name="fuel_tank")
    if rng.random() < 0.6:
        b.cylinder([x_off - 0.05, -side * W * 0.4, 1.0], [x_off - 0.05, -side * W * 0.4, p["roof"] + 0.4],
                   0.08, K=10, name="exhaust_stack")
    if rng.random() < 0.5:  # roof deflector
        b.box([x_off + p["roof_rear"] + 0.5, 0, p["roof"] + 0.25], [0.9, W * 0.9, 0.5], "deflector",
              top_scale=(0.3, 0.95), top_shift=(-0.3, 0))
    return x_off


def build_car(rng, kind=None):
    """Road vehicle along +x: lower body loft with wheel arches, greenhouse, wheels."""
    b = Builder()
    if kind is None:  # the variant: forced by the caller, else the first draw from rng
        kind = draw_kind(rng, CAR_KINDS, _CAR_KIND_P)
    p = _car_params(kind, rng)
    if kind == "lorry":
        x_off = _lorry(b, rng, p)
        _car_details(b, rng, p, kind, x_off)
        return b
    x_off = -p["L"] / 2
    bed_floor = p["belt"] - uniform(rng, 0.35, 0.5) if kind == "pickup" else None
    _car_lower_body(b, rng, p, x_off, bed_floor)
    x_back = p["rear"] if kind != "pickup" else p["cab_rear"]
    _car_greenhouse(b, p, x_off, x_back)
    _car_details(b, rng, p, kind, x_off)
    if kind == "pickup":
        _pickup_bed(b, rng, p, x_off, bed_floor)
    if kind == "bus":
        _bus_details(b, rng, p, x_off)
    _car_extras(b, rng, p, kind, x_off)
    return b
