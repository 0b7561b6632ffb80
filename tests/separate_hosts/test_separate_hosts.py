#!/usr/bin/python3
"""Robots as separate hosts: each robot's nodes run in a network namespace of their own (a veth
into a test bridge, addresses 10.213.N.0/24 made up by this test; nothing else is touched) and
in a process group of their own, started by launch_scripts/robot_host.sh with ROS_MASTER_URI
and ROS_IP, while the base station (ROS master, simulator, relay, mission monitor) runs on the
bridge's address. The mission must end with a report, every robot's nodes must be registered
at its own address, and the robots' processes must live in their namespaces. Needs root (ip
netns); without it the test fails and says so."""
import csv
import os
import re
import subprocess
import sys
import tempfile
import time
import unittest
import xmlrpc.client

HERE = os.path.dirname(os.path.realpath(__file__))  # tests/ is linked into catkin_ws/src
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
from mapnbv_test_utils import TestNetwork, free_port, remove_test_output, stop  # noqa: E402
SCENE = os.path.join(HERE, "..", "mission_two_robots", "scene.yaml")
NUM_ROBOTS = 2


class SeparateHosts(unittest.TestCase):
    def test_robots_on_their_own_hosts(self):
        net = TestNetwork(NUM_ROBOTS)
        out = tempfile.mkdtemp(prefix="mapnbv_hosts_")
        base, robots = None, []
        try:
            base, master = net.start_base_station(free_port(), out, SCENE, NUM_ROBOTS)
            api = xmlrpc.client.ServerProxy(master)
            for i in range(NUM_ROBOTS):
                robots.append(net.start_robot(i, master, out))
            summary = os.path.join(out, "results", "summary.md")
            registered = {}
            in_namespace = {}
            deadline = time.time() + 240
            while time.time() < deadline and not os.path.exists(summary):
                for i, (ns, addr) in enumerate(net.robots):
                    if i not in registered:
                        try:
                            code, _, uri = api.lookupNode("/test", "/robot_%d/manager" % i)
                            if code == 1:
                                registered[i] = uri
                        except OSError:
                            pass
                    if i not in in_namespace:
                        pids = subprocess.run(["ip", "netns", "pids", ns], capture_output=True, text=True).stdout.split()
                        if pids:
                            in_namespace[i] = pids
                if any(p.poll() is not None for p in robots) or base.poll() is not None:
                    break
                time.sleep(0.5)
            logs = "".join(open(os.path.join(out, f)).read()[-1500:] for f in sorted(os.listdir(out)) if f.endswith(".log"))
            self.assertTrue(os.path.exists(summary), "the mission did not end with a report:\n" + logs)
            for i, (ns, addr) in enumerate(net.robots):
                self.assertIn(i, registered, "robot %d's manager never registered" % i)
                self.assertEqual(re.match(r"http://([^:/]+):", registered[i]).group(1), addr,
                                 "robot %d's nodes are not at its own address: %s" % (i, registered[i]))
                self.assertIn(i, in_namespace, "no process in robot %d's namespace %s" % (i, ns))
                self.assertNotEqual(os.getpgid(robots[i].pid), os.getpgid(base.pid))
            with open(os.path.join(out, "results", "metrics.csv")) as f:
                rows = list(csv.DictReader(f))
            for i in range(NUM_ROBOTS):
                mine = [r for r in rows if int(r["robot_id"]) == i]
                self.assertTrue(any(r["status"] == "chosen" for r in mine), "robot %d chose no view: %s" % (i, mine))
                self.assertEqual(mine[-1]["status"], "stopped", "robot %d did not stop: %s" % (i, mine))
        finally:
            for p in robots:
                stop(p)
            stop(base)
            net.close()
            remove_test_output(out)


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("mapnbv_integration_tests", "separate_hosts", SeparateHosts, sysargs=sys.argv)
