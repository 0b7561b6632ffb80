#!/usr/bin/python3
"""Screenshots of rviz itself, without a display: rviz on the team's configuration
(make_rviz_config.py) in a virtual X server (Xvfb, Mesa llvmpipe), its screen grabbed to PNG at
chosen moments of a mission that runs on the ROS master in ROS_MASTER_URI.

    rviz_screenshot.py --robots 2 --out DIR [--at round:0,round:1,stopped] [--scene FILE]
        [--size 1280x900] [--settle 3] [--timeout 900]

Moments (--at, comma-separated, in any order): round:K once every robot has decided (or
stopped at) round K; stopped once every robot has stopped; time:S S seconds after rviz is up.
Each writes DIR/rviz_<moment>.png (round_1, stopped, time_30) after --settle seconds, so rviz has
drawn what arrived. Waits for the master if it is not up yet; exits 0 once every moment is taken,
1 if some could not be (the mission ended first, a timeout, rviz died), 2 on bad arguments.
"""
import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import make_rviz_config  # noqa: E402


def parse_moments(spec):
    out = []
    for item in [s.strip() for s in spec.split(",") if s.strip()]:
        if item == "stopped":
            out.append(("stopped", None))
        elif re.fullmatch(r"round:\d+", item):
            out.append(("round", int(item.split(":")[1])))
        elif re.fullmatch(r"time:\d+(\.\d+)?", item):
            out.append(("time", float(item.split(":")[1])))
        else:
            raise ValueError("unknown moment '%s' (expected round:K, stopped or time:S)" % item)
    if not out:
        raise ValueError("no moments given")
    return out


def moment_name(kind, value):
    return "stopped" if kind == "stopped" else "%s_%s" % (kind, ("%g" % value).replace(".", "_"))


def free_display():
    for n in range(90, 400):
        if not os.path.exists("/tmp/.X11-unix/X%d" % n) and not os.path.exists("/tmp/.X%d-lock" % n):
            return ":%d" % n
    raise RuntimeError("no free X display number in :90..:399")


def start_xvfb(width, height):
    display = free_display()
    p = subprocess.Popen(["Xvfb", display, "-screen", "0", "%dx%dx24" % (width, height), "-nolisten", "tcp"],
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.time() + 20
    while time.time() < deadline:
        if os.path.exists("/tmp/.X11-unix/X%s" % display[1:]):
            return p, display
        if p.poll() is not None:
            break
        time.sleep(0.1)
    stop(p)
    raise RuntimeError("Xvfb did not start on %s (apt-get install xvfb)" % display)


def stop(p, timeout=10):
    if p is None or p.poll() is not None:
        return
    for sig in (signal.SIGTERM, signal.SIGKILL):
        try:
            os.killpg(p.pid, sig)
            p.wait(timeout)
            return
        except (subprocess.TimeoutExpired, ProcessLookupError):
            continue


def grab(display, path):
    from PIL import ImageGrab
    ImageGrab.grab(xdisplay=display).save(path)


class Moments:
    """Which moments of the mission have come, from the planners' statuses."""

    def __init__(self, robots):
        self.lock = threading.Lock()
        self.decided = {i: -1 for i in range(robots)}  # newest round decided
        self.stopped = set()

    def on_status(self, msg):
        with self.lock:
            if msg.status == "stopped":
                self.stopped.add(msg.robot_id)
            else:
                self.decided[msg.robot_id] = max(self.decided.get(msg.robot_id, -1), msg.round)

    def reached(self, kind, value, since):
        with self.lock:
            if kind == "time":
                return time.time() - since >= value
            if kind == "stopped":
                return len(self.stopped) == len(self.decided)
            return all(i in self.stopped or r >= value for i, r in self.decided.items())


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--robots", type=int, required=True)
    ap.add_argument("--out", required=True, help="folder for the PNGs and the rviz configuration")
    ap.add_argument("--at", default="stopped", help="moments: round:K, stopped, time:S (default stopped)")
    ap.add_argument("--scene", default="", help="simulator YAML: the camera orbits its object")
    ap.add_argument("--object-size", type=float, default=None)
    ap.add_argument("--size", default="1280x900", help="screen size WxH (default 1280x900)")
    ap.add_argument("--settle", type=float, default=3.0, help="seconds after a moment before the grab")
    ap.add_argument("--timeout", type=float, default=900.0, help="give up after this many seconds")
    ap.add_argument("--robot-prefix", default="robot_")
    a = ap.parse_args(argv)
    try:
        moments = parse_moments(a.at)
        width, height = (int(v) for v in re.fullmatch(r"(\d+)x(\d+)", a.size).groups())
    except (ValueError, AttributeError) as e:
        ap.error(str(e) if isinstance(e, ValueError) else "--size: expected WxH, e.g. 1280x900")
    if a.robots < 1:
        ap.error("--robots: expected at least 1")
    for tool, package in (("rviz", "rviz"), ("Xvfb", "xvfb")):
        if shutil.which(tool) is None:
            print("rviz_screenshot: %s is not installed (apt-get install %s)" % (tool, package), file=sys.stderr)
            return 1
    os.makedirs(a.out, exist_ok=True)
    cfg_args = ["--robots", str(a.robots), "--robot-prefix", a.robot_prefix]
    if a.scene:
        cfg_args += ["--scene", a.scene]
    if a.object_size:
        cfg_args += ["--object-size", str(a.object_size)]
    try:
        config = make_rviz_config.config_from_args(make_rviz_config.build_parser().parse_args(cfg_args))
    except (make_rviz_config.SceneError, ValueError) as e:
        print("rviz_screenshot: %s" % e, file=sys.stderr)
        return 2
    # The window fills the screen (rviz as a user sees it: panels and the 3-D view).
    config["Window Geometry"].update({"X": 0, "Y": 0, "Width": width, "Height": height})
    cfg_path = os.path.join(a.out, "rviz_team_%d.rviz" % a.robots)
    make_rviz_config.write(cfg_path, config)

    xvfb = rviz = None
    t0 = time.time()
    try:
        import rospy
        from mapnbv_msgs.msg import PlannerStatus
        xvfb, display = start_xvfb(width, height)
        env = dict(os.environ, DISPLAY=display, LIBGL_ALWAYS_SOFTWARE="1")
        rviz_log = open(os.path.join(a.out, "rviz.log"), "w")
        rviz = subprocess.Popen(["rviz", "-d", cfg_path, "__name:=rviz_screenshot"], env=env, stdout=rviz_log,
                                stderr=subprocess.STDOUT, start_new_session=True)
        state = Moments(a.robots)
        rospy.init_node("rviz_screenshot_grabber", anonymous=True, disable_signals=True)
        subs = [rospy.Subscriber("/%s%d/planner_status" % (a.robot_prefix, i), PlannerStatus, state.on_status,
                                 queue_size=50) for i in range(a.robots)]
        since = time.time()
        pending = list(moments)
        missed = []
        while pending and time.time() - t0 < a.timeout:
            if rviz.poll() is not None:
                print("rviz_screenshot: rviz exited (status %s, see %s)" % (rviz.returncode, rviz_log.name),
                      file=sys.stderr)
                break
            for m in list(pending):
                if state.reached(m[0], m[1], since):
                    time.sleep(a.settle)
                    path = os.path.join(a.out, "rviz_%s.png" % moment_name(*m))
                    grab(display, path)
                    print("rviz_screenshot: %s -> %s" % (moment_name(*m), path), flush=True)
                    pending.remove(m)
            # A mission that has ended (every robot stopped) brings no later round.
            if state.reached("stopped", None, since):
                for m in list(pending):
                    if m[0] == "round":
                        missed.append(m)
                        pending.remove(m)
            time.sleep(0.1)
        for s in subs:
            s.unregister()
        missed += pending
        for m in missed:
            print("rviz_screenshot: moment %s did not come" % moment_name(*m), file=sys.stderr)
        return 1 if missed else 0
    except RuntimeError as e:
        print("rviz_screenshot: %s" % e, file=sys.stderr)
        return 1
    finally:
        stop(rviz)
        stop(xvfb)


if __name__ == "__main__":
    sys.exit(main())
