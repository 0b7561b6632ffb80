#include "mapnbv_ros/conversions.h"

#include <sensor_msgs/image_encodings.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "mapnbv/common/errors.h"

namespace mapnbv_ros {

using mapnbv::InputError;

sensor_msgs::PointCloud2 toPointCloud2(const mapnbv::PointCloud& points, const std::string& frame, const ros::Time& stamp) {
  sensor_msgs::PointCloud2 msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  sensor_msgs::PointCloud2Modifier mod(msg);
  mod.setPointCloud2FieldsByString(1, "xyz");
  mod.resize(points.size());
  msg.height = 1;
  msg.width = static_cast<uint32_t>(points.size());
  msg.is_dense = true;
  sensor_msgs::PointCloud2Iterator<float> x(msg, "x"), y(msg, "y"), z(msg, "z");
  for (const auto& p : points) {
    *x = p.x();
    *y = p.y();
    *z = p.z();
    ++x, ++y, ++z;
  }
  return msg;
}

mapnbv::PointCloud fromPointCloud2(const sensor_msgs::PointCloud2& msg, const std::string& name) {
  std::int64_t offset[3] = {-1, -1, -1};  // 64-bit: offsets and sizes come from the sender
  const char* names[3] = {"x", "y", "z"};
  for (const auto& f : msg.fields)
    for (int k = 0; k < 3; ++k)
      if (f.name == names[k]) {
        if (f.datatype != sensor_msgs::PointField::FLOAT32 || f.count != 1)
          throw InputError(name, "field '" + f.name + "' must be a single FLOAT32");
        offset[k] = static_cast<std::int64_t>(f.offset);
      }
  if (static_cast<std::uint64_t>(msg.width) * msg.height == 0) return {};
  for (int k = 0; k < 3; ++k)
    if (offset[k] < 0) throw InputError(name, std::string("PointCloud2 has no '") + names[k] + "' field");
  if (msg.point_step < 12 || msg.is_bigendian)
    throw InputError(name, "expected little-endian points of at least 12 bytes, point_step=" + std::to_string(msg.point_step));
  for (int k = 0; k < 3; ++k)
    if (offset[k] + 4 > static_cast<std::int64_t>(msg.point_step)) throw InputError(name, "field offset beyond point_step");
  const uint64_t need_row = static_cast<uint64_t>(msg.width) * msg.point_step;
  if (msg.row_step < need_row) throw InputError(name, "row_step smaller than width * point_step");
  if (static_cast<uint64_t>(msg.row_step) * msg.height > msg.data.size())
    throw InputError(name, "data is truncated: " + std::to_string(msg.data.size()) + " bytes for " +
                               std::to_string(static_cast<std::uint64_t>(msg.width) * msg.height) + " points");
  mapnbv::PointCloud out;
  out.reserve(static_cast<size_t>(msg.width) * msg.height);
  for (uint32_t r = 0; r < msg.height; ++r)
    for (uint32_t c = 0; c < msg.width; ++c) {
      const uint8_t* p = msg.data.data() + static_cast<size_t>(r) * msg.row_step + static_cast<size_t>(c) * msg.point_step;
      float v[3];
      for (int k = 0; k < 3; ++k) std::memcpy(&v[k], p + offset[k], 4);
      if (std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])) out.emplace_back(v[0], v[1], v[2]);
    }
  return out;
}

geometry_msgs::Pose toPose(const mapnbv::Transform& t) {
  geometry_msgs::Pose p;
  p.position.x = t.translation().x();
  p.position.y = t.translation().y();
  p.position.z = t.translation().z();
  const Eigen::Quaterniond q(t.linear());
  p.orientation.w = q.w();
  p.orientation.x = q.x();
  p.orientation.y = q.y();
  p.orientation.z = q.z();
  return p;
}

geometry_msgs::Transform toTransform(const mapnbv::Transform& t) {
  const geometry_msgs::Pose p = toPose(t);
  geometry_msgs::Transform out;
  out.translation.x = p.position.x;
  out.translation.y = p.position.y;
  out.translation.z = p.position.z;
  out.rotation = p.orientation;
  return out;
}

static mapnbv::Transform makeTransform(double x, double y, double z, double qw, double qx, double qy, double qz,
                                       const std::string& name) {
  for (double v : {x, y, z, qw, qx, qy, qz})
    if (!std::isfinite(v)) throw InputError(name, "pose has NaN/inf values");
  const double n = std::sqrt(qw * qw + qx * qx + qy * qy + qz * qz);
  if (std::abs(n - 1.0) > 1e-3) throw InputError(name, "orientation quaternion is not unit length (norm " + std::to_string(n) + ")");
  mapnbv::Transform t = mapnbv::Transform::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = Eigen::Quaterniond(qw / n, qx / n, qy / n, qz / n).toRotationMatrix();
  return t;
}

mapnbv::Transform fromPose(const geometry_msgs::Pose& p, const std::string& name) {
  return makeTransform(p.position.x, p.position.y, p.position.z, p.orientation.w, p.orientation.x, p.orientation.y,
                       p.orientation.z, name);
}

mapnbv::Transform fromTransform(const geometry_msgs::Transform& t, const std::string& name) {
  return makeTransform(t.translation.x, t.translation.y, t.translation.z, t.rotation.w, t.rotation.x, t.rotation.y,
                       t.rotation.z, name);
}

sensor_msgs::CameraInfo toCameraInfo(const mapnbv::CameraModel& cam, const std::string& frame, const ros::Time& stamp) {
  sensor_msgs::CameraInfo ci;
  ci.header.frame_id = frame;
  ci.header.stamp = stamp;
  ci.width = cam.width();
  ci.height = cam.height();
  ci.distortion_model = "plumb_bob";
  ci.D = {0, 0, 0, 0, 0};
  ci.K = {cam.fx(), 0, cam.cx(), 0, cam.fy(), cam.cy(), 0, 0, 1};
  ci.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  ci.P = {cam.fx(), 0, cam.cx(), 0, 0, cam.fy(), cam.cy(), 0, 0, 0, 1, 0};
  return ci;
}

mapnbv::CameraModel fromCameraInfo(const sensor_msgs::CameraInfo& msg, double min_range, double max_range) {
  if (msg.width == 0 || msg.height == 0) throw InputError("camera_info", "width and height must be positive");
  const double fx = msg.K[0], fy = msg.K[4], cx = msg.K[2], cy = msg.K[5];
  if (!(fx > 0 && fy > 0) || !std::isfinite(fx + fy + cx + cy))
    throw InputError("camera_info", "K must hold positive finite focal lengths");
  return mapnbv::CameraModel(msg.width, msg.height, fx, fy, cx, cy, min_range, max_range);
}

namespace {
template <typename T>
sensor_msgs::Image packImage(const mapnbv::Image<T>& img, const std::string& encoding, const std::string& frame,
                             const ros::Time& stamp) {
  sensor_msgs::Image m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  m.width = img.width;
  m.height = img.height;
  m.encoding = encoding;
  m.is_bigendian = 0;
  m.step = img.width * sizeof(T);
  m.data.resize(img.data.size() * sizeof(T));
  std::memcpy(m.data.data(), img.data.data(), m.data.size());
  return m;
}

void checkLayout(const sensor_msgs::Image& msg, size_t bytes_per_pixel, const std::string& name) {
  if (msg.width == 0 || msg.height == 0) throw InputError(name, "image is empty");
  if (msg.step < msg.width * bytes_per_pixel) throw InputError(name, "step " + std::to_string(msg.step) + " is smaller than width * pixel size");
  if (static_cast<uint64_t>(msg.step) * msg.height > msg.data.size())
    throw InputError(name, "data is truncated (" + std::to_string(msg.data.size()) + " bytes for " +
                               std::to_string(msg.height) + " rows of " + std::to_string(msg.step) + ")");
  if (msg.is_bigendian && bytes_per_pixel > 1) throw InputError(name, "big-endian images are not supported");
}
}  // namespace

sensor_msgs::Image toImage(const mapnbv::DepthImage& depth, const std::string& frame, const ros::Time& stamp) {
  return packImage(depth, sensor_msgs::image_encodings::TYPE_32FC1, frame, stamp);
}

sensor_msgs::Image toImage(const mapnbv::LabelImage& labels, const std::string& frame, const ros::Time& stamp) {
  return packImage(labels, sensor_msgs::image_encodings::MONO8, frame, stamp);
}

mapnbv::DepthImage depthFromImage(const sensor_msgs::Image& msg) {
  namespace enc = sensor_msgs::image_encodings;
  // The layout is checked before anything is allocated: width and height come from the sender.
  const bool metres = msg.encoding == enc::TYPE_32FC1;
  if (!metres && msg.encoding != enc::TYPE_16UC1 && msg.encoding != enc::MONO16)
    throw InputError("depth image", "encoding '" + msg.encoding + "' is not supported (expected 32FC1 metres or 16UC1 millimetres)");
  checkLayout(msg, metres ? 4 : 2, "depth image");
  mapnbv::DepthImage out(msg.width, msg.height);
  for (uint32_t v = 0; v < msg.height; ++v) {
    const uint8_t* row = msg.data.data() + static_cast<size_t>(v) * msg.step;
    if (metres) {
      std::memcpy(&out.data[static_cast<size_t>(v) * msg.width], row, msg.width * 4);
      continue;
    }
    for (uint32_t u = 0; u < msg.width; ++u) {
      uint16_t mm;
      std::memcpy(&mm, row + u * 2, 2);
      out.at(u, v) = mm == 0 ? std::numeric_limits<float>::quiet_NaN() : mm * 1e-3f;
    }
  }
  return out;
}

mapnbv::LabelImage labelsFromImage(const sensor_msgs::Image& msg, bool mask_is_target) {
  namespace enc = sensor_msgs::image_encodings;
  if (msg.encoding != enc::MONO8 && msg.encoding != enc::TYPE_8UC1)
    throw InputError("label image", "encoding '" + msg.encoding + "' is not supported (expected mono8 or 8UC1)");
  checkLayout(msg, 1, "label image");
  mapnbv::LabelImage out(msg.width, msg.height);
  for (uint32_t v = 0; v < msg.height; ++v)
    for (uint32_t u = 0; u < msg.width; ++u) {
      const uint8_t l = msg.data[static_cast<size_t>(v) * msg.step + u];
      out.at(u, v) = mask_is_target ? (l ? static_cast<uint8_t>(mapnbv::Label::kTarget) : 0) : l;
    }
  return out;
}

}  // namespace mapnbv_ros
