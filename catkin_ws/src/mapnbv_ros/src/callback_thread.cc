#include "mapnbv_ros/callback_thread.h"

namespace mapnbv_ros {

CallbackThread::CallbackThread(const ros::NodeHandle& nh, bool spin, double poll_s) : nh_(nh) {
  nh_.setCallbackQueue(&queue_);
  if (spin)
    thread_ = std::thread([this, poll_s] {
      while (running_ && nh_.ok()) queue_.callAvailable(ros::WallDuration(poll_s));
    });
}

CallbackThread::~CallbackThread() {
  stop();
  queue_.disable();
  queue_.clear();
}

void CallbackThread::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

}  // namespace mapnbv_ros
