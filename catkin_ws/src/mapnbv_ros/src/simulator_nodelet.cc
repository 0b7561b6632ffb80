// Simulator as a nodelet (see simulator_ros.h for the topic API).
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "mapnbv_ros/simulator_ros.h"

namespace mapnbv_ros {

class SimulatorNodelet : public nodelet::Nodelet {
  void onInit() override {
    try {
      sim_ = std::make_unique<SimulatorRos>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("simulator: %s", e.what());
      throw;
    }
    sim_->start();
  }
  std::unique_ptr<SimulatorRos> sim_;
};

}  // namespace mapnbv_ros

PLUGINLIB_EXPORT_CLASS(mapnbv_ros::SimulatorNodelet, nodelet::Nodelet)
