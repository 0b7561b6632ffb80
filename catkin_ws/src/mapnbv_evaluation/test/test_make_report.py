#!/usr/bin/python3
"""Unit tests for scripts/make_report.py on a small synthetic results folder: aggregation,
the report's sections and tables, figures, bad input.

Run:  /usr/bin/python3 -m unittest discover -s test       (from the package directory)
      /usr/bin/python3 test/test_make_report.py [--xml RESULT.xml]
With --xml the suite writes a JUnit XML result (used by catkin run_tests) and exits
non-zero on failure.
"""

import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from report_fixtures import (  # noqa: E402
    SCRIPT, PYTHON, CD, write_csv, synthetic_rows, make_results, run_main, png_info, round_row, mr,
)

# --------------------------------------------------------------------------------------
# Tests
# --------------------------------------------------------------------------------------


class TestAggregation(unittest.TestCase):
    def test_forward_fill(self):
        a = mr.forward_fill({0: 5.0, 1: 3.0}, 3)
        self.assertEqual(a.tolist(), [5.0, 3.0, 3.0, 3.0])
        a = mr.forward_fill({0: 1.0, 2: 2.0, 3: float("nan")}, 4)   # gap and NaN keep last
        self.assertEqual(a.tolist(), [1.0, 1.0, 2.0, 2.0, 2.0])
        a = mr.forward_fill({2: 7.0}, 3)                             # nothing before the first
        self.assertTrue(math.isnan(a[0]) and math.isnan(a[1]))
        self.assertEqual(a[2:].tolist(), [7.0, 7.0])

    def test_team_curves_stopped_mission_keeps_value(self):
        rows = []
        # frontier on object A stops at round 1 (value 0.05); map_nbv on A runs to round 3
        for rd, v in enumerate([0.2, 0.05]):
            rows += [round_row("A", "frontier", 2, 1, rd, v, rid) for rid in range(2)]
        for rd, v in enumerate([0.3, 0.2, 0.1, 0.04]):
            rows += [round_row("A", "map_nbv", 2, 1, rd, v, rid) for rid in range(2)]
        rows.append(round_row("A", "map_nbv", 4, 1, 9, 1.0))   # other team size: ignored
        x, per = mr.team_curves(rows, "cd_l2", 2)
        self.assertEqual(x.tolist(), [0, 1, 2, 3])
        self.assertAlmostEqual(per["frontier"]["mean"][3], 0.05)
        self.assertAlmostEqual(per["frontier"]["mean"][2], 0.05)
        self.assertAlmostEqual(per["map_nbv"]["mean"][3], 0.04)
        self.assertIsNone(mr.team_curves(rows, "cd_l2", 6))

    def test_team_curves_seeds_then_objects(self):
        rows = [round_row("A", "map_nbv", 2, 1, 0, 1.0), round_row("A", "map_nbv", 2, 2, 0, 3.0),
                round_row("B", "map_nbv", 2, 1, 0, 10.0)]
        _, per = mr.team_curves(rows, "coverage", 2)
        c = per["map_nbv"]
        self.assertEqual(c["n_objects"], 2)
        self.assertAlmostEqual(c["mean"][0], 6.0)      # mean(2, 10), not mean(1, 3, 10)
        self.assertAlmostEqual(c["p25"][0], 4.0)
        self.assertAlmostEqual(c["p75"][0], 8.0)

    def test_strategy_order_and_colours(self):
        names = {"random", "zeta", "frontier", "map_nbv", "alpha", "io_ip"}
        order = mr.order_strategies(names)
        self.assertEqual(order, ["map_nbv", "io_ip", "frontier", "random", "alpha", "zeta"])
        cols = {mr.strategy_colour(s, names) for s in names}
        self.assertEqual(len(cols), len(names))
        self.assertEqual(mr.strategy_colour("map_nbv"), mr.STRATEGY_COLOURS["map_nbv"])

    def test_verdicts(self):
        self.assertEqual(mr.verdict_target(19.0, 19.41, 3), "matches")
        self.assertEqual(mr.verdict_target(15.0, 19.41, 3), "falls short")
        self.assertEqual(mr.verdict_target(30.0, 19.41, 3), "exceeds")
        self.assertEqual(mr.verdict_target(float("nan"), 19.41, 3), "not measured")
        self.assertEqual(mr.verdict_range(20.0, 17, 22, 3), "matches")
        self.assertEqual(mr.verdict_factor(5.0, 2.0, 1.5), "exceeds")
        self.assertEqual(mr.verdict_factor(1.0, 2.0, 1.5), "falls short")


class TestReport(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="mapnbv_report_test_")
        cls.folder = make_results(os.path.join(cls.tmp, "full"))
        cls.rep = mr.make_report(cls.folder, command="mapnbv_batch --synthetic")
        with open(os.path.join(cls.folder, "REPORT.md")) as f:
            cls.text = f.read()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def table_row(self, first_cells):
        """The report's table line that starts with these cells."""
        prefix = "| " + " | ".join(first_cells) + " |"
        hits = [l for l in self.text.splitlines() if l.startswith(prefix)]
        self.assertTrue(hits, "no table row starting with %r" % prefix)
        return hits[0]

    def test_sections_present(self):
        for h in ("## 1. Summary", "## 2. Points seen", "## 3. Reconstruction vs iteration",
                  "## 4. Runtime", "## 5. Distance flown", "## 6. Side by side with the paper",
                  "## Metrics that separate strategies", "### At stop",
                  "### Area under coverage against distance", "### Distance to the ceiling",
                  "## Paired comparisons over objects", "## 7. Reproduce"):
            self.assertIn(h, self.text)
        self.assertNotIn("Analysis", self.text)
        self.assertNotIn("Skipped", self.text)
        self.assertNotIn("Re-run needed", self.text)
        self.assertNotIn("Warning", self.text)
        self.assertIn("**Source:** runs from commit `0db9f0d1a2b3`; tables merged at "
                      "`0db9f0d1a2b3`", self.text)
        self.assertIn("mapnbv_batch --synthetic", self.text)
        self.assertIn("<details><summary>experiment.yaml</summary>", self.text)
        self.assertIn("name: synthetic", self.text)

    def test_table1_rows_and_mean(self):
        self.assertIn("| airplane | plane_a | **1200** | 1000 | 20.00% |", self.text)
        self.assertIn("| rocket | rocket_b | **550** | 500 | 10.00% |", self.text)
        self.assertIn("| **Mean** | (2 objects) | 875 | 750 | **15.00%** |", self.text)
        self.assertIn("| airplane | plane_a | **1500** | 1000 | 50.00% |", self.text)
        self.assertIn("**35.00%**", self.text)
        self.assertIn("Mean improvement at 2 robots: **15.00%**", self.text)
        self.assertIn("improvement of the mean points seen: 16.67%", self.text)
        rows, only = mr.table1(self.rep.res, 2)
        self.assertEqual([round(r["improvement"], 6) for r in rows], [20.0, 10.0])
        self.assertEqual(only, [])

    def test_summary_table(self):
        row = self.table_row(["`map_nbv`", "2"])
        cells = [c.strip() for c in row.strip("|").split("|")]
        self.assertEqual(cells[2], "875")          # mean points seen
        self.assertEqual(cells[3], "0.01")         # mean CD-l2
        self.assertEqual(cells[5], "4.00")         # rounds
        self.assertEqual(cells[8:], ["2", "2"])    # runs, objects

    def test_runtime_ratio(self):
        self.assertAlmostEqual(mr.runtime_ratio(self.rep.res, 4), 5.0)   # ratio of means
        self.assertAlmostEqual(mr.runtime_ratio(self.rep.res, 2), 2.5)
        self.assertTrue(math.isnan(mr.runtime_ratio(self.rep.res, 6)))
        row = self.table_row(["**optimal / map_nbv**"])
        self.assertIn("**2.50x**", row)
        self.assertIn("**5.00x**", row)
        self.assertIn("4 robots: 2 of 2 runs", self.text)

    def test_headline_verdicts(self):
        a = self.table_row(["(a)"])
        self.assertIn("+15.00%", a)
        self.assertTrue(a.endswith("| falls short |"), a)
        b2 = self.table_row(["(b) 2 robots"])
        self.assertIn("20.00%", b2)
        self.assertTrue(b2.endswith("| matches |"), b2)
        self.assertTrue(self.table_row(["(b) 6 robots"]).endswith("| not measured |"))
        c4 = self.table_row(["(c) 4 robots"])
        self.assertIn("5.00x", c4)
        self.assertTrue(c4.endswith("| exceeds |"), c4)
        self.assertTrue(self.table_row(["(c) 6 robots"]).endswith("| not measured |"))
        d2 = self.table_row(["(d) 2 robots"])   # (0.010 - 0.0095) / 0.0095 = +5.26 %
        self.assertIn("+5.26%", d2)
        self.assertTrue(d2.endswith("| matches |"), d2)
        e2 = self.table_row(["(e) 2 robots"])
        self.assertIn("not measured", e2)
        self.assertIn("centralized_greedy", e2)

    def test_curve_table_forward_filled(self):
        # frontier stops after round 1 (cd = 2 * CD at round 0, 1 * CD at round 1): later
        # iterations keep the mean final value 0.025
        row = self.table_row(["`frontier`", "0.05", "0.025"])
        self.assertTrue(row.endswith("| 0.025 | 0.025 |"), row)

    def test_figures_are_valid_pngs(self):
        links = re.findall(r"!\[[^\]]*\]\(([^)]+\.png)\)", self.text)
        self.assertGreaterEqual(len(links), 7)
        names = {os.path.basename(l) for l in links}
        for n in ("summary.png", "table1_points_seen.png", "fig6_cd_l2.png",
                  "fig6_coverage.png", "runtime.png", "distance.png", "headline.png",
                  "coverage_vs_round.png", "coverage_vs_distance.png", "coverage_auc.png",
                  "paired_claims.png"):
            self.assertIn(n, names)
        for l in links:
            p = os.path.join(self.folder, l)
            self.assertTrue(os.path.isfile(p), p)
            info = png_info(p)
            self.assertIsNotNone(info, "%s is not a PNG" % p)
            w, h, size = info
            self.assertGreater(size, 10 * 1024, p)
            self.assertGreaterEqual(w, 600, p)
            self.assertGreaterEqual(h, 400, p)
        w, h, _ = png_info(os.path.join(self.folder, "figures", "fig6_cd_l2.png"))
        self.assertEqual(h, 500)                  # 2 team sizes: 2/3 of 1400 x 500
        self.assertAlmostEqual(w, 933, delta=2)

    def test_missing_strategy_is_skipped(self):
        folder = make_results(os.path.join(self.tmp, "nofrontier"),
                              strategies=["map_nbv", "io_ip", "centralized_optimal"],
                              team_sizes=[4], experiment=False)
        rc, out, err = run_main([folder, "--no-figures"])
        self.assertEqual(rc, 0, err)
        self.assertIn("not drawn", out)
        self.assertFalse(os.path.exists(os.path.join(folder, "figures", "summary.png")))
        with open(os.path.join(folder, "REPORT.md")) as f:
            text = f.read()
        self.assertIn("*Skipped: strategy `frontier` not in the results", text)
        self.assertIn("skipped Table I", out)
        self.assertIn("not measured (no 2-robot `map_nbv`/`frontier` runs)", text)
        self.assertIn("No `experiment.yaml`", text)
        self.assertIn("| (c) 4 robots |", text)
        self.assertIn("5.00x", text)

    def test_screenshots_are_embedded(self):
        folder = make_results(os.path.join(self.tmp, "screens"), strategies=["map_nbv", "frontier"],
                              team_sizes=[2], experiment=False)
        shot_dir = os.path.join(folder, "figures", "screens", "box__map_nbv__2_robots")
        os.makedirs(shot_dir)
        src = os.path.join(folder, "figures")
        report = mr.make_report(folder)  # writes the plots we reuse as stand-in images
        shutil.copy(os.path.join(src, "table1_points_seen.png"), os.path.join(shot_dir, "strip_iso.png"))
        shutil.copy(os.path.join(src, "table1_points_seen.png"), os.path.join(shot_dir, "paths_top.png"))
        os.makedirs(os.path.join(folder, "figures", "screens", "empty_mission"))  # nothing to show: skipped
        mr.make_report(folder, figures=False)
        with open(report.out_path) as f:
            text = f.read()
        self.assertIn("## Looking at the missions", text)
        self.assertIn("(figures/screens/box__map_nbv__2_robots/strip_iso.png)", text)
        self.assertIn("(figures/screens/box__map_nbv__2_robots/paths_top.png)", text)
        self.assertNotIn("empty_mission", text)

    def test_ceilings_per_view_space(self):
        folder = make_results(os.path.join(self.tmp, "ceilings"), experiment=False)
        with open(os.path.join(folder, "experiment.yaml"), "w") as f:
            f.write("strategies:\n"
                    "  - map_nbv\n"
                    "  - {type: frontier, frontier: {pitch_to_centre: true, elevations_deg: [-15, 0, 15, 45, 70]}}\n"
                    "  - {type: io_ip, view_space: {type: ellipse_cap}}\n"
                    "  - {type: centralized_optimal, frontier: {}}\n"
                    "objects_resolved:\n"
                    "  - {id: plane_a, mesh: /m/plane.obj}\n"
                    "  - {id: rocket_b, mesh: /m/rocket.obj}\n")
        rows = []
        for mesh, vals in (("/m/plane.obj", {"paper": 0.95, "frontier_sphere_pitched": 0.9,
                                             "ellipse_cap": 1.0}),
                           ("/m/rocket.obj", {"paper": 0.85, "frontier_sphere_pitched": 0.7})):
            for vs, c in vals.items():
                for k in (1, 2):
                    rows.append({"mesh": mesh, "view_space": vs, "views": 36, "ceiling": c,
                                 "greedy_views": k, "greedy_coverage": c * k / 2})
        write_csv(os.path.join(folder, "ceilings.csv"), list(mr.CEILING_COLUMNS), rows)
        rep = mr.make_report(folder)
        with open(rep.out_path) as f:
            text = f.read()
        self.assertIn("### Coverage against the ceiling of each view space", text)
        # map_nbv: coverage 0.9 on both; paper ceilings 0.95 and 0.85 -> mean 0.900, ratio
        # mean(0.9/0.95, 0.9/0.85) = 1.003
        self.assertIn("| `map_nbv` | `paper` | 2 | 0.900 | 0.900 | 1.003 | 2 |", text)
        # frontier (coverage 0.7): its pitched sphere, 0.9 and 0.7 -> ratio mean(0.778, 1) = 0.889
        self.assertIn("| `frontier` | `frontier_sphere_pitched` | 4 | 0.700 | 0.800 | 0.889 | 2 |", text)
        # io_ip on ellipse_cap: only plane_a has that ceiling
        self.assertIn("| `io_ip` | `ellipse_cap` | 2 | 0.900 | 1.000 | 0.900 | 1 |", text)
        self.assertEqual(rep.ceiling_rows[("centralized_optimal", 2)][0], "paper")
        self.assertTrue(png_info(os.path.join(folder, "figures", "ceilings.png")))
        self.assertTrue(png_info(os.path.join(folder, "figures", "ceiling_distance.png")))
        # map_nbv reaches 0.9 at round 3 (team distance 60 m): 90% of both ceilings (0.855,
        # 0.765), 95% only of the rocket's (0.8075, not 0.9025): median of (60, never) = never
        self.assertIn("| `map_nbv` | 2 | 60.0 | 0 of 2 | never | 1 of 2 |", text)
        # Ceilings computed in another checkout (another root, same data folders) still join by
        # the mesh's last two path components; a mesh of none of the objects does not.
        moved = [dict(r, mesh="/elsewhere" + r["mesh"]) for r in rows]
        write_csv(os.path.join(folder, "ceilings.csv"), list(mr.CEILING_COLUMNS), moved)
        with open(mr.make_report(folder, figures=False).out_path) as f:
            self.assertIn("| `map_nbv` | `paper` | 2 | 0.900 | 0.900 | 1.003 | 2 |", f.read())
        write_csv(os.path.join(folder, "ceilings.csv"), list(mr.CEILING_COLUMNS),
                  [dict(r, mesh="/elsewhere/x.obj") for r in rows])
        with open(mr.make_report(folder, figures=False).out_path) as f:
            self.assertNotIn("| `map_nbv` | `paper` | 2 |", f.read())
        write_csv(os.path.join(folder, "ceilings.csv"), list(mr.CEILING_COLUMNS), rows)
        # A frontier sphere the tool does not compute has no ceiling, and says so.
        with open(os.path.join(folder, "experiment.yaml")) as f:
            text2 = f.read().replace("45, 70", "30")
        with open(os.path.join(folder, "experiment.yaml"), "w") as f:
            f.write(text2)
        rep = mr.make_report(folder, figures=False)
        with open(rep.out_path) as f:
            self.assertIn("No ceiling for `frontier`", f.read())
        # Bad ceilings.csv: named in the error.
        with open(os.path.join(folder, "ceilings.csv"), "a") as f:
            f.write("/m/plane.obj,paper,36,high,1,0.5\n")
        with self.assertRaises(mr.InputError) as e:
            mr.make_report(folder, figures=False)
        self.assertIn("ceilings.csv", str(e.exception))

    def test_no_ceilings_is_a_hint(self):
        self.assertIn("No `ceilings.csv` in the results folder", self.text)

    def test_subprocess_with_notes_and_out(self):
        notes = os.path.join(self.tmp, "NOTES.md")
        with open(notes, "w") as f:
            f.write("Our objects are procedural, hence the smaller gap.\n")
        out = os.path.join(self.tmp, "elsewhere", "R.md")
        p = subprocess.run([PYTHON, SCRIPT, self.folder, "--out", out, "--notes", notes,
                            "--title", "Synthetic check", "--command", "run_all.sh --seeds 1"],
                           capture_output=True, text=True, timeout=120)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(out) as f:
            text = f.read()
        self.assertTrue(text.startswith("# Synthetic check\n"))
        self.assertIn("## 7. Analysis\n\nOur objects are procedural, hence the smaller gap.", text)
        self.assertIn("## 8. Reproduce", text)
        self.assertIn("run_all.sh --seeds 1", text)
        # figure links are relative to the report's folder
        for l in re.findall(r"!\[[^\]]*\]\(([^)]+\.png)\)", text):
            self.assertTrue(os.path.isfile(os.path.join(os.path.dirname(out), l)), l)


class TestBadInput(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="mapnbv_report_bad_")
        self.folder = os.path.join(self.tmp, "r")
        rounds, runs = synthetic_rows(["map_nbv"], [2])
        os.makedirs(self.folder)
        self.rounds, self.runs = rounds, runs

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def write(self, rounds_header=None, runs_header=None):
        write_csv(os.path.join(self.folder, "rounds.csv"),
                  rounds_header or list(mr.ROUNDS_COLUMNS), self.rounds)
        write_csv(os.path.join(self.folder, "runs.csv"),
                  runs_header or list(mr.RUNS_COLUMNS), self.runs)

    def test_missing_column_exit_2_subprocess(self):
        self.write(runs_header=[c for c in mr.RUNS_COLUMNS if c != "cd_l2"])
        p = subprocess.run([PYTHON, SCRIPT, self.folder], capture_output=True, text=True,
                           timeout=120)
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn("runs.csv", p.stderr)
        self.assertIn("missing column 'cd_l2'", p.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.folder, "REPORT.md")))

    def test_non_numeric_cell(self):
        self.rounds[2]["coverage"] = "abc"     # data row 3 -> line 4
        self.write()
        rc, _, err = run_main([self.folder])
        self.assertEqual(rc, 2)
        self.assertIn("rounds.csv: line 4, column 'coverage': 'abc' is not a number", err)

    def test_non_integer_and_empty(self):
        self.runs[0]["team_size"] = "2.5"
        self.write()
        rc, _, err = run_main([self.folder])
        self.assertEqual(rc, 2)
        self.assertIn("runs.csv: line 2, column 'team_size': '2.5' is not an integer", err)
        self.runs[0]["team_size"] = 2
        self.rounds[0]["cd_l2"] = ""
        self.write()
        rc, _, err = run_main([self.folder])
        self.assertEqual(rc, 2)
        self.assertIn("line 2, column 'cd_l2': empty value", err)

    def test_missing_file_and_ragged_row(self):
        rc, _, err = run_main([self.folder])
        self.assertEqual(rc, 2)
        self.assertIn("rounds.csv: file not found", err)
        self.write()
        with open(os.path.join(self.folder, "runs.csv"), "a") as f:
            f.write("x,y\n")
        rc, _, err = run_main([self.folder])
        self.assertEqual(rc, 2)
        self.assertIn("runs.csv: line %d has 2 fields" % (len(self.runs) + 2), err)

    def test_header_only(self):
        self.rounds = []
        self.write()
        rc, _, err = run_main([self.folder])
        self.assertEqual(rc, 2)
        self.assertIn("rounds.csv: no data rows", err)



if __name__ == "__main__":
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "..", "..", "tests", "scripts"))
    import junit_xml  # noqa: E402  (shared with mapnbv_objects' suite)
    sys.exit(junit_xml.main(sys.modules[__name__], "mapnbv_evaluation.test_make_report", "test_make_report"))
