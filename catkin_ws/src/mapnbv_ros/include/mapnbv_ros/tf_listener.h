// tf listener that keeps up with the simulator. tf2_ros::TransformListener subscribes /tf with
// a queue of 100 messages; the simulator publishes one per time step and runs many steps per
// wall millisecond while a robot flies, so a listener thread that the machine keeps busy for a
// moment loses transforms. A capture whose own stamp was lost is then placed by interpolating
// between an en-route pose and the goal: its points shift, and the mission changes with machine
// load (same_seed_twice found it). This listener queues `queue_size` messages per topic and
// spins them on a thread of its own, as tf2_ros does.
#pragma once

#include <ros/ros.h>
#include <tf2/buffer_core.h>
#include <tf2_msgs/TFMessage.h>

#include "mapnbv_ros/callback_thread.h"

namespace mapnbv_ros {

class TfListener {
 public:
  static constexpr std::uint32_t kDefaultQueueSize = 20000;

  // spin_thread false: callbacks run only in spinOnce() (tests hold them back to fill the queue).
  TfListener(tf2::BufferCore& buffer, const ros::NodeHandle& nh, std::uint32_t queue_size = kDefaultQueueSize,
             bool spin_thread = true);
  ~TfListener();
  TfListener(const TfListener&) = delete;
  TfListener& operator=(const TfListener&) = delete;

  // Hands every queued message to the buffer (spin_thread false), waiting up to `timeout` for one.
  void spinOnce(ros::WallDuration timeout = ros::WallDuration(0.0));

 private:
  void onMessage(const ros::MessageEvent<const tf2_msgs::TFMessage>& event, bool is_static);

  tf2::BufferCore& buffer_;
  CallbackThread callbacks_;  // before the subscribers: they go first
  ros::Subscriber tf_sub_, static_sub_;
};

}  // namespace mapnbv_ros
