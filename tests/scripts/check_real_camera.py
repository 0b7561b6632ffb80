#!/usr/bin/python3
"""rostest checker and fake robot for real_camera_interface.test: a flight stack that flies the
paths it gets on /fake_flight/path at 6 m/s and publishes nav_msgs/Odometry, and a depth camera
that streams 16UC1 millimetre images of a 4 x 4 x 3 m box (ray casting here) with camera_info
at 15 Hz, its optical frame static on robot_0/base_link. Checks what a flight stack and a
camera driver see of MAP-NBV: goals arrive, arrivals are captured, observations lie on the box,
the mission ends; NaN odometry and goals in another frame are ignored. With /fake_camera_mask the
camera also streams a mono8 object mask (the box above 1 m), which the interface forwards with
each depth frame: the observations then hold only masked points."""
import math
import sys
import threading
import time
import unittest

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import PoseStamped, TransformStamped
from mapnbv_msgs.msg import Observation, PlannerStatus, RobotState
from nav_msgs.msg import Odometry, Path
from sensor_msgs import point_cloud2
from sensor_msgs.msg import CameraInfo, Image

BOX_MIN = np.array([-2.0, -2.0, 0.0])
BOX_MAX = np.array([2.0, 2.0, 3.0])
W, H, F = 96, 72, 48.0  # 90 degrees horizontal field of view
SPEED = 6.0
MASK_ABOVE = 1.0  # the mask marks only the box above this height (so its use shows)


def yaw_of(q):
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


def render(position, yaw):
    """z-depth (m, 0 = no return) of the box seen from a level camera looking along yaw."""
    u, v = np.meshgrid(np.arange(W) + 0.5, np.arange(H) + 0.5)
    x_cam, y_cam = (u - W / 2) / F, (v - H / 2) / F  # optical: x right, y down, z forward
    fwd = np.array([math.cos(yaw), math.sin(yaw), 0.0])
    left = np.array([-math.sin(yaw), math.cos(yaw), 0.0])
    up = np.array([0.0, 0.0, 1.0])
    dirs = fwd[None, None, :] - x_cam[..., None] * left + -y_cam[..., None] * up  # z_cam = 1
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (BOX_MIN - position) / dirs
        t2 = (BOX_MAX - position) / dirs
    tmin = np.nanmax(np.minimum(t1, t2), axis=-1)
    tmax = np.nanmin(np.maximum(t1, t2), axis=-1)
    hit = (tmax >= tmin) & (tmin > 0.2)
    depth = np.where(hit, tmin, 0.0)  # t along a ray with z_cam = 1 is the z-depth
    world_z = position[2] + depth * dirs[..., 2]
    return depth, world_z


def on_box_surface(points, tol):
    inside = np.all((points >= BOX_MIN - tol) & (points <= BOX_MAX + tol), axis=1)
    d = np.minimum(np.abs(points - BOX_MIN), np.abs(points - BOX_MAX)).min(axis=1)
    return inside & (d <= tol)


class FakeRobot:
    def __init__(self):
        self.lock = threading.Lock()
        # Off the box's diagonal, so the first view sees two faces: a single face seen head-on has
        # no depth, and a completion network may then take the box for a wall and send the robot
        # behind it, into the box (a limit of prediction, not of this interface).
        self.pos = np.array([7.0, 5.0, 1.5])
        self.yaw = math.atan2(-5.0, -7.0)
        self.path = []
        self.odom = rospy.Publisher("/fake_flight/odometry", Odometry, queue_size=10)
        self.depth = rospy.Publisher("/fake_camera/depth/image_rect_raw", Image, queue_size=2)
        self.info = rospy.Publisher("/fake_camera/depth/camera_info", CameraInfo, queue_size=2)
        self.with_mask = rospy.get_param("/fake_camera_mask", False)  # a mono8 object mask too
        self.mask = rospy.Publisher("/fake_camera/mask", Image, queue_size=2)
        self.paths = []
        rospy.Subscriber("/fake_flight/path", Path, self.on_path, queue_size=5)
        static = tf2_ros.StaticTransformBroadcaster()
        t = TransformStamped()
        t.header.frame_id = "robot_0/base_link"
        t.child_frame_id = "robot_0/camera_optical"
        # optical z = body x, optical x = -body y, optical y = -body z
        t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w = -0.5, 0.5, -0.5, 0.5
        static.sendTransform(t)
        self.static = static
        self.nan_odometry = False

    def on_path(self, msg):
        with self.lock:
            self.paths.append(msg)
            self.path = [(np.array([p.pose.position.x, p.pose.position.y, p.pose.position.z]), yaw_of(p.pose.orientation))
                         for p in msg.poses]

    def step(self, dt):
        with self.lock:
            budget = SPEED * dt
            while self.path and budget > 0:
                goal, yaw = self.path[0]
                d = goal - self.pos
                n = np.linalg.norm(d)
                if n <= budget:
                    self.pos, self.yaw = goal.copy(), yaw
                    budget -= n
                    self.path.pop(0)
                else:
                    self.pos = self.pos + d * (budget / n)
                    self.yaw = math.atan2(d[1], d[0])
                    budget = 0
            pos, yaw = self.pos.copy(), self.yaw
        o = Odometry()
        o.header.stamp = rospy.Time.now()
        o.header.frame_id = "world"
        o.child_frame_id = "robot_0/base_link"
        o.pose.pose.position.x, o.pose.pose.position.y, o.pose.pose.position.z = pos
        o.pose.pose.orientation.z, o.pose.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
        if self.nan_odometry:
            o.pose.pose.position.x = float("nan")
        self.odom.publish(o)
        return pos, yaw, o.header.stamp

    def capture(self, pos, yaw, stamp):
        z, world_z = render(pos, yaw)
        mm = np.round(z * 1000.0).astype("<u2")
        img = Image(height=H, width=W, encoding="16UC1", is_bigendian=0, step=W * 2, data=mm.tobytes())
        img.header.stamp = stamp
        img.header.frame_id = "robot_0/camera_optical"
        info = CameraInfo(height=H, width=W, distortion_model="plumb_bob", D=[0.0] * 5,
                          K=[F, 0, W / 2, 0, F, H / 2, 0, 0, 1], R=[1, 0, 0, 0, 1, 0, 0, 0, 1],
                          P=[F, 0, W / 2, 0, 0, F, H / 2, 0, 0, 0, 1, 0])
        info.header = img.header
        self.info.publish(info)
        if self.with_mask:
            mask = Image(height=H, width=W, encoding="mono8", is_bigendian=0, step=W,
                         data=np.where((z > 0) & (world_z > MASK_ABOVE), 255, 0).astype(np.uint8).tobytes())
            mask.header = img.header
            self.mask.publish(mask)
        self.depth.publish(img)


class RealCameraCheck(unittest.TestCase):
    def test_real_camera_interface(self):
        rospy.init_node("check_real_camera", anonymous=True)
        robot = FakeRobot()
        lock = threading.Lock()
        statuses, states, observations = [], [], []
        rospy.Subscriber("/robot_0/planner_status", PlannerStatus, lambda m: (lock.acquire(), statuses.append(m), lock.release()))
        rospy.Subscriber("/robot_0/state", RobotState, lambda m: (lock.acquire(), states.append(m), lock.release()))
        goals = []
        rospy.Subscriber("/fake_flight/goal", PoseStamped, lambda m: (lock.acquire(), goals.append(m), lock.release()))

        def on_obs(m):
            pts = np.array(list(point_cloud2.read_points(m.object_cloud, ("x", "y", "z"), skip_nans=True))).reshape(-1, 3)
            with lock:
                observations.append(pts)

        rospy.Subscriber("/robot_0/observation", Observation, on_obs)
        stop = threading.Event()

        def run():
            k = 0
            while not stop.is_set() and not rospy.is_shutdown():
                pos, yaw, stamp = robot.step(1.0 / 30)
                if k % 2 == 0:
                    robot.capture(pos, yaw, stamp)
                k += 1
                time.sleep(1.0 / 30)

        threading.Thread(target=run, daemon=True).start()
        deadline = time.time() + 180
        while time.time() < deadline:
            with lock:
                if statuses and statuses[-1].status == "stopped":
                    break
            time.sleep(0.2)
        # Hostile input: NaN odometry and a goal in a foreign frame are ignored.
        with lock:
            n_paths = len(robot.paths)
            last_pose = states[-1].pose if states else None
        robot.nan_odometry = True
        bad = rospy.Publisher("/robot_0/goal_path", Path, queue_size=1, latch=True)
        time.sleep(0.5)
        p = Path()
        p.header.frame_id = "map"
        ps = PoseStamped()
        ps.pose.orientation.w = 1.0
        p.poses.append(ps)
        bad.publish(p)
        time.sleep(1.5)
        stop.set()
        with lock:
            summary = [(s.round, s.status, s.gain) for s in statuses]
            self.assertTrue(statuses and statuses[-1].status == "stopped", "the mission did not end: %s" % summary)
            chosen = [s for s in statuses if s.status == "chosen"]
            self.assertGreaterEqual(len(chosen), 1, summary)
            self.assertGreaterEqual(n_paths, len(chosen), "goals did not reach the flight stack")
            self.assertGreaterEqual(len(goals), len(chosen))
            self.assertEqual(len(robot.paths), n_paths, "a goal in frame 'map' was forwarded")
            captures = states[-1].captures
            self.assertGreaterEqual(captures, 1 + len(chosen), "arrivals were not captured: %d captures" % captures)
            self.assertTrue(all(math.isfinite(s.pose.position.x) for s in states), "a NaN pose got into the state")
            self.assertAlmostEqual(states[-1].pose.position.x, last_pose.position.x, places=6)
            self.assertGreater(states[-1].distance_flown, 1.0)
            self.assertGreaterEqual(len(observations), 1 + len(chosen))
            print("object points per observation: %s" % [len(p) for p in observations])
            self.assertGreater(len(observations[0]), 50, "object points per observation: %s" % [len(p) for p in observations])
            for pts in observations:
                if robot.with_mask and len(pts) == 0:
                    continue  # a view that sees only the box below the mask
                self.assertGreater(len(pts), 50, "object points per observation: %s" % [len(p) for p in observations])
                on = on_box_surface(pts, 0.15)
                self.assertGreater(on.mean(), 0.95, "observation points are not on the box (%.0f%%): mm -> m or tf wrong"
                                   % (100 * on.mean()))
                if robot.with_mask:
                    self.assertGreater((pts[:, 2] > MASK_ABOVE - 0.15).mean(), 0.99, "points outside the mask were kept")
                else:
                    self.assertTrue(any((p[:, 2] < MASK_ABOVE - 0.3).any() for p in observations))
        print("%d rounds chosen, %d captures, %d observations, %.1f m flown" % (
            len(chosen), captures, len(observations), states[-1].distance_flown))


if __name__ == "__main__":
    import rostest
    rostest.rosrun("mapnbv_integration_tests", "check_real_camera", RealCameraCheck, sys.argv)
