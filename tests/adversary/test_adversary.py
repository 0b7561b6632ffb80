#!/usr/bin/python3
"""A hostile peer on the radio: the main job's two-robot mission with roster [0, 1, 2] under
team_adversary, which sends into both robots' inboxes forged beacons, claims and observations
(a key that is not the team's), beacons of an ID outside the roster, replays of every message it
overhears, a flood of 10,000 well-formed observations per second into robot 0 for 10 s, and,
signed with the team's real key, beacons of roster member 2, a robot that is there and never
captures or claims. The mission must complete; nothing forged may be fused (the fused clouds
stay on the object, far from the forged points, and hold only the robots' real captures; the
reconstruction's CD-l2 against the ground truth stays small);
robot 2 may cost each robot one wait for observations and one for a decision, after which it
is treated as absent; the manager's memory stays bounded under the flood; and the inbox
counters say what was dropped and why, never more than was sent. Starts its own master."""
import csv
import os
import subprocess
import sys
import tempfile
import threading
import time
import unittest
import xmlrpc.client

import yaml

HERE = os.path.dirname(os.path.realpath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
from mapnbv_test_utils import REPO, free_port, remove_test_output, ros_env, stop, wait_for_param  # noqa: E402
SCENE = os.path.join(HERE, "..", "mission_two_robots", "scene.yaml")
FLOOD_RATE, FLOOD_SECONDS = 10000, 10
POISON_Z = 100.0  # the forged observations' points lie around (0, 0, 100); the object is below 15 m
RSS_GROWTH_LIMIT_MB = 150.0


def rss_mb(pid):
    try:
        with open("/proc/%d/status" % pid) as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return None


def pid_of(master_uri, node):
    master = xmlrpc.client.ServerProxy(master_uri)
    code, _, uri = master.lookupNode("/test", node)
    return xmlrpc.client.ServerProxy(uri).getPid("/test")[2] if code == 1 else None


def tool(name):
    return os.path.join(REPO, "catkin_ws", "devel", "lib", "mapnbv_core", name)


class Adversary(unittest.TestCase):
    def test_mission_survives_a_hostile_peer(self):
        out = tempfile.mkdtemp(prefix="mapnbv_adversary_")
        results = os.path.join(out, "results")
        key = os.path.join(out, "keys", "team.key")
        made = subprocess.run([tool("mapnbv_team_key"), "create", key], capture_output=True, text=True)
        self.assertEqual(made.returncode, 0, made.stderr)
        port = free_port()
        env = ros_env(os.environ, port)
        log = open(os.path.join(out, "mission.log"), "w")
        p = subprocess.Popen(["roslaunch", "-p", str(port), "mapnbv_ros", "main_job.launch", "scene:=" + SCENE,
                              "results_dir:=" + results, "num_robots:=2", "seed:=3", "team_key:=" + key,
                              "roster:=[0, 1, 2]"],
                             env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        adv_log = open(os.path.join(out, "adversary.log"), "w")
        adversary = None
        try:
            self.assertTrue(wait_for_param(env["ROS_MASTER_URI"], "/use_sim_time", 60), "the mission did not start")
            params = {"targets": [0, 1], "team_key_file": key, "stalling_id": 2, "phantom_id": 7,
                      "flood_rate": float(FLOOD_RATE), "flood_seconds": float(FLOOD_SECONDS), "flood_target": 0,
                      "poison_point": [0.0, 0.0, POISON_Z], "wrong_key_file": os.path.join(out, "keys", "wrong.key")}  # lists: not expressible as rosrun _name:=value
            master = xmlrpc.client.ServerProxy(env["ROS_MASTER_URI"])
            for k, v in params.items():
                master.setParam("/test", "/team_adversary/" + k, v)
            adversary = subprocess.Popen(["rosrun", "mapnbv_ros", "team_adversary"], env=env, stdout=adv_log,
                                         stderr=subprocess.STDOUT, start_new_session=True)
            os.environ.update(ROS_MASTER_URI=env["ROS_MASTER_URI"], ROS_IP="127.0.0.1")
            import rospy
            from mapnbv_msgs.msg import FusionStatus, PlannerStatus
            from sensor_msgs import point_cloud2
            from sensor_msgs.msg import PointCloud2
            from std_msgs.msg import String
            rospy.init_node("check_adversary", anonymous=True, disable_signals=True)
            lock = threading.Lock()
            planner = {0: [], 1: []}
            fusion, clouds, stats = {}, {}, {}

            def on_planner(m):
                with lock:
                    planner[m.robot_id].append(m)

            def on_fusion(m):
                with lock:
                    fusion[m.robot_id] = m

            def on_cloud(i, m):
                with lock:
                    clouds[i] = m

            def on_stats(m):
                with lock:
                    stats.update(yaml.safe_load(m.data) or {})
            subs = [rospy.Subscriber("/robot_%d/planner_status" % i, PlannerStatus, on_planner, queue_size=50) for i in (0, 1)]
            subs += [rospy.Subscriber("/robot_%d/fusion_status" % i, FusionStatus, on_fusion, queue_size=50) for i in (0, 1)]
            subs += [rospy.Subscriber("/robot_%d/fused_cloud" % i, PointCloud2, lambda m, i=i: on_cloud(i, m), queue_size=2)
                     for i in (0, 1)]
            subs.append(rospy.Subscriber("/adversary/stats", String, on_stats, queue_size=5))
            # Memory of robot 0's nodelet manager (fusion, planner, prediction), the flood's target.
            manager = None
            deadline = time.time() + 60
            while manager is None and time.time() < deadline:
                manager = pid_of(env["ROS_MASTER_URI"], "/robot_0/manager")
                time.sleep(0.2)
            self.assertIsNotNone(manager, "robot 0's nodelet manager did not start")
            rss = []  # (time, MB, flood messages sent so far)
            deadline = time.time() + 280
            while time.time() < deadline:
                with lock:
                    done = all(s and s[-1].status == "stopped" for s in planner.values())
                    flooded = stats.get("flood_to_0", 0)
                r = rss_mb(manager)
                if r is not None:
                    rss.append((time.time(), r, flooded))
                if (done and flooded >= FLOOD_RATE * FLOOD_SECONDS) or p.poll() is not None:
                    break
                time.sleep(0.25)
            time.sleep(1.5)  # the last statuses and stats
            with lock:
                summary = {i: [(s.round, s.status, list(s.subgraph), list(s.absent), s.timeouts_neighbour_observations,
                                s.timeouts_claims, s.timeouts_barrier) for s in st] for i, st in planner.items()}
                sent = dict(stats)
                fused = dict(fusion)
                cloud = dict(clouds)
                last = {i: st[-1] for i, st in planner.items() if st}
            for s in subs:
                s.unregister()
            text = open(log.name).read()
            # The mission completed.
            for i in (0, 1):
                self.assertIn(i, last, "robot %d never reported:\n%s" % (i, text[-3000:]))
                self.assertEqual(last[i].status, "stopped", "robot %d did not stop: %s\n%s" % (i, summary[i], text[-2000:]))
                self.assertTrue(any(s[1] == "chosen" for s in summary[i]), summary[i])
            # The adversary did what it says (else this test proves nothing).
            for kind in ("forged_beacons", "phantom_beacons", "stalling_beacons", "forged_observations"):
                for i in (0, 1):
                    self.assertGreater(sent.get("%s_to_%d" % (kind, i), 0), 0, (kind, i, sent))
            self.assertGreater(sent.get("forged_claims_to_1", 0), 0, sent)
            self.assertEqual(sent.get("flood_to_0", 0), FLOOD_RATE * FLOOD_SECONDS, sent)
            replayed = sum(v for k, v in sent.items() if k.startswith("replayed_"))
            self.assertGreater(replayed, 0, sent)
            # Nothing forged was fused: the clouds stay on the object, and each robot holds exactly
            # the captures its teammate took (no forged sequence numbers, no robots 2 or 7).
            for i in (0, 1):
                self.assertIn(i, cloud, "no fused cloud of robot %d" % i)
                zs = [pt[2] for pt in point_cloud2.read_points(cloud[i], ("x", "y", "z"), skip_nans=True)]
                self.assertTrue(zs, "robot %d fused nothing" % i)
                self.assertLess(max(zs), 50.0, "robot %d fused points near the forged ones (z %.1f)" % (i, max(zs)))
                f = fused[i]
                mate = 1 - i
                self.assertLessEqual(len(f.observations_per_robot), 2, "robot %d fused observations of IDs beyond the "
                                     "team: %s" % (i, list(f.observations_per_robot)))
                self.assertEqual(f.observations_per_robot[mate], fused[mate].own_observations,
                                 "robot %d fused %d observations of robot %d, which took %d" % (
                                     i, f.observations_per_robot[mate], mate, fused[mate].own_observations))
                self.assertLess(f.latest_sequence_per_robot[mate], 1000000, "a forged sequence number was fused")
            # Against the ground truth (the mission monitor's metrics of the team's reconstruction):
            # one forged observation (500 points 90 m off the object) would add about 900 m^2 to
            # the observed -> ground truth CD-l2. A genuine mission is usually near 0.004 m^2, but
            # once reached 3.0 here (real points far from the 4096 ground-truth samples, not yet
            # explained): the bound sits between the two.
            try:
                p.wait(90)  # the mission monitor is required: roslaunch ends once it wrote the report
            except subprocess.TimeoutExpired:
                pass
            self.assertTrue(os.path.exists(os.path.join(results, "summary.md")), "no report:\n" + text[-2000:])
            with open(os.path.join(results, "metrics.csv")) as f:
                rows = list(csv.DictReader(f))
            final = [r for r in rows if r["status"] == "stopped"]
            self.assertEqual(len(final), 2, rows[-3:])
            for r in final:
                self.assertLess(float(r["cd_l2"]), 1.0, "robot %s's reconstruction is far from the ground truth: %s" % (
                    r["robot_id"], r))
                self.assertLess(float(r["cd_l2_accuracy"]), 100.0, r)
            # The counters: what was dropped and why, never more than was sent.
            f0, f1 = fused[0].inbox, fused[1].inbox
            self.assertGreater(f0.dropped_forged, 0, f0)
            self.assertLessEqual(f0.dropped_forged, sent["flood_to_0"] + sent["forged_observations_to_0"], (f0, sent))
            self.assertGreater(f1.dropped_forged, 0, f1)
            self.assertLessEqual(f1.dropped_forged, sent["forged_observations_to_1"], (f1, sent))
            self.assertGreater(f0.dropped_replayed + f1.dropped_replayed, 0, (f0, f1))
            self.assertGreater(f0.accepted, 0, f0)
            for i in (0, 1):
                n = last[i].inbox
                forged = sent.get("forged_beacons_to_%d" % i, 0) + sent.get("forged_claims_to_%d" % i, 0)
                self.assertGreater(n.dropped_forged, 0, (i, n))
                self.assertLessEqual(n.dropped_forged, forged, (i, n, sent))
                self.assertGreater(n.dropped_not_in_roster, 0, (i, n))  # the phantom, ID 7
                self.assertLessEqual(n.dropped_not_in_roster, sent["phantom_beacons_to_%d" % i], (i, n, sent))
                self.assertEqual(n.dropped_unsigned, 0, (i, n))
                self.assertGreater(n.accepted, 0, (i, n))
            self.assertGreater(last[0].inbox.dropped_replayed + last[1].inbox.dropped_replayed, 0)
            # Robot 2 beacons and never decides: one wait for its captures and one for its
            # decision at most, then it is absent (and no one stalls on it every round). The
            # flood costs no wait: robot 0 verifies its inbox on a thread of its own, so the
            # flood cannot push robot 1's real observations out of its ROS queue.
            for i in (0, 1):
                s = last[i]
                self.assertLessEqual(s.timeouts_neighbour_observations, 1, summary[i])
                self.assertLessEqual(s.timeouts_claims + s.timeouts_barrier, 1, summary[i])
                self.assertIn(2, list(s.absent), "robot %d does not treat robot 2 as absent: %s" % (i, summary[i]))
                self.assertEqual(list(s.claims_missed), [], summary[i])
            # Bounded memory: robot 0's manager under the flood against before it began.
            before = [r for _, r, fl in rss if fl == 0]
            during = [r for _, r, fl in rss if fl > 0]
            self.assertTrue(before and during, "no memory samples around the flood: %s" % rss[:5])
            growth = max(during) - before[-1]
            print("robot 0 manager RSS: %.0f MB before the flood, at most %.0f MB during and after it (+%.0f MB)" % (
                before[-1], max(during), growth))
            self.assertLess(growth, RSS_GROWTH_LIMIT_MB, "memory grew by %.0f MB under the flood" % growth)
        finally:
            stop(adversary)
            stop(p)
            log.close()
            adv_log.close()
            remove_test_output(out)


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("mapnbv_integration_tests", "adversary", Adversary, sysargs=sys.argv)
