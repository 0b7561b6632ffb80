#!/usr/bin/python3
"""The same seed gives the same mission twice: two runs of the full ROS pipeline (simulator,
relay, per-robot perception, prediction and planner nodelets, mission monitor) on a small scene
must choose the same views in the same rounds (same status, gain and path length per robot and
round), and so must a third run while every core is kept busy by a background load: a loaded
machine must not change a mission (no planner wall-clock timeout may fire: they are counted in
planner_status and metrics.csv). Each run gets its own ROS master on a free port."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
from mapnbv_test_utils import run_ros_mission, stop  # noqa: E402
SCENE = os.path.join(HERE, "..", "mission_two_robots", "scene.yaml")



def run_mission(out_dir, seed):
    rows = run_ros_mission(out_dir, SCENE, seed)
    # What the planners decided, per robot and round (arrival order of rows may differ), and how
    # many wall-clock waits ran out in all.
    decisions = sorted((int(r["robot_id"]), int(r["round"]), r["status"], int(r["gain"]),
                        round(float(r["path_length"]), 3)) for r in rows)
    last = {}
    for r in rows:
        last[r["robot_id"]] = int(r["timeouts"] or 0)
    return decisions, sum(last.values())


class SameSeedTwice(unittest.TestCase):
    def test_same_seed_same_mission_also_under_load(self):
        d = tempfile.mkdtemp(prefix="mapnbv_same_seed_")
        load = []
        try:
            a, ta = run_mission(os.path.join(d, "a"), 3)
            b, tb = run_mission(os.path.join(d, "b"), 3)
            self.assertGreater(len(a), 2, a)
            self.assertTrue(any(r[2] == "chosen" for r in a), a)
            self.assertEqual((ta, tb), (0, 0), "wall-clock timeouts fired on a quiet machine")
            self.assertEqual(a, b)
            # Every core busy (at the mission's own priority) while the same mission runs again.
            load = [subprocess.Popen(["/usr/bin/python3", "-c", "while True: pass"], start_new_session=True)
                    for _ in range(os.cpu_count() or 2)]
            c, tc = run_mission(os.path.join(d, "c"), 3)
            self.assertEqual(tc, 0, "wall-clock timeouts fired under load: the mission may differ (%s)" % c)
            self.assertEqual(a, c, "the mission under load differs from the quiet one")
        finally:
            for p in load:
                stop(p)
            shutil.rmtree(d, ignore_errors=True)


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("mapnbv_integration_tests", "same_seed_twice", SameSeedTwice, sysargs=sys.argv)
