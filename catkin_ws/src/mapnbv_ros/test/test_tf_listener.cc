// The segmentation's tf listener keeps every transform of a burst far larger than tf2_ros's
// queue of 100 (the simulator publishes one per time step, many per wall millisecond): a capture
// is placed with the transform of its own stamp, never one interpolated across lost stamps.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include "mapnbv_ros/tf_listener.h"

namespace {

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child, ros::Time stamp, double x) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = parent;
  t.header.stamp = stamp;
  t.child_frame_id = child;
  t.transform.translation.x = x;
  t.transform.rotation.w = 1.0;
  return t;
}

// Waits (wall clock, generous: only a broken setup takes long) until `pub` has a subscriber.
bool connected(const ros::Publisher& pub) {
  for (int k = 0; k < 600 && pub.getNumSubscribers() == 0; ++k) ros::WallDuration(0.1).sleep();
  return pub.getNumSubscribers() > 0;
}

}  // namespace

TEST(TfListener, KeepsEveryTransformOfABurstBeyondTf2RosQueue) {
  ros::NodeHandle nh;
  tf2::BufferCore buffer(ros::Duration(100.0));
  // Callbacks held back: the whole burst waits in the listener's queue before any is handled,
  // as when the machine keeps the listener's thread from running.
  mapnbv_ros::TfListener listener(buffer, nh, mapnbv_ros::TfListener::kDefaultQueueSize, /*spin_thread=*/false);
  ros::Publisher tf_pub = nh.advertise<tf2_msgs::TFMessage>("/tf", 10000);
  ros::Publisher static_pub = nh.advertise<tf2_msgs::TFMessage>("/tf_static", 10, true);
  ASSERT_TRUE(connected(tf_pub) && connected(static_pub)) << "the listener never subscribed /tf and /tf_static";
  tf2_msgs::TFMessage camera;
  camera.transforms.push_back(transform("base", "camera", ros::Time(0), 0.5));
  static_pub.publish(camera);
  const int n = 3000;
  const ros::Time t0(1000.0);
  auto stampOf = [&](int i) { return t0 + ros::Duration(0.001 * i); };
  auto xOf = [](int i) { return static_cast<double>((i * 7) % 11); };  // not linear: interpolation shows
  for (int i = 0; i < n; ++i) {
    tf2_msgs::TFMessage m;
    m.transforms.push_back(transform("world", "base", stampOf(i), xOf(i)));
    tf_pub.publish(m);
  }
  // Now handle them (same process: delivered into the queue at publish; waited for anyway).
  std::string error;
  for (int k = 0; k < 600 && !buffer.canTransform("world", "camera", stampOf(n - 1), &error); ++k)
    listener.spinOnce(ros::WallDuration(0.1));
  ASSERT_TRUE(buffer.canTransform("world", "camera", stampOf(n - 1), &error)) << error;
  int wrong = 0, first_wrong = -1;
  for (int i = 0; i < n; ++i) {
    double x = -1.0;
    try {
      x = buffer.lookupTransform("world", "camera", stampOf(i)).transform.translation.x;
    } catch (const tf2::TransformException&) {
    }
    if (x != xOf(i) + 0.5) {
      if (wrong++ == 0) first_wrong = i;
    }
  }
  EXPECT_EQ(wrong, 0) << "transforms lost from the burst; the first at index " << first_wrong;
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_tf_listener");
  ros::AsyncSpinner spinner(1);  // the publishers' connections
  spinner.start();
  return RUN_ALL_TESTS();
}
