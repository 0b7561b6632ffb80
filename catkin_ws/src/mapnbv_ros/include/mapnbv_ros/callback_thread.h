// A callback queue served by a thread of its own. A nodelet's callbacks share the manager's
// worker threads (one per core) with its sibling nodelets; while prediction or segmentation
// keeps them busy, what arrives on the shared queue waits. Presence beacons, claims, neighbour
// observations and tf must not: a beacon handled seconds late makes a neighbour in range look
// gone. Subscriptions and timers made on nodeHandle() run here instead.
#pragma once

#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <atomic>
#include <thread>

namespace mapnbv_ros {

class CallbackThread {
 public:
  // A copy of `nh` (same namespace and remappings) whose callbacks go to this queue. With
  // spin false nothing runs until spinOnce() (tests hold callbacks back with it).
  explicit CallbackThread(const ros::NodeHandle& nh, bool spin = true, double poll_s = 0.01);
  // Stops and joins the thread; shut down what was made on nodeHandle() before the queue goes.
  ~CallbackThread();
  CallbackThread(const CallbackThread&) = delete;
  CallbackThread& operator=(const CallbackThread&) = delete;

  ros::NodeHandle& nodeHandle() { return nh_; }
  // Runs what is queued, waiting up to `timeout` for a first callback (spin false).
  void spinOnce(ros::WallDuration timeout = ros::WallDuration(0.0)) { queue_.callAvailable(timeout); }
  // Stops the thread now (callbacks in flight finish); idempotent.
  void stop();

 private:
  ros::CallbackQueue queue_;
  ros::NodeHandle nh_;
  std::atomic<bool> running_{true};
  std::thread thread_;
};

}  // namespace mapnbv_ros
