#!/usr/bin/python3
"""rviz: a short 2-robot mission (the fast scene of mission_two_robots) publishes what rviz shows
(the planner's markers: one arrow per candidate view, coloured by gain, the chosen view in the
robot's colour, the path; the relay's links; the flown paths; the OctoMap's occupied cells), and
the configuration generated for 3 robots loads in rviz under xvfb-run (Mesa llvmpipe) with every
display created and subscribed and no error. Also: the launcher's errors without rviz or a
display, the launch files' rviz:=true, and that the committed example config/mapnbv_team.rviz is
what the generator writes. Starts its own master (roslaunch -p on a free port)."""
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import unittest
import xml.etree.ElementTree as ET
import xmlrpc.client

import yaml

HERE = os.path.dirname(os.path.realpath(__file__))  # the real tests/ folder, not the workspace link
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
SCRIPTS = os.path.join(REPO, "catkin_ws", "src", "mapnbv_ros", "scripts")
LAUNCHER = os.path.join(SCRIPTS, "rviz_launcher.py")
GENERATOR = os.path.join(SCRIPTS, "make_rviz_config.py")
SCENE = os.path.join(HERE, "..", "mission_two_robots", "scene.yaml")
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
sys.path.insert(0, SCRIPTS)
from mapnbv_test_utils import free_port, ros_env, stop  # noqa: E402
import make_rviz_config  # noqa: E402

RVIZ_SECONDS = 9.0
# rviz 1.14 (Ogre 1.12, Mesa) can corrupt its heap when SIGINT arrives while it is still busy
# drawing its first frames (seen under load at 8 s, never at 25 s): it is ended with SIGTERM, and
# a crash is a death before that or by any other signal.
# Lines of rviz's output that mean a display (or the config) failed.
BAD_LINE = re.compile(r"ERROR|Could not load|could not be loaded|does not exist|failed to load|"
                      r"Segmentation fault|core dumped|Aborted")
ARROW, LINE_STRIP, LINE_LIST, DELETEALL = 0, 4, 5, 3


def colour_key(c, places=3):
    """Palette colours to 3 decimals; gain colours need 6: neighbouring gains of a round with
    large gains differ by less than 3 decimals in a channel, and rounding can invert their order."""
    return (round(c.r, places), round(c.g, places), round(c.b, places))


def hex_key(h):
    h = h.lstrip("#")
    return tuple(round(int(h[i:i + 2], 16) / 255.0, 3) for i in (0, 2, 4))


def rviz_display_classes():
    """Display classes rviz knows: its default plugins plus the built-in group."""
    path = "/usr/share/rviz/plugin_description.xml"
    classes = {"rviz/Group"}
    for c in ET.parse(path).getroot().iter("class"):
        if c.get("base_class_type") == "rviz::Display":
            classes.add(c.get("name"))
    return classes


def walk_displays(displays):
    for d in displays:
        yield d
        yield from walk_displays(d.get("Displays", []))


class RvizConfig(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.port = free_port()
        cls.env = ros_env(os.environ, cls.port)
        cls.dir = tempfile.mkdtemp(prefix="mapnbv_rviz_")
        cls.mission_log = open(os.path.join(cls.dir, "mission.log"), "w")
        cls.mission = subprocess.Popen(
            ["roslaunch", "-p", str(cls.port), "mapnbv_ros", "sim_team.launch", "scene:=" + SCENE,
             "num_robots:=2", "seed:=3", "motion_mode:=fly"],
            env=cls.env, stdout=cls.mission_log, stderr=subprocess.STDOUT, start_new_session=True)
        # Registered at once: if the rest of setUpClass fails (a missing message package, say),
        # tearDownClass does not run, but this does, so the mission never outlives the test.
        cls.addClassCleanup(cls.stop_mission)
        deadline = time.time() + 30
        while time.time() < deadline:
            with socket.socket() as s:
                if s.connect_ex(("127.0.0.1", cls.port)) == 0:
                    break
            time.sleep(0.1)
        os.environ.update(ROS_MASTER_URI=cls.env["ROS_MASTER_URI"], ROS_IP="127.0.0.1")
        import rospy
        from mapnbv_msgs.msg import PlannerStatus
        from nav_msgs.msg import Path
        from sensor_msgs.msg import PointCloud2
        from visualization_msgs.msg import MarkerArray
        rospy.init_node("check_rviz_config", anonymous=True, disable_signals=True)
        cls.lock = threading.Lock()
        cls.got = {}

        def keep(name):
            cls.got[name] = []

            def cb(msg):
                with cls.lock:
                    cls.got[name].append(msg)
            return cb
        topics = [("/robot_%d/visualization" % i, MarkerArray) for i in range(2)]
        topics += [("/robot_%d/planner_status" % i, PlannerStatus) for i in range(2)]
        topics += [("/relay/links", MarkerArray), ("/robot_0/flown_path", Path), ("/robot_1/flown_path", Path),
                   ("/robot_0/octomap_occupied", PointCloud2)]
        cls.subs = [rospy.Subscriber(t, ty, keep(t), queue_size=100) for t, ty in topics]

    @classmethod
    def stop_mission(cls):
        stop(cls.mission, 20)
        cls.mission_log.close()
        shutil.rmtree(cls.dir, ignore_errors=True)

    def mission_output(self):
        with open(os.path.join(self.dir, "mission.log")) as f:
            return f.read()[-3000:]

    def messages(self, topic):
        with self.lock:
            return list(self.got[topic])

    def test_1_mission_publishes_markers_links_and_paths(self):
        deadline = time.time() + 120
        while time.time() < deadline:
            st = [self.messages("/robot_%d/planner_status" % i) for i in range(2)]
            if all(s and s[-1].status == "stopped" for s in st) and self.messages("/robot_0/octomap_occupied"):
                break
            time.sleep(0.2)
        time.sleep(0.5)  # the last latched messages
        for robot in range(2):
            statuses = self.messages("/robot_%d/planner_status" % robot)
            self.assertTrue(statuses and statuses[-1].status == "stopped",
                            "robot %d did not finish: %s\n%s" % (robot, [s.status for s in statuses],
                                                                self.mission_output()))
            decisions = [s for s in statuses if s.status in ("chosen", "no_gain", "no_feasible_candidate")]
            arrays = self.messages("/robot_%d/visualization" % robot)
            self.assertTrue(decisions, statuses)
            self.assertTrue(arrays, "no MarkerArray on /robot_%d/visualization" % robot)
            robot_colour = hex_key(make_rviz_config.robot_colour(robot))
            several_gains = False
            for a in arrays:
                self.assertEqual(a.markers[0].action, DELETEALL, "old markers would linger")
                arrows = {m.id: m for m in a.markers if m.ns == "candidates"}
                gains = {m.id: int(m.text) for m in a.markers if m.ns == "gains"}
                if not arrows:
                    continue
                self.assertEqual(set(arrows), set(gains))
                for m in a.markers[1:]:
                    self.assertEqual(m.header.frame_id, "world")
                self.assertTrue(all(m.type == ARROW for m in arrows.values()))
                # Same gain, same colour; higher gain, brighter (viridis); grey = unreachable.
                grey = hex_key("#8C8C8C")
                by_gain = {}
                for k, m in arrows.items():
                    if colour_key(m.color) != grey:
                        by_gain.setdefault(gains[k], set()).add(colour_key(m.color, places=6))
                for g, cs in by_gain.items():
                    self.assertEqual(len(cs), 1, "gain %d has several colours %s" % (g, cs))
                ordered = sorted(by_gain)
                colours = [next(iter(by_gain[g])) for g in ordered]
                self.assertEqual(len(set(colours)), len(colours), "different gains share a colour: %s" % by_gain)
                lum = [sum(c) for c in colours]  # viridis: R+G+B rises at every stop
                self.assertTrue(all(b > a - 1e-5 for a, b in zip(lum, lum[1:])),  # float32 colours
                                "colour is not monotonic in gain: %s" % by_gain)
                several_gains |= len(ordered) >= 2
                chosen = [m for m in a.markers if m.ns == "chosen"]
                if chosen:
                    self.assertEqual(len(chosen), 1)
                    self.assertEqual(colour_key(chosen[0].color), robot_colour,
                                     "chosen view not in the robot's palette colour (make_rviz_config.py)")
                    self.assertGreater(chosen[0].scale.y, max(m.scale.y for m in arrows.values()))
                    path = [m for m in a.markers if m.ns == "path"]
                    self.assertEqual(len(path), 1)
                    self.assertEqual(path[0].type, LINE_STRIP)
                    self.assertGreaterEqual(len(path[0].points), 2)
                    self.assertEqual(colour_key(path[0].color), robot_colour)
            self.assertTrue(several_gains, "no round had candidates of different gains")
            # The latched array is the last decision's: one arrow per candidate.
            last = arrays[-1]
            self.assertEqual(len([m for m in last.markers if m.ns == "candidates"]), decisions[-1].candidates)
            self.assertGreater(decisions[-1].candidates, 1)
            self.assertEqual(len([m for m in last.markers if m.ns == "chosen"]),
                             1 if decisions[-1].status == "chosen" else 0)

            path = self.messages("/robot_%d/flown_path" % robot)
            self.assertTrue(path, "no /robot_%d/flown_path" % robot)
            poses = path[-1].poses
            self.assertEqual(path[-1].header.frame_id, "world")
            self.assertGreaterEqual(len(poses), 2, "robot %d flew nowhere" % robot)
            pts = [(p.pose.position.x, p.pose.position.y, p.pose.position.z) for p in poses]
            steps = [sum((a - b) ** 2 for a, b in zip(p, q)) ** 0.5 for p, q in zip(pts, pts[1:])]
            # A pose every 0.5 m, plus one at each arrival: bounded by the distance flown.
            self.assertLessEqual(len(poses), sum(steps) / 0.5 + 2 * (len(decisions) + 2), steps)

        links = self.messages("/relay/links")
        self.assertTrue(links, "no /relay/links")
        last = links[-1]
        self.assertEqual(last.markers[0].action, DELETEALL)
        lines = [m for m in last.markers if m.ns == "links"]
        self.assertEqual(len(lines), 1, last)
        self.assertEqual(lines[0].type, LINE_LIST)
        self.assertEqual(len(lines[0].points), 2)  # two robots, unlimited range: one link
        labels = [m.text for m in last.markers if m.ns == "subgraphs"]
        self.assertEqual(labels, ["subgraph {0, 1}"])

        cells = self.messages("/robot_0/octomap_occupied")
        self.assertTrue(cells, "no /robot_0/octomap_occupied")
        self.assertEqual(cells[-1].header.frame_id, "world")
        self.assertGreater(cells[-1].width * cells[-1].height, 10)
        self.assertEqual([f.name for f in cells[-1].fields][:3], ["x", "y", "z"])

    def test_2_rviz_loads_the_config_for_three_robots(self):
        if shutil.which("rviz") is None or shutil.which("xvfb-run") is None:
            self.fail("rviz and xvfb-run are needed (launch_scripts/debian_packages.txt: rviz, xvfb, xauth)")
        out = os.path.join(self.dir, "team_3.rviz")
        log_path = os.path.join(self.dir, "rviz.log")
        env = dict(self.env, LIBGL_ALWAYS_SOFTWARE="1", ROS_HOME=self.dir)
        node = "/rviz_check"
        with open(log_path, "w") as log:
            # stdbuf: rviz's log lines reach the file line by line, even when it is killed.
            p = subprocess.Popen(["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24", "stdbuf", "-oL", "-eL",
                                  "/usr/bin/python3", LAUNCHER,
                                  "--robots", "3", "--scene", SCENE, "--octomap", "--frame-rate", "10",
                                  "--out", out, "__name:=rviz_check"],
                                 env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        master = xmlrpc.client.ServerProxy(self.env["ROS_MASTER_URI"])
        subscribed, rviz_pid, t0 = set(), None, time.time()
        try:
            while time.time() - t0 < RVIZ_SECONDS and p.poll() is None:
                code, _, uri = master.lookupNode("/check", node)
                if code == 1 and rviz_pid is None:
                    rviz_pid = xmlrpc.client.ServerProxy(uri).getPid("/check")[2]
                _, _, state = master.getSystemState("/check")
                subscribed = {topic for topic, nodes in state[1] if node in nodes}
                time.sleep(0.5)
            alive = p.poll() is None
            if alive and rviz_pid:
                os.kill(rviz_pid, signal.SIGTERM)
            try:
                rc = p.wait(30)
            except subprocess.TimeoutExpired:
                rc = None
        finally:
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait(5)
        with open(log_path) as f:
            output = f.read()
        self.assertTrue(alive, "rviz exited before %.0f s (status %s):\n%s" % (RVIZ_SECONDS, p.returncode, output))
        self.assertIsNotNone(rviz_pid, "rviz never registered with the master:\n" + output)
        self.assertEqual(rc, 128 + signal.SIGTERM, "rviz did not end by our SIGTERM:\n" + output)
        bad = [line for line in output.splitlines() if BAD_LINE.search(line)]
        self.assertEqual(bad, [], "rviz reported errors:\n" + output)
        self.assertIn("OpenGl version", output, output)  # it rendered
        # Every enabled display was created and subscribed; the disabled ones were not.
        expected = {"/relay/links", "/robot_0/octomap_occupied"}
        for i in range(3):
            expected |= {"/robot_%d/%s" % (i, t) for t in ("fused_cloud", "predicted_cloud", "visualization",
                                                           "flown_path")}
        self.assertEqual(expected - subscribed, set(), "rviz did not subscribe to all displays: %s" % sorted(subscribed))
        self.assertNotIn("/simulator/ground_truth", subscribed)  # off by default
        self.assertNotIn("/robot_1/octomap_occupied", subscribed)
        # The configuration itself: valid display classes, the world frame, the camera on the object.
        with open(out) as f:
            config = yaml.safe_load(f)
        vm = config["Visualization Manager"]
        self.assertEqual(vm["Global Options"]["Fixed Frame"], "world")
        known = rviz_display_classes()
        for d in walk_displays(vm["Displays"]):
            self.assertIn(d["Class"], known, d["Name"])
        groups = [d for d in vm["Displays"] if d["Class"] == "rviz/Group"]
        self.assertEqual([g["Name"] for g in groups], ["robot_0", "robot_1", "robot_2"])
        for i, g in enumerate(groups):
            fused = [d for d in g["Displays"] if d.get("Topic") == "/robot_%d/fused_cloud" % i][0]
            self.assertEqual(fused["Color"], make_rviz_config.rviz_colour(make_rviz_config.robot_colour(i)))
            self.assertEqual(fused["Color Transformer"], "FlatColor")
        view = vm["Views"]["Current"]
        self.assertEqual(view["Class"], "rviz/Orbit")
        self.assertAlmostEqual(view["Distance"], 2.5 * 20.0)
        self.assertAlmostEqual(view["Focal Point"]["Z"], 2.0 + 0.15 * 20.0)
        self.assertAlmostEqual(view["Pitch"], 0.5)

    def test_3_launcher_errors_without_rviz_or_display(self):
        p = subprocess.run(["/usr/bin/python3", LAUNCHER, "--robots", "2", "--rviz", "no-such-rviz-binary"],
                           env=dict(self.env, DISPLAY=":0"), capture_output=True, text=True, timeout=30)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("no-such-rviz-binary", p.stderr)
        self.assertIn("apt-get install rviz", p.stderr)
        env = {k: v for k, v in self.env.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")}
        p = subprocess.run(["/usr/bin/python3", LAUNCHER, "--robots", "2", "--rviz", "/bin/true"],
                           env=env, capture_output=True, text=True, timeout=30)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("no display", p.stderr)
        p = subprocess.run(["/usr/bin/python3", LAUNCHER, "--robots", "2", "--rviz", "/bin/true",
                            "--scene", os.path.join(self.dir, "absent.yaml")],
                           env=dict(self.env, DISPLAY=":0"), capture_output=True, text=True, timeout=30)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("absent.yaml", p.stderr)

    def test_4_launch_files_open_rviz_with_the_team_size(self):
        for launch, args in (("main_job.launch", ["num_robots:=3", "results_dir:=" + self.dir]),
                             ("sim_team.launch", ["num_robots:=4"]), ("team.launch", ["num_robots:=5"])):
            n = args[0].split(":=")[1]
            p = subprocess.run(["roslaunch", "--args", "/rviz", "mapnbv_ros", launch, "rviz:=true"] + args,
                               env=self.env, capture_output=True, text=True, timeout=60)
            self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
            self.assertIn("rviz_launcher.py --robots %s " % n, p.stdout)
            p = subprocess.run(["roslaunch", "--nodes", "mapnbv_ros", launch] + args,
                               env=self.env, capture_output=True, text=True, timeout=60)
            self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
            self.assertNotIn("/rviz", p.stdout.split())  # off unless asked for

    def test_6_offscreen_screenshot_shows_the_team(self):
        """launch_scripts/rviz_screenshot.sh on this mission (every message it shows is latched, so
        rviz, started late, still gets them): the grabbed picture is not blank and shows each
        robot's palette colour (its fused cloud and flown path)."""
        out = os.path.join(self.dir, "shots")
        p = subprocess.run(["bash", os.path.join(REPO, "launch_scripts", "rviz_screenshot.sh"), "--robots", "2",
                            "--scene", SCENE, "--out", out, "--at", "stopped", "--settle", "5", "--timeout", "240"],
                           env=self.env, capture_output=True, text=True, timeout=300)
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        from PIL import Image
        img = Image.open(os.path.join(out, "rviz_stopped.png")).convert("RGB")
        self.assertEqual(img.size, (1280, 900))
        pixels = list(img.getdata())
        distinct = len(set(pixels))
        self.assertGreater(distinct, 200, "the picture is nearly uniform: %d colours" % distinct)
        for robot in range(2):
            target = hex_key(make_rviz_config.robot_colour(robot))
            r, g, b = (round(255 * c) for c in target)
            near = sum(1 for (x, y, z) in pixels if (x - r) ** 2 + (y - g) ** 2 + (z - b) ** 2 < 30 ** 2)
            self.assertGreater(near, 300, "robot %d's colour %s is (nearly) absent: %d pixels" %
                               (robot, make_rviz_config.robot_colour(robot), near))

    def test_5_committed_example_is_current(self):
        committed = os.path.join(REPO, "config", "mapnbv_team.rviz")
        p = subprocess.run(["/usr/bin/python3", GENERATOR, "--robots", "2", "--scene",
                            os.path.join(REPO, "config", "default_scene.yaml")],
                           capture_output=True, text=True, timeout=30)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(committed) as f:
            self.assertEqual(yaml.safe_load(f), yaml.safe_load(p.stdout),
                             "config/mapnbv_team.rviz is stale: regenerate it with make_rviz_config.py "
                             "--robots 2 --scene config/default_scene.yaml -o config/mapnbv_team.rviz")


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("mapnbv_integration_tests", "rviz_config", RvizConfig, sysargs=sys.argv)
