#!/usr/bin/python3
"""A robot that dies for good: the main job with three robots; once robot 2 has decided its
round 1, every process of robot 2 is killed (SIGKILL) and never restarted. Robots 0 and 1 go on
without it; the mission monitor counts robot 2 lost after its beacons have been silent for the
planners' neighbour_timeout, ends the mission when the live robots have stopped (not at
mission_timeout), and the report names robot 2 lost. Starts its own master (roslaunch -p)."""
import csv
import os
import re
import signal
import subprocess
import sys
import tempfile
import threading
import time
import unittest
import xmlrpc.client

HERE = os.path.dirname(os.path.realpath(__file__))  # the real tests/ folder, not the workspace link
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
from mapnbv_test_utils import free_port, remove_test_output, ros_env, stop, wait_for_param  # noqa: E402
SCENE = os.path.join(HERE, "..", "mission_two_robots", "scene.yaml")


def kill_robot(master_uri, robot):
    """SIGKILLs every node of robot `robot` (its nodelet manager first); returns their names."""
    master = xmlrpc.client.ServerProxy(master_uri)
    _, _, state = master.getSystemState("/test")
    nodes = sorted({n for kind in state for _, names in kind for n in names if n.startswith("/robot_%d/" % robot)},
                   key=lambda n: (not n.endswith("/manager"), n))
    for n in nodes:
        code, _, uri = master.lookupNode("/test", n)
        if code != 1:
            continue
        try:
            pid = xmlrpc.client.ServerProxy(uri).getPid("/test")[2]
            os.kill(pid, signal.SIGKILL)
        except (OSError, ProcessLookupError):
            pass
    return nodes


class RobotLost(unittest.TestCase):
    def test_a_robot_that_dies_for_good_is_reported_lost(self):
        out = tempfile.mkdtemp(prefix="mapnbv_lost_")
        results = os.path.join(out, "results")
        port = free_port()
        env = ros_env(os.environ, port)
        log = open(os.path.join(out, "mission.log"), "w")
        p = subprocess.Popen(["roslaunch", "-p", str(port), "mapnbv_ros", "main_job.launch", "scene:=" + SCENE,
                              "results_dir:=" + results, "num_robots:=3", "seed:=3"],
                             env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        try:
            self.assertTrue(wait_for_param(env["ROS_MASTER_URI"], "/use_sim_time", 60), "the mission did not start")
            os.environ.update(ROS_MASTER_URI=env["ROS_MASTER_URI"], ROS_IP="127.0.0.1")
            import rospy
            from mapnbv_msgs.msg import PlannerStatus
            rospy.init_node("check_robot_lost", anonymous=True, disable_signals=True)
            lock = threading.Lock()
            statuses = {i: [] for i in range(3)}

            def on_status(msg):
                with lock:
                    statuses[msg.robot_id].append((time.time(), msg))
            subs = [rospy.Subscriber("/robot_%d/planner_status" % i, PlannerStatus, on_status, queue_size=50)
                    for i in range(3)]
            deadline = time.time() + 240
            while time.time() < deadline:
                with lock:
                    if any(s.round >= 1 and s.status != "stopped" for _, s in statuses[2]):
                        break
                    self.assertFalse(statuses[2] and statuses[2][-1][1].status == "stopped",
                                     "robot 2 stopped before round 1; the scene is too easy for this test")
                time.sleep(0.05)
            else:
                self.fail("robot 2 never decided round 1:\n" + open(log.name).read()[-3000:])
            killed = kill_robot(env["ROS_MASTER_URI"], 2)
            self.assertIn("/robot_2/manager", killed)
            # The live robots go on and stop; the report follows within seconds, not mission_timeout.
            summary = os.path.join(results, "summary.md")
            deadline = time.time() + 300
            while time.time() < deadline and not os.path.exists(summary):
                time.sleep(0.2)
            p.wait(60)  # the mission monitor is required: roslaunch ends with it
            for s in subs:
                s.unregister()
            text = open(log.name).read()
            self.assertTrue(os.path.exists(summary), "no report after the live robots stopped:\n" + text[-3000:])
            with open(os.path.join(results, "metrics.csv")) as f:
                rows = list(csv.DictReader(f))
            # The monitor's own clock: when the live robots stopped, and when it wrote the report.
            stops = [float(r["wall_time"]) for r in rows if r["status"] == "stopped" and int(r["robot_id"]) in (0, 1)]
            self.assertEqual(len(stops), 2, "robots 0 and 1 did not both stop: %s" % rows)
            m = re.search(r"robots, ([0-9.]+) s wall time", open(summary).read())
            self.assertTrue(m, open(summary).read())
            delay = float(m.group(1)) - max(stops)
            # Generous against the monitor's 3 s rule, and far below the 900 s a hang would take.
            self.assertLess(delay, 30.0, "the report came %.1f s after the live robots stopped" % delay)
            with open(summary) as f:
                report = f.read()
            self.assertIn("**Robot 2 was lost:**", report)
            self.assertIn("completed by the live robots (1 lost)", report)
            self.assertNotIn("Robot 0 was lost", report)
            self.assertNotIn("Robot 1 was lost", report)
            lost = [r for r in rows if r["status"] == "lost"]
            self.assertEqual([int(r["robot_id"]) for r in lost], [2], lost)
            self.assertGreaterEqual(int(lost[0]["round"]), 2)
            for i in (0, 1):
                self.assertEqual([r for r in rows if int(r["robot_id"]) == i][-1]["status"], "stopped")
            self.assertTrue(os.path.getsize(os.path.join(results, "reconstruction.ply")) > 0)
        finally:
            stop(p)
            log.close()
            remove_test_output(out)


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("mapnbv_integration_tests", "robot_lost", RobotLost, sysargs=sys.argv)
