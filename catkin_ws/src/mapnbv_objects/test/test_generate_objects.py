#!/usr/bin/python3
"""Unit tests for generate_objects.py and the AC3D cleaner of fetch_flightgear.py.

Run:  /usr/bin/python3 -m unittest discover -s test       (from the package directory)
      /usr/bin/python3 test/test_generate_objects.py [--xml RESULT.xml]
With --xml the suite writes a JUnit XML result (used by catkin run_tests) and exits
non-zero on failure.
"""

import io
import os
import re
import sys
import tempfile
import time
import unittest
import xml.etree.ElementTree as ET

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))

import fetch_flightgear as ff  # noqa: E402
import generate_objects as go  # noqa: E402

N_PER_CLASS = 6  # objects per class exercised by the property tests


class TestGenerator(unittest.TestCase):
    def _make(self, cls, seed):
        return go.make_object(cls, np.random.default_rng(seed))

    def test_deterministic(self):
        for cls in go.CLASSES:
            V1, F1 = self._make(cls, 123)
            V2, F2 = self._make(cls, 123)
            self.assertTrue(np.array_equal(V1, V2), cls)
            self.assertTrue(np.array_equal(F1, F2), cls)

    def test_different_seeds_differ(self):
        for cls in go.CLASSES:
            V1, F1 = self._make(cls, 1)
            V2, F2 = self._make(cls, 2)
            same = V1.shape == V2.shape and np.allclose(V1, V2) and np.array_equal(F1, F2)
            self.assertFalse(same, cls)

    def test_public_make_functions(self):
        for cls in go.CLASSES:
            fn = getattr(go, "make_" + cls)
            V, F = fn(np.random.default_rng(5))
            V2, F2 = go.make_object(cls, np.random.default_rng(5))
            self.assertTrue(np.array_equal(V, V2) and np.array_equal(F, F2), cls)

    def test_valid_meshes(self):
        for cls in go.CLASSES:
            for i in range(N_PER_CLASS):
                V, F = go.make_object(cls, np.random.default_rng([11, i]))
                with self.subTest(cls=cls, i=i):
                    self.assertEqual(V.ndim, 2)
                    self.assertEqual(V.shape[1], 3)
                    self.assertEqual(F.shape[1], 3)
                    self.assertTrue(np.issubdtype(F.dtype, np.integer))
                    self.assertGreaterEqual(F.min(), 0)
                    self.assertLess(F.max(), len(V))
                    self.assertEqual(go.check_mesh(V, F), [])
                    ext = V.max(0) - V.min(0)
                    self.assertAlmostEqual(float(ext.max()), 1.0, places=6)
                    self.assertAlmostEqual(float(V[:, 2].min()), 0.0, places=6)
                    self.assertTrue(300 <= len(F) <= 20000, len(F))

    def test_long_axis(self):
        # airplane / train / ship: long axis (fuselage, train, hull) along X; rocket / tower: Z up
        for i in range(N_PER_CLASS):
            for cls in ("train", "watercraft"):
                V, _ = go.make_object(cls, np.random.default_rng([3, i]))
                ext = V.max(0) - V.min(0)
                self.assertAlmostEqual(float(ext[0]), 1.0, places=6, msg=cls)
            for cls in ("rocket", "tower"):
                V, _ = go.make_object(cls, np.random.default_rng([3, i]))
                ext = V.max(0) - V.min(0)
                self.assertAlmostEqual(float(ext[2]), 1.0, places=6, msg=cls)
            V, F, names = go.make_object("airplane", np.random.default_rng([3, i]), True)
            fus = np.unique(F[np.array(names) == "fuselage"])
            fe = V[fus].max(0) - V[fus].min(0)
            self.assertEqual(int(np.argmax(fe)), 0)

    def test_check_detects_defects(self):
        b = go.Builder()
        b.box([0, 0, 0], [1, 1, 1])
        V, F = b.mesh()
        self.assertEqual(go.check_mesh(V, F), [])
        self.assertTrue(go.check_mesh(V, F[:, ::-1]))   # inward
        self.assertTrue(go.check_mesh(V, F[1:]))        # open
        V2 = np.vstack([V, V[:1]])
        F2 = np.vstack([F, [[0, 8, 1]]])                # zero-area sliver, part not closed
        self.assertTrue(go.check_mesh(V2, F2))

    def test_obj_roundtrip(self):
        V, F = go.make_object("rocket", np.random.default_rng(9))
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "r.obj")
            go.write_obj(p, V, F, ["test"])
            V2, F2 = go.read_obj(p)
            self.assertEqual(V2.shape, V.shape)
            self.assertEqual(F2.shape, F.shape)
            self.assertTrue(np.array_equal(F2, F))
            self.assertLess(float(np.abs(V2 - V).max()), 1e-5)
            self.assertEqual(go.check_mesh(V2, F2), [])
            with open(p) as f:
                self.assertTrue(f.readline().startswith("# test"))

    def test_ply_writer(self):
        V, F = go.make_object("tower", np.random.default_rng(9))
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "t.ply")
            go.write_ply(p, V, F)
            with open(p) as f:
                txt = f.read()
            self.assertIn("element vertex %d\n" % len(V), txt)
            self.assertIn("element face %d\n" % len(F), txt)
            body = txt.split("end_header\n", 1)[1].strip().splitlines()
            self.assertEqual(len(body), len(V) + len(F))

    def test_cli_and_manifest(self):
        with tempfile.TemporaryDirectory() as d:
            rc = go.main(["--out", d, "--per-class", "2", "--seed", "4", "--classes",
                          "airplane,train", "--check"])
            self.assertEqual(rc, 0)
            files = sorted(os.listdir(d))
            self.assertEqual(files, ["airplane_000.obj", "airplane_001.obj", "manifest.yaml",
                                     "train_000.obj", "train_001.obj"])
            with open(os.path.join(d, "manifest.yaml")) as f:
                man = f.read()
            self.assertEqual(man.count("- file:"), 4)
            self.assertIn("up_axis: z", man)
            self.assertIn('licence: "generated (BSD-3-Clause)"', man)
            # same seed -> identical files; an object does not depend on the class list
            with tempfile.TemporaryDirectory() as d2:
                go.main(["--out", d2, "--per-class", "1", "--seed", "4", "--classes", "train"])
                with open(os.path.join(d, "train_000.obj")) as f1, \
                        open(os.path.join(d2, "train_000.obj")) as f2:
                    a, b = f1.read().split("\n", 1)[1], f2.read().split("\n", 1)[1]
                    self.assertEqual(a, b)

    def test_default_mesh(self):
        p = os.path.join(HERE, "..", "meshes", "default_airplane.obj")
        V, F = go.read_obj(p)
        self.assertLess(len(F), 3000)
        self.assertAlmostEqual(float((V.max(0) - V.min(0)).max()), 1.0, places=4)
        self.assertEqual(go.check_mesh(V, F), [])
        with open(p) as f:
            self.assertIn("generated by generate_objects.py", f.readline())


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


# --------------------------------------------------------------------------------------
# JUnit XML output for catkin run_tests
# --------------------------------------------------------------------------------------


class _XmlResult(unittest.TextTestResult):
    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.cases = []
        self._t0 = None

    def startTest(self, test):
        self._t0 = time.time()
        super().startTest(test)

    def _add(self, test, kind=None, text=""):
        self.cases.append((test, kind, text, time.time() - (self._t0 or time.time())))

    def addSuccess(self, test):
        super().addSuccess(test)
        self._add(test)

    def addFailure(self, test, err):
        super().addFailure(test, err)
        self._add(test, "failure", self._exc_info_to_string(err, test))

    def addError(self, test, err):
        super().addError(test, err)
        self._add(test, "error", self._exc_info_to_string(err, test))

    def addSkip(self, test, reason):
        super().addSkip(test, reason)
        self._add(test, "skipped", reason)

    def addSubTest(self, test, subtest, err):
        super().addSubTest(test, subtest, err)
        if err is not None:
            kind = "failure" if issubclass(err[0], test.failureException) else "error"
            self._add(subtest, kind, self._exc_info_to_string(err, test))


def write_junit(path, result, suite_name="mapnbv_objects.test_generate_objects", total_time=0.0):
    ts = ET.Element("testsuite", name=suite_name, tests=str(len(result.cases)),
                    failures=str(sum(1 for c in result.cases if c[1] == "failure")),
                    errors=str(sum(1 for c in result.cases if c[1] == "error")),
                    skipped=str(sum(1 for c in result.cases if c[1] == "skipped")),
                    time="%.3f" % total_time)
    for test, kind, text, dt in result.cases:
        tid = test.id()
        if tid.startswith("__main__."):
            tid = "test_generate_objects." + tid[len("__main__."):]
        cls, _, name = tid.rpartition(".")
        if " " in tid and not cls:  # subtests: "module.Class.test (params)"
            cls, name = tid, tid
        tc = ET.SubElement(ts, "testcase", classname=cls, name=name, time="%.3f" % dt)
        if kind in ("failure", "error"):
            el = ET.SubElement(tc, kind, message=text.strip().splitlines()[-1][:200] if text else kind)
            el.text = text
        elif kind == "skipped":
            ET.SubElement(tc, "skipped", message=text)
    d = os.path.dirname(os.path.abspath(path))
    os.makedirs(d, exist_ok=True)
    ET.ElementTree(ts).write(path, encoding="utf-8", xml_declaration=True)


def run_with_xml(path):
    suite = unittest.defaultTestLoader.loadTestsFromModule(sys.modules[__name__])
    runner = unittest.TextTestRunner(resultclass=_XmlResult, verbosity=2)
    t0 = time.time()
    result = runner.run(suite)
    write_junit(path, result, total_time=time.time() - t0)
    return 0 if result.wasSuccessful() else 1


if __name__ == "__main__":
    if "--xml" in sys.argv:
        i = sys.argv.index("--xml")
        if i + 1 >= len(sys.argv):
            sys.exit("--xml needs a file name")
        sys.exit(run_with_xml(sys.argv[i + 1]))
    unittest.main()
