#pragma once
// Conversions between ROS messages and the core's types. Every decoder validates its input and
// throws mapnbv::InputError naming the message and what was expected (field layout, sizes,
// encodings, finiteness), so a nodelet can log it and keep running.
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>

#include <string>

#include "mapnbv/common/types.h"
#include "mapnbv/sensing/camera_model.h"
#include "mapnbv/sensing/image.h"

namespace mapnbv_ros {

sensor_msgs::PointCloud2 toPointCloud2(const mapnbv::PointCloud& points, const std::string& frame, const ros::Time& stamp);
// Reads x, y, z float32 fields of any PointCloud2 layout; drops non-finite points.
mapnbv::PointCloud fromPointCloud2(const sensor_msgs::PointCloud2& msg, const std::string& name);

geometry_msgs::Pose toPose(const mapnbv::Transform& t);
geometry_msgs::Transform toTransform(const mapnbv::Transform& t);
// Throws on non-finite values or a non-unit quaternion.
mapnbv::Transform fromPose(const geometry_msgs::Pose& p, const std::string& name);
mapnbv::Transform fromTransform(const geometry_msgs::Transform& t, const std::string& name);

sensor_msgs::CameraInfo toCameraInfo(const mapnbv::CameraModel& cam, const std::string& frame, const ros::Time& stamp);
mapnbv::CameraModel fromCameraInfo(const sensor_msgs::CameraInfo& msg, double min_range, double max_range);

sensor_msgs::Image toImage(const mapnbv::DepthImage& depth, const std::string& frame, const ros::Time& stamp);
sensor_msgs::Image toImage(const mapnbv::LabelImage& labels, const std::string& frame, const ros::Time& stamp);
// 32FC1 metres or 16UC1 millimetres (0 = no data, as depth cameras publish it).
mapnbv::DepthImage depthFromImage(const sensor_msgs::Image& msg);
// mono8 / 8UC1 labels (or any 8-bit mask: non-zero = target when `mask_is_target`).
mapnbv::LabelImage labelsFromImage(const sensor_msgs::Image& msg, bool mask_is_target);

}  // namespace mapnbv_ros
