#!/usr/bin/python3
"""Copy real AC3D meshes out of the Debian FlightGear data packages.

Sources: flightgear-data-ai and flightgear-data-models (installed under
/usr/share/games/flightgear/).  For every entry of the built-in table the geometry (.ac
only, no textures) is copied into a git-ignored data folder (default <repo>/data/flightgear)
as <class>/<id>.ac, and manifest.yaml is written there.  By default the copy is *cleaned*:
helper objects (wakes, propeller discs, light cones, navigation lights, switches, ...) are
removed from the AC3D object tree, together with their kids, and so are stray parts (small
objects far from the rest of the model, which would set its size and box); the parents'
`kids` counts are fixed.  Use --no-clean for verbatim copies.

FlightGear models are Y up, X/Z horizontal, metres (AC3D convention); the manifest records
up_axis: y so loaders can rotate to Z up.

Usage:
    fetch_flightgear.py [--out DIR] [--force] [--no-clean] [--keep-strays] [--install] [--classes a,b]
"""

import argparse
import fnmatch
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

PACKAGES = ("flightgear-data-ai", "flightgear-data-models")
FG = "usr/share/games/flightgear/"
AI = "flightgear-data-ai"
MO = "flightgear-data-models"

# (id, class, package, path relative to /)
TABLE = [
    ("fg_airplane_a320", "airplane", AI, FG + "AI/Aircraft/A320/Models/A320.ac"),
    ("fg_airplane_b744", "airplane", AI, FG + "AI/Aircraft/747/Models/744.ac"),
    ("fg_airplane_b738", "airplane", AI, FG + "AI/Aircraft/738/Models/737-800.ac"),
    ("fg_airplane_b77w", "airplane", AI, FG + "AI/Aircraft/777/Models/77W.ac"),
    ("fg_airplane_a388", "airplane", AI, FG + "AI/Aircraft/A380/Models/388.ac"),
    ("fg_airplane_f18", "airplane", AI, FG + "AI/Aircraft/F-18/Models/F-18-model.ac"),
    ("fg_airplane_c172", "airplane", AI, FG + "AI/Aircraft/c172/Models/c172p.ac"),
    ("fg_airplane_spitfire", "airplane", AI, FG + "AI/Aircraft/Spitfire/Models/spitfireIIa.ac"),
    ("fg_airplane_sr71", "airplane", AI, FG + "AI/Aircraft/SR-71/Blackbird-SR71A-lowpoly.ac"),
    ("fg_airplane_vulcan", "airplane", AI, FG + "AI/Aircraft/vulcanb2/Models/vulcanb2.ac"),
    ("fg_airplane_kc135", "airplane", MO, FG + "Models/Geometry/KC135/KC135.ac"),
    ("fg_airplane_kc130", "airplane", MO, FG + "Models/Geometry/KC-130/KC-130.ac"),
    ("fg_airplane_f15", "airplane", MO, FG + "Models/Aircraft/F-15-lowpoly.ac"),
    ("fg_rocket_rocket", "rocket", MO, FG + "Models/Geometry/rocket.ac"),
    ("fg_rocket_spaceshuttle", "rocket", AI, FG + "AI/Aircraft/SpaceShuttle/SpaceShuttle.ac"),
    ("fg_rocket_aim9", "rocket", MO, FG + "Models/Geometry/Aim91x.ac"),
    ("fg_tower_coolingtower", "tower", MO, FG + "Models/Power/coolingtower.ac"),
    ("fg_tower_watertower", "tower", MO, FG + "Models/Buildings/water-tower.ac"),
    ("fg_tower_blue_white", "tower", MO, FG + "Models/Commercial/tower-blue-white.ac"),
    ("fg_train_locomotive_a4", "train", MO, FG + "Models/Transport/locomotive-A4.ac"),
    ("fg_train_tender_a4", "train", MO, FG + "Models/Transport/tender-A4.ac"),
    ("fg_train_class66", "train", MO, FG + "Models/Transport/Class_66.ac"),
    ("fg_train_ice3", "train", MO, FG + "Models/Transport/ICE3firstcar.ac"),
    ("fg_train_diesel_t153", "train", MO, FG + "Models/Transport/diesel_T153.ac"),
    ("fg_train_lner_coach", "train", MO, FG + "Models/Transport/lner-teak-first-class-coach.ac"),
    ("fg_watercraft_trawler", "watercraft", MO, FG + "Models/Maritime/Civilian/Trawler.ac"),
    ("fg_watercraft_freighter", "watercraft", MO, FG + "Models/Maritime/Civilian/Freighter.ac"),
    ("fg_watercraft_cruiseship", "watercraft", MO, FG + "Models/Maritime/Civilian/CruiseShip.ac"),
    ("fg_watercraft_containership", "watercraft", MO, FG + "Models/Maritime/Civilian/ContainerShip.ac"),
    ("fg_watercraft_sailboat", "watercraft", MO, FG + "Models/Maritime/Civilian/SailBoatUnderSail.ac"),
    ("fg_watercraft_oliverperry", "watercraft", MO, FG + "Models/Maritime/Military/OliverPerryFFG.ac"),
    ("fg_watercraft_cg47", "watercraft", MO, FG + "Models/Maritime/Military/CG47.ac"),
    ("fg_watercraft_tanker", "watercraft", MO, FG + "Models/Maritime/Civilian/Tanker.ac"),
    ("fg_watercraft_lcm6", "watercraft", MO, FG + "Models/Maritime/Military/LCM6.ac"),
]

# Names (fnmatch, case-insensitive) of helper objects that are not part of the vehicle's
# surface: wakes and spray, propeller discs / blur, light cones, halos, flares, nav / strobe /
# beacon lights, cockpit switches, refuelling hoses and drogues, chutes, markers, shadows.
DROP_OBJECTS = [
    "Wake*", "*wake", "Propeller*", "prop*disc*", "prop*disk*", "propblur*", "disk", "disk.*",
    "Chute*", "*chute", "Hose*", "Drogue*", "marker*", "*Switch", "*StrobeSwitch*",
    "*light*cone*", "*lightcone*", "*cone*light*", "*light*", "*lite", "*flare*", "*halo*",
    "*beacon*", "*strobe*", "flash", "*glow*", "shadow", "shadow.*", "*_shadow", "*-shadow", "*spray*",
]

# Never dropped even if a drop pattern matches (e.g. "FlightDeck" matches "*light*").
KEEP_OBJECTS = ["*flight*", "*lightning*", "*highlight*", "*door*", "*porte*"]

LICENCE = "GPL-2+ (FlightGear data, Debian package %s)"


def repo_root():
    """<repo> for a source checkout (<repo>/catkin_ws/src/mapnbv_objects/scripts/this file);
    None when run from an install space (then --out or the current directory is used)."""
    p = Path(__file__).resolve()
    if len(p.parents) > 4 and (p.parents[1] / "package.xml").is_file() and p.parents[2].name == "src":
        return p.parents[4]
    return None


def default_out():
    root = repo_root()
    if root is None:
        return Path.cwd() / "data" / "flightgear"
    return root / "data" / "flightgear"


# --------------------------------------------------------------------------------------
# AC3D object tree
# --------------------------------------------------------------------------------------


class AcObject:
    """One `OBJECT <type>` block: its own lines (without `kids N`) and its children."""

    def __init__(self, lines, kids=None):
        self.lines = lines
        self.kids = kids or []

    @property
    def type(self):
        return self.lines[0].split()[1] if len(self.lines[0].split()) > 1 else ""

    @property
    def name(self):
        for ln in self.lines[1:]:
            if ln.startswith("name"):
                m = re.match(r'name\s+"(.*)"\s*$', ln.rstrip("\r\n"))
                if m:
                    return m.group(1)
                return ln.split(None, 1)[1].strip() if len(ln.split()) > 1 else ""
            if ln.startswith("numvert") or ln.startswith("numsurf"):
                break
        return ""

    def count(self):
        return 1 + sum(k.count() for k in self.kids)

    def write(self, out):
        out.extend(self.lines)
        out.append("kids %d\n" % len(self.kids))
        for k in self.kids:
            k.write(out)


class AcFile:
    def __init__(self, header, objects):
        self.header = header    # lines before the first OBJECT (AC3Db, MATERIAL ...)
        self.objects = objects  # top level objects (normally one "world")

    def text(self):
        out = list(self.header)
        for o in self.objects:
            o.write(out)
        return "".join(out)


class AcParseError(ValueError):
    pass


def parse_ac(text, warnings=None):
    """Parse AC3D text into an AcFile.  Vertex, surface and data blocks are kept verbatim.

    Lenient about one common defect: a `kids N` count larger than the number of objects
    left in the file (e.g. FlightGear's c172p.ac) -- the missing kids are ignored and a
    message is appended to `warnings`; writing the tree back fixes the count."""
    lines = text.splitlines(keepends=True)
    if not lines or not lines[0].startswith("AC3D"):
        raise AcParseError("not an AC3D file (missing AC3D header)")
    pos = 0
    header = []
    while pos < len(lines) and not lines[pos].startswith("OBJECT"):
        header.append(lines[pos])
        pos += 1

    def need(n):
        if pos + n > len(lines):
            raise AcParseError("unexpected end of file")

    def parse_object():
        nonlocal pos
        need(1)
        if not lines[pos].startswith("OBJECT"):
            raise AcParseError("line %d: expected OBJECT, got %r" % (pos + 1, lines[pos][:40]))
        own = [lines[pos]]
        pos += 1
        while True:
            need(1)
            ln = lines[pos]
            tok = ln.split()
            key = tok[0] if tok else ""
            if key == "kids":
                n = int(tok[1])
                pos += 1
                kids = []
                for _ in range(n):
                    while pos < len(lines) and lines[pos].strip() == "":
                        pos += 1
                    if pos >= len(lines):
                        if warnings is not None:
                            warnings.append("object %r declares %d kids, file ends after %d"
                                            % (AcObject(own).name or AcObject(own).type, n, len(kids)))
                        break
                    kids.append(parse_object())
                return AcObject(own, kids)
            own.append(ln)
            pos += 1
            if key == "numvert":
                n = int(tok[1])
                need(n)
                own.extend(lines[pos:pos + n])
                pos += n
            elif key == "numsurf":
                for _ in range(int(tok[1])):
                    # SURF, optional mat, refs k, then k lines
                    while True:
                        need(1)
                        ln2 = lines[pos]
                        own.append(ln2)
                        pos += 1
                        t2 = ln2.split()
                        if t2 and t2[0] == "refs":
                            k = int(t2[1])
                            need(k)
                            own.extend(lines[pos:pos + k])
                            pos += k
                            break
            elif key == "data":
                # `data N` followed by N characters (may span lines)
                n = int(tok[1])
                got = 0
                while got < n:
                    need(1)
                    own.append(lines[pos])
                    got += len(lines[pos])
                    pos += 1
            elif key == "OBJECT":
                raise AcParseError("line %d: OBJECT before kids" % pos)

    objects = []
    while pos < len(lines):
        if lines[pos].strip() == "":
            pos += 1
            continue
        objects.append(parse_object())
    return AcFile(header, objects)


def _matches(name, patterns):
    n = name.lower()
    return any(fnmatch.fnmatchcase(n, p.lower()) for p in patterns)


def clean_ac(text, patterns=DROP_OBJECTS, warnings=None, strays=True):
    """Remove objects whose name matches `patterns` (with all their kids), then, with
    `strays`, the stray parts left (stray_objects).

    Returns (new_text, kept_count, dropped_count, dropped_names).  Top-level objects
    (the world) are never dropped.  Object counts include nested children."""
    ac = parse_ac(text, warnings)
    dropped_names = []
    dropped = [0]

    def prune(obj, drop):
        keep = []
        for k in obj.kids:
            if drop(k):
                dropped[0] += k.count()
                dropped_names.append(k.name)
            else:
                prune(k, drop)
                keep.append(k)
        obj.kids = keep

    for o in ac.objects:
        prune(o, lambda k: k.name and _matches(k.name, patterns) and not _matches(k.name, KEEP_OBJECTS))
    if strays:
        stray = {id(k) for k in stray_objects(ac)}
        for o in ac.objects:
            prune(o, lambda k: id(k) in stray)
    kept = sum(o.count() for o in ac.objects)
    return ac.text(), kept, dropped[0], dropped_names


# Stray parts: objects far from the rest of the model with a sliver of its surface. The
# Trawler has six small cylinders 45-53 m off a 28 m hull (helpers, one of them under the
# water line); they made its box 82 m long, so scaled to 150 m the hull was 52 m and a team
# started by the box saw one cylinder and nothing else (results/benchmark_hard, seed 3).
STRAY_GAP = 0.2    # x the largest part's box diagonal: boxes this far apart are not connected
STRAY_AREA = 0.02  # the detached parts together hold at most this share of the surface area


def _object_geometry(obj, parent_rot, parent_loc):
    """World vertices and polygon area of one object's own geometry, and the transform its
    kids inherit (AC3D: rot then loc, relative to the parent)."""
    local, area, polygon = [], 0.0, True
    own_rot, own_loc = [[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]], [0.0, 0.0, 0.0]
    lines, i = obj.lines, 1
    while i < len(lines):
        tok = lines[i].split()
        key = tok[0] if tok else ""
        if key == "loc":
            own_loc = [float(t) for t in tok[1:4]]
        elif key == "rot":
            v = [float(t) for t in tok[1:10]]
            own_rot = [v[0:3], v[3:6], v[6:9]]
        elif key == "numvert":
            n = int(tok[1])
            local = [[float(t) for t in lines[i + 1 + k].split()[:3]] for k in range(n)]
            i += n
        elif key == "SURF":
            polygon = (int(tok[1], 0) & 0xF) == 0  # 1, 2: closed / open lines, no area
        elif key == "refs":
            n = int(tok[1])
            idx = [int(lines[i + 1 + k].split()[0]) for k in range(n)]
            if polygon and n >= 3:
                verts_in = [local[j] for j in idx if 0 <= j < len(local)]
                area += _polygon_area(verts_in)
            i += n
        i += 1
    # world = parent (rot, loc) applied to own (rot, loc): x_w = R_p (R_o x + l_o) + l_p
    rot = [[sum(parent_rot[r][k] * own_rot[k][c] for k in range(3)) for c in range(3)] for r in range(3)]
    loc = [sum(parent_rot[r][k] * own_loc[k] for k in range(3)) + parent_loc[r] for r in range(3)]
    verts = [[sum(rot[r][k] * v[k] for k in range(3)) + loc[r] for r in range(3)] for v in local]
    return verts, area, rot, loc  # the area in the object's own frame (AC3D rot: a rotation)


def _polygon_area(pts):
    """Area of a planar polygon (fan triangulation; exact for convex, close for the rest)."""
    a = [0.0, 0.0, 0.0]
    for k in range(1, len(pts) - 1):
        u = [pts[k][d] - pts[0][d] for d in range(3)]
        v = [pts[k + 1][d] - pts[0][d] for d in range(3)]
        a = [a[0] + u[1] * v[2] - u[2] * v[1], a[1] + u[2] * v[0] - u[0] * v[2], a[2] + u[0] * v[1] - u[1] * v[0]]
    return 0.5 * (a[0] ** 2 + a[1] ** 2 + a[2] ** 2) ** 0.5


def stray_objects(ac, gap=STRAY_GAP, max_area=STRAY_AREA):
    """Objects of `ac` (an AcFile) detached from the model's main body: their boxes are more
    than gap x the largest part's box diagonal from the body's, and all detached parts
    together hold at most max_area of the surface area (a model of several large parts, e.g.
    a train of cars, keeps them all). Returns the stray AcObjects, outermost first (a parent
    is stray when it and all its kids are)."""
    parts = []  # (object, box lo, box hi, area)

    def walk(obj, rot, loc):
        verts, area, r2, l2 = _object_geometry(obj, rot, loc)
        if verts and area > 0.0:
            lo = [min(v[d] for v in verts) for d in range(3)]
            hi = [max(v[d] for v in verts) for d in range(3)]
            parts.append((obj, lo, hi, area))
        for k in obj.kids:
            walk(k, r2, l2)

    eye = [[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]
    for o in ac.objects:
        walk(o, eye, [0.0, 0.0, 0.0])
    if len(parts) < 2:
        return []
    biggest = max(parts, key=lambda p: p[3])
    tol = gap * sum((biggest[2][d] - biggest[1][d]) ** 2 for d in range(3)) ** 0.5
    parent = list(range(len(parts)))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for i in range(len(parts)):
        for j in range(i + 1, len(parts)):
            sep = max(max(parts[i][1][d] - parts[j][2][d], parts[j][1][d] - parts[i][2][d]) for d in range(3))
            if sep <= tol:
                parent[find(i)] = find(j)
    area_of = {}
    for i, p in enumerate(parts):
        area_of[find(i)] = area_of.get(find(i), 0.0) + p[3]
    body = max(area_of, key=area_of.get)
    total = sum(area_of.values())
    stray = {id(p[0]) for i, p in enumerate(parts) if find(i) != body}
    if not stray or total - area_of[body] > max_area * total:
        return []
    in_body = {id(p[0]) for i, p in enumerate(parts) if find(i) == body}
    out = []

    def collect(obj):
        for k in obj.kids:
            ids = [id(x) for x in _all(k)]  # k and everything under it
            if not any(i in in_body for i in ids) and any(i in stray for i in ids):
                out.append(k)
            else:
                collect(k)

    for o in ac.objects:
        collect(o)
    return out


def _all(obj):
    yield obj
    for k in obj.kids:
        yield from _all(k)


def count_objects(text):
    return sum(o.count() for o in parse_ac(text).objects)


# --------------------------------------------------------------------------------------
# Package handling
# --------------------------------------------------------------------------------------


def package_installed(pkg, root="/"):
    """True when dpkg knows the package as installed or at least unpacked; without dpkg,
    fall back to the presence of the package's data directory."""
    if root == "/" and shutil.which("dpkg-query"):
        try:
            st = subprocess.run(["dpkg-query", "-W", "-f=${db:Status-Status}", pkg],
                                capture_output=True, text=True, check=False)
        except OSError:
            st = None
        if st is not None and st.returncode == 0:
            return st.stdout.strip() in ("installed", "unpacked", "half-configured",
                                         "triggers-awaited", "triggers-pending")
        if st is not None:
            return False
    sub = "AI" if pkg == AI else "Models"
    return os.path.isdir(os.path.join(root, FG, sub))


def install_packages(pkgs):
    cmd = ["apt-get", "install", "-y"] + list(pkgs)
    if os.geteuid() != 0 and shutil.which("sudo"):
        cmd = ["sudo"] + cmd
    print("running: " + " ".join(cmd))
    return subprocess.call(cmd)


def _q(s):
    return '"' + str(s).replace("\\", "\\\\").replace('"', '\\"') + '"'


def write_manifest(path, entries, patterns):
    with open(path, "w") as f:
        f.write("# generated by fetch_flightgear.py: AC3D meshes from the Debian FlightGear data packages\n")
        f.write("# AC3D convention: Y up, metres. Cleaned copies have the drop_objects removed already,\n")
        f.write("# and stray parts (far from the rest, a sliver of the surface: stray_objects()).\n")
        f.write("drop_objects:\n")
        for p in patterns:
            f.write("  - %s\n" % _q(p))
        f.write("objects:\n")
        for e in entries:
            f.write("  - id: %s\n" % e["id"])
            f.write("    file: %s\n" % _q(e["file"]))
            f.write("    class: %s\n" % e["class"])
            f.write("    source_package: %s\n" % e["package"])
            f.write("    source_path: %s\n" % _q("/" + e["path"]))
            f.write("    up_axis: y\n")
            f.write("    units: metres\n")
            f.write("    cleaned: %s\n" % ("true" if e["cleaned"] else "false"))
            f.write("    objects_kept: %d\n" % e["kept"])
            f.write("    objects_dropped: %d\n" % e["dropped"])
            f.write("    licence: %s\n" % _q(LICENCE % e["package"]))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=None,
                    help="output folder (default <repo>/data/flightgear for a source checkout, "
                         "./data/flightgear when installed)")
    ap.add_argument("--force", action="store_true", help="rewrite files even when up to date")
    ap.add_argument("--no-clean", dest="clean", action="store_false",
                    help="copy the .ac files verbatim instead of removing helper objects")
    ap.add_argument("--keep-strays", dest="strays", action="store_false",
                    help="clean named helpers only, keep stray parts (the copies results before "
                         "2026-12-21 were measured on)")
    ap.add_argument("--install", action="store_true",
                    help="apt-get install -y the FlightGear data packages when missing")
    ap.add_argument("--classes", default="", help="only these classes (comma separated)")
    ap.add_argument("--root", default="/", help=argparse.SUPPRESS)  # filesystem root (tests)
    a = ap.parse_args(argv)

    out = Path(a.out) if a.out else default_out()
    classes = set(c.strip() for c in a.classes.split(",") if c.strip())
    table = [t for t in TABLE if not classes or t[1] in classes]
    if not table:
        print("no table entries for classes %s" % ",".join(sorted(classes)), file=sys.stderr)
        return 2

    missing = [p for p in PACKAGES if not package_installed(p, a.root)]
    if missing and a.install:
        install_packages(missing)
        missing = [p for p in PACKAGES if not package_installed(p, a.root)]
    if missing:
        print("error: Debian package(s) not installed: %s\n  run: apt-get install "
              "flightgear-data-ai flightgear-data-models   (or pass --install)"
              % " ".join(missing), file=sys.stderr)
        return 1

    out.mkdir(parents=True, exist_ok=True)
    gi = out / ".gitignore"
    if not gi.exists():
        gi.write_text("# fetched FlightGear data (GPL-2+), not committed\n*\n")

    entries, rows = [], []
    for ident, cls, pkg, rel in table:
        src = Path(a.root) / rel
        dst_rel = "%s/%s.ac" % (cls, ident)
        dst = out / dst_rel
        if not src.is_file():
            print("warning: %s: %s not found (package %s), skipped" % (ident, src, pkg),
                  file=sys.stderr)
            continue
        raw = src.read_bytes()
        text = raw.decode("latin-1")  # AC3D is 8-bit text; keep bytes exactly
        names, warns = [], []
        try:
            if a.clean:
                new, kept, dropped, names = clean_ac(text, warnings=warns, strays=a.strays)
            else:
                new, kept, dropped = text, count_objects(text), 0
        except (AcParseError, ValueError) as e:
            print("warning: %s: cannot parse %s (%s); copied verbatim" % (ident, src, e),
                  file=sys.stderr)
            new, kept, dropped = text, -1, 0
        for w_ in warns:
            print("warning: %s: %s (kids count fixed in the cleaned copy)" % (ident, w_),
                  file=sys.stderr)
        data = new.encode("latin-1")
        status = "written"
        if dst.is_file() and dst.stat().st_size == len(data) and not a.force:
            status = "up to date"
        else:
            dst.parent.mkdir(parents=True, exist_ok=True)
            tmp = dst.with_suffix(".ac.tmp")
            tmp.write_bytes(data)
            os.replace(tmp, dst)
        entries.append(dict(id=ident, file=dst_rel, **{"class": cls}, package=pkg, path=rel,
                            cleaned=a.clean and kept >= 0, kept=kept, dropped=dropped))
        uniq = sorted(set(names))
        rows.append((cls, dst_rel, kept, dropped, status,
                     ", ".join(uniq[:4]) + (" ..." if len(uniq) > 4 else "")))

    if not entries:
        print("error: none of the %d table entries could be copied" % len(table), file=sys.stderr)
        return 1
    write_manifest(out / "manifest.yaml", entries, DROP_OBJECTS)

    w = max(len(r[1]) for r in rows)
    print("%-10s  %-*s  %6s  %7s  %-10s  %s" % ("class", w, "file", "kept", "dropped", "status",
                                                "dropped names"))
    for r in rows:
        print("%-10s  %-*s  %6d  %7d  %-10s  %s" % (r[0], w, r[1], r[2], r[3], r[4], r[5]))
    print("%d of %d files in %s (manifest.yaml written)" % (len(entries), len(table), out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
