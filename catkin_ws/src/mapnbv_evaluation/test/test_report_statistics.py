#!/usr/bin/python3
"""Unit tests for scripts/make_report.py's newer analysis: metrics that separate strategies
(strict coverage, curves per metre, area, distance to reach a share of the ceiling), paired
bootstrap comparisons and verdicts over seeds, and the source stamp of the results.

Run:  /usr/bin/python3 test/test_report_statistics.py [--xml RESULT.xml]
"""

import math
import os
import shutil
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from report_fixtures import (  # noqa: E402
    CD, COMMIT, NEW_RUNS_HEADER, write_csv, write_tables, run_main, mr,
)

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

    def test_claims_against_every_frontier_baseline(self):
        def baselines(strategies, cid):
            return sorted({c["b"] for c in mr.claim_specs([2, 4], strategies) if c["id"] == cid})
        self.assertEqual(baselines(["map_nbv", "frontier"], "(f)"), ["frontier"])
        both = ["map_nbv", "frontier", "frontier_pitched_cap", "oracle"]
        self.assertEqual(baselines(both, "(f)"), ["frontier", "frontier_pitched_cap"])
        self.assertEqual(baselines(both, "(g)"), ["frontier", "frontier_pitched_cap"])
        self.assertEqual(baselines(both, "(a)"), ["frontier"])  # the paper's claim: its baseline
        self.assertEqual(len([c for c in mr.claim_specs([2, 4], both) if c["id"] == "(f)"]), 4)
        profiles = mr.claim_specs([2], ["map_nbv", "map_nbv_paper", "frontier"])
        a = [c for c in profiles if c["id"] == "(a)"]
        self.assertEqual([c["a"] for c in a], ["map_nbv", "map_nbv_paper"])
        self.assertNotEqual(a[0]["text"], a[1]["text"])  # each its own row in the report
        self.assertEqual({c["b"] for c in profiles if c["id"] == "(c)"}, {"map_nbv"})  # same view space only
        self.assertEqual({c["id"] for c in profiles if c["a"] == "map_nbv_paper"}, {"(a)", "(f)", "(g)"})

    def test_view_space_follows_the_planner_config(self):
        tmp = tempfile.mkdtemp(prefix="mapnbv_report_config_")
        try:
            os.makedirs(os.path.join(tmp, "profiles", "paper"))
            with open(os.path.join(tmp, "planner.yaml"), "w") as f:
                f.write("tau: 0.95\nplanner:\n  candidates:\n    type: pitched_cap\n")
            with open(os.path.join(tmp, "profiles", "paper", "planner.yaml"), "w") as f:
                f.write("planner:\n  candidates:\n    type: paper\n")
            exp = {"strategies": ["io_ip", {"type": "map_nbv"}, {"type": "map_nbv", "name": "p", "profile": "paper"},
                                  {"type": "map_nbv", "name": "e", "view_space": {"type": "ellipse_cap"}},
                                  {"type": "frontier", "name": "f"}]}
            self.assertEqual(mr.strategy_view_spaces(exp, tmp), {"io_ip": "pitched_cap", "map_nbv": "pitched_cap",
                                                                 "p": "paper", "e": "ellipse_cap",
                                                                 "f": "frontier_sphere"})
            self.assertEqual(mr.planner_view_space(os.path.join(tmp, "missing")), "paper")  # built-in default
            rc, _, err = run_main([tmp, "--config-dir", os.path.join(tmp, "missing")])
            self.assertEqual(rc, 2)
            self.assertIn("--config-dir %s: no planner.yaml there" % os.path.join(tmp, "missing"), err)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)

    def test_paired_per_round(self):
        # Three objects; map_nbv is 5 points above frontier after round 0, stops after round 1
        # (keeps its value), and frontier passes it in round 2 by 5 points on every object.
        def rec(rd, v):
            return {"round": rd, "distance": 10.0 * rd, "coverage_strict": v}
        series = {}
        for o in ("a", "b", "c"):
            series[(o, "car", "procedural", "map_nbv", 2, 1)] = [rec(0, 0.60), rec(1, 0.80)]
            series[(o, "car", "procedural", "frontier", 2, 1)] = [rec(0, 0.55), rec(1, 0.80),
                                                                   rec(2, 0.85)]
            series[(o, "car", "procedural", "frontier", 4, 1)] = [rec(0, 0.1)]  # other team size
        per = mr.paired_per_round(series, "coverage_strict", "map_nbv", "frontier", 2)
        self.assertEqual([c["round"] for c in per], [0, 1, 2])
        self.assertEqual([c["n"] for c in per], [3, 3, 3])
        for c, want, verdict in zip(per, (5.0, 0.0, -5.0), ("supported", "inconclusive", "contradicted")):
            self.assertAlmostEqual(c["estimate"], want, places=6)
            self.assertEqual(c["verdict"], verdict)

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
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "..", "..", "tests", "scripts"))
    import junit_xml  # noqa: E402  (shared with mapnbv_objects' suite)
    sys.exit(junit_xml.main(sys.modules[__name__], "mapnbv_evaluation.test_report_statistics", "test_report_statistics"))
