#!/usr/bin/python3
"""Unit tests for scripts/make_report.py on a small synthetic results folder.

Run:  /usr/bin/python3 -m unittest discover -s test       (from the package directory)
      /usr/bin/python3 test/test_make_report.py [--xml RESULT.xml]
With --xml the suite writes a JUnit XML result (used by catkin run_tests) and exits
non-zero on failure.
"""

import contextlib
import csv
import io
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "scripts", "make_report.py")
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))

import make_report as mr  # noqa: E402

PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable

# --------------------------------------------------------------------------------------
# Synthetic results folder with known numbers
# --------------------------------------------------------------------------------------

OBJECTS = [("plane_a", "airplane"), ("rocket_b", "rocket")]
STRATEGIES = ["map_nbv", "frontier", "io_ip", "centralized_optimal"]
TEAM_SIZES = [2, 4]

# final points seen: Table I at 2 robots 1200 vs 1000 -> 20.00 %, 550 vs 500 -> 10.00 %
# (mean 15.00 %); at 4 robots 1500 vs 1000 -> 50.00 %, 600 vs 500 -> 20.00 % (mean 35.00 %)
POINTS = {
    (2, "map_nbv"): [1200, 550], (2, "frontier"): [1000, 500],
    (2, "io_ip"): [900, 450], (2, "centralized_optimal"): [1250, 560],
    (4, "map_nbv"): [1500, 600], (4, "frontier"): [1000, 500],
    (4, "io_ip"): [1100, 520], (4, "centralized_optimal"): [1520, 610],
}
# final CD-l2: map_nbv mean 0.010, io_ip mean 0.0125 -> 20.00 % lower; optimal mean 0.0095
CD = {
    "map_nbv": [0.008, 0.012], "frontier": [0.02, 0.03], "io_ip": [0.0125, 0.0125],
    "centralized_optimal": [0.009, 0.010],
}
# assignment ms per round: ratio of means at 4 robots = 100 / 20 = 5.00x (mean of the
# per-object ratios would be 6), at 2 robots 25 / 10 = 2.50x
ASSIGN = {
    (2, "map_nbv"): [10, 10], (2, "centralized_optimal"): [25, 25],
    (4, "map_nbv"): [10, 30], (4, "centralized_optimal"): [80, 120],
    (2, "frontier"): [1, 1], (4, "frontier"): [2, 2], (2, "io_ip"): [3, 3], (4, "io_ip"): [5, 5],
}
N_ROUNDS = {"map_nbv": 4, "frontier": 2, "io_ip": 3, "centralized_optimal": 4}  # incl. stop row

EXPERIMENT_YAML = "name: synthetic\nstrategies: [map_nbv, frontier, io_ip, centralized_optimal]\n"
COMMIT = "0db9f0d1a2b3"
NEW_ROUNDS_HEADER = list(mr.ROUNDS_COLUMNS) + list(mr.ROUNDS_NEW_COLUMNS)
NEW_RUNS_HEADER = list(mr.RUNS_COLUMNS) + list(mr.RUNS_NEW_COLUMNS)


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for r in rows:
            w.writerow([r[c] if c in r else "" for c in header])


def synthetic_rows(strategies=STRATEGIES, team_sizes=TEAM_SIZES, seed=1):
    rounds, runs = [], []
    for t in team_sizes:
        for s in strategies:
            for oi, (obj, cls) in enumerate(OBJECTS):
                pts, cd = POINTS[(t, s)][oi], CD[s][oi]
                cov = 0.9 if s != "frontier" else 0.7
                R = N_ROUNDS[s]
                ams = ASSIGN[(t, s)][oi]
                base = {"object": obj, "class": cls, "source": "procedural", "strategy": s,
                        "team_size": t, "seed": seed}
                for rd in range(R):
                    frac = (rd + 1) / R
                    for rid in range(t):
                        stop = rd == R - 1
                        r = dict(base, robot_id=rid, round=rd,
                                 status="stopped" if stop else "chosen",
                                 robot_points_seen=int(pts * frac / t) + rid,
                                 team_points_seen=int(pts * frac),
                                 cd_l2=cd * (R - rd), coverage=cov * frac,
                                 distance_flown=10.0 * rd, planning_ms=ams / t,
                                 assignment_ms=ams, bytes_sent=1000 * (rd + 1),
                                 gain="" if stop else 0.5, view_index="" if stop else rd,
                                 subgraph_size=t,
                                 # the evaluator's running sum: robots up to rid this round,
                                 # the others at the previous round
                                 team_distance_flown=10.0 * rd * (rid + 1)
                                 + 10.0 * max(rd - 1, 0) * (t - rid - 1),
                                 coverage_strict=0.8 * cov * frac,
                                 fscore_strict=0.7 * cov * frac, cd_l2_accuracy=cd * (R - rd) / 2)
                        rounds.append(r)
                runs.append(dict(base, rounds=R, team_points_seen=pts, cd_l2=cd, coverage=cov,
                                 distance_flown_total=10.0 * (R - 1) * t,
                                 distance_flown_max=10.0 * (R - 1), planning_ms_mean=ams / t,
                                 assignment_ms_mean=ams,
                                 assignment_optimal=1 if s == "centralized_optimal" else "",
                                 bytes_sent_total=1000 * R * t, wall_s=1.5,
                                 coverage_strict=0.8 * cov, fscore_strict=0.7 * cov,
                                 cd_l2_accuracy=cd / 2, fallbacks=1 if s == "map_nbv" else 0,
                                 commit=COMMIT))
    return rounds, runs


def write_tables(folder, rounds, runs, new_format=True):
    """rounds.csv and runs.csv in the new layout (with the newer columns) or the old one."""
    os.makedirs(folder, exist_ok=True)
    write_csv(os.path.join(folder, "rounds.csv"),
              NEW_ROUNDS_HEADER if new_format else list(mr.ROUNDS_COLUMNS), rounds)
    write_csv(os.path.join(folder, "runs.csv"),
              NEW_RUNS_HEADER if new_format else list(mr.RUNS_COLUMNS), runs)


def make_results(folder, strategies=STRATEGIES, team_sizes=TEAM_SIZES, experiment=True,
                 new_format=True):
    rounds, runs = synthetic_rows(strategies, team_sizes)
    write_tables(folder, rounds, runs, new_format)
    if experiment:
        with open(os.path.join(folder, "experiment.yaml"), "w") as f:
            f.write(EXPERIMENT_YAML + ("commit: %s\n" % COMMIT if new_format else ""))
    return folder


def run_main(argv):
    """mr.main(argv) with stdout / stderr captured: (rc, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = mr.main(argv)
    return rc, out.getvalue(), err.getvalue()


def png_info(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    w, h = struct.unpack(">II", head[16:24])
    return w, h, os.path.getsize(path)


def round_row(obj, strategy, team_size, seed, rd, value, robot_id=0):
    """A minimal typed rounds row for the aggregation functions."""
    return {"object": obj, "class": "c", "source": "s", "strategy": strategy,
            "team_size": team_size, "seed": seed, "robot_id": robot_id, "round": rd,
            "cd_l2": value, "coverage": value}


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


# --------------------------------------------------------------------------------------
# Newer analysis: metrics that separate strategies, paired comparisons, source stamp
# --------------------------------------------------------------------------------------

# A hand-computed pair of 2-robot missions on one object (seed 1):
#   (round, robot, status, robot distance so far, coverage (2%), coverage_strict)
HAND = {
    "map_nbv": [(0, 0, "chosen", 10, 0.6, 0.5), (0, 1, "chosen", 20, 0.6, 0.5),
                (1, 0, "chosen", 30, 0.9, 0.8), (1, 1, "chosen", 30, 0.9, 0.8),
                (2, 0, "stopped", 30, 0.9, 0.8), (2, 1, "stopped", 30, 0.9, 0.8)],
    # robot 1 stops in round 2 and has no row in round 3
    "frontier": [(0, 0, "chosen", 20, 0.55, 0.4), (0, 1, "chosen", 20, 0.55, 0.4),
                 (1, 0, "chosen", 40, 0.8, 0.7), (1, 1, "chosen", 40, 0.8, 0.7),
                 (2, 0, "chosen", 60, 0.85, 0.75), (2, 1, "stopped", 40, 0.85, 0.75),
                 (3, 0, "stopped", 60, 0.85, 0.75)],
}
# Team distance per round: map_nbv 30, 60, 60; frontier 40, 80, 100, 100.  Budget D = 100 m.
# Initial capture estimate (lowest first record): coverage_strict 0.4, coverage 0.55.
# Area / D, coverage_strict: map_nbv (0.4 * 30 + 0.5 * 30 + 0.8 * 40) / 100 = 0.59;
#   frontier (0.4 * 80 + 0.7 * 20) / 100 = 0.46.
# Area / D, coverage (old tables): map_nbv (0.55 * 30 + 0.6 * 30 + 0.9 * 40) / 100 = 0.705;
#   frontier (0.55 * 80 + 0.8 * 20) / 100 = 0.60.
# Ceilings: paper 1.0 (map_nbv), frontier_sphere 0.9 (frontier).  90%: map_nbv 0.9 at 60 m,
# frontier 0.81 at 100 m (0.85); 95%: map_nbv 0.95 never, frontier 0.855 never.
HAND_RUNS = {
    "map_nbv": dict(rounds=2, team_points_seen=1000, cd_l2=0.01, coverage=0.9,
                    distance_flown_total=60, distance_flown_max=30, coverage_strict=0.8,
                    fscore_strict=0.7, cd_l2_accuracy=0.005, fallbacks=1),
    "frontier": dict(rounds=3, team_points_seen=900, cd_l2=0.02, coverage=0.85,
                     distance_flown_total=100, distance_flown_max=60, coverage_strict=0.75,
                     fscore_strict=0.6, cd_l2_accuracy=0.008, fallbacks=0),
}


def hand_rows():
    rounds, runs = [], []
    for s, plan in HAND.items():
        base = {"object": "box", "class": "crate", "source": "procedural", "strategy": s,
                "team_size": 2, "seed": 1}
        flown = {}
        for rd, rid, status, dist, cov, cs in plan:
            flown[rid] = dist
            rounds.append(dict(base, robot_id=rid, round=rd, status=status,
                               robot_points_seen=100, team_points_seen=500, cd_l2=0.01,
                               coverage=cov, distance_flown=dist, planning_ms=1,
                               assignment_ms=2, bytes_sent=10, subgraph_size=2,
                               team_distance_flown=sum(flown.values()), coverage_strict=cs,
                               fscore_strict=cs - 0.1, cd_l2_accuracy=0.005))
        runs.append(dict(base, planning_ms_mean=1, assignment_ms_mean=2, bytes_sent_total=20,
                         wall_s=1, commit=COMMIT, **HAND_RUNS[s]))
    return rounds, runs


def make_hand(folder, new_format=True):
    rounds, runs = hand_rows()
    write_tables(folder, rounds, runs, new_format)
    with open(os.path.join(folder, "experiment.yaml"), "w") as f:
        f.write("strategies: [map_nbv, frontier]\n"
                "objects_resolved:\n  - {id: box, mesh: /m/box.obj}\n"
                + ("commit: %s\n" % COMMIT if new_format else ""))
    write_csv(os.path.join(folder, "ceilings.csv"), list(mr.CEILING_COLUMNS),
              [{"mesh": "/m/box.obj", "view_space": vs, "views": 36, "ceiling": c,
                "greedy_views": 1, "greedy_coverage": c / 2}
               for vs, c in (("paper", 1.0), ("frontier_sphere", 0.9))])
    return folder


# Six objects x three seeds at 2 robots with known effects, per object and seed:
#   points: map_nbv exactly 10% more than frontier        -> (a) +10%, supported
#   CD-l2: io_ip exactly 1.25 x map_nbv's                  -> (b) +20%, supported
#   coverage_strict: map_nbv 3 points below frontier       -> (f) -3 points, contradicted
#   team distance: map_nbv +6, -6, +3, -3, +1, -1 % of frontier's -> (g) mean 0, inconclusive
SEED_OBJECTS = 6
SEEDS = [1, 2, 3]
DIST_EFFECT = [0.06, -0.06, 0.03, -0.03, 0.01, -0.01]


def seed_rows(commits=None):
    """commits: {(object index, strategy, seed): commit} overrides (default COMMIT)."""
    rounds, runs = [], []
    commits = commits or {}
    for i in range(SEED_OBJECTS):
        for seed in SEEDS:
            f_pts = 1000.0 + 100 * i + 7 * seed
            f_dist = 100.0 + 10 * i + seed
            m_cd = 0.01 * (1 + 0.1 * i) * (1 + 0.01 * seed)
            f_cs = 0.7 + 0.01 * i + 0.001 * seed
            vals = {"map_nbv": (1.1 * f_pts, m_cd, f_cs - 0.03, f_dist * (1 + DIST_EFFECT[i])),
                    "frontier": (f_pts, 0.02, f_cs, f_dist),
                    "io_ip": (900.0, 1.25 * m_cd, 0.6, 150.0)}
            for s, (pts, cd, cs, dist) in vals.items():
                base = {"object": "obj_%d" % i, "class": "c%d" % (i % 2), "source": "procedural",
                        "strategy": s, "team_size": 2, "seed": seed}
                for rd in range(2):
                    for rid in range(2):
                        rounds.append(dict(base, robot_id=rid, round=rd,
                                           status="stopped" if rd else "chosen",
                                           robot_points_seen=pts / 2, team_points_seen=pts,
                                           cd_l2=cd, coverage=cs + 0.1, distance_flown=dist / 2,
                                           planning_ms=1, assignment_ms=2, bytes_sent=10,
                                           subgraph_size=2,
                                           team_distance_flown=dist / 2 * (rid + 1),
                                           coverage_strict=cs, fscore_strict=cs,
                                           cd_l2_accuracy=cd))
                runs.append(dict(base, rounds=1, team_points_seen=pts, cd_l2=cd, coverage=cs + 0.1,
                                 distance_flown_total=dist, distance_flown_max=dist / 2,
                                 planning_ms_mean=1, assignment_ms_mean=2, bytes_sent_total=20,
                                 wall_s=1, coverage_strict=cs, fscore_strict=cs,
                                 cd_l2_accuracy=cd, fallbacks=0,
                                 commit=commits.get((i, s, seed), COMMIT)))
    return rounds, runs


def report_text(rep):
    with open(rep.out_path) as f:
        return f.read()


def claim_row(text, first_cells):
    """The row of the paired-comparison table that starts with these cells."""
    text = text[text.index("## Paired comparisons over objects"):]
    prefix = "| " + " | ".join(first_cells) + " |"
    hits = [l for l in text.splitlines() if l.startswith(prefix)]
    return hits[0] if hits else None


class TestBootstrapAndVerdicts(unittest.TestCase):
    def test_bootstrap_is_deterministic(self):
        v = [3.1, -1.7, 4.4, 1.05, -5.3, 9.2, 2.6, 6.01, 0.33]
        a = mr.bootstrap_mean_ci(v)
        b = mr.bootstrap_mean_ci(list(v))
        self.assertEqual(a, b)
        self.assertAlmostEqual(a[0], sum(v) / len(v))
        self.assertLess(a[1], a[0])
        self.assertGreater(a[2], a[0])
        c = mr.bootstrap_mean_ci(v, seed=mr.BOOTSTRAP_SEED + 1)   # another stream: close, not equal
        self.assertNotEqual(a[1:], c[1:])
        self.assertAlmostEqual(a[1], c[1], delta=1.0)

    def test_bootstrap_known_and_null_effect(self):
        est, lo, hi = mr.bootstrap_mean_ci([10.0] * 6)
        self.assertEqual((est, lo, hi), (10.0, 10.0, 10.0))
        est, lo, hi = mr.bootstrap_mean_ci([6.0, -6.0, 3.0, -3.0, 1.0, -1.0])
        self.assertAlmostEqual(est, 0.0)
        self.assertLess(lo, 0.0)
        self.assertGreater(hi, 0.0)
        self.assertTrue(all(math.isnan(x) for x in mr.bootstrap_mean_ci([float("nan")])))

    def test_verdict_ci(self):
        self.assertEqual(mr.verdict_ci(1.0, 2.0, 1, n=5), "supported")
        self.assertEqual(mr.verdict_ci(-2.0, -1.0, 1, n=5), "contradicted")
        self.assertEqual(mr.verdict_ci(-1.0, 2.0, 1, n=5), "inconclusive")
        self.assertEqual(mr.verdict_ci(-2.0, -1.0, -1, n=5), "supported")
        self.assertEqual(mr.verdict_ci(1.0, 2.0, 1, n=2), "inconclusive")     # too few objects
        self.assertEqual(mr.verdict_ci(-4.0, 3.0, band=5.0, n=5), "supported")
        self.assertEqual(mr.verdict_ci(6.0, 9.0, band=5.0, n=5), "contradicted")
        self.assertEqual(mr.verdict_ci(-4.0, 9.0, band=5.0, n=5), "inconclusive")
        self.assertEqual(mr.verdict_ci(float("nan"), 1.0), "not measured")

    def test_per_object_statistic(self):
        self.assertAlmostEqual(mr.per_object_statistic(110.0, 100.0, "rel"), 10.0)
        self.assertAlmostEqual(mr.per_object_statistic(8.0, 10.0, "red"), 20.0)
        self.assertAlmostEqual(mr.per_object_statistic(0.67, 0.70, "pp"), -3.0)
        self.assertAlmostEqual(mr.per_object_statistic(2.0, 1.0, "logratio"), math.log(2.0))
        self.assertTrue(math.isnan(mr.per_object_statistic(1.0, 0.0, "rel")))


class TestHandMission(unittest.TestCase):
    """The per-mission numbers of HAND, computed by hand (see the comment above HAND)."""

    def setUp(self):
        rounds, _ = hand_rows()
        self.series = mr.mission_series(rounds)
        self.m = {k[3]: v for k, v in self.series.items()}   # by strategy
        old = [dict(r, team_distance_flown=float("nan")) for r in rounds]
        self.old = {k[3]: v for k, v in mr.mission_series(old).items()}

    def test_team_distance_per_round(self):
        self.assertEqual([r["distance"] for r in self.m["map_nbv"]], [30, 60, 60])
        self.assertEqual([r["distance"] for r in self.m["frontier"]], [40, 80, 100, 100])
        # old tables: the sum of each robot's last distance_flown (robot 1 gone in round 3)
        self.assertEqual([r["distance"] for r in self.old["frontier"]], [40, 80, 100, 100])
        self.assertEqual([r["coverage_strict"] for r in self.m["frontier"]],
                         [0.4, 0.7, 0.75, 0.75])

    def test_area_and_initial_value(self):
        self.assertEqual(set(mr.budgets(self.series).values()), {100})
        self.assertEqual(set(mr.initial_values(self.series, "coverage_strict").values()), {0.4})
        self.assertAlmostEqual(mr.coverage_auc(self.m["map_nbv"], "coverage_strict", 100, 0.4),
                               0.59)
        self.assertAlmostEqual(mr.coverage_auc(self.m["frontier"], "coverage_strict", 100, 0.4),
                               0.46)
        # with 0 before the first record: (0.5 * 30 + 0.8 * 40) / 100
        self.assertAlmostEqual(mr.coverage_auc(self.m["map_nbv"], "coverage_strict", 100), 0.47)
        # a budget shorter than the mission: (0.4 * 30 + 0.5 * 10) / 40
        self.assertAlmostEqual(mr.coverage_auc(self.m["map_nbv"], "coverage_strict", 40, 0.4),
                               0.425)
        v = mr.step_values(self.m["map_nbv"], "coverage_strict", [0, 29.9, 30, 59.9, 60, 500], 0.4)
        self.assertEqual(v.tolist(), [0.4, 0.4, 0.5, 0.5, 0.8, 0.8])
        _, per = mr.auc_table(self.series, "coverage_strict")
        self.assertEqual(sorted(round(v, 6) for v in per.values()), [0.46, 0.59])

    def test_distance_to_reach(self):
        self.assertEqual(mr.distance_to_reach(self.m["map_nbv"], "coverage", 0.9), 60)
        self.assertEqual(mr.distance_to_reach(self.m["frontier"], "coverage", 0.81), 100)
        self.assertEqual(mr.distance_to_reach(self.m["frontier"], "coverage", 0.855),
                         float("inf"))

    def test_report_sections(self):
        tmp = tempfile.mkdtemp(prefix="mapnbv_report_hand_")
        self.addCleanup(shutil.rmtree, tmp, True)
        text = report_text(mr.make_report(make_hand(os.path.join(tmp, "new")), figures=False))
        self.assertIn("| strategy | team size | coverage (2%) | coverage (1%) | F-score (1%) | "
                      "CD-l2 gt->cloud (m^2) | CD-l2 cloud->gt (m^2) | points seen | team distance "
                      "(m) | rounds | fallback decisions | objects | seeds |", text)
        self.assertIn("| `map_nbv` | 2 | 0.900 | 0.800 | 0.700 | 0.01 | 0.005 | 1000 | 60.0 | "
                      "2.00 | 1.00 | 1 | 1 |", text)
        self.assertIn("| `map_nbv` | 0.590 |", text)
        self.assertIn("| `frontier` | 0.460 |", text)
        self.assertIn("| budget D (m, mean) | 100.0 |", text)
        self.assertIn("| `map_nbv` | 2 | 60.0 | 0 of 1 | never | 1 of 1 |", text)
        self.assertIn("| `frontier` | 2 | 100.0 | 0 of 1 | never | 1 of 1 |", text)
        self.assertIn("Coverage (1%), 2 robots (mean over objects):", text)
        self.assertIn("| `frontier` | 0.400 | 0.700 | 0.750 | 0.750 |", text)

    def test_old_tables_need_a_rerun(self):
        tmp = tempfile.mkdtemp(prefix="mapnbv_report_old_")
        self.addCleanup(shutil.rmtree, tmp, True)
        folder = make_hand(os.path.join(tmp, "old"), new_format=False)
        rc, out, err = run_main([folder, "--no-figures"])
        self.assertEqual(rc, 0, err)
        self.assertIn("skipped new metrics (re-run needed)", out)
        with open(os.path.join(folder, "REPORT.md")) as f:
            text = f.read()
        lines = [l for l in text.splitlines() if l.startswith("*Re-run needed")]
        self.assertEqual(len(lines), 1)
        self.assertIn("coverage and F-score at 1%", lines[0])
        self.assertIn("team distance is summed from each robot's `distance_flown`", lines[0])
        self.assertIn("**Source:** commit not recorded", text)
        self.assertNotIn("coverage (1%)", text)
        # 2% coverage and summed distances instead: areas 0.705 / 0.600, same reach rows
        self.assertIn("| `map_nbv` | 0.705 |", text)
        self.assertIn("| `frontier` | 0.600 |", text)
        self.assertIn("| `map_nbv` | 2 | 60.0 | 0 of 1 | never | 1 of 1 |", text)
        self.assertIn("| `map_nbv` | 2 | 0.900 | 0.01 | 1000 | 60.0 | 2.00 | 1 | 1 |", text)
        self.assertIn("not measured (re-run needed: no `coverage_strict` in `runs.csv`)", text)
        for h in ("## 1. Summary", "## 6. Side by side with the paper", "## 7. Reproduce"):
            self.assertIn(h, text)

    def test_old_rows_under_new_header(self):
        """An old mission's row merged under the new header is padded, and said so."""
        tmp = tempfile.mkdtemp(prefix="mapnbv_report_mixed_")
        self.addCleanup(shutil.rmtree, tmp, True)
        folder = make_hand(os.path.join(tmp, "mixed"))
        with open(os.path.join(folder, "runs.csv")) as f:
            lines = f.read().splitlines()
        fields = lines[2].split(",")
        lines[2] = ",".join(fields[:len(mr.RUNS_COLUMNS)])       # frontier's row, old layout
        with open(os.path.join(folder, "runs.csv"), "w") as f:
            f.write("\n".join(lines) + "\n")
        rep = mr.make_report(folder, figures=False)
        text = report_text(rep)
        self.assertIn("1 row of `runs.csv` lacks the newer columns", text)
        self.assertIn("`(none)` (1 mission)", text)
        self.assertTrue(math.isnan([r for r in rep.res.runs
                                    if r["strategy"] == "frontier"][0]["coverage_strict"]))
        with open(os.path.join(folder, "runs.csv"), "a") as f:   # shorter still: an error
            f.write(",".join(fields[:5]) + "\n")
        with self.assertRaises(mr.InputError) as e:
            mr.make_report(folder, figures=False)
        self.assertIn("has 5 fields, the header has %d" % len(NEW_RUNS_HEADER), str(e.exception))


class TestSeedsReport(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="mapnbv_report_seeds_")
        rounds, runs = seed_rows()
        cls.folder = os.path.join(cls.tmp, "seeds")
        write_tables(cls.folder, rounds, runs)
        cls.rep = mr.make_report(cls.folder, figures=False)
        cls.text = report_text(cls.rep)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def claim(self, cid, team_size):
        return [c for c in self.rep.claims if c["id"] == cid and c["team_size"] == team_size][0]

    def test_known_effect_supported(self):
        row = claim_row(self.text, ["(a)"])
        self.assertIsNotNone(row)
        self.assertTrue(row.endswith("| 2 | +19.41% | +10.00% [+10.00%, +10.00%] | 6 | 3 | "
                                     "supported |"), row)
        b = self.claim("(b)", 2)
        self.assertAlmostEqual(b["estimate"], 20.0)
        self.assertEqual(b["verdict"], "supported")
        self.assertEqual(self.claim("(b)", 4)["verdict"], "not measured")
        self.assertIn("not measured (no 4-robot `map_nbv`/`io_ip` runs)", self.text)

    def test_contradicted_and_null_effect(self):
        f = self.claim("(f)", 2)
        self.assertAlmostEqual(f["estimate"], -3.0)
        self.assertEqual(f["verdict"], "contradicted")
        self.assertIn("| -3.00 pts [-3.00 pts, -3.00 pts] | 6 | 3 | contradicted |", self.text)
        g = self.claim("(g)", 2)
        self.assertAlmostEqual(g["estimate"], 0.0, places=9)
        self.assertLess(g["low"], 0.0)
        self.assertGreater(g["high"], 0.0)
        self.assertEqual(g["verdict"], "inconclusive")
        self.assertEqual((g["n"], g["seeds"]), (6, [3]))

    def test_deterministic_between_reports(self):
        again = mr.make_report(self.folder, out=os.path.join(self.tmp, "again.md"), figures=False)
        def numbers(claims):
            return [repr((c["estimate"], c["low"], c["high"])) for c in claims]  # nan == nan
        self.assertEqual(numbers(again.claims), numbers(self.rep.claims))
        self.assertEqual(len(again.claims), len(self.rep.claims))

    def test_stop_table_over_seeds(self):
        d = self.rep.stop[("frontier", 2)]
        self.assertEqual((d["n_objects"], d["seeds"]), (6, 3))
        self.assertAlmostEqual(d["team_points_seen"], 1000 + 250 + 14)
        self.assertIn("Seeds in the results: 1, 2, 3.", self.text)
        self.assertIn("**Source:** runs from commit `0db9f0d1a2b3`.", self.text)
        self.assertNotIn("Warning", self.text)

    def test_mixed_commits_warn(self):
        rounds, runs = seed_rows({(0, "map_nbv", 1): COMMIT + "+dirty",
                                  (1, "frontier", 2): "1111aaaa2222"})
        folder = os.path.join(self.tmp, "mixed_commits")
        write_tables(folder, rounds, runs)
        with open(os.path.join(folder, "experiment.yaml"), "w") as f:
            f.write("commit: 2222bbbb3333+dirty\n")
        text = report_text(mr.make_report(folder, figures=False))
        self.assertIn("**Source:** runs from commits `0db9f0d1a2b3` (52 missions), "
                      "`0db9f0d1a2b3+dirty` (1 mission), `1111aaaa2222` (1 mission); tables "
                      "merged at `2222bbbb3333+dirty`", text)
        self.assertIn("**Warning:** the runs come from 3 different commits", text)
        self.assertIn("**Warning:** 1 of 54 missions ran from a tree with uncommitted changes",
                      text)
        self.assertIn("the merge itself ran from a dirty tree", text)


if __name__ == "__main__":
    import junit_xml  # noqa: E402
    sys.exit(junit_xml.main(sys.modules[__name__], "mapnbv_evaluation.test_make_report", "test_make_report"))
