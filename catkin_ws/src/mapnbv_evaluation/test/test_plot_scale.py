#!/usr/bin/python3
"""Unit tests for scripts/plot_scale.py on a synthetic results folder with known numbers.

Run:  /usr/bin/python3 test/test_plot_scale.py [--xml RESULT.xml]
"""

import csv
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "scripts", "plot_scale.py")
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))

import plot_scale as ps  # noqa: E402

PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
ROUND_HEADER = ["object", "class", "source", "strategy", "team_size", "seed", "robot_id", "round", "status",
                "assignment_ms"]
RUN_HEADER = ["object", "strategy", "team_size", "seed", "rounds", "coverage", "distance_flown_total"]


def write(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


class PlotScale(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="mapnbv_test_scale_")
        rounds, runs = [], []
        for team in (8, 32):
            for seed in (1, 2):
                # Round 0: two subgraphs (robots 0-1: 100 ms, robots 2+: 40 ms + team ms): the
                # round's time is the slower. Round 1: 50 ms. Round 2: everyone stopped (not counted).
                for rid in range(team):
                    ms0 = 100.0 if rid < 2 else 40.0 + team
                    rounds.append(["ship", "watercraft", "procedural", "map_nbv", team, seed, rid, 0, "chosen", ms0])
                    rounds.append(["ship", "watercraft", "procedural", "map_nbv", team, seed, rid, 1,
                                   "chosen" if rid == 0 else "stopped", 50.0 if rid == 0 else 0.0])
                    rounds.append(["ship", "watercraft", "procedural", "map_nbv", team, seed, rid, 2, "stopped", 0.0])
                runs.append(["ship", "map_nbv", team, seed, 2, 0.8 + 0.01 * seed + team / 1000.0, 100.0 * team])
        write(os.path.join(self.dir, "rounds.csv"), ROUND_HEADER, rounds)
        write(os.path.join(self.dir, "runs.csv"), RUN_HEADER, runs)

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def test_summary_takes_the_slowest_subgraph_per_round_and_means_over_seeds(self):
        rows = ps.scale_summary(self.dir)
        self.assertEqual([(r["object"], r["team_size"]) for r in rows], [("ship", 8), ("ship", 32)])
        small, large = rows
        self.assertEqual(small["seeds"], 2)
        self.assertAlmostEqual(small["coverage"], 0.8 + 0.015 + 0.008)
        self.assertAlmostEqual(large["distance"], 3200.0)
        self.assertAlmostEqual(small["rounds"], 2.0)
        # Round 0: max(100, 48) = 100 at 8 robots, max(100, 72) = 100 at 32; round 1: 50.
        self.assertAlmostEqual(small["round_ms_max"], 100.0)
        self.assertAlmostEqual(small["round_ms_median"], 75.0)  # rounds 0 and 1; round 2 all stopped

    def test_command_line_writes_the_table_and_a_figure(self):
        out = subprocess.run([PYTHON, SCRIPT, self.dir, "--command", "mapnbv_evaluate --experiment x"],
                             capture_output=True, text=True)
        self.assertEqual(out.returncode, 0, out.stderr)
        with open(os.path.join(self.dir, "SCALE.md")) as f:
            text = f.read()
        self.assertIn("| ship | map_nbv | 32 | 2 | 0.847 | - | 3200 | 2.0 | 75 | 100 |", text)
        self.assertIn("mapnbv_evaluate --experiment x", text)
        png = os.path.join(self.dir, "figures", "scale.png")
        with open(png, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        self.assertGreater(os.path.getsize(png), 10000)  # four panels drawn, not an empty canvas

    def test_coverage_at_one_percent_and_commits_when_the_runs_have_them(self):
        rows = []
        with open(os.path.join(self.dir, "runs.csv"), newline="") as f:
            for i, r in enumerate(csv.DictReader(f)):
                rows.append([r[c] for c in RUN_HEADER] + [0.5 + 0.1 * (i % 2), "abc123" if i < 2 else "def456"])
        write(os.path.join(self.dir, "runs.csv"), RUN_HEADER + ["coverage_strict", "commit"], rows)
        summary = ps.scale_summary(self.dir)
        self.assertAlmostEqual(summary[0]["coverage_strict"], 0.55)  # seeds 1 and 2: 0.5 and 0.6
        self.assertEqual(summary[0]["commits"], ["abc123"])
        self.assertEqual(summary[1]["commits"], ["def456"])
        text = ps.markdown(summary, "")
        self.assertIn("| ship | map_nbv | 8 | 2 | 0.823 | 0.550 | 800 |", text)
        self.assertIn("Commit(s): abc123, def456.", text)

    def test_bad_input_names_the_file_and_the_column(self):
        write(os.path.join(self.dir, "runs.csv"), ["object", "strategy"], [["ship", "map_nbv"]])
        out = subprocess.run([PYTHON, SCRIPT, self.dir], capture_output=True, text=True)
        self.assertEqual(out.returncode, 2)
        self.assertIn("runs.csv", out.stderr)
        self.assertIn("coverage", out.stderr)
        with open(os.path.join(self.dir, "rounds.csv"), "a") as f:
            f.write("ship,watercraft,procedural,map_nbv,8,1,0,5,chosen,fast\n")
        with self.assertRaises(ps.InputError) as e:
            ps.round_times(ps.read_csv(os.path.join(self.dir, "rounds.csv"), ps.ROUND_COLUMNS), "rounds.csv")
        self.assertIn("assignment_ms", str(e.exception))
        self.assertIn("fast", str(e.exception))
        shutil.rmtree(self.dir)
        out = subprocess.run([PYTHON, SCRIPT, self.dir], capture_output=True, text=True)
        self.assertEqual(out.returncode, 2)
        self.assertIn("cannot read", out.stderr)


if __name__ == "__main__":
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "..", "..", "tests", "scripts"))
    import junit_xml  # noqa: E402  (shared with mapnbv_objects' suite)
    sys.exit(junit_xml.main(sys.modules[__name__], "mapnbv_evaluation.test_plot_scale", "test_plot_scale"))
