#!/usr/bin/python3
"""Unit tests for scripts/merge_tables.py: re-run missions replace their rows, the rest stay.

Run:  /usr/bin/python3 test/test_merge_tables.py [--xml RESULT.xml]
"""

import csv
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "scripts", "merge_tables.py")
PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable

RUN_HEADER = ["object", "strategy", "team_size", "seed", "coverage", "commit"]
ROUND_HEADER = ["object", "strategy", "team_size", "seed", "robot_id", "round", "coverage"]


def write(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def folder(root, name, runs, rounds, run_header=RUN_HEADER):
    d = os.path.join(root, name)
    os.makedirs(d)
    write(os.path.join(d, "runs.csv"), run_header, runs)
    write(os.path.join(d, "rounds.csv"), ROUND_HEADER, rounds)
    return d


class MergeTables(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix="mapnbv_test_merge_")
        # Committed: map_nbv and frontier at 2 robots, seeds 1-2; map_nbv seed 1 had 3 rounds.
        self.base = folder(self.root, "base",
                           [["tower", "map_nbv", "2", "1", "0.90", "aaa"], ["tower", "map_nbv", "2", "2", "0.91", "aaa"],
                            ["tower", "frontier", "2", "1", "0.80", "aaa"]],
                           [["tower", "map_nbv", "2", "1", r, k, "0.9"] for k in "012" for r in "01"] +
                           [["tower", "map_nbv", "2", "2", "0", "0", "0.91"],
                            ["tower", "frontier", "2", "1", "0", "0", "0.8"]])

    def tearDown(self):
        shutil.rmtree(self.root, ignore_errors=True)

    def run_merge(self, *args):
        return subprocess.run([PYTHON, SCRIPT, self.base] + list(args), capture_output=True, text=True)

    def test_rerun_missions_replace_theirs_and_the_rest_stay(self):
        # The re-run: map_nbv seed 1 again (now 1 round, a new column) and a new seed 3.
        rerun = folder(self.root, "rerun",
                       [["tower", "map_nbv", "2", "1", "0.95", "bbb", "7"], ["tower", "map_nbv", "2", "3", "0.93", "bbb", "5"]],
                       [["tower", "map_nbv", "2", "1", "0", "0", "0.95"], ["tower", "map_nbv", "2", "3", "0", "0", "0.93"]],
                       run_header=RUN_HEADER + ["fallbacks"])
        out = self.run_merge(rerun)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("1 missions replaced, 1 added, 4 in all", out.stdout)
        runs = read(os.path.join(self.base, "runs.csv"))
        self.assertEqual([(r["seed"], r["strategy"], r["commit"]) for r in runs],
                         [("1", "map_nbv", "bbb"), ("2", "map_nbv", "aaa"), ("1", "frontier", "aaa"), ("3", "map_nbv", "bbb")])
        self.assertEqual(runs[0]["fallbacks"], "7")
        self.assertEqual(runs[1]["fallbacks"], "")  # the committed rows lack the column: empty, not invented
        rounds = read(os.path.join(self.base, "rounds.csv"))
        seed1 = [r for r in rounds if r["strategy"] == "map_nbv" and r["seed"] == "1"]
        self.assertEqual([(r["round"], r["coverage"]) for r in seed1], [("0", "0.95")])  # all 6 old rows gone
        self.assertEqual(len(rounds), 4)
        self.assertEqual(rounds[-1]["seed"], "3")

    def test_dry_run_writes_nothing_and_bad_input_is_named(self):
        before = open(os.path.join(self.base, "runs.csv")).read()
        rerun = folder(self.root, "rerun", [["tower", "map_nbv", "2", "1", "0.95", "bbb"]],
                       [["tower", "map_nbv", "2", "1", "0", "0", "0.95"]])
        out = self.run_merge(rerun, "--dry-run")
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("dry run", out.stdout)
        self.assertEqual(open(os.path.join(self.base, "runs.csv")).read(), before)
        # A re-run whose rounds.csv misses a mission its runs.csv has: refused, nothing written.
        odd = folder(self.root, "odd", [["tower", "random", "2", "1", "0.5", "bbb"]], [])
        out = self.run_merge(odd)
        self.assertEqual(out.returncode, 2)
        self.assertIn("random", out.stderr)
        self.assertEqual(open(os.path.join(self.base, "runs.csv")).read(), before)
        # Not a results folder; a table without the key columns.
        out = self.run_merge(os.path.join(self.root, "nowhere"))
        self.assertEqual(out.returncode, 2)
        self.assertIn("cannot read", out.stderr)
        bad = folder(self.root, "bad", [["tower", "map_nbv", "2", "1", "0.9", "x"]], [], run_header=["object", "strategy", "team_size", "sd", "coverage", "commit"])
        out = self.run_merge(bad)
        self.assertEqual(out.returncode, 2)
        self.assertIn("seed", out.stderr)
        self.assertEqual(open(os.path.join(self.base, "runs.csv")).read(), before)


if __name__ == "__main__":
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "..", "..", "tests", "scripts"))
    import junit_xml  # noqa: E402  (shared with mapnbv_objects' suite)
    sys.exit(junit_xml.main(sys.modules[__name__], "mapnbv_evaluation.test_merge_tables", "test_merge_tables"))
