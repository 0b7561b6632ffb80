#!/usr/bin/python3
"""rostest checker for MAP-NBV missions: every planner stops within the time limit; with
expect_coordination, the higher-ID robot uses the lower-ID robot's claims and the two never
choose the same view in a round; without it, round 0 is planned alone (subgraph of one, no
claims used)."""
import math
import os
import sys
import threading
import time
import unittest

import rospy
from mapnbv_msgs.msg import Claim, PlannerStatus

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))  # the checkers run through catkin's relay
from mapnbv_test_utils import wait_until_all_stopped  # noqa: E402


class MissionCheck(unittest.TestCase):
    def test_mission(self):
        rospy.init_node("check_mission", anonymous=True)
        n = rospy.get_param("/num_robots")
        coordinated = rospy.get_param("/expect_coordination")
        lock = threading.Lock()
        statuses = {i: [] for i in range(n)}
        claims = {}  # (robot, round) -> Claim

        def on_status(msg):
            with lock:
                statuses[msg.robot_id].append(msg)

        def on_claim(msg):
            with lock:
                claims[(msg.robot_id, msg.round)] = msg

        subs = [rospy.Subscriber("/robot_%d/planner_status" % i, PlannerStatus, on_status, queue_size=50) for i in range(n)]
        subs += [rospy.Subscriber("/robot_%d/outbox/claims" % i, Claim, on_claim, queue_size=50) for i in range(n)]
        wait_until_all_stopped(statuses, lock, 200)
        with lock:
            summary = {i: [(s.round, s.status, list(s.subgraph), list(s.claims_used), s.gain) for s in st]
                       for i, st in statuses.items()}
            for i in range(n):
                self.assertTrue(statuses[i] and statuses[i][-1].status == "stopped",
                                "robot %d did not stop: %s" % (i, summary[i]))
                chosen = [s for s in statuses[i] if s.status == "chosen"]
                self.assertTrue(chosen, "robot %d never chose a view: %s" % (i, summary[i]))
                for s in chosen:  # a decision's time is its preparation plus its selection
                    self.assertGreater(s.prepare_ms, 0.0, s)
                    self.assertGreaterEqual(s.select_ms, 0.0, s)
                    self.assertAlmostEqual(s.prepare_ms + s.select_ms, s.planning_ms, delta=1e-6 * s.planning_ms + 1e-9)
                    self.assertGreaterEqual(s.claim_wait_ms, 0.0, s)
                if coordinated:  # robots that meet mid-mission may be at different rounds
                    for s in statuses[i]:
                        self.assertFalse(s.claims_missed, "robot %d missed claims: %s" % (i, summary[i]))
            if coordinated:
                used = [s for s in statuses[1] if 0 in s.claims_used]
                self.assertTrue(used, "robot 1 never used robot 0's claim: %s" % summary[1])
                for (r, rnd), c in claims.items():
                    other = claims.get((1 - r, rnd))
                    if r == 0 and other and not c.holding and not other.holding:
                        d = math.dist((c.view.position.x, c.view.position.y, c.view.position.z),
                                      (other.view.position.x, other.view.position.y, other.view.position.z))
                        self.assertGreater(d, 0.5, "both robots chose the same view in round %d" % rnd)
            else:
                for i in range(n):
                    first = statuses[i][0]
                    self.assertEqual(list(first.subgraph), [i], "robot %d round 0 was not alone: %s" % (i, summary[i]))
                    self.assertEqual(list(first.claims_used), [], summary[i])


if __name__ == "__main__":
    import rostest
    rostest.rosrun("mapnbv_integration_tests", "check_mission", MissionCheck, sys.argv)
