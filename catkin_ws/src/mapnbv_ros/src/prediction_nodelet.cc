// Prediction nodelet (per robot): fused object cloud -> predicted complete object (paper
// Algorithm 1, line 6), through the core Predictor chosen by ~type (none | mirror | network | ...)
// and its ~filter (completion/prediction_filter.h: observed + predicted-missing; its voxel is
// ~voxel_size_ratio x ~object_size, as fusion's).
// Subscribes fused_cloud; publishes predicted_cloud (same stamp as the fused cloud it came from)
// and predicted_union (observation + prediction: the same cloud when the filter keeps the
// observation, as it does by default).
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <sensor_msgs/PointCloud2.h>

#include "mapnbv/completion/predictor.h"
#include "mapnbv_ros/conversions.h"
#include "mapnbv_ros/ros_params.h"

namespace mapnbv_ros {

class PredictionNodelet : public nodelet::Nodelet {
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    mapnbv::PredictorConfig config;
    try {
      mapnbv::ConfigReader params = paramReader(getPrivateNodeHandle());
      double object_size = 20.0, voxel_size_ratio = 0.01;
      params.get("object_size", &object_size);
      params.get("voxel_size_ratio", &voxel_size_ratio);
      params.checkPositive("object_size", object_size);
      params.checkPositive("voxel_size_ratio", voxel_size_ratio);
      config = mapnbv::PredictorConfig::fromConfig(params);
      config.filter.voxel_size = voxel_size_ratio * object_size;
      config.filter.object_size = object_size;
      params.rejectUnknownKeys();
    } catch (const mapnbv::InputError& e) {  // a configuration mistake: fix it before flying
      NODELET_FATAL("prediction: %s", e.what());
      throw;
    }
    try {
      predictor_ = mapnbv::Predictor::create(config);
      NODELET_INFO("prediction: type '%s'", config.type.c_str());
    } catch (const mapnbv::InputError& e) {
      // A missing, corrupt or wrong-shaped model: keep the robot useful without completion (the
      // planner then plans on the observation alone, as IO-IP does) and say so loudly.
      NODELET_ERROR("prediction: %s; predicting nothing (prediction = observation) until it is fixed", e.what());
      mapnbv::PredictorConfig none = config;
      none.type = "none";
      predictor_ = mapnbv::Predictor::create(none);
      degraded_ = true;
    }
    pub_ = nh.advertise<sensor_msgs::PointCloud2>("predicted_cloud", 2, true);
    union_pub_ = nh.advertise<sensor_msgs::PointCloud2>("predicted_union", 2, true);
    sub_ = nh.subscribe<sensor_msgs::PointCloud2>("fused_cloud", 2, [this](const sensor_msgs::PointCloud2::ConstPtr& m) {
      try {
        const mapnbv::PointCloud observed = fromPointCloud2(*m, "fused_cloud");
        if (observed.empty()) {
          NODELET_WARN_THROTTLE(5.0, "prediction: fused cloud is empty; nothing to predict yet");
          return;
        }
        mapnbv::PointCloud predicted = predictor_->predict(observed);
        if (degraded_) NODELET_WARN_THROTTLE(30.0, "prediction: no model loaded; publishing the observation as the prediction");
        pub_.publish(toPointCloud2(predicted, m->header.frame_id, m->header.stamp));
        if (union_pub_.getNumSubscribers() > 0) {  // observation + prediction, e.g. for rviz
          if (!predictor_->config().filter.enabled) predicted.insert(predicted.end(), observed.begin(), observed.end());
          union_pub_.publish(toPointCloud2(predicted, m->header.frame_id, m->header.stamp));
        }
      } catch (const mapnbv::InputError& e) {
        NODELET_ERROR("prediction: rejected input: %s", e.what());
      }
    });
  }
  std::unique_ptr<mapnbv::Predictor> predictor_;
  bool degraded_ = false;  // the configured predictor could not be created
  ros::Publisher pub_, union_pub_;
  ros::Subscriber sub_;
};

}  // namespace mapnbv_ros

PLUGINLIB_EXPORT_CLASS(mapnbv_ros::PredictionNodelet, nodelet::Nodelet)
