#!/usr/bin/python3
"""rostest checker for a mission over faulty communication (loss, latency, a silence of one
robot that the relay begins and ends on the mission's rounds, core PartitionSchedule): every
planner stops (no deadlock); while the silent robot is cut off, the others plan without it, and
after the silence it is back in their subgraphs; no delivered observation is lost (each robot's
fusion holds every observation its inbox got); the relay really lost messages, and the fusion
digests repaired them: at the end every robot holds every capture of every other robot.
Decisions are placed before, inside or after the silence by their rounds, against the rounds
the relay reports for its begin and end, not by wall time: the test holds at any machine speed."""
import os
import re
import sys
import threading
import time
import unittest

import rospy
import yaml
from mapnbv_msgs.msg import Beacon, FusionStatus, Observation, PlannerStatus, RobotState
from std_msgs.msg import String

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))  # the checkers run through catkin's relay
from mapnbv_test_utils import wait_until_all_stopped  # noqa: E402


class CommFaultsCheck(unittest.TestCase):
    def test_comm_faults(self):
        rospy.init_node("check_comm_faults", anonymous=True)
        n = rospy.get_param("/num_robots")
        silent = rospy.get_param("/silent_robot")
        window = {}  # wall times (here) at which the relay reported the silence on and off
        lock = threading.Lock()
        statuses = {i: [] for i in range(n)}
        fusion = {}
        delivered = {i: set() for i in range(n)}
        captures = {}
        stats = {}

        def on_status(msg):
            with lock:
                statuses[msg.robot_id].append((time.time(), msg))

        def on_faults(msg):
            with lock:
                if msg.data.startswith("active: [0]") and "on" not in window:
                    window["on"] = time.time()
                elif msg.data.startswith("active: []") and "on" in window and "off" not in window:
                    window["off"] = time.time()
                window["report"] = yaml.safe_load(msg.data)

        def on_fusion(msg):
            with lock:
                fusion[msg.robot_id] = msg

        def on_inbox(i, msg):
            with lock:
                delivered[i].add((msg.robot_id, msg.sequence))

        heard = {i: [] for i in range(n)}  # wall times robot i's inbox got the silent robot's beacon

        def on_beacon(i, msg):
            if msg.robot_id == silent:
                with lock:
                    heard[i].append(time.time())

        def on_state(msg):
            with lock:
                captures[msg.robot_id] = msg.captures

        def on_stats(msg):
            with lock:
                stats["text"] = msg.data

        subs = [rospy.Subscriber("/robot_%d/planner_status" % i, PlannerStatus, on_status, queue_size=50) for i in range(n)]
        subs += [rospy.Subscriber("/robot_%d/fusion_status" % i, FusionStatus, on_fusion, queue_size=50) for i in range(n)]
        subs += [rospy.Subscriber("/robot_%d/inbox/observations" % i, Observation, lambda m, i=i: on_inbox(i, m),
                                  queue_size=50) for i in range(n)]
        subs += [rospy.Subscriber("/robot_%d/state" % i, RobotState, on_state, queue_size=50) for i in range(n)]
        subs.append(rospy.Subscriber("/relay/stats", String, on_stats, queue_size=5))
        subs.append(rospy.Subscriber("/relay/faults", String, on_faults, queue_size=5))
        subs += [rospy.Subscriber("/robot_%d/inbox/beacons" % i, Beacon, lambda m, i=i: on_beacon(i, m), queue_size=50)
                 for i in range(n) if i != silent]
        wait_until_all_stopped(statuses, lock, 240, status_of=lambda e: e[1])

        def complete():
            for i in range(n):
                f = fusion.get(i)
                if f is None:
                    return False
                for j in range(n):
                    have = f.observations_per_robot[j] if j < len(f.observations_per_robot) else 0
                    if have < captures.get(j, 0):
                        return False
            return True

        repair_deadline = time.time() + 30  # digests every second, re-sends every two
        while time.time() < repair_deadline:
            with lock:
                if complete():
                    break
            time.sleep(0.5)
        time.sleep(2.0)  # a last stats message
        with lock:
            self.assertIn("off", window, "the relay never reported the silence on and off: %s" % window)
            t0, t1 = window["on"], window["off"]
            start = min(t for st in statuses.values() for t, _ in st)
            summary = {i: [(round(t - start, 1), s.round, s.status, list(s.subgraph)) for t, s in st]
                       for i, st in statuses.items()}
            print("silence from %.1f to %.1f s; planner statuses (wall s, round, status, subgraph): %s"
                  % (t0 - start, t1 - start, summary))
            print("captures %s; fused per robot %s; resent %s" % (
                captures, {i: list(f.observations_per_robot) for i, f in fusion.items()},
                {i: f.observations_resent for i, f in fusion.items()}))
            print("relay stats:\n%s" % stats.get("text", "(none)"))
            for i in range(n):
                self.assertTrue(statuses[i] and statuses[i][-1][1].status == "stopped",
                                "robot %d did not stop: %s" % (i, summary[i]))
            # The silence, by rounds: the relay began it once robot 2 had decided round 1 and ended
            # it once every robot had planned a round with the subgraph it implies.
            part = window["report"]["partitions"][0]
            began, ended = part["began_rounds"], part["ended_rounds"]
            print("silence began at rounds %s, ended at rounds %s (relay clock %s -> %s)"
                  % (began, ended, part["began"], part["ended"]))
            self.assertTrue(began and ended, "the relay did not report the silence's rounds: %s" % part)
            decided = {i: [s for t, s in statuses[i] if s.status != "stopped"] for i in range(n)}
            inside = {i: [s for s in decided[i] if began[i] < s.round <= ended[i]] for i in range(n)}
            others = [i for i in range(n) if i != silent]
            self.assertTrue(any(list(s.subgraph) == [silent] for s in inside[silent]),
                            "silent robot %d never planned alone during the silence: %s" % (silent, summary[silent]))
            dropped = [s for i in others for s in inside[i] if silent not in s.subgraph]
            self.assertTrue(dropped, "no other robot dropped robot %d from its subgraph during the silence: %s"
                            % (silent, summary))
            # The others still plan together: each plans a round with the other in the silence. Not
            # every round: over this radio a member whose decision comes later than claim_timeout
            # (its neighbour observations lost and repaired first) is left out until it claims again.
            # (A robot that ended its mission inside the silence counts as done there, as for the relay.)
            for i in others:
                ended_inside = any(s.status == "stopped" and s.round <= ended[i] + 1 for _, s in statuses[i])
                self.assertTrue(ended_inside or any(sorted(s.subgraph) == others for s in inside[i]),
                                "robot %d never planned with %s during the silence: %s" % (i, others, summary))
            # Round 0 counts as before: the silence begins once robot 2 has decided round 0, and
            # every round-0 subgraph was formed at the mission's start, however late a decision
            # over this radio reached the relay (it saw robots 0 and 1 at round -1 in one run:
            # their round-0 statuses came 8 s late).
            before = [s for i in others for s in decided[i] if s.round <= max(began[i], 0)]
            self.assertTrue(any(silent in s.subgraph for s in before), "robot %d was never in a subgraph before the "
                            "silence: %s" % (silent, summary))
            # Rejoin: the others hear it again, and plan with it if they still plan a round later.
            for i in others:
                self.assertTrue([t for t in heard[i] if t > t1], "robot %d never heard robot %d again" % (i, silent))
                self.assertFalse([t for t in heard[i] if t0 + 1.0 < t < t1], "robot %d heard silent robot %d" % (i, silent))
            # Only rounds decided while the silent robot still plans: one that ended its mission
            # alone during the silence (its novelty stop) is no member any more.
            silent_stop = min([t for t, s in statuses[silent] if s.status == "stopped"] or [float("inf")])
            after = [s for i in others for t, s in statuses[i]
                     if s.status != "stopped" and s.round > ended[i] + 1 and t < silent_stop]
            if after:
                self.assertTrue(any(silent in s.subgraph for s in after), "robot %d did not rejoin after the silence: %s"
                                % (silent, summary))
            # No delivered observation lost, and the lost ones repaired.
            for i in range(n):
                f = fusion[i]
                for (origin, seq) in delivered[i]:
                    self.assertLess(origin, len(f.latest_sequence_per_robot))
                for j in range(n):
                    got = [seq for (o, seq) in delivered[i] if o == j]
                    have = f.observations_per_robot[j] if j < len(f.observations_per_robot) else 0
                    self.assertGreaterEqual(have, len(set(got)), "robot %d fused fewer of robot %d's observations than "
                                            "it received" % (i, j))
                    self.assertEqual(have, captures[j], "robot %d holds %d of robot %d's %d captures after repair"
                                     % (i, have, j, captures[j]))
            m = re.search(r"observations: \{[^}]*messages_dropped: (\d+)", stats.get("text", ""))
            self.assertTrue(m and int(m.group(1)) > 0, "the relay lost no observation: %s" % stats.get("text"))
            self.assertTrue(any(f.observations_resent > 0 for f in fusion.values()), "nothing was re-sent")


if __name__ == "__main__":
    import rostest
    rostest.rosrun("mapnbv_integration_tests", "check_comm_faults", CommFaultsCheck, sys.argv)
