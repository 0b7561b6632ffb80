// Depth segmentation nodelet (per robot): depth + label (optional) + camera_info + tf ->
// mapnbv_msgs/Observation (object-only cloud, scene cloud, free rays) in the world frame.
//
// Subscribes camera/depth/image_raw, camera/depth/camera_info, camera/label/image_raw (if
// ~use_labels). Publishes observation, segmented_cloud (PointCloud2, for rviz). With ~state_dir
// the capture sequence number survives a restart (robot_state_store.h), so observations taken
// after it are not mistaken for ones already fused.
#include <mapnbv_msgs/Observation.h>
#include <message_filters/subscriber.h>
#include <message_filters/sync_policies/exact_time.h>
#include <message_filters/synchronizer.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <tf2_ros/buffer.h>

#include <boost/bind/bind.hpp>
#include <deque>
#include <memory>
#include <mutex>

#include "mapnbv/sensing/depth_segmentation.h"
#include "mapnbv_ros/conversions.h"
#include "mapnbv_ros/robot_state_store.h"
#include "mapnbv_ros/ros_params.h"
#include "mapnbv_ros/tf_listener.h"

namespace mapnbv_ros {

class DepthSegmentationNodelet : public nodelet::Nodelet {
  using Image = sensor_msgs::Image;
  using Info = sensor_msgs::CameraInfo;
  using SyncLabels = message_filters::sync_policies::ExactTime<Image, Image, Info>;
  using SyncNoLabels = message_filters::sync_policies::ExactTime<Image, Info>;

  struct Frame {
    sensor_msgs::ImageConstPtr depth, labels;
    sensor_msgs::CameraInfoConstPtr info;
    ros::WallTime received;
  };

  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try {
      mapnbv::ConfigReader params = paramReader(pnh);
      params.require("robot_id", &robot_id_);
      params.get("world_frame", &world_frame_);
      params.get("mask_is_target", &mask_is_target_);
      params.get("tf_timeout", &tf_timeout_);
      params.get("tf_cache_time", &tf_cache_time_);
      params.get("state_dir", &state_dir_);
      config_ = mapnbv::SegmentationConfig::fromConfig(params);  // rejects unknown keys
      params.checkNonNegative("robot_id", robot_id_);
      params.checkPositive("tf_timeout", tf_timeout_);
      params.checkPositive("tf_cache_time", tf_cache_time_);
    } catch (const mapnbv::InputError& e) {
      NODELET_FATAL("depth segmentation: %s", e.what());
      throw;
    }
    if (!state_dir_.empty()) {
      try {
        store_ = std::make_unique<RobotStateStore>(state_dir_ + "/robot_" + std::to_string(robot_id_));
        const std::string saved = store_->loadText("capture_sequence");
        if (!saved.empty()) {
          try {
            sequence_ = std::stoull(saved);
          } catch (const std::exception&) {
            throw mapnbv::InputError(store_->dir() + "/capture_sequence", "expected the next capture number, got '" + saved + "'");
          }
          NODELET_INFO("depth segmentation for robot %d: resumed at capture %lu", robot_id_, static_cast<unsigned long>(sequence_));
        }
      } catch (const mapnbv::InputError& e) {
        NODELET_FATAL("depth segmentation: %s", e.what());
        throw;
      }
    }
    // A frame can reach this callback after simulated time has run on by more than tf2's default
    // 10 s (robots flying while this manager's threads are busy): its pose must still be held.
    tf_buffer_ = std::make_unique<tf2_ros::Buffer>(ros::Duration(tf_cache_time_));
    tf_listener_ = std::make_unique<TfListener>(*tf_buffer_, nh);  // keeps up with the simulator's steps
    observation_pub_ = nh.advertise<mapnbv_msgs::Observation>("observation", 10, true);
    cloud_pub_ = nh.advertise<sensor_msgs::PointCloud2>("segmented_cloud", 2);
    depth_sub_.subscribe(nh, "camera/depth/image_raw", 5);
    info_sub_.subscribe(nh, "camera/depth/camera_info", 5);
    if (config_.use_labels) {
      label_sub_.subscribe(nh, "camera/label/image_raw", 5);
      sync_labels_ = std::make_unique<message_filters::Synchronizer<SyncLabels>>(SyncLabels(10), depth_sub_, label_sub_, info_sub_);
      sync_labels_->registerCallback(boost::bind(&DepthSegmentationNodelet::onFrame, this, boost::placeholders::_1, boost::placeholders::_2, boost::placeholders::_3));
    } else {
      sync_no_labels_ = std::make_unique<message_filters::Synchronizer<SyncNoLabels>>(SyncNoLabels(10), depth_sub_, info_sub_);
      sync_no_labels_->registerCallback(boost::bind(&DepthSegmentationNodelet::onFrameNoLabels, this,
                                                    boost::placeholders::_1, boost::placeholders::_2));
    }
    // tf for a frame may arrive after its images: retry pending frames until tf_timeout (wall).
    retry_timer_ = nh.createWallTimer(ros::WallDuration(0.01), [this](const ros::WallTimerEvent&) { processPending(); });
    NODELET_INFO("depth segmentation for robot %d: %s, world frame '%s'", robot_id_,
                 config_.use_labels ? "label image" : "range/box filter", world_frame_.c_str());
  }

  void onFrame(const sensor_msgs::ImageConstPtr& depth, const sensor_msgs::ImageConstPtr& labels,
               const sensor_msgs::CameraInfoConstPtr& info) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.push_back({depth, labels, info, ros::WallTime::now()});
    processPendingLocked();
  }

  void onFrameNoLabels(const sensor_msgs::ImageConstPtr& depth, const sensor_msgs::CameraInfoConstPtr& info) {
    onFrame(depth, nullptr, info);
  }

  void processPending() {
    std::lock_guard<std::mutex> lock(mutex_);
    processPendingLocked();
  }

  void processPendingLocked() {
    while (!pending_.empty()) {
      Frame& f = pending_.front();
      geometry_msgs::TransformStamped T;
      try {
        T = tf_buffer_->lookupTransform(world_frame_, f.depth->header.frame_id, f.depth->header.stamp);
      } catch (const tf2::TransformException& e) {
        if ((ros::WallTime::now() - f.received).toSec() < tf_timeout_) return;  // wait for tf
        NODELET_ERROR("depth segmentation: no transform %s -> %s at %.3f after %.1f s (%s); frame dropped",
                      world_frame_.c_str(), f.depth->header.frame_id.c_str(), f.depth->header.stamp.toSec(),
                      tf_timeout_, e.what());
        pending_.pop_front();
        continue;
      }
      segment(f, T);
      pending_.pop_front();
    }
  }

  void segment(const Frame& f, const geometry_msgs::TransformStamped& T) {
    try {
      const mapnbv::CameraModel cam = fromCameraInfo(*f.info, config_.min_range, config_.max_range);
      const mapnbv::DepthImage depth = depthFromImage(*f.depth);
      mapnbv::LabelImage labels;
      if (config_.use_labels) labels = labelsFromImage(*f.labels, mask_is_target_);
      const mapnbv::Transform T_world_camera = fromTransform(T.transform, "tf " + world_frame_ + " -> " + f.depth->header.frame_id);
      const mapnbv::SegmentedFrame s =
          mapnbv::segmentDepth(cam, depth, config_.use_labels ? &labels : nullptr, T_world_camera, config_);
      mapnbv_msgs::Observation obs;
      obs.header.frame_id = world_frame_;
      obs.header.stamp = f.depth->header.stamp;
      obs.robot_id = robot_id_;
      obs.sequence = sequence_++;
      obs.sensor_origin.x = s.sensor_origin.x();
      obs.sensor_origin.y = s.sensor_origin.y();
      obs.sensor_origin.z = s.sensor_origin.z();
      obs.object_cloud = toPointCloud2(s.object_points, world_frame_, obs.header.stamp);
      obs.scene_cloud = toPointCloud2(s.scene_points, world_frame_, obs.header.stamp);
      obs.free_ray_ends = toPointCloud2(s.free_rays_end, world_frame_, obs.header.stamp);
      if (cloud_pub_.getNumSubscribers() > 0) cloud_pub_.publish(obs.object_cloud);
      if (store_) {
        try {
          store_->saveText("capture_sequence", std::to_string(sequence_));
        } catch (const mapnbv::InputError& e) {
          NODELET_ERROR_THROTTLE(10.0, "depth segmentation: %s", e.what());
        }
      }
      observation_pub_.publish(obs);
      NODELET_DEBUG("robot %d observation %lu: %zu object points, %d invalid pixels", robot_id_,
                    static_cast<unsigned long>(obs.sequence), s.object_points.size(), s.dropped_invalid);
    } catch (const mapnbv::InputError& e) {
      NODELET_ERROR("depth segmentation: rejected frame at %.3f: %s", f.depth->header.stamp.toSec(), e.what());
    }
  }

  int robot_id_ = 0;
  std::string world_frame_ = "world";
  bool mask_is_target_ = false;
  double tf_timeout_ = 2.0;
  double tf_cache_time_ = 120.0;  // s of stamps (simulated time in simulation) the tf buffer holds
  mapnbv::SegmentationConfig config_;
  std::uint64_t sequence_ = 0;
  std::string state_dir_;
  std::unique_ptr<RobotStateStore> store_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<TfListener> tf_listener_;
  ros::Publisher observation_pub_, cloud_pub_;
  message_filters::Subscriber<Image> depth_sub_, label_sub_;
  message_filters::Subscriber<Info> info_sub_;
  std::unique_ptr<message_filters::Synchronizer<SyncLabels>> sync_labels_;
  std::unique_ptr<message_filters::Synchronizer<SyncNoLabels>> sync_no_labels_;
  ros::WallTimer retry_timer_;
  std::mutex mutex_;
  std::deque<Frame> pending_;
};

}  // namespace mapnbv_ros

PLUGINLIB_EXPORT_CLASS(mapnbv_ros::DepthSegmentationNodelet, nodelet::Nodelet)
