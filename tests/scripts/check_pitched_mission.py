#!/usr/bin/python3
"""rostest checker for a mission on a pitched view space: every planner stops after choosing
views; some goal ends in a pitched view (gimbal pitch > 10 degrees); the captures taken there
come back as observations; and every observation's object points lie on the ground truth, so
the pitched images were transformed with the gimbal's pose (an unpitched camera pose would put
them metres off)."""
import math
import os
import sys
import threading
import time
import unittest

import numpy as np
import rospy
from mapnbv_msgs.msg import Observation, PlannerStatus
from nav_msgs.msg import Path
from sensor_msgs import point_cloud2
from sensor_msgs.msg import PointCloud2

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))  # the checkers run through catkin's relay
from mapnbv_test_utils import wait_until_all_stopped  # noqa: E402


def pitch_of(q):
    """Pitch (> 0 looks down) of the body x axis of quaternion q."""
    x, y, z, w = q.x, q.y, q.z, q.w
    fx = (1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y))
    return math.atan2(-fx[2], math.hypot(fx[0], fx[1]))


def xyz(cloud):
    return np.array(list(point_cloud2.read_points(cloud, ("x", "y", "z"), skip_nans=True)), dtype=np.float64).reshape(-1, 3)


class PitchedMissionCheck(unittest.TestCase):
    def test_pitched_mission(self):
        rospy.init_node("check_pitched_mission", anonymous=True)
        n = rospy.get_param("/num_robots")
        lock = threading.Lock()
        statuses = {i: [] for i in range(n)}
        goals, observations, gt = [], [], {}

        def on_status(msg):
            with lock:
                statuses[msg.robot_id].append(msg)

        def on_goal(i, msg):
            if msg.poses:
                last = msg.poses[-1].pose
                with lock:
                    goals.append((i, np.array([last.position.x, last.position.y, last.position.z]),
                                  pitch_of(last.orientation)))

        def on_observation(msg):
            pts = xyz(msg.object_cloud)
            o = msg.sensor_origin
            with lock:
                observations.append((msg.robot_id, np.array([o.x, o.y, o.z]), pts))

        def on_gt(msg):
            with lock:
                gt["points"] = xyz(msg)

        subs = [rospy.Subscriber("/robot_%d/planner_status" % i, PlannerStatus, on_status, queue_size=50) for i in range(n)]
        subs += [rospy.Subscriber("/robot_%d/goal_path" % i, Path, lambda m, i=i: on_goal(i, m), queue_size=10) for i in range(n)]
        subs += [rospy.Subscriber("/robot_%d/observation" % i, Observation, on_observation, queue_size=50) for i in range(n)]
        subs.append(rospy.Subscriber("/simulator/ground_truth", PointCloud2, on_gt, queue_size=1))
        wait_until_all_stopped(statuses, lock, 200)
        time.sleep(1.0)  # the last observations in flight
        with lock:
            summary = {i: [(s.round, s.status, s.gain) for s in st] for i, st in statuses.items()}
            for i in range(n):
                self.assertTrue(statuses[i] and statuses[i][-1].status == "stopped", "robot %d did not stop: %s" % (i, summary[i]))
                self.assertTrue([s for s in statuses[i] if s.status == "chosen"], "robot %d never chose a view: %s" % (i, summary[i]))
            self.assertIn("points", gt, "no ground truth on /simulator/ground_truth")
            pitched = [g for g in goals if abs(g[2]) > math.radians(10.0)]
            self.assertTrue(pitched, "no goal ended in a pitched view: %s" % [(g[0], round(math.degrees(g[2]), 1)) for g in goals])
            # Captures at the pitched views came back as observations.
            at_pitched = [ob for ob in observations
                          if any(ob[0] == g[0] and np.linalg.norm(ob[1] - g[1]) < 0.2 for g in pitched)]
            self.assertTrue(at_pitched, "no observation from a pitched view (%d observations, %d pitched goals)"
                            % (len(observations), len(pitched)))
            truth = gt["points"]
            for rid, origin, pts in observations:
                if len(pts) == 0:
                    continue
                sample = pts[:: max(1, len(pts) // 400)]
                d = np.sqrt(((sample[:, None, :] - truth[None, :, :]) ** 2).sum(-1).min(1))
                near = float((d < 0.6).mean())
                self.assertGreater(near, 0.9, "robot %d observation from %s: only %.0f%% of its object points lie on the "
                                   "object (median %.2f m off)" % (rid, np.round(origin, 2), 100 * near, float(np.median(d))))
            print("%d goals, %d pitched (max %.0f deg), %d observations, %d from pitched views"
                  % (len(goals), len(pitched), max(math.degrees(abs(g[2])) for g in pitched), len(observations), len(at_pitched)))


if __name__ == "__main__":
    import rostest
    rostest.rosrun("mapnbv_integration_tests", "check_pitched_mission", PitchedMissionCheck, sys.argv)
