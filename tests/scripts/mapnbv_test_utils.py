"""Helpers shared by the test scenarios: the command-line ones (each starts its own ROS master)
and the rostest checkers (scripts/check_*.py, which put this folder on sys.path)."""
import csv
import os
import shutil
import signal
import socket
import subprocess
import time
import xmlrpc.client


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


def start_master(port, env, timeout=30):
    """A ROS master on 127.0.0.1:port in a process group of its own (end it with stop()), once it
    accepts connections; raises AssertionError if it does not within `timeout` s."""
    p = subprocess.Popen(["rosmaster", "--core", "-p", str(port)], env=env, stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.time() + timeout
    while True:
        with socket.socket() as s:
            if s.connect_ex(("127.0.0.1", port)) == 0:
                return p
        if p.poll() is not None or time.time() > deadline:
            stop(p)
            raise AssertionError("the test's ROS master did not start on port %d" % port)
        time.sleep(0.1)


def run_ros_mission(out_dir, scene, seed, num_robots=2, motion_mode="fly", timeout=300, extra_args=()):
    """Runs main_job.launch (simulator, relay, per-robot nodelets, mission monitor) with its own
    master; returns the rows of metrics.csv. Raises AssertionError if the mission did not end.
    The launch runs in a process group of its own, ended whatever happens (nothing outlives it)."""
    port = free_port()
    os.makedirs(out_dir, exist_ok=True)
    log_path = os.path.join(out_dir, "launch.log")
    with open(log_path, "w") as log:
        p = subprocess.Popen(["roslaunch", "-p", str(port), "mapnbv_ros", "main_job.launch", "scene:=" + scene,
                              "results_dir:=" + out_dir, "seed:=%d" % seed, "num_robots:=%d" % num_robots,
                              "motion_mode:=" + motion_mode] + list(extra_args),
                             env=ros_env(os.environ, port), stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        try:
            p.wait(timeout)
        except subprocess.TimeoutExpired:
            pass
        finally:
            stop(p)
    if not os.path.exists(os.path.join(out_dir, "summary.md")):
        with open(log_path) as f:
            raise AssertionError("mission did not finish:\n" + f.read()[-3000:])
    with open(os.path.join(out_dir, "metrics.csv")) as f:
        return list(csv.DictReader(f))


REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", ".."))


def ip(*args):
    subprocess.run(["ip"] + list(args), check=True, capture_output=True, text=True)


class TestNetwork:
    """A test network: a bridge with the base station's address (10.213.N.1) and one network
    namespace per robot (10.213.N.10 + i) on a veth into it. Needs root; raises AssertionError
    naming what failed otherwise. close() removes all of it."""

    def __init__(self, num_robots):
        tag = os.getpid() % 100000
        self.subnet = "10.213.%d" % (20 + os.getpid() % 200)
        self.bridge = "mnbv%dbr" % tag
        self.base_ip = self.subnet + ".1"
        self.robots = []  # (namespace, ip)
        try:
            ip("link", "add", self.bridge, "type", "bridge")
            ip("addr", "add", self.base_ip + "/24", "dev", self.bridge)
            ip("link", "set", self.bridge, "up")
            for i in range(num_robots):
                ns, a, b = "mnbv%d_r%d" % (tag, i), "mnbv%dr%da" % (tag, i), "mnbv%dr%db" % (tag, i)
                addr = "%s.%d" % (self.subnet, 10 + i)
                ip("netns", "add", ns)
                self.robots.append((ns, addr))
                ip("link", "add", a, "type", "veth", "peer", "name", b)
                ip("link", "set", a, "master", self.bridge, "up")
                ip("link", "set", b, "netns", ns)
                ip("-n", ns, "addr", "add", addr + "/24", "dev", b)
                ip("-n", ns, "link", "set", b, "up")
                ip("-n", ns, "link", "set", "lo", "up")
        except (subprocess.CalledProcessError, FileNotFoundError) as e:
            self.close()
            raise AssertionError("cannot build the test network (this test needs root and iproute2 for ip netns "
                                 "and veth): %s %s" % (e, getattr(e, "stderr", "") or "")) from None

    def kill(self, robot):
        """Kills every process in the robot's namespace (the robot host dies); their pids."""
        ns = self.robots[robot][0]
        pids = [int(p) for p in subprocess.run(["ip", "netns", "pids", ns], capture_output=True, text=True).stdout.split()]
        for p in pids:
            try:
                os.kill(p, signal.SIGKILL)
            except ProcessLookupError:
                pass
        return pids

    def start_base_station(self, port, out_dir, scene, num_robots, seed=3, extra_args=()):
        """The ROS master, simulator, relay and mission monitor on the bridge's address
        (main_job.launch robots:=false; results in out_dir/results, output in
        out_dir/base_station.log), in a process group of its own. Returns (process, master URI)
        once the launch file's parameters are up; AssertionError if they do not come."""
        master = "http://%s:%d" % (self.base_ip, port)
        log = open(os.path.join(out_dir, "base_station.log"), "a")
        p = subprocess.Popen(["roslaunch", "-p", str(port), "mapnbv_ros", "main_job.launch", "robots:=false",
                              "num_robots:=%d" % num_robots, "scene:=" + scene, "seed:=%d" % seed,
                              "results_dir:=" + os.path.join(out_dir, "results")] + list(extra_args),
                             env=dict(os.environ, ROS_MASTER_URI=master, ROS_IP=self.base_ip),
                             stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        if not wait_for_param(master, "/use_sim_time", 60):
            stop(p)
            raise AssertionError("the base station did not come up on %s" % master)
        return p, master

    def start_robot(self, robot, master, out_dir, *launch_args):
        """Robot `robot`'s nodes in its namespace, started by launch_scripts/robot_host.sh as on a
        robot's own computer (output appended to out_dir/robot_<i>.log)."""
        ns, addr = self.robots[robot]
        log = open(os.path.join(out_dir, "robot_%d.log" % robot), "a")
        return subprocess.Popen(["ip", "netns", "exec", ns, "env", "ROS_MASTER_URI=" + master, "ROS_IP=" + addr,
                                 "bash", os.path.join(REPO, "launch_scripts", "robot_host.sh"), str(robot)]
                                + list(launch_args),
                                stdout=log, stderr=subprocess.STDOUT, start_new_session=True)

    def close(self):
        for ns, _ in self.robots:
            subprocess.run(["ip", "netns", "del", ns], capture_output=True)
        subprocess.run(["ip", "link", "del", self.bridge], capture_output=True)  # takes the veths along


def stop(p, timeout=15):
    """Ends p's process group (p started with start_new_session): SIGINT, then SIGTERM, then
    SIGKILL, `timeout` s each; then kills what is left of the group once its leader is gone
    (a roslaunch that died leaves its master and nodes in the group)."""
    if p is None:
        return
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGKILL):
        if p.poll() is not None:
            break
        try:
            os.killpg(p.pid, sig)
        except ProcessLookupError:
            break
        try:
            p.wait(timeout)
            break
        except subprocess.TimeoutExpired:
            continue
    try:
        os.killpg(p.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass


def remove_test_output(out_dir):
    """Removes a test's output folder, unless MAPNBV_KEEP_TEST_OUTPUT is set (then says where)."""
    if os.environ.get("MAPNBV_KEEP_TEST_OUTPUT"):
        print("test output kept in %s" % out_dir)
    else:
        shutil.rmtree(out_dir, ignore_errors=True)


def wait_for_param(master, name, timeout):
    """True once the ROS master at `master` has parameter `name` (e.g. a launch file is up)."""
    api = xmlrpc.client.ServerProxy(master)
    deadline = time.time() + timeout
    while time.time() < deadline:
        try:
            if api.hasParam("/test", name)[2]:
                return True
        except OSError:
            pass
        time.sleep(0.3)
    return False


def wait_until_all_stopped(statuses, lock, timeout, status_of=lambda entry: entry):
    """Waits until every robot's newest planner status (statuses: robot -> list of entries,
    status_of(entry) -> PlannerStatus) is "stopped", or timeout seconds; True if they all are."""
    deadline = time.time() + timeout
    while True:
        with lock:
            if all(s and status_of(s[-1]).status == "stopped" for s in statuses.values()):
                return True
        if time.time() >= deadline:
            return False
        time.sleep(0.2)
