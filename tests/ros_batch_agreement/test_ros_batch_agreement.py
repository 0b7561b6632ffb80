#!/usr/bin/python3
"""The ROS pipeline (simulator, relay, per-robot segmentation/fusion/prediction/planner
nodelets) and the ROS-free batch evaluator (mapnbv_run_mission) give the same mission for the
same seed and settings: the same decisions (status, gain and the chosen view, by candidate
index and position, per robot and round) and the same final reconstruction metrics."""
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
from mapnbv_test_utils import run_ros_mission  # noqa: E402

SCENE = os.path.join(HERE, "..", "mission_two_robots", "scene.yaml")


def decisions(rows):
    out = []
    for r in rows:
        view = (int(r["view_index"]),) if r["status"] == "chosen" else ()
        out.append((int(r["robot_id"]), int(r["round"]), r["status"], int(r["gain"])) + view)
    return sorted(out)


def positions(rows):
    """Chosen view positions by (robot, round): compared to 1 cm, not rounded (the batch CSV
    prints 6 significant digits, so rounding both could split a value at a rounding boundary)."""
    return {(int(r["robot_id"]), int(r["round"])): [float(r[k]) for k in ("view_x", "view_y", "view_z")]
            for r in rows if r["status"] == "chosen"}


class RosBatchAgreement(unittest.TestCase):
    def test_same_mission(self):
        d = tempfile.mkdtemp(prefix="mapnbv_agreement_")
        try:
            ros = run_ros_mission(os.path.join(d, "ros"), SCENE, 3)
            out = os.path.join(d, "batch", "metrics.csv")
            p = subprocess.run(["rosrun", "mapnbv_core", "mapnbv_run_mission", "--scene", SCENE, "--seed", "3",
                                "--robots", "2", "--mode", "fly", "--out", out], capture_output=True, text=True, timeout=300)
            self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
            with open(out) as f:
                batch = list(csv.DictReader(f))
            self.assertGreaterEqual(sum(r["status"] == "chosen" for r in ros), 2)
            self.assertEqual(decisions(ros), decisions(batch))
            pr, pb = positions(ros), positions(batch)
            self.assertEqual(sorted(pr), sorted(pb))
            for key in pr:  # identical views: same candidate, same place (to 1 cm)
                self.assertLess(max(abs(a - b) for a, b in zip(pr[key], pb[key])), 0.01, (key, pr[key], pb[key]))
            # Final team reconstruction: same points seen and CD.
            self.assertEqual(ros[-1]["team_points_seen"], batch[-1]["team_points_seen"])
            self.assertAlmostEqual(float(ros[-1]["cd_l2"]), float(batch[-1]["cd_l2"]), places=6)
        finally:
            shutil.rmtree(d, ignore_errors=True)


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("mapnbv_integration_tests", "ros_batch_agreement", RosBatchAgreement, sysargs=sys.argv)
