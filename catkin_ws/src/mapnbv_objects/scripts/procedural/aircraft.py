"""Airplane class: airliners (wing / rear engines, prop nose, T-tail) and fighters."""

import math

import numpy as np

from .builder import Builder, uniform


def build_airplane(rng, K=28):
    b = Builder()
    L = 1.0
    R = uniform(rng, 0.035, 0.06)
    military = rng.random() < 0.3
    nose_len = uniform(rng, 0.08, 0.15)
    tail_len = uniform(rng, 0.22, 0.3)
    up_sweep = uniform(rng, 0.3, 0.7) * R
    end_r = 0.2
    if military:  # fighter: long pointed nose, straight tail ending in a nozzle
        R = uniform(rng, 0.05, 0.065)
        nose_len = uniform(rng, 0.2, 0.28)
        tail_len = uniform(rng, 0.1, 0.15)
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
    semi = uniform(rng, 0.38, 0.55) * L
    c_root = uniform(rng, 0.14, 0.22) * L
    taper = uniform(rng, 0.22, 0.5)
    sweep = math.radians(uniform(rng, 0.0, 38.0) if not military else uniform(rng, 30, 50))
    dihedral = math.radians(uniform(rng, 0.0, 6.0))
    high_wing = rng.random() < 0.25
    wz = 0.6 * R if high_wing else -0.45 * R
    wx = uniform(rng, 0.0, 0.12) * L + c_root / 2  # leading edge x at root
    if military:  # low aspect ratio, highly swept, mid-mounted, placed aft
        semi = uniform(rng, 0.24, 0.33) * L
        c_root = uniform(rng, 0.3, 0.4) * L
        taper = uniform(rng, 0.12, 0.3)
        wz = 0.0
        dihedral = math.radians(uniform(rng, -3.0, 0.0))
        wx = uniform(rng, -0.35, -0.28) * L + c_root
    def main_wing(sign):
        return b.wing([wx, 0.0, wz], [0, sign, 0], [0, 0, 1], semi, c_root, c_root * taper,
                      sweep_le=semi * math.tan(sweep), t_root=0.13, t_tip=0.10,
                      tip_offset=semi * math.tan(dihedral), n_af=13, sections=4, name="wing")
    main_wing(1)
    main_wing(-1)

    # tail
    xt = xn - L + 0.02 * L  # tail end x
    t_tail = rng.random() < 0.25 and not military
    v_h = uniform(rng, 0.11, 0.17) * L
    v_cr = uniform(rng, 0.12, 0.18) * L
    v_ct = v_cr * uniform(rng, 0.35, 0.6)
    v_sweep = v_h * math.tan(math.radians(uniform(rng, 25, 45)))
    v_le = xt + v_cr + 0.02 * L
    z_top = up_sweep * 0.6
    if military and rng.random() < 0.6:  # twin canted fins
        cant = math.radians(uniform(rng, 10, 25))
        v_h *= 0.8
        for sgn in (1, -1):
            b.wing([v_le, sgn * 0.6 * R, 0.6 * R], [0, sgn * math.sin(cant), math.cos(cant)],
                   [0, math.cos(cant), -sgn * math.sin(cant)], v_h, v_cr, v_ct, sweep_le=v_sweep,
                   t_root=0.08, name="fin")
    else:
        b.wing([v_le, 0, z_top], [0, 0, 1], [0, 1, 0], v_h, v_cr, v_ct, sweep_le=v_sweep,
               t_root=0.10, name="fin")
    h_semi = uniform(rng, 0.11, 0.18) * L
    h_cr = uniform(rng, 0.08, 0.12) * L
    h_sweep = h_semi * math.tan(math.radians(uniform(rng, 15, 38)))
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
    e_r = uniform(rng, 0.35, 0.55) * R
    e_len = uniform(rng, 0.10, 0.15) * L
    stations = {0: [], 2: [uniform(rng, 0.28, 0.38)], 4: [uniform(rng, 0.25, 0.32), uniform(rng, 0.55, 0.65)]}[n_eng]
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
        f = uniform(rng, 0.7, 0.85)
        px = wx - f * semi * math.tan(sweep) - 0.02
        b.revolve([px + 0.02, sgn * f * semi, wz + f * semi * math.tan(dihedral) - 0.35 * R],
                  [-1, 0, 0], [(0, 0, 0), (0.02, 0.2 * R, 0.2 * R), (0.08, 0.2 * R, 0.2 * R),
                               (0.1, 0, 0)], K // 2, "pod")
    if rng.random() < 0.6:  # dorsal antenna / blade off centre
        ax = uniform(rng, -0.2, 0.2)
        b.box([ax, uniform(rng, -0.3, 0.3) * R, 0.95 * R + 0.015], [0.02, 0.004, 0.04], "antenna",
              top_scale=(0.5, 1.0), top_shift=(-0.006, 0))
    if military and rng.random() < 0.6:  # refuelling probe on one side
        sgn = rng.choice([-1, 1])
        b.cylinder([xn - 0.25 * L, sgn * 0.7 * R, 0.4 * R], [xn - 0.05, sgn * 0.7 * R, 0.4 * R],
                   0.08 * R, K=10, name="probe")
    return b
