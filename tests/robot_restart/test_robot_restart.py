#!/usr/bin/python3
"""Robot dropout and restart: two robots, each on its own host (a network namespace of the
test network, mapnbv_test_utils.TestNetwork) with a state folder (launch_scripts/robot_host.sh
ID state_dir:=DIR), and a base station (simulator, relay, mission monitor). Once robot 1 has
planned a round, every process on its host is killed (SIGKILL: the robot dies); robot 0 goes on
alone. Robot 1 is started again with the same state folder: it must resume from what it had
(its fused observations, capture counter and planner round), not from nothing, and the mission
must end with a report. Needs root (ip netns)."""
import csv
import os
import re
import sys
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.realpath(__file__))  # tests/ is linked into catkin_ws/src
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
from mapnbv_test_utils import TestNetwork, free_port, remove_test_output, stop  # noqa: E402
SCENE = os.path.join(HERE, "..", "mission_two_robots", "scene.yaml")


def saved_round(state_dir, robot):
    try:
        with open(os.path.join(state_dir, "robot_%d" % robot, "planner_state.yaml")) as f:
            text = f.read()
    except OSError:
        return None, False
    m = re.search(r"round: (\d+)", text)
    return (int(m.group(1)) if m else None), "stopped: true" in text


def recorded_rounds(out_dir, robot):
    """The rounds of `robot` the mission monitor has written to metrics.csv so far."""
    try:
        with open(os.path.join(out_dir, "results", "metrics.csv")) as f:
            return [int(r["round"]) for r in csv.DictReader(f) if r.get("robot_id") == str(robot)]
    except (OSError, ValueError, KeyError):
        return []


class RobotRestart(unittest.TestCase):
    def test_killed_robot_resumes_from_its_saved_state(self):
        net = TestNetwork(2)
        out = tempfile.mkdtemp(prefix="mapnbv_restart_")
        state = os.path.join(out, "state")
        procs = {}
        try:
            # A restart is coming: the mission waits for robot 1 instead of counting it lost.
            procs["base"], master = net.start_base_station(free_port(), out, SCENE, 2, extra_args=["lost_timeout:=300"])

            def start_robot(i):
                procs["robot_%d" % i] = net.start_robot(i, master, out, "state_dir:=" + state)

            start_robot(0)
            start_robot(1)
            # Kill robot 1 once it has planned a round (and before it stops), and once the
            # monitor has that round's row: a status published just before the kill may never
            # leave the process, and the check below counts the rows.
            deadline = time.time() + 120
            killed_at = None
            while time.time() < deadline:
                r, stopped = saved_round(state, 1)
                self.assertFalse(stopped, "robot 1 stopped before it could be killed")
                if r is not None and r >= 1 and 0 in recorded_rounds(out, 1):
                    self.assertTrue(net.kill(1), "no process on robot 1's host")
                    procs["robot_1"].wait(10)
                    killed_at = r
                    break
                time.sleep(0.05)
            self.assertIsNotNone(killed_at, "robot 1 never planned a round")
            with open(os.path.join(state, "robot_1", "observations.bin"), "rb") as f:
                saved_bytes = len(f.read())
            self.assertGreater(saved_bytes, 0)
            # Robot 0 goes on without it: it plans at least one more round, or stops.
            r0_before, _ = saved_round(state, 0)
            deadline = time.time() + 60
            while time.time() < deadline:
                r0, stopped0 = saved_round(state, 0)
                if stopped0 or (r0 or 0) > (r0_before or 0):
                    break
                time.sleep(0.2)
            self.assertTrue(stopped0 or (r0 or 0) > (r0_before or 0), "robot 0 made no progress while robot 1 was down")
            time.sleep(1.0)
            self.assertFalse(net.kill(1), "processes survived on robot 1's host")
            # Restart robot 1 on its state folder.
            start_robot(1)
            summary = os.path.join(out, "results", "summary.md")
            deadline = time.time() + 180
            while time.time() < deadline and not os.path.exists(summary) and procs["base"].poll() is None:
                time.sleep(0.5)
            for p in procs.values():  # node output to a file is flushed at exit
                stop(p)
            with open(os.path.join(out, "robot_1.log")) as f:
                log1 = f.read()
            logs = "".join(open(os.path.join(out, n + ".log")).read()[-2500:] for n in ("base_station", "robot_0", "robot_1"))
            self.assertTrue(os.path.exists(summary), "the mission did not end after the restart:\n" + logs)
            m = re.search(r"planner 1: resumed from .* at round (\d+)", log1)
            self.assertTrue(m, "robot 1's planner did not resume from its state:\n" + log1[-3000:])
            self.assertEqual(int(m.group(1)), killed_at)
            m = re.search(r"fusion for robot 1: resumed from .*: (\d+) observations \((\d+) own\), (\d+) points", log1)
            self.assertTrue(m, "robot 1's fusion did not resume from its state:\n" + log1[-3000:])
            self.assertGreaterEqual(int(m.group(2)), killed_at, "fewer own observations restored than rounds planned")
            self.assertGreater(int(m.group(3)), 0)
            self.assertIn("depth segmentation for robot 1: resumed at capture", log1)
            with open(os.path.join(out, "results", "metrics.csv")) as f:
                rows = list(csv.DictReader(f))
            r1 = [r for r in rows if int(r["robot_id"]) == 1]
            self.assertEqual(sum(1 for r in r1 if int(r["round"]) == 0), 1,
                             "robot 1's round 0 is not recorded exactly once (twice: it started over): %s\n%s" % (r1, logs))
            self.assertEqual(r1[-1]["status"], "stopped")
            self.assertTrue(any(r["status"] == "stopped" for r in rows if int(r["robot_id"]) == 0))
        finally:
            for p in procs.values():
                stop(p)
            net.close()
            remove_test_output(out)


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("mapnbv_integration_tests", "robot_restart", RobotRestart, sysargs=sys.argv)
