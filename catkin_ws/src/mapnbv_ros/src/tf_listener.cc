#include "mapnbv_ros/tf_listener.h"

#include <tf2/exceptions.h>

namespace mapnbv_ros {

TfListener::TfListener(tf2::BufferCore& buffer, const ros::NodeHandle& nh, std::uint32_t queue_size, bool spin_thread)
    : buffer_(buffer), callbacks_(nh, spin_thread) {
  ros::NodeHandle& n = callbacks_.nodeHandle();
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  // Absolute names, as tf2_ros uses (a launch file may still remap them).
  tf_sub_ = n.subscribe<tf2_msgs::TFMessage>(
      "/tf", queue_size, [this](const ros::MessageEvent<const tf2_msgs::TFMessage>& e) { onMessage(e, false); },
      ros::VoidConstPtr(), hints);
  static_sub_ = n.subscribe<tf2_msgs::TFMessage>(
      "/tf_static", queue_size, [this](const ros::MessageEvent<const tf2_msgs::TFMessage>& e) { onMessage(e, true); },
      ros::VoidConstPtr(), hints);
}

TfListener::~TfListener() {
  callbacks_.stop();
  tf_sub_.shutdown();
  static_sub_.shutdown();
}

void TfListener::spinOnce(ros::WallDuration timeout) { callbacks_.spinOnce(timeout); }

void TfListener::onMessage(const ros::MessageEvent<const tf2_msgs::TFMessage>& event, bool is_static) {
  const std::string& authority = event.getPublisherName();
  for (const auto& t : event.getMessage()->transforms) {
    try {
      buffer_.setTransform(t, authority, is_static);
    } catch (const tf2::TransformException& e) {
      ROS_ERROR_THROTTLE(10.0, "tf listener: transform %s -> %s from %s rejected: %s", t.header.frame_id.c_str(),
                         t.child_frame_id.c_str(), authority.c_str(), e.what());
    }
  }
}

}  // namespace mapnbv_ros
