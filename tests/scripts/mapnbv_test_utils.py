"""Helpers shared by the command-line test scenarios (each starts its own ROS master)."""
import csv
import os
import socket
import subprocess


def free_port():
    """A TCP port on the loopback interface that is free right now."""
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def ros_env(environ, port):
    """Environment for ROS processes talking to a master on 127.0.0.1:port."""
    return dict(environ, ROS_MASTER_URI="http://127.0.0.1:%d" % port, ROS_IP="127.0.0.1")


def run_ros_mission(out_dir, scene, seed, num_robots=2, motion_mode="fly", timeout=300):
    """Runs main_job.launch (simulator, relay, per-robot nodelets, mission monitor) with its own
    master; returns the rows of metrics.csv. Raises AssertionError if the mission did not end."""
    port = free_port()
    p = subprocess.run(["roslaunch", "-p", str(port), "mapnbv_ros", "main_job.launch", "scene:=" + scene,
                        "results_dir:=" + out_dir, "seed:=%d" % seed, "num_robots:=%d" % num_robots,
                        "motion_mode:=" + motion_mode],
                       env=ros_env(os.environ, port), capture_output=True, text=True, timeout=timeout)
    if not os.path.exists(os.path.join(out_dir, "summary.md")):
        raise AssertionError("mission did not finish:\n" + (p.stdout + p.stderr)[-3000:])
    with open(os.path.join(out_dir, "metrics.csv")) as f:
        return list(csv.DictReader(f))
