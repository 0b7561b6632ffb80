#!/usr/bin/python3
"""rostest checker: publishes a partial cloud as /robot_0/fused_cloud and asserts that
/robot_0/predicted_cloud holds the partial cloud plus points the network added, is closer to the
ground truth (symmetric CD-l2) than the partial cloud, and lies in the same world frame."""
import sys
import threading
import time
import unittest

import numpy as np
import rospy
from sensor_msgs import point_cloud2
from sensor_msgs.msg import PointCloud2
from std_msgs.msg import Header

SCALE = 20.0
OFFSET = np.array([100.0, -50.0, 10.0], dtype=np.float32)


def cd_l2(gt, cloud):
    d = ((gt[:, None, :] - cloud[None, :, :]) ** 2).sum(-1).min(1)
    return float(d.mean())


class PredictionCheck(unittest.TestCase):
    def test_prediction_lowers_cd(self):
        rospy.init_node("check_prediction", anonymous=True)
        partial = np.load(rospy.get_param("/partial_file")) * SCALE + OFFSET
        gt = np.load(rospy.get_param("/ground_truth_file")) * SCALE + OFFSET
        got = {}
        done = threading.Event()

        def on_pred(msg):
            got["cloud"] = np.array(list(point_cloud2.read_points(msg, ("x", "y", "z"), skip_nans=True)), dtype=np.float32)
            got["stamp"] = msg.header.stamp
            done.set()

        sub = rospy.Subscriber("/robot_0/predicted_cloud", PointCloud2, on_pred)
        pub = rospy.Publisher("/robot_0/fused_cloud", PointCloud2, queue_size=1, latch=True)
        header = Header(frame_id="world", stamp=rospy.Time(123, 456))
        deadline = time.time() + 60
        while not done.is_set() and time.time() < deadline:
            pub.publish(point_cloud2.create_cloud_xyz32(header, partial.tolist()))
            done.wait(2.0)
        self.assertTrue(done.is_set(), "no predicted_cloud within 60 s")
        pred = got["cloud"]
        self.assertEqual(got["stamp"], header.stamp, "prediction must carry the fused cloud's stamp")
        # The prediction is the observation plus the network's points where nothing was
        # observed (after the prediction filter): every observed point is in it, and it adds
        # some, but no more than the network's output size.
        kept = ((partial[:, None, :] - pred[None, :, :]) ** 2).sum(-1).min(1)
        self.assertLess(float(kept.max()), 1e-6, "observed points missing from the prediction")
        added = len(pred) - len(partial)
        self.assertGreater(added, 0, "the network added nothing")
        self.assertLessEqual(added, rospy.get_param("/network_output_points"))
        # Closer to the object in both directions (completeness gained outweighs the error of
        # the added points): the symmetric CD-l2 goes down.
        before = cd_l2(gt, partial) + cd_l2(partial, gt)
        after = cd_l2(gt, pred) + cd_l2(pred, gt)
        print("CD-l2 symmetric: partial %.4f m^2, prediction %.4f m^2 (%d points added)" % (before, after, added))
        self.assertLess(after, before)
        # Same world frame (a frame error would put it ~100 m away): the centre is near the object.
        self.assertLess(np.linalg.norm(pred.mean(0) - gt.mean(0)), 0.5 * SCALE)


if __name__ == "__main__":
    import rostest
    rostest.rosrun("mapnbv_integration_tests", "check_prediction", PredictionCheck, sys.argv)
