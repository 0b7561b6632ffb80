#!/usr/bin/python3
"""The same seed gives the same mission twice: two runs of the full ROS pipeline (simulator,
relay, per-robot perception, prediction and planner nodelets, mission monitor) on a small scene
must choose the same views in the same rounds (same status, gain and path length per robot and
round). Each run gets its own ROS master on a free port."""
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
from mapnbv_test_utils import free_port, ros_env  # noqa: E402
SCENE = os.path.join(HERE, "..", "mission_two_robots", "scene.yaml")



def run_mission(out_dir, seed):
    port = free_port()
    env = ros_env(os.environ, port)
    p = subprocess.run(["roslaunch", "-p", str(port), "mapnbv_ros", "main_job.launch", "scene:=" + SCENE,
                        "results_dir:=" + out_dir, "seed:=%d" % seed, "num_robots:=2", "motion_mode:=fly"],
                       env=env, capture_output=True, text=True, timeout=300)
    path = os.path.join(out_dir, "metrics.csv")
    if not os.path.exists(os.path.join(out_dir, "summary.md")):
        raise AssertionError("mission did not finish:\n" + (p.stdout + p.stderr)[-3000:])
    with open(path) as f:
        rows = list(csv.DictReader(f))
    # What the planners decided, per robot and round (arrival order of rows may differ).
    return sorted((int(r["robot_id"]), int(r["round"]), r["status"], int(r["gain"]), round(float(r["path_length"]), 3))
                  for r in rows)


class SameSeedTwice(unittest.TestCase):
    def test_same_seed_same_mission(self):
        d = tempfile.mkdtemp(prefix="mapnbv_same_seed_")
        try:
            a = run_mission(os.path.join(d, "a"), 3)
            b = run_mission(os.path.join(d, "b"), 3)
            self.assertGreater(len(a), 2, a)
            self.assertTrue(any(r[2] == "chosen" for r in a), a)
            self.assertEqual(a, b)
        finally:
            shutil.rmtree(d, ignore_errors=True)


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("mapnbv_integration_tests", "same_seed_twice", SameSeedTwice, sysargs=sys.argv)
