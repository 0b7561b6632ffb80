#!/usr/bin/python3
"""The mission monitor alone, fed by this test (no simulator, no planners): planner statuses that
arrive before the simulator's ground truth and target size are scored once those arrive, stop
included, so the mission ends and its rounds are in metrics.csv; with no ground truth ever, the
monitor ends at mission_timeout and says what it was missing. Starts its own master."""
import csv
import os
import subprocess
import sys
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.realpath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
from mapnbv_test_utils import free_port, remove_test_output, ros_env, start_master, stop  # noqa: E402


def cube_surface(n=10, size=2.0):
    """Points on the faces of a cube of side `size` centred at the origin (n x n per face)."""
    pts = []
    for axis in range(3):
        for side in (-size / 2, size / 2):
            for i in range(n):
                for j in range(n):
                    u, v = -size / 2 + size * (i + 0.5) / n, -size / 2 + size * (j + 0.5) / n
                    p = [u, v]
                    p.insert(axis, side)
                    pts.append(tuple(p))
    return pts


class MissionMonitorAlone(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.port = free_port()
        cls.env = ros_env(os.environ, cls.port)
        cls.master = start_master(cls.port, cls.env)
        cls.addClassCleanup(stop, cls.master)
        os.environ.update(ROS_MASTER_URI=cls.env["ROS_MASTER_URI"], ROS_IP="127.0.0.1")
        import rospy
        rospy.init_node("check_mission_monitor", anonymous=True, disable_signals=True)

    def start_monitor(self, name, mission_timeout):
        out = tempfile.mkdtemp(prefix="mapnbv_monitor_")
        self.addCleanup(remove_test_output, out)
        results = os.path.join(out, "results")
        log = open(os.path.join(out, "monitor.log"), "w")
        self.addCleanup(log.close)
        p = subprocess.Popen(["rosrun", "mapnbv_ros", "mission_monitor", "__name:=monitor_" + name, "_num_robots:=1",
                              "_results_dir:=" + results, "_mission_timeout:=%g" % mission_timeout],
                             env=self.env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        self.addCleanup(stop, p)
        return p, results, log.name

    def publishers(self):
        import rospy
        from mapnbv_msgs.msg import PlannerStatus, TargetInfo
        from sensor_msgs.msg import PointCloud2
        pubs = {
            "status": rospy.Publisher("/robot_0/planner_status", PlannerStatus, queue_size=10),
            "fused": rospy.Publisher("/robot_0/fused_cloud", PointCloud2, queue_size=2, latch=True),
            "truth": rospy.Publisher("/simulator/ground_truth", PointCloud2, queue_size=1, latch=True),
            "target": rospy.Publisher("/simulator/target_info", TargetInfo, queue_size=1, latch=True),
        }
        self.addCleanup(lambda: [q.unregister() for q in pubs.values()])
        deadline = time.time() + 60
        while any(q.get_num_connections() == 0 for q in pubs.values()):
            self.assertLess(time.time(), deadline, "the mission monitor never subscribed to the test's topics")
            time.sleep(0.05)
        return pubs

    @staticmethod
    def cloud(points):
        from sensor_msgs import point_cloud2
        from std_msgs.msg import Header
        return point_cloud2.create_cloud_xyz32(Header(frame_id="world"), points)

    @staticmethod
    def status(round_, status):
        from mapnbv_msgs.msg import PlannerStatus
        s = PlannerStatus()
        s.robot_id, s.round, s.status, s.view_index = 0, round_, status, -1
        return s

    def test_statuses_before_the_ground_truth_are_scored_when_it_arrives(self):
        from mapnbv_msgs.msg import TargetInfo
        p, results, log = self.start_monitor("early", mission_timeout=120)
        pubs = self.publishers()
        truth = cube_surface()
        seen = [q for q in truth if q[2] > 0.99]  # the top face: 100 of 600 points
        pubs["fused"].publish(self.cloud(seen))
        time.sleep(0.5)  # the fused cloud first: the statuses score it
        pubs["status"].publish(self.status(0, "chosen"))
        pubs["status"].publish(self.status(1, "stopped"))
        time.sleep(1.0)  # both statuses are in before the ground truth
        self.assertIsNone(p.poll(), "the monitor ended before it had a ground truth:\n" + open(log).read())
        pubs["truth"].publish(self.cloud(truth))
        pubs["target"].publish(TargetInfo(size=2.0, mesh="cube"))
        try:
            code = p.wait(60)
        except subprocess.TimeoutExpired:
            self.fail("the robot's stop, sent before the ground truth, never ended the mission:\n" + open(log).read())
        self.assertEqual(code, 0, open(log).read())
        with open(os.path.join(results, "metrics.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual([(r["round"], r["status"]) for r in rows], [("0", "chosen"), ("1", "stopped")])
        coverage = float(rows[-1]["coverage"])
        self.assertGreater(coverage, 0.1, rows[-1])  # the top face and the points near its edges
        self.assertLess(coverage, 0.5, rows[-1])
        with open(os.path.join(results, "summary.md")) as f:
            self.assertIn("Mission completed", f.read())
        self.assertIn("came before /simulator/ground_truth", open(log).read())

    def test_corrupt_clouds_are_rejected_and_the_last_good_one_kept(self):
        from mapnbv_msgs.msg import TargetInfo
        from sensor_msgs.msg import PointField
        p, results, log = self.start_monitor("corrupt", mission_timeout=120)
        pubs = self.publishers()
        truth = cube_surface()
        bad = self.cloud(truth)
        bad.fields[0].datatype = PointField.FLOAT64  # x as a double: not what a fused cloud holds
        pubs["truth"].publish(bad)
        pubs["fused"].publish(self.cloud([q for q in truth if q[2] > 0.99]))
        time.sleep(0.5)
        pubs["fused"].publish(bad)
        time.sleep(0.5)
        self.assertIsNone(p.poll(), "a corrupt cloud ended the monitor:\n" + open(log).read())
        pubs["truth"].publish(self.cloud(truth))
        pubs["target"].publish(TargetInfo(size=2.0, mesh="cube"))
        time.sleep(0.5)
        pubs["status"].publish(self.status(0, "stopped"))
        try:
            code = p.wait(60)
        except subprocess.TimeoutExpired:
            self.fail("the mission did not end:\n" + open(log).read())
        self.assertEqual(code, 0, open(log).read())
        with open(os.path.join(results, "metrics.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 1, rows)
        self.assertAlmostEqual(float(rows[0]["coverage"]), 100 / 600, delta=0.05)  # the good cloud's top face
        text = open(log).read()
        self.assertIn("rejected the ground truth", text)
        self.assertIn("rejected robot 0's fused cloud", text)
        self.assertIn("FLOAT32", text)

    def test_no_ground_truth_ever_ends_at_the_timeout_naming_it(self):
        p, results, log = self.start_monitor("never", mission_timeout=3)
        pubs = self.publishers()
        pubs["status"].publish(self.status(0, "stopped"))
        try:
            code = p.wait(60)
        except subprocess.TimeoutExpired:
            self.fail("the monitor did not end at its mission_timeout:\n" + open(log).read())
        self.assertEqual(code, 3, open(log).read())
        with open(os.path.join(results, "summary.md")) as f:
            summary = f.read()
        self.assertIn("timed out with 1 planner statuses unscored", summary)
        self.assertIn("/simulator/ground_truth", summary)


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("mapnbv_integration_tests", "mission_monitor", MissionMonitorAlone, sysargs=sys.argv)
