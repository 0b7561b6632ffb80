#!/usr/bin/python3
"""The same seed gives the same mission twice: two runs of the full ROS pipeline (simulator,
relay, per-robot perception, prediction and planner nodelets, mission monitor) on a small scene
must choose the same views in the same rounds (same status, gain and path length per robot and
round). Each run gets its own ROS master on a free port."""
import os
import shutil
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
from mapnbv_test_utils import run_ros_mission  # noqa: E402
SCENE = os.path.join(HERE, "..", "mission_two_robots", "scene.yaml")



def run_mission(out_dir, seed):
    rows = run_ros_mission(out_dir, SCENE, seed)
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
