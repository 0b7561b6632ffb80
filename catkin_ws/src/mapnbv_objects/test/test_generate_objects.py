#!/usr/bin/python3
"""Unit tests for generate_objects.py (and its procedural/ package); fetch_flightgear.py's
are in test_fetch_flightgear.py.

Run:  /usr/bin/python3 -m unittest discover -s test       (from the package directory)
      /usr/bin/python3 test/test_generate_objects.py [--xml RESULT.xml]
With --xml the suite writes a JUnit XML result (used by catkin run_tests) and exits
non-zero on failure.
"""

import contextlib
import io
import re
import os
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))

import generate_objects as go  # noqa: E402
from procedural import surfaces  # noqa: E402

N_PER_CLASS = 6  # objects per class exercised by the property tests
ORIGINAL_CLASSES = ("airplane", "rocket", "tower", "train", "watercraft")


class TestGenerator(unittest.TestCase):
    def _make(self, cls, seed):
        return go.make_object(cls, np.random.default_rng(seed))

    def test_deterministic(self):
        for cls in go.ALL_CLASSES:
            V1, F1 = self._make(cls, 123)
            V2, F2 = self._make(cls, 123)
            self.assertTrue(np.array_equal(V1, V2), cls)
            self.assertTrue(np.array_equal(F1, F2), cls)

    def test_different_seeds_differ(self):
        for cls in go.ALL_CLASSES:
            V1, F1 = self._make(cls, 1)
            V2, F2 = self._make(cls, 2)
            same = V1.shape == V2.shape and np.allclose(V1, V2) and np.array_equal(F1, F2)
            self.assertFalse(same, cls)

    def test_public_make_functions(self):
        for cls in go.ALL_CLASSES:
            fn = getattr(go, "make_" + cls)
            V, F = fn(np.random.default_rng(5))
            V2, F2 = go.make_object(cls, np.random.default_rng(5))
            self.assertTrue(np.array_equal(V, V2) and np.array_equal(F, F2), cls)

    def _assert_valid(self, V, F, min_faces=300):
        self.assertEqual(V.ndim, 2)
        self.assertEqual(V.shape[1], 3)
        self.assertEqual(F.shape[1], 3)
        self.assertTrue(np.issubdtype(F.dtype, np.integer))
        self.assertGreaterEqual(F.min(), 0)
        self.assertLess(F.max(), len(V))
        self.assertEqual(go.check_mesh(V, F), [])
        lo, hi = V.min(0), V.max(0)
        self.assertAlmostEqual(float((hi - lo).max()), 1.0, places=6)   # longest side 1
        self.assertAlmostEqual(float(lo[2]), 0.0, places=6)             # on z = 0
        self.assertLess(float(np.abs((lo[:2] + hi[:2]) / 2).max()), 1e-9)  # centred in X/Y
        self.assertTrue(min_faces <= len(F) <= 20000, len(F))

    def test_valid_meshes(self):
        for cls in go.ALL_CLASSES:
            for i in range(N_PER_CLASS):
                V, F = go.make_object(cls, np.random.default_rng([11, i]))
                with self.subTest(cls=cls, i=i):
                    self._assert_valid(V, F, 300 if cls in ORIGINAL_CLASSES else 200)

    def test_every_variant_valid(self):
        # each variant of the new classes, forced, so none is missed by the random draw
        for cls, kinds in go.KINDS.items():
            for kind in kinds:
                for i in range(2):
                    V, F = go.make_object(cls, np.random.default_rng([12, i]), kind=kind)
                    with self.subTest(cls=cls, kind=kind, i=i):
                        self._assert_valid(V, F, 200)
        with self.assertRaises(ValueError):
            go.make_object("car", np.random.default_rng(0), kind="airplane")
        with self.assertRaises(ValueError):
            go.make_object("airplane", np.random.default_rng(0), kind="fighter")

    def test_class_lists(self):
        # the default selection stays the original five; new classes are appended after
        # them so the class index in every object's seed is unchanged
        self.assertEqual(tuple(go.CLASSES), ORIGINAL_CLASSES)
        self.assertEqual(tuple(go.ALL_CLASSES[:5]), ORIGINAL_CLASSES)
        self.assertEqual(tuple(go.ALL_CLASSES[5:]), tuple(go.NEW_CLASSES))
        for cls in ("car", "building", "statue", "compact"):
            self.assertIn(cls, go.NEW_CLASSES)
        self.assertEqual([go.class_index(c) for c in ORIGINAL_CLASSES], [0, 1, 2, 3, 4])
        self.assertEqual(len(set(go.ALL_CLASSES)), len(go.ALL_CLASSES))
        self.assertEqual(go.parse_classes("all"), list(go.ALL_CLASSES))
        self.assertEqual(go.parse_classes("", all_classes=True), list(go.ALL_CLASSES))
        self.assertEqual(go.parse_classes(" car, tower "), ["car", "tower"])
        with self.assertRaises(ValueError):
            go.parse_classes("car,spaceship")
        with tempfile.TemporaryDirectory() as d:
            with _quiet():
                go.main(["--out", d, "--per-class", "0"])
            with open(os.path.join(d, "manifest.yaml")) as f:
                self.assertIn("--classes %s " % ",".join(ORIGINAL_CLASSES), f.readline())

    def test_new_classes_index_seeded(self):
        # object i of class c uses default_rng([seed, class index, i]), independent of
        # --per-class, of the other classes requested and of --jobs
        with tempfile.TemporaryDirectory() as d1, tempfile.TemporaryDirectory() as d2, \
                tempfile.TemporaryDirectory() as d3:
            with _quiet():
                go.main(["--out", d1, "--per-class", "2", "--seed", "5", "--classes", "statue,car"])
                go.main(["--out", d2, "--per-class", "1", "--seed", "5", "--classes", "car"])
                go.main(["--out", d3, "--per-class", "2", "--seed", "5", "--all-classes", "--jobs", "2"])
            for name in ("car_000.obj", "statue_001.obj"):
                V, F = go.make_object(name.split("_")[0], np.random.default_rng(
                    [5, go.class_index(name.split("_")[0]), int(name[-7:-4])]))
                V1, F1 = go.read_obj(os.path.join(d1, name))
                self.assertTrue(np.array_equal(F1, F), name)
                self.assertLess(float(np.abs(V1 - V).max()), 1e-5, name)
            with open(os.path.join(d1, "car_000.obj")) as f1, open(os.path.join(d2, "car_000.obj")) as f2:
                self.assertEqual(f1.read().split("\n", 1)[1], f2.read().split("\n", 1)[1])
            for name in ("car_000.obj", "car_001.obj", "statue_000.obj", "statue_001.obj"):
                with open(os.path.join(d1, name)) as f1, open(os.path.join(d3, name)) as f3:
                    self.assertEqual(f1.read(), f3.read(), name)
            with open(os.path.join(d3, "manifest.yaml")) as f:
                man = f.read()
            self.assertEqual(man.count("- file:"), 2 * len(go.ALL_CLASSES))
            self.assertIn("--classes " + ",".join(go.ALL_CLASSES), man)

    def test_parallel_output_identical(self):
        with tempfile.TemporaryDirectory() as d1, tempfile.TemporaryDirectory() as d2:
            with _quiet():
                e1, _ = go.generate(d1, 2, 8, ["rocket", "compact"], check=True, jobs=1)
                e2, _ = go.generate(d2, 2, 8, ["rocket", "compact"], check=True, jobs=2)
            self.assertEqual([e["file"] for e in e1], [e["file"] for e in e2])
            for name in sorted(os.listdir(d1)):
                with open(os.path.join(d1, name)) as f1, open(os.path.join(d2, name)) as f2:
                    self.assertEqual(f1.read(), f2.read(), name)
            self.assertIn("compact", go.timing_table(e1))

    def test_long_axis(self):
        # airplane / train / ship / car: long axis (fuselage, train, hull, body) along X;
        # rocket / tower: Z up
        for i in range(N_PER_CLASS):
            for cls in ("train", "watercraft", "car"):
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

    def test_kind_filter_and_manifest_kinds(self):
        # --kinds keeps only objects of those variants, byte-identical and under the same names
        # as in the unfiltered set; the manifest tells each object's kind
        with tempfile.TemporaryDirectory() as d, tempfile.TemporaryDirectory() as d2:
            with _quiet():
                go.main(["--out", d, "--per-class", "12", "--seed", "16", "--classes", "tower,airplane"])
                rc = go.main(["--out", d2, "--per-class", "12", "--seed", "16", "--classes", "tower",
                              "--kinds", "cooling,water"])
            self.assertEqual(rc, 0)
            with open(os.path.join(d, "manifest.yaml")) as f:
                full = f.read()
            with open(os.path.join(d2, "manifest.yaml")) as f:
                man = f.read()
            kinds = dict(re.findall(r'file: "(tower_\d+\.obj)"(?:\n    \w+: [^\n]*)*?\n    kind: (\w+)', full))
            self.assertEqual(len(kinds), 12)  # every tower has a kind, airplanes none
            self.assertNotIn("kind:", full.split('file: "airplane_000.obj"', 1)[1].split("- file:", 1)[0])
            want = sorted(f for f, k in kinds.items() if k in ("cooling", "water"))
            self.assertTrue(0 < len(want) < 12, kinds)
            got = sorted(f for f in os.listdir(d2) if f.endswith(".obj"))
            self.assertEqual(got, want)
            self.assertEqual(man.count("- file:"), len(want))
            self.assertIn("--kinds cooling,water", man.splitlines()[0])
            for f in got:
                with open(os.path.join(d, f)) as f1, open(os.path.join(d2, f)) as f2:
                    self.assertEqual(f1.read(), f2.read())
        # drawn_kind replicates each builder's first draw: forcing the kind it tells, on the rng
        # after that draw, builds the very object the unforced builder makes
        for cls in go.KINDS:
            for i in range(4):
                V0, F0 = go.make_object(cls, np.random.default_rng([5, i]))
                rng = np.random.default_rng([5, i])
                V1, F1 = go.make_object(cls, rng, kind=go.drawn_kind(cls, rng))
                with self.subTest(cls=cls, i=i):
                    np.testing.assert_array_equal(F0, F1)
                    np.testing.assert_array_equal(V0, V1)
        self.assertIsNone(go.drawn_kind("airplane", np.random.default_rng(0)))
        with self.assertRaises(SystemExit):  # a kind no selected class has
            with _quiet(), contextlib.redirect_stderr(io.StringIO()):
                go.main(["--out", "/nonexistent", "--classes", "airplane", "--kinds", "cooling"])

    def test_default_mesh(self):
        p = os.path.join(HERE, "..", "meshes", "default_airplane.obj")
        V, F = go.read_obj(p)
        self.assertLess(len(F), 3000)
        self.assertAlmostEqual(float((V.max(0) - V.min(0)).max()), 1.0, places=4)
        self.assertEqual(go.check_mesh(V, F), [])
        with open(p) as f:
            self.assertIn("generated by generate_objects.py", f.readline())


class _quiet:
    """Silence stdout (the per-object lines of generate)."""

    def __enter__(self):
        self._old, sys.stdout = sys.stdout, io.StringIO()

    def __exit__(self, *exc):
        sys.stdout = self._old


class TestSurfaces(unittest.TestCase):
    """The primitives of procedural/surfaces.py and Builder: closed, outward, clean."""

    def _clean(self, b, volume=None, rel=0.05):
        V, F = b.mesh()
        self.assertEqual(go.check_mesh(V, F), [])
        if volume is not None:
            self.assertAlmostEqual(go.signed_volume(V, F) / volume, 1.0, delta=rel)
        return V, F

    def test_icosphere_and_blob(self):
        for s in range(4):
            V, F = surfaces.icosphere(s)
            self.assertEqual(len(F), 20 * 4 ** s)
            self.assertTrue(np.allclose(np.linalg.norm(V, axis=1), 1.0))
        b = go.Builder()
        b.blob([0, 0, 0], [1, 1, 1], np.random.default_rng(0), 3, amp=0.0)
        self._clean(b, 4 / 3 * np.pi, rel=0.02)
        for i in range(5):  # star-shaped: every vertex ray from the centre meets it once
            rng = np.random.default_rng(i)
            b = go.Builder()
            b.blob([1, 2, 3], [2, 1, 0.5], rng, 3, amp=0.4, bumps=4, bump_amp=0.5,
                   rotation=surfaces.random_rotation(rng), deform=dict(taper=0.3, twist=1.0, bend=0.4))
            self._clean(b)
            D, _ = surfaces.icosphere(2)
            self.assertGreaterEqual(float(surfaces.radial_field(rng, D, amp=0.9, bumps=5).min()), 0.35 - 1e-9)

    def test_superquadric_rounded_box_torus_tube(self):
        b = go.Builder()
        b.superquadric([0, 0, 0], [1, 2, 3], 0.2, 0.3, 3)
        self._clean(b, 8 * 1 * 2 * 3, rel=0.15)  # nearly a box
        b = go.Builder()
        b.rounded_box([0, 0, 0], [2, 1, 0.5], 0.1)
        a, c, d, r = 1.8, 0.8, 0.3, 0.1  # inner box, fillet radius: exact rounded-box volume
        self._clean(b, a * c * d + 2 * r * (a * c + a * d + c * d) + np.pi * r * r * (a + c + d)
                    + 4 / 3 * np.pi * r ** 3, rel=0.01)
        b = go.Builder()
        b.torus([0, 0, 0], 2.0, 0.5, axis=[1, 1, 0], K=24, M=64)
        self._clean(b, 2 * np.pi ** 2 * 2.0 * 0.25, rel=0.03)
        b = go.Builder()
        b.tube([[0, 0, 0], [1, 0, 1], [2, 1, 1], [3, 1, 0]], [0.2, 0.3, 0.2, 0.1], K=10, smooth=4)
        self._clean(b)

    def test_prism_non_convex(self):
        L = [[0, 0], [3, 0], [3, 1], [1, 1], [1, 3], [0, 3]]
        tri = surfaces.triangulate_polygon(np.array(L, float))
        self.assertEqual(len(tri), 4)
        b = go.Builder()
        b.prism(L, 0, 2)
        self._clean(b, 5 * 2, rel=1e-9)
        inner = surfaces.offset_polygon(surfaces.clean_polygon(L), 0.2)
        self.assertAlmostEqual(surfaces.polygon_area(inner), 2.6 * 0.6 + 0.6 * 2.0, places=9)
        b = go.Builder()
        b.prism(L, 0, 2, top=inner)
        self._clean(b)
        b = go.Builder()  # clockwise input and collinear corners are cleaned up
        b.prism([[0, 3], [1, 3], [1, 2], [1, 1], [3, 1], [3, 0], [1.5, 0], [0, 0]], 0, 1)
        self._clean(b, 5, rel=1e-9)

    def test_boxes_and_components(self):
        b = go.Builder()
        b.boxes([[0, 0, 0], [5, 0, 0], [0, 3, 0]], [[1, 0, 0], [5, 0, 3], [0, 3, 1]], [0.3, 0.5, 1.0],
                [0.2, 0.4, 0.5])
        b.box([10, 0, 0], [1, 1, 1])
        V, F = self._clean(b, 0.3 * 0.2 + 0.5 * 0.4 * 3 + 0.5 + 1.0, rel=1e-9)
        lab = go.connected_components(len(V), F)
        self.assertEqual(int(lab.max()) + 1, 4)
        self.assertTrue(np.all(np.diff(lab) >= 0))  # numbered in part order
        F2 = np.vstack([F, F[:1]])  # one triangle twice: non-manifold
        self.assertTrue(any("more than once" in e for e in go.check_mesh(V, F2)))


if __name__ == "__main__":
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "..", "..", "tests", "scripts"))
    import junit_xml  # noqa: E402  (shared with mapnbv_evaluation's suites)
    sys.exit(junit_xml.main(sys.modules[__name__], "mapnbv_objects.test_generate_objects", "test_generate_objects"))
