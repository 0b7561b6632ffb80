#!/usr/bin/python3
"""The batch evaluator (mapnbv_evaluate) on a tiny benchmark: a folder of meshes x three
strategies x a team of 2, in two worker processes; the tables have a row per robot per round
and one per mission; a second call resumes (runs nothing again); the report generator turns
the tables into REPORT.md; a bad experiment file is refused naming the key."""
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.realpath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
REPORT = os.path.join(REPO, "catkin_ws", "src", "mapnbv_evaluation", "scripts", "make_report.py")


def evaluator():
    p = subprocess.run(["catkin_find", "--first-only", "--libexec", "mapnbv_core", "mapnbv_evaluate"],
                       capture_output=True, text=True)
    path = p.stdout.strip()
    return path if path else os.path.join(REPO, "catkin_ws", "devel", "lib", "mapnbv_core", "mapnbv_evaluate")


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


class BatchEvaluator(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="mapnbv_batch_")
        cls.out = os.path.join(cls.dir, "bench")
        cls.first = subprocess.run([evaluator(), "--experiment", os.path.join(HERE, "experiment.yaml"), "--out", cls.out],
                                   capture_output=True, text=True, timeout=600)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_1_runs_every_mission_and_writes_the_tables(self):
        self.assertEqual(self.first.returncode, 0, self.first.stdout + self.first.stderr)
        self.assertIn("2 objects x 3 strategies x 1 team sizes x 1 seeds = 6 missions", self.first.stdout)
        self.assertIn("[   6/6] 100%", self.first.stdout)  # progress line per mission
        runs = read(os.path.join(self.out, "runs.csv"))
        self.assertEqual(sorted((r["object"], r["strategy"]) for r in runs),
                         sorted((o, s) for o in ("box", "l_building") for s in ("map_nbv", "frontier", "independent")))
        for r in runs:
            self.assertEqual(r["class"], "buildings")  # folder name as class
            self.assertEqual(r["team_size"], "2")
            self.assertGreater(int(r["team_points_seen"]), 0)
            self.assertGreater(float(r["coverage"]), 0.3, r)
            self.assertGreaterEqual(int(r["rounds"]), 1)
        rounds = read(os.path.join(self.out, "rounds.csv"))
        for obj in ("box", "l_building"):
            for s in ("map_nbv", "frontier", "independent"):
                rows = [r for r in rounds if r["object"] == obj and r["strategy"] == s]
                self.assertEqual(sorted({r["robot_id"] for r in rows}), ["0", "1"])
                # Each robot's last row is its stop; the team values agree with the mission's.
                for robot in ("0", "1"):
                    mine = [r for r in rows if r["robot_id"] == robot]
                    self.assertEqual(mine[-1]["status"], "stopped")
                run = [r for r in runs if r["object"] == obj and r["strategy"] == s][0]
                self.assertEqual(rows[-1]["team_points_seen"], run["team_points_seen"])
        # Independent robots share nothing; MAP-NBV robots broadcast observations and claims.
        indep = [r for r in runs if r["strategy"] == "independent"]
        mapnbv = [r for r in runs if r["strategy"] == "map_nbv"]
        self.assertTrue(all(int(r["bytes_sent_total"]) == 0 for r in indep))
        self.assertTrue(all(int(r["bytes_sent_total"]) > 0 for r in mapnbv))
        for obj in ("box", "l_building"):
            self.assertTrue(os.path.getsize(os.path.join(self.out, "runs", obj, "map_nbv_n2_s1.ply")) > 100)

    def test_2_resumes_without_running_again(self):
        again = subprocess.run([evaluator(), "--experiment", os.path.join(HERE, "experiment.yaml"), "--out", self.out],
                               capture_output=True, text=True, timeout=120)
        self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
        self.assertIn("resuming: 6 missions already done, 0 to run", again.stdout)
        self.assertNotIn("other source trees", again.stdout)  # the same source made them
        self.assertEqual(len(read(os.path.join(self.out, "runs.csv"))), 6)
        # A mission another commit made is kept, and said to be.
        path = os.path.join(self.out, "runs", "box", "frontier_n2_s1.run.csv")
        with open(path) as f:
            original = f.read()
        lines = original.rstrip("\n").split("\n")
        lines[-1] = lines[-1].rsplit(",", 1)[0] + ",0123abcdef99"
        with open(path, "w") as f:
            f.write("\n".join(lines) + "\n")
        try:
            older = subprocess.run([evaluator(), "--experiment", os.path.join(HERE, "experiment.yaml"), "--out", self.out,
                                    "--no-merge"], capture_output=True, text=True, timeout=120)
            self.assertEqual(older.returncode, 0, older.stdout + older.stderr)
            self.assertIn("resuming: 6 missions already done, 0 to run", older.stdout)
            self.assertIn("warning: 1 of the missions kept were made by other source trees", older.stdout)
            self.assertIn("0123abcdef99 (1)", older.stdout)
        finally:
            with open(path, "w") as f:
                f.write(original)

    def test_3_report_from_the_tables(self):
        p = subprocess.run(["/usr/bin/python3", REPORT, self.out, "--command", "test"], capture_output=True, text=True,
                           timeout=300)
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        with open(os.path.join(self.out, "REPORT.md")) as f:
            report = f.read()
        self.assertIn("l_building", report)  # the Table I analogue lists the objects
        self.assertIn("figures/", report)

    def test_4_bad_experiment_is_refused_naming_the_key(self):
        bad = os.path.join(self.dir, "bad.yaml")
        with open(os.path.join(HERE, "experiment.yaml")) as f:  # relative paths made absolute
            text = f.read().replace("folder: meshes", "folder: " + os.path.join(HERE, "meshes")).replace(
                "scene: ../", "scene: " + os.path.join(HERE, "..") + "/").replace(
                "config_dir: ../../", "config_dir: " + os.path.join(HERE, "..", "..") + "/")
        with open(bad, "w") as f:
            f.write(text.replace("team_sizes: [2]", "team_sizes: [2]\nteam_size: 4"))
        p = subprocess.run([evaluator(), "--experiment", bad, "--out", os.path.join(self.dir, "bad")],
                           capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 2)
        self.assertIn("team_size", p.stderr)
        # An unknown strategy type names the known ones.
        with open(bad, "w") as f:
            f.write(text.replace("type: frontier", "type: frontiers"))
        p = subprocess.run([evaluator(), "--experiment", bad, "--out", os.path.join(self.dir, "bad")],
                           capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 2)
        self.assertIn("frontiers", p.stderr)
        self.assertIn("centralized_optimal", p.stderr)
        # A missing mesh folder says what to do.
        p = subprocess.run([evaluator(), "--experiment", os.path.join(HERE, "experiment.yaml"), "--objects",
                            os.path.join(self.dir, "no_such_folder"), "--out", os.path.join(self.dir, "bad")],
                           capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 2)
        self.assertIn("no_such_folder", p.stderr)


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("mapnbv_integration_tests", "batch_evaluator", BatchEvaluator, sysargs=sys.argv)
