#!/usr/bin/python3
"""Unit tests for fetch_flightgear.py: the AC3D parser and cleaner (named helper objects and
stray parts) and the fetch from a fake root.

Run:  /usr/bin/python3 test/test_fetch_flightgear.py [--xml RESULT.xml]
"""

import io
import os
import re
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))

import fetch_flightgear as ff  # noqa: E402

AC_SAMPLE = """AC3Db
MATERIAL "m" rgb 1 1 1  amb 1 1 1  emis 0 0 0  spec 0 0 0  shi 10  trans 0
OBJECT world
kids 3
OBJECT poly
name "fuselage"
data 9
kids 3 ok
numvert 3
0 0 0
1 0 0
0 1 0
numsurf 1
SURF 0x10
mat 0
refs 3
0 0 0
1 1 0
2 0 1
kids 1
OBJECT poly
name "Wake"
numvert 3
0 0 0
1 0 0
0 0 1
numsurf 0
kids 0
OBJECT group
name "PropellerAssembly"
kids 1
OBJECT poly
name "blade"
numvert 0
numsurf 0
kids 0
OBJECT poly
name "FlightDeck"
numvert 0
numsurf 0
kids 0
"""


class TestAc3dCleaner(unittest.TestCase):
    def test_roundtrip(self):
        self.assertEqual(ff.parse_ac(AC_SAMPLE).text(), AC_SAMPLE)
        self.assertEqual(ff.count_objects(AC_SAMPLE), 6)

    def test_remove_named_object(self):
        new, kept, dropped, names = ff.clean_ac(AC_SAMPLE)
        self.assertEqual(sorted(names), ["PropellerAssembly", "Wake"])
        self.assertEqual(dropped, 3)  # Wake + PropellerAssembly + its kid
        self.assertEqual(kept, 3)     # world, fuselage, FlightDeck (kept by KEEP_OBJECTS)
        self.assertNotIn('"Wake"', new)
        self.assertNotIn('"blade"', new)
        self.assertIn('"FlightDeck"', new)
        lines = new.splitlines()
        # world lost PropellerAssembly -> kids 2; fuselage lost Wake -> kids 0
        self.assertEqual(lines[lines.index("OBJECT world") + 1], "kids 2")
        i = lines.index('name "fuselage"')
        kids = [ln for ln in lines[i:] if re.match(r"kids \d+$", ln)]
        self.assertEqual(kids[0], "kids 0")
        self.assertIn("kids 3 ok", new)  # data block untouched
        again = ff.parse_ac(new)
        self.assertEqual(ff.count_objects(new), 3)
        self.assertEqual(again.text(), new)

    def test_custom_patterns(self):
        new, kept, dropped, names = ff.clean_ac(AC_SAMPLE, patterns=["blade"])
        self.assertEqual(names, ["blade"])
        self.assertEqual((kept, dropped), (5, 1))
        lines = new.splitlines()
        i = lines.index('name "PropellerAssembly"')
        self.assertEqual(lines[i + 1], "kids 0")

    def test_truncated_kids_tolerated(self):
        text = AC_SAMPLE.replace("OBJECT world\nkids 3", "OBJECT world\nkids 5")
        warns = []
        new, kept, dropped, _ = ff.clean_ac(text, warnings=warns)
        self.assertEqual(len(warns), 1)
        self.assertIn("OBJECT world\nkids 2\n", new)

    def test_not_ac3d(self):
        with self.assertRaises(ff.AcParseError):
            ff.parse_ac("OBJECT world\nkids 0\n")

    def test_missing_packages_exit_nonzero(self):
        with tempfile.TemporaryDirectory() as d:
            err = io.StringIO()
            old = sys.stderr
            sys.stderr = err
            try:
                rc = ff.main(["--root", d, "--out", os.path.join(d, "out")])
            finally:
                sys.stderr = old
            self.assertNotEqual(rc, 0)
            self.assertIn("apt-get install flightgear-data-ai flightgear-data-models", err.getvalue())

    def test_fetch_from_fake_root(self):
        with tempfile.TemporaryDirectory() as d:
            for sub in ("AI", "Models"):
                os.makedirs(os.path.join(d, ff.FG, sub))
            ident, cls, pkg, rel = ff.TABLE[0]
            os.makedirs(os.path.dirname(os.path.join(d, rel)))
            with open(os.path.join(d, rel), "w") as f:
                f.write(AC_SAMPLE)
            out = os.path.join(d, "out")
            old = sys.stdout, sys.stderr
            sys.stdout = sys.stderr = io.StringIO()
            try:
                rc = ff.main(["--root", d, "--out", out])
                rc2 = ff.main(["--root", d, "--out", out])
                log = sys.stdout.getvalue()
            finally:
                sys.stdout, sys.stderr = old
            self.assertEqual((rc, rc2), (0, 0))
            self.assertIn("up to date", log)
            with open(os.path.join(out, cls, ident + ".ac")) as f:
                self.assertNotIn("Wake", f.read())
            with open(os.path.join(out, "manifest.yaml")) as f:
                man = f.read()
            self.assertIn("id: " + ident, man)
            self.assertIn("up_axis: y", man)
            self.assertIn("GPL-2+ (FlightGear data, Debian package %s)" % pkg, man)
            self.assertTrue(os.path.exists(os.path.join(out, ".gitignore")))


def ac_box(name, lo, hi, loc=None, kids=()):
    """An AC3D poly object: the box lo-hi (six quads), at `loc`, with `kids` (object texts)."""
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    v = [(x, y, z) for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)]
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    out = ["OBJECT poly", 'name "%s"' % name]
    if loc:
        out.append("loc %g %g %g" % tuple(loc))
    out.append("numvert 8")
    out += ["%g %g %g" % p for p in v]
    out.append("numsurf 6")
    for f in faces:
        out += ["SURF 0x10", "mat 0", "refs 4"] + ["%d 0 0" % i for i in f]
    out.append("kids %d" % len(kids))
    return "\n".join(out) + "\n" + "".join(kids)


def ac_group(name, loc, kids):
    return 'OBJECT group\nname "%s"\nloc %g %g %g\nkids %d\n' % ((name,) + tuple(loc) + (len(kids),)) + "".join(kids)


def ac_file(*objects):
    return ('AC3Db\nMATERIAL "m" rgb 1 1 1  amb 1 1 1  emis 0 0 0  spec 0 0 0  shi 10  trans 0\n'
            "OBJECT world\nkids %d\n" % len(objects) + "".join(objects))


class TestStrayParts(unittest.TestCase):
    """A hull 28 x 4 x 6 m with a mast on it: small parts far off it are strays (the Trawler's
    cylinders), parts near it and large detached parts are not."""

    HULL = ac_box("hull", (-14, 0, -2), (14, 4, 2))
    MAST = ac_box("mast", (0, 4, -0.2), (0.4, 12, 0.2))

    def names(self, text):
        return [o.name for o in ff.stray_objects(ff.parse_ac(text))]

    def test_small_far_parts_are_dropped(self):
        text = ac_file(self.HULL, self.MAST, ac_box("float", (50, 16, -0.4), (50.8, 16.8, 0.4)),
                       ac_box("sinker", (0, 0, 0), (0.5, 0.5, 0.5), loc=(52, -14, 0)))
        self.assertEqual(sorted(self.names(text)), ["float", "sinker"])
        new, kept, dropped, names = ff.clean_ac(text)
        self.assertEqual(sorted(names), ["float", "sinker"])
        self.assertEqual((kept, dropped), (3, 2))  # world, hull, mast
        self.assertIn('"mast"', new)
        self.assertNotIn('"float"', new)
        self.assertIn("OBJECT world\nkids 2\n", new)
        self.assertEqual(ff.clean_ac(text, strays=False)[2], 0)
        with tempfile.TemporaryDirectory() as d:  # and from the command line
            ident, cls, pkg, rel = ff.TABLE[0]
            os.makedirs(os.path.dirname(os.path.join(d, rel)))
            with open(os.path.join(d, rel), "w") as f:
                f.write(text)
            for sub in ("AI", "Models"):
                os.makedirs(os.path.join(d, ff.FG, sub), exist_ok=True)
            got = {}
            old = sys.stdout, sys.stderr
            sys.stdout = sys.stderr = io.StringIO()
            try:
                for flags in ([], ["--keep-strays"]):
                    out = os.path.join(d, "out%d" % len(flags))
                    self.assertEqual(ff.main(["--root", d, "--out", out] + flags), 0)
                    with open(os.path.join(out, cls, ident + ".ac")) as f:
                        got[len(flags)] = f.read()
            finally:
                sys.stdout, sys.stderr = old
            self.assertNotIn('"float"', got[0])
            self.assertIn('"float"', got[1])

    def test_near_parts_and_large_detached_parts_are_kept(self):
        near = ac_box("fender", (15, 0, -0.5), (16, 1, 0.5))  # 1 m off the hull
        self.assertEqual(self.names(ac_file(self.HULL, self.MAST, near)), [])
        car = ac_box("second_car", (40, 0, -2), (68, 4, 2))  # a train: a second car as large
        self.assertEqual(self.names(ac_file(self.HULL, car)), [])
        self.assertEqual(self.names(ac_file(self.HULL)), [])

    def test_positions_follow_the_group_transforms(self):
        # The same small box: far off when its group is moved away, on the deck when the
        # group's offset brings it back; a group whose kids are all strays goes as a whole.
        far = ac_group("helpers", (30, 0, 0), [ac_box("buoy", (0, 0, 0), (0.5, 0.5, 0.5), loc=(20, 10, 0))])
        back = ac_group("deck_gear", (30, 0, 0), [ac_box("winch", (0, 0, 0), (0.5, 0.5, 0.5), loc=(-35, 4, 0))])
        self.assertEqual(self.names(ac_file(self.HULL, self.MAST, far, back)), ["helpers"])
        new, kept, dropped, names = ff.clean_ac(ac_file(self.HULL, self.MAST, far, back))
        self.assertEqual((names, dropped), (["helpers"], 2))
        self.assertIn('"winch"', new)

    def test_lines_have_no_area(self):
        # A far object made of lines only (SURF 0x12: an open line) has no surface: not a part.
        lines = ac_box("antenna_wire", (60, 0, 0), (61, 1, 1)).replace("SURF 0x10", "SURF 0x12")
        self.assertEqual(self.names(ac_file(self.HULL, self.MAST, lines)), [])


if __name__ == "__main__":
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "..", "..", "tests", "scripts"))
    import junit_xml  # noqa: E402  (shared with mapnbv_evaluation's suites)
    sys.exit(junit_xml.main(sys.modules[__name__], "mapnbv_objects.test_fetch_flightgear", "test_fetch_flightgear"))
