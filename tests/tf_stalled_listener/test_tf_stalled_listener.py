#!/usr/bin/python3
"""The simulator's transforms reach a listener that stalls: a flight publishes one /tf message
per time step in a burst (thousands while a robot flies far), and a listener process that gets
no CPU for a while (a loaded machine) must still receive every one of them once it runs again.
A listener that lost the transform at a capture's stamp would place that capture by
interpolating between an en-route pose and the goal (a shifted copy of the surface: the mission
changes with machine load). The listener here is stopped (SIGSTOP) for the whole flight of 8
robots' transforms, then let go; every time step's stamp must have arrived. Starts its own master."""
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.realpath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
from mapnbv_test_utils import free_port, remove_test_output, ros_env, stop  # noqa: E402
SCENE = os.path.join(HERE, "..", "mission_two_robots", "scene.yaml")  # time_step 0.05 s, 8 m/s

RECORDER = r'''
import signal, sys, time
import rospy
from tf2_msgs.msg import TFMessage
stamps = []
def on_tf(m):
    stamps.extend(t.header.stamp.to_sec() for t in m.transforms if t.child_frame_id == "robot_0/base_link")
def done(*_):
    with open(sys.argv[1], "w") as f:
        f.write("\n".join("%.4f" % s for s in stamps))
    sys.exit(0)
signal.signal(signal.SIGTERM, done)
rospy.init_node("tf_recorder", disable_signals=True)
rospy.Subscriber("/tf", TFMessage, on_tf, queue_size=None)
while True:  # the newest stamp heard, for the test to know when it has caught up
    with open(sys.argv[1] + ".newest", "w") as f:
        f.write("%.4f" % (stamps[-1] if stamps else -1.0))
    time.sleep(0.2)
'''


def robot_state(env):
    """(captures, moving, stamp) of robot 0's latched state, or None."""
    p = subprocess.run(["rostopic", "echo", "-n", "1", "/robot_0/state"], env=env, capture_output=True, text=True,
                       timeout=60)
    fields = dict(re.findall(r"^\s*(captures|moving|secs|nsecs): (\S+)$", p.stdout, re.M))
    if "captures" not in fields:
        return None
    return int(fields["captures"]), fields["moving"] == "True", int(fields["secs"]) + 1e-9 * int(fields["nsecs"])


def wait_until(ready, timeout, what):
    deadline = time.time() + timeout
    while not ready():
        if time.time() > deadline:
            raise AssertionError("%s within %.0f s" % (what, timeout))
        time.sleep(0.5)


def path_message(legs):
    """A nav_msgs/Path (YAML for rostopic) zig-zagging between two points 42 m apart."""
    poses = ",".join("{header: {frame_id: world}, pose: {position: {x: %d, y: 40, z: %d}, orientation: {w: 1}}}"
                     % (40 + (k % 2) * 30, 5 + (k % 2) * 30) for k in range(legs))
    return "{header: {frame_id: world}, poses: [%s]}" % poses


class TfStalledListener(unittest.TestCase):
    def test_every_time_step_reaches_a_listener_that_stalled(self):
        out = tempfile.mkdtemp(prefix="mapnbv_tf_stall_")
        port = free_port()
        env = ros_env(os.environ, port)
        env["ROS_HOME"] = out
        stamps_file = os.path.join(out, "stamps.txt")
        log = open(os.path.join(out, "log.txt"), "w")
        procs = []

        def start(args):
            procs.append(subprocess.Popen(args, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True))
            return procs[-1]
        try:
            start(["rosmaster", "--core", "-p", str(port)])
            time.sleep(2)
            start(["rosrun", "mapnbv_ros", "simulator_node", "_config_file:=" + SCENE, "_num_robots:=8",
                   "_motion_mode:=fly", "_start_timeout:=0.5", "_start_settle:=0.1"])
            recorder = start(["/usr/bin/python3", "-c", RECORDER, stamps_file])
            # Both up: the recorder has seen the start poses' transforms (its node is registered).
            deadline = time.time() + 60
            while time.time() < deadline:
                topics = subprocess.run(["rostopic", "info", "/tf"], env=env, capture_output=True, text=True).stdout
                if "/simulator" in topics and "/tf_recorder" in topics:
                    break
                time.sleep(0.5)
            else:
                self.fail("simulator and recorder did not come up:\n" + open(log.name).read()[-2000:])
            time.sleep(1.0)
            os.kill(recorder.pid, signal.SIGSTOP)
            legs = 72  # ~3,000 m in all: ~7,500 time steps, each one /tf message with 16 transforms
            subprocess.run(["rostopic", "pub", "-1", "/robot_0/goal_path", "nav_msgs/Path", path_message(legs)],
                           env=env, check=True, capture_output=True)
            # The flight runs in a burst meanwhile (simulated time is not paced); it has ended when
            # robot 0's arrival capture is counted (its start capture is the first).
            arrival = []

            def arrived():
                st = robot_state(env)
                if st and st[0] >= 2 and not st[1]:
                    arrival.append(st[2])
                return bool(arrival)
            wait_until(arrived, 600, "robot 0 did not arrive")
            os.kill(recorder.pid, signal.SIGCONT)

            def caught_up():
                try:
                    with open(stamps_file + ".newest") as f:
                        return float(f.read() or -1) >= arrival[0] - 1e-3
                except (OSError, ValueError):
                    return False
            try:  # what the listener was sent arrives; what was dropped never does
                wait_until(caught_up, 120, "the listener did not hear the arrival's transform")
            except AssertionError:
                pass  # the stamps say what is missing
            os.kill(recorder.pid, signal.SIGTERM)
            recorder.wait(30)
            with open(stamps_file) as f:
                stamps = [float(s) for s in f.read().split()]
            # 71 legs of 42.4 m at 8 m/s: ~376 s of simulated time, 0.05 s a step.
            self.assertTrue(stamps and stamps[-1] - stamps[0] > 300.0,
                            "the flight was not heard to its end: %d stamps, %s" % (len(stamps), stamps[-1:]))
            gaps = [(a, b) for a, b in zip(stamps, stamps[1:]) if b - a > 0.075]
            self.assertEqual(gaps, [], "time steps lost between these stamps (of %d received)" % len(stamps))
        finally:
            for p in reversed(procs):
                stop(p)
            log.close()
            remove_test_output(out)


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("mapnbv_integration_tests", "tf_stalled_listener", TfStalledListener)
